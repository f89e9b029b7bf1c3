//! `pack-fmu`: the archive's layout, and its error handling.

use std::io::Read;
use std::process::Command;

const PACK: &str = env!("CARGO_BIN_EXE_pack-fmu");

fn tmp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("pack-fmu-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn archive_layout() {
    // Any ELF file stands in for the shared library: the packer copies it unchanged.
    let lib = std::env::current_exe().unwrap();
    let dir = tmp_dir("layout");
    let out = dir.join("sub/DualRotorCasing.fmu");
    let st = Command::new(PACK)
        .arg("--lib")
        .arg(&lib)
        .arg("--out")
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    let mut names: Vec<String> = zip.file_names().map(|n| n.unwrap().into_owned()).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/linux64/DualRotorCasing.so",
            "documentation/index.html",
            "extra/cross-check/DualRotorCasing_cc.opt",
            "extra/cross-check/DualRotorCasing_in.csv",
            "extra/cross-check/DualRotorCasing_ref.csv",
            "extra/cross-check/DualRotorCasing_ref.opt",
            "modelDescription.xml",
            "resources/default-geometry.json",
            "resources/engine-scale-geometry.json",
        ]
    );
    let mut read = |name: &str| {
        let mut f = zip.by_name(name).unwrap();
        assert_eq!(f.compression(), zip::CompressionMethod::Deflated, "{name}");
        let mut b = Vec::new();
        f.read_to_end(&mut b).unwrap();
        b
    };
    assert_eq!(
        read("modelDescription.xml"),
        dual_rotor_casing::vars::MODEL_DESCRIPTION.as_bytes()
    );
    assert_eq!(
        read("binaries/linux64/DualRotorCasing.so"),
        std::fs::read(&lib).unwrap()
    );
    assert_eq!(
        read("resources/default-geometry.json"),
        dual_rotor_casing::model::geometry::DEFAULT_GEOMETRY_JSON.as_bytes()
    );
    assert_eq!(
        read("resources/engine-scale-geometry.json"),
        dual_rotor_casing::model::geometry::ENGINE_SCALE_GEOMETRY_JSON.as_bytes()
    );
    let html = String::from_utf8(read("documentation/index.html")).unwrap();
    assert!(html.contains("lp.speed") && html.contains(dual_rotor_casing::vars::GUID));
    assert!(
        html.contains("default-geometry.json") && html.contains("engine-scale-geometry.json"),
        "the documentation names both shipped geometries"
    );
    assert!(
        !html.contains("http"),
        "the documentation links to nothing external"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn errors_are_one_line_and_exit_2() {
    let dir = tmp_dir("errors");
    let not_elf = dir.join("not-a-library.so");
    std::fs::write(&not_elf, b"text").unwrap();
    let out = dir.join("x.fmu");
    let cases: [Vec<std::ffi::OsString>; 4] = [
        vec![],
        vec!["--lib".into()],
        vec![
            "--lib".into(),
            dir.join("missing.so").into(),
            "--out".into(),
            out.clone().into(),
        ],
        vec![
            "--lib".into(),
            not_elf.into(),
            "--out".into(),
            out.clone().into(),
        ],
    ];
    for args in cases {
        let o = Command::new(PACK).args(&args).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("pack-fmu: "), "{err}");
    }
    assert!(!out.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn win64_dll_beside_linux64() {
    let lib = std::env::current_exe().unwrap();
    let dir = tmp_dir("win64");
    // Any file that starts like a PE image stands in for the DLL: the packer copies it unchanged.
    let dll = dir.join("dual_rotor_casing.dll");
    std::fs::write(&dll, b"MZ\x90\x00 a stand-in for the DLL").unwrap();
    let out = dir.join("DualRotorCasing.fmu");
    let st = Command::new(PACK)
        .arg("--lib")
        .arg(&lib)
        .arg("--win64")
        .arg(&dll)
        .arg("--out")
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    let names: Vec<String> = zip.file_names().map(|n| n.unwrap().into_owned()).collect();
    assert!(
        names
            .iter()
            .any(|n| n == "binaries/linux64/DualRotorCasing.so")
    );
    let mut f = zip.by_name("binaries/win64/DualRotorCasing.dll").unwrap();
    let mut b = Vec::new();
    f.read_to_end(&mut b).unwrap();
    assert_eq!(b, std::fs::read(&dll).unwrap());
    drop(f);

    // A file that is no PE image is refused, in one line, and nothing is written.
    let not_dll = dir.join("not-a-dll.dll");
    std::fs::write(&not_dll, b"\x7fELF").unwrap();
    let out2 = dir.join("y.fmu");
    let o = Command::new(PACK)
        .arg("--lib")
        .arg(&lib)
        .arg("--win64")
        .arg(&not_dll)
        .arg("--out")
        .arg(&out2)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("not a Windows DLL"), "{err}");
    assert!(!out2.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
