//! Craig-Bampton reduction (Craig and Bampton, "Coupling of substructures for dynamic
//! analyses", AIAA J. 6 (1968) 1313-1319) of the assembled model onto a set of boundary DOFs
//! kept physical and the lowest fixed-interface modes of the rest.
//!
//! With the free DOFs split into boundary b and interior i, the displacements are
//! `u = T q`, `q = [u_b; eta]`,
//!
//! ```text
//! T = [[I, 0], [Psi, Phi]],   Psi = -K_ii^-1 K_ib,   K_ii Phi = M_ii Phi Lambda,   Phi^T M_ii Phi = I,
//! ```
//!
//! Psi the constraint modes (the static shape of the interior for a unit boundary motion) and
//! Phi the k lowest modes of the interior with the boundary held, mass-normalised. Every matrix
//! of the model is projected once, `A_r = T^T A T` (the gyroscopic matrices per unit spin, so
//! that speed changes and run-ups stay valid), the load columns as `B_r = T^T B`. The boundary
//! DOFs are the first coordinates of q, in the order given. K_ii must be positive definite: the
//! boundary has to hold every rigid motion (the rotors' free torsion included); a boundary
//! that does not is refused.
//!
//! With every interior mode kept the reduction is a change of basis and the reduced model has
//! the full model's eigenvalues; `K_r = diag(K_bb + K_bi Psi, Lambda)` (the constraint modes
//! are K-orthogonal to the fixed-interface modes), `M_r`'s modal block is the identity.
//!
//! The modes come from the symmetric problem `L^-1 K_ii L^-T y = lambda y` (`M_ii = L L^T`),
//! whose rounding is that of its largest eigenvalue (the light rotary inertias make it large),
//! refined by a Rayleigh-Ritz step on their span; the entries of K_r and M_r that vanish by
//! construction are set to zero where they are rounding (below `ROUNDING` = 1e-12 of their
//! diagonal's scale), which keeps K_r block-diagonal for the integrator's sparse products.

use std::fmt;

use faer::linalg::solvers::Solve;
use faer::{Mat, Side};

use super::assembly::Model;
use super::geometry::Structure;
use super::layout::Dof;

/// The smallest share of a diagonal stiffness that a Cholesky pivot of K_ii may keep before the
/// interior counts as holding a rigid motion (see `reduce`).
const PIVOT_SHARE: f64 = 1e-10;

/// Relative size below which an entry of the reduced matrices that vanishes by construction
/// counts as rounding.
const ROUNDING: f64 = 1e-12;

/// Largest relative residual `||S y - lambda y|| / (||S||_F ||y||)` accepted for an eigenpair
/// of the scaled interior problem; a converged solver leaves about `n eps`.
pub const EIGEN_RESIDUAL: f64 = 1e-9;

/// Why a model cannot be reduced.
#[derive(Debug, Clone, PartialEq)]
pub enum ReductionError {
    /// More modes asked for than there are interior DOFs.
    TooManyModes { modes: usize, interior: usize },
    /// A boundary DOF that is not a free DOF of the model, or one given twice.
    BadBoundary { dof: usize, n: usize },
    /// `K_ii` is not positive definite: the boundary does not hold every rigid motion.
    InteriorNotDefinite { interior: usize },
    /// `M_ii` is not positive definite.
    MassNotDefinite { interior: usize },
    /// The eigen-decomposition of the interior failed.
    Eigen { interior: usize },
    /// An eigenpair of the interior does not satisfy its equation.
    Residual {
        interior: usize,
        eigenvalue: f64,
        residual: f64,
    },
}

impl fmt::Display for ReductionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReductionError::TooManyModes { modes, interior } => write!(
                f,
                "{modes} fixed-interface modes asked for, but the model has only {interior} \
                 interior DOFs (at most {interior}; 0 is the full model)"
            ),
            ReductionError::BadBoundary { dof, n } => write!(
                f,
                "boundary DOF {dof} is not a free DOF of the model (0..{n}) or is given twice"
            ),
            ReductionError::InteriorNotDefinite { interior } => write!(
                f,
                "the stiffness of the {interior} interior DOFs is not positive definite: the \
                 boundary DOFs do not hold every rigid motion of the model"
            ),
            ReductionError::MassNotDefinite { interior } => write!(
                f,
                "the mass of the {interior} interior DOFs is not positive definite"
            ),
            ReductionError::Eigen { interior } => write!(
                f,
                "the eigen-decomposition of the {interior} interior DOFs failed"
            ),
            ReductionError::Residual {
                interior,
                eigenvalue,
                residual,
            } => write!(
                f,
                "the eigen-decomposition of the {interior} interior DOFs did not converge: the \
                 eigenpair of lambda = {eigenvalue:e} has a relative residual \
                 |S y - lambda y| / (|S| |y|) of {residual:.1e}, above {EIGEN_RESIDUAL:e}"
            ),
        }
    }
}

impl std::error::Error for ReductionError {}

/// A Craig-Bampton reduced model.
#[derive(Debug, Clone)]
pub struct Reduction {
    /// Free DOFs kept physical, the first coordinates of q in this order.
    pub boundary: Vec<usize>,
    /// The other free DOFs, ascending.
    pub interior: Vec<usize>,
    /// `u = T q`, n x n_r (rows in the free numbering).
    pub t: Mat<f64>,
    /// Natural frequencies of the kept fixed-interface modes (rad/s), ascending.
    pub frequencies: Vec<f64>,
    pub m: Mat<f64>,
    pub k: Mat<f64>,
    pub c: Mat<f64>,
    pub g_lp: Mat<f64>,
    pub g_hp: Mat<f64>,
    /// `Phi^T M_ii` (k x n_i), the modal part of the projection of a full displacement.
    modal: Mat<f64>,
    /// `Psi` (n_i x n_b).
    psi: Mat<f64>,
    /// The reduced coordinate of each free DOF kept physical.
    coordinate_of: Vec<Option<usize>>,
    /// `max_i |T_ij|` for each reduced coordinate j: what a unit of it moves a free DOF at
    /// most (1 for a boundary DOF; 1 / sqrt(kg) for a mass-normalised mode).
    reach: Vec<f64>,
}

/// The DOFs the reduced model keeps physical: every disc's ux, uy, rz (the unbalance
/// coupling's DOFs; the rub disc's are also the rub's), the rub casing node's ux, uy and the
/// ux, uy of both ends of every bearing, in that order (each once), in the free numbering;
/// constrained ones are left out.
///
/// The bearings' ends are kept because their dampers are lumped: in the default geometry's
/// Table 2 case (b1 carries 6000 N s/m), leaving them to the fixed-interface modes takes more
/// than 100 of the 155 interior modes to bring the rub's spectrum lines within 0.5 % of the
/// full model; with them on the boundary, 16 modes do (24 bring them within 0.015 %). The
/// interior then falls apart into the structures' interiors, whose modes are found one
/// structure at a time: each mode stays in its structure and the reduced matrices sparse.
pub fn boundary_dofs(model: &Model) -> Vec<usize> {
    let l = &model.layout;
    let mut out: Vec<usize> = Vec::new();
    let mut add = |i: Option<usize>| {
        if let Some(i) = i
            && !out.contains(&i)
        {
            out.push(i);
        }
    };
    for d in &model.discs {
        for dof in [Dof::Ux, Dof::Uy, Dof::Rz] {
            add(l.free_dof(d.structure, d.node, dof));
        }
    }
    if let Some(r) = model.rub {
        for dof in [Dof::Ux, Dof::Uy] {
            add(l.free_dof(Structure::Casing, r.casing_node, dof));
        }
    }
    // Both ends of every bearing: the structures' interfaces, where the lumped bearing
    // dampers act (undamped fixed-interface modes represent a lumped damper inside them
    // poorly).
    for b in &model.bearings {
        for (s, node) in [Some(b.a), b.b].into_iter().flatten() {
            for dof in [Dof::Ux, Dof::Uy] {
                add(l.free_dof(s, node, dof));
            }
        }
    }
    out
}

/// The rows `rows` and columns `cols` of `a`.
fn block(a: &Mat<f64>, rows: &[usize], cols: &[usize]) -> Mat<f64> {
    Mat::from_fn(rows.len(), cols.len(), |i, j| a[(rows[i], cols[j])])
}

/// Reduce `model` onto `boundary` (free DOFs) and its `modes` lowest fixed-interface modes.
pub fn reduce(
    model: &Model,
    boundary: &[usize],
    modes: usize,
) -> Result<Reduction, ReductionError> {
    let n = model.n();
    let mut is_boundary = vec![false; n];
    for &b in boundary {
        match is_boundary.get_mut(b) {
            Some(slot) if !*slot => *slot = true,
            _ => return Err(ReductionError::BadBoundary { dof: b, n }),
        }
    }
    let interior: Vec<usize> = (0..n).filter(|&i| !is_boundary[i]).collect();
    let (nb, ni) = (boundary.len(), interior.len());
    if modes > ni {
        return Err(ReductionError::TooManyModes {
            modes,
            interior: ni,
        });
    }
    let k_ii = block(&model.k, &interior, &interior);
    let k_ib = block(&model.k, &interior, boundary);
    let m_ii = block(&model.m, &interior, &interior);
    let k_llt = k_ii
        .llt(Side::Lower)
        .map_err(|_| ReductionError::InteriorNotDefinite { interior: ni })?;
    // A rigid motion left in the interior makes K_ii singular, but rounding may still hand
    // Cholesky positive pivots of the size of the rounding. Each pivot L_jj^2 is the part of
    // K_jj that the DOFs before it do not hold: a rigid motion leaves rounding (about 1e-14 of
    // it), a real restraint far more than 1e-10 (both shipped models pass; the free-free test
    // below is refused only by this check on the default geometry).
    let l = k_llt.L();
    if (0..ni).any(|j| l[(j, j)] * l[(j, j)] < PIVOT_SHARE * k_ii[(j, j)]) {
        return Err(ReductionError::InteriorNotDefinite { interior: ni });
    }
    let psi = -k_llt.solve(&k_ib);

    let phi = interior_modes(&k_ii, &m_ii, modes)?;

    let nr = nb + modes;
    let mut t = Mat::<f64>::zeros(n, nr);
    for (j, &b) in boundary.iter().enumerate() {
        t[(b, j)] = 1.0;
    }
    for (r, &i) in interior.iter().enumerate() {
        for j in 0..nb {
            t[(i, j)] = psi[(r, j)];
        }
        for j in 0..modes {
            t[(i, nb + j)] = phi[(r, j)];
        }
    }
    let project = |a: &Mat<f64>| t.transpose() * a * &t;
    let modal = phi.transpose() * &m_ii;
    // The entries that vanish by construction (`K_r = diag(K_bb + K_bi Psi, Lambda)`, the
    // modal block of `M_r` the identity) are left with rounding, which fills K_r: entries
    // coupling a mode below ROUNDING of their diagonal's scale are set to zero. (With modes
    // near the interior's highest, the eigen-solver's rounding is larger than that; those
    // entries stay.)
    let mut k = project(&model.k);
    let mut m = project(&model.m);
    for a in nb..nr {
        for j in 0..nr {
            for x in [&mut k, &mut m] {
                let scale = (x[(a, a)] * x[(j, j)]).abs().sqrt();
                if j != a && x[(a, j)].abs() <= ROUNDING * scale {
                    x[(a, j)] = 0.0;
                    x[(j, a)] = 0.0;
                }
            }
        }
    }
    // The Rayleigh quotients: accurate to the rounding of each eigenvalue, whereas an
    // eigen-solver's eigenvalues carry that of the largest.
    let frequencies = (nb..nr).map(|a| k[(a, a)].max(0.0).sqrt()).collect();
    let reach = (0..nr)
        .map(|j| {
            t.col_as_slice(j)
                .iter()
                .fold(0.0, |m: f64, x| m.max(x.abs()))
        })
        .collect();
    Ok(Reduction {
        boundary: boundary.to_vec(),
        interior,
        frequencies,
        m,
        k,
        c: project(&model.c),
        g_lp: project(&model.g_lp),
        g_hp: project(&model.g_hp),
        t,
        modal,
        psi,
        coordinate_of: (0..n)
            .map(|i| boundary.iter().position(|&b| b == i))
            .collect(),
        reach,
    })
}

/// The parts of the interior that no stiffness or mass couples, as lists of interior indices
/// (with the bearings' ends on the boundary, each structure's interior is one).
fn parts(k: &Mat<f64>, m: &Mat<f64>) -> Vec<Vec<usize>> {
    let n = k.nrows();
    let mut root: Vec<usize> = (0..n).collect();
    fn find(root: &mut [usize], mut i: usize) -> usize {
        while root[i] != i {
            root[i] = root[root[i]];
            i = root[i];
        }
        i
    }
    for i in 0..n {
        for j in i + 1..n {
            if k[(i, j)] != 0.0 || k[(j, i)] != 0.0 || m[(i, j)] != 0.0 || m[(j, i)] != 0.0 {
                let (a, b) = (find(&mut root, i), find(&mut root, j));
                root[a.max(b)] = a.min(b);
            }
        }
    }
    let mut out: Vec<Vec<usize>> = Vec::new();
    let mut index = vec![usize::MAX; n];
    for i in 0..n {
        let r = find(&mut root, i);
        if index[r] == usize::MAX {
            index[r] = out.len();
            out.push(Vec::new());
        }
        out[index[r]].push(i);
    }
    out
}

/// The `modes` lowest modes of `(K, M)` (the interior's), mass-normalised, ascending, as the
/// columns of an n x modes matrix. Each uncoupled part of the interior is solved on its own,
/// so that each mode is confined to its part (exact zeros elsewhere).
fn interior_modes(k: &Mat<f64>, m: &Mat<f64>, modes: usize) -> Result<Mat<f64>, ReductionError> {
    let n = k.nrows();
    // Per part: its indices and its modes, from the symmetric L^-1 K L^-T y = lambda y with
    // M = L L^T.
    let mut solved: Vec<(Vec<usize>, Vec<f64>, Mat<f64>)> = Vec::new();
    for idx in parts(k, m) {
        let (kp, mp) = (block(k, &idx, &idx), block(m, &idx, &idx));
        let (vals, vecs) = pencil_eigen(kp, &mp, n)?;
        solved.push((idx, vals, vecs));
    }
    // The lowest eigenvalues over all parts, and how many each part gives.
    let mut all: Vec<(f64, usize)> = solved
        .iter()
        .enumerate()
        .flat_map(|(p, (_, vals, _))| vals.iter().map(move |&v| (v, p)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut count = vec![0; solved.len()];
    for &(_, p) in all.iter().take(modes) {
        count[p] += 1;
    }
    let mut cols: Vec<(f64, Vec<f64>)> = Vec::with_capacity(modes);
    for ((idx, _, vecs), &c) in solved.iter().zip(&count) {
        if c == 0 {
            continue;
        }
        let phi = Mat::from_fn(idx.len(), c, |i, j| vecs[(i, j)]);
        let (kp, mp) = (block(k, idx, idx), block(m, idx, idx));
        let phi = rayleigh_ritz(&phi, &kp, &mp)?;
        let kphi = &kp * &phi;
        for j in 0..c {
            let mut col = vec![0.0; n];
            for (r, &i) in idx.iter().enumerate() {
                col[i] = phi[(r, j)];
            }
            let q = (0..idx.len()).map(|r| phi[(r, j)] * kphi[(r, j)]).sum();
            cols.push((q, col));
        }
    }
    cols.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(Mat::from_fn(n, modes, |i, j| cols[j].1[i]))
}

/// Rotate the approximate modes `phi` of `(K, M)` within their span so that they are exactly
/// mass-normalised and K-orthogonal: the eigenvectors of the projected pencil
/// `(phi^T K phi, phi^T M phi)`, ascending in eigenvalue. (The modes of
/// the scaled problem `L^-1 K L^-T` carry the rounding of its largest eigenvalue, far above
/// the lowest ones for a model with light rotary inertias.)
fn rayleigh_ritz(phi: &Mat<f64>, k: &Mat<f64>, m: &Mat<f64>) -> Result<Mat<f64>, ReductionError> {
    let n = phi.ncols();
    let interior = phi.nrows();
    let sym = |a: Mat<f64>| Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let kp = sym(phi.transpose() * k * phi);
    let mp = sym(phi.transpose() * m * phi);
    let (_, q) = pencil_eigen(kp, &mp, interior)?;
    Ok(phi * q)
}

/// The eigenvalues (ascending) and M-normalised eigenvectors of the symmetric pencil (K, M),
/// from the symmetric `L^-1 K L^-T y = lambda y` with `M = L L^T` (symmetrised against
/// rounding) and `x = L^-T y`; `interior` is the interior's size, for the errors.
fn pencil_eigen(
    k: Mat<f64>,
    m: &Mat<f64>,
    interior: usize,
) -> Result<(Vec<f64>, Mat<f64>), ReductionError> {
    let n = k.nrows();
    let llt = m
        .llt(Side::Lower)
        .map_err(|_| ReductionError::MassNotDefinite { interior })?;
    let l = llt.L();
    let mut x = k;
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut s = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(s.as_mut());
    let s = Mat::from_fn(n, n, |i, j| 0.5 * (s[(i, j)] + s[(j, i)]));
    let eig = s
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| ReductionError::Eigen { interior })?;
    let vals: Vec<f64> = (0..n).map(|j| eig.S().column_vector()[j]).collect();
    let mut vecs = eig.U().to_owned();
    check_eigenpairs(&s, &vals, &vecs).map_err(|(eigenvalue, residual)| {
        ReductionError::Residual {
            interior,
            eigenvalue,
            residual,
        }
    })?;
    l.transpose().solve_upper_triangular_in_place(vecs.as_mut());
    Ok((vals, vecs))
}

/// The relative residual `||S y - lambda y||_2 / (||S||_F ||y||_2)` of each eigenpair
/// `(vals[j], column j of vecs)` of the symmetric S (NaN for a zero vector).
fn eigen_residuals(s: &Mat<f64>, vals: &[f64], vecs: &Mat<f64>) -> Vec<f64> {
    let sy = s * vecs;
    let norm = s.norm_l2();
    vals.iter()
        .enumerate()
        .map(|(j, &l)| {
            let (mut r2, mut y2) = (0.0, 0.0);
            for i in 0..s.nrows() {
                let y = vecs[(i, j)];
                r2 += (sy[(i, j)] - l * y).powi(2);
                y2 += y * y;
            }
            if y2 > 0.0 {
                r2.sqrt() / (norm * y2.sqrt())
            } else {
                f64::NAN
            }
        })
        .collect()
}

/// Every eigenpair against its equation ([`eigen_residuals`]): the eigenvalue and residual of
/// the first one above [`EIGEN_RESIDUAL`] (or not a number), if any.
fn check_eigenpairs(s: &Mat<f64>, vals: &[f64], vecs: &Mat<f64>) -> Result<(), (f64, f64)> {
    for (&l, r) in vals.iter().zip(eigen_residuals(s, vals, vecs)) {
        if r.is_nan() || r > EIGEN_RESIDUAL {
            return Err((l, r));
        }
    }
    Ok(())
}

impl Reduction {
    /// Number of reduced coordinates, boundary DOFs plus modes.
    pub fn n(&self) -> usize {
        self.t.ncols()
    }

    /// Number of fixed-interface modes kept.
    pub fn modes(&self) -> usize {
        self.t.ncols() - self.boundary.len()
    }

    /// The reduced coordinate of a free DOF kept physical.
    pub fn coordinate(&self, free: usize) -> Option<usize> {
        self.coordinate_of.get(free).copied().flatten()
    }

    /// [`Self::coordinate`] by search, for the unit test of the map.
    #[cfg(test)]
    fn coordinate_by_search(&self, free: usize) -> Option<usize> {
        self.boundary.iter().position(|&b| b == free)
    }

    /// `T^T B` of load columns B (n x m).
    pub fn project_columns(&self, b: &Mat<f64>) -> Mat<f64> {
        self.t.transpose() * b
    }

    /// The reduced coordinates of a full displacement u (free numbering): `u_b` and
    /// `eta = Phi^T M_ii (u_i - Psi u_b)`, exact for a u in the span of T.
    pub fn coordinates(&self, u: &[f64]) -> Vec<f64> {
        let nb = self.boundary.len();
        let ub: Vec<f64> = self.boundary.iter().map(|&b| u[b]).collect();
        let rel: Vec<f64> = self
            .interior
            .iter()
            .enumerate()
            .map(|(r, &i)| u[i] - (0..nb).map(|j| self.psi[(r, j)] * ub[j]).sum::<f64>())
            .collect();
        let mut q = ub;
        for j in 0..self.modes() {
            q.push((0..rel.len()).map(|r| self.modal[(j, r)] * rel[r]).sum());
        }
        q
    }

    /// A bound on the largest physical displacement `max_i |(T q)_i|` of reduced coordinates
    /// q, `sum_j max_i |T_ij| |q_j|`, in n_r operations (the modal coordinates are in
    /// m sqrt(kg), the boundary ones in m or rad, and `u = T q` costs n n_r).
    pub fn displacement_bound(&self, q: &[f64]) -> f64 {
        q.iter().zip(&self.reach).map(|(q, c)| q.abs() * c).sum()
    }

    /// `out = T q` (no allocation).
    pub fn expand(&self, q: &[f64], out: &mut [f64]) {
        out.fill(0.0);
        for (j, &qj) in q.iter().enumerate() {
            if qj != 0.0 {
                for (o, t) in out.iter_mut().zip(self.t.col_as_slice(j)) {
                    *o += t * qj;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eigenvalues(m: &Mat<f64>, k: &Mat<f64>) -> Vec<f64> {
        let llt = m.llt(Side::Lower).unwrap();
        let l = llt.L();
        let mut x = k.clone();
        l.solve_lower_triangular_in_place(x.as_mut());
        let mut y = x.transpose().to_owned();
        l.solve_lower_triangular_in_place(y.as_mut());
        let mut w = y.self_adjoint_eigenvalues(Side::Lower).unwrap();
        w.sort_by(f64::total_cmp);
        w
    }

    fn max_abs(a: &Mat<f64>) -> f64 {
        a.as_ref().norm_max()
    }

    #[test]
    fn boundary_holds_discs_and_the_rub_casing_node() {
        let model = Model::default_model();
        let b = boundary_dofs(&model);
        // Four discs' ux, uy (rz of the clamped turbine discs left out), two rz, two casing,
        // then the bearings' ends not among them.
        let l = &model.layout;
        for bearing in &model.bearings {
            for (s, node) in [Some(bearing.a), bearing.b].into_iter().flatten() {
                for dof in [Dof::Ux, Dof::Uy] {
                    assert!(b.contains(&l.free_dof(s, node, dof).unwrap()));
                }
            }
        }
        let mut unique = b.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), b.len());
        assert_eq!(b.len(), 26, "{b:?}");
        let r = model.rub.unwrap();
        let d = &model.discs[r.disc];
        assert_eq!(
            b[..3],
            [Dof::Ux, Dof::Uy, Dof::Rz]
                .map(|c| model.layout.free_dof(d.structure, d.node, c).unwrap())
        );
    }

    #[test]
    fn all_interior_modes_reproduce_the_full_eigenvalues() {
        let model = Model::default_model();
        let b = boundary_dofs(&model);
        let ni = model.n() - b.len();
        let r = reduce(&model, &b, ni).unwrap();
        let full = eigenvalues(&model.m, &model.k);
        let red = eigenvalues(&r.m, &r.k);
        assert_eq!(full.len(), red.len());
        for (i, (a, b)) in full.iter().zip(&red).enumerate() {
            assert!(
                (a - b).abs() <= 1e-8 * a.abs(),
                "eigenvalue {i}: {a} vs {b}"
            );
        }
    }

    #[test]
    fn craig_bampton_blocks() {
        let model = Model::default_model();
        let b = boundary_dofs(&model);
        let nb = b.len();
        let k = 10;
        let r = reduce(&model, &b, k).unwrap();
        assert_eq!((r.n(), r.modes()), (nb + k, k));
        // The boundary block of K_r is the Guyan (Schur complement) stiffness, the modal block
        // Lambda, and the two are uncoupled; the modal block of M_r is the identity.
        let ii = &r.interior;
        let k_bb = block(&model.k, &b, &b);
        let k_bi = block(&model.k, &b, ii);
        let k_ii = block(&model.k, ii, ii);
        let guyan = &k_bb - &k_bi * k_ii.llt(Side::Lower).unwrap().solve(k_bi.transpose());
        let scale = max_abs(&k_bb);
        let kr_bb = Mat::from_fn(nb, nb, |i, j| r.k[(i, j)]);
        assert!(max_abs(&(&kr_bb - &guyan)) <= 1e-9 * scale);
        // The modes' coupling in K_r and among themselves in M_r is zero, not rounding.
        for i in 0..nb {
            for j in 0..k {
                assert_eq!(r.k[(i, nb + j)], 0.0, "K_r[{i}, {}]", nb + j);
            }
        }
        for i in 0..k {
            for j in 0..k {
                if i != j {
                    assert_eq!(r.m[(nb + i, nb + j)], 0.0);
                    assert_eq!(r.k[(nb + i, nb + j)], 0.0);
                } else {
                    assert!((r.m[(nb + i, nb + i)] - 1.0).abs() < 1e-12);
                    assert_eq!(r.k[(nb + i, nb + i)].sqrt(), r.frequencies[i]);
                }
            }
        }
        assert!(
            r.frequencies
                .windows(2)
                .all(|w| w[0] <= w[1] * (1.0 + 1e-9))
        );
        // The Guyan mass T_c^T M T_c, T_c = [I; Psi], is the boundary block of M_r.
        let tc = Mat::from_fn(model.n(), nb, |i, j| r.t[(i, j)]);
        let guyan_m = tc.transpose() * &model.m * &tc;
        let mr_bb = Mat::from_fn(nb, nb, |i, j| r.m[(i, j)]);
        assert!(max_abs(&(&mr_bb - &guyan_m)) <= 1e-12 * max_abs(&guyan_m));
        // The blocks set by construction are what the projection gives, to rounding.
        let phi = Mat::from_fn(model.n(), k, |i, j| r.t[(i, nb + j)]);
        let kp = phi.transpose() * &model.k * &phi;
        let mp = phi.transpose() * &model.m * &phi;
        let top = r.frequencies[k - 1].powi(2);
        for i in 0..k {
            for j in 0..k {
                assert!(
                    (mp[(i, j)] - r.m[(nb + i, nb + j)]).abs() < 1e-9,
                    "M [{i}, {j}]"
                );
                let e = (kp[(i, j)] - r.k[(nb + i, nb + j)]).abs();
                assert!(e < 1e-8 * top, "K [{i}, {j}]: {e}");
            }
        }
        let kb = tc.transpose() * &model.k * &phi;
        assert!(max_abs(&kb) <= 1e-9 * scale, "K_b-eta {}", max_abs(&kb));
        // The projection recovers a projection recovers a displacement in the span of T.
        let q: Vec<f64> = (0..r.n()).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut u = vec![0.0; model.n()];
        r.expand(&q, &mut u);
        let back = r.coordinates(&u);
        for i in 0..model.n() {
            assert_eq!(r.coordinate(i), r.coordinate_by_search(i));
        }
        for (a, b) in q.iter().zip(&back) {
            assert!((a - b).abs() < 1e-9, "{a} vs {b}");
        }
    }

    #[test]
    fn each_mode_lies_in_one_structure_and_the_reduced_matrices_stay_sparse() {
        let model = Model::default_model();
        let b = boundary_dofs(&model);
        let r = reduce(&model, &b, 24).unwrap();
        let nb = b.len();
        let structure = |i: usize| model.layout.describe_free(i).unwrap().0;
        for j in nb..r.n() {
            let mut at = (0..model.n())
                .filter(|&i| r.t[(i, j)] != 0.0)
                .map(structure);
            let first = at.next().unwrap();
            assert!(at.all(|s| s == first), "mode {} spans structures", j - nb);
        }
        // The LP gyroscopic matrix couples no HP or casing mode.
        for j in nb..r.n() {
            let s = (0..model.n()).find(|&i| r.t[(i, j)] != 0.0).map(structure);
            if s != Some(Structure::Lp) {
                assert!((0..r.n()).all(|i| r.g_lp[(i, j)] == 0.0), "mode {}", j - nb);
            }
        }
        let nz = |a: &Mat<f64>| {
            (0..r.n())
                .flat_map(|i| (0..r.n()).map(move |j| (i, j)))
                .filter(|&(i, j)| a[(i, j)] != 0.0)
                .count()
        };
        let d = &r.c + &r.g_lp + &r.g_hp;
        assert!(
            nz(&d) < r.n() * r.n() / 2,
            "{} of {}",
            nz(&d),
            r.n() * r.n()
        );
    }

    #[test]
    fn refuses_too_many_modes_and_a_boundary_without_the_rigid_motions() {
        let model = Model::default_model();
        let b = boundary_dofs(&model);
        let ni = model.n() - b.len();
        let e = reduce(&model, &b, ni + 1).unwrap_err();
        assert_eq!(
            e,
            ReductionError::TooManyModes {
                modes: ni + 1,
                interior: ni
            }
        );
        assert!(e.to_string().contains(&format!("only {ni} interior")));
        // Free-free torsion: a boundary without any rz leaves the rotors' free rotation inside.
        let g = crate::model::Geometry::default_model();
        let free = Model::build(
            &g,
            crate::model::ModelOptions {
                casing: crate::model::CasingModel::Beam,
                torsion: crate::model::TorsionBc::FreeFree,
            },
        )
        .unwrap();
        let lateral: Vec<usize> = boundary_dofs(&free)
            .into_iter()
            .filter(|&i| free.layout.describe_free(i).unwrap().2 != Dof::Rz)
            .collect();
        let e = reduce(&free, &lateral, 4).unwrap_err();
        assert!(
            matches!(e, ReductionError::InteriorNotDefinite { .. }),
            "{e}"
        );
        assert!(reduce(&free, &boundary_dofs(&free), 4).is_ok());
        assert!(matches!(
            reduce(&model, &[0, 0], 1),
            Err(ReductionError::BadBoundary { dof: 0, .. })
        ));
    }

    #[test]
    fn the_interior_eigenpairs_are_checked_against_their_equation() {
        // The scaled interior problem of the default model, solved as in `pencil_eigen`.
        let model = Model::default_model();
        let b = boundary_dofs(&model);
        let interior: Vec<usize> = (0..model.n()).filter(|i| !b.contains(i)).collect();
        let (k, m) = (
            block(&model.k, &interior, &interior),
            block(&model.m, &interior, &interior),
        );
        let l = m.llt(Side::Lower).unwrap();
        let mut x = k.clone();
        l.L().solve_lower_triangular_in_place(x.as_mut());
        let mut s = x.transpose().to_owned();
        l.L().solve_lower_triangular_in_place(s.as_mut());
        let s = Mat::from_fn(s.nrows(), s.ncols(), |i, j| 0.5 * (s[(i, j)] + s[(j, i)]));
        let eig = s.self_adjoint_eigen(Side::Lower).unwrap();
        let vals: Vec<f64> = (0..s.nrows()).map(|j| eig.S().column_vector()[j]).collect();
        let vecs = eig.U().to_owned();
        let worst = eigen_residuals(&s, &vals, &vecs)
            .into_iter()
            .fold(0.0, f64::max);
        assert!(worst < 1e-12, "{worst:e}");
        assert_eq!(check_eigenpairs(&s, &vals, &vecs), Ok(()));
        // A zero eigenvalue (what an unconverged solver leaves), another mode's vector, a
        // zero vector: each refused.
        let j = vals.len() / 2;
        let mut zero = vals.clone();
        zero[j] = 0.0;
        let (l, r) = check_eigenpairs(&s, &zero, &vecs).unwrap_err();
        assert_eq!(l, 0.0);
        assert!((r - vals[j].abs() / s.norm_l2()).abs() < 1e-9 * r, "{r:e}");
        let last = vals.len() - 1;
        assert!(vals[last] > 2.0 * vals[j]);
        let mut swapped = vecs.clone();
        let mut nothing = vecs.clone();
        for i in 0..s.nrows() {
            swapped[(i, j)] = vecs[(i, last)];
            nothing[(i, j)] = 0.0;
        }
        for v in [&swapped, &nothing] {
            assert!(check_eigenpairs(&s, &vals, v).is_err());
        }
        let e = ReductionError::Residual {
            interior: s.nrows(),
            eigenvalue: l,
            residual: r,
        }
        .to_string();
        assert!(
            e.contains("did not converge") && e.contains("residual"),
            "{e}"
        );
    }
}
