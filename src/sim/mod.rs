//! Simulation: parameters -> assembled model -> integrator, advanced in time with the rub law.
//! No FFI here; the FMU and the tests drive it the same way.
//!
//! Time stepping: a communication step H is split into `n = ceil(H / step)` equal sub-steps of
//! the HHT-alpha integrator ([`crate::solver`]). The rub acts on five contact DOFs (disc 1's
//! ux, uy, rz and the casing node's ux, uy); with the linear part condensed on them, a sub-step is
//! two dense products plus a 5 x 5 Newton iteration with the law's exact tangent.
//!
//! The simulation is the one owner of time, the inputs ([`inputs`]) and the rub settings. When
//! an input or a rub setting is set, the loads, contact forces and accelerations restart at the
//! current time from `M a = B p - D v - K u` before the next step (inputs are held from the
//! communication point on, so forces and accelerations jump there).
//!
//! Files: [`config`] (what is fixed at the build), [`inputs`] (inputs and rub settings, their
//! ranges and ramps), [`loads`] (the load columns B and the unbalance loads), [`state`],
//! [`outputs`] (what is reported), [`snapshot`] (the state as numbers), [`error`].

mod config;
mod error;
mod inputs;
pub mod limits;
mod loads;
mod outputs;
mod snapshot;
mod state;

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par, Side};

use crate::analysis::modal::Speeds;
use crate::analysis::response::unbalance_response;
use crate::contact::{Mat5, RubLaw, RubState, Vec5};
use crate::model::{Dof, Model, ModelOptions, TorsionBc};
use crate::solver::{Factorization, Hht, LinearSystem, Workspace, linear_predictor};
use inputs::{Inputs, SPEED_NAMES, check_rub_law, check_speed};
use loads::{RubDofs, rotor_index};
use state::State;

pub use crate::contact::{PENETRATION_LIMIT_FACTOR, PENETRATION_LIMIT_FLOOR};
pub use crate::model::Structure;
pub use config::{
    DEFAULT_STEP, DIVERGED_DISPLACEMENT, MAX_SUBSTEPS, REFACTOR_RELATIVE, STATE_LIMIT, SimConfig,
};
pub use error::{SimError, time};
pub use inputs::{InputValues, RubSettings};
pub use limits::{MAX_RUB_STIFFNESS, MAX_SPEED, MIN_STEP};

/// Newton iterations allowed per sub-step before the step is refused.
const NEWTON_MAX_ITER: usize = 40;
/// Speed (rad/s) below which the refactorisation threshold stops shrinking.
const REFACTOR_FLOOR: f64 = 10.0;

pub struct Simulation {
    model: Model,
    config: SimConfig,
    hht: Hht,
    b: Mat<f64>,
    rub_dofs: Option<RubDofs>,
    rub: RubSettings,
    inputs: Inputs,
    state: State,
    /// Two cached factorisations (step sizes / speeds), and the less recently used slot.
    cache: Vec<Factorization>,
    lru: usize,
    ws: Workspace,
    p_next: Mat<f64>,
    q: Mat<f64>,
    /// Each rotor's clamped drive DOF in the full numbering (for its reaction).
    clamps: [Option<usize>; 2],
    /// M^-1, to restart the accelerations when the inputs jump.
    m_inv: Mat<f64>,
    r0: Mat<f64>,
    /// Inputs or rub settings changed since the last step: the next step first re-evaluates
    /// the loads and accelerations at the current time with the new values.
    inputs_changed: bool,
}

impl Simulation {
    /// Build the model and the integrator; the state starts at rest (or in the linear steady
    /// state) at `t0` with the given inputs and their rates. The rub settings come from the
    /// configuration (the geometry's rub pair and `rub_enabled`).
    pub fn new(config: SimConfig, t0: f64, inputs: InputValues) -> Result<Self, SimError> {
        if !t0.is_finite() {
            return Err(SimError::Config {
                name: "start time".into(),
                value: t0,
                reason: "must be finite".into(),
            });
        }
        if !(config.step.is_finite() && config.step > 0.0) {
            return Err(SimError::Config {
                name: "solver.step".into(),
                value: config.step,
                reason: "must be a finite number > 0".into(),
            });
        }
        if !(config.hht_alpha.is_finite() && (-1.0 / 3.0..=0.0).contains(&config.hht_alpha)) {
            return Err(SimError::Config {
                name: "solver.hht_alpha".into(),
                value: config.hht_alpha,
                reason: "must lie in [-1/3, 0]".into(),
            });
        }
        let model = Model::build(
            &config.geometry,
            ModelOptions {
                casing: config.casing,
                torsion: config.torsion,
            },
        )?;
        let n = model.n();
        let (b, rub_dofs) = loads::load_columns(&model);
        let m_cols = b.ncols();
        let law = config.geometry.rub.as_ref().map(|r| RubLaw {
            stiffness: r.stiffness_N_per_m,
            friction: r.friction_coefficient,
            clearance: r.clearance_m,
            offset: [r.casing_offset_x_m, r.casing_offset_y_m],
            disc_radius: r.disc_radius_m,
            regularisation: r.friction_regularisation_m_per_s,
        });
        let rub = RubSettings {
            enabled: law.is_some() && config.rub_enabled,
            law: law.unwrap_or(RubLaw {
                stiffness: 0.0,
                friction: 0.0,
                clearance: 1.0,
                offset: [0.0, 0.0],
                disc_radius: 1.0,
                regularisation: 1.0,
            }),
        };
        let inputs = Inputs::new(inputs, t0, model.discs.len())?;
        let mut clamps = [None, None];
        for s in [Structure::Lp, Structure::Hp] {
            if model.options.torsion == TorsionBc::DriveClamped
                && let Some(dn) = model.geometry.beam(s).and_then(|b| b.drive_node)
            {
                clamps[rotor_index(s)] = model.layout.full_dof(s, dn - 1, Dof::Rz);
            }
        }
        let hht = Hht {
            alpha: config.hht_alpha,
        };
        let mut sim = Simulation {
            hht,
            b,
            rub_dofs,
            rub,
            state: State::rest(t0, inputs.speed, n, m_cols),
            inputs,
            cache: Vec::with_capacity(2),
            lru: 1,
            ws: Workspace::new(n),
            p_next: Mat::zeros(m_cols, 1),
            q: Mat::zeros(m_cols, 1),
            clamps,
            m_inv: Mat::zeros(n, n),
            r0: Mat::zeros(n, 1),
            inputs_changed: false,
            config,
            model,
        };
        sim.initialise()?;
        Ok(sim)
    }

    /// Compute the initial state at the current time from the current inputs: rest or the
    /// linear steady state, the loads, contact forces and consistent accelerations (as after an
    /// input jump, [`Self::restart_loads`]), and the integrator for the default step.
    fn initialise(&mut self) -> Result<(), SimError> {
        for (name, v) in SPEED_NAMES.into_iter().zip(self.inputs.speed) {
            check_speed(name, v)?;
        }
        let n = self.model.n();
        self.state.omega = self.inputs.speed;
        self.state.u.fill(0.0);
        self.state.v.fill(0.0);
        if self.config.start_steady {
            let speeds = Speeds {
                lp: self.state.omega[0],
                hp: self.state.omega[1],
            };
            // The response module uses the discs' geometry unbalances; scale to the inputs.
            let mut model = self.model.clone();
            for (d, &u) in model.discs.iter_mut().zip(&self.inputs.unbalance) {
                d.unbalance_kg_m = u;
            }
            let r = unbalance_response(&model, speeds)
                .map_err(|e| SimError::BadState(e.to_string()))?;
            // x(t) = Re(X e^{i w (t - t0)}) with the spool angles zero at t0.
            for i in 0..n {
                let (xl, xh) = (r.lp.x[i], r.hp.x[i]);
                self.state.u[(i, 0)] = xl.re + xh.re;
                self.state.v[(i, 0)] = -(r.lp.omega * xl.im + r.hp.omega * xh.im);
            }
        }
        let llt = self
            .model
            .m
            .llt(Side::Lower)
            .map_err(|_| SimError::BadState("mass matrix not positive definite".into()))?;
        self.m_inv = faer::linalg::solvers::DenseSolveCore::inverse(&llt);
        // M a0 = B p0 - D v0 - K u0.
        self.restart_loads()?;
        let finite = |m: &Mat<f64>| m.col_as_slice(0).iter().all(|x| x.is_finite());
        if !(finite(&self.state.u) && finite(&self.state.v) && finite(&self.state.a)) {
            return Err(SimError::NonFiniteStart);
        }
        self.cache.clear();
        self.factor(self.config.step, self.state.omega)?;
        // The second slot, so that later refactorisations reuse memory instead of allocating.
        let spare = self.cache[0].clone();
        self.cache.push(spare);
        self.lru = 1;
        Ok(())
    }

    /// A factorisation for step h at the given speeds: a cached one, or the least recently
    /// used of the two slots refactorised in place (no allocation after initialisation).
    fn factor(&mut self, h: f64, omega: [f64; 2]) -> Result<usize, SimError> {
        if let Some(i) = self
            .cache
            .iter()
            .position(|f| f.matches(h, omega[0], omega[1]))
        {
            return Ok(i);
        }
        let sys = LinearSystem {
            m: &self.model.m,
            k: &self.model.k,
            c: &self.model.c,
            g_lp: &self.model.g_lp,
            g_hp: &self.model.g_hp,
            b: &self.b,
        };
        if self.cache.len() < 2 {
            let f = Factorization::new(&sys, self.hht, h, omega[0], omega[1])
                .ok_or(SimError::Singular { h })?;
            self.cache.push(f);
            return Ok(self.cache.len() - 1);
        }
        let slot = self.lru;
        if !self.cache[slot].refactor(&sys, self.hht, h, omega[0], omega[1]) {
            return Err(SimError::Singular { h });
        }
        Ok(slot)
    }

    /// The rub pair's contact DOF displacements and velocities in the state u, v.
    fn contact_q(&self, u: &Mat<f64>, v: &Mat<f64>) -> Option<(Vec5, Vec5)> {
        let rd = self.rub_dofs.as_ref()?;
        let mut q = Vec5::zeros();
        let mut qd = Vec5::zeros();
        for (j, i) in rd.dof.iter().enumerate() {
            if let Some(i) = *i {
                q[j] = u[(i, 0)];
                qd[j] = v[(i, 0)];
            }
        }
        Some((q, qd))
    }

    /// The rub pair's state at the current state, if the rub is enabled and in contact.
    fn contact_at_state(&self) -> Option<RubState> {
        if !self.rub.enabled {
            return None;
        }
        let (q, qd) = self.contact_q(&self.state.u, &self.state.v)?;
        let spin = self
            .rub_dofs
            .as_ref()
            .map_or(0.0, |r| self.state.omega[rotor_index(r.rotor)]);
        let g = self.rub.law.evaluate(&q, &qd, spin);
        g.in_contact.then_some(g)
    }

    /// Advance from [`Self::time`] by `h_comm`, in `ceil(h_comm / step)` equal sub-steps (the
    /// count is computed here, once); a step too short or needing too many sub-steps is refused
    /// before anything changes. On failure the state stays at the last completed sub-step and
    /// the error says why; [`Self::time`] is then the last successful time.
    pub fn advance(&mut self, h_comm: f64) -> Result<(), SimError> {
        let tc = self.state.t;
        let nsub = self.substeps(h_comm)?;
        let h = h_comm / nsub as f64;
        for k in 1..=nsub {
            let t1 = tc + h_comm * (k as f64 / nsub as f64);
            self.substep(h, t1)?;
        }
        Ok(())
    }

    /// The number of internal steps for a communication step `h_comm`, `ceil(h_comm / step)`;
    /// an error below [`MIN_STEP`] or beyond [`MAX_SUBSTEPS`].
    fn substeps(&self, h_comm: f64) -> Result<usize, SimError> {
        if h_comm < MIN_STEP {
            return Err(SimError::StepTooShort { h_comm });
        }
        let n = ((h_comm / self.config.step) - 1e-9).ceil().max(1.0);
        if n.is_finite() && n <= MAX_SUBSTEPS {
            Ok(n as usize)
        } else {
            Err(SimError::TooManySubsteps {
                h_comm,
                step: self.config.step,
            })
        }
    }

    /// One integrator step of size h ending at t1.
    fn substep(&mut self, h: f64, t1: f64) -> Result<(), SimError> {
        let (omega1, accel) = self.inputs.speeds_at(t1);
        for (name, v) in SPEED_NAMES.into_iter().zip(omega1) {
            check_speed(name, v)?;
        }
        if self.inputs_changed {
            self.restart_loads()?;
        }
        let omega0 = self.state.omega;
        // Refactorise when a speed has moved away from the factorised one.
        let idx = {
            let near = |f: &Factorization| {
                f.h == h
                    && (0..2).all(|r| {
                        let fo = [f.omega_lp, f.omega_hp][r];
                        (omega1[r] - fo).abs()
                            <= self.config.refactor_relative * fo.abs().max(REFACTOR_FLOOR)
                    })
            };
            match self.cache.iter().rposition(near) {
                Some(i) => i,
                None => self.factor(h, omega1)?,
            }
        };
        self.lru = 1 - idx.min(1);
        let alpha = self.hht.alpha;
        let phi1 = [
            self.state.phi[0] + 0.5 * h * (omega0[0] + omega1[0]),
            self.state.phi[1] + 0.5 * h * (omega0[1] + omega1[1]),
        ];
        let mut p1 = std::mem::replace(&mut self.p_next, Mat::new());
        loads::unbalance_loads(&mut p1, &self.model, &self.inputs, t1, phi1, omega1, accel);
        let m_cols = self.b.ncols();
        let ncontact_start = 2 * self.model.discs.len();
        for j in 0..m_cols {
            let prev = self.state.p[(j, 0)];
            // Contact amplitudes at t1 are solved for below; their (1 + alpha) part enters there.
            let next = if j >= ncontact_start { 0.0 } else { p1[(j, 0)] };
            self.q[(j, 0)] = (1.0 + alpha) * next - alpha * prev;
        }
        {
            let f = &self.cache[idx];
            linear_predictor(
                f,
                self.hht,
                &mut self.ws,
                &self.state.u,
                &self.state.v,
                &self.state.a,
                &self.q,
                (omega0[0], omega0[1]),
                (omega1[0], omega1[1]),
            );
        }
        let beta = self.hht.beta();
        let gamma = self.hht.gamma();
        let (c0, c1) = (1.0 / (beta * h * h), gamma / (beta * h));

        let mut rub_state = RubState::default();
        if self.rub.enabled
            && let Some(rd) = self.rub_dofs.clone()
        {
            let f = &self.cache[idx];
            let get = |m: &Mat<f64>, j: usize| rd.dof[j].map_or(0.0, |i| m[(i, 0)]);
            let z_lin = Vec5::from_fn(|j, _| get(&self.ws.u_lin, j));
            let ut = Vec5::from_fn(|j, _| get(&self.ws.ut, j));
            let vt = Vec5::from_fn(|j, _| get(&self.ws.vt, j));
            let pcc = Mat5::from_fn(|i, j| {
                rd.dof[i].map_or(0.0, |r| f.pb[(r, rd.col + j)]) * (1.0 + alpha)
            });
            let spin = omega1[rotor_index(rd.rotor)];
            let law = self.rub.law;
            let eval = |z: &Vec5| law.evaluate(z, &(vt + (z - ut) * c1), spin);
            let residual = |z: &Vec5, g: &RubState| z - z_lin - pcc * g.force;
            // Start from the linear prediction plus last step's contact force.
            let prev_g = Vec5::from_fn(|j, _| self.state.p[(rd.col + j, 0)]);
            let mut z = z_lin + pcc * prev_g;
            let mut g = eval(&z);
            let mut r = residual(&z, &g);
            if !g.in_contact && !self.state.rub.in_contact {
                // No contact predicted: the linear step stands if it stays out of contact.
                z = z_lin;
                g = eval(&z);
                r = residual(&z, &g);
            }
            let tol = |z: &Vec5| 1e-12 + 1e-10 * z.norm();
            let mut it = 0;
            while r.norm() > tol(&z) {
                it += 1;
                if it > NEWTON_MAX_ITER || !r.norm().is_finite() {
                    self.p_next = p1;
                    return Err(SimError::NewtonDiverged {
                        t: t1,
                        iterations: it - 1,
                        residual: r.norm(),
                    });
                }
                let jac = Mat5::identity() + pcc * (g.stiffness + g.damping * c1);
                let Some(dz) = jac.lu().solve(&(-r)) else {
                    self.p_next = p1;
                    return Err(SimError::NewtonDiverged {
                        t: t1,
                        iterations: it,
                        residual: r.norm(),
                    });
                };
                // Backtracking: the law is only piecewise smooth (contact onset).
                let mut lambda = 1.0;
                loop {
                    let zn = z + dz * lambda;
                    let gn = eval(&zn);
                    let rn = residual(&zn, &gn);
                    if rn.norm() < r.norm() || lambda < 1e-3 {
                        z = zn;
                        g = gn;
                        r = rn;
                        break;
                    }
                    lambda *= 0.5;
                }
            }
            if g.penetration > law.penetration_limit() {
                self.p_next = p1;
                return Err(SimError::Penetration {
                    t: t1,
                    penetration: g.penetration,
                    clearance: law.clearance,
                    stiffness: law.stiffness,
                });
            }
            for j in 0..5 {
                p1[(rd.col + j, 0)] = g.force[j];
            }
            // u1 = u_lin + (1 + alpha) S^-1 B_c g.
            let out = self.ws.u_lin.col_as_slice_mut(0);
            for j in 0..5 {
                let gj = (1.0 + alpha) * g.force[j];
                if gj != 0.0 {
                    for (o, p) in out.iter_mut().zip(f.pb.col_as_slice(rd.col + j)) {
                        *o += p * gj;
                    }
                }
            }
            rub_state = g;
        } else if let Some(rd) = &self.rub_dofs {
            for j in 0..5 {
                p1[(rd.col + j, 0)] = 0.0;
            }
        }

        // Commit after the divergence check, so a failed step leaves the state untouched.
        let mut max_u: f64 = 0.0;
        let mut finite = true;
        for &u in self.ws.u_lin.col_as_slice(0) {
            finite &= u.is_finite();
            max_u = max_u.max(u.abs());
        }
        if !finite || max_u > DIVERGED_DISPLACEMENT {
            self.p_next = p1;
            return Err(SimError::Diverged {
                t: t1,
                max_displacement: max_u,
            });
        }
        {
            let (ul, ut, vt) = (
                self.ws.u_lin.col_as_slice(0),
                self.ws.ut.col_as_slice(0),
                self.ws.vt.col_as_slice(0),
            );
            let u = self.state.u.col_as_slice_mut(0);
            u.copy_from_slice(ul);
            let a = self.state.a.col_as_slice_mut(0);
            for i in 0..ul.len() {
                a[i] = c0 * (ul[i] - ut[i]);
            }
            let (a, v) = (
                self.state.a.col_as_slice(0),
                self.state.v.col_as_slice_mut(0),
            );
            for i in 0..ul.len() {
                v[i] = vt[i] + gamma * h * a[i];
            }
        }
        self.p_next = std::mem::replace(&mut self.state.p, p1);
        self.state.t = t1;
        self.state.phi = phi1;
        self.state.omega = omega1;
        self.state.rub = rub_state;
        Ok(())
    }

    /// Loads, contact forces and accelerations at the current time from the current inputs:
    /// `M a0 = B p0 - (C + Omega G) v0 - K u0`, after an input or rub setting jumped.
    fn restart_loads(&mut self) -> Result<(), SimError> {
        let t0 = self.state.t;
        let (omega0, accel0) = self.inputs.speeds_at(t0);
        for (name, v) in SPEED_NAMES.into_iter().zip(omega0) {
            check_speed(name, v)?;
        }
        self.state.omega = omega0;
        let mut p = std::mem::replace(&mut self.state.p, Mat::new());
        loads::unbalance_loads(
            &mut p,
            &self.model,
            &self.inputs,
            t0,
            self.state.phi,
            omega0,
            accel0,
        );
        self.state.p = p;
        self.state.rub = RubState::default();
        if let Some(rd) = &self.rub_dofs {
            for j in 0..5 {
                self.state.p[(rd.col + j, 0)] = 0.0;
            }
        }
        if let Some(g) = self.contact_at_state() {
            let col = self
                .rub_dofs
                .as_ref()
                .expect("contact needs a rub pair")
                .col;
            for j in 0..5 {
                self.state.p[(col + j, 0)] = g.force[j];
            }
            self.state.rub = g;
        }
        let st = &self.state;
        let m = &self.model;
        matmul(
            self.r0.as_mut(),
            Accum::Replace,
            self.b.as_ref(),
            st.p.as_ref(),
            1.0,
            Par::Seq,
        );
        for (a, x, scale) in [
            (&m.c, &st.v, -1.0),
            (&m.g_lp, &st.v, -omega0[0]),
            (&m.g_hp, &st.v, -omega0[1]),
            (&m.k, &st.u, -1.0),
        ] {
            matmul(
                self.r0.as_mut(),
                Accum::Add,
                a.as_ref(),
                x.as_ref(),
                scale,
                Par::Seq,
            );
        }
        matmul(
            self.state.a.as_mut(),
            Accum::Replace,
            self.m_inv.as_ref(),
            self.r0.as_ref(),
            1.0,
            Par::Seq,
        );
        self.inputs_changed = false;
        Ok(())
    }

    pub fn time(&self) -> f64 {
        self.state.t
    }

    /// The assembled model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The configuration the simulation was built with.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// The inputs as they act at the current time (ramps evaluated at [`Self::time`]), with
    /// their rates.
    pub fn inputs(&self) -> InputValues {
        self.inputs.values_at(self.state.t)
    }

    /// Hold a spool's speed (rad/s) at `value` from the current time on (its rate zeroed; the
    /// other spool's ramp is re-based at the current time).
    pub fn set_speed(&mut self, spool: Structure, value: f64) -> Result<(), SimError> {
        self.inputs.set_speed(self.state.t, spool, value)?;
        self.inputs_changed = true;
        Ok(())
    }

    /// Let a spool's speed change at `rate` (rad/s^2) from its value at the current time on.
    pub fn set_speed_rate(&mut self, spool: Structure, rate: f64) -> Result<(), SimError> {
        self.inputs.set_speed_rate(self.state.t, spool, rate)?;
        self.inputs_changed = true;
        Ok(())
    }

    /// Hold disc `disc`'s unbalance (kg m) at `value` from the current time on (its rate
    /// zeroed).
    pub fn set_unbalance(&mut self, disc: usize, value: f64) -> Result<(), SimError> {
        self.inputs.set_unbalance(self.state.t, disc, value)?;
        self.inputs_changed = true;
        Ok(())
    }

    /// Let disc `disc`'s unbalance change at `rate` (kg m/s) from its value at the current
    /// time on.
    pub fn set_unbalance_rate(&mut self, disc: usize, rate: f64) -> Result<(), SimError> {
        self.inputs.set_unbalance_rate(self.state.t, disc, rate)?;
        self.inputs_changed = true;
        Ok(())
    }

    /// The tunable rub settings.
    pub fn rub_settings(&self) -> RubSettings {
        self.rub
    }

    /// Replace the rub settings from the current time on (loads and accelerations restart
    /// there, as after a set input). Validated; `enabled` is forced false when the model has
    /// no rub pair; the disc radius is the geometry's.
    pub fn set_rub_settings(&mut self, rub: RubSettings) -> Result<(), SimError> {
        check_rub_law(&rub.law, self.rub.law.disc_radius)?;
        self.rub = RubSettings {
            enabled: rub.enabled && self.rub_dofs.is_some(),
            law: rub.law,
        };
        self.inputs_changed = true;
        Ok(())
    }

    /// Free DOF value of u, v or a (`which` 0, 1, 2) at a node, 0 where the DOF does not exist or
    /// is constrained. Casing nodes of the point-mass variant all read the point mass.
    pub fn node_value(&self, s: Structure, node: usize, dof: Dof, which: usize) -> f64 {
        outputs::node_value(&self.model, &self.state, s, node, dof, which)
    }

    /// The rub pair's current state (zero forces when out of contact or disabled).
    pub fn rub_state(&self) -> &RubState {
        &self.state.rub
    }

    /// The rub torque about +z on a rotor (N m; negative opposes a positive spin).
    pub fn rub_torque(&self, rotor: Structure) -> f64 {
        outputs::rub_torque(self.rub_dofs.as_ref(), &self.state, rotor)
    }

    /// The reaction torque of the drive clamp of a rotor (N m about +z), 0 for free-free torsion.
    pub fn drive_torque(&self, rotor: Structure) -> f64 {
        outputs::drive_torque(&self.model, &self.clamps, &self.state, rotor)
    }

    /// Load carried by bearing j: `K (u_a - u_b) + C (v_a - v_b)` (N), the force end a exerts on
    /// end b (on the ground for a bearing to ground).
    pub fn bearing_force(&self, j: usize) -> [f64; 2] {
        outputs::bearing_force(&self.model, &self.state, j)
    }

    /// A spool's angle phi (rad); 0 for the casing.
    pub fn angle(&self, spool: Structure) -> f64 {
        outputs::angle(&self.state, spool)
    }

    /// Vibration energy `v^T M v / 2 + u^T K u / 2` (J).
    pub fn energy(&self) -> f64 {
        outputs::energy(&self.model, &self.state)
    }

    /// Everything needed to continue exactly, as numbers ([`snapshot`]): time, spool angles
    /// and speeds, u, v, a, loads, the inputs with their rates, the rub settings and the
    /// pending-restart flag.
    pub fn snapshot(&self) -> Vec<f64> {
        snapshot::snapshot(&self.state, &self.inputs, &self.rub, self.inputs_changed)
    }

    /// Restore [`Self::snapshot`] output after validating it (nothing changes if it is
    /// refused); the rub state is re-evaluated from it.
    pub fn restore(&mut self, x: &[f64]) -> Result<(), SimError> {
        let dims = (self.model.n(), self.b.ncols(), self.model.discs.len());
        let r = snapshot::restore(x, dims, self.rub.law.disc_radius, self.rub_dofs.is_some())?;
        self.state = r.state;
        self.inputs = r.inputs;
        self.rub = r.rub;
        self.state.rub = self.contact_at_state().unwrap_or_default();
        self.inputs_changed = r.pending;
        Ok(())
    }
}
