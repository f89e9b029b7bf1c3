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

use std::time::Instant;

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::fmi2GetBoolean;
use dual_rotor_casing::fmi2::harness::{Fmu, reals, vr};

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

/// An initialised instance of the Table 2 case, without a logger.
fn table2(name: &str) -> Fmu {
    let f = Fmu::quiet(name).with_table2_speeds();
    for flag in ["solver.start_steady", "rub.enabled"] {
        assert_eq!(f.set_bool(flag, true), Fmi2Status::Ok, "{flag}");
    }
    f.init(0.0, None);
    f
}

/// Get, serialize, free, deserialize, set and free the state of `f`; the serialized size.
fn save_and_restore(f: &Fmu) -> usize {
    let bytes = f.state_bytes();
    f.restore_bytes(&bytes);
    bytes.len()
}

fn main() {
    let a = match args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("soak: {e}");
            std::process::exit(2);
        }
    };
    let all = reals();
    let key = [vr("disc[1].ux"), vr("rub.normal_force")];
    let contact = vr("rub.contact");
    let fa = table2("restored");
    let fb = table2("uninterrupted");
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
        let (sa, sb) = (fa.step(t, H), fb.step(t, H));
        if sa != Fmi2Status::Ok || sb != Fmi2Status::Ok {
            eprintln!("soak: step at t = {t} s returned {sa:?} (A) and {sb:?} (B)");
            std::process::exit(1);
        }
        fa.get_into(&key, &mut ka);
        fb.get_into(&key, &mut kb);
        let mut same = ka.iter().zip(&kb).all(|(x, y)| x.to_bits() == y.to_bits());
        if k % 10 == 0 {
            fa.get_into(&all, &mut ya);
            fb.get_into(&all, &mut yb);
            same &= ya.iter().zip(&yb).all(|(x, y)| x.to_bits() == y.to_bits());
        }
        if !same {
            mismatches += 1;
            first_mismatch.get_or_insert(k as f64 * H);
        }
        let mut touching = FMI2_FALSE;
        // SAFETY: a live component, one value reference, one value.
        let st = unsafe { fmi2GetBoolean(fa.c, &contact, 1, &mut touching) };
        assert_eq!(st, Fmi2Status::Ok, "contact");
        if touching != FMI2_FALSE {
            contact_steps += 1;
            period_contact += 1;
        }
        max_force = max_force.max(ka[1]);
        if k % save_steps == 0 {
            state_bytes = save_and_restore(&fa);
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
    drop((fa, fb));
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
