//! `fmuResourceLocation`: a file URI to the unpacked `resources/` folder (FMI 2.0.5, 2.1.5),
//! turned into a path of the platform that opens it.
//!
//! Both spellings are pure functions of the URI ([`resource_path`] with a [`PathStyle`]), so
//! the Windows forms are tested on any host; [`resource_dir`] applies the native one.
//!
//! | URI                                   | POSIX                | Windows                   |
//! |---------------------------------------|----------------------|---------------------------|
//! | `file:///tmp/a%20b/resources/`        | `/tmp/a b/resources/`| error: no drive letter    |
//! | `file:///C:/Users/a%20b/resources/`   | `/C:/Users/a b/...`  | `C:\Users\a b\resources\` |
//! | `file:/C:/x`, `file://localhost/C:/x` | `/C:/x`              | `C:\x`                    |
//! | `file://C:/x` (drive as host)         | error                | `C:\x`                    |
//! | `file://server/share/x`               | error: remote host   | `\\server\share\x`       |
//! | `file:////server/share/x`             | `//server/share/x`   | `\\server\share\x`       |
//!
//! On Windows the old spelling of a drive with a bar (`/C` then `|`) is read as `C:` too.

use std::fmt;
use std::path::PathBuf;

/// How a path is spelt on the platform that opens it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathStyle {
    /// `/abs/path`; only this machine's files.
    Posix,
    /// `C:\abs\path` (a drive letter is required) or `\\server\share\path` (UNC).
    Windows,
}

impl PathStyle {
    /// The style of the platform this library was built for.
    pub const NATIVE: PathStyle = if cfg!(windows) {
        PathStyle::Windows
    } else {
        PathStyle::Posix
    };
}

/// Why a resource location names no folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum UriError {
    /// Not a `file:` URI.
    NotFile { uri: String },
    /// `file://host` with no path after the host.
    NoPath { uri: String },
    /// A host other than empty or `localhost` where the platform has no UNC paths.
    RemoteHost { uri: String, host: String },
    /// A path that is not absolute (`file:relative`).
    NotAbsolute { uri: String },
    /// A `%` not followed by two hex digits, at this byte offset of the URI's path.
    BadEscape { uri: String, offset: usize },
    /// The percent-decoded path is not UTF-8.
    NotUtf8 { uri: String },
    /// A Windows path with neither a drive letter nor a UNC server and share.
    NoDrive { uri: String, path: String },
}

impl fmt::Display for UriError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UriError::NotFile { uri } => write!(f, "resource location `{uri}` is not a file: URI"),
            UriError::NoPath { uri } => write!(f, "resource location `{uri}` has no path"),
            UriError::RemoteHost { uri, host } => write!(
                f,
                "resource location `{uri}` names the remote host `{host}`"
            ),
            UriError::NotAbsolute { uri } => {
                write!(f, "resource location `{uri}` is not an absolute path")
            }
            UriError::BadEscape { uri, offset } => write!(
                f,
                "resource location `{uri}` has a bad %-escape at byte {offset} of its path"
            ),
            UriError::NotUtf8 { uri } => {
                write!(f, "resource location `{uri}` does not decode to UTF-8")
            }
            UriError::NoDrive { uri, path } => write!(
                f,
                "resource location `{uri}`: `{path}` has no drive letter (file:///C:/...) \
                 or UNC server and share (file://server/share/...)"
            ),
        }
    }
}

impl std::error::Error for UriError {}

/// The directory a resource URI names, as a path of this platform.
pub fn resource_dir(uri: &str) -> Result<PathBuf, UriError> {
    resource_path(uri, PathStyle::NATIVE).map(PathBuf::from)
}

/// The directory a resource URI names, spelt in `style`. Accepts `file:///abs`, `file:/abs`,
/// `file://localhost/abs`, percent-encoding (`%20`), with or without a trailing slash; on
/// Windows also drive letters (`/C:/`, `/C|/`, `file://C:/`) and UNC hosts (see the module's
/// table).
pub fn resource_path(uri: &str, style: PathStyle) -> Result<String, UriError> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| UriError::NotFile { uri: uri.into() })?;
    // `host` is Some for a file://host/path whose host names another machine.
    let (host, path) = match rest.strip_prefix("//") {
        Some(after) => {
            let slash = after
                .find('/')
                .ok_or_else(|| UriError::NoPath { uri: uri.into() })?;
            let host = &after[..slash];
            let local = host.is_empty() || host.eq_ignore_ascii_case("localhost");
            (Some(host).filter(|_| !local), &after[slash..])
        }
        None => (None, rest),
    };
    if !path.starts_with('/') {
        return Err(UriError::NotAbsolute { uri: uri.into() });
    }
    let path = percent_decode(uri, path)?;
    match style {
        PathStyle::Posix => match host {
            Some(h) => Err(UriError::RemoteHost {
                uri: uri.into(),
                host: h.into(),
            }),
            None => Ok(path),
        },
        PathStyle::Windows => windows_path(uri, host, &path),
    }
}

/// A decoded absolute URI path (`/C:/x`, `//server/share/x`), or a host and its path, as a
/// Windows path with backslashes.
fn windows_path(uri: &str, host: Option<&str>, path: &str) -> Result<String, UriError> {
    let backslashes = |s: &str| s.replace('/', "\\");
    if let Some(h) = host {
        // file://C:/x: some importers put the drive where the host goes.
        if drive(h.as_bytes()).is_some() {
            return Ok(format!("{}:{}", &h[..1], backslashes(path)));
        }
        return unc(uri, &format!("{h}{path}"));
    }
    let bytes = path.as_bytes();
    if let Some(letter) = drive(bytes.get(1..3).unwrap_or_default()) {
        // Bytes 1 and 2 are ASCII: 3 is a character boundary.
        let tail = &path[3..];
        if tail.is_empty() || bytes[3] == b'/' || bytes[3] == b'\\' {
            let tail = if tail.is_empty() { "\\" } else { tail };
            return Ok(format!("{letter}:{}", backslashes(tail)));
        }
    }
    if let Some(server_share) = path.strip_prefix("//") {
        // file:////server/share/x: the UNC path written out under an empty host.
        return unc(uri, server_share);
    }
    Err(UriError::NoDrive {
        uri: uri.into(),
        path: path.into(),
    })
}

/// `C:` or `C|` (the old URI spelling): the drive letter.
fn drive(s: &[u8]) -> Option<char> {
    match s {
        [l, b':' | b'|'] if l.is_ascii_alphabetic() => Some(char::from(*l)),
        _ => None,
    }
}

/// `server/share[/path]` as `\\server\share[\path]`; a server without a share names no folder.
fn unc(uri: &str, server_share: &str) -> Result<String, UriError> {
    let mut parts = server_share.splitn(3, '/');
    match (parts.next(), parts.next()) {
        (Some(server), Some(share)) if !server.is_empty() && !share.is_empty() => {
            Ok(format!("\\\\{}", server_share.replace('/', "\\")))
        }
        _ => Err(UriError::NoDrive {
            uri: uri.into(),
            path: format!("//{server_share}"),
        }),
    }
}

fn percent_decode(uri: &str, s: &str) -> Result<String, UriError> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let bad = || UriError::BadEscape {
                uri: uri.into(),
                offset: i,
            };
            let hex = bytes.get(i + 1..i + 3).ok_or_else(bad)?;
            // Two hex digits exactly (from_str_radix alone would take a sign, as in "%+1").
            let digit = |b: u8| char::from(b).to_digit(16);
            match (digit(hex[0]), digit(hex[1])) {
                (Some(hi), Some(lo)) => out.push((hi * 16 + lo) as u8),
                _ => return Err(bad()),
            }
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| UriError::NotUtf8 { uri: uri.into() })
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
            assert_eq!(resource_path(uri, PathStyle::Posix).unwrap(), want, "{uri}");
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
            assert!(resource_path(uri, PathStyle::Posix).is_err(), "{uri}");
        }
    }

    #[test]
    fn windows_drive_letters() {
        for (uri, want) in [
            (
                "file:///C:/Users/a%20b/x/resources/",
                r"C:\Users\a b\x\resources\",
            ),
            (
                "file:///C:/Users/a%20b/x/resources",
                r"C:\Users\a b\x\resources",
            ),
            (
                "file:/C:/Users/a%20b/x/resources/",
                r"C:\Users\a b\x\resources\",
            ),
            ("file://localhost/C:/x/resources/", r"C:\x\resources\"),
            ("file://LOCALHOST/d:/x", r"d:\x"),
            ("file://C:/x/resources", r"C:\x\resources"),
            ("file:///C|/x/resources/", r"C:\x\resources\"),
            ("file:///C%3A/x%2Fy/", r"C:\x\y\"),
            ("file:///Z:/tmp/%C3%A9t%C3%A9/r%25s/", r"Z:\tmp\été\r%s\"),
            ("file:///C:", r"C:\"),
            ("file:///C:/", r"C:\"),
        ] {
            assert_eq!(
                resource_path(uri, PathStyle::Windows).unwrap(),
                want,
                "{uri}"
            );
        }
    }

    #[test]
    fn windows_unc() {
        for (uri, want) in [
            (
                "file://server/share/x/resources/",
                r"\\server\share\x\resources\",
            ),
            ("file:////server/share/x%20y", r"\\server\share\x y"),
            ("file://server/share", r"\\server\share"),
        ] {
            assert_eq!(
                resource_path(uri, PathStyle::Windows).unwrap(),
                want,
                "{uri}"
            );
        }
        // Posix has no UNC paths: the host is remote.
        assert_eq!(
            resource_path("file://server/share/x", PathStyle::Posix),
            Err(UriError::RemoteHost {
                uri: "file://server/share/x".into(),
                host: "server".into()
            })
        );
    }

    #[test]
    fn windows_rejected_forms() {
        for uri in [
            "file:///tmp/fmu/resources",
            "file:/tmp",
            "file:///C:x",
            "file:///CD:/x",
            "file:///1:/x",
            "file://server",
            "file://server/",
            "file:////server",
            "file:////server/",
            "file:C:/x",
            "file:///C:/a%2",
            "file:///C:/a%zz",
            "file:///C:/%FF",
            "C:/x",
            "",
        ] {
            assert!(resource_path(uri, PathStyle::Windows).is_err(), "{uri}");
        }
        let e = resource_path("file:///tmp/x", PathStyle::Windows).unwrap_err();
        assert_eq!(
            e,
            UriError::NoDrive {
                uri: "file:///tmp/x".into(),
                path: "/tmp/x".into()
            }
        );
        assert!(e.to_string().contains("drive letter"), "{e}");
    }

    #[test]
    fn errors_carry_where() {
        assert_eq!(
            resource_path("file:///a/b%2x", PathStyle::Posix),
            Err(UriError::BadEscape {
                uri: "file:///a/b%2x".into(),
                offset: 4
            })
        );
    }

    #[cfg(not(windows))]
    #[test]
    fn native_is_posix_here() {
        assert_eq!(PathStyle::NATIVE, PathStyle::Posix);
        assert_eq!(
            resource_dir("file:///tmp/a%20b/").unwrap(),
            PathBuf::from("/tmp/a b/")
        );
    }

    #[test]
    fn multibyte_paths_do_not_split_characters() {
        for uri in [
            "file:///a%C3%A9",
            "file:///%C3%A9",
            "file:///é/x",
            "file:///aé",
        ] {
            assert!(resource_path(uri, PathStyle::Windows).is_err(), "{uri}");
            assert!(resource_path(uri, PathStyle::Posix).is_ok(), "{uri}");
        }
    }
}
