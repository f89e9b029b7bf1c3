//! The tests' own modal analysis, written apart from the library's (`analysis::modal`), so
//! that the rotor tests check the assembled matrices against published and closed-form numbers
//! without trusting the library's eigen-solver, its rigid-body removal or its whirl labels.
//!
//! [`quadratic_eigen`]: the eigenpairs of `M q'' + D q' + K q = 0` from faer's general
//! (non-symmetric) eigen-decomposition of the first-order state matrix. With `M = L L^T` and
//! `q = L^-T p` the problem becomes `p'' + Ds p' + Ks p = 0` (`Ks = L^-1 K L^-T`,
//! `Ds = L^-1 D L^-T`); the state `x = [p, v]` with `v_i = p_i' / s_i`, `s_i = sqrt(Ks_ii)` the
//! frequency of DOF `i` alone, gives the diagonally balanced matrix
//!
//! ```text
//! A = [[0, S], [-S^-1 Ks, -S^-1 Ds S]],   S = diag(s_i),   x' = A x,
//! ```
//!
//! whose eigenvalues are those of the quadratic problem and whose eigenvectors carry `p` in
//! their first half. The per-DOF balance matters for the test models, which put light nodes on
//! stiff springs beside heavy discs: with one scale for every DOF (the largest `s_i`) the
//! frequencies of the heavy DOFs lost up to four more digits.
//!
//! [`modes`]: a [`Model`]'s modes at given spool speeds, from its assembled `M`, `K` and
//! `C + Omega_L G_lp + Omega_H G_hp`, each eigenvalue `lambda` with `Im(lambda) > 0` one mode,
//! ascending in `|lambda|`, labelled from its displacement shape `phi`:
//! - *torsion share*: the part of the modal kinetic energy `phi^H M phi` in the `rz` DOFs
//!   (summed DOF by DOF, `Re(conj(phi_i) (M phi)_i)`); torsional above one half;
//! - *whirl*: a node's orbit `Re(phi e^{i w t})` turns about +z when
//!   `Im(conj(phi_ux) phi_uy) < 0` (`ux = cos`, `uy = sin` is `phi = (1, -i)`); summed over all
//!   nodes, forward when it turns the way the LP spool spins (+z at rest). A degenerate pair
//!   (`|lambda_1 - lambda_0| <= DEGENERATE |lambda_0|`: an isotropic rotor at rest) spans every
//!   whirl of its frequency; the pair's two labels are the signs of the eigenvalues of that
//!   whirl sum as a 2x2 Hermitian form on the pair's span, so an isotropic pair reads as one
//!   forward and one backward mode whatever basis the solver returned.
//!
//! Rigid-body motion is removed before the eigen-decomposition, not filtered after it: the free
//! rotation `r` of a rotor with free-free torsion (unit twist on every `rz` DOF of its nodes;
//! `K r = 0` and `D r = 0` are checked) is a double eigenvalue 0 with a single eigenvector (a
//! Jordan block) in the first-order form, which rounding splits by about `sqrt(eps)` times the
//! highest frequency. The problem is restricted to
//! the displacements M-orthogonal to every such `r`: the constraint `(M r) . q = 0` is solved
//! for the rotor's `rz` DOF of largest weight `(M r)_j`, `q = T y` with `T` the identity on the
//! other DOFs (so the restriction mixes no lateral DOF into torsion). Every mode with
//! `lambda != 0` is M-orthogonal to `r` (multiply the equation by `r^T`: `K r = 0` and
//! `D^T r = 0` leave `lambda^2 r^T M phi = 0`), so the restricted problem has exactly the
//! elastic modes, and the tests can check that nothing else lies near zero.

use dual_rotor_casing::model::{Dof, Model};
use faer::{Mat, Side, c64};

/// Relative distance of two eigenvalues below which they are one degenerate pair.
pub const DEGENERATE: f64 = 1e-5;

/// The spin of each spool (rad/s, signed: positive about +z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Speeds {
    pub lp: f64,
    pub hp: f64,
}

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

/// One mode: `lambda` with `Im(lambda) > 0` and its labels.
#[derive(Debug, Clone)]
pub struct Mode {
    pub eigenvalue: c64,
    /// Damped natural frequency `Im(lambda) / 2 pi` (Hz).
    pub frequency_hz: f64,
    pub mode_type: ModeType,
    pub whirl: Whirl,
    /// Share of the modal kinetic energy in the torsion DOFs.
    pub torsion_share: f64,
}

/// The oscillatory eigenpairs `(lambda, phi)` of `M q'' + D q' + K q = 0`, those with
/// `Im(lambda) > 1e-9 |lambda|`, ascending in `|lambda|`, from the balanced first-order state
/// matrix (see the module header); `phi` is the displacement shape, in the DOFs of the
/// matrices. `M` must be symmetric positive definite.
pub fn quadratic_eigen(m: &Mat<f64>, d: &Mat<f64>, k: &Mat<f64>) -> Vec<(c64, Vec<c64>)> {
    let n = m.nrows();
    let llt = m.llt(Side::Lower).expect("M positive definite");
    let l = llt.L();
    // L^-1 X L^-T for any square X: Y = L^-1 X, then Y L^-T = (L^-1 Y^T)^T.
    let congruence = |a: &Mat<f64>| {
        let mut x = a.clone();
        l.solve_lower_triangular_in_place(x.as_mut());
        let mut y = x.transpose().to_owned();
        l.solve_lower_triangular_in_place(y.as_mut());
        y.transpose().to_owned()
    };
    let ks = congruence(k);
    let ds = congruence(d);
    // s_i; a DOF without stiffness of its own keeps the unit scale.
    let sig: Vec<f64> = (0..n)
        .map(|i| {
            if ks[(i, i)] > 0.0 {
                ks[(i, i)].sqrt()
            } else {
                1.0
            }
        })
        .collect();
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => {
            if j - n == i {
                sig[i]
            } else {
                0.0
            }
        }
        (false, true) => -ks[(i - n, j)] / sig[i - n],
        (false, false) => -ds[(i - n, j - n)] * sig[j - n] / sig[i - n],
    });
    let evd = a.eigen().expect("eigen solver converges");
    let values = evd.S().column_vector();
    let vectors = evd.U();
    let mut out = Vec::new();
    for j in 0..2 * n {
        let lambda = values[j];
        if lambda.im <= 1e-9 * lambda.norm() {
            continue;
        }
        // phi = L^-T p, real and imaginary parts separately.
        let mut re = Mat::from_fn(n, 1, |i, _| vectors[(i, j)].re);
        let mut im = Mat::from_fn(n, 1, |i, _| vectors[(i, j)].im);
        l.transpose().solve_upper_triangular_in_place(re.as_mut());
        l.transpose().solve_upper_triangular_in_place(im.as_mut());
        out.push((
            lambda,
            (0..n).map(|i| c64::new(re[(i, 0)], im[(i, 0)])).collect(),
        ));
    }
    out.sort_by(|x, y| x.0.norm().total_cmp(&y.0.norm()));
    out
}

/// `sum over nodes of Im(conj(a_ux) b_uy)` written as the Hermitian form
/// `(conj(a_ux) b_uy - conj(a_uy) b_ux) / 2i`, for shapes on DOFs whose (ux, uy) pairs are
/// `pairs`.
fn whirl_form(pairs: &[(usize, usize)], a: &[c64], b: &[c64]) -> c64 {
    let half_i = c64::new(0.0, 0.5);
    pairs.iter().fold(c64::new(0.0, 0.0), |acc, &(x, y)| {
        acc + (a[x].conj() * b[y] - a[y].conj() * b[x]) * (-half_i)
    })
}

/// The rigid rotations of `model`: for each rotor whose every node has a free `rz` DOF and on
/// which `K` exerts no torque for a uniform twist, that twist (1 on its `rz` DOFs). Panics if
/// `d` acts on one (a damped or gyroscopically coupled rigid rotation is not removable).
fn rigid_rotations(model: &Model, d: &Mat<f64>) -> Vec<Vec<f64>> {
    let n = model.n();
    let max_abs = |a: &Mat<f64>| {
        (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .fold(0.0_f64, |acc, (i, j)| acc.max(a[(i, j)].abs()))
    };
    let (k_max, d_max) = (max_abs(&model.k), max_abs(d));
    let times = |a: &Mat<f64>, r: &[f64]| -> f64 {
        (0..n)
            .map(|i| (0..n).map(|j| a[(i, j)] * r[j]).sum::<f64>().abs())
            .fold(0.0, f64::max)
    };
    let mut out = Vec::new();
    for l in model.layout.structures.iter().filter(|l| l.has(Dof::Rz)) {
        let dofs: Vec<Option<usize>> = (0..l.nodes())
            .map(|nd| model.layout.free_dof(l.structure, nd, Dof::Rz))
            .collect();
        if dofs.iter().any(Option::is_none) {
            continue; // a held rz DOF (drive-clamped torsion): no rigid rotation
        }
        let mut r = vec![0.0; n];
        for i in dofs.into_iter().flatten() {
            r[i] = 1.0;
        }
        if times(&model.k, &r) > 1e-9 * k_max * l.nodes() as f64 {
            continue; // torsion held elastically
        }
        assert!(
            times(d, &r) <= 1e-9 * d_max.max(f64::MIN_POSITIVE) * l.nodes() as f64,
            "{:?}: damping or gyroscopic forces act on the rigid rotation",
            l.structure
        );
        out.push(r);
    }
    out
}

/// The modes of `model` at `speeds`, ascending in `|lambda|`, labelled as the module header says.
pub fn modes(model: &Model, speeds: Speeds) -> Result<Vec<Mode>, String> {
    let n = model.n();
    let mut dof = Vec::with_capacity(n);
    let mut node = Vec::with_capacity(n);
    for &full in &model.layout.full_of_free {
        let (s, nd, d) = model.layout.describe_full(full);
        dof.push(d);
        node.push((s, nd));
    }
    // The free (ux, uy) DOF pairs of each node.
    let pairs: Vec<(usize, usize)> = (0..n)
        .filter(|&i| dof[i] == Dof::Ux)
        .filter_map(|i| {
            (0..n)
                .find(|&j| dof[j] == Dof::Uy && node[j] == node[i])
                .map(|j| (i, j))
        })
        .collect();
    let torsion_share = |phi: &[c64]| {
        let (mut torsion, mut total) = (0.0, 0.0);
        for i in 0..n {
            let mut mphi = c64::new(0.0, 0.0);
            for (j, p) in phi.iter().enumerate() {
                mphi += p * model.m[(i, j)];
            }
            let e = (phi[i].conj() * mphi).re;
            total += e;
            if dof[i] == Dof::Rz {
                torsion += e;
            }
        }
        torsion / total
    };
    let spin = if speeds.lp < 0.0 { -1.0 } else { 1.0 };
    let whirl_of = |w: f64| {
        if w * spin < 0.0 {
            Whirl::Forward
        } else {
            Whirl::Backward
        }
    };
    let d = model.damping_gyroscopic(speeds.lp, speeds.hp);
    let rigid = rigid_rotations(model, &d);
    let pairs_eig: Vec<(c64, Vec<c64>)> = if rigid.is_empty() {
        quadratic_eigen(&model.m, &d, &model.k)
    } else {
        // (eliminated DOF j, weights w = M r) per rigid rotation.
        let constraints: Vec<(usize, Vec<f64>)> = rigid
            .iter()
            .map(|r| {
                let w: Vec<f64> = (0..n)
                    .map(|i| (0..n).map(|j| model.m[(i, j)] * r[j]).sum())
                    .collect();
                let j = (0..n)
                    .filter(|&i| r[i] != 0.0)
                    .max_by(|&a, &b| w[a].abs().total_cmp(&w[b].abs()))
                    .expect("a rigid rotation has rz DOFs");
                (j, w)
            })
            .collect();
        let eliminated: Vec<usize> = constraints.iter().map(|c| c.0).collect();
        for (j, w) in &constraints {
            for e in eliminated.iter().filter(|e| *e != j) {
                assert_eq!(w[*e], 0.0, "two rigid rotations share DOF {e}");
            }
        }
        let kept: Vec<usize> = (0..n).filter(|i| !eliminated.contains(i)).collect();
        let mut t = Mat::<f64>::zeros(n, kept.len());
        for (col, &i) in kept.iter().enumerate() {
            t[(i, col)] = 1.0;
            for (j, w) in &constraints {
                t[(*j, col)] = -w[i] / w[*j];
            }
        }
        let tt = t.transpose();
        let restrict = |a: &Mat<f64>| tt * a * &t;
        quadratic_eigen(&restrict(&model.m), &restrict(&d), &restrict(&model.k))
            .into_iter()
            .map(|(lambda, y)| {
                let re = &t * Mat::from_fn(y.len(), 1, |i, _| y[i].re);
                let im = &t * Mat::from_fn(y.len(), 1, |i, _| y[i].im);
                let phi = (0..n).map(|i| c64::new(re[(i, 0)], im[(i, 0)])).collect();
                (lambda, phi)
            })
            .collect()
    };
    let mut out = Vec::with_capacity(pairs_eig.len());
    let mut i = 0;
    while i < pairs_eig.len() {
        let (l0, v0) = &pairs_eig[i];
        let degenerate = pairs_eig
            .get(i + 1)
            .is_some_and(|(l1, _)| (l1 - l0).norm() <= DEGENERATE * l0.norm());
        let group: Vec<(c64, &[c64], f64)> = if degenerate {
            let (l1, v1) = &pairs_eig[i + 1];
            // The extreme whirls of the pair's span: eigenvalues of [[h00, h01], [h10, h11]].
            let h00 = whirl_form(&pairs, v0, v0).re;
            let h11 = whirl_form(&pairs, v1, v1).re;
            let h01 = whirl_form(&pairs, v0, v1);
            let mean = 0.5 * (h00 + h11);
            let r = (0.25 * (h00 - h11).powi(2) + h01.norm_sqr()).sqrt();
            vec![(*l0, v0, mean - r), (*l1, v1, mean + r)]
        } else {
            vec![(*l0, v0, whirl_form(&pairs, v0, v0).re)]
        };
        i += group.len();
        for (lambda, phi, w) in group {
            let share = torsion_share(phi);
            let (mode_type, whirl) = if share > 0.5 {
                (ModeType::Torsional, Whirl::None)
            } else {
                (ModeType::Lateral, whirl_of(w))
            };
            out.push(Mode {
                eigenvalue: lambda,
                frequency_hz: lambda.im / (2.0 * std::f64::consts::PI),
                mode_type,
                whirl,
                torsion_share: share,
            });
        }
    }
    Ok(out)
}
