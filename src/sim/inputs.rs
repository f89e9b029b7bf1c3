//! The inputs (spool speeds, disc unbalances) and the tunable rub settings: their ranges, and
//! how they are held between communication points.
//!
//! FMI 2.0 holds an input constant over a communication step unless its derivative is given,
//! so each input is a ramp `x(t) = x_s + r (t - t_s)` from the time `t_s` it was set, with rate
//! r (zero for a held value). A set value or rate re-bases its ramp at the current time; the
//! speeds share one setting time, so setting one spool's speed re-bases the other's ramp too.
//! A set that leaves its input's ramp as it is (the held value again, with no rate; the same
//! rate again) changes nothing at all: no re-basing, and no restart of the loads
//! ([`super::restart`]), so that a host setting unchanged inputs before every step gets, bit
//! for bit, the trajectory of one that set them once.
//! An unbalance never ramps below zero, and a changing unbalance is treated quasi-statically
//! (no d(U)/dt terms in the forcing).

use super::error::SimError;
use super::limits::{MAX_RUB_STIFFNESS, MAX_SPEED};
use crate::contact::RubLaw;
use crate::model::{Geometry, Structure};

/// Inputs at one time and their rates (held between communication points).
#[derive(Debug, Clone, PartialEq)]
pub struct InputValues {
    /// Spool speeds (rad/s), `[LP, HP]`.
    pub speed: [f64; 2],
    /// Their rates (rad/s^2).
    pub speed_rate: [f64; 2],
    /// Unbalance of each disc (kg m).
    pub unbalance: Vec<f64>,
    /// Their rates (kg m/s).
    pub unbalance_rate: Vec<f64>,
}

impl InputValues {
    /// Constant speeds and the geometry's disc unbalances, all rates zero.
    pub fn from_geometry(geometry: &Geometry, speed: [f64; 2]) -> Self {
        let unbalance: Vec<f64> = geometry.discs.iter().map(|d| d.unbalance_kg_m).collect();
        Self {
            speed,
            speed_rate: [0.0, 0.0],
            unbalance_rate: vec![0.0; unbalance.len()],
            unbalance,
        }
    }
}

/// The tunable rub settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RubSettings {
    pub enabled: bool,
    pub law: RubLaw,
}

/// Whether two rub settings are the same, bit for bit.
pub(super) fn same_rub(a: &RubSettings, b: &RubSettings) -> bool {
    let numbers = |r: &RubSettings| {
        let l = &r.law;
        [
            l.stiffness,
            l.friction,
            l.clearance,
            l.offset[0],
            l.offset[1],
            l.disc_radius,
            l.regularisation,
        ]
    };
    a.enabled == b.enabled && numbers(a).iter().zip(numbers(b)).all(|(x, y)| same(*x, y))
}

/// The held inputs as ramps: values at their setting times, and rates.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Inputs {
    /// Spool speeds (rad/s) at `t_set`, and their rates (rad/s^2).
    pub speed: [f64; 2],
    pub speed_rate: [f64; 2],
    pub t_set: f64,
    /// Unbalance of each disc (kg m) at `unbalance_t_set`, and its rate (kg m/s).
    pub unbalance: Vec<f64>,
    pub unbalance_rate: Vec<f64>,
    pub unbalance_t_set: Vec<f64>,
}

impl Inputs {
    /// Checked inputs as ramps starting at `t0`; `discs` is the model's number of discs.
    pub fn new(values: InputValues, t0: f64, discs: usize) -> Result<Self, SimError> {
        let InputValues {
            speed,
            speed_rate,
            unbalance,
            unbalance_rate,
        } = values;
        for (what, len) in [
            ("unbalances", unbalance.len()),
            ("unbalance rates", unbalance_rate.len()),
        ] {
            if len != discs {
                return Err(SimError::BadState(format!(
                    "{len} {what} for {discs} discs"
                )));
            }
        }
        for r in 0..2 {
            check_speed(SPEED_NAMES[r], speed[r])?;
            check_rate(SPEED_RATE_NAMES[r], speed_rate[r])?;
        }
        for (k, (&u, &du)) in unbalance.iter().zip(&unbalance_rate).enumerate() {
            check_unbalance(k, u)?;
            check_rate(&unbalance_rate_name(k), du)?;
        }
        Ok(Self {
            speed,
            speed_rate,
            t_set: t0,
            unbalance_rate,
            unbalance_t_set: vec![t0; discs],
            unbalance,
        })
    }

    /// Spool speeds and accelerations at time t.
    pub fn speeds_at(&self, t: f64) -> ([f64; 2], [f64; 2]) {
        let dt = t - self.t_set;
        let s = self.speed;
        let r = self.speed_rate;
        ([s[0] + r[0] * dt, s[1] + r[1] * dt], r)
    }

    /// Disc k's unbalance (kg m) at time t (never negative).
    pub fn unbalance_at(&self, k: usize, t: f64) -> f64 {
        (self.unbalance[k] + self.unbalance_rate[k] * (t - self.unbalance_t_set[k])).max(0.0)
    }

    /// The values where their ramps start, and the rates.
    pub fn held(&self) -> InputValues {
        InputValues {
            speed: self.speed,
            speed_rate: self.speed_rate,
            unbalance: self.unbalance.clone(),
            unbalance_rate: self.unbalance_rate.clone(),
        }
    }

    /// The values and rates at time t.
    pub fn values_at(&self, t: f64) -> InputValues {
        let (speed, speed_rate) = self.speeds_at(t);
        InputValues {
            speed,
            speed_rate,
            unbalance: (0..self.unbalance.len())
                .map(|k| self.unbalance_at(k, t))
                .collect(),
            unbalance_rate: self.unbalance_rate.clone(),
        }
    }

    /// Hold a spool's speed at `value` from time t on (the other spool's ramp re-based at t);
    /// `false` if it is already held at exactly that value (then nothing changes).
    pub fn set_speed(&mut self, t: f64, spool: Structure, value: f64) -> Result<bool, SimError> {
        let r = spool_index(spool, value)?;
        check_speed(SPEED_NAMES[r], value)?;
        if same(self.speed_rate[r], 0.0) && same(self.speed[r], value) {
            return Ok(false);
        }
        self.rebase_speeds(t);
        self.speed[r] = value;
        self.speed_rate[r] = 0.0;
        Ok(true)
    }

    /// Let a spool's speed change at `rate` from its value at time t on; `false` if it already
    /// changes at exactly that rate (then nothing changes, the ramp is not re-based).
    pub fn set_speed_rate(
        &mut self,
        t: f64,
        spool: Structure,
        rate: f64,
    ) -> Result<bool, SimError> {
        let r = spool_index(spool, rate)?;
        check_rate(SPEED_RATE_NAMES[r], rate)?;
        if same(self.speed_rate[r], rate) {
            return Ok(false);
        }
        self.rebase_speeds(t);
        self.speed_rate[r] = rate;
        Ok(true)
    }

    /// Hold disc k's unbalance at `value` from time t on; `false` if it is already held at
    /// exactly that value (then nothing changes).
    pub fn set_unbalance(&mut self, t: f64, k: usize, value: f64) -> Result<bool, SimError> {
        self.check_disc(k, value)?;
        check_unbalance(k, value)?;
        if same(self.unbalance_rate[k], 0.0) && same(self.unbalance[k], value) {
            return Ok(false);
        }
        self.unbalance[k] = value;
        self.unbalance_rate[k] = 0.0;
        self.unbalance_t_set[k] = t;
        Ok(true)
    }

    /// Let disc k's unbalance change at `rate` from its value at time t on; `false` if it
    /// already changes at exactly that rate (then nothing changes, the ramp is not re-based).
    pub fn set_unbalance_rate(&mut self, t: f64, k: usize, rate: f64) -> Result<bool, SimError> {
        self.check_disc(k, rate)?;
        check_rate(&unbalance_rate_name(k), rate)?;
        if same(self.unbalance_rate[k], rate) {
            return Ok(false);
        }
        self.unbalance[k] = self.unbalance_at(k, t);
        self.unbalance_rate[k] = rate;
        self.unbalance_t_set[k] = t;
        Ok(true)
    }

    fn rebase_speeds(&mut self, t: f64) {
        (self.speed, _) = self.speeds_at(t);
        self.t_set = t;
    }

    /// `Ok` if k is a disc of the model (`value` is the one being set, for the message).
    fn check_disc(&self, k: usize, value: f64) -> Result<(), SimError> {
        let nd = self.unbalance.len();
        if k < nd {
            Ok(())
        } else {
            Err(SimError::Config {
                name: format!("disc[{}].unbalance", k + 1),
                value,
                reason: format!("the model has {nd} discs"),
            })
        }
    }
}

/// The same number, bit for bit (0 and -0 differ: they can round differently).
fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

/// Names of the speed inputs and their rates, `[LP, HP]`, for messages.
pub(super) const SPEED_NAMES: [&str; 2] = ["lp.speed", "hp.speed"];
const SPEED_RATE_NAMES: [&str; 2] = ["lp.speed rate", "hp.speed rate"];

fn unbalance_rate_name(k: usize) -> String {
    format!("disc[{}].unbalance rate", k + 1)
}

/// The index of a spool's speed; the casing has none (`value` is the one being set).
fn spool_index(spool: Structure, value: f64) -> Result<usize, SimError> {
    match spool {
        Structure::Lp => Ok(0),
        Structure::Hp => Ok(1),
        Structure::Casing => Err(SimError::Config {
            name: "casing speed".into(),
            value,
            reason: "the casing does not spin: only the LP and HP spools have speeds".into(),
        }),
    }
}

/// A speed (rad/s) must be finite with |speed| <= [`MAX_SPEED`].
pub(super) fn check_speed(name: &str, v: f64) -> Result<(), SimError> {
    if v.is_finite() && v.abs() <= MAX_SPEED {
        Ok(())
    } else {
        Err(SimError::Config {
            name: name.into(),
            value: v,
            reason: format!("must be finite with |speed| <= {MAX_SPEED} rad/s"),
        })
    }
}

fn check_rate(name: &str, v: f64) -> Result<(), SimError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(SimError::Config {
            name: name.into(),
            value: v,
            reason: "must be finite".into(),
        })
    }
}

fn check_unbalance(k: usize, v: f64) -> Result<(), SimError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(SimError::Config {
            name: format!("disc[{}].unbalance", k + 1),
            value: v,
            reason: "must be a finite number >= 0 kg m".into(),
        })
    }
}

/// The ranges of the rub law's settings; the disc radius is fixed by the geometry.
pub(super) fn check_rub_law(law: &RubLaw, disc_radius: f64) -> Result<(), SimError> {
    let bad = |name: &str, value: f64, reason: String| {
        Err(SimError::Config {
            name: name.into(),
            value,
            reason,
        })
    };
    if !(0.0..=MAX_RUB_STIFFNESS).contains(&law.stiffness) {
        return bad(
            "rub.stiffness",
            law.stiffness,
            format!("must lie in [0, {MAX_RUB_STIFFNESS:e}] N/m"),
        );
    }
    for (name, v, positive) in [
        ("rub.friction", law.friction, false),
        ("rub.clearance", law.clearance, true),
        ("rub.friction_regularisation", law.regularisation, true),
    ] {
        if !(v.is_finite() && (v > 0.0 || (!positive && v == 0.0))) {
            let what = if positive { "> 0" } else { ">= 0" };
            return bad(name, v, format!("must be a finite number {what}"));
        }
    }
    for (name, v) in [
        ("rub.casing_offset_x", law.offset[0]),
        ("rub.casing_offset_y", law.offset[1]),
    ] {
        if !v.is_finite() {
            return bad(name, v, "must be finite".into());
        }
    }
    if law.disc_radius != disc_radius {
        return bad(
            "rub disc radius",
            law.disc_radius,
            format!("is fixed by the geometry ({disc_radius} m)"),
        );
    }
    Ok(())
}
