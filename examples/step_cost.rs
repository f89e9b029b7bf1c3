//! One case of the Table 2 benchmark on its own, for profilers and instruction counters (which
//! cannot tell the cases of `examples/realtime.rs` apart): LP 3000 rev/min, HP = -1.7 x LP,
//! default parameters, from the linear steady unbalance response, communication step 1e-3 s,
//! default internal step.
//!
//! Usage: `step_cost [--modes K] [--rub] [--coupled] [SECONDS]` (default 1 s of simulated time,
//! the full model, rub and coupling off). Prints the internal steps taken and their wall time
//! per step; `scripts/step-instructions` runs it under callgrind to count instructions per
//! internal step, a measure that does not depend on the machine's load.

use std::error::Error;
use std::time::Instant;

use dual_rotor_casing::model::Geometry;
use dual_rotor_casing::sim::{InputValues, SimConfig, Simulation};

/// LP speed of the Table 2 case: 3000 rev/min in rad/s.
const LP_SPEED: f64 = 3000.0 * std::f64::consts::PI / 30.0;
/// HP / LP speed ratio of the Table 2 case.
const ETA: f64 = -1.7;
/// Communication step (s).
const COMM_STEP: f64 = 1e-3;

fn main() -> Result<(), Box<dyn Error>> {
    let mut config = SimConfig::new(Geometry::default_model());
    config.rub_enabled = false;
    config.unbalance_coupling = false;
    config.start_steady = true;
    let mut seconds = 1.0;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--rub" => config.rub_enabled = true,
            "--coupled" => config.unbalance_coupling = true,
            "--modes" => {
                let k = args.next().unwrap_or_default();
                config.modes = k
                    .parse()
                    .map_err(|_| format!("--modes needs a number, got `{k}`"))?;
            }
            s => {
                seconds = s.parse::<f64>().ok().filter(|t| *t > 0.0).ok_or_else(|| {
                    format!("usage: step_cost [--modes K] [--rub] [--coupled] [SECONDS]; got `{s}`")
                })?;
            }
        }
    }
    let inputs = InputValues::from_geometry(&config.geometry, [LP_SPEED, ETA * LP_SPEED]);
    let mut sim = Simulation::new(config, 0.0, inputs)?;
    let points = (seconds / COMM_STEP).round() as usize;
    let substeps = sim.substeps(COMM_STEP)?;
    let start = Instant::now();
    for _ in 0..points {
        sim.advance(COMM_STEP)?;
    }
    let wall = start.elapsed().as_secs_f64();
    let steps = points * substeps;
    println!("steps {steps} us_per_step {:.3}", wall * 1e6 / steps as f64);
    Ok(())
}
