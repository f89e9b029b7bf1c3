//! One HHT-alpha step: the choice of the factorised effective matrix, the predictor, the
//! condensed Newton iteration for the nonlinear elements, the corrector, and accepting or
//! refusing the step.
//!
//! The load amplitudes at the end of the step split into the external ones (filled by the
//! caller into [`Integrator::next_loads`], zero in the elements' columns) and the elements'
//! forces, solved for. With `q = (1 + alpha) p1 - alpha p0` from the external part, the linear
//! part of the step gives `u_lin` ([`super::factor`]); then
//! `u1 = u_lin + (1 + alpha) sum_e S^-1 B_e g_e` with the forces g_e from the condensed
//! Newton iteration ([`super::newton`]), `a1 = c0 (u1 - ut)` and `v1 = vt + gamma h a1`.
//!
//! A step is refused, leaving the state as it was, when the iteration fails, when an element
//! ends outside the range its law models, or when the displacements are not finite or exceed
//! the divergence limit. Two factorisations are kept (two step sizes, or the speeds before
//! and after a refactorisation); one is refactorised in place when a speed moves by more than
//! `refactor_relative` of the factorised one (at least [`REFACTOR_FLOOR`] rad/s of it).

use faer::Mat;

use super::element::{ElementContext, NonlinearElement, OutOfRange};
use super::factor::{FactorError, Factorization, Predictor, coefficients};
use super::newton::{Condensed, NewtonError};
use super::system::{Hht, LinearSystem};

/// Speed (rad/s) below which the refactorisation threshold stops shrinking.
pub const REFACTOR_FLOOR: f64 = 10.0;

/// The integrator's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    pub hht: Hht,
    /// Relative speed change beyond which the effective matrix is refactorised.
    pub refactor_relative: f64,
    /// Displacement magnitude beyond which a step counts as diverged.
    pub max_displacement: f64,
}

/// The integrator's state at one time: displacements, velocities and accelerations (n x 1,
/// free DOFs) and the amplitudes of the load columns (m x 1).
#[derive(Debug, Clone, PartialEq)]
pub struct StepState {
    pub u: Mat<f64>,
    pub v: Mat<f64>,
    pub a: Mat<f64>,
    pub p: Mat<f64>,
}

impl StepState {
    /// At rest, for n DOFs and m load columns.
    pub fn rest(n: usize, m: usize) -> Self {
        Self {
            u: Mat::zeros(n, 1),
            v: Mat::zeros(n, 1),
            a: Mat::zeros(n, 1),
            p: Mat::zeros(m, 1),
        }
    }
}

/// One step: its size, the spool speeds at its start, the spool kinematics at its end, and
/// whether a nonlinear element acted at its start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    pub h: f64,
    pub omega0: [f64; 2],
    pub end: ElementContext,
    pub acted: bool,
}

/// Why a step was refused; the state is unchanged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepError {
    /// The effective matrix for a new step size or speed could not be factorised.
    Factor(FactorError),
    /// The condensed Newton iteration did not converge.
    Newton { iterations: usize, residual: f64 },
    /// Element `element` ended outside the range its law models.
    OutOfRange { element: usize, range: OutOfRange },
    /// The displacements are not finite or exceed the divergence limit.
    Diverged { max_displacement: f64 },
    /// Element `element` does not fit the system (DOFs or load columns outside it).
    BadElement { element: usize },
}

impl From<NewtonError> for StepError {
    fn from(e: NewtonError) -> Self {
        match e {
            NewtonError::Diverged {
                iterations,
                residual,
            } => StepError::Newton {
                iterations,
                residual,
            },
            NewtonError::BadElement { element } => StepError::BadElement { element },
        }
    }
}

/// The fixed-step HHT-alpha integrator with its factorisations and preallocated buffers.
#[derive(Debug, Clone)]
pub struct Integrator {
    settings: Settings,
    /// Two factorisations, and the less recently used slot.
    cache: [Factorization; 2],
    lru: usize,
    ws: Predictor,
    newton: Condensed,
    q: Vec<f64>,
    p_next: Mat<f64>,
}

impl Integrator {
    /// Factorise for step h at the speeds `omega`; the buffers are sized for these elements
    /// (all the integrator will be given; any subset of them may act in a step).
    pub fn new(
        sys: &LinearSystem<'_>,
        settings: Settings,
        h: f64,
        omega: [f64; 2],
        elements: &[&dyn NonlinearElement],
    ) -> Result<Self, StepError> {
        let f = Factorization::new(sys, settings.hht, h, omega).map_err(StepError::Factor)?;
        let (n, m) = (sys.m.nrows(), sys.b.ncols());
        let newton = Condensed::new(elements, n, m)?;
        let terms = m + elements.iter().map(|e| e.dofs().len()).sum::<usize>();
        let ws = Predictor::new(&f, terms);
        Ok(Self {
            settings,
            // The second slot, so that later refactorisations reuse memory.
            cache: [f.clone(), f],
            lru: 1,
            ws,
            newton,
            q: vec![0.0; m],
            p_next: Mat::zeros(m, 1),
        })
    }

    /// What the cached factorisations were made for, `(h, [LP, HP] speeds)` per slot, and the
    /// slot refactorised next: the hidden part of the state that decides which effective matrix
    /// a step uses (within the refactorisation threshold a cached one stands, with the lagged
    /// gyroscopic correction), so that a restored state can continue bit for bit. A slot left
    /// unusable by a failed refactorisation reports the other slot's key.
    pub fn cache_keys(&self) -> ([(f64, [f64; 2]); 2], usize) {
        let key = |f: &Factorization| (f.h(), f.speeds());
        let usable = |f: &Factorization| f.h().is_finite();
        let (a, b) = (&self.cache[0], &self.cache[1]);
        let keys = match (usable(a), usable(b)) {
            (true, true) | (false, false) => [key(a), key(b)],
            (true, false) => [key(a), key(a)],
            (false, true) => [key(b), key(b)],
        };
        (keys, self.lru)
    }

    /// Make the cache hold factorisations for these keys, slot by slot (a slot that already
    /// matches is kept), and `lru` the slot refactorised next.
    pub fn set_cache_keys(
        &mut self,
        sys: &LinearSystem<'_>,
        keys: [(f64, [f64; 2]); 2],
        lru: usize,
    ) -> Result<(), StepError> {
        for (f, (h, omega)) in self.cache.iter_mut().zip(keys) {
            if !f.matches(h, omega) {
                f.refactor(sys, self.settings.hht, h, omega)
                    .map_err(StepError::Factor)?;
            }
        }
        self.lru = lru.min(1);
        Ok(())
    }

    /// The load amplitudes at the end of the next step, for the caller to fill: the external
    /// loads, zero in the elements' columns.
    pub fn next_loads(&mut self) -> &mut Mat<f64> {
        &mut self.p_next
    }

    /// A factorisation for step h near the speeds `omega`: a cached one, or the least
    /// recently used slot refactorised in place (no allocation).
    fn factor(
        &mut self,
        sys: &LinearSystem<'_>,
        h: f64,
        omega: [f64; 2],
    ) -> Result<usize, FactorError> {
        let rel = self.settings.refactor_relative;
        let near = |f: &Factorization| {
            let fo = f.speeds();
            f.h() == h
                && (0..2).all(|r| (omega[r] - fo[r]).abs() <= rel * fo[r].abs().max(REFACTOR_FLOOR))
        };
        if let Some(i) = self.cache.iter().rposition(near) {
            return Ok(i);
        }
        if let Some(i) = self.cache.iter().position(|f| f.matches(h, omega)) {
            return Ok(i);
        }
        let slot = self.lru;
        self.cache[slot].refactor(sys, self.settings.hht, h, omega)?;
        Ok(slot)
    }

    /// Advance `x` by one step; on an error `x` is unchanged. The external loads at the end
    /// are in [`Self::next_loads`]; `elements` are those that act in this step (a subset of
    /// the ones the integrator was built for), evaluated with `step.end`.
    pub fn step(
        &mut self,
        sys: &LinearSystem<'_>,
        x: &mut StepState,
        step: &Step,
        elements: &mut [&mut dyn NonlinearElement],
    ) -> Result<(), StepError> {
        let h = step.h;
        let omega1 = step.end.omega;
        let idx = self.factor(sys, h, omega1).map_err(StepError::Factor)?;
        self.lru = 1 - idx.min(1);
        let f = &self.cache[idx];
        let hht = self.settings.hht;
        let alpha = hht.alpha;
        for ((q, p1), p0) in self
            .q
            .iter_mut()
            .zip(self.p_next.col_as_slice(0))
            .zip(x.p.col_as_slice(0))
        {
            *q = (1.0 + alpha) * p1 - alpha * p0;
        }
        f.predict(
            hht,
            &mut self.ws,
            x.u.col_as_slice(0),
            x.v.col_as_slice(0),
            x.a.col_as_slice(0),
            &self.q,
            step.omega0,
            omega1,
        );
        let gamma = hht.gamma();
        let (c0, c1) = coefficients(hht, h);

        if !elements.is_empty() {
            let lin = super::newton::Linear {
                part: f.linear_part(&self.ws),
                a1: 1.0 + alpha,
                c0,
                c1,
                p0: x.p.col_as_slice(0),
                acted: step.acted,
                factor_key: (idx, f.generation()),
            };
            self.newton.solve(&lin, &step.end, elements)?;
            for (element, el) in elements.iter().enumerate() {
                el.check()
                    .map_err(|range| StepError::OutOfRange { element, range })?;
            }
            let p1 = self.p_next.col_as_slice_mut(0);
            for e in 0..elements.len() {
                let col = self.newton.first_column(e);
                p1[col..col + self.newton.forces(e).len()].copy_from_slice(self.newton.forces(e));
            }
            // u1 = u_lin + (1 + alpha) S^-1 B_e g_e.
            for e in 0..elements.len() {
                let col = self.newton.first_column(e);
                for (j, &g) in self.newton.forces(e).iter().enumerate() {
                    let gj = (1.0 + alpha) * g;
                    if gj != 0.0 {
                        self.ws.add_term(col + j, gj);
                    }
                }
            }
        }

        // Accept only a finite, bounded step: a refused one leaves the state untouched.
        f.correct(&mut self.ws, self.settings.max_displacement, c0, gamma * h)
            .map_err(|max_displacement| StepError::Diverged { max_displacement })?;
        f.accept(
            &self.ws,
            x.u.col_as_slice_mut(0),
            x.v.col_as_slice_mut(0),
            x.a.col_as_slice_mut(0),
        );
        std::mem::swap(&mut x.p, &mut self.p_next);
        Ok(())
    }
}
