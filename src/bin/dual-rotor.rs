//! `dual-rotor`: modal, Campbell and unbalance-response analyses of a dual-rotor-casing model.
//!
//! ```text
//! dual-rotor modal    [--geometry FILE] [--lp-rpm N] [--eta X] [--modes K]
//! dual-rotor campbell [--geometry FILE] --eta X --rpm-from A --rpm-to B --rpm-step S [--modes K]
//! dual-rotor response [--geometry FILE] --lp-rpm N --eta X
//! dual-rotor matrices --out DIR [--geometry FILE] [--casing beam|point_mass]
//! ```
//! Output is CSV on stdout. Bad arguments or a bad geometry: one line on stderr, exit status 2.
//!
//! `matrices` writes the assembled matrices of `M q'' + (C + Omega_L G_LP + Omega_H G_HP) q' +
//! K q = f` in the free DOF numbering (the geometry's torsion condition) into DIR as numpy
//! `.npy` files (`M.npy`, `K.npy`, `C.npy`, `G_LP.npy`, `G_HP.npy`: n x n, float64, row-major),
//! the DOF table `dofs.csv` (`index` 0-based row of the matrices, `structure`, `node` 1-based,
//! `dof`) and the discs `discs.csv` (`disc` and `node` 1-based, `structure`, `unbalance_kg_m`,
//! `unbalance_phase_rad`); stdout lists the files written.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

use faer::Mat;

use dual_rotor_casing::analysis::campbell::{campbell, speed_range};
use dual_rotor_casing::analysis::modal::{Mode, Speeds, first_modes};
use dual_rotor_casing::analysis::response::unbalance_response;
use dual_rotor_casing::model::{CasingModel, Geometry, Model, ModelOptions};

const USAGE: &str = "usage:
  dual-rotor modal    [--geometry FILE] [--lp-rpm N] [--eta X] [--modes K]
  dual-rotor campbell [--geometry FILE] --eta X --rpm-from A --rpm-to B --rpm-step S [--modes K]
  dual-rotor response [--geometry FILE] --lp-rpm N --eta X
  dual-rotor matrices --out DIR [--geometry FILE] [--casing beam|point_mass]
Speeds in rev/min; eta = HP speed / LP speed (negative: counter-rotation).
Without --geometry the bundled default dual-rotor-casing model is used.";

struct Args {
    values: BTreeMap<String, String>,
}

impl Args {
    fn parse(args: &[String], allowed: &[&str]) -> Result<Self, String> {
        let mut values = BTreeMap::new();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let key = a
                .strip_prefix("--")
                .filter(|k| allowed.contains(k))
                .ok_or_else(|| {
                    format!(
                        "unknown argument `{a}` (allowed: --{})",
                        allowed.join(", --")
                    )
                })?;
            let v = it
                .next()
                .ok_or_else(|| format!("`--{key}` needs a value"))?;
            if values.insert(key.to_string(), v.clone()).is_some() {
                return Err(format!("`--{key}` given twice"));
            }
        }
        Ok(Self { values })
    }

    fn number(&self, key: &str, default: Option<f64>) -> Result<f64, String> {
        match (self.values.get(key), default) {
            (Some(v), _) => v
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("`--{key}` must be a finite number, got `{v}`")),
            (None, Some(d)) => Ok(d),
            (None, None) => Err(format!("`--{key}` is required")),
        }
    }

    fn count(&self, key: &str, default: usize) -> Result<usize, String> {
        match self.values.get(key) {
            Some(v) => v
                .parse::<usize>()
                .ok()
                .filter(|&k| k > 0)
                .ok_or_else(|| format!("`--{key}` must be a positive integer, got `{v}`")),
            None => Ok(default),
        }
    }

    fn model(&self) -> Result<Model, String> {
        let g = match self.values.get("geometry") {
            Some(p) => Geometry::from_file(Path::new(p)).map_err(|e| e.to_string())?,
            None => Geometry::default_model(),
        };
        let mut options = ModelOptions::from_geometry(&g);
        match self.values.get("casing").map(String::as_str) {
            None | Some("beam") => {}
            Some("point_mass") => options.casing = CasingModel::PointMass,
            Some(other) => {
                return Err(format!(
                    "`--casing` must be beam or point_mass, got `{other}`"
                ));
            }
        }
        Model::build(&g, options).map_err(|e| e.to_string())
    }
}

/// A float64 matrix in numpy's `.npy` format (version 1.0, row-major, little-endian).
fn npy(m: &Mat<f64>) -> Vec<u8> {
    let mut header = format!(
        "{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}",
        m.nrows(),
        m.ncols()
    );
    // Magic (6), version (2), header length (2), header ending in '\n': a multiple of 64.
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut out = Vec::with_capacity(10 + header.len() + 8 * m.nrows() * m.ncols());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    // The header is under 128 bytes for any shape that fits in memory.
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            out.extend_from_slice(&m[(i, j)].to_le_bytes());
        }
    }
    out
}

/// Write the model's matrices, DOF table and discs into `dir`; the files written, as CSV.
fn write_matrices(model: &Model, dir: &Path) -> Result<String, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
    let write = |name: &str, bytes: &[u8]| {
        let path = dir.join(name);
        std::fs::write(&path, bytes).map_err(|e| format!("cannot write `{}`: {e}", path.display()))
    };
    let n = model.n();
    let mut out = String::from("file,rows,cols\n");
    for (name, m) in [
        ("M.npy", &model.m),
        ("K.npy", &model.k),
        ("C.npy", &model.c),
        ("G_LP.npy", &model.g_lp),
        ("G_HP.npy", &model.g_hp),
    ] {
        write(name, &npy(m))?;
        out.push_str(&format!("{name},{},{}\n", m.nrows(), m.ncols()));
    }
    let mut dofs = String::from("index,structure,node,dof\n");
    for i in 0..n {
        let (s, node, dof) = model
            .layout
            .describe_free(i)
            .ok_or_else(|| format!("free DOF {i} is outside the layout"))?;
        dofs.push_str(&format!("{i},{},{},{}\n", s.name(), node + 1, dof.name()));
    }
    write("dofs.csv", dofs.as_bytes())?;
    out.push_str(&format!("dofs.csv,{n},4\n"));
    let mut discs = String::from("disc,structure,node,unbalance_kg_m,unbalance_phase_rad\n");
    for (k, d) in model.discs.iter().enumerate() {
        discs.push_str(&format!(
            "{},{},{},{},{}\n",
            k + 1,
            d.structure.name(),
            d.node + 1,
            d.unbalance_kg_m,
            d.unbalance_phase_rad
        ));
    }
    write("discs.csv", discs.as_bytes())?;
    out.push_str(&format!("discs.csv,{},5\n", model.discs.len()));
    Ok(out)
}

fn non_negative_rpm(key: &str, v: f64) -> Result<f64, String> {
    if v < 0.0 {
        Err(format!(
            "`--{key}` must be >= 0 rev/min (use a negative --eta for counter-rotation), got {v}"
        ))
    } else {
        Ok(v)
    }
}

fn mode_fields(m: &Mode) -> String {
    format!(
        "{:.6},{},{},{}",
        m.frequency_hz,
        m.mode_type.name(),
        m.structure.name(),
        m.whirl.name()
    )
}

fn run(argv: &[String]) -> Result<String, String> {
    let (cmd, rest) = argv
        .split_first()
        .ok_or_else(|| "missing command (modal, campbell, response or matrices)".to_string())?;
    let mut out = String::new();
    match cmd.as_str() {
        "modal" => {
            let a = Args::parse(rest, &["geometry", "lp-rpm", "eta", "modes"])?;
            let rpm = non_negative_rpm("lp-rpm", a.number("lp-rpm", Some(0.0))?)?;
            let eta = a.number("eta", Some(1.0))?;
            let k = a.count("modes", 10)?;
            let model = a.model()?;
            let modes = first_modes(&model, Speeds::from_rpm_ratio(rpm, eta), k)
                .map_err(|e| e.to_string())?;
            out.push_str("mode,frequency_hz,type,structure,whirl\n");
            for (i, m) in modes.iter().enumerate() {
                out.push_str(&format!("{},{}\n", i + 1, mode_fields(m)));
            }
        }
        "campbell" => {
            let a = Args::parse(
                rest,
                &["geometry", "eta", "rpm-from", "rpm-to", "rpm-step", "modes"],
            )?;
            let eta = a.number("eta", None)?;
            let from = non_negative_rpm("rpm-from", a.number("rpm-from", None)?)?;
            let to = non_negative_rpm("rpm-to", a.number("rpm-to", None)?)?;
            let step = a.number("rpm-step", None)?;
            if step <= 0.0 {
                return Err(format!("`--rpm-step` must be > 0, got {step}"));
            }
            if to < from {
                return Err(format!(
                    "`--rpm-to` ({to}) must not be below `--rpm-from` ({from})"
                ));
            }
            if (to - from) / step > 1e5 {
                return Err("more than 100000 speeds: use a larger --rpm-step".into());
            }
            let k = a.count("modes", 10)?;
            let model = a.model()?;
            let points = campbell(&model, eta, &speed_range(from, to, step), k)
                .map_err(|e| e.to_string())?;
            out.push_str("lp_rpm,mode,frequency_hz,type,structure,whirl\n");
            for p in &points {
                for (i, m) in p.modes.iter().enumerate() {
                    out.push_str(&format!("{},{},{}\n", p.lp_rpm, i + 1, mode_fields(m)));
                }
            }
        }
        "response" => {
            let a = Args::parse(rest, &["geometry", "lp-rpm", "eta"])?;
            let rpm = non_negative_rpm("lp-rpm", a.number("lp-rpm", None)?)?;
            let eta = a.number("eta", None)?;
            let model = a.model()?;
            let r = unbalance_response(&model, Speeds::from_rpm_ratio(rpm, eta))
                .map_err(|e| e.to_string())?;
            out.push_str("structure,node,z_m,amplitude_m\n");
            for row in r.node_amplitudes(&model) {
                out.push_str(&format!(
                    "{},{},{:.6},{:.6e}\n",
                    row.structure.name(),
                    row.node,
                    row.z,
                    row.amplitude
                ));
            }
            if model.rub.is_some() {
                let (amp, z) = r
                    .rub_relative_amplitude(&model)
                    .map_err(|e| e.to_string())?;
                out.push_str(&format!("rub,1,{z:.6},{amp:.6e}\n"));
            }
        }
        "matrices" => {
            let a = Args::parse(rest, &["out", "geometry", "casing"])?;
            let dir = a
                .values
                .get("out")
                .ok_or_else(|| "`--out` is required".to_string())?;
            let model = a.model()?;
            out.push_str(&write_matrices(&model, Path::new(dir))?);
        }
        "-h" | "--help" | "help" => out.push_str(USAGE),
        other => {
            return Err(format!(
                "unknown command `{other}` (modal, campbell, response or matrices)"
            ));
        }
    }
    Ok(out)
}

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    match run(&argv) {
        Ok(text) => {
            let mut stdout = std::io::stdout().lock();
            // A closed pipe (e.g. `| head`) is not an error of the analysis.
            let _ = stdout.write_all(text.as_bytes());
            let _ = stdout.flush();
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("dual-rotor: error: {}", e.replace('\n', " "));
            ExitCode::from(2)
        }
    }
}
