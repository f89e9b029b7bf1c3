//! A safe FMU instance and its lifecycle: the state machine's state, the parameter store, the
//! simulation, the logger. The `extern "C"` layer converts pointers and calls these methods;
//! what a value means and when it may be set is [`crate::vars::params`]'s business.

use super::errors::{CallError, Failure, Now, Refused};
use super::ffi::Fmi2Status;
use super::fsm::{Api, Fsm, Outcome};
use super::logger::Logger;
use crate::sim::{self, SimError, Simulation};
use crate::vars::access;
use crate::vars::config::Resources;
use crate::vars::params::{self, Params, Phase};
use crate::vars::table::{DISCS, Fixed, Input, Tunable, Var};
use crate::vars::{Value, spec_of};

pub struct Instance {
    pub logger: Logger,
    /// Changed only by [`Self::transition`].
    fsm: Fsm,
    /// The values of the parameters and inputs; the simulation is built from them.
    pub(super) params: Params,
    resources: Resources,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) time: f64,
    pub(super) sim: Option<Simulation>,
    /// The simulation must be rebuilt from the parameters before it is used.
    pub(super) dirty: bool,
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
            time: 0.0,
            sim: None,
            dirty: true,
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

    /// The time of the last completed communication step (or internal step, after a refused
    /// one).
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }

    /// Back to the values right after instantiation.
    pub fn reset(&mut self) {
        self.params = Params::new();
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.sim = None;
        self.dirty = true;
    }

    fn phase(&self) -> Phase {
        match self.fsm {
            Fsm::Instantiated | Fsm::InitializationMode => Phase::Configuring,
            Fsm::StepComplete
            | Fsm::StepFailed
            | Fsm::StepCanceled
            | Fsm::Terminated
            | Fsm::Error
            | Fsm::Fatal => Phase::Stepping,
        }
    }

    /// Set one variable: in the store, and while stepping in the running simulation too.
    pub fn set(&mut self, vr: u32, v: Value) -> Result<(), Failure> {
        let s = params::spec(vr)?;
        self.params.set(s, v.clone(), self.phase())?;
        match (self.fsm, self.sim.as_mut()) {
            (Fsm::StepComplete, Some(sim)) => access::apply(sim, self.time, s.var, &v),
            _ => self.dirty = true,
        }
        Ok(())
    }

    /// fmi2SetRealInputDerivatives for one input (order 1 only).
    pub fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), Failure> {
        let s = params::spec(vr)?;
        self.params.set_rate(s, order, value)?;
        match (self.fsm, self.sim.as_mut(), s.var) {
            (Fsm::StepComplete, Some(sim), Var::Input(input)) => {
                access::apply_rate(sim, self.time, input, value)
            }
            _ => self.dirty = true,
        }
        Ok(())
    }

    /// Get one variable.
    pub fn get(&mut self, vr: u32) -> Result<Value, Failure> {
        let s = params::spec(vr)?;
        match s.var {
            Var::Input(_) | Var::Tunable(_) | Var::Fixed(_) => Ok(self.params.value(s.var).clone()),
            Var::Output(o) => Ok(access::output(self.simulation()?, o)),
        }
    }

    /// The simulation, built from the parameters if anything changed.
    pub fn simulation(&mut self) -> Result<&mut Simulation, Failure> {
        if self.dirty || self.sim.is_none() {
            let sim = self.build()?;
            self.sim = Some(sim);
            self.dirty = false;
        }
        match self.sim.as_mut() {
            Some(sim) => Ok(sim),
            None => Err(Failure::Sim(SimError::BadState("no simulation".into()))),
        }
    }

    /// A new simulation from the parameters, at the start time.
    pub(super) fn build(&self) -> Result<Simulation, Failure> {
        let logger = &self.logger;
        let mut warn = |f: crate::vars::config::Fallback| {
            logger.log(Fmi2Status::Warning, "logStatusWarning", &f.to_string())
        };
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
        self.time = start;
        self.dirty = true;
        Ok(())
    }

    /// fmi2ExitInitializationMode: the simulation exists from now on.
    pub fn exit_initialization(&mut self) -> Result<(), Failure> {
        self.simulation().map(|_| ())
    }

    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<(), Failure> {
        if !(h.is_finite() && h > 0.0) {
            return Err(CallError::StepSize { h }.into());
        }
        let from = self.time;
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
        let sim = self.simulation()?;
        sim.substeps(h).map_err(Failure::Sim)?;
        let was_in_contact = sim.rub_state().in_contact;
        match sim.advance(from, h) {
            Ok(()) => {
                let now = sim.rub_state().in_contact;
                self.time = t1;
                if now != was_in_contact && self.logger.enabled(Fmi2Status::Ok, "logEvents") {
                    let what = if now {
                        "contact onset"
                    } else {
                        "contact release"
                    };
                    self.logger.log(
                        Fmi2Status::Ok,
                        "logEvents",
                        &format!("{what} by t = {} s", sim::time(t1)),
                    );
                }
                Ok(())
            }
            Err(error) => {
                let at = sim.time();
                self.time = at;
                Err(Failure::Refused(Box::new(Refused {
                    from,
                    h,
                    at,
                    error,
                    now: self.now(),
                })))
            }
        }
    }

    /// The values behind a refused step.
    fn now(&self) -> Now {
        let p = &self.params;
        let (k, u) = (0..DISCS)
            .map(|k| (k, p.real(Var::Input(Input::Unbalance(k)))))
            .fold((0, f64::NEG_INFINITY), |m, x| if x.1 > m.1 { x } else { m });
        let name = spec_of(Var::Input(Input::Unbalance(k))).map_or("", |s| s.name.as_str());
        Now {
            speeds: p.speeds(),
            speed_rates: p.speed_rates(),
            largest_unbalance: (name.to_string(), u),
            step: p.real(Var::Fixed(Fixed::SolverStep)),
            rub_stiffness: p.real(Var::Tunable(Tunable::RubStiffness)),
        }
    }
}
