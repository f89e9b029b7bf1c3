//! The condensed Newton iteration for the nonlinear elements of a step.
//!
//! With the elements' forces `g_e` acting through their load columns `B_e`, the step's
//! displacements are `u1 = u_lin + (1 + alpha) sum_e S^-1 B_e g_e` ([`super::step`]).
//! Restricted to the union c of the elements' free DOFs, with `z = u1[c]`,
//! `P_e = (1 + alpha) (S^-1 B_e)[c, :]` and each element's coordinates gathered from z
//! (`G_e z`, zero for a constrained one), this is the small nonlinear system
//!
//! `r(z) = z - z_lin - sum_e P_e g_e(G_e z, G_e (vt + c1 (z - ut)), G_e c0 (z - ut)) = 0`,
//!
//! solved by Newton's method with the Jacobian `I + sum_e P_e (K_e + c1 C_e + c0 M_e) G_e`
//! from the elements' exact tangents, and a backtracking line search (halving the step while
//! |r| does not decrease, down to 1e-3) since the laws are only piecewise smooth (contact
//! onset). The iteration starts from the linear prediction plus the last step's forces; when
//! no element acts there and none acted at the start of the step, from the linear prediction
//! (directly, when the last step's forces are zero: then the step is linear unless an element
//! acts there). It stops when `|r| <= 1e-12 + 1e-10 |z|`, after at least one Newton step
//! whenever an element acts at the start. The start's residual is small in metres, but not its
//! forces: an acceleration-dependent force (the unbalance torque `U (x'' sin psi - y'' cos
//! psi)`) sees the start's error through `q'' = c0 (z - ut)`, amplified by
//! `c0 = 1 / (beta h^2)`. Accepting the start unchanged once its residual fell below the
//! tolerance (from about h = 5.5e-6 s on the Table 2 case) left the last step's forces in
//! place, a one-step lag: a constant unbalance-torque bias proportional to h and U^2, and a
//! twist error of first order in h.
//!
//! The union and every gathered matrix live in buffers sized when the integrator is built:
//! an iteration allocates nothing.

use std::ops::Range;

use super::dense::{add_scaled, gemm, gemv, lu_in_place, lu_solve, norm};
use super::element::{ElementContext, ElementResponse, LocalMotion, NonlinearElement};
use super::factor::LinearPart;

/// Newton iterations allowed per step before the step is refused.
pub const NEWTON_MAX_ITER: usize = 40;

/// Why the iteration gave no forces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NewtonError {
    /// It did not converge: the iterations done and the residual norm (m) reached.
    Diverged { iterations: usize, residual: f64 },
    /// Element `element` (its index in the set) has DOFs or load columns outside the system,
    /// or not one load column per coordinate.
    BadElement { element: usize },
}

/// One column of an element's `P_e T_e G_e` that lands in the Jacobian: union column
/// `target` gets the sum, in order, of a column of `P_e` times an entry of `T_e` over the
/// element's tangent entries `terms` (indices into [`Union::at`] and [`Union::pcol`]).
#[derive(Debug, Clone, PartialEq)]
struct JacColumn {
    target: usize,
    terms: Range<usize>,
}

/// The union of the elements' free DOFs and where each element's coordinates sit in it.
#[derive(Debug, Clone, Default)]
struct Union {
    /// The elements' DOF lists, concatenated, as given (to tell whether a set is the same).
    given: Vec<Option<usize>>,
    /// The declared tangent patterns, concatenated (to tell whether a set is the same).
    patterns: Vec<usize>,
    /// Start of each element's pattern in `patterns` (one entry more than elements), and
    /// whether it declared one.
    pattern_starts: Vec<usize>,
    declared: Vec<bool>,
    /// Free DOF of each condensed unknown, in order of first appearance.
    dofs: Vec<usize>,
    /// Position in `dofs` of each element's local coordinates, concatenated; a constrained
    /// one reads the slot after the last, held at zero.
    local: Vec<usize>,
    /// Start of each element's coordinates in `local` (one entry more than elements).
    starts: Vec<usize>,
    /// Start of each element's n x n tangent blocks (one entry more than elements).
    blocks: Vec<usize>,
    /// First load column of each element.
    columns: Vec<usize>,
    /// Every element's tangent entries that may be nonzero (all of them for an element that
    /// declares no pattern), in column-major order, concatenated: where each sits in the
    /// tangent buffers, and the offset in `p` of the column of `P_e` it multiplies.
    at: Vec<usize>,
    pcol: Vec<usize>,
    /// Start of each element's entries in `at` (one entry more than elements).
    entries: Vec<usize>,
    /// The Jacobian columns the entries feed: an element's free coordinates with entries,
    /// element by element, each element's in order.
    jac_columns: Vec<JacColumn>,
    /// Start of each element's in `jac_columns` (one entry more than elements), and whether
    /// its tangent may be dense (none listed: its product is formed whole).
    jac_starts: Vec<usize>,
    dense: Vec<bool>,
}

impl Union {
    /// Whether the union was built for these elements.
    fn same<'e>(&self, elements: impl Iterator<Item = &'e dyn NonlinearElement>) -> bool {
        let mut count = 0;
        for (e, el) in elements.enumerate() {
            let at = self.starts.get(e..e + 2);
            let (Some(&[a, b]), Some(&col)) = (at, self.columns.get(e)) else {
                return false;
            };
            let c = el.load_columns();
            if c.start != col || c.len() != b - a || el.dofs() != &self.given[a..b] {
                return false;
            }
            let (pa, pb) = (self.pattern_starts[e], self.pattern_starts[e + 1]);
            let same_pattern = match el.tangent_pattern() {
                Some(p) => self.declared[e] && p == &self.patterns[pa..pb],
                None => !self.declared[e],
            };
            if !same_pattern {
                return false;
            }
            count += 1;
        }
        count == self.columns.len()
    }

    /// The union for these elements in a system of n DOFs and `cols` load columns.
    fn build<'e>(
        &mut self,
        elements: impl Iterator<Item = &'e dyn NonlinearElement> + Clone,
        n: usize,
        cols: usize,
    ) -> Result<(), NewtonError> {
        self.given.clear();
        self.patterns.clear();
        self.pattern_starts.clear();
        self.declared.clear();
        self.dofs.clear();
        self.local.clear();
        self.starts.clear();
        self.blocks.clear();
        self.columns.clear();
        self.at.clear();
        self.pcol.clear();
        self.entries.clear();
        self.jac_columns.clear();
        self.jac_starts.clear();
        self.dense.clear();
        self.starts.push(0);
        self.blocks.push(0);
        self.pattern_starts.push(0);
        for (e, el) in elements.clone().enumerate() {
            let dofs = el.dofs();
            let c = el.load_columns();
            if c.len() != dofs.len() || c.end > cols || dofs.iter().flatten().any(|&i| i >= n) {
                return Err(NewtonError::BadElement { element: e });
            }
            let ne = dofs.len();
            let pattern = el.tangent_pattern();
            if let Some(p) = pattern {
                let increasing = p.windows(2).all(|w| w[0] < w[1]);
                if !increasing || p.last().is_some_and(|&x| x >= ne * ne) {
                    return Err(NewtonError::BadElement { element: e });
                }
                self.patterns.extend_from_slice(p);
            }
            self.declared.push(pattern.is_some());
            self.pattern_starts.push(self.patterns.len());
            self.given.extend_from_slice(dofs);
            for d in dofs {
                let at = d.map(|i| match self.dofs.iter().position(|&x| x == i) {
                    Some(p) => p,
                    None => {
                        self.dofs.push(i);
                        self.dofs.len() - 1
                    }
                });
                self.local.push(at.unwrap_or(usize::MAX));
            }
            self.starts.push(self.local.len());
            let last = self.blocks[self.blocks.len() - 1];
            self.blocks.push(last + ne * ne);
            self.columns.push(c.start);
        }
        // The constrained coordinates read the slot after the free ones.
        let m = self.dofs.len();
        for s in &mut self.local {
            *s = (*s).min(m);
        }
        self.entries.push(0);
        self.jac_starts.push(0);
        for e in 0..self.elements() {
            let (c, b) = (self.coords(e), self.block(e));
            let ne = c.len();
            let (pa, pb) = (self.pattern_starts[e], self.pattern_starts[e + 1]);
            let dense = 0..ne * ne;
            let pattern: &mut dyn Iterator<Item = usize> = if self.declared[e] {
                &mut self.patterns[pa..pb].iter().copied()
            } else {
                &mut dense.clone()
            };
            let first = self.at.len();
            for pos in pattern {
                let (row, col) = (pos % ne, pos / ne);
                let slot = self.local[c.start + col];
                let begins =
                    self.at.len() == first || (self.at[self.at.len() - 1] - b.start) / ne != col;
                self.at.push(b.start + pos);
                self.pcol.push((c.start + row) * m);
                if slot < m {
                    let target = slot;
                    let g = self.at.len() - 1;
                    match self.jac_columns.last_mut() {
                        Some(jc) if !begins && jc.target == target => jc.terms.end = g + 1,
                        _ => self.jac_columns.push(JacColumn {
                            target,
                            terms: g..g + 1,
                        }),
                    }
                }
            }
            self.entries.push(self.at.len());
            let dense = self.at.len() - first == ne * ne;
            if dense {
                self.jac_columns.truncate(self.jac_starts[e]);
            }
            self.jac_starts.push(self.jac_columns.len());
            self.dense.push(dense);
        }
        Ok(())
    }

    fn elements(&self) -> usize {
        self.columns.len()
    }

    fn coords(&self, e: usize) -> Range<usize> {
        self.starts[e]..self.starts[e + 1]
    }

    fn block(&self, e: usize) -> Range<usize> {
        self.blocks[e]..self.blocks[e + 1]
    }

    fn entries(&self, e: usize) -> Range<usize> {
        self.entries[e]..self.entries[e + 1]
    }
}

/// Evaluation buffers: the elements' local motion, forces and tangents.
#[derive(Debug, Clone, Default)]
struct Responses {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    force: Vec<f64>,
    stiffness: Vec<f64>,
    damping: Vec<f64>,
    mass: Vec<f64>,
    /// Whether an element's buffers may hold nonzeros (it acted at its last evaluation).
    dirty: Vec<bool>,
}

/// What the iteration needs from the linear part of the step.
pub(super) struct Linear<'a> {
    /// `S^-1 B`, `u_lin`, `ut` and `vt` at the DOFs.
    pub part: LinearPart<'a>,
    /// `1 + alpha`, `c0`, `c1`.
    pub a1: f64,
    pub c0: f64,
    pub c1: f64,
    /// The load amplitudes at the start of the step.
    pub p0: &'a [f64],
    /// Whether an element acted at the start of the step.
    pub acted: bool,
    /// Which factorisation `part` is of: a key that changes whenever its `S^-1 B` may have
    /// (the gathered `P_e` are kept while it stays the same).
    pub factor_key: (usize, u64),
}

/// The condensed Newton iteration and its buffers.
#[derive(Debug, Clone, Default)]
pub(super) struct Condensed {
    union: Union,
    ev: Responses,
    // Condensed vectors (m each; z, zn, qd and qdd with one slot more, held at zero, that
    // the constrained coordinates read).
    z_lin: Vec<f64>,
    ut: Vec<f64>,
    vt: Vec<f64>,
    z: Vec<f64>,
    zn: Vec<f64>,
    dz: Vec<f64>,
    r: Vec<f64>,
    rn: Vec<f64>,
    y: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    /// `P_e` side by side: m x (total coordinates), column-major.
    p: Vec<f64>,
    /// One element's `K + c1 C + c0 M` (n_e x n_e), and `P_e` times it (m x n_e).
    tangent: Vec<f64>,
    tg: Vec<f64>,
    /// The Jacobian (m x m), and the LU row swaps (m).
    jac: Vec<f64>,
    swaps: Vec<usize>,
    /// The factorisation `p` was gathered from, if it is current.
    p_key: Option<(usize, u64)>,
}

impl Condensed {
    /// Buffers for these elements in a system of n DOFs and `cols` load columns.
    pub fn new(
        elements: &[&dyn NonlinearElement],
        n: usize,
        cols: usize,
    ) -> Result<Self, NewtonError> {
        let mut c = Self::default();
        c.prepare(elements.iter().copied(), n, cols)?;
        Ok(c)
    }

    /// Lay the buffers out for these elements (nothing to do for the same set as before);
    /// allocates only if they need more room than any set before.
    fn prepare<'e>(
        &mut self,
        elements: impl Iterator<Item = &'e dyn NonlinearElement> + Clone,
        n: usize,
        cols: usize,
    ) -> Result<(), NewtonError> {
        if self.union.same(elements.clone()) {
            return Ok(());
        }
        self.p_key = None;
        self.union.build(elements, n, cols)?;
        let m = self.union.dofs.len();
        let local = self.union.local.len();
        let blocks = self.union.blocks[self.union.blocks.len() - 1];
        for v in [
            &mut self.z_lin,
            &mut self.ut,
            &mut self.vt,
            &mut self.dz,
            &mut self.r,
            &mut self.rn,
            &mut self.y,
        ] {
            v.resize(m, 0.0);
        }
        let widest = (0..self.union.elements())
            .map(|e| self.union.coords(e).len())
            .max()
            .unwrap_or(0);
        self.tangent.resize(widest * widest, 0.0);
        self.tg.resize(widest.max(1) * m, 0.0);
        for v in [&mut self.z, &mut self.zn, &mut self.qd, &mut self.qdd] {
            v.resize(m + 1, 0.0);
            v[m] = 0.0;
        }
        let ev = &mut self.ev;
        for v in [&mut ev.q, &mut ev.qd, &mut ev.qdd, &mut ev.force] {
            v.resize(local, 0.0);
        }
        for v in [&mut ev.stiffness, &mut ev.damping, &mut ev.mass] {
            v.resize(blocks, 0.0);
        }
        ev.dirty.clear();
        ev.dirty.resize(self.union.elements(), true);
        self.p.resize(m * local, 0.0);
        self.jac.resize(m * m, 0.0);
        self.swaps.resize(m, 0);
        Ok(())
    }

    /// Element e's forces at the last evaluation (the converged ones after [`Self::solve`]).
    pub fn forces(&self, e: usize) -> &[f64] {
        &self.ev.force[self.union.coords(e)]
    }

    /// First load column of element e.
    pub fn first_column(&self, e: usize) -> usize {
        self.union.columns[e]
    }

    /// Solve for the elements' forces at the end of the step.
    pub fn solve(
        &mut self,
        lin: &Linear<'_>,
        ctx: &ElementContext,
        elements: &mut [&mut dyn NonlinearElement],
    ) -> Result<(), NewtonError> {
        let (n, cols) = (lin.part.order(), lin.part.columns());
        self.prepare(elements.iter().map(|e| &**e), n, cols)?;
        let m = self.union.dofs.len();
        for (u, &i) in self.union.dofs.iter().enumerate() {
            self.z_lin[u] = lin.part.u_lin(i);
            self.ut[u] = lin.part.ut(i);
            self.vt[u] = lin.part.vt(i);
        }
        let forces_before = (0..self.union.elements()).any(|e| {
            let col0 = self.union.columns[e];
            let k = self.union.coords(e).len();
            lin.p0[col0..col0 + k].iter().any(|&g| g != 0.0)
        });
        let acts = if !forces_before && !lin.acted {
            // Nothing acted: the start is the linear prediction, and if no element acts there
            // either, the linear step stands (the residual is exactly zero).
            self.z[..m].copy_from_slice(&self.z_lin);
            if !self.evaluate(false, lin, ctx, elements) {
                return Ok(());
            }
            self.gather_p(lin);
            self.residual(false);
            true
        } else {
            // Start from the linear prediction plus the last step's forces.
            self.gather_p(lin);
            self.z[..m].copy_from_slice(&self.z_lin);
            for e in 0..self.union.elements() {
                let c = self.union.coords(e);
                let col0 = self.union.columns[e];
                let prev = &lin.p0[col0..col0 + c.len()];
                gemv(&mut self.y, &self.p[c.start * m..c.end * m], prev);
                for (z, y) in self.z.iter_mut().zip(&self.y) {
                    *z += y;
                }
            }
            let acts = self.evaluate(false, lin, ctx, elements);
            self.residual(false);
            if !acts && !lin.acted {
                // No element acts: the linear step stands if it stays so.
                self.z[..m].copy_from_slice(&self.z_lin);
                let acts = self.evaluate(false, lin, ctx, elements);
                self.residual(false);
                acts
            } else {
                acts
            }
        };
        // One Newton step at least where an element acts (see the module header).
        let mut it = 0;
        let mut residual = norm(&self.r);
        while (acts && it == 0) || residual > 1e-12 + 1e-10 * norm(&self.z[..m]) {
            it += 1;
            if it > NEWTON_MAX_ITER || !residual.is_finite() {
                return Err(NewtonError::Diverged {
                    iterations: it - 1,
                    residual,
                });
            }
            self.jacobian(lin.c0, lin.c1);
            for (d, r) in self.dz.iter_mut().zip(&self.r) {
                *d = -r;
            }
            lu_in_place(&mut self.jac, m, &mut self.swaps);
            if lu_solve(&self.jac, m, &self.swaps, &mut self.dz).is_err() {
                return Err(NewtonError::Diverged {
                    iterations: it,
                    residual,
                });
            }
            // Backtracking: the laws are only piecewise smooth.
            let mut lambda = 1.0;
            loop {
                for ((zn, z), dz) in self.zn.iter_mut().zip(&self.z).zip(&self.dz) {
                    *zn = z + dz * lambda;
                }
                self.evaluate(true, lin, ctx, elements);
                self.residual(true);
                let trial = norm(&self.rn);
                if trial < residual || trial == 0.0 || lambda < 1e-3 {
                    std::mem::swap(&mut self.z, &mut self.zn);
                    std::mem::swap(&mut self.r, &mut self.rn);
                    residual = trial;
                    break;
                }
                lambda *= 0.5;
            }
        }
        Ok(())
    }

    /// `P_e = (1 + alpha) (S^-1 B_e)[c, :]` side by side.
    fn gather_p(&mut self, lin: &Linear<'_>) {
        if self.p_key == Some(lin.factor_key) {
            return;
        }
        self.p_key = Some(lin.factor_key);
        let m = self.union.dofs.len();
        for e in 0..self.union.elements() {
            for (j, k) in self.union.coords(e).enumerate() {
                let c = self.union.columns[e] + j;
                let col = &mut self.p[k * m..(k + 1) * m];
                for (pu, &i) in col.iter_mut().zip(&self.union.dofs) {
                    *pu = lin.part.pb(i, c) * lin.a1;
                }
            }
        }
    }

    /// Evaluate every element at z (or at the trial point zn); `true` if one acts.
    fn evaluate(
        &mut self,
        trial: bool,
        lin: &Linear<'_>,
        ctx: &ElementContext,
        elements: &mut [&mut dyn NonlinearElement],
    ) -> bool {
        let z = if trial { &self.zn } else { &self.z };
        for (((qd, qdd), (z, ut)), vt) in self
            .qd
            .iter_mut()
            .zip(&mut self.qdd)
            .zip(z.iter().zip(&self.ut))
            .zip(&self.vt)
        {
            let w = z - ut;
            *qd = vt + w * lin.c1;
            *qdd = w * lin.c0;
        }
        let ev = &mut self.ev;
        let mut acts = false;
        for (e, el) in elements.iter_mut().enumerate() {
            let c = self.union.coords(e);
            for k in c.clone() {
                let at = self.union.local[k];
                ev.q[k] = z[at];
                ev.qd[k] = self.qd[at];
                ev.qdd[k] = self.qdd[at];
            }
            let b = self.union.block(e);
            let declared = self.union.declared[e];
            if ev.dirty[e] && !declared {
                ev.force[c.clone()].fill(0.0);
                for v in [&mut ev.stiffness, &mut ev.damping, &mut ev.mass] {
                    v[b.clone()].fill(0.0);
                }
            }
            let x = LocalMotion {
                q: &ev.q[c.clone()],
                qd: &ev.qd[c.clone()],
                qdd: &ev.qdd[c.clone()],
            };
            let mut out = ElementResponse {
                force: &mut ev.force[c.clone()],
                stiffness: &mut ev.stiffness[b.clone()],
                damping: &mut ev.damping[b.clone()],
                mass: &mut ev.mass[b],
            };
            let acting = el.evaluate(&x, ctx, &mut out);
            if !acting && ev.dirty[e] && declared {
                // It left its last forces and tangent in place: only its pattern may hold
                // nonzeros.
                ev.force[c].fill(0.0);
                for &at in &self.union.at[self.union.entries(e)] {
                    ev.stiffness[at] = 0.0;
                    ev.damping[at] = 0.0;
                    ev.mass[at] = 0.0;
                }
            }
            ev.dirty[e] = acting;
            acts |= acting;
        }
        acts
    }

    /// `r = z - z_lin - sum_e P_e g_e` at z (or rn at zn) from the last evaluation.
    fn residual(&mut self, trial: bool) {
        let m = self.union.dofs.len();
        let (z, r) = if trial {
            (&self.zn, &mut self.rn)
        } else {
            (&self.z, &mut self.r)
        };
        for ((r, z), zl) in r.iter_mut().zip(z).zip(&self.z_lin) {
            *r = z - zl;
        }
        for e in 0..self.union.elements() {
            let c = self.union.coords(e);
            gemv(
                &mut self.y,
                &self.p[c.start * m..c.end * m],
                &self.ev.force[c],
            );
            for (r, y) in r.iter_mut().zip(&self.y) {
                *r -= y;
            }
        }
    }

    /// `I + sum_e P_e (K_e + c1 C_e + c0 M_e) G_e` from the last evaluation.
    ///
    /// Column by column over the tangents' possible nonzeros, each product column summed in
    /// the order of `dense::gemm` (skipping zero entries of the tangent) and added to the
    /// union's column.
    fn jacobian(&mut self, c0: f64, c1: f64) {
        let m = self.union.dofs.len();
        let jac = &mut self.jac[..m * m];
        jac.fill(0.0);
        for d in jac.iter_mut().step_by(m + 1) {
            *d = 1.0;
        }
        for e in 0..self.union.elements() {
            let (js, je) = (self.union.jac_starts[e], self.union.jac_starts[e + 1]);
            if self.union.dense[e] {
                self.dense_product(e, c0, c1);
            } else {
                self.sparse_product(js..je, c0, c1);
            }
        }
    }

    /// Add element e's `P_e T_e G_e` to the Jacobian, T_e formed whole and `P_e T_e` by
    /// `dense::gemm`.
    fn dense_product(&mut self, e: usize, c0: f64, c1: f64) {
        let m = self.union.dofs.len();
        let c = self.union.coords(e);
        let ne = c.len();
        let b = self.union.block(e);
        let ev = &self.ev;
        let t = &mut self.tangent[..ne * ne];
        for (((t, k), cc), mm) in t
            .iter_mut()
            .zip(&ev.stiffness[b.clone()])
            .zip(&ev.damping[b.clone()])
            .zip(&ev.mass[b])
        {
            *t = k + cc * c1 + mm * c0;
        }
        let pe = &self.p[c.start * m..c.end * m];
        let pt = &mut self.tg[..ne * m];
        gemm(pt, pe, m, ne, t);
        for (j, k) in c.enumerate() {
            let u = self.union.local[k];
            if u < m {
                for (jac, p) in self.jac[u * m..(u + 1) * m]
                    .iter_mut()
                    .zip(&pt[j * m..(j + 1) * m])
                {
                    *jac += p;
                }
            }
        }
    }

    /// Add the Jacobian columns `columns` of [`Union::jac_columns`] (one element's), over its
    /// tangent pattern.
    fn sparse_product(&mut self, columns: Range<usize>, c0: f64, c1: f64) {
        let m = self.union.dofs.len();
        let ev = &self.ev;
        let (at, pcol) = (&self.union.at, &self.union.pcol);
        let tangent = |g: usize| {
            let i = at[g];
            ev.stiffness[i] + ev.damping[i] * c1 + ev.mass[i] * c0
        };
        for jc in &self.union.jac_columns[columns] {
            let col = &mut self.jac[jc.target * m..(jc.target + 1) * m];
            if jc.terms.len() == 1 {
                // One term: the sum is the product itself (the Jacobian's entries are never
                // a negative zero, so adding a zero of either sign leaves them as they are).
                let g = jc.terms.start;
                let t = tangent(g);
                if t != 0.0 {
                    add_scaled(col, &self.p[pcol[g]..], t);
                }
                continue;
            }
            let y = &mut self.tg[..m];
            y.fill(0.0);
            for g in jc.terms.clone() {
                let t = tangent(g);
                if t != 0.0 {
                    add_scaled(y, &self.p[pcol[g]..], t);
                }
            }
            for (j, y) in col.iter_mut().zip(y.iter()) {
                *j += y;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::tests::rng;

    /// An element with given DOFs, load columns from `first`, and tangent pattern.
    struct Shape {
        dofs: Vec<Option<usize>>,
        first: usize,
        pattern: Option<Vec<usize>>,
    }

    impl NonlinearElement for Shape {
        fn dofs(&self) -> &[Option<usize>] {
            &self.dofs
        }
        fn load_columns(&self) -> Range<usize> {
            self.first..self.first + self.dofs.len()
        }
        fn tangent_pattern(&self) -> Option<&[usize]> {
            self.pattern.as_deref()
        }
        fn evaluate(
            &mut self,
            _: &LocalMotion<'_>,
            _: &ElementContext,
            _: &mut ElementResponse<'_>,
        ) -> bool {
            false
        }
    }

    /// The Jacobian as it is defined: each element's dense `T_e = K_e + c1 C_e + c0 M_e`,
    /// `P_e T_e` by `dense::gemm` (skipping T's zeros), its columns added to the union's.
    fn reference(c: &Condensed, c0: f64, c1: f64) -> Vec<f64> {
        let u = &c.union;
        let m = u.dofs.len();
        let mut jac = vec![0.0; m * m];
        for d in jac.iter_mut().step_by(m + 1) {
            *d = 1.0;
        }
        for e in 0..u.elements() {
            let (cr, b) = (u.coords(e), u.block(e));
            let ne = cr.len();
            let t: Vec<f64> = b
                .map(|i| c.ev.stiffness[i] + c.ev.damping[i] * c1 + c.ev.mass[i] * c0)
                .collect();
            let mut pt = vec![0.0; ne * m];
            gemm(&mut pt, &c.p[cr.start * m..cr.end * m], m, ne, &t);
            for (j, k) in cr.enumerate() {
                if u.local[k] < m {
                    let col = &mut jac[u.local[k] * m..(u.local[k] + 1) * m];
                    for (x, p) in col.iter_mut().zip(&pt[j * m..(j + 1) * m]) {
                        *x += p;
                    }
                }
            }
        }
        jac
    }

    /// The Jacobian over the declared patterns equals the dense definition bit for bit, for
    /// elements sharing DOFs, with constrained coordinates, zeros in the pattern and an
    /// element without a pattern.
    #[test]
    fn jacobian_over_patterns_matches_the_dense_product() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || rng(&mut state);
        let elements = [
            Shape {
                dofs: vec![Some(3), Some(7), None, Some(1), Some(0)],
                first: 0,
                pattern: Some(vec![0, 2, 3, 7, 8, 11, 12, 13, 19, 24]),
            },
            Shape {
                dofs: vec![Some(7), Some(2), Some(3), None, Some(9), Some(5)],
                first: 5,
                pattern: Some(vec![1, 6, 8, 14, 15, 20, 21, 33, 35]),
            },
            Shape {
                dofs: vec![Some(4), Some(9), Some(8)],
                first: 11,
                pattern: None,
            },
        ];
        let set: Vec<&dyn NonlinearElement> = elements
            .iter()
            .map(|e| e as &dyn NonlinearElement)
            .collect();
        let mut c = Condensed::new(&set, 12, 14).unwrap();
        for _ in 0..20 {
            for v in &mut c.p {
                *v = next() * 10f64.powf(3.0 * next());
            }
            for (e, el) in elements.iter().enumerate() {
                let b = c.union.block(e);
                let entries: Vec<usize> = match &el.pattern {
                    Some(p) => p.iter().map(|&i| b.start + i).collect(),
                    None => b.collect(),
                };
                for i in entries {
                    for v in [&mut c.ev.stiffness, &mut c.ev.damping, &mut c.ev.mass] {
                        let x = next();
                        v[i] = if x > 0.6 { 0.0 } else { x * 1e4 };
                    }
                }
            }
            let (c0, c1) = (4.0e8 * (1.5 + next()), 2.0e4 * (1.5 + next()));
            c.jacobian(c0, c1);
            let m = c.union.dofs.len();
            let bits = |x: &[f64]| x.iter().map(|v| (v + 0.0).to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&c.jac[..m * m]), bits(&reference(&c, c0, c1)));
        }
    }
}
