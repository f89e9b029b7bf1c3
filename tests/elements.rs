//! Element-level tests of the Timoshenko beam element (`fe::timoshenko`): the Euler-Bernoulli
//! limit against the classical textbook matrices, natural frequencies of uniform beams assembled
//! here from the planar matrices against the closed-form beam solutions of
//! `common::analytic`, algebraic properties of randomly drawn elements, and the shear
//! coefficient.

mod common;
use common::analytic::*;

use dual_rotor_casing::fe::timoshenko::{Mat4, Mat8, rigid_lateral_motion};
use dual_rotor_casing::fe::{BeamElement, Material, Section};
use faer::{Mat, Side};

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

/// Relative difference |a - b| / |b|.
fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Steel as in the rotor examples: E = 211 GPa, G = 81.2 GPa, rho = 7810 kg/m^3.
fn steel() -> Material {
    Material {
        e: 211e9,
        g: 81.2e9,
        rho: 7810.0,
    }
}

fn solid(d: f64) -> Section {
    Section { od: d, id: 0.0 }
}

/// The analytic-module description of a uniform beam made of `n` copies of `el`.
fn props(el: &BeamElement, n: usize) -> BeamProps {
    BeamProps {
        e: el.material.e,
        g: el.material.g,
        rho: el.material.rho,
        area: el.section.area(),
        inertia: el.section.inertia(),
        kappa: el.kappa,
        length: el.length * n as f64,
    }
}

/// Dense faer copy of a fixed-size nalgebra matrix.
fn dense<const N: usize>(a: &nalgebra::SMatrix<f64, N, N>) -> Mat<f64> {
    Mat::from_fn(N, N, |i, j| a[(i, j)])
}

/// Largest absolute entry.
fn max_abs(a: &Mat<f64>) -> f64 {
    let mut m = 0.0_f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            m = m.max(a[(i, j)].abs());
        }
    }
    m
}

/// Largest |a_ij - b_ij| relative to the largest |b_ij|.
fn rel_matrix_diff(a: &Mat<f64>, b: &Mat<f64>) -> f64 {
    let d = Mat::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)] - b[(i, j)]);
    max_abs(&d) / max_abs(b)
}

/// Sub-matrix on the rows and columns `keep`.
fn sub(a: &Mat<f64>, keep: &[usize]) -> Mat<f64> {
    Mat::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])])
}

/// Eigenvalues (ascending) of the symmetric generalized problem K x = lambda M x with M
/// symmetric positive definite: M = L L^T, then the ordinary symmetric problem for
/// L^-1 K L^-T.
fn generalized_eigenvalues(k: &Mat<f64>, m: &Mat<f64>) -> Vec<f64> {
    let llt = m
        .llt(Side::Lower)
        .expect("mass matrix must be positive definite");
    let l = llt.L();
    let mut x = k.clone();
    l.solve_lower_triangular_in_place(x.as_mut()); // L^-1 K
    let mut y = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(y.as_mut()); // L^-1 K^T L^-T = L^-1 K L^-T
    let n = y.nrows();
    let sym = Mat::from_fn(n, n, |i, j| 0.5 * (y[(i, j)] + y[(j, i)]));
    let mut ev = sym
        .self_adjoint_eigenvalues(Side::Lower)
        .expect("symmetric eigenvalue solver converges");
    ev.sort_by(f64::total_cmp);
    ev
}

/// Planar (w, theta) stiffness and mass of a uniform beam of `n` copies of `el`, assembled
/// node by node (2 DOFs per node). `rotary` adds the rotary-inertia mass.
fn assemble_plane(el: &BeamElement, n: usize, rotary: bool) -> (Mat<f64>, Mat<f64>) {
    let dofs = 2 * (n + 1);
    let ke = el.plane_stiffness();
    let me = if rotary {
        el.plane_translational_mass() + el.plane_rotary_mass()
    } else {
        el.plane_translational_mass()
    };
    let mut k = Mat::<f64>::zeros(dofs, dofs);
    let mut m = Mat::<f64>::zeros(dofs, dofs);
    for e in 0..n {
        for i in 0..4 {
            for j in 0..4 {
                k[(2 * e + i, 2 * e + j)] += ke[(i, j)];
                m[(2 * e + i, 2 * e + j)] += me[(i, j)];
            }
        }
    }
    (k, m)
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Support {
    /// w = 0 at both ends.
    PinnedPinned,
    /// Nothing held; the two rigid-body modes are dropped from the answer.
    FreeFree,
}

/// The first `count` flexural natural frequencies (rad/s) of the assembled planar beam.
fn fe_frequencies(
    el: &BeamElement,
    n: usize,
    rotary: bool,
    support: Support,
    count: usize,
) -> Vec<f64> {
    let (k, m) = assemble_plane(el, n, rotary);
    let last_w = 2 * n;
    let (k, m, rigid) = match support {
        Support::PinnedPinned => {
            let keep: Vec<usize> = (0..2 * (n + 1))
                .filter(|&i| i != 0 && i != last_w)
                .collect();
            (sub(&k, &keep), sub(&m, &keep), 0)
        }
        Support::FreeFree => (k, m, 2),
    };
    let ev = generalized_eigenvalues(&k, &m);
    let top = *ev.last().unwrap();
    // The rigid-body eigenvalues are zero up to rounding (eps times the largest one).
    for &l in &ev[..rigid] {
        assert!(
            l.abs() < 1e-9 * top,
            "rigid-body eigenvalue {l} vs max {top}"
        );
    }
    assert!(ev[rigid] > 1e-9 * top, "an extra near-zero eigenvalue");
    ev[rigid..rigid + count].iter().map(|l| l.sqrt()).collect()
}

/// Relative errors of the FE frequencies for each mesh in `meshes` (rows) and mode (columns).
fn error_table(
    el_of_n: impl Fn(usize) -> BeamElement,
    meshes: &[usize],
    rotary: bool,
    support: Support,
    exact: &[f64],
) -> Vec<Vec<f64>> {
    meshes
        .iter()
        .map(|&n| {
            let f = fe_frequencies(&el_of_n(n), n, rotary, support, exact.len());
            f.iter().zip(exact).map(|(a, b)| rel(*a, *b)).collect()
        })
        .collect()
}

/// The table in scientific notation, one row per mesh.
fn fmt_table(table: &[Vec<f64>]) -> String {
    table
        .iter()
        .map(|row| {
            let cells: Vec<String> = row.iter().map(|x| format!("{x:.2e}")).collect();
            format!("[{}]", cells.join(", "))
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// Check a mesh-refinement table (meshes doubling): the error falls with every refinement,
/// over the last two halvings it falls by at least `min_ratio` per halving (the asymptotic
/// convergence order), and the finest mesh is within `tol`.
#[allow(clippy::needless_range_loop)] // `mode` indexes the columns of every row
fn check_convergence(label: &str, meshes: &[usize], table: &[Vec<f64>], tol: f64, min_ratio: f64) {
    // Below this the error is rounding in the eigen-solve (about eps times the ratio of the
    // largest to the smallest eigenvalue), not discretisation, and need not follow the rate.
    const FLOOR: f64 = 1e-9;
    let rows = table.len();
    for mode in 0..table[0].len() {
        for r in 1..rows {
            assert_eq!(meshes[r], 2 * meshes[r - 1]);
            let (coarse, fine) = (table[r - 1][mode], table[r][mode]);
            assert!(
                fine < coarse || coarse < FLOOR,
                "{label} mode {}: error {fine:e} at {} elements is not below {coarse:e} at {}",
                mode + 1,
                meshes[r],
                meshes[r - 1]
            );
            if r + 2 >= rows && fine > FLOOR {
                assert!(
                    coarse / fine > min_ratio,
                    "{label} mode {}: error ratio {} between {} and {} elements is below {min_ratio}",
                    mode + 1,
                    coarse / fine,
                    meshes[r - 1],
                    meshes[r]
                );
            }
        }
        let finest = table[rows - 1][mode];
        assert!(
            finest < tol,
            "{label} mode {}: error {finest:e} at {} elements exceeds {tol:e}",
            mode + 1,
            meshes[rows - 1]
        );
    }
}

/// Deterministic pseudo-random numbers (xorshift64*), uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn next_f64(&mut self) -> f64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        (x.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

/// A random element: every second one solid, the others hollow with id/od up to 0.95; lengths
/// from very stocky (L/od = 0.2) to slender (L/od = 40); steel-to-aluminium materials.
fn random_element(rng: &mut Rng, i: usize) -> BeamElement {
    let od = rng.range(0.01, 0.5);
    let id = if i.is_multiple_of(2) {
        0.0
    } else {
        od * rng.range(0.05, 0.95)
    };
    let length = od * rng.range(0.2, 40.0);
    let e = rng.range(70e9, 2.2e11);
    let nu = rng.range(0.25, 0.35);
    let material = Material {
        e,
        g: e / (2.0 * (1.0 + nu)),
        rho: rng.range(2700.0, 8000.0),
    };
    BeamElement::new(length, Section { od, id }, material)
}

// ---------------------------------------------------------------------------
// Euler-Bernoulli limit
// ---------------------------------------------------------------------------

/// Classical Euler-Bernoulli planar matrices in (w1, theta1, w2, theta2), theta = dw/dz, as
/// printed in J. S. Przemieniecki, "Theory of Matrix Structural Analysis", McGraw-Hill 1968
/// (stiffness, consistent mass and rotary-inertia mass of the uniform beam).
fn textbook_eb(e: f64, i: f64, rho: f64, a: f64, l: f64) -> (Mat4, Mat4, Mat4) {
    let l2 = l * l;
    #[rustfmt::skip]
    let k = Mat4::new(
        12.0,      6.0 * l, -12.0,      6.0 * l,
        6.0 * l,   4.0 * l2, -6.0 * l,  2.0 * l2,
        -12.0,    -6.0 * l,  12.0,     -6.0 * l,
        6.0 * l,   2.0 * l2, -6.0 * l,  4.0 * l2,
    ) * (e * i / l.powi(3));
    #[rustfmt::skip]
    let mt = Mat4::new(
        156.0,     22.0 * l,   54.0,     -13.0 * l,
        22.0 * l,  4.0 * l2,   13.0 * l, -3.0 * l2,
        54.0,      13.0 * l,   156.0,    -22.0 * l,
        -13.0 * l, -3.0 * l2, -22.0 * l,  4.0 * l2,
    ) * (rho * a * l / 420.0);
    #[rustfmt::skip]
    let mr = Mat4::new(
        36.0,     3.0 * l,  -36.0,     3.0 * l,
        3.0 * l,  4.0 * l2, -3.0 * l, -l2,
        -36.0,   -3.0 * l,   36.0,    -3.0 * l,
        3.0 * l, -l2,       -3.0 * l,  4.0 * l2,
    ) * (rho * i / (30.0 * l));
    (k, mt, mr)
}

fn max_rel_diff4(a: &Mat4, b: &Mat4) -> f64 {
    (a - b).abs().max() / b.abs().max()
}

#[test]
fn euler_bernoulli_limit_equals_the_classical_matrices() {
    // Expected: the textbook matrices above, typed independently of the element code. With
    // kappa = inf the element's phi is exactly 0 and its formulas reduce to the same rational
    // numbers, so only rounding of a few operations separates them: 1e-14 relative.
    for (l, d) in [(0.25, 0.05), (0.01, 0.3), (2.0, 0.02)] {
        let mut el = BeamElement::new(l, solid(d), steel());
        el.kappa = f64::INFINITY;
        assert_eq!(el.phi(), 0.0);
        let s = el.section;
        let (k, mt, mr) = textbook_eb(el.material.e, s.inertia(), el.material.rho, s.area(), l);
        let dk = max_rel_diff4(&el.plane_stiffness(), &k);
        let dt = max_rel_diff4(&el.plane_translational_mass(), &mt);
        let dr = max_rel_diff4(&el.plane_rotary_mass(), &mr);
        assert!(dk < 1e-14, "stiffness differs by {dk:e} (L = {l}, d = {d})");
        assert!(dt < 1e-14, "translational mass differs by {dt:e}");
        assert!(dr < 1e-14, "rotary mass differs by {dr:e}");
    }
}

#[test]
fn timoshenko_matrices_converge_to_euler_bernoulli_as_kappa_grows() {
    // Expected: the same textbook matrices. The Timoshenko terms are analytic in phi, so the
    // difference must shrink in proportion to phi = 12 E I / (kappa G A L^2) as kappa grows:
    // checked as a monotone decrease and |difference| <= 10 phi (relative to the largest
    // entry; the measured worst ratio difference / phi is 2.0), ending below 1e-9 at
    // phi ~ 1e-10.
    let (l, d) = (0.1, 0.08); // stocky: phi = 1.41 with Cowper's kappa
    let base = BeamElement::new(l, solid(d), steel());
    let s = base.section;
    let (k, mt, mr) = textbook_eb(base.material.e, s.inertia(), base.material.rho, s.area(), l);
    let mut previous = [f64::INFINITY; 3];
    let mut worst_ratio = 0.0_f64;
    for exponent in 0..=10 {
        let mut el = base;
        el.kappa = base.kappa * 10f64.powi(exponent);
        let phi = el.phi();
        let diffs = [
            max_rel_diff4(&el.plane_stiffness(), &k),
            max_rel_diff4(&el.plane_translational_mass(), &mt),
            max_rel_diff4(&el.plane_rotary_mass(), &mr),
        ];
        for (which, (&dnow, dprev)) in ["K", "M_t", "M_r"]
            .iter()
            .zip(diffs.iter().zip(previous.iter_mut()))
        {
            assert!(
                dnow < *dprev,
                "{which}: difference {dnow:e} at kappa x 1e{exponent} did not decrease"
            );
            assert!(
                dnow <= 10.0 * phi,
                "{which}: difference {dnow:e} is not O(phi = {phi:e})"
            );
            worst_ratio = worst_ratio.max(dnow / phi);
            *dprev = dnow;
        }
        if exponent == 0 {
            // At Cowper's kappa the element is far from Euler-Bernoulli (phi = 1.41).
            assert!(diffs[0] > 0.1, "shear has no visible effect: {diffs:?}");
        }
    }
    assert!(previous.iter().all(|&x| x < 1e-9), "{previous:?}");
    eprintln!("largest difference / phi: {worst_ratio:.3}");
}

// ---------------------------------------------------------------------------
// Natural frequencies of uniform beams
// ---------------------------------------------------------------------------

/// Mesh sequence of the convergence studies (each doubling the previous).
const MESHES: [usize; 4] = [5, 10, 20, 40];

/// Euler-Bernoulli pinned-pinned and free-free beam (slender steel shaft, L = 1 m,
/// d = 0.05 m), kappa = inf and no rotary inertia, against the classical closed forms.
#[test]
fn euler_bernoulli_beam_frequencies_converge_to_closed_form() {
    // Expected: eb_pinned_pinned (n pi / L)^2 sqrt(EI / rho A) and eb_free_free
    // (cos bL cosh bL = 1), Blevins Table 8-1; first four flexural modes.
    // Tolerance: the Hermite-cubic element with consistent mass converges as h^4 in the
    // frequency (measured: a factor 14-16 per halving); at 40 elements the measured errors are
    // <= 1.1e-5 (mode 4 free-free), so 1e-4 (0.01 %) keeps a margin of ten.
    let length = 1.0;
    let el_of_n = |n: usize| {
        let mut el = BeamElement::new(length / n as f64, solid(0.05), steel());
        el.kappa = f64::INFINITY;
        el
    };
    let p = props(&el_of_n(1), 1);
    let pinned: Vec<f64> = (1..=4).map(|n| eb_pinned_pinned(&p, n)).collect();
    let free = eb_free_free(&p, 4);
    for (support, exact) in [(Support::PinnedPinned, pinned), (Support::FreeFree, free)] {
        let table = error_table(el_of_n, &MESHES, false, support, &exact);
        eprintln!(
            "EB {support:?}: relative errors, rows = meshes {MESHES:?}, columns = modes 1-4: {}",
            fmt_table(&table)
        );
        check_convergence(&format!("EB {support:?}"), &MESHES, &table, 1e-4, 12.0);
    }
}

/// Timoshenko pinned-pinned and free-free beam: a stocky steel shaft (L/d = 10, d = 0.1 m),
/// shear deformation with Cowper's kappa and rotary inertia, against the exact Timoshenko
/// frequency equations.
#[test]
fn timoshenko_beam_frequencies_converge_to_closed_form() {
    // Expected: timoshenko_pinned_pinned (Han, Benaroya & Wei 1999; exact sine modes) and
    // timoshenko_free_free (Traill-Nash & Collar 1953 frequency equation); first four modes.
    //
    // Convergence order: the element's shear strain w' - theta is constant along each element
    // (its shape functions are the exact static solution for end loads only), while in a
    // vibration mode the shear force varies; so the shear energy has an O(h) strain error and
    // the frequencies converge as h^2, not h^4 as for Euler-Bernoulli (measured: a factor
    // 4.05-4.25 per halving over the last two halvings). Hence three checks:
    // - rate: at least 3.5 per halving over the last two halvings (h^2 is 4);
    // - at 40 elements: error below 0.15 % (measured max 0.12 %, mode 4 free-free; modes 1-3
    //   are below 0.06 %);
    // - the Richardson extrapolation (4 f_40 - f_20) / 3 of the h^2 term is within 5e-5
    //   (measured max 1.4e-5), which shows the FE model converges to the Timoshenko answer
    //   itself and not merely to something within 0.15 % of it.
    let (length, d) = (1.0, 0.1);
    let el_of_n = |n: usize| BeamElement::new(length / n as f64, solid(d), steel());
    let p = props(&el_of_n(1), 1);
    let pinned: Vec<f64> = (1..=4).map(|n| timoshenko_pinned_pinned(&p, n)).collect();
    let free = timoshenko_free_free(&p, 4);
    let pinned_eb: Vec<f64> = (1..=4).map(|n| eb_pinned_pinned(&p, n)).collect();
    let free_eb = eb_free_free(&p, 4);
    let (tol_40, tol_richardson) = (1.5e-3, 5e-5);
    for (support, exact, eb) in [
        (Support::PinnedPinned, pinned, pinned_eb),
        (Support::FreeFree, free, free_eb),
    ] {
        // The beam must be stocky enough that Timoshenko and Euler-Bernoulli differ by more
        // than the tolerances (here by 1.2 % to 17 %, against 0.15 % and 5e-5), or the test
        // could not tell a shear-free element from a correct one.
        for (t, e) in exact.iter().zip(&eb) {
            assert!(rel(*t, *e) > 0.01, "{support:?}: Timoshenko {t} vs EB {e}");
        }
        let table = error_table(el_of_n, &MESHES, true, support, &exact);
        eprintln!(
            "Timoshenko {support:?}: relative errors, rows = meshes {MESHES:?}, columns = modes 1-4: {}",
            fmt_table(&table)
        );
        check_convergence(
            &format!("Timoshenko {support:?}"),
            &MESHES,
            &table,
            tol_40,
            3.5,
        );
        let f20 = fe_frequencies(&el_of_n(20), 20, true, support, 4);
        let f40 = fe_frequencies(&el_of_n(40), 40, true, support, 4);
        for mode in 0..4 {
            let extrapolated = (4.0 * f40[mode] - f20[mode]) / 3.0;
            let err = rel(extrapolated, exact[mode]);
            eprintln!(
                "Timoshenko {support:?} mode {}: Richardson error {err:.2e}",
                mode + 1
            );
            assert!(
                err < tol_richardson,
                "{support:?} mode {}: extrapolated {extrapolated} vs exact {} ({err:e})",
                mode + 1,
                exact[mode]
            );
            // The FE answer on the finest mesh is far from Euler-Bernoulli.
            assert!(
                rel(f40[mode], eb[mode]) > 5.0 * tol_40,
                "{support:?}: FE vs EB"
            );
        }
    }
}

// ---------------------------------------------------------------------------
// Algebraic properties of random elements
// ---------------------------------------------------------------------------

const RANDOM_ELEMENTS: usize = 200;

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    // Expected: a consistent mass matrix is the Gram matrix of linearly independent shape
    // functions, hence symmetric positive definite (exactly symmetric by construction;
    // eigenvalues > 0). Tolerances: symmetry exact to rounding 1e-15 relative.
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for i in 0..RANDOM_ELEMENTS {
        let el = random_element(&mut rng, i);
        for kappa in [el.kappa, f64::INFINITY] {
            let el = BeamElement { kappa, ..el };
            let m = dense(&el.mass());
            let asym = rel_matrix_diff(&m.transpose().to_owned(), &m);
            assert!(asym <= 1e-15, "element {i}: M asymmetric by {asym:e}");
            assert!(
                m.llt(Side::Lower).is_ok(),
                "element {i}: Cholesky of M fails"
            );
            let ev = m.self_adjoint_eigenvalues(Side::Lower).unwrap();
            assert!(
                ev.iter().all(|&x| x > 0.0),
                "element {i}: M eigenvalues {ev:?}"
            );
            let mt = dense(&el.torsion_mass());
            assert!(mt.llt(Side::Lower).is_ok(), "element {i}: torsion mass");
        }
    }
}

#[test]
fn stiffness_has_exactly_the_rigid_body_null_space() {
    // Expected: a free beam element has 4 lateral rigid-body motions (2 translations, 2 tilts)
    // and no other zero-energy mode, so K (8x8) has exactly 4 zero eigenvalues (below 1e-10 of
    // the largest; the others are above it), all positive otherwise; the rigid motions of
    // rigid_lateral_motion satisfy K q = 0 to rounding (1e-12 relative); torsion K has the
    // null vector [1, 1].
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    for i in 0..RANDOM_ELEMENTS {
        let el = random_element(&mut rng, i);
        for kappa in [el.kappa, f64::INFINITY] {
            let el = BeamElement { kappa, ..el };
            let k = dense(&el.stiffness());
            let asym = rel_matrix_diff(&k.transpose().to_owned(), &k);
            assert!(asym <= 1e-15, "element {i}: K asymmetric by {asym:e}");
            let ev = k.self_adjoint_eigenvalues(Side::Lower).unwrap();
            let top = ev.iter().fold(0.0_f64, |a, &x| a.max(x.abs()));
            let zeros = ev.iter().filter(|&&x| x.abs() <= 1e-10 * top).count();
            assert_eq!(zeros, 4, "element {i}: K eigenvalues {ev:?}");
            assert!(
                ev.iter().all(|&x| x > -1e-10 * top),
                "element {i}: K not positive semi-definite: {ev:?}"
            );
            // Rigid motions, rotations scaled by 1 / L so every entry is of order 1.
            let l = el.length;
            let kn = el.stiffness().abs().max();
            for (tx, ty, ax, ay) in [
                (1.0, 0.0, 0.0, 0.0),
                (0.0, 1.0, 0.0, 0.0),
                (0.0, 0.0, 1.0 / l, 0.0),
                (0.0, 0.0, 0.0, 1.0 / l),
                (0.3, -0.7, 0.9 / l, -0.4 / l),
            ] {
                let q = rigid_lateral_motion(l, tx, ty, ax, ay);
                let r = el.stiffness() * q;
                let scale = kn * q.abs().max();
                assert!(
                    r.abs().max() <= 1e-12 * scale,
                    "element {i}: K q = {:e} for rigid motion ({tx}, {ty}, {ax}, {ay})",
                    r.abs().max() / scale
                );
            }
            let kt = el.torsion_stiffness();
            let rt = kt * nalgebra::Vector2::new(1.0, 1.0);
            assert!(
                rt.abs().max() <= 1e-15 * kt.abs().max(),
                "torsion K [1, 1] = {rt}"
            );
            assert!(kt[(0, 0)] > 0.0);
        }
    }
}

#[test]
fn rigid_motions_carry_the_rigid_body_inertia() {
    // Expected (rigid-body dynamics of a uniform rod, no approximation): a translation has
    // kinetic energy coefficient q^T M q = rho A L (no section rotation, so no rotary
    // inertia); a unit tilt about either axis through node 1 has rho A L^3 / 3 (translation
    // b z) plus rho I L (section rotation); a tilted segment spinning about z has the
    // gyroscopic coupling of a rigid body of polar inertia rho J L = 2 rho I L:
    // q_rx^T G q_ry = +2 rho I L, the same sign as a disc's G[rx, ry] = +Ip. The element
    // shape functions reproduce rigid motions exactly, so these hold to rounding (1e-12).
    let mut rng = Rng(0xD1B5_4A32_D192_ED03);
    for i in 0..RANDOM_ELEMENTS {
        let el = random_element(&mut rng, i);
        let (l, rho) = (el.length, el.material.rho);
        let (a, inertia) = (el.section.area(), el.section.inertia());
        let m = el.mass();
        let g = el.gyroscopic();
        let tx = rigid_lateral_motion(l, 1.0, 0.0, 0.0, 0.0);
        let ty = rigid_lateral_motion(l, 0.0, 1.0, 0.0, 0.0);
        let rx = rigid_lateral_motion(l, 0.0, 0.0, 1.0, 0.0);
        let ry = rigid_lateral_motion(l, 0.0, 0.0, 0.0, 1.0);
        let quad = |a: &nalgebra::SVector<f64, 8>, b: &Mat8, c: &nalgebra::SVector<f64, 8>| {
            (a.transpose() * b * c)[(0, 0)]
        };
        let translation = rho * a * l;
        let tilt = rho * a * l.powi(3) / 3.0 + rho * inertia * l;
        assert!(rel(quad(&tx, &m, &tx), translation) < 1e-12, "element {i}");
        assert!(rel(quad(&ty, &m, &ty), translation) < 1e-12, "element {i}");
        assert!(
            quad(&tx, &m, &ty).abs() <= 1e-13 * translation,
            "element {i}"
        );
        assert!(rel(quad(&rx, &m, &rx), tilt) < 1e-12, "element {i}");
        assert!(rel(quad(&ry, &m, &ry), tilt) < 1e-12, "element {i}");
        assert!(rel(el.total_mass(), translation) < 1e-15);
        let polar = 2.0 * rho * inertia * l;
        let gn = g.abs().max();
        assert!(
            rel(quad(&rx, &g, &ry), polar) < 1e-12,
            "element {i}: G sign/size"
        );
        assert!(rel(quad(&ry, &g, &rx), -polar) < 1e-12, "element {i}");
        for t in [&tx, &ty] {
            for q in [&tx, &ty, &rx, &ry] {
                assert!(quad(t, &g, q).abs() <= 1e-13 * gn * l * l, "element {i}");
            }
        }
    }
}

#[test]
fn gyroscopic_matrix_is_skew_symmetric_and_couples_only_the_two_planes() {
    // Expected: gyroscopic forces do no work, so G = -G^T (exactly, by construction); they
    // couple the x-z DOFs (ux, ry) only to the y-z DOFs (uy, rx); K and M couple neither plane
    // to the other.
    let xz = [0, 3, 4, 7];
    let yz = [1, 2, 5, 6];
    let mut rng = Rng(0x94D0_49BB_1331_11EB);
    for i in 0..RANDOM_ELEMENTS {
        let el = random_element(&mut rng, i);
        let g = el.gyroscopic();
        assert_eq!(g + g.transpose(), Mat8::zeros(), "element {i}: G not skew");
        assert!(g.abs().max() > 0.0);
        let (k, m) = (el.stiffness(), el.mass());
        for &a in &xz {
            for &b in &xz {
                assert_eq!(g[(a, b)], 0.0);
            }
            for &b in &yz {
                assert_eq!(k[(a, b)], 0.0);
                assert_eq!(m[(a, b)], 0.0);
            }
        }
        for &a in &yz {
            for &b in &yz {
                assert_eq!(g[(a, b)], 0.0);
            }
        }
    }
}

#[test]
fn the_two_bending_planes_have_the_same_frequencies() {
    // Expected: an axisymmetric shaft has the same natural frequencies in the x-z and y-z
    // planes. Checked on a cantilever of 3 random elements (root node clamped): the x-z
    // (ux, ry) and y-z (uy, rx) sub-problems give equal eigenvalues, and the full lateral
    // problem has each eigenvalue twice. Only rounding separates them: 1e-10 relative.
    let mut rng = Rng(0xBF58_476D_1CE4_E5B9);
    for trial in 0..50 {
        let el = random_element(&mut rng, trial);
        let n = 3;
        let dofs = 4 * (n + 1);
        let mut k = Mat::<f64>::zeros(dofs, dofs);
        let mut m = Mat::<f64>::zeros(dofs, dofs);
        let (ke, me) = (el.stiffness(), el.mass());
        for e in 0..n {
            for i in 0..8 {
                for j in 0..8 {
                    k[(4 * e + i, 4 * e + j)] += ke[(i, j)];
                    m[(4 * e + i, 4 * e + j)] += me[(i, j)];
                }
            }
        }
        let free: Vec<usize> = (4..dofs).collect();
        let xz: Vec<usize> = free
            .iter()
            .copied()
            .filter(|i| [0, 3].contains(&(i % 4)))
            .collect();
        let yz: Vec<usize> = free
            .iter()
            .copied()
            .filter(|i| [1, 2].contains(&(i % 4)))
            .collect();
        let ev_xz = generalized_eigenvalues(&sub(&k, &xz), &sub(&m, &xz));
        let ev_yz = generalized_eigenvalues(&sub(&k, &yz), &sub(&m, &yz));
        let ev_all = generalized_eigenvalues(&sub(&k, &free), &sub(&m, &free));
        for (j, (a, b)) in ev_xz.iter().zip(&ev_yz).enumerate() {
            assert!(
                rel(*a, *b) < 1e-10,
                "trial {trial} mode {j}: x-z {a} vs y-z {b}"
            );
            assert!(
                rel(ev_all[2 * j], *a) < 1e-10,
                "trial {trial}: {ev_all:?} vs {a}"
            );
            assert!(
                rel(ev_all[2 * j + 1], *a) < 1e-10,
                "trial {trial}: {ev_all:?}"
            );
        }
    }
}

// ---------------------------------------------------------------------------
// Shear coefficient
// ---------------------------------------------------------------------------

#[test]
fn cowper_kappa_matches_the_published_formula() {
    // Expected: cowper_kappa_hollow, Cowper (1966) Table 1, hollow circle; its limits
    // 6 (1 + nu) / (7 + 6 nu) (solid) and 2 (1 + nu) / (4 + 3 nu) (thin tube). Same formula,
    // evaluated differently: 1e-14 relative.
    for nu in [0.0, 0.25, 0.3, 0.3374, 0.49] {
        for ratio in [0.0, 0.1, 0.3, 0.5, 0.8, 0.95, 0.999] {
            let s = Section {
                od: 0.2,
                id: 0.2 * ratio,
            };
            let k = s.cowper_kappa(nu);
            let expected = cowper_kappa_hollow(nu, ratio);
            assert!(
                rel(k, expected) < 1e-14,
                "nu {nu}, m {ratio}: {k} vs {expected}"
            );
        }
        let solid_limit = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
        assert!(rel(solid(0.1).cowper_kappa(nu), solid_limit) < 1e-14);
        let thin = Section {
            od: 0.1,
            id: 0.1 * (1.0 - 1e-9),
        };
        let thin_limit = 2.0 * (1.0 + nu) / (4.0 + 3.0 * nu);
        assert!(rel(thin.cowper_kappa(nu), thin_limit) < 1e-8);
    }
    // The familiar numbers: 0.8864 for a solid steel circle (nu = 0.3), 0.5306 for a thin tube.
    assert!((solid(0.1).cowper_kappa(0.3) - 0.886_364).abs() < 1e-6);
    let thin = Section {
        od: 0.1,
        id: 0.1 * (1.0 - 1e-9),
    };
    assert!((thin.cowper_kappa(0.3) - 0.530_612).abs() < 1e-6);
    // BeamElement::new takes nu from E and G (nu = E / 2G - 1 = 0.29926 for this steel).
    let el = BeamElement::new(0.1, Section { od: 0.1, id: 0.04 }, steel());
    let nu = 211e9 / (2.0 * 81.2e9) - 1.0;
    assert!(rel(el.kappa, cowper_kappa_hollow(nu, 0.4)) < 1e-14);
}
