//! `pack-fmu`: packs the FMI 2.0 Co-Simulation FMU `DualRotorCasing.fmu`.
//!
//! ```text
//! pack-fmu --lib PATH_TO_SO [--win64 PATH_TO_DLL] --out PATH.fmu
//! ```
//! The archive holds `modelDescription.xml` (rendered by `build.rs` from the variable table),
//! `binaries/linux64/DualRotorCasing.so` (the given shared library), with `--win64`
//! `binaries/win64/DualRotorCasing.dll` (the given Windows DLL), the default geometry under
//! `resources/`, a short `documentation/index.html` and, under `extra/cross-check/`, the FMI
//! cross-check files of the Table 2 case (`data/cross-check/`, written by
//! `scripts/cross_check.py`). Deflate, forward slashes, fixed
//! timestamps, so the same inputs give the same bytes. Errors: one line on stderr, exit 2.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use dual_rotor_casing::model::geometry::{DEFAULT_GEOMETRY_JSON, ENGINE_SCALE_GEOMETRY_JSON};
use dual_rotor_casing::vars::limits::DEFAULT_STEP;
use dual_rotor_casing::vars::spec::{DEFAULT_STOP_TIME, START_SPEEDS};
use dual_rotor_casing::vars::table::{Causality, Type, VarSpec};
use dual_rotor_casing::vars::{GUID, MODEL_DESCRIPTION, MODEL_IDENTIFIER};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The FMI cross-check files of the Table 2 case, packed as `extra/cross-check/<name>`.
const CROSS_CHECK: [(&str, &[u8]); 4] = [
    (
        "DualRotorCasing_in.csv",
        include_bytes!("../../data/cross-check/DualRotorCasing_in.csv"),
    ),
    (
        "DualRotorCasing_ref.csv",
        include_bytes!("../../data/cross-check/DualRotorCasing_ref.csv"),
    ),
    (
        "DualRotorCasing_ref.opt",
        include_bytes!("../../data/cross-check/DualRotorCasing_ref.opt"),
    ),
    (
        "DualRotorCasing_cc.opt",
        include_bytes!("../../data/cross-check/DualRotorCasing_cc.opt"),
    ),
];

const USAGE: &str = "usage: pack-fmu --lib PATH_TO_SO [--win64 PATH_TO_DLL] --out PATH.fmu";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--help" || a == "-h") {
        println!("{USAGE}");
        return ExitCode::SUCCESS;
    }
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("pack-fmu: {e}");
            ExitCode::from(2)
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let Args { lib, win64, out } = parse_args(args)?;
    let so = std::fs::read(&lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))?;
    if !so.starts_with(b"\x7fELF") {
        return Err(format!("{} is not an ELF shared library", lib.display()));
    }
    let dll = match &win64 {
        None => None,
        Some(p) => {
            let b = std::fs::read(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            // A PE image starts with the DOS header's "MZ".
            if !b.starts_with(b"MZ") {
                return Err(format!("{} is not a Windows DLL", p.display()));
            }
            Some(b)
        }
    };
    let bytes = pack(&so, dll.as_deref()).map_err(|e| format!("cannot build the archive: {e}"))?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    // Write beside the target and rename, so a failed run leaves no half-written FMU.
    let tmp = out.with_extension("fmu.part");
    std::fs::write(&tmp, &bytes).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    Ok(())
}

/// The command line: the libraries to pack and the archive to write.
struct Args {
    lib: PathBuf,
    win64: Option<PathBuf>,
    out: PathBuf,
}

fn parse_args(args: &[String]) -> Result<Args, String> {
    let (mut lib, mut win64, mut out) = (None, None, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let slot = match a.as_str() {
            "--lib" => &mut lib,
            "--win64" => &mut win64,
            "--out" => &mut out,
            _ => return Err(format!("unknown argument `{a}` ({USAGE})")),
        };
        let v = it.next().ok_or_else(|| format!("`{a}` needs a value"))?;
        if slot.replace(PathBuf::from(v)).is_some() {
            return Err(format!("`{a}` given twice"));
        }
    }
    match (lib, out) {
        (Some(lib), Some(out)) => Ok(Args { lib, win64, out }),
        _ => Err(format!("--lib and --out are required ({USAGE})")),
    }
}

fn pack(so: &[u8], dll: Option<&[u8]>) -> zip::result::ZipResult<Vec<u8>> {
    let mut zip = ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let file = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    let so_name = format!("binaries/linux64/{MODEL_IDENTIFIER}.so");
    let doc = documentation();
    let entries: [(&str, &[u8], u32); 5] = [
        ("modelDescription.xml", MODEL_DESCRIPTION.as_bytes(), 0o644),
        (&so_name, so, 0o755),
        (
            "resources/default-geometry.json",
            DEFAULT_GEOMETRY_JSON.as_bytes(),
            0o644,
        ),
        (
            "resources/engine-scale-geometry.json",
            ENGINE_SCALE_GEOMETRY_JSON.as_bytes(),
            0o644,
        ),
        ("documentation/index.html", doc.as_bytes(), 0o644),
    ];
    let dll_name = format!("binaries/win64/{MODEL_IDENTIFIER}.dll");
    let dll_entry = dll.map(|d| (dll_name.as_str(), d, 0o755));
    for (name, data, mode) in entries.into_iter().chain(dll_entry) {
        zip.start_file(name, file.unix_permissions(mode))?;
        zip.write_all(data)?;
    }
    for (name, data) in CROSS_CHECK {
        zip.start_file(
            format!("extra/cross-check/{name}"),
            file.unix_permissions(0o644),
        )?;
        zip.write_all(data)?;
    }
    Ok(zip.finish()?.into_inner())
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn type_name(v: &VarSpec) -> &'static str {
    match v.ty {
        Type::Real => "Real",
        Type::Integer => "Integer",
        Type::Boolean => "Boolean",
        Type::String => "String",
        Type::Enumeration(e) => e,
    }
}

fn rows(vars: &[&VarSpec]) -> String {
    let mut s = String::new();
    for v in vars {
        let unit = match (v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{u} (shown in {d})"),
            (Some(u), None) => u.to_string(),
            _ => String::new(),
        };
        s += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&v.name),
            type_name(v),
            esc(&unit),
            esc(&v.description)
        );
    }
    s
}

/// A short static page built from the variable table: no scripts, no external links.
fn documentation() -> String {
    let vars = dual_rotor_casing::vars::variables();
    let inputs: Vec<&VarSpec> = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    let params: Vec<&VarSpec> = vars
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .collect();
    let scalar_outputs: Vec<&VarSpec> = vars
        .iter()
        .filter(|v| v.causality == Causality::Output && !v.name.contains('['))
        .collect();
    let n_out = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>DualRotorCasing FMU</title>
<style>body {{ font-family: sans-serif; max-width: 60em; margin: 2em auto; }} td, th {{ border-bottom: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }} table {{ border-collapse: collapse; }}</style>
</head>
<body>
<h1>DualRotorCasing</h1>
<p>An FMI 2.0 Co-Simulation FMU of the rub-impact dynamics of a dual-rotor aero-engine: a low-pressure
and a high-pressure rotor (Timoshenko beams carrying rigid discs) on bearings, inside a flexible
casing, with a rub law (penalty contact and Coulomb friction) between disc 1 and the casing. The
FMU integrates the equations of motion with an implicit (HHT / Newmark) method, sub-stepping each
communication step. GUID <code>{guid}</code>.</p>
<p>The structure is read from a geometry file: by default <code>resources/default-geometry.json</code>,
the paper-fit design, which reproduces the paper's speed-dependent rub study (a light rotor with thin
walls). <code>model.geometry</code> = <code>engine-scale-geometry.json</code> selects the second shipped
geometry, <code>resources/engine-scale-geometry.json</code>: plausible engine-scale sections and masses,
for system-level engine models; it matches Table 1 too but rubs only near 3000 rev/min. Set
<code>model.geometry</code> to an absolute path to use another file (its node and disc counts must match
the interface). Units are SI.</p>
<h2>A first simulation</h2>
<p>The inputs start at the paper's Table 2 case: <code>lp.speed</code> = {lp:.4} rad/s (3000 rev/min)
and <code>hp.speed</code> = {hp:.4} rad/s (-1.7 times the LP speed, counter-rotating). Simulating with
every default and no input, the DefaultExperiment ({stop} s from rest, communication step {step} s)
shows the rub: disc 1 first touches the casing at about 0.025 s, and after a transient of about
0.4 s it stays in full annular rub (<code>rub.contact</code> true at every step). A master that
sets the speeds (and the other inputs) is unaffected by these start values.</p>
<h2>Cross-check files</h2>
<p><code>extra/cross-check/</code> holds the Table 2 case in the layout of the FMI cross-check
rules, so that any importer can compare its results with ours: <code>DualRotorCasing_in.csv</code>
(the inputs), <code>DualRotorCasing_ref.csv</code> (the reference outputs, simulated through this
archive with FMPy) and the options <code>DualRotorCasing_ref.opt</code> (with a copy named
<code>DualRotorCasing_cc.opt</code>): StartTime, StopTime, StepSize, RelTol.</p>
<h2>Inputs</h2>
<table>
<tr><th>name</th><th>type</th><th>unit</th><th>description</th></tr>
{inputs}</table>
<h2>Parameters</h2>
<p>Tunable parameters (the rub law) may be changed between communication steps; fixed ones only
before initialization.</p>
<table>
<tr><th>name</th><th>type</th><th>unit</th><th>description</th></tr>
{params}</table>
<h2>Outputs</h2>
<p>{n_out} outputs. Per node and disc: <code>lp.node[i].ux|uy|rz</code>, <code>hp.node[i].ux|uy|rz</code>,
<code>casing.node[i].ux|uy|ax|ay</code>, <code>disc[k].ux|uy|rz</code>, and <code>bearing[j].fx|fy</code>.
The others:</p>
<table>
<tr><th>name</th><th>type</th><th>unit</th><th>description</th></tr>
{outputs}</table>
<p>See <code>modelDescription.xml</code> for the complete list with value references.</p>
</body>
</html>
"#,
        guid = esc(GUID),
        lp = START_SPEEDS[0],
        hp = START_SPEEDS[1],
        stop = DEFAULT_STOP_TIME,
        step = DEFAULT_STEP,
        inputs = rows(&inputs),
        params = rows(&params),
        outputs = rows(&scalar_outputs),
    )
}
