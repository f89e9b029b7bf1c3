//! Campbell analysis: the first modes over a range of LP speeds at a fixed speed ratio.

use super::modal::{ModalError, Mode, Speeds, first_modes};
use crate::model::Model;

/// The modes at one LP speed.
#[derive(Debug, Clone)]
pub struct CampbellPoint {
    pub lp_rpm: f64,
    pub modes: Vec<Mode>,
}

/// The first `count` modes at each LP speed of `rpms` (rev/min), with the HP speed
/// `eta` times the LP speed (eta < 0: counter-rotation).
pub fn campbell(
    model: &Model,
    eta: f64,
    rpms: &[f64],
    count: usize,
) -> Result<Vec<CampbellPoint>, ModalError> {
    rpms.iter()
        .map(|&lp_rpm| {
            let modes = first_modes(model, Speeds::from_rpm_ratio(lp_rpm, eta), count)?;
            Ok(CampbellPoint { lp_rpm, modes })
        })
        .collect()
}

/// The speeds from `from` to `to` (inclusive, within half a step) in steps of `step` (rev/min).
pub fn speed_range(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step + 0.5).floor().max(0.0) as usize;
    (0..=n).map(|i| from + i as f64 * step).collect()
}
