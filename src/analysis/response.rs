//! Steady linear unbalance response, solved directly in the frequency domain.
//!
//! Each spool's unbalances excite at that spool's speed. A disc with unbalance U at phase beta on
//! a rotor at signed speed Omega (angle Omega t) carries
//! `F_x = U Omega^2 cos(Omega t + beta)`, `F_y = U Omega^2 sin(Omega t + beta)`.
//! With w = |Omega| and s = sign(Omega) this is `Re(F e^{i w t})` with
//! `F_x = U Omega^2 e^{i s beta}`, `F_y = -i s U Omega^2 e^{i s beta}`, and the response is
//! `X = (K - w^2 M + i w (C + Omega_L G_lp + Omega_H G_hp))^-1 F`.
//! The two spools' responses superpose; a node's peak whirl radius is the largest
//! `|(x(t), y(t))|` of the superposed motion, sampled over many LP revolutions (both spool
//! angles start at 0, as in the time simulation).

use faer::prelude::*;
use faer::{Mat, c64};

use super::modal::Speeds;
use crate::model::{Dof, Model, Structure};

/// Complex amplitudes of one harmonic in the free DOFs.
#[derive(Debug, Clone)]
pub struct Harmonic {
    /// Excitation frequency w >= 0 (rad/s).
    pub omega: f64,
    pub x: Vec<c64>,
}

/// The steady response to both spools' unbalances.
#[derive(Debug, Clone)]
pub struct UnbalanceResponse {
    pub speeds: Speeds,
    pub lp: Harmonic,
    pub hp: Harmonic,
}

/// One row of the response table.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeAmplitude {
    pub structure: Structure,
    /// 1-based node.
    pub node: usize,
    pub z: f64,
    /// Peak whirl radius (m).
    pub amplitude: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ResponseError {
    BadSpeed(f64),
    /// The dynamic stiffness is singular at this frequency (an undamped resonance).
    Singular {
        omega: f64,
    },
    NoRubPair,
}

impl std::fmt::Display for ResponseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ResponseError::BadSpeed(v) => write!(f, "speed {v} rad/s is not a finite number"),
            ResponseError::Singular { omega } => {
                write!(
                    f,
                    "the dynamic stiffness is singular at {omega} rad/s (undamped resonance)"
                )
            }
            ResponseError::NoRubPair => write!(f, "the geometry defines no rub pair"),
        }
    }
}

impl std::error::Error for ResponseError {}

/// Complex response to the force vector `f` at frequency `omega` (rad/s).
pub fn harmonic_response(
    model: &Model,
    speeds: Speeds,
    omega: f64,
    f: &[c64],
) -> Result<Vec<c64>, ResponseError> {
    let n = model.n();
    if f.iter().all(|v| *v == c64::new(0.0, 0.0)) {
        // No forcing (a spool at rest or without unbalance): no response, and no solve that
        // could meet a rigid-body mode at zero frequency.
        return Ok(vec![c64::new(0.0, 0.0); n]);
    }
    let d = model.damping_gyroscopic(speeds.lp, speeds.hp);
    let z = Mat::from_fn(n, n, |i, j| {
        c64::new(
            model.k[(i, j)] - omega * omega * model.m[(i, j)],
            omega * d[(i, j)],
        )
    });
    let rhs = Mat::from_fn(n, 1, |i, _| f[i]);
    let x = z.partial_piv_lu().solve(&rhs);
    let out: Vec<c64> = (0..n).map(|i| x[(i, 0)]).collect();
    if out.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
        return Err(ResponseError::Singular { omega });
    }
    Ok(out)
}

/// The unbalance force vector of the discs on `structure`, for the signed spool speed `spin`,
/// as the complex amplitude at w = |spin| (see the module docs).
pub fn unbalance_force(model: &Model, structure: Structure, spin: f64) -> Vec<c64> {
    let mut f = vec![c64::new(0.0, 0.0); model.n()];
    let s = if spin < 0.0 { -1.0 } else { 1.0 };
    for d in model.discs.iter().filter(|d| d.structure == structure) {
        let a = d.unbalance_kg_m * spin * spin;
        let phase = c64::new(0.0, s * d.unbalance_phase_rad).exp();
        if let Some(i) = model.layout.free_dof(structure, d.node, Dof::Ux) {
            f[i] += phase * a;
        }
        if let Some(i) = model.layout.free_dof(structure, d.node, Dof::Uy) {
            f[i] += phase * c64::new(0.0, -s * a);
        }
    }
    f
}

/// Steady response to the unbalances of both spools at `speeds`.
pub fn unbalance_response(
    model: &Model,
    speeds: Speeds,
) -> Result<UnbalanceResponse, ResponseError> {
    for v in [speeds.lp, speeds.hp] {
        if !v.is_finite() {
            return Err(ResponseError::BadSpeed(v));
        }
    }
    let lp = Harmonic {
        omega: speeds.lp.abs(),
        x: harmonic_response(
            model,
            speeds,
            speeds.lp.abs(),
            &unbalance_force(model, Structure::Lp, speeds.lp),
        )?,
    };
    let hp = Harmonic {
        omega: speeds.hp.abs(),
        x: harmonic_response(
            model,
            speeds,
            speeds.hp.abs(),
            &unbalance_force(model, Structure::Hp, speeds.hp),
        )?,
    };
    Ok(UnbalanceResponse { speeds, lp, hp })
}

/// LP revolutions and samples per revolution used for the peak of the superposed motion.
const REVOLUTIONS: usize = 200;
const SAMPLES_PER_REV: usize = 720;

/// Peak radius of `Re(a1 e^{i w1 t} + a2 e^{i w2 t})` for complex 2-vectors a1 = (x1, y1) and
/// a2 = (x2, y2), sampled over many periods of the slower nonzero frequency.
pub fn peak_radius(w1: f64, a1: [c64; 2], w2: f64, a2: [c64; 2]) -> f64 {
    peak_radii(w1, w2, &[(a1, a2)])[0]
}

/// [`peak_radius`] for many amplitude pairs at the same two frequencies (one time grid).
pub fn peak_radii(w1: f64, w2: f64, pairs: &[([c64; 2], [c64; 2])]) -> Vec<f64> {
    let base = [w1, w2]
        .into_iter()
        .filter(|w| *w > 0.0)
        .fold(f64::INFINITY, f64::min);
    if !base.is_finite() {
        // Both static (zero speed): the response is the constant real part.
        return pairs
            .iter()
            .map(|(a1, a2)| (a1[0].re + a2[0].re).hypot(a1[1].re + a2[1].re))
            .collect();
    }
    let ratio = w1.max(w2) / base;
    let per_rev = SAMPLES_PER_REV * ratio.ceil().max(1.0) as usize;
    let total = REVOLUTIONS * per_rev;
    let dt = 2.0 * std::f64::consts::PI / base / per_rev as f64;
    let mut peak = vec![0.0_f64; pairs.len()];
    for k in 0..total {
        let t = k as f64 * dt;
        let e1 = c64::new(0.0, w1 * t).exp();
        let e2 = c64::new(0.0, w2 * t).exp();
        for ((a1, a2), p) in pairs.iter().zip(peak.iter_mut()) {
            let x = (a1[0] * e1 + a2[0] * e2).re;
            let y = (a1[1] * e1 + a2[1] * e2).re;
            *p = p.max(x.hypot(y));
        }
    }
    peak
}

impl UnbalanceResponse {
    fn pair(&self, model: &Model, s: Structure, node: usize, h: &Harmonic) -> [c64; 2] {
        let get = |d| {
            model
                .layout
                .free_dof(s, node, d)
                .map_or(c64::new(0.0, 0.0), |i| h.x[i])
        };
        [get(Dof::Ux), get(Dof::Uy)]
    }

    /// Peak whirl radius of every node of every structure.
    pub fn node_amplitudes(&self, model: &Model) -> Vec<NodeAmplitude> {
        let mut rows = Vec::new();
        let mut pairs = Vec::new();
        for l in &model.layout.structures {
            for (node, &z) in l.node_z.iter().enumerate() {
                pairs.push((
                    self.pair(model, l.structure, node, &self.lp),
                    self.pair(model, l.structure, node, &self.hp),
                ));
                rows.push(NodeAmplitude {
                    structure: l.structure,
                    node: node + 1,
                    z,
                    amplitude: 0.0,
                });
            }
        }
        let peaks = peak_radii(self.lp.omega, self.hp.omega, &pairs);
        for (r, p) in rows.iter_mut().zip(peaks) {
            r.amplitude = p;
        }
        rows
    }

    /// Peak radius of the rub disc's motion relative to the casing node opposite it, and the
    /// disc's axial position.
    pub fn rub_relative_amplitude(&self, model: &Model) -> Result<(f64, f64), ResponseError> {
        let rub = model.rub.ok_or(ResponseError::NoRubPair)?;
        let d = &model.discs[rub.disc];
        let rel = |h: &Harmonic| {
            let a = self.pair(model, d.structure, d.node, h);
            let c = self.pair(model, Structure::Casing, rub.casing_node, h);
            [a[0] - c[0], a[1] - c[1]]
        };
        let z = model.layout.structure(d.structure).unwrap().node_z[d.node];
        Ok((
            peak_radius(self.lp.omega, rel(&self.lp), self.hp.omega, rel(&self.hp)),
            z,
        ))
    }
}
