//! `fmuResourceLocation`: a file URI to the unpacked `resources/` folder.

use std::path::PathBuf;

/// The directory a resource URI names. Accepts `file:///abs`, `file:/abs`,
/// `file://localhost/abs`, percent-encoding (`%20`), with or without a trailing slash.
pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location `{uri}` is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // file://host/path: only an empty host or localhost names this machine.
        let slash = after
            .find('/')
            .ok_or_else(|| format!("resource location `{uri}` has no path"))?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location `{uri}` names the remote host `{host}`"
            ));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location `{uri}` is not an absolute path"));
    }
    let decoded = percent_decode(path)
        .ok_or_else(|| format!("resource location `{uri}` has a bad %-escape"))?;
    Ok(PathBuf::from(decoded))
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3)?;
            // Two hex digits exactly (from_str_radix alone would take a sign, as in "%+1").
            if !hex.iter().all(u8::is_ascii_hexdigit) {
                return None;
            }
            let v = u8::from_str_radix(std::str::from_utf8(hex).ok()?, 16).ok()?;
            out.push(v);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepted_forms() {
        for (uri, want) in [
            ("file:///tmp/fmu/resources", "/tmp/fmu/resources"),
            ("file:///tmp/fmu/resources/", "/tmp/fmu/resources/"),
            ("file:/tmp/fmu/resources", "/tmp/fmu/resources"),
            ("file://localhost/tmp/a%20b/resources", "/tmp/a b/resources"),
            ("file:///tmp/%C3%A9t%C3%A9/", "/tmp/été/"),
        ] {
            assert_eq!(resource_dir(uri).unwrap(), PathBuf::from(want), "{uri}");
        }
    }

    #[test]
    fn rejected_forms() {
        for uri in [
            "http://x/y",
            "file://server/share",
            "file:relative/path",
            "file:///a%2",
            "file:///a%zz",
            "file:///a%+1",
            "file:///a%-f",
            "",
        ] {
            assert!(resource_dir(uri).is_err(), "{uri}");
        }
    }
}
