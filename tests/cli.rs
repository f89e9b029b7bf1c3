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

/// A float64 `.npy` file: its shape and its values, row-major.
fn read_npy(path: &std::path::Path) -> ((usize, usize), Vec<f64>) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00", "{}", path.display());
    let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    assert_eq!((10 + len) % 64, 0, "header padding");
    let header = std::str::from_utf8(&bytes[10..10 + len]).unwrap();
    assert!(header.contains("'descr': '<f8'"), "{header}");
    assert!(header.contains("'fortran_order': False"), "{header}");
    assert!(header.ends_with('\n'));
    let shape = header.split("'shape': (").nth(1).unwrap();
    let dims: Vec<usize> = shape
        .split(')')
        .next()
        .unwrap()
        .split(',')
        .map(|d| d.trim().parse().unwrap())
        .collect();
    let data: Vec<f64> = bytes[10 + len..]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(data.len(), dims[0] * dims[1]);
    ((dims[0], dims[1]), data)
}

#[test]
fn matrices_writes_the_assembled_system() {
    use dual_rotor_casing::model::{CasingModel, Geometry, Model, ModelOptions};
    let dir = std::env::temp_dir().join(format!("dual-rotor-matrices-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (code, out, err) = run(&["matrices", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let model = Model::default_model();
    let n = model.n();
    assert_eq!(out.lines().next(), Some("file,rows,cols"));
    assert!(out.contains(&format!("M.npy,{n},{n}\n")), "{out}");

    let read = |name: &str| {
        let (shape, data) = read_npy(&dir.join(name));
        assert_eq!(shape, (n, n), "{name}");
        data
    };
    for (name, sign) in [
        ("M.npy", 1.0),
        ("K.npy", 1.0),
        ("C.npy", 1.0),
        ("G_LP.npy", -1.0),
        ("G_HP.npy", -1.0),
    ] {
        let a = read(name);
        let scale = a.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        assert!(scale > 0.0, "{name} is zero");
        for i in 0..n {
            for j in 0..n {
                assert!(
                    (a[i * n + j] - sign * a[j * n + i]).abs() <= 1e-12 * scale,
                    "{name}[{i}, {j}]"
                );
            }
        }
    }
    // Row-major, bit for bit the library's matrices.
    let k = read("K.npy");
    let g = read("G_HP.npy");
    for (i, j) in [(0, 0), (3, 8), (n - 1, n - 2)] {
        assert_eq!(
            k[i * n + j].to_bits(),
            model.k[(i, j)].to_bits(),
            "K[{i}, {j}]"
        );
        assert_eq!(g[i * n + j].to_bits(), model.g_hp[(i, j)].to_bits());
    }

    let dofs = std::fs::read_to_string(dir.join("dofs.csv")).unwrap();
    let rows: Vec<Vec<&str>> = dofs
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(dofs.lines().next(), Some("index,structure,node,dof"));
    assert_eq!(rows.len(), n);
    assert_eq!(rows[0], ["0", "lp", "1", "ux"]);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r[0], i.to_string());
    }
    let discs = std::fs::read_to_string(dir.join("discs.csv")).unwrap();
    let lines: Vec<&str> = discs.lines().collect();
    assert_eq!(
        lines[0],
        "disc,structure,node,unbalance_kg_m,unbalance_phase_rad"
    );
    assert_eq!(lines.len(), 1 + model.discs.len());
    let d1: Vec<&str> = lines[1].split(',').collect();
    let disc = &model.discs[0];
    assert_eq!(d1[1], disc.structure.name());
    assert_eq!(d1[2], (disc.node + 1).to_string());
    assert_eq!(d1[3].parse::<f64>().unwrap(), disc.unbalance_kg_m);
    // The disc's ux row in the DOF table is the one the library numbers.
    let ux = model
        .layout
        .free_dof(disc.structure, disc.node, dual_rotor_casing::model::Dof::Ux)
        .unwrap();
    assert_eq!(rows[ux][1..], [d1[1], d1[2], "ux"]);

    // The point-mass casing: fewer DOFs.
    let (code, _, err) = run(&[
        "matrices",
        "--out",
        dir.to_str().unwrap(),
        "--casing",
        "point_mass",
    ]);
    assert_eq!(code, 0, "{err}");
    let g = Geometry::default_model();
    let pm = Model::build(
        &g,
        ModelOptions {
            casing: CasingModel::PointMass,
            ..ModelOptions::from_geometry(&g)
        },
    )
    .unwrap();
    assert!(pm.n() < n);
    let (shape, _) = read_npy(&dir.join("M.npy"));
    assert_eq!(shape, (pm.n(), pm.n()));
    std::fs::remove_dir_all(&dir).unwrap();

    for args in [
        vec!["matrices"],
        vec!["matrices", "--out", "/tmp/x", "--casing", "shell"],
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty());
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
}

#[test]
fn a_geometry_with_a_disc_that_cannot_exist_exits_2_naming_disc_bound_and_value() {
    // The engine-scale geometry with disc 2's outer radius below its gyration radius
    // sqrt(Ip / m): Ip > m R_o^2. Every command that loads a geometry refuses it.
    use dual_rotor_casing::model::Geometry;
    let dir = std::env::temp_dir().join(format!("dual-rotor-cli-bounds-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut g = Geometry::engine_scale();
    let d = &mut g.discs[1];
    let r_o = 0.5 * (d.ip_kg_m2 / d.mass_kg).sqrt();
    d.outer_radius_m = r_o;
    let ip = d.ip_kg_m2;
    let path = dir.join("impossible.json");
    std::fs::write(&path, g.to_json()).unwrap();
    let p = path.to_str().unwrap();
    for args in [
        vec!["modal", "--geometry", p],
        vec![
            "response",
            "--lp-rpm",
            "3000",
            "--eta",
            "-1.7",
            "--geometry",
            p,
        ],
        vec!["matrices", "--out", dir.to_str().unwrap(), "--geometry", p],
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {out}");
        assert!(out.is_empty(), "{args:?}: {out}");
        for needle in [
            "dual-rotor: error: ",
            "disc 2",
            "LP turbine",
            "Ip <= m R_o^2",
            &format!("Ip = {ip} kg m^2"),
            &format!("R_o = {r_o} m"),
        ] {
            assert!(err.contains(needle), "{args:?}: `{needle}` not in {err}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
