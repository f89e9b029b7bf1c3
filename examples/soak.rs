//! Soak test through the C API: the Table 2 case (LP 3000 rev/min, eta = HP/LP = -1.7, rub on,
//! from the linear steady state) for a long simulated time in two instances stepped side by
//! side with 1 ms communication steps. Instance A saves and restores its FMU state every
//! `--save-every` seconds of simulated time (get, serialize, free, deserialize, set, free);
//! instance B runs uninterrupted. The two must agree bit for bit: disc 1's displacement and
//! the normal rub force after every step, every Real variable every 10 steps. The process's
//! resident memory (VmRSS) is recorded as it goes.
//!
//! ```sh
//! cargo run --release --example soak -- [--seconds 3600] [--save-every 10] [--report-every 60]
//! ```
//!
//! Prints one line per report interval (simulated time, wall time, VmRSS, contact fraction) and
//! a summary; exits with 1 if the instances differ, a step fails, or VmRSS grows by more than
//! `--max-growth-kib` (default 4096) between the first report and the end.

use std::ffi::CString;
use std::time::Instant;

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::*;
use dual_rotor_casing::vars::variables;
use dual_rotor_casing::vars::{GUID, Type};

const H: f64 = 1e-3;

struct Args {
    seconds: f64,
    save_every: f64,
    report_every: f64,
    max_growth_kib: u64,
}

fn args() -> Result<Args, String> {
    let mut a = Args {
        seconds: 3600.0,
        save_every: 10.0,
        report_every: 60.0,
        max_growth_kib: 4096,
    };
    let mut it = std::env::args().skip(1);
    while let Some(k) = it.next() {
        let v = it.next().ok_or(format!("{k} needs a value"))?;
        let num = |v: &str| v.parse::<f64>().map_err(|e| format!("{k} {v}: {e}"));
        match k.as_str() {
            "--seconds" => a.seconds = num(&v)?,
            "--save-every" => a.save_every = num(&v)?,
            "--report-every" => a.report_every = num(&v)?,
            "--max-growth-kib" => a.max_growth_kib = num(&v)? as u64,
            _ => return Err(format!("unknown argument {k}")),
        }
    }
    if !(a.seconds > 0.0 && a.save_every > 0.0 && a.report_every > 0.0) {
        return Err("--seconds, --save-every and --report-every must be > 0".into());
    }
    Ok(a)
}

/// VmRSS of this process (kiB).
fn rss_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("a VmRSS line")
}

fn vr(name: &str) -> u32 {
    variables()
        .iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

fn ok(what: &str, s: Fmi2Status) {
    assert_eq!(s, Fmi2Status::Ok, "{what}");
}

/// An initialised instance of the Table 2 case.
fn table2(name: &str) -> Fmi2Component {
    let cb = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let name = CString::new(name).unwrap();
    let guid = CString::new(GUID).unwrap();
    let w = 3000.0 * std::f64::consts::PI / 30.0;
    // SAFETY: valid strings, callbacks and arrays.
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            FMI2_COSIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        let speeds = [vr("lp.speed"), vr("hp.speed")];
        ok(
            "speeds",
            fmi2SetReal(c, speeds.as_ptr(), 2, [w, -1.7 * w].as_ptr()),
        );
        let flags = [vr("solver.start_steady"), vr("rub.enabled")];
        ok(
            "flags",
            fmi2SetBoolean(c, flags.as_ptr(), 2, [FMI2_TRUE, FMI2_TRUE].as_ptr()),
        );
        ok("setup", fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
        ok("enter", fmi2EnterInitializationMode(c));
        ok("exit", fmi2ExitInitializationMode(c));
        c
    }
}

/// Get, serialize, free, deserialize, set and free the state of `c`; the serialized size.
fn save_and_restore(c: Fmi2Component) -> usize {
    let mut st: Fmi2FmuState = std::ptr::null_mut();
    let mut n = 0;
    // SAFETY: a live component and valid out-pointers.
    unsafe {
        ok("get state", fmi2GetFMUstate(c, &mut st));
        ok("size", fmi2SerializedFMUstateSize(c, st, &mut n));
        let mut bytes = vec![0u8; n];
        ok(
            "serialize",
            fmi2SerializeFMUstate(c, st, bytes.as_mut_ptr().cast(), n),
        );
        ok("free state", fmi2FreeFMUstate(c, &mut st));
        let mut back: Fmi2FmuState = std::ptr::null_mut();
        ok(
            "deserialize",
            fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), n, &mut back),
        );
        ok("set state", fmi2SetFMUstate(c, back));
        ok("free state", fmi2FreeFMUstate(c, &mut back));
    }
    n
}

fn get(c: Fmi2Component, vrs: &[u32], out: &mut [f64]) {
    // SAFETY: arrays of equal length.
    ok("get", unsafe {
        fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
    });
}

fn main() {
    let a = match args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("soak: {e}");
            std::process::exit(2);
        }
    };
    let all: Vec<u32> = variables()
        .iter()
        .filter(|s| s.ty == Type::Real)
        .map(|s| s.vr)
        .collect();
    let key = [vr("disc[1].ux"), vr("rub.normal_force")];
    let contact = vr("rub.contact");
    let ca = table2("restored");
    let cb = table2("uninterrupted");
    let steps = (a.seconds / H).round() as u64;
    let save_steps = ((a.save_every / H).round() as u64).max(1);
    let report_steps = ((a.report_every / H).round() as u64).max(1);
    let (mut ya, mut yb) = (vec![0.0; all.len()], vec![0.0; all.len()]);
    let (mut ka, mut kb) = ([0.0; 2], [0.0; 2]);
    let mut mismatches = 0u64;
    let mut first_mismatch = None;
    let mut contact_steps = 0u64;
    let mut period_contact = 0u64;
    let mut max_force: f64 = 0.0;
    let mut restores = 0u64;
    let mut state_bytes = 0;
    let start = Instant::now();
    let rss0 = rss_kib();
    let mut rss_first = None;
    let mut rss_max = rss0;
    println!(
        "soak: {} s simulated, 1 ms steps, A saves and restores every {} s; VmRSS at start {rss0} kiB",
        a.seconds, a.save_every
    );
    println!("sim_time_s,wall_s,vmrss_kib,contact_fraction");
    for k in 1..=steps {
        let t = (k - 1) as f64 * H;
        // SAFETY: live components.
        let (sa, sb) = unsafe { (fmi2DoStep(ca, t, H, 0), fmi2DoStep(cb, t, H, 0)) };
        if sa != Fmi2Status::Ok || sb != Fmi2Status::Ok {
            eprintln!("soak: step at t = {t} s returned {sa:?} (A) and {sb:?} (B)");
            std::process::exit(1);
        }
        get(ca, &key, &mut ka);
        get(cb, &key, &mut kb);
        let mut same = ka.iter().zip(&kb).all(|(x, y)| x.to_bits() == y.to_bits());
        if k % 10 == 0 {
            get(ca, &all, &mut ya);
            get(cb, &all, &mut yb);
            same &= ya.iter().zip(&yb).all(|(x, y)| x.to_bits() == y.to_bits());
        }
        if !same {
            mismatches += 1;
            first_mismatch.get_or_insert(k as f64 * H);
        }
        let mut touching = FMI2_FALSE;
        // SAFETY: one value reference, one value.
        ok("contact", unsafe {
            fmi2GetBoolean(ca, &contact, 1, &mut touching)
        });
        if touching != FMI2_FALSE {
            contact_steps += 1;
            period_contact += 1;
        }
        max_force = max_force.max(ka[1]);
        if k % save_steps == 0 {
            state_bytes = save_and_restore(ca);
            restores += 1;
        }
        if k % report_steps == 0 || k == steps {
            let rss = rss_kib();
            rss_max = rss_max.max(rss);
            rss_first.get_or_insert(rss);
            let n = if k % report_steps == 0 {
                report_steps
            } else {
                k % report_steps
            };
            println!(
                "{:.1},{:.1},{rss},{:.4}",
                k as f64 * H,
                start.elapsed().as_secs_f64(),
                period_contact as f64 / n as f64
            );
            period_contact = 0;
        }
    }
    let rss_end = rss_kib();
    let first = rss_first.unwrap_or(rss_end);
    let growth = rss_end.saturating_sub(first);
    let wall = start.elapsed().as_secs_f64();
    // SAFETY: components from fmi2Instantiate, freed once.
    unsafe {
        fmi2FreeInstance(ca);
        fmi2FreeInstance(cb);
    }
    println!(
        "soak: {:.0} s simulated in {wall:.0} s wall ({:.1}x real time for both instances), \
         {restores} save/restore cycles of {state_bytes} bytes",
        a.seconds,
        a.seconds / wall
    );
    println!(
        "soak: disc 1 in contact in {:.2} % of the steps, peak normal force {max_force:.1} N",
        100.0 * contact_steps as f64 / steps as f64
    );
    println!(
        "soak: VmRSS {rss0} kiB at start, {first} kiB at the first report, {rss_end} kiB at the end, \
         peak {rss_max} kiB; growth after the first report {growth} kiB"
    );
    match first_mismatch {
        None => println!("soak: A and B agree bit for bit at every compared step"),
        Some(t) => println!("soak: A and B differ at {mismatches} steps, first at t = {t} s"),
    }
    if mismatches > 0 || growth > a.max_growth_kib {
        std::process::exit(1);
    }
}
