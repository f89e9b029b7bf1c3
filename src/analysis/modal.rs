//! Modal analysis: damped natural frequencies and mode shapes at given spool speeds.
//!
//! The first-order form of `M q'' + D q' + K q = 0`, `D = C + Omega_L G_lp + Omega_H G_hp`, is
//! `x' = A x` with `x = [q, q']` and `A = [[0, I], [-M^-1 K, -M^-1 D]]`. Each eigenvalue
//! `lambda = sigma + i omega_d` with `omega_d > 0` is one mode: damped frequency
//! `omega_d / 2 pi` and damping ratio `-sigma / |lambda|`. Real (overdamped) eigenvalues and the
//! rigid-body torsion modes of free-free torsion (|lambda| < [`RIGID_BODY_LIMIT`]) are omitted,
//! and so are modes damped beyond [`OVERDAMPED`].
//!
//! Labels, from the mode shape phi (the displacement half of the eigenvector):
//! - *type*: torsional if the modal kinetic energy `phi^H M phi` lies mostly in the `rz` DOFs;
//! - *structure*: LP, HP or casing, whichever holds most of that energy;
//! - *whirl*: with `x = Re(phi e^{i omega t})`, the orbit of a node turns about +z when
//!   `Im(conj(phi_ux) phi_uy) < 0`. Summed over the dominant structure's nodes, the whirl is
//!   forward when it turns the way the LP rotor spins (+z at zero speed), as is usual for
//!   dual-rotor engines: in counter-rotation a mode whirling with the HP spool is backward, and
//!   it is the HP unbalance that excites it. Degenerate pairs
//!   (isotropic systems at rest) are rotated within their eigenspace into the two circular
//!   whirls, so each pair is one forward and one backward mode.

use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{ComputeEigenvectors, EvdParams, SchurParams, evd_real, evd_scratch};
use faer::{Auto, Mat, Par, Side, Spec, c64};

use crate::model::{Dof, Model, Structure, TorsionBc};

/// Eigenvalues with |lambda| below this (rad/s) are rigid-body modes and are omitted.
pub const RIGID_BODY_LIMIT: f64 = 1e-2;

/// Two eigenvalues closer than this (relative) are one degenerate pair.
const DEGENERATE: f64 = 1e-5;

/// Modes with a damping ratio at or above this are overdamped in all but name (the stiffness-
/// proportional damping of the highest finite-element modes) and are omitted.
pub const OVERDAMPED: f64 = 0.99;

/// Largest relative residual `||A u - lambda u|| / (|lambda| ||u||)` accepted for an eigenpair
/// of the state matrix ([`eigen_residuals`]). Converged pairs of the shipped models stay below
/// 2e-8 at 3000 rev/min; at rest, where every lateral pair is exactly repeated, the vectors
/// computed for a repeated pair reach 1.5e-2 (its eigenvalue is accurate, and the labels use
/// the pair's span).
/// faer's Schur solver does not report a failure to converge: it leaves zero eigenvalues,
/// which the rigid-body filter would drop silently, and their residual is the lost mode's
/// |lambda| / RIGID_BODY_LIMIT, above 1e4 for any mode above 15 Hz.
pub const EIGEN_RESIDUAL: f64 = 0.1;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeType {
    Lateral,
    Torsional,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Whirl {
    Forward,
    Backward,
    /// Torsional modes.
    None,
}

impl ModeType {
    pub fn name(self) -> &'static str {
        match self {
            ModeType::Lateral => "lateral",
            ModeType::Torsional => "torsional",
        }
    }
}

impl Whirl {
    pub fn name(self) -> &'static str {
        match self {
            Whirl::Forward => "forward",
            Whirl::Backward => "backward",
            Whirl::None => "none",
        }
    }
}

/// The spin of each spool (rad/s, signed: positive about +z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Speeds {
    pub lp: f64,
    pub hp: f64,
}

impl Speeds {
    /// LP speed in rev/min and HP = eta * LP.
    pub fn from_rpm_ratio(lp_rpm: f64, eta: f64) -> Self {
        let lp = lp_rpm * std::f64::consts::PI / 30.0;
        Self { lp, hp: eta * lp }
    }
}

#[derive(Debug, Clone)]
pub struct Mode {
    /// Damped natural frequency (Hz).
    pub frequency_hz: f64,
    /// Damping ratio -Re(lambda) / |lambda|.
    pub damping_ratio: f64,
    pub eigenvalue: c64,
    pub mode_type: ModeType,
    pub structure: Structure,
    pub whirl: Whirl,
    /// Share of modal kinetic energy per structure, in `Structure::ALL` order.
    pub energy_share: [f64; 3],
    /// Share of modal kinetic energy in the torsion DOFs.
    pub torsion_share: f64,
    /// Displacement shape in the free DOFs of the model.
    pub shape: Vec<c64>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ModalError {
    /// The mass matrix is not positive definite.
    MassNotPositiveDefinite,
    /// The eigenvalue solver did not converge.
    EigenSolver(String),
    /// A speed is NaN or infinite.
    BadSpeed(f64),
    /// An eigenpair of the state matrix does not satisfy its equation: the eigenvalue solver
    /// did not converge.
    Residual { eigenvalue: c64, residual: f64 },
}

impl std::fmt::Display for ModalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModalError::MassNotPositiveDefinite => {
                write!(f, "the mass matrix is not positive definite")
            }
            ModalError::EigenSolver(e) => write!(f, "the eigenvalue solver failed: {e}"),
            ModalError::BadSpeed(v) => write!(f, "speed {v} rad/s is not a finite number"),
            ModalError::Residual {
                eigenvalue,
                residual,
            } => write!(
                f,
                "the eigenvalue solver did not converge: the eigenpair of lambda = {:e} {:+e}i \
                 has a relative residual |A u - lambda u| / (|lambda| |u|) of {residual:.1e}, above \
                 {EIGEN_RESIDUAL}",
                eigenvalue.re, eigenvalue.im
            ),
        }
    }
}

impl std::error::Error for ModalError {}

/// All oscillatory modes at the given spool speeds, ascending in undamped natural frequency |lambda|.
pub fn modes(model: &Model, speeds: Speeds) -> Result<Vec<Mode>, ModalError> {
    for v in [speeds.lp, speeds.hp] {
        if !v.is_finite() {
            return Err(ModalError::BadSpeed(v));
        }
    }
    let d = model.damping_gyroscopic(speeds.lp, speeds.hp);
    let mut raw = match inertia_relief(model) {
        None => eigenpairs(&model.m, &model.k, &d)?,
        Some(t) => {
            let tt = t.transpose();
            let project = |a: &Mat<f64>| tt * a * &t;
            let reduced = eigenpairs(&project(&model.m), &project(&model.k), &project(&d))?;
            reduced
                .into_iter()
                .map(|(l, r)| {
                    let rc = Mat::from_fn(r.len(), 1, |i, _| r[i]);
                    let tc = Mat::from_fn(t.nrows(), t.ncols(), |i, j| c64::new(t[(i, j)], 0.0));
                    let phi = &tc * &rc;
                    (l, (0..t.nrows()).map(|i| phi[(i, 0)]).collect())
                })
                .collect()
        }
    };
    // Ascending undamped natural frequency |lambda|, as is usual for Campbell diagrams.
    raw.sort_by(|x, y| x.0.norm().total_cmp(&y.0.norm()));

    let parts = Partition::new(model);
    let mut out: Vec<Mode> = Vec::with_capacity(raw.len());
    let mut i = 0;
    while i < raw.len() {
        let degenerate =
            i + 1 < raw.len() && (raw[i + 1].0 - raw[i].0).norm() <= DEGENERATE * raw[i].0.norm();
        if degenerate {
            let (l0, l1) = (raw[i].0, raw[i + 1].0);
            let (v0, v1) = parts.circularise(model, speeds, &raw[i].1, &raw[i + 1].1);
            out.push(parts.label(model, speeds, l0, v0));
            out.push(parts.label(model, speeds, l1, v1));
            i += 2;
        } else {
            let (l, v) = raw[i].clone();
            out.push(parts.label(model, speeds, l, v));
            i += 1;
        }
    }
    Ok(out)
}

/// Oscillatory eigenpairs `(lambda, phi)` of `M q'' + D q' + K q = 0`, unsorted.
fn eigenpairs(
    m: &Mat<f64>,
    k: &Mat<f64>,
    d: &Mat<f64>,
) -> Result<Vec<(c64, Vec<c64>)>, ModalError> {
    let n = m.nrows();
    // Symmetric scaling with M = L L^T: q = L^-T p turns the problem into
    // p'' + Ds p' + Ks p = 0, Ks = L^-1 K L^-T. The state [p, p'/s] with s^2 ~ max(Ks) keeps the
    // state matrix balanced, so the eigenvalue solver's absolute error is about eps times the
    // highest frequency. The relative error of the lowest frequencies still grows with the
    // square of the ratio of highest to lowest frequency: models with very light nodes on
    // very stiff springs lose digits there.
    let llt = m
        .llt(Side::Lower)
        .map_err(|_| ModalError::MassNotPositiveDefinite)?;
    let l = llt.L();
    // L^-1 A L^-T for a general (not necessarily symmetric) A: X = L^-1 A, then
    // X L^-T = (L^-1 X^T)^T.
    let congruence = |a: &Mat<f64>| {
        let mut x = a.clone();
        l.solve_lower_triangular_in_place(x.as_mut());
        let mut y = x.transpose().to_owned();
        l.solve_lower_triangular_in_place(y.as_mut());
        y.transpose().to_owned()
    };
    let ks = congruence(k);
    let ds = congruence(d);
    let scale = (0..n).map(|i| ks[(i, i)]).fold(1.0_f64, f64::max).sqrt();
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => {
            if j - n == i {
                scale
            } else {
                0.0
            }
        }
        (false, true) => -ks[(i - n, j)] / scale,
        (false, false) => -ds[(i - n, j - n)],
    });
    let (s, u) = real_eigen(&a)?;
    check_eigenpairs(&a, &s, &u)?;
    let back = |j: usize| {
        // phi = L^-T p, real and imaginary parts separately.
        let mut re = Mat::from_fn(n, 1, |i, _| u[(i, j)].re);
        let mut im = Mat::from_fn(n, 1, |i, _| u[(i, j)].im);
        l.transpose().solve_upper_triangular_in_place(re.as_mut());
        l.transpose().solve_upper_triangular_in_place(im.as_mut());
        (0..n)
            .map(|i| c64::new(re[(i, 0)], im[(i, 0)]))
            .collect::<Vec<_>>()
    };
    let raw: Vec<(c64, Vec<c64>)> = (0..2 * n)
        .filter(|&j| {
            let l = s[j];
            l.norm() >= RIGID_BODY_LIMIT && l.im > 1e-9 * l.norm() && -l.re < OVERDAMPED * l.norm()
        })
        .map(|j| (s[j], back(j)))
        .collect();
    Ok(raw)
}

/// Eigenvalues and right eigenvectors of a real square matrix, as `(lambda, U)` with the vector
/// of `lambda[j]` in column `j` of `U`; a complex pair is listed as both conjugates.
///
/// The real Schur form is computed by the unblocked double-shift QR (Francis steps with
/// exceptional shifts, at most `30 max(10, n)` steps in all), not by faer's default
/// blocked multishift QR with aggressive early deflation, which hangs on matrices with an
/// exactly repeated complex pair. That solver bubble-sorts the diagonal blocks of each deflation
/// window by `|t11| + sqrt(|t21 t12|)`, a measure that depends on the block's standardisation and
/// not only on its eigenvalues, and it restarts each pass up to the position after its last
/// exchange, so the range does not shrink when that exchange involved the last two blocks (the
/// sort of LAPACK's dlaqr3 shrinks it by a block every pass). Two 2x2 blocks of one repeated pair
/// differ in that measure by rounding only, and exchanging them gives back the same two
/// measures in the same order: they are exchanged again on every pass, forever. Every lateral
/// mode of a system with isotropic bearings at rest is such a pair (the x and y planes are the
/// same problem), so the default solver would hang at 0 rev/min, and the unblocked QR is used at
/// every speed: it never reorders blocks. It costs two to three times the blocked QR at the size
/// of the default model (334 states: about 70 ms against 30 ms).
fn real_eigen(a: &Mat<f64>) -> Result<(Vec<c64>, Mat<c64>), ModalError> {
    let n = a.nrows();
    let par = Par::Seq;
    let mut params: Spec<EvdParams, f64> = Spec::new(Auto::<f64>::auto());
    params.schur = SchurParams {
        // multishift_qr hands every matrix below this dimension to the unblocked QR.
        blocking_threshold: usize::MAX,
        ..Auto::<f64>::auto()
    };
    let mut s_re = Diag::<f64>::zeros(n);
    let mut s_im = Diag::<f64>::zeros(n);
    let mut ur = Mat::<f64>::zeros(n, n);
    let mut buf = MemBuffer::new(evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::Yes,
        par,
        params,
    ));
    evd_real(
        a.as_ref(),
        s_re.as_mut(),
        s_im.as_mut(),
        None,
        Some(ur.as_mut()),
        par,
        MemStack::new(&mut buf),
        params,
    )
    .map_err(|e| ModalError::EigenSolver(format!("{e:?}")))?;
    // A complex pair (j, j + 1) has lambda_j = re + i im with the vector ur_j + i ur_{j+1}, and
    // the conjugates at j + 1.
    let mut lambda = vec![c64::new(0.0, 0.0); n];
    let mut u = Mat::<c64>::zeros(n, n);
    let mut j = 0;
    while j < n {
        if s_im[j] == 0.0 || j + 1 == n {
            lambda[j] = c64::new(s_re[j], 0.0);
            for i in 0..n {
                u[(i, j)] = c64::new(ur[(i, j)], 0.0);
            }
            j += 1;
        } else {
            lambda[j] = c64::new(s_re[j], s_im[j]);
            lambda[j + 1] = lambda[j].conj();
            for i in 0..n {
                u[(i, j)] = c64::new(ur[(i, j)], ur[(i, j + 1)]);
                u[(i, j + 1)] = u[(i, j)].conj();
            }
            j += 2;
        }
    }
    Ok((lambda, u))
}

/// The relative residual `||a u - lambda u||_2 / (max(|lambda|, RIGID_BODY_LIMIT) ||u||_2)` of
/// each eigenpair `(lambda[j], column j of u)` of the real matrix `a` (NaN for a zero vector):
/// relative to the eigenvalue itself, so that a low mode is held to its own accuracy and a zero
/// eigenvalue left in place of a true one (|A u| of the order of that one's |lambda|) stands out.
pub fn eigen_residuals(a: &Mat<f64>, lambda: &[c64], u: &Mat<c64>) -> Vec<f64> {
    let n = a.nrows();
    let re = Mat::from_fn(n, u.ncols(), |i, j| u[(i, j)].re);
    let im = Mat::from_fn(n, u.ncols(), |i, j| u[(i, j)].im);
    let (are, aim) = (a * &re, a * &im);
    lambda
        .iter()
        .enumerate()
        .map(|(j, l)| {
            // (A - lambda) (x + i y) = (A x - a x + b y) + i (A y - a y - b x), lambda = a + i b.
            let (mut r2, mut u2) = (0.0, 0.0);
            for i in 0..n {
                let (x, y) = (re[(i, j)], im[(i, j)]);
                let rr = are[(i, j)] - l.re * x + l.im * y;
                let ri = aim[(i, j)] - l.re * y - l.im * x;
                r2 += rr * rr + ri * ri;
                u2 += x * x + y * y;
            }
            if u2 > 0.0 {
                r2.sqrt() / (l.norm().max(RIGID_BODY_LIMIT) * u2.sqrt())
            } else {
                f64::NAN
            }
        })
        .collect()
}

/// Every eigenpair of `a` against its equation ([`eigen_residuals`]): the first one whose
/// residual is above [`EIGEN_RESIDUAL`] or not a number is refused with
/// [`ModalError::Residual`].
pub fn check_eigenpairs(a: &Mat<f64>, lambda: &[c64], u: &Mat<c64>) -> Result<(), ModalError> {
    for (&eigenvalue, residual) in lambda.iter().zip(eigen_residuals(a, lambda, u)) {
        if residual.is_nan() || residual > EIGEN_RESIDUAL {
            return Err(ModalError::Residual {
                eigenvalue,
                residual,
            });
        }
    }
    Ok(())
}

/// With free-free torsion, the map `q = T r` onto the displacements whose torsion is
/// M-orthogonal to each rotor's rigid rotation (inertia relief: zero net angular momentum of the
/// elastic twist). It removes the rigid-body torsion modes exactly. `None` if nothing to remove.
fn inertia_relief(model: &Model) -> Option<Mat<f64>> {
    if model.options.torsion != TorsionBc::FreeFree {
        return None;
    }
    let n = model.n();
    // (reference DOF, constraint row w = M e) per rotor.
    let mut constraints = Vec::new();
    for s in [Structure::Lp, Structure::Hp] {
        let Some(l) = model.layout.structure(s) else {
            continue;
        };
        let dofs: Vec<usize> = (0..l.nodes())
            .filter_map(|nd| model.layout.free_dof(s, nd, Dof::Rz))
            .collect();
        if dofs.len() != l.nodes() {
            continue;
        }
        let w: Vec<f64> = (0..n)
            .map(|i| dofs.iter().map(|&j| model.m[(i, j)]).sum())
            .collect();
        constraints.push((dofs[0], w));
    }
    if constraints.is_empty() {
        return None;
    }
    let dropped: Vec<usize> = constraints.iter().map(|c| c.0).collect();
    let kept: Vec<usize> = (0..n).filter(|i| !dropped.contains(i)).collect();
    let mut t = Mat::<f64>::zeros(n, kept.len());
    for (col, &i) in kept.iter().enumerate() {
        t[(i, col)] = 1.0;
    }
    for (r, w) in &constraints {
        // w . q = 0 solved for the reference DOF; w vanishes on the other rotor's DOFs.
        for (col, &i) in kept.iter().enumerate() {
            t[(*r, col)] = -w[i] / w[*r];
        }
    }
    Some(t)
}

/// The first `count` modes (fewer if the model has fewer).
pub fn first_modes(model: &Model, speeds: Speeds, count: usize) -> Result<Vec<Mode>, ModalError> {
    let mut m = modes(model, speeds)?;
    m.truncate(count);
    Ok(m)
}

/// Which structure and DOF kind each free DOF belongs to, for energy shares and whirl sums.
struct Partition {
    structure: Vec<Structure>,
    dof: Vec<Dof>,
    node: Vec<usize>,
}

impl Partition {
    fn new(model: &Model) -> Self {
        let mut structure = Vec::new();
        let mut dof = Vec::new();
        let mut node = Vec::new();
        for &f in &model.layout.full_of_free {
            let (s, nd, d) = model.layout.describe_full(f);
            structure.push(s);
            dof.push(d);
            node.push(nd);
        }
        Self {
            structure,
            dof,
            node,
        }
    }

    fn index(s: Structure) -> usize {
        Structure::ALL.iter().position(|&x| x == s).unwrap()
    }

    /// Kinetic-energy shares per structure and in torsion. M couples no DOFs of different
    /// structures or of lateral and torsional kind, so the parts add up to phi^H M phi.
    fn energies(&self, model: &Model, v: &[c64]) -> ([f64; 3], f64) {
        let n = v.len();
        let mut by_structure = [0.0; 3];
        let mut torsion = 0.0;
        let mut total = 0.0;
        for i in 0..n {
            let mut mv = c64::new(0.0, 0.0);
            for (j, vj) in v.iter().enumerate() {
                let m = model.m[(i, j)];
                if m != 0.0 {
                    mv += vj * m;
                }
            }
            let e = (v[i].conj() * mv).re;
            by_structure[Self::index(self.structure[i])] += e;
            if self.dof[i] == Dof::Rz {
                torsion += e;
            }
            total += e;
        }
        let total = if total > 0.0 { total } else { 1.0 };
        (by_structure.map(|e| e / total), torsion / total)
    }

    /// Sign (+1 or -1) of the spin direction that defines forward whirl: the LP rotor's.
    fn spin_sign(speeds: Speeds) -> f64 {
        if speeds.lp < 0.0 { -1.0 } else { 1.0 }
    }

    /// sum over nodes of `s` of Im(conj(a_ux) b_uy) for shapes a, b (a Hermitian form).
    fn whirl_form(&self, s: Structure, a: &[c64], b: &[c64]) -> c64 {
        // Im(conj(ux) uy) = (conj(ux) uy - ux conj(uy)) / 2i, written as a^H W b.
        let mut acc = c64::new(0.0, 0.0);
        let half_i = c64::new(0.0, 0.5);
        for i in 0..a.len() {
            if self.structure[i] != s || self.dof[i] != Dof::Ux {
                continue;
            }
            // The Uy DOF of the same node follows Ux in the numbering.
            let j = i + 1;
            debug_assert!(self.dof[j] == Dof::Uy && self.node[j] == self.node[i]);
            acc += a[i].conj() * b[j] * (-half_i) + a[j].conj() * b[i] * half_i;
        }
        acc
    }

    fn dominant(&self, model: &Model, v: &[c64]) -> Structure {
        let (e, _) = self.energies(model, v);
        let k = (0..3).max_by(|&a, &b| e[a].total_cmp(&e[b])).unwrap();
        Structure::ALL[k]
    }

    /// Rotate a degenerate pair into the two circular whirls (the eigenvectors of the 2x2
    /// Hermitian whirl form on the pair's span).
    fn circularise(
        &self,
        model: &Model,
        _speeds: Speeds,
        v0: &[c64],
        v1: &[c64],
    ) -> (Vec<c64>, Vec<c64>) {
        let s = self.dominant(model, v0);
        let h00 = self.whirl_form(s, v0, v0).re;
        let h11 = self.whirl_form(s, v1, v1).re;
        let h01 = self.whirl_form(s, v0, v1);
        let mean = 0.5 * (h00 + h11);
        let r = (0.25 * (h00 - h11).powi(2) + h01.norm_sqr()).sqrt();
        if r <= 1e-14 * (h00.abs() + h11.abs() + 1e-300) {
            return (v0.to_vec(), v1.to_vec());
        }
        let mut pair = Vec::new();
        for lam in [mean - r, mean + r] {
            // (H - lam I) c = 0 with c = [h01, lam - h00] or [lam - h11, conj(h01)].
            // (H - lam I) c = 0: take the better conditioned of the two row solutions.
            let (c0, c1) = if (lam - h00).abs() >= (lam - h11).abs() {
                (h01, c64::new(lam - h00, 0.0))
            } else {
                (c64::new(lam - h11, 0.0), h01.conj())
            };
            let w: Vec<c64> = v0.iter().zip(v1).map(|(&a, &b)| a * c0 + b * c1).collect();
            let norm = w.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
            pair.push(w.into_iter().map(|x| x / norm).collect::<Vec<_>>());
        }
        let second = pair.pop().unwrap();
        (pair.pop().unwrap(), second)
    }

    fn label(&self, model: &Model, speeds: Speeds, lambda: c64, shape: Vec<c64>) -> Mode {
        let (energy_share, torsion_share) = self.energies(model, &shape);
        let k = (0..3)
            .max_by(|&a, &b| energy_share[a].total_cmp(&energy_share[b]))
            .unwrap();
        let structure = Structure::ALL[k];
        let mode_type = if torsion_share > 0.5 {
            ModeType::Torsional
        } else {
            ModeType::Lateral
        };
        let whirl = match mode_type {
            ModeType::Torsional => Whirl::None,
            ModeType::Lateral => {
                let w = self.whirl_form(structure, &shape, &shape).re * Self::spin_sign(speeds);
                if w < 0.0 {
                    Whirl::Forward
                } else {
                    Whirl::Backward
                }
            }
        };
        Mode {
            frequency_hz: lambda.im / (2.0 * std::f64::consts::PI),
            damping_ratio: -lambda.re / lambda.norm(),
            eigenvalue: lambda,
            mode_type,
            structure,
            whirl,
            energy_share,
            torsion_share,
            shape,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A non-normal 6 x 6 matrix with real and complex eigenvalues.
    fn matrix() -> Mat<f64> {
        Mat::from_fn(6, 6, |i, j| {
            let x = (1 + i * 7 + j * 3) as f64;
            (x * 0.37).sin() + if i == j { i as f64 } else { 0.0 }
        })
    }

    #[test]
    fn converged_eigenpairs_pass_the_residual_check() {
        let a = matrix();
        let (l, u) = real_eigen(&a).unwrap();
        assert!(l.iter().any(|l| l.im != 0.0), "{l:?}");
        let worst = eigen_residuals(&a, &l, &u).into_iter().fold(0.0, f64::max);
        assert!(worst < 1e-12, "{worst:e}");
        assert_eq!(check_eigenpairs(&a, &l, &u), Ok(()));
        // The shipped models' state matrices, at rest (repeated pairs) and at 3000 rev/min.
        let engine = crate::model::Geometry::from_json(include_str!(
            "../../data/engine-scale-geometry.json"
        ))
        .unwrap();
        let engine =
            Model::build(&engine, crate::model::ModelOptions::from_geometry(&engine)).unwrap();
        for model in [Model::default_model(), engine] {
            for rpm in [0.0, 3000.0] {
                if let Err(e) = modes(&model, Speeds::from_rpm_ratio(rpm, -1.7)) {
                    panic!("{rpm} rev/min: {e}");
                }
            }
        }
    }

    #[test]
    fn a_wrong_eigenpair_is_refused_with_its_residual() {
        let a = matrix();
        let (l, u) = real_eigen(&a).unwrap();
        // What faer's Schur solver leaves when it does not converge: a zero eigenvalue.
        let mut zero = l.clone();
        zero[2] = c64::new(0.0, 0.0);
        let Err(ModalError::Residual {
            eigenvalue,
            residual,
        }) = check_eigenpairs(&a, &zero, &u)
        else {
            panic!("a zero eigenvalue passed the check")
        };
        assert_eq!(eigenvalue, zero[2]);
        // The residual of (0, u) is |lambda| |u| / (RIGID_BODY_LIMIT |u|).
        let expected = l[2].norm() / RIGID_BODY_LIMIT;
        assert!((residual - expected).abs() < 1e-12 * expected, "{residual}");
        let e = check_eigenpairs(&a, &zero, &u).unwrap_err().to_string();
        assert!(
            e.contains("did not converge") && e.contains("residual"),
            "{e}"
        );
        // Another eigenvalue's vector, and a zero vector.
        let mut swapped = u.clone();
        let mut nothing = u.clone();
        for i in 0..6 {
            swapped[(i, 0)] = u[(i, 5)];
            nothing[(i, 0)] = c64::new(0.0, 0.0);
        }
        assert_ne!(l[0], l[5]);
        for v in [&swapped, &nothing] {
            assert!(matches!(
                check_eigenpairs(&a, &l, v),
                Err(ModalError::Residual { .. })
            ));
        }
        // An eigenvalue 50 % off is refused too; one 1e-6 off is not.
        for (shift, refused) in [(0.5, true), (1e-6, false)] {
            let mut near = l.clone();
            near[0] += c64::new(shift * l[0].norm(), 0.0);
            assert_eq!(check_eigenpairs(&a, &near, &u).is_err(), refused, "{shift}");
        }
    }
}
