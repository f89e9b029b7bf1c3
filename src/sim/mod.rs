//! Simulation: parameters -> assembled model -> integrator, advanced in time with the rub law.
//! No FFI here; the FMU and the tests drive it the same way.
//!
//! Time stepping: a communication step H is split into `n = ceil(H / step)` equal sub-steps of
//! the HHT-alpha integrator ([`crate::solver::Integrator`]). The rub acts on five contact DOFs
//! (the rub disc's ux, uy, rz and the casing node's ux, uy) as a nonlinear element of the
//! integrator ([`crate::contact::RubElement`]); with the linear part condensed on them, a
//! sub-step is two banded solves plus a 5 x 5 Newton iteration with the law's exact tangent.
//!
//! The simulation is the one owner of time, the inputs and the rub settings. When an input or
//! a rub setting is set, the loads, contact forces and accelerations restart at the current
//! time from `M a = B p - D v - K u` before the next step (inputs are held from the
//! communication point on, so forces and accelerations jump there). A set that changes
//! nothing (the same value again) restarts nothing.
//!
//! Files: `config` (what is fixed at the build), `inputs` (inputs and rub settings, their
//! ranges and ramps), `loads` (the load columns B and the unbalance loads), `restart` (loads
//! and accelerations after an input jumped), `state`, `outputs` (what is reported), `reduced`
//! (the reduced-order option and the recovery of the full motion), `snapshot` (the state as
//! numbers), `error`, `limits` (the ranges, shared with the variable table).

mod config;
mod error;
mod inputs;
pub mod limits;
mod loads;
mod outputs;
mod reduced;
mod restart;
mod snapshot;
mod state;
#[cfg(test)]
mod tests;

use std::cell::RefCell;

use faer::{Mat, Side};

use crate::analysis::modal::Speeds;
use crate::analysis::response::unbalance_response;
use crate::contact::{RubElement, RubLaw, RubState};
use crate::model::{Dof, Model, ModelOptions, Reduction, TorsionBc};
use crate::solver::{
    ElementContext, Hht, Integrator, LinearSystem, NonlinearElement, Settings, Step, StepState,
};
use crate::unbalance::UnbalanceElement;
use error::step_error;
use inputs::{Inputs, SPEED_NAMES, check_rub_law, check_speed, same_rub};
use loads::{RubDofs, rotor_index};
use reduced::{Dofs, Motion, Need, Recovery, with_motion};
use state::State;

pub use crate::contact::{PENETRATION_LIMIT_FACTOR, PENETRATION_LIMIT_FLOOR};
pub use crate::model::Structure;
pub use config::{
    DEFAULT_STEP, DIVERGED_DISPLACEMENT, MAX_SUBSTEPS, REFACTOR_RELATIVE, STATE_LIMIT, SimConfig,
};
pub use error::{SimError, time};
pub use inputs::{InputValues, RubSettings};
pub use limits::{MAX_RUB_STIFFNESS, MAX_SPEED, SHORT_STEP_FRACTION};

/// Numbers after the state proper in a snapshot: the two cached factorisations' step sizes and
/// speeds, and the slot refactorised next.
const CACHE_KEYS: usize = 7;

pub struct Simulation {
    model: Model,
    config: SimConfig,
    /// The reduced model with `solver.modes` > 0; the integrator then steps its coordinates.
    reduction: Option<Reduction>,
    /// The full motion recovered from the reduced state, when an output asks for it.
    recovery: RefCell<Recovery>,
    /// The reduced model's state before the step being taken, to put back when the step's
    /// physical displacements are beyond the divergence limit (empty for the full model).
    before: StepState,
    /// The load columns of the stepped system (`T^T B` when reduced).
    b: Mat<f64>,
    rub_dofs: Option<RubDofs>,
    rub: RubSettings,
    /// The unbalances' coupling element, with the coupling on.
    unbalance: Option<UnbalanceElement>,
    /// Discs whose twist is a rotor's clamped drive DOF: their unbalance torque acts on the
    /// clamp (`(spool, disc)`).
    clamped_discs: Vec<(usize, usize)>,
    inputs: Inputs,
    state: State,
    integrator: Integrator,
    /// Each rotor's clamped drive DOF in the full numbering (for its reaction).
    clamps: [Option<usize>; 2],
    /// M^-1 of the stepped system, to restart the accelerations when the inputs jump.
    m_inv: Mat<f64>,
    /// `M^-1 B` in the coupling's columns, to restart the accelerations with its forces.
    m_inv_b: Mat<f64>,
    /// The coupling's forces during a restart (3 per disc).
    restart_forces: Vec<f64>,
    r0: Mat<f64>,
    /// Inputs or rub settings changed since the last step: the next step first re-evaluates
    /// the loads and accelerations at the current time with the new values.
    inputs_changed: bool,
}

/// The model's matrices, or the reduced model's, and the load columns as the integrator's
/// linear system.
/// Copy u, v, a and p of `from` into `to` (of the same sizes; no allocation).
fn keep(to: &mut StepState, from: &StepState) {
    to.u.copy_from(&from.u);
    to.v.copy_from(&from.v);
    to.a.copy_from(&from.a);
    to.p.copy_from(&from.p);
}

fn linear_system<'a>(
    model: &'a Model,
    reduction: Option<&'a Reduction>,
    b: &'a Mat<f64>,
) -> LinearSystem<'a> {
    match reduction {
        None => LinearSystem {
            m: &model.m,
            k: &model.k,
            c: &model.c,
            g_lp: &model.g_lp,
            g_hp: &model.g_hp,
            b,
        },
        Some(r) => LinearSystem {
            m: &r.m,
            k: &r.k,
            c: &r.c,
            g_lp: &r.g_lp,
            g_hp: &r.g_hp,
            b,
        },
    }
}

impl Simulation {
    /// Build the model and the integrator; the state starts at rest (or in the linear steady
    /// state) at `t0` with the given inputs and their rates. The rub settings come from the
    /// configuration (the geometry's rub pair and `rub_enabled`).
    pub fn new(config: SimConfig, t0: f64, inputs: InputValues) -> Result<Self, SimError> {
        let model = Model::build(
            &config.geometry,
            ModelOptions {
                casing: config.casing,
                torsion: config.torsion,
            },
        )?;
        Self::with_model(config, model, t0, inputs)
    }

    /// [`Self::new`] for a model already built from the configuration.
    fn with_model(
        config: SimConfig,
        model: Model,
        t0: f64,
        inputs: InputValues,
    ) -> Result<Self, SimError> {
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
        let reduction = reduced::build(&model, config.modes)?;
        let coordinate = |i: usize| match &reduction {
            None => Some(i),
            Some(r) => r.coordinate(i),
        };
        let n = reduction.as_ref().map_or(model.n(), Reduction::n);
        let coupled = config.unbalance_coupling;
        let (b, mut rub_dofs) = loads::load_columns(&model, coupled);
        let b = match &reduction {
            None => b,
            Some(r) => r.project_columns(&b),
        };
        if let Some(rd) = &mut rub_dofs {
            for d in &mut rd.at.dofs {
                *d = d.and_then(coordinate);
            }
        }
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
        let settings = Settings {
            hht: Hht {
                alpha: config.hht_alpha,
            },
            refactor_relative: config.refactor_relative,
            // The reduced model checks its physical displacements itself (the modal
            // coordinates are in m sqrt(kg)); the integrator still refuses a non-finite step.
            max_displacement: match &reduction {
                None => DIVERGED_DISPLACEMENT,
                Some(_) => f64::INFINITY,
            },
        };
        let mut clamped_discs = Vec::new();
        for (k, d) in model.discs.iter().enumerate() {
            let r = rotor_index(d.structure);
            if clamps[r].is_some()
                && clamps[r] == model.layout.full_dof(d.structure, d.node, Dof::Rz)
            {
                clamped_discs.push((r, k));
            }
        }
        // The integrator's buffers are sized for every element, acting or not.
        let sizing = rub_dofs.as_ref().map(|rd| RubElement::new(rub.law, rd.at));
        let unbalance = coupled.then(|| loads::unbalance_element(&model, coordinate));
        let mut elements: Vec<&dyn NonlinearElement> =
            sizing.iter().map(|e| e as &dyn NonlinearElement).collect();
        if let Some(u) = &unbalance {
            elements.push(u);
        }
        let integrator = Integrator::new(
            &linear_system(&model, reduction.as_ref(), &b),
            settings,
            config.step,
            inputs.speed,
            &elements,
        )
        .map_err(|e| step_error(&model, reduction.as_ref(), &rub.law, e, t0))?;
        let recovery = RefCell::new(match &reduction {
            Some(_) => Recovery::new(model.n()),
            None => Recovery::default(),
        });
        let before = match &reduction {
            Some(_) => StepState::rest(n, m_cols),
            None => StepState::rest(0, 0),
        };
        let mut sim = Simulation {
            reduction,
            recovery,
            before,
            b,
            rub_dofs,
            rub,
            unbalance,
            clamped_discs,
            state: State::rest(t0, inputs.speed, n, m_cols),
            inputs,
            integrator,
            clamps,
            m_inv: Mat::zeros(n, n),
            m_inv_b: Mat::zeros(0, 0),
            restart_forces: vec![0.0; 3 * model.discs.len()],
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
    /// input jump, [`Self::restart_loads`]).
    fn initialise(&mut self) -> Result<(), SimError> {
        for (name, v) in SPEED_NAMES.into_iter().zip(self.inputs.speed) {
            check_speed(name, v)?;
        }
        let n = self.model.n();
        self.state.omega = self.inputs.speed;
        let x = &mut self.state.x;
        x.u.fill(0.0);
        x.v.fill(0.0);
        if self.config.start_steady {
            let mut full = StepState::rest(n, 0);
            let x = &mut full;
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
                x.u[(i, 0)] = xl.re + xh.re;
                x.v[(i, 0)] = -(r.lp.omega * xl.im + r.hp.omega * xh.im);
            }
            match &self.reduction {
                None => {
                    self.state.x.u = full.u;
                    self.state.x.v = full.v;
                }
                Some(r) => reduced::coordinates(
                    r,
                    full.u.col_as_slice(0),
                    full.v.col_as_slice(0),
                    &mut self.state.x,
                ),
            }
        }
        let m = match &self.reduction {
            None => &self.model.m,
            Some(r) => &r.m,
        };
        let llt = m
            .llt(Side::Lower)
            .map_err(|_| SimError::BadState("mass matrix not positive definite".into()))?;
        self.m_inv = faer::linalg::solvers::DenseSolveCore::inverse(&llt);
        if let Some(u) = &self.unbalance {
            let cols = 3 * u.discs().len();
            self.m_inv_b = &self.m_inv * self.b.subcols(0, cols);
        }
        // M a0 = B p0 - D v0 - K u0.
        self.restart_loads()?;
        let finite = |m: &Mat<f64>| m.col_as_slice(0).iter().all(|x| x.is_finite());
        let x = &self.state.x;
        if !(finite(&x.u) && finite(&x.v) && finite(&x.a)) {
            return Err(SimError::NonFiniteStart);
        }
        Ok(())
    }

    /// The rub pair's state at the current state, if the rub is enabled and in contact.
    fn contact_at_state(&self) -> Option<RubState> {
        let rd = self.rub_dofs.as_ref().filter(|_| self.rub.enabled)?;
        let x = &self.state.x;
        let (q, qd) = rd.at.gather(x.u.col_as_slice(0), x.v.col_as_slice(0));
        let g = self
            .rub
            .law
            .evaluate(&q, &qd, self.state.omega[rd.at.spool]);
        g.in_contact.then_some(g)
    }

    /// Advance from [`Self::time`] by `h_comm`, in `ceil(h_comm / step)` equal sub-steps (the
    /// count is computed here, once); a step needing too many sub-steps is refused before
    /// anything changes, and so is one that is not a finite number > 0. A step too short to
    /// integrate ([`Self::is_short`]) only moves time, the spool angles and speeds on to
    /// `tc + h_comm`. On failure the state stays at the last completed sub-step and the error
    /// says why; [`Self::time`] is then the last successful time.
    pub fn advance(&mut self, h_comm: f64) -> Result<(), SimError> {
        if !(h_comm.is_finite() && h_comm > 0.0) {
            return Err(SimError::Config {
                name: "communication step".into(),
                value: h_comm,
                reason: "must be a finite number > 0 s".into(),
            });
        }
        let tc = self.state.t;
        if self.is_short(h_comm) {
            return self.pass(tc + h_comm);
        }
        let nsub = self.substeps(h_comm)?;
        let h = h_comm / nsub as f64;
        for k in 1..=nsub {
            let t1 = tc + h_comm * (k as f64 / nsub as f64);
            self.substep(h, t1)?;
        }
        Ok(())
    }

    /// Whether a communication step is too short to integrate: shorter than
    /// [`SHORT_STEP_FRACTION`] of `solver.step` (see there for why).
    pub fn is_short(&self, h_comm: f64) -> bool {
        h_comm < SHORT_STEP_FRACTION * self.config.step
    }

    /// Move on to t1 over a step too short to integrate: the spool angles and speeds follow
    /// their inputs, the displacements, velocities, accelerations, loads and the rub state are
    /// held (they change by about `omega (t1 - t)` relative, see [`SHORT_STEP_FRACTION`]).
    /// Inputs set before it still restart the loads at the next integrated step.
    fn pass(&mut self, t1: f64) -> Result<(), SimError> {
        let (omega1, _) = self.inputs.speeds_at(t1);
        for (name, v) in SPEED_NAMES.into_iter().zip(omega1) {
            check_speed(name, v)?;
        }
        let h = t1 - self.state.t;
        let omega0 = self.state.omega;
        for r in 0..2 {
            self.state.phi[r] += 0.5 * h * (omega0[r] + omega1[r]);
        }
        self.state.omega = omega1;
        self.state.t = t1;
        Ok(())
    }

    /// The number of internal steps for a communication step `h_comm`, `ceil(h_comm / step)`;
    /// an error beyond [`MAX_SUBSTEPS`].
    pub fn substeps(&self, h_comm: f64) -> Result<usize, SimError> {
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

    /// One integrator step of size h ending at t1; on an error the state is unchanged.
    fn substep(&mut self, h: f64, t1: f64) -> Result<(), SimError> {
        let (omega1, accel) = self.inputs.speeds_at(t1);
        for (name, v) in SPEED_NAMES.into_iter().zip(omega1) {
            check_speed(name, v)?;
        }
        if self.inputs_changed {
            self.restart_loads()?;
        }
        let omega0 = self.state.omega;
        let phi1 = [
            self.state.phi[0] + 0.5 * h * (omega0[0] + omega1[0]),
            self.state.phi[1] + 0.5 * h * (omega0[1] + omega1[1]),
        ];
        let end = ElementContext {
            t: t1,
            phi: phi1,
            omega: omega1,
            accel,
        };
        loads::external_loads(
            self.integrator.next_loads(),
            &self.model,
            &self.inputs,
            self.unbalance.is_some(),
            &end,
        );
        let step = Step {
            h,
            omega0,
            end,
            acted: self.state.rub.in_contact,
        };
        let mut rub = match &self.rub_dofs {
            Some(rd) if self.rub.enabled => Some(RubElement::new(self.rub.law, rd.at)),
            _ => None,
        };
        // The coupling acts from the first step with an unbalance; without one it leaves the
        // step as it was, so it is not given to the integrator at all.
        let unbalance = self.unbalance.as_mut().and_then(|u| {
            for k in 0..u.discs().len() {
                u.set_amount(k, self.inputs.unbalance_at(k, t1));
            }
            u.active().then_some(u)
        });
        let mut set: [Option<&mut dyn NonlinearElement>; 2] = [
            rub.as_mut().map(|e| e as &mut dyn NonlinearElement),
            unbalance.map(|e| e as &mut dyn NonlinearElement),
        ];
        let mut buf: [&mut dyn NonlinearElement; 2];
        let mut one: [&mut dyn NonlinearElement; 1];
        let elements: &mut [&mut dyn NonlinearElement] = match &mut set {
            [Some(a), Some(b)] => {
                buf = [*a, *b];
                &mut buf
            }
            [Some(a), None] | [None, Some(a)] => {
                one = [*a];
                &mut one
            }
            [None, None] => &mut [],
        };
        if self.reduction.is_some() {
            keep(&mut self.before, &self.state.x);
        }
        self.integrator
            .step(
                &linear_system(&self.model, self.reduction.as_ref(), &self.b),
                &mut self.state.x,
                &step,
                elements,
            )
            .map_err(|e| step_error(&self.model, self.reduction.as_ref(), &self.rub.law, e, t1))?;
        let recovery = self.recovery.get_mut();
        recovery.stale();
        if let Some(r) = &self.reduction
            && let Some(max) =
                recovery.diverged(r, self.state.x.u.col_as_slice(0), DIVERGED_DISPLACEMENT)
        {
            keep(&mut self.state.x, &self.before);
            recovery.stale();
            return Err(SimError::Diverged {
                t: t1,
                max_displacement: max,
            });
        }
        self.state.t = t1;
        self.state.phi = phi1;
        self.state.omega = omega1;
        self.state.rub = rub.map_or_else(RubState::default, |e| *e.state());
        Ok(())
    }

    pub fn time(&self) -> f64 {
        self.state.t
    }

    /// The assembled model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The reduced model the integrator steps (`solver.modes` > 0), `None` for the full model.
    pub fn reduction(&self) -> Option<&Reduction> {
        self.reduction.as_ref()
    }

    /// Single DOFs of the full motion.
    fn dofs(&self) -> Dofs<'_> {
        Dofs {
            reduction: self.reduction.as_ref(),
            recovery: &self.recovery,
            x: &self.state.x,
        }
    }

    /// Call `f` with the full motion, recovering what `need` asks for in the reduced model.
    fn motion<R>(&self, need: Need, f: impl FnOnce(&Motion<'_>) -> R) -> R {
        with_motion(
            self.reduction.as_ref(),
            &self.recovery,
            &self.state.x,
            need,
            f,
        )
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

    /// The inputs as last set: each value where its ramp starts (the value given by the last
    /// setter call, or where a rate change re-based it), with the rates. This is what an
    /// importer reads back from an input, whereas [`Self::inputs`] evaluates the ramps now.
    pub fn held_inputs(&self) -> InputValues {
        self.inputs.held()
    }

    /// Hold a spool's speed (rad/s) at `value` from the current time on (its rate zeroed; the
    /// other spool's ramp is re-based at the current time).
    pub fn set_speed(&mut self, spool: Structure, value: f64) -> Result<(), SimError> {
        self.inputs_changed |= self.inputs.set_speed(self.state.t, spool, value)?;
        Ok(())
    }

    /// Let a spool's speed change at `rate` (rad/s^2) from its value at the current time on.
    pub fn set_speed_rate(&mut self, spool: Structure, rate: f64) -> Result<(), SimError> {
        self.inputs_changed |= self.inputs.set_speed_rate(self.state.t, spool, rate)?;
        Ok(())
    }

    /// Hold disc `disc`'s unbalance (kg m) at `value` from the current time on (its rate
    /// zeroed).
    pub fn set_unbalance(&mut self, disc: usize, value: f64) -> Result<(), SimError> {
        self.inputs_changed |= self.inputs.set_unbalance(self.state.t, disc, value)?;
        Ok(())
    }

    /// Let disc `disc`'s unbalance change at `rate` (kg m/s) from its value at the current
    /// time on.
    pub fn set_unbalance_rate(&mut self, disc: usize, rate: f64) -> Result<(), SimError> {
        self.inputs_changed |= self.inputs.set_unbalance_rate(self.state.t, disc, rate)?;
        Ok(())
    }

    /// The tunable rub settings.
    pub fn rub_settings(&self) -> RubSettings {
        self.rub
    }

    /// Replace the rub settings from the current time on (loads and accelerations restart
    /// there, as after a set input; settings equal to the current ones, bit for bit, change
    /// nothing). Validated; `enabled` is forced false when the model has no rub pair; the disc
    /// radius is the geometry's.
    pub fn set_rub_settings(&mut self, rub: RubSettings) -> Result<(), SimError> {
        check_rub_law(&rub.law, self.rub.law.disc_radius)?;
        let rub = RubSettings {
            enabled: rub.enabled && self.rub_dofs.is_some(),
            law: rub.law,
        };
        if !same_rub(&rub, &self.rub) {
            self.rub = rub;
            self.inputs_changed = true;
        }
        Ok(())
    }

    /// Free DOF value of u, v or a (`which` 0, 1, 2) at a node, 0 where the DOF does not exist or
    /// is constrained. Casing nodes of the point-mass variant all read the point mass.
    pub fn node_value(&self, s: Structure, node: usize, dof: Dof, which: usize) -> f64 {
        outputs::node_value(&self.model, &self.dofs(), s, node, dof, which)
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
        let r = self.motion(reduced::UVA, |x| {
            outputs::drive_torque(&self.model, &self.clamps, x, rotor)
        });
        // The clamp also balances the unbalance torque of a disc on the clamped twist.
        self.clamped_discs
            .iter()
            .filter(|&&(spool, _)| spool == rotor_index(rotor))
            .fold(r, |r, &(_, k)| r - self.unbalance_torque(k))
    }

    /// The unbalance torque `T_z = U (x'' sin psi - y'' cos psi)` on disc k's twist (N m about
    /// +z), 0 without the coupling ([`crate::unbalance`]).
    pub fn unbalance_torque(&self, k: usize) -> f64 {
        match self.unbalance {
            Some(_) => self
                .state
                .x
                .p
                .col_as_slice(0)
                .get(3 * k + 2)
                .copied()
                .unwrap_or(0.0),
            None => 0.0,
        }
    }

    /// Power dissipated by all damping, `v^T C v` (W): bearings, Rayleigh and torsion.
    pub fn damping_power(&self) -> f64 {
        self.motion(reduced::V, |x| outputs::damping_power(&self.model, x))
    }

    /// Load carried by bearing j: `K (u_a - u_b) + C (v_a - v_b)` (N), the force end a exerts on
    /// end b (on the ground for a bearing to ground).
    pub fn bearing_force(&self, j: usize) -> [f64; 2] {
        outputs::bearing_force(&self.model, &self.dofs(), j)
    }

    /// A spool's angle phi (rad); 0 for the casing.
    pub fn angle(&self, spool: Structure) -> f64 {
        outputs::angle(&self.state, spool)
    }

    /// Vibration energy `v^T M v / 2 + u^T K u / 2` (J).
    pub fn energy(&self) -> f64 {
        self.motion(reduced::UV, |x| outputs::energy(&self.model, x))
    }

    /// Everything needed to continue exactly, as numbers ([`snapshot`]): time, spool angles
    /// and speeds, u, v, a, loads, the inputs with their rates, the rub settings, the
    /// pending-restart flag and the rub pair's state as the last step left it; then what the
    /// two cached factorisations were made for and the slot refactorised next ([`CACHE_KEYS`]
    /// numbers), which decide the effective matrix of the next steps.
    pub fn snapshot(&self) -> Vec<f64> {
        let mut x = snapshot::snapshot(&self.state, &self.inputs, &self.rub, self.inputs_changed);
        let (keys, lru) = self.integrator.cache_keys();
        for (h, [lp, hp]) in keys {
            x.extend([h, lp, hp]);
        }
        x.push(lru as f64);
        x
    }

    /// The stepped coordinates in words, for messages.
    fn describe_coordinates(&self) -> String {
        match &self.reduction {
            None => "the full model, `solver.modes` = 0".into(),
            Some(r) => format!(
                "{} boundary DOFs and {} modes, `solver.modes` = {}",
                r.boundary.len(),
                r.modes(),
                r.modes()
            ),
        }
    }

    /// Restore [`Self::snapshot`] output after validating it (nothing changes if it is
    /// refused; a factorisation that fails leaves only the cache changed); the cached
    /// factorisations are made for the saved keys (refactorised where they differ).
    pub fn restore(&mut self, x: &[f64]) -> Result<(), SimError> {
        let dims = (
            self.state.x.u.nrows(),
            self.b.ncols(),
            self.model.discs.len(),
        );
        let want = snapshot::len(dims.0, dims.1, dims.2) + CACHE_KEYS;
        if x.len() != want {
            // Another number of coordinates: a state of the full or a reduced model with another
            // `solver.modes`.
            let other = x.len().checked_sub(want - 3 * dims.0).map(|r| r / 3);
            return Err(SimError::BadState(match other {
                Some(n) if x.len() == want - 3 * dims.0 + 3 * n => format!(
                    "{} numbers, expected {want}: it is a state of a model with {n} \
                     coordinates, this one has {} ({}); `solver.modes` must be the same",
                    x.len(),
                    dims.0,
                    self.describe_coordinates(),
                ),
                _ => format!("{} numbers, expected {want}", x.len()),
            }));
        }
        let split = x.len() - CACHE_KEYS;
        let (x, tail) = x.split_at(split);
        // The displacements' range check applies to the physical ones (`T q` when reduced).
        let reduction = self.reduction.as_ref();
        let beyond = |q: &[f64]| match reduction {
            None => q
                .iter()
                .position(|v| v.abs() > DIVERGED_DISPLACEMENT)
                .map(|i| (i, q[i])),
            Some(r) => reduced::beyond(r, q, DIVERGED_DISPLACEMENT),
        };
        let r = snapshot::restore(
            x,
            dims,
            self.rub.law.disc_radius,
            self.rub_dofs.is_some(),
            beyond,
        )?;
        let key = |i: usize| (tail[3 * i], [tail[3 * i + 1], tail[3 * i + 2]]);
        let keys = [key(0), key(1)];
        let lru = tail[6];
        let good = |(h, w): (f64, [f64; 2])| {
            h.is_finite() && h > 0.0 && w.iter().all(|v| v.is_finite() && v.abs() <= MAX_SPEED)
        };
        if !(keys.into_iter().all(good) && (lru == 0.0 || lru == 1.0)) {
            return Err(SimError::BadState(format!(
                "the factorisation keys {tail:?} are not step sizes > 0, speeds within \
                 {MAX_SPEED} rad/s and a slot 0 or 1"
            )));
        }
        // The effective matrices the saved run was using, so that it continues bit for bit.
        let sys = linear_system(&self.model, self.reduction.as_ref(), &self.b);
        self.integrator
            .set_cache_keys(&sys, keys, lru as usize)
            .map_err(|e| {
                step_error(
                    &self.model,
                    self.reduction.as_ref(),
                    &self.rub.law,
                    e,
                    r.state.t,
                )
            })?;
        self.recovery.get_mut().stale();
        self.state = r.state;
        self.inputs = r.inputs;
        self.rub = r.rub;
        self.inputs_changed = r.pending;
        Ok(())
    }
}
