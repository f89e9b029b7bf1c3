//! What an FMU state holds of an instance: [`Instance::save`] and [`Instance::restore`] between
//! the instance and the contents of the serialized format ([`super::state`]). Each piece is
//! saved once: the fixed parameters, and either the pending inputs and tunable parameters (no
//! simulation yet) or the simulation's snapshot.

use super::errors::{Failure, Rejected};
use super::fsm::Fsm;
use super::instance::{Instance, Stage};
use super::state::{Run, Saved, StateError};
use crate::vars::GUID;
use crate::vars::params::Params;

impl Instance {
    /// Everything needed to continue exactly.
    pub fn save(&mut self) -> Result<Saved, Failure> {
        let time = self.last_successful_time();
        let run = match &self.stage {
            Stage::Setup { .. } => Run::Pending {
                owned: self.params.owned(),
                rates: self.params.rates().to_vec(),
            },
            Stage::Started(sim) => Run::Simulation(sim.snapshot()),
        };
        Ok(Saved {
            guid: GUID.to_string(),
            fsm: self.fsm(),
            start_time: self.start_time,
            stop_time: self.stop_time,
            time,
            last_successful_time: time,
            fixed: self.params.fixed(),
            run,
        })
    }

    /// Restore a decoded state (never one saved in an error state: [`super::state::decode`]
    /// refuses those); returns the state machine's state it was saved in. A running
    /// simulation with the same fixed parameters is reused; otherwise one is built from them.
    pub fn restore(&mut self, saved: Saved) -> Result<Fsm, Failure> {
        let rejected = |e| Failure::Rejected(Rejected::Values(e));
        match saved.run {
            Run::Pending { owned, rates } => {
                self.params =
                    Params::from_parts(saved.fixed, Some((owned, rates))).map_err(rejected)?;
                self.start_time = saved.start_time;
                self.stop_time = saved.stop_time;
                self.stage = Stage::Setup { cache: None };
            }
            Run::Simulation(snapshot) => {
                let params = Params::from_parts(saved.fixed, None).map_err(rejected)?;
                let same = params.same_fixed(&self.params) && self.start_time == saved.start_time;
                let reuse = match std::mem::replace(&mut self.stage, Stage::Setup { cache: None }) {
                    Stage::Setup { cache: Some(sim) } | Stage::Started(sim) if same => Some(sim),
                    Stage::Setup { .. } | Stage::Started(_) => None,
                };
                let old = std::mem::replace(&mut self.params, params);
                let prev = (self.start_time, self.stop_time);
                self.start_time = saved.start_time;
                self.stop_time = saved.stop_time;
                let mut sim = match reuse {
                    Some(sim) => sim,
                    None => match self.build() {
                        Ok(sim) => sim,
                        Err(e) => {
                            self.params = old;
                            (self.start_time, self.stop_time) = prev;
                            return Err(e);
                        }
                    },
                };
                sim.restore(&snapshot)
                    .map_err(|e| Failure::Rejected(Rejected::Simulation(e)))?;
                if sim.time() != saved.time {
                    return Err(Failure::Rejected(Rejected::Contents(
                        StateError::SnapshotTime {
                            time: saved.time,
                            snapshot: sim.time(),
                        },
                    )));
                }
                self.stage = Stage::Started(sim);
            }
        }
        Ok(saved.fsm)
    }
}
