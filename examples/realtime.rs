//! Real-time factor of the Table 2 case (LP 3000 rev/min, HP = -1.7 x LP, default parameters)
//! through the public `Simulation` API, on one thread, with and without the rub law, each with
//! and without the unbalance's lateral-torsional coupling (`model.unbalance_coupling`).
//!
//! Usage: `realtime [SECONDS] [--steady] [--modes K]` (default 5 s of simulated time, started
//! from rest; `--steady` starts from the linear steady unbalance response instead; `--modes K`
//! also runs the four cases with the reduced model of K fixed-interface modes, `solver.modes`,
//! and reports the full / reduced time per step). `realtime --cascade [--modes K]` instead
//! times the 51-speed cascade of the paper's Fig. 4 (LP 800 to 5800 rev/min in steps of 100,
//! eta = -1.7, 2 s each from the linear steady state, the speeds shared out over two threads),
//! with the full model and, given K, the reduced one. The communication step
//! is 1e-3 s, as an FMU master would call `doStep`; the internal step is the default
//! `solver.step`. The real-time factor is simulated seconds / wall seconds of the `advance`
//! calls (building the model and the first factorisation are timed separately).
//!
//! The four cases advance in turn in blocks of 0.1 s of simulated time (the order rotating),
//! each block timed on its own, so that all see the same machine load and their ratios are
//! fair ones.

use std::error::Error;
use std::time::{Duration, Instant};

use dual_rotor_casing::model::Geometry;
use dual_rotor_casing::sim::{InputValues, SimConfig, Simulation};

/// LP speed of the Table 2 case: 3000 rev/min in rad/s.
const LP_SPEED: f64 = 3000.0 * std::f64::consts::PI / 30.0;
/// HP / LP speed ratio of the Table 2 case.
const ETA: f64 = -1.7;
/// Communication step (s).
const COMM_STEP: f64 = 1e-3;
/// Communication points per timed block.
const BLOCK: usize = 100;

struct Case {
    rub: bool,
    coupled: bool,
    modes: usize,
    sim: Simulation,
    build: Duration,
    wall: Duration,
    comm_in_contact: usize,
    max_normal_force: f64,
}

impl Case {
    fn new(rub: bool, coupled: bool, steady: bool, modes: usize) -> Result<Self, Box<dyn Error>> {
        let mut config = SimConfig::new(Geometry::default_model());
        config.modes = modes;
        config.rub_enabled = rub;
        config.unbalance_coupling = coupled;
        config.start_steady = steady;
        let start = Instant::now();
        let inputs = InputValues::from_geometry(&config.geometry, [LP_SPEED, ETA * LP_SPEED]);
        let sim = Simulation::new(config, 0.0, inputs)?;
        Ok(Case {
            rub,
            coupled,
            modes,
            sim,
            build: start.elapsed(),
            wall: Duration::ZERO,
            comm_in_contact: 0,
            max_normal_force: 0.0,
        })
    }

    /// Advance communication points `k0..k1`, adding their wall time.
    fn advance(&mut self, k0: usize, k1: usize) -> Result<(), Box<dyn Error>> {
        let start = Instant::now();
        for _ in k0..k1 {
            self.sim.advance(COMM_STEP)?;
            let g = self.sim.rub_state();
            self.comm_in_contact += usize::from(g.in_contact);
            self.max_normal_force = self.max_normal_force.max(g.normal_force.abs());
        }
        self.wall += start.elapsed();
        Ok(())
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut seconds = 5.0;
    let mut steady = false;
    let mut modes = None;
    let mut cascade = false;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--steady" => steady = true,
            "--cascade" => cascade = true,
            "--modes" => {
                let k = args.next().unwrap_or_default();
                modes = Some(
                    k.parse::<usize>()
                        .ok()
                        .filter(|&k| k > 0)
                        .ok_or_else(|| format!("--modes needs a number > 0, got `{k}`"))?,
                );
            }
            "-h" | "--help" => {
                println!(
                    "usage: realtime [SECONDS] [--steady] [--modes K] | --cascade [--modes K]"
                );
                return Ok(());
            }
            s => {
                seconds = s
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite() && *v > 0.0)
                    .ok_or_else(|| format!("SECONDS must be a number > 0, got `{s}`"))?;
            }
        }
    }
    if cascade {
        for k in std::iter::once(0).chain(modes) {
            let (wall, contact) = run_cascade(k)?;
            println!(
                "cascade, 51 speeds x 2 s on 2 threads, {}: {wall:.2} s wall, {contact} of \
                 102000 communication points in contact",
                if k == 0 {
                    "full model".to_string()
                } else {
                    format!("solver.modes = {k}")
                }
            );
        }
        return Ok(());
    }
    let mut cases = Vec::new();
    for k in std::iter::once(0).chain(modes) {
        for (rub, coupled) in [(false, false), (true, false), (false, true), (true, true)] {
            cases.push(Case::new(rub, coupled, steady, k)?);
        }
    }
    let step = cases[0].sim.config().step;
    let nsub = cases[0].sim.substeps(COMM_STEP)?;
    let comm_points = ((seconds / COMM_STEP).round() as usize).max(1);
    let simulated = comm_points as f64 * COMM_STEP;
    let internal_steps = comm_points * nsub;

    for (b, k0) in (0..comm_points).step_by(BLOCK).enumerate() {
        let k1 = (k0 + BLOCK).min(comm_points);
        // Rotate which case goes first.
        for j in 0..cases.len() {
            let i = (b + j) % cases.len();
            cases[i].advance(k0, k1)?;
        }
    }

    println!(
        "Table 2 case: LP {LP_SPEED:.3} rad/s, HP {:.3} rad/s, {simulated} s simulated from {}, \
         communication step {COMM_STEP} s, internal step {step} s, one thread",
        ETA * LP_SPEED,
        if steady { "the steady state" } else { "rest" },
    );
    println!(
        "case                        build_s    wall_s  rt_factor     steps  us_per_step   contact_%   max_normal_N"
    );
    for c in &cases {
        let wall = c.wall.as_secs_f64();
        println!(
            "{:<25} {:>9.4} {:>9.3} {:>10.2} {:>9} {:>12.3} {:>11.1} {:>14.3}",
            format!(
                "{}{}{}",
                if c.rub { "rub" } else { "no-rub" },
                if c.coupled { "/coupled" } else { "" },
                if c.modes > 0 {
                    format!(" modes={}", c.modes)
                } else {
                    String::new()
                }
            ),
            c.build.as_secs_f64(),
            wall,
            simulated / wall,
            internal_steps,
            wall / internal_steps as f64 * 1e6,
            100.0 * c.comm_in_contact as f64 / comm_points as f64,
            c.max_normal_force,
        );
    }
    let w = |i: usize| cases[i].wall.as_secs_f64();
    println!(
        "rub / no-rub time per internal step: {:.3} uncoupled, {:.3} coupled",
        w(1) / w(0),
        w(3) / w(2)
    );
    println!(
        "coupled / uncoupled time per internal step: {:.3} no-rub, {:.3} rub",
        w(2) / w(0),
        w(3) / w(1)
    );
    if modes.is_some() {
        let names = ["no-rub", "rub", "no-rub/coupled", "rub/coupled"];
        for (i, name) in names.iter().enumerate() {
            println!(
                "full / reduced time per internal step, {name}: {:.3}",
                w(i) / w(i + 4)
            );
        }
    }
    println!(
        "(contact_% is the share of communication points in contact; the cases ran in turn, \
         in blocks of {BLOCK} communication steps)"
    );
    Ok(())
}

/// The cascade with `modes` (0: the full model): wall time (s) and communication points in
/// contact.
fn run_cascade(modes: usize) -> Result<(f64, usize), String> {
    let start = Instant::now();
    let rpm: Vec<f64> = (0..51).map(|i| 800.0 + 100.0 * f64::from(i)).collect();
    let threads: Vec<_> = (0..2)
        .map(|t| {
            let mine: Vec<f64> = rpm.iter().copied().skip(t).step_by(2).collect();
            std::thread::spawn(move || -> Result<usize, String> {
                let mut contact = 0;
                for r in mine {
                    let mut config = SimConfig::new(Geometry::default_model());
                    config.modes = modes;
                    config.start_steady = true;
                    let w = r * std::f64::consts::PI / 30.0;
                    let inputs = InputValues::from_geometry(&config.geometry, [w, ETA * w]);
                    let mut sim =
                        Simulation::new(config, 0.0, inputs).map_err(|e| e.to_string())?;
                    for _ in 0..2000 {
                        sim.advance(COMM_STEP).map_err(|e| e.to_string())?;
                        contact += usize::from(sim.rub_state().in_contact);
                    }
                }
                Ok(contact)
            })
        })
        .collect();
    let mut contact = 0;
    for t in threads {
        contact += t
            .join()
            .map_err(|_| "a cascade thread panicked".to_string())??;
    }
    Ok((start.elapsed().as_secs_f64(), contact))
}
