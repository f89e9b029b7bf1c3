//! A safe FMU instance and its lifecycle: the state machine's state, the parameter store, the
//! simulation, the logger. The `extern "C"` layer converts pointers and calls these methods;
//! what a value means and when it may be set is [`crate::vars::params`]'s business.
//!
//! One owner for every value ([`Stage`]): before `fmi2ExitInitializationMode` the parameter
//! store owns all of them and a simulation is only a cache built from it; from then on the
//! simulation owns time, the inputs and their rates, and the tunable rub settings, and the
//! store keeps the fixed parameters.

use super::errors::{CallError, Failure, Now, Refused};
use super::ffi::Fmi2Status;
use super::fsm::{Api, Fsm, Outcome};
use super::logger::Logger;
use crate::sim::{self, SimError, Simulation};
use crate::vars::access;
use crate::vars::config::{Fallback, Resources};
use crate::vars::params::{self, Params, Phase};
use crate::vars::table::{Input, Var};
use crate::vars::{Value, spec_of};

/// Who owns time, inputs and rub settings.
pub(super) enum Stage {
    /// Instantiated or in initialization mode: the parameter store owns every value; `cache`
    /// is a simulation built from it to answer output gets, dropped when a value changes.
    Setup { cache: Option<Simulation> },
    /// From `fmi2ExitInitializationMode` on: the simulation owns time, inputs and rub
    /// settings.
    Started(Simulation),
}

pub struct Instance {
    pub logger: Logger,
    /// Changed only by [`Self::transition`].
    fsm: Fsm,
    /// The parameters and inputs; before the start, every value.
    pub(super) params: Params,
    resources: Resources,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) stage: Stage,
}

impl Instance {
    pub fn new(logger: Logger, resources: Resources) -> Self {
        Self {
            logger,
            fsm: Fsm::Instantiated,
            params: Params::new(),
            resources,
            start_time: 0.0,
            stop_time: None,
            stage: Stage::Setup { cache: None },
        }
    }

    /// The state of the FMI state machine.
    pub fn fsm(&self) -> Fsm {
        self.fsm
    }

    /// Move the state machine on after a call of `api` that ended with `outcome`: the one
    /// place where the state changes (see [`super::fsm::next`]).
    pub fn transition(&mut self, api: Api, outcome: Outcome) {
        self.fsm = super::fsm::next(self.fsm, api, outcome);
    }

    /// The time of the last completed step: the simulation's time once it runs.
    pub fn last_successful_time(&self) -> f64 {
        match &self.stage {
            Stage::Setup { .. } => self.start_time,
            Stage::Started(sim) => sim.time(),
        }
    }

    /// Back to the values right after instantiation.
    pub fn reset(&mut self) {
        self.params = Params::new();
        self.start_time = 0.0;
        self.stop_time = None;
        self.stage = Stage::Setup { cache: None };
    }

    /// Set one variable: in the store before the start, in the simulation after it.
    pub fn set(&mut self, vr: u32, v: Value) -> Result<(), Failure> {
        let s = params::spec(vr)?;
        match &mut self.stage {
            Stage::Setup { cache } => {
                self.params.set(s, v, Phase::Configuring)?;
                *cache = None;
            }
            Stage::Started(sim) => {
                params::validate(s, &v)?;
                params::settable(s, Phase::Stepping)?;
                match s.var {
                    Var::Input(i) => access::set_input(sim, i, &v)?,
                    Var::Tunable(t) => access::set_tunable(sim, t, &v)?,
                    // Not settable while stepping: refused above.
                    Var::Fixed(_) | Var::Output(_) => {}
                }
            }
        }
        Ok(())
    }

    /// fmi2SetRealInputDerivatives for one input (order 1 only).
    pub fn set_input_derivative(&mut self, vr: u32, order: i32, rate: f64) -> Result<(), Failure> {
        let s = params::spec(vr)?;
        match &mut self.stage {
            Stage::Setup { cache } => {
                self.params.set_rate(s, order, rate)?;
                *cache = None;
            }
            Stage::Started(sim) => {
                let input = params::check_rate(s, order, rate)?;
                access::set_rate(sim, input, rate)?;
            }
        }
        Ok(())
    }

    /// Get one variable.
    pub fn get(&mut self, vr: u32) -> Result<Value, Failure> {
        let s = params::spec(vr)?;
        Ok(match (s.var, &self.stage) {
            (Var::Input(i), Stage::Started(sim)) => access::input(sim, i),
            (Var::Tunable(t), Stage::Started(sim)) => access::tunable(sim, t),
            (Var::Input(_) | Var::Tunable(_), Stage::Setup { .. }) | (Var::Fixed(_), _) => {
                self.params.value(s.var).clone()
            }
            (Var::Output(o), _) => access::output(self.simulation()?, o),
        })
    }

    /// The simulation: the running one, or before the start a cache built from the store.
    pub fn simulation(&mut self) -> Result<&mut Simulation, Failure> {
        if let Stage::Setup { cache: None } = self.stage {
            let sim = self.build()?;
            self.stage = Stage::Setup { cache: Some(sim) };
        }
        match &mut self.stage {
            Stage::Setup { cache: Some(sim) } | Stage::Started(sim) => Ok(sim),
            Stage::Setup { cache: None } => Err(Failure::Sim(SimError::BadState(
                "no simulation was built".into(),
            ))),
        }
    }

    /// A new simulation from the store, at the start time. Falling back to the bundled
    /// geometry is logged as a warning.
    pub(super) fn build(&self) -> Result<Simulation, Failure> {
        let logger = &self.logger;
        let mut warn =
            |f: Fallback| logger.log(Fmi2Status::Warning, "logStatusWarning", &f.to_string());
        Ok(self
            .params
            .build(&self.resources, self.start_time, &mut warn)?)
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Failure> {
        if !start.is_finite() {
            return Err(CallError::StartTime { start }.into());
        }
        if let Some(s) = stop
            && !(s.is_finite() && s >= start)
        {
            return Err(CallError::StopTime { start, stop: s }.into());
        }
        self.start_time = start;
        self.stop_time = stop;
        self.stage = Stage::Setup { cache: None };
        Ok(())
    }

    /// fmi2ExitInitializationMode: the simulation owns time, inputs and rub settings from now.
    pub fn exit_initialization(&mut self) -> Result<(), Failure> {
        let sim = match std::mem::replace(&mut self.stage, Stage::Setup { cache: None }) {
            Stage::Setup { cache: Some(sim) } | Stage::Started(sim) => sim,
            Stage::Setup { cache: None } => self.build()?,
        };
        self.stage = Stage::Started(sim);
        Ok(())
    }

    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<(), Failure> {
        if !(h.is_finite() && h > 0.0) {
            return Err(CallError::StepSize { h }.into());
        }
        let Stage::Started(sim) = &mut self.stage else {
            return Err(Failure::Sim(SimError::BadState(
                "fmi2DoStep before the simulation started".into(),
            )));
        };
        let from = sim.time();
        if !tc.is_finite() || (tc - from).abs() > 1e-9 * from.abs().max(1.0) {
            return Err(CallError::NotContiguous { tc, time: from }.into());
        }
        let t1 = from + h;
        if let Some(stop) = self.stop_time
            && t1 > stop + 1e-9 * stop.abs().max(1.0)
        {
            return Err(CallError::PastStop { t1, stop }.into());
        }
        if t1 == from {
            return Err(CallError::BelowResolution { h, t: from }.into());
        }
        if sim.is_short(h) && self.logger.enabled(Fmi2Status::Ok, "logEvents") {
            self.logger.log(
                Fmi2Status::Ok,
                "logEvents",
                &format!(
                    "a communication step of {h:e} s is shorter than {:e} of `solver.step`: \
                     time moves on to {} s with the state held, not integrated",
                    sim::SHORT_STEP_FRACTION,
                    sim::time(t1)
                ),
            );
        }
        let was_in_contact = sim.rub_state().in_contact;
        match sim.advance(h) {
            Ok(()) => {
                let now = sim.rub_state().in_contact;
                if now != was_in_contact && self.logger.enabled(Fmi2Status::Ok, "logEvents") {
                    let what = if now {
                        "contact onset"
                    } else {
                        "contact release"
                    };
                    self.logger.log(
                        Fmi2Status::Ok,
                        "logEvents",
                        &format!("{what} by t = {} s", sim::time(sim.time())),
                    );
                }
                Ok(())
            }
            // Refused before anything changed: the call is an error, not a discarded step.
            Err(e @ SimError::TooManySubsteps { .. }) => Err(Failure::Sim(e)),
            Err(error) => Err(Failure::Refused(Box::new(Refused {
                from,
                h,
                at: sim.time(),
                error,
                now: now(sim),
            }))),
        }
    }
}

/// The values behind a refused step.
fn now(sim: &Simulation) -> Now {
    let inputs = sim.inputs();
    let (k, u) = inputs
        .unbalance
        .iter()
        .copied()
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |m, x| if x.1 > m.1 { x } else { m });
    let name = spec_of(Var::Input(Input::Unbalance(k))).map_or("", |s| s.name.as_str());
    Now {
        speeds: inputs.speed,
        speed_rates: inputs.speed_rate,
        largest_unbalance: (name.to_string(), u),
        step: sim.config().step,
        rub_stiffness: sim.rub_settings().law.stiffness,
    }
}
