//! Simulation: parameters -> assembled model -> integrator, advanced in time with the rub law.
//! No FFI here; the FMU and the tests drive it the same way.
//!
//! Time stepping: a communication step H is split into `n = ceil(H / step)` equal sub-steps of
//! the HHT-alpha integrator ([`crate::solver`]). The rub acts on five contact DOFs (disc 1's
//! ux, uy, rz and the casing node's ux, uy); with the linear part condensed on them, a sub-step is
//! two dense products plus a 5 x 5 Newton iteration with the law's exact tangent.

pub mod limits;

use std::fmt;

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par, Side};

use crate::analysis::modal::Speeds;
use crate::analysis::response::unbalance_response;
use crate::contact::{Mat5, RubLaw, RubState, Vec5};
use crate::model::{
    CasingModel, Dof, Geometry, Model, ModelError, ModelOptions, Structure, TorsionBc,
};
pub use limits::{MAX_RUB_STIFFNESS, MAX_SPEED, MIN_STEP};

use crate::solver::{Factorization, Hht, LinearSystem, Workspace, linear_predictor};

/// Everything that is fixed once the simulation is built.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    pub geometry: Geometry,
    pub casing: CasingModel,
    pub torsion: TorsionBc,
    /// Largest internal step (s).
    pub step: f64,
    /// HHT alpha in [-1/3, 0].
    pub hht_alpha: f64,
    /// Start from the linear steady unbalance response instead of rest.
    pub start_steady: bool,
    /// Whether the rub law acts (if the geometry has a rub pair).
    pub rub_enabled: bool,
    /// Relative speed change beyond which the effective matrix is refactorised (below it the
    /// gyroscopic difference is a lagged correction force, see [`crate::solver`]).
    pub refactor_relative: f64,
}

impl SimConfig {
    pub fn new(geometry: Geometry) -> Self {
        Self {
            torsion: geometry.torsion,
            geometry,
            casing: CasingModel::Beam,
            step: DEFAULT_STEP,
            hht_alpha: 0.0,
            start_steady: false,
            rub_enabled: true,
            refactor_relative: REFACTOR_RELATIVE,
        }
    }
}

/// The default internal step (s), from the convergence study (`scripts/convergence`).
pub const DEFAULT_STEP: f64 = 1e-4;

/// Newton iterations allowed per sub-step before the step is refused.
const NEWTON_MAX_ITER: usize = 40;
/// Default relative speed change beyond which the effective matrix is refactorised. The lagged
/// gyroscopic correction below it is accurate to about (dOmega / Omega) (omega h)^2 / 2 of the
/// gyroscopic force, 1e-4 of it for a 5 % change at omega h = 0.06.
pub const REFACTOR_RELATIVE: f64 = 0.05;
/// Speed (rad/s) below which the refactorisation threshold stops shrinking.
const REFACTOR_FLOOR: f64 = 10.0;
/// Displacement magnitude (m) beyond which a step counts as diverged.
pub const DIVERGED_DISPLACEMENT: f64 = 1.0;
/// A step is refused when the rub penetration exceeds this many clearances and
/// [`PENETRATION_LIMIT_FLOOR`]: the penalty law models local contact deformation, orders of
/// magnitude below the clearance (14 um against 100 um at the Table 2 peak).
pub const PENETRATION_LIMIT_FACTOR: f64 = 10.0;
/// Penetration (m) below which no step is refused, however small the clearance.
pub const PENETRATION_LIMIT_FLOOR: f64 = 1e-3;
/// Most internal steps one communication step may take (about 15 minutes of computing).
pub const MAX_SUBSTEPS: f64 = 1e8;
/// Magnitude beyond which a number in a restored state is refused as implausible.
const STATE_LIMIT: f64 = 1e100;

fn penetration_limit(clearance: f64) -> f64 {
    (PENETRATION_LIMIT_FACTOR * clearance).max(PENETRATION_LIMIT_FLOOR)
}

#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    Model(ModelError),
    Config {
        name: String,
        value: f64,
        reason: String,
    },
    /// Newton on the contact DOFs did not converge.
    NewtonDiverged {
        t: f64,
        iterations: usize,
        residual: f64,
    },
    /// The state became non-finite or absurdly large.
    Diverged {
        t: f64,
        max_displacement: f64,
    },
    /// The disc went absurdly far into the casing: the penalty law is outside its range.
    Penetration {
        t: f64,
        penetration: f64,
        clearance: f64,
        stiffness: f64,
    },
    /// The initial state (rest or the linear steady response) is not finite.
    NonFiniteStart,
    /// A communication step would need more internal steps than [`MAX_SUBSTEPS`].
    TooManySubsteps {
        h_comm: f64,
        step: f64,
    },
    /// A communication step shorter than [`MIN_STEP`].
    StepTooShort {
        h_comm: f64,
    },
    /// The effective matrix could not be factorised.
    Singular {
        h: f64,
    },
    BadState(String),
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Model(e) => e.fmt(f),
            SimError::Config {
                name,
                value,
                reason,
            } => write!(f, "`{name}` = {value}: {reason}"),
            SimError::NewtonDiverged {
                t,
                iterations,
                residual,
            } => write!(
                f,
                "the rub contact iteration did not converge at t = {} s ({iterations} iterations, \
                 residual {residual:.3e} m): reduce `solver.step` or `rub.stiffness`",
                time(*t)
            ),
            SimError::Diverged {
                t,
                max_displacement,
            } => write!(
                f,
                "the response diverged at t = {} s (displacement {max_displacement:.3e} m): check \
                 the speeds, unbalances and rub stiffness, or reduce `solver.step`",
                time(*t)
            ),
            SimError::Penetration {
                t,
                penetration,
                clearance,
                stiffness,
            } => write!(
                f,
                "the rub penetration reached {penetration:.3e} m at t = {} s, more than \
                 {PENETRATION_LIMIT_FACTOR} times the clearance {clearance:.3e} m (and more than \
                 {PENETRATION_LIMIT_FLOOR} m): the penalty rub law is far outside its range; \
                 lower the unbalances or the speeds, or raise `rub.stiffness` (now \
                 {stiffness:.3e} N/m)",
                time(*t)
            ),
            SimError::NonFiniteStart => write!(
                f,
                "the initial state is not finite: the stiffness, damping and mass parameters \
                 give no usable linear system at these speeds"
            ),
            SimError::TooManySubsteps { h_comm, step } => write!(
                f,
                "a communication step of {h_comm:e} s needs {:.3e} internal steps of \
                 `solver.step` = {step:e} s, more than {MAX_SUBSTEPS:e}: use shorter \
                 communication steps",
                h_comm / step
            ),
            SimError::StepTooShort { h_comm } => write!(
                f,
                "a communication step of {h_comm:e} s is shorter than {MIN_STEP:e} s, the \
                 shortest step the integrator takes: merge it into the next step"
            ),
            SimError::Singular { h } => {
                write!(
                    f,
                    "the effective matrix for the internal step {h:e} s cannot be factorised \
                     (singular or not finite): check the bearing stiffness and damping, \
                     `damping.alpha`, `damping.beta` and `solver.step`"
                )
            }
            SimError::BadState(s) => write!(f, "invalid simulation state: {s}"),
        }
    }
}

impl std::error::Error for SimError {}

impl From<ModelError> for SimError {
    fn from(e: ModelError) -> Self {
        SimError::Model(e)
    }
}

/// The rub pair's DOFs in the free numbering, and the load columns of its forces.
#[derive(Debug, Clone)]
struct RubDofs {
    /// Free DOF index of `[x_d, y_d, theta_d, x_c, y_c]` (`None` for a clamped twist).
    dof: [Option<usize>; 5],
    /// First load column of the contact forces in B.
    col: usize,
    /// The rotor the rub disc sits on.
    rotor: Structure,
}

/// Time-varying state of the simulation.
#[derive(Debug, Clone, PartialEq)]
struct State {
    t: f64,
    u: Mat<f64>,
    v: Mat<f64>,
    a: Mat<f64>,
    /// Spool angles (rad) and speeds (rad/s) at t.
    phi: [f64; 2],
    omega: [f64; 2],
    /// Load amplitudes at t (unbalance forces, then contact forces).
    p: Mat<f64>,
    rub: RubState,
}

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

/// The held inputs as ramps: values at their setting times and rates (speeds may ramp with
/// their derivatives).
#[derive(Debug, Clone, PartialEq)]
struct Inputs {
    /// Spool speeds (rad/s) at `t_set`, and their rates (rad/s^2).
    speed: [f64; 2],
    speed_rate: [f64; 2],
    t_set: f64,
    /// Unbalance of each disc (kg m) at `unbalance_t_set`, and its rate (kg m/s). A changing
    /// unbalance is treated quasi-statically (no d(U)/dt terms in the forcing).
    unbalance: Vec<f64>,
    unbalance_rate: Vec<f64>,
    unbalance_t_set: Vec<f64>,
}

/// The tunable rub settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RubSettings {
    pub enabled: bool,
    pub law: RubLaw,
}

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
    /// Free index of each rotor's clamped drive DOF row, as full index (for reactions).
    clamps: [Option<usize>; 2],
    /// M^-1, to restart the accelerations when the inputs jump.
    m_inv: Mat<f64>,
    r0: Mat<f64>,
    /// Inputs or rub settings changed since the last step: the next step first re-evaluates
    /// the loads and accelerations at the current time with the new values (inputs are held
    /// constant from the communication point on, so forces and accelerations jump there).
    inputs_changed: bool,
}

fn rotor_index(s: Structure) -> usize {
    match s {
        Structure::Hp => 1,
        _ => 0,
    }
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
        let nd = model.discs.len();

        // Load columns: ux, uy of each disc, then the five contact columns.
        let rub_pair = model.rub;
        let m_cols = 2 * nd + if rub_pair.is_some() { 5 } else { 0 };
        let mut b = Mat::<f64>::zeros(n, m_cols);
        for (k, d) in model.discs.iter().enumerate() {
            for (j, dof) in [Dof::Ux, Dof::Uy].into_iter().enumerate() {
                if let Some(i) = model.layout.free_dof(d.structure, d.node, dof) {
                    b[(i, 2 * k + j)] = 1.0;
                }
            }
        }
        let rub_dofs = rub_pair.map(|r| {
            let d = &model.discs[r.disc];
            let l = &model.layout;
            let dof = [
                l.free_dof(d.structure, d.node, Dof::Ux),
                l.free_dof(d.structure, d.node, Dof::Uy),
                l.free_dof(d.structure, d.node, Dof::Rz),
                l.free_dof(Structure::Casing, r.casing_node, Dof::Ux),
                l.free_dof(Structure::Casing, r.casing_node, Dof::Uy),
            ];
            let col = 2 * nd;
            for (j, i) in dof.iter().enumerate() {
                if let Some(i) = *i {
                    b[(i, col + j)] = 1.0;
                }
            }
            // Free-free torsion: inertia relief balances the rub torque by a drive torque spread
            // over the rotor in proportion to its polar inertia (consistent mass), so the net
            // torque on the rotor's rigid rotation is zero.
            if model.options.torsion == TorsionBc::FreeFree
                && let Some(lr) = l.structure(d.structure)
            {
                let rz: Vec<usize> = (0..lr.nodes())
                    .filter_map(|nd| l.free_dof(d.structure, nd, Dof::Rz))
                    .collect();
                let w: Vec<f64> = (0..n)
                    .map(|i| rz.iter().map(|&j| model.m[(i, j)]).sum())
                    .collect();
                let total: f64 = rz.iter().map(|&i| w[i]).sum();
                for &i in &rz {
                    b[(i, col + 2)] -= w[i] / total;
                }
            }
            RubDofs {
                dof,
                col,
                rotor: d.structure,
            }
        });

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
        let InputValues {
            speed,
            speed_rate,
            unbalance,
            unbalance_rate,
        } = inputs;
        for (what, len) in [
            ("unbalances", unbalance.len()),
            ("unbalance rates", unbalance_rate.len()),
        ] {
            if len != nd {
                return Err(SimError::BadState(format!("{len} {what} for {nd} discs")));
            }
        }
        for (r, (&w, &dw)) in speed.iter().zip(&speed_rate).enumerate() {
            check_speed(SPEED_NAMES[r], w)?;
            check_rate(SPEED_RATE_NAMES[r], dw)?;
        }
        for (k, (&u, &du)) in unbalance.iter().zip(&unbalance_rate).enumerate() {
            check_unbalance(k, u)?;
            check_rate(&format!("disc[{}].unbalance rate", k + 1), du)?;
        }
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
        let state = State {
            t: t0,
            u: Mat::zeros(n, 1),
            v: Mat::zeros(n, 1),
            a: Mat::zeros(n, 1),
            phi: [0.0, 0.0],
            omega: speed,
            p: Mat::zeros(m_cols, 1),
            rub: RubState::default(),
        };
        let mut sim = Simulation {
            hht,
            b,
            rub_dofs,
            rub,
            inputs: Inputs {
                speed,
                speed_rate,
                t_set: t0,
                unbalance_rate,
                unbalance_t_set: vec![t0; nd],
                unbalance,
            },
            state,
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
        let t0 = self.state.t;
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
        self.state.t = t0;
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

    fn fill_loads(
        &self,
        p: &mut Mat<f64>,
        t: f64,
        phi: [f64; 2],
        omega: [f64; 2],
        accel: [f64; 2],
    ) {
        for (k, d) in self.model.discs.iter().enumerate() {
            let r = rotor_index(d.structure);
            let (w, al) = (omega[r], accel[r]);
            let ang = phi[r] + d.unbalance_phase_rad;
            let i = &self.inputs;
            let u = (i.unbalance[k] + i.unbalance_rate[k] * (t - i.unbalance_t_set[k])).max(0.0);
            let (s, c) = ang.sin_cos();
            p[(2 * k, 0)] = u * (w * w * c + al * s);
            p[(2 * k + 1, 0)] = u * (w * w * s - al * c);
        }
    }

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

    fn spin_of_rub_rotor(&self, omega: [f64; 2]) -> f64 {
        self.rub_dofs
            .as_ref()
            .map_or(0.0, |r| omega[rotor_index(r.rotor)])
    }

    fn contact_at_state(&self) -> Option<RubState> {
        if !self.rub.enabled {
            return None;
        }
        let (q, qd) = self.contact_q(&self.state.u, &self.state.v)?;
        let g = self
            .rub
            .law
            .evaluate(&q, &qd, self.spin_of_rub_rotor(self.state.omega));
        g.in_contact.then_some(g)
    }

    /// Spool speeds and accelerations at time t from the held inputs.
    fn speeds_at(&self, t: f64) -> ([f64; 2], [f64; 2]) {
        let dt = t - self.inputs.t_set;
        let s = self.inputs.speed;
        let r = self.inputs.speed_rate;
        ([s[0] + r[0] * dt, s[1] + r[1] * dt], r)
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
        let (omega1, accel) = self.speeds_at(t1);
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
        self.fill_loads(&mut p1, t1, phi1, omega1, accel);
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
            if g.penetration > penetration_limit(law.clearance) {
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
        let (omega0, accel0) = self.speeds_at(t0);
        for (name, v) in SPEED_NAMES.into_iter().zip(omega0) {
            check_speed(name, v)?;
        }
        self.state.omega = omega0;
        let mut p = std::mem::replace(&mut self.state.p, Mat::new());
        self.fill_loads(&mut p, t0, self.state.phi, omega0, accel0);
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
        let t = self.state.t;
        let (speed, speed_rate) = self.speeds_at(t);
        let i = &self.inputs;
        let unbalance = (0..i.unbalance.len())
            .map(|k| self.unbalance_at(k, t))
            .collect();
        InputValues {
            speed,
            speed_rate,
            unbalance,
            unbalance_rate: i.unbalance_rate.clone(),
        }
    }

    /// Hold a spool's speed (rad/s) at `value` from the current time on (its rate zeroed; the
    /// other spool's ramp is re-based at the current time).
    pub fn set_speed(&mut self, spool: Structure, value: f64) -> Result<(), SimError> {
        let r = spool_index(spool, value)?;
        check_speed(SPEED_NAMES[r], value)?;
        self.rebase_speeds();
        self.inputs.speed[r] = value;
        self.inputs.speed_rate[r] = 0.0;
        self.inputs_changed = true;
        Ok(())
    }

    /// Let a spool's speed change at `rate` (rad/s^2) from its value at the current time on.
    pub fn set_speed_rate(&mut self, spool: Structure, rate: f64) -> Result<(), SimError> {
        let r = spool_index(spool, rate)?;
        check_rate(SPEED_RATE_NAMES[r], rate)?;
        self.rebase_speeds();
        self.inputs.speed_rate[r] = rate;
        self.inputs_changed = true;
        Ok(())
    }

    /// Hold disc `disc`'s unbalance (kg m) at `value` from the current time on (its rate
    /// zeroed).
    pub fn set_unbalance(&mut self, disc: usize, value: f64) -> Result<(), SimError> {
        self.disc_index(disc, value)?;
        check_unbalance(disc, value)?;
        let t = self.state.t;
        let i = &mut self.inputs;
        i.unbalance[disc] = value;
        i.unbalance_rate[disc] = 0.0;
        i.unbalance_t_set[disc] = t;
        self.inputs_changed = true;
        Ok(())
    }

    /// Let disc `disc`'s unbalance change at `rate` (kg m/s) from its value at the current
    /// time on.
    pub fn set_unbalance_rate(&mut self, disc: usize, rate: f64) -> Result<(), SimError> {
        self.disc_index(disc, rate)?;
        check_rate(&format!("disc[{}].unbalance rate", disc + 1), rate)?;
        let t = self.state.t;
        let u = self.unbalance_at(disc, t);
        let i = &mut self.inputs;
        i.unbalance[disc] = u;
        i.unbalance_rate[disc] = rate;
        i.unbalance_t_set[disc] = t;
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

    /// Re-base both speed ramps at the current time.
    fn rebase_speeds(&mut self) {
        let t = self.state.t;
        let (speed, _) = self.speeds_at(t);
        self.inputs.speed = speed;
        self.inputs.t_set = t;
    }

    /// Disc k's unbalance (kg m) at time t from the held ramp (never negative).
    fn unbalance_at(&self, k: usize, t: f64) -> f64 {
        let i = &self.inputs;
        (i.unbalance[k] + i.unbalance_rate[k] * (t - i.unbalance_t_set[k])).max(0.0)
    }

    /// `Ok` if `disc` is a disc of the model (`value` is the one being set, for the message).
    fn disc_index(&self, disc: usize, value: f64) -> Result<(), SimError> {
        let nd = self.inputs.unbalance.len();
        if disc < nd {
            Ok(())
        } else {
            Err(SimError::Config {
                name: format!("disc[{}].unbalance", disc + 1),
                value,
                reason: format!("the model has {nd} discs"),
            })
        }
    }

    /// Free DOF value of u, v or a (`which` 0, 1, 2) at a node, 0 where the DOF does not exist or
    /// is constrained. Casing nodes of the point-mass variant all read the point mass.
    pub fn node_value(&self, s: Structure, node: usize, dof: Dof, which: usize) -> f64 {
        let node = if s == Structure::Casing && self.model.options.casing == CasingModel::PointMass
        {
            0
        } else {
            node
        };
        let vec = [&self.state.u, &self.state.v, &self.state.a][which];
        self.model
            .layout
            .free_dof(s, node, dof)
            .map_or(0.0, |i| vec[(i, 0)])
    }

    /// The rub pair's current state (zero forces when out of contact or disabled).
    pub fn rub_state(&self) -> &RubState {
        &self.state.rub
    }

    /// The rub torque about +z on a rotor (N m; negative opposes a positive spin).
    pub fn rub_torque(&self, rotor: Structure) -> f64 {
        match &self.rub_dofs {
            Some(rd) if rd.rotor == rotor => self.state.rub.force[2],
            _ => 0.0,
        }
    }

    /// The reaction torque of the drive clamp of a rotor (N m about +z), 0 for free-free torsion.
    pub fn drive_torque(&self, rotor: Structure) -> f64 {
        let Some(c) = self.clamps[rotor_index(rotor)] else {
            return 0.0;
        };
        let full = &self.model.full;
        let mut r = 0.0;
        for (fi, &ff) in self.model.layout.full_of_free.iter().enumerate() {
            r += full.m[(c, ff)] * self.state.a[(fi, 0)]
                + full.c[(c, ff)] * self.state.v[(fi, 0)]
                + full.k[(c, ff)] * self.state.u[(fi, 0)];
        }
        r
    }

    /// Load carried by bearing j: `K (u_a - u_b) + C (v_a - v_b)` (N), the force end a exerts on
    /// end b (on the ground for a bearing to ground).
    pub fn bearing_force(&self, j: usize) -> [f64; 2] {
        let Some(b) = self.model.bearings.get(j) else {
            return [0.0, 0.0];
        };
        let pick = |which: usize, end: Option<(Structure, usize)>| -> [f64; 2] {
            end.map_or([0.0, 0.0], |(s, n)| {
                [
                    self.node_value(s, n, Dof::Ux, which),
                    self.node_value(s, n, Dof::Uy, which),
                ]
            })
        };
        let (ua, ub) = (pick(0, Some(b.a)), pick(0, b.b));
        let (va, vb) = (pick(1, Some(b.a)), pick(1, b.b));
        let du = nalgebra::Vector2::new(ua[0] - ub[0], ua[1] - ub[1]);
        let dv = nalgebra::Vector2::new(va[0] - vb[0], va[1] - vb[1]);
        let f = b.coefficients.k * du + b.coefficients.c * dv;
        [f[0], f[1]]
    }

    /// A spool's angle phi (rad); 0 for the casing.
    pub fn angle(&self, spool: Structure) -> f64 {
        match spool {
            Structure::Lp => self.state.phi[0],
            Structure::Hp => self.state.phi[1],
            Structure::Casing => 0.0,
        }
    }

    /// Vibration energy `v^T M v / 2 + u^T K u / 2` (J).
    pub fn energy(&self) -> f64 {
        let mv = &self.model.m * &self.state.v;
        let ku = &self.model.k * &self.state.u;
        let mut e = 0.0;
        for i in 0..self.model.n() {
            e += 0.5 * (self.state.v[(i, 0)] * mv[(i, 0)] + self.state.u[(i, 0)] * ku[(i, 0)]);
        }
        e
    }

    /// The state as numbers, for FMU state serialisation: time, spool angles and speeds, u, v,
    /// a, loads, the inputs (with their rates) and the tunable rub settings.
    pub fn snapshot(&self) -> Vec<f64> {
        let s = &self.state;
        let i = &self.inputs;
        let l = &self.rub.law;
        let mut out = vec![s.t, s.phi[0], s.phi[1], s.omega[0], s.omega[1]];
        for m in [&s.u, &s.v, &s.a, &s.p] {
            out.extend((0..m.nrows()).map(|k| m[(k, 0)]));
        }
        out.extend([
            i.speed[0],
            i.speed[1],
            i.speed_rate[0],
            i.speed_rate[1],
            i.t_set,
        ]);
        for v in [&i.unbalance, &i.unbalance_rate, &i.unbalance_t_set] {
            out.extend(v.iter().copied());
        }
        out.extend([
            f64::from(u8::from(self.rub.enabled)),
            l.stiffness,
            l.friction,
            l.clearance,
            l.offset[0],
            l.offset[1],
            l.regularisation,
            f64::from(u8::from(self.inputs_changed)),
        ]);
        out
    }

    /// Restore [`Self::snapshot`] output after validating it; the rub state is re-evaluated
    /// from it.
    pub fn restore(&mut self, x: &[f64]) -> Result<(), SimError> {
        let n = self.model.n();
        let m = self.b.ncols();
        let nd = self.model.discs.len();
        let want = 5 + 3 * n + m + 5 + 3 * nd + 8;
        if x.len() != want {
            return Err(SimError::BadState(format!(
                "{} numbers, expected {want}",
                x.len()
            )));
        }
        if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
            return Err(SimError::BadState(format!("number {bad} is not finite")));
        }
        // Finite but absurd numbers would make the outputs overflow: displacements as large as
        // a diverged step's are refused, everything else beyond STATE_LIMIT.
        let (u0, u1) = (5, 5 + n);
        if let Some(bad) = x[u0..u1]
            .iter()
            .position(|v| v.abs() > DIVERGED_DISPLACEMENT)
        {
            return Err(SimError::BadState(format!(
                "displacement {bad} = {:e} m is beyond {DIVERGED_DISPLACEMENT} m",
                x[u0 + bad]
            )));
        }
        if let Some(bad) = x.iter().position(|v| v.abs() > STATE_LIMIT) {
            return Err(SimError::BadState(format!(
                "number {bad} = {:e} is implausibly large",
                x[bad]
            )));
        }
        let mut it = x.iter().copied();
        let mut next = || it.next().expect("length checked");
        let (t, p0, p1, w0, w1) = (next(), next(), next(), next(), next());
        for w in [w0, w1] {
            check_speed("state speed", w)?;
        }
        let mut mats = [
            Mat::zeros(n, 1),
            Mat::zeros(n, 1),
            Mat::zeros(n, 1),
            Mat::zeros(m, 1),
        ];
        for mat in &mut mats {
            for k in 0..mat.nrows() {
                mat[(k, 0)] = next();
            }
        }
        let speed = [next(), next()];
        let rate = [next(), next()];
        let t_set = next();
        let mut vecs = [vec![0.0; nd], vec![0.0; nd], vec![0.0; nd]];
        for v in &mut vecs {
            for e in v.iter_mut() {
                *e = next();
            }
        }
        let enabled = next() != 0.0;
        let law = RubLaw {
            stiffness: next(),
            friction: next(),
            clearance: next(),
            offset: [next(), next()],
            disc_radius: self.rub.law.disc_radius,
            regularisation: next(),
        };
        let changed = next() != 0.0;
        check_rub_law(&law, self.rub.law.disc_radius)
            .map_err(|e| SimError::BadState(format!("rub settings out of range: {e}")))?;
        for w in speed {
            check_speed("state input speed", w)?;
        }
        if vecs[0].iter().any(|u| *u < 0.0) {
            return Err(SimError::BadState("negative unbalance".into()));
        }
        let [u, v, a, p] = mats;
        self.state = State {
            t,
            u,
            v,
            a,
            phi: [p0, p1],
            omega: [w0, w1],
            p,
            rub: RubState::default(),
        };
        let [unbalance, unbalance_rate, unbalance_t_set] = vecs;
        self.inputs = Inputs {
            speed,
            speed_rate: rate,
            t_set,
            unbalance,
            unbalance_rate,
            unbalance_t_set,
        };
        self.rub = RubSettings {
            enabled: enabled && self.rub_dofs.is_some(),
            law,
        };
        self.state.rub = self.contact_at_state().unwrap_or_default();
        self.inputs_changed = changed;
        Ok(())
    }
}

/// Names of the speed inputs and their rates, `[LP, HP]`, for messages.
const SPEED_NAMES: [&str; 2] = ["lp.speed", "hp.speed"];
const SPEED_RATE_NAMES: [&str; 2] = ["lp.speed rate", "hp.speed rate"];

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
fn check_rub_law(law: &RubLaw, disc_radius: f64) -> Result<(), SimError> {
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

fn check_speed(name: &str, v: f64) -> Result<(), SimError> {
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

/// A time or step size for a message: rounded to 10 significant digits, so that the binary
/// rounding of sums of steps (0.6384000000000004, 9.999999999998899e-5) does not show.
pub fn time(x: f64) -> String {
    let rounded: f64 = format!("{x:.9e}").parse().unwrap_or(x);
    if rounded == 0.0 || (1e-4..1e7).contains(&rounded.abs()) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}
