//! The `dual-rotor` command-line tool: output format and error handling.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_dual-rotor"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn modal_prints_the_table() {
    let (code, out, _) = run(&["modal", "--modes", "6"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "mode,frequency_hz,type,structure,whirl");
    assert_eq!(lines.len(), 7);
    assert!(
        lines[1].starts_with("1,24.2") && lines[1].ends_with(",torsional,lp,none"),
        "{}",
        lines[1]
    );
    assert!(lines[4].ends_with(",torsional,hp,none"), "{}", lines[4]);
    for l in &lines[1..] {
        let f: Vec<&str> = l.split(',').collect();
        assert_eq!(f.len(), 5);
        assert!(["lateral", "torsional"].contains(&f[2]));
        assert!(["lp", "hp", "casing"].contains(&f[3]));
        assert!(["forward", "backward", "none"].contains(&f[4]));
    }
}

#[test]
fn campbell_prints_every_speed() {
    let (code, out, _) = run(&[
        "campbell",
        "--eta",
        "-1.7",
        "--rpm-from",
        "0",
        "--rpm-to",
        "1000",
        "--rpm-step",
        "500",
        "--modes",
        "4",
    ]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "lp_rpm,mode,frequency_hz,type,structure,whirl");
    assert_eq!(lines.len(), 1 + 3 * 4);
    assert!(lines[12].starts_with("1000,4,"), "{}", lines[12]);
}

#[test]
fn response_shows_the_rub() {
    let (code, out, _) = run(&["response", "--lp-rpm", "3000", "--eta", "-1.7"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "structure,node,z_m,amplitude_m");
    // 14 LP + 7 HP + 16 casing nodes and the rub row.
    assert_eq!(lines.len(), 1 + 37 + 1);
    let rub: Vec<&str> = lines.last().unwrap().split(',').collect();
    assert_eq!(&rub[..2], &["rub", "1"]);
    let amp: f64 = rub[3].parse().unwrap();
    assert!(amp > 1e-4, "disc 1 relative to the casing: {amp} m");
    assert!(lines[1].starts_with("lp,1,0.000000,"));
}

#[test]
fn bad_arguments_exit_2_with_one_line() {
    for args in [
        vec![],
        vec!["frobnicate"],
        vec!["modal", "--eta"],
        vec!["modal", "--eta", "abc"],
        vec!["modal", "--speed", "3"],
        vec!["modal", "--modes", "0"],
        vec!["modal", "--lp-rpm", "-5"],
        vec!["modal", "--eta", "nan"],
        vec![
            "campbell",
            "--eta",
            "1.7",
            "--rpm-from",
            "0",
            "--rpm-to",
            "100",
        ],
        vec![
            "campbell",
            "--eta",
            "1.7",
            "--rpm-from",
            "0",
            "--rpm-to",
            "100",
            "--rpm-step",
            "0",
        ],
        vec![
            "campbell",
            "--eta",
            "1.7",
            "--rpm-from",
            "100",
            "--rpm-to",
            "0",
            "--rpm-step",
            "10",
        ],
        vec!["response", "--lp-rpm", "3000"],
        vec!["modal", "--geometry", "/nonexistent.json"],
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("dual-rotor: error: "), "{args:?}: {err}");
    }
}

#[test]
fn bad_geometry_file_exits_2_naming_the_field() {
    let dir = std::env::temp_dir().join(format!("dual-rotor-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.json");
    let text = dual_rotor_casing::model::geometry::DEFAULT_GEOMETRY_JSON.replacen(
        "\"rayleigh_alpha_per_s\": 7.",
        "\"rayleigh_alpha_per_s\": -7.",
        1,
    );
    assert_ne!(
        text,
        dual_rotor_casing::model::geometry::DEFAULT_GEOMETRY_JSON
    );
    std::fs::write(&path, text).unwrap();
    let (code, _, err) = run(&["modal", "--geometry", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("damping.rayleigh_alpha_per_s"), "{err}");
    std::fs::write(&path, "not json").unwrap();
    let (code, _, err) = run(&[
        "response",
        "--lp-rpm",
        "1",
        "--eta",
        "1",
        "--geometry",
        path.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert_eq!(err.trim_end().lines().count(), 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn geometry_option_uses_the_file() {
    // The shipped data file gives the same answer as the built-in default.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/default-geometry.json");
    let (_, a, _) = run(&["modal", "--modes", "3"]);
    let (code, b, _) = run(&["modal", "--modes", "3", "--geometry", path]);
    assert_eq!(code, 0);
    assert_eq!(a, b);
}
