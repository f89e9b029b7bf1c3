//! What an FMU state holds of an instance: [`Instance::save`] and [`Instance::restore`] between
//! the instance and the contents of the serialized format ([`super::state`]).

use super::ffi::Fmi2Status;
use super::fsm::Fsm;
use super::instance::{Instance, interface};
use super::state::Saved;
use crate::vars::GUID;
use crate::vars::table::{Causality, DISCS, Variability};

type R<T> = Result<T, (Fmi2Status, String)>;

fn error<T>(msg: impl Into<String>) -> R<T> {
    Err((Fmi2Status::Error, msg.into()))
}

impl Instance {
    /// Serialise everything needed to continue exactly: values, times, rates, and the
    /// simulation state.
    pub fn save(&mut self) -> R<Saved> {
        if matches!(self.fsm(), Fsm::StepComplete | Fsm::StepFailed) {
            self.ensure_sim()?;
        }
        let sim_state = if self.dirty {
            None
        } else {
            self.sim.as_ref().map(|s| s.state_to_vec())
        };
        Ok(Saved {
            guid: GUID.to_string(),
            fsm: self.fsm(),
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            last_successful_time: self.last_successful_time,
            rates: self.rates.to_vec(),
            values: self.values.clone(),
            explicit: self.explicit.clone(),
            sim: sim_state,
        })
    }

    /// Restore a decoded state; returns the state machine's state it was saved in.
    pub fn restore(&mut self, saved: Saved) -> R<Fsm> {
        let (vars, _) = interface();
        if saved.values.len() != vars.len()
            || saved.explicit.len() != vars.len()
            || saved.rates.len() != 2 + DISCS
        {
            return error("FMU state rejected: it was made by another version of the interface");
        }
        for (s, v) in vars.iter().zip(&saved.values) {
            if !s.ty.accepts(v) {
                return error(format!(
                    "FMU state rejected: `{}` has the wrong type",
                    s.name
                ));
            }
            if s.causality != Causality::Output {
                Instance::validate(s, v)
                    .map_err(|(st, m)| (st, format!("FMU state rejected: {m}")))?;
            }
        }
        if !matches!(
            saved.fsm,
            Fsm::Instantiated
                | Fsm::InitializationMode
                | Fsm::StepComplete
                | Fsm::StepFailed
                | Fsm::StepCanceled
                | Fsm::Terminated
        ) {
            return error("FMU state rejected: it was saved in an error state");
        }
        // Rebuild if the fixed parameters differ from the running simulation's.
        let old_values = std::mem::replace(&mut self.values, saved.values);
        let old_explicit = std::mem::replace(&mut self.explicit, saved.explicit);
        let same_fixed = vars.iter().enumerate().all(|(i, s)| {
            s.causality == Causality::Output
                || s.variability == Variability::Tunable
                || s.causality == Causality::Input
                || (old_values[i] == self.values[i] && old_explicit[i] == self.explicit[i])
        });
        let rebuild = !same_fixed || self.sim.is_none() || self.dirty;
        let prev = (self.start_time, self.stop_time, self.rates);
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        self.rates.copy_from_slice(&saved.rates);
        if let Some(x) = &saved.sim {
            if rebuild {
                match self.build() {
                    Ok(sim) => self.sim = Some(sim),
                    Err(e) => {
                        self.values = old_values;
                        self.explicit = old_explicit;
                        (self.start_time, self.stop_time, self.rates) = prev;
                        return Err(e);
                    }
                }
            }
            let sim = self.sim.as_mut().expect("built");
            if let Err(e) = sim.state_from_vec(x) {
                return error(format!("FMU state rejected: {e}"));
            }
            self.dirty = false;
        } else {
            self.sim = None;
            self.dirty = true;
        }
        self.time = saved.time;
        self.last_successful_time = saved.last_successful_time;
        Ok(saved.fsm)
    }
}
