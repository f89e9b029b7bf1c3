//! What an FMU state holds of an instance: [`Instance::save`] and [`Instance::restore`] between
//! the instance and the contents of the serialized format ([`super::state`]).

use super::errors::{Failure, Rejected};
use super::fsm::Fsm;
use super::instance::Instance;
use super::state::Saved;
use crate::vars::GUID;
use crate::vars::params::Params;

impl Instance {
    /// Everything needed to continue exactly: the parameters, the times and the simulation's
    /// state.
    pub fn save(&mut self) -> Result<Saved, Failure> {
        if matches!(self.fsm(), Fsm::StepComplete | Fsm::StepFailed) {
            self.simulation()?;
        }
        let sim = if self.dirty {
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
            last_successful_time: self.last_successful_time(),
            rates: self.params.rates().to_vec(),
            values: self.params.values().to_vec(),
            explicit: self.params.explicit().to_vec(),
            sim,
        })
    }

    /// Restore a decoded state (never one saved in an error state: [`super::state::decode`]
    /// refuses those); returns the state machine's state it was saved in.
    pub fn restore(&mut self, saved: Saved) -> Result<Fsm, Failure> {
        let params = Params::from_parts(saved.values, saved.explicit, saved.rates)
            .map_err(|e| Failure::Rejected(Rejected::Values(e)))?;
        // Rebuild if the fixed parameters differ from the running simulation's.
        let rebuild = !params.same_fixed(&self.params) || self.sim.is_none() || self.dirty;
        let old = std::mem::replace(&mut self.params, params);
        let prev = (self.start_time, self.stop_time);
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        if let Some(x) = &saved.sim {
            if rebuild {
                match self.build() {
                    Ok(sim) => self.sim = Some(sim),
                    Err(e) => {
                        self.params = old;
                        (self.start_time, self.stop_time) = prev;
                        return Err(e);
                    }
                }
            }
            if let Some(sim) = self.sim.as_mut() {
                sim.state_from_vec(x)
                    .map_err(|e| Failure::Rejected(Rejected::Simulation(e)))?;
            }
            self.dirty = false;
        } else {
            self.sim = None;
            self.dirty = true;
        }
        self.time = saved.time;
        Ok(saved.fsm)
    }
}
