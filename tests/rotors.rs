//! Rotor-level tests: models assembled by `Model::build`, and one rotor assembled here from the
//! element matrices, against closed-form rotor solutions (`common::analytic`) and the published
//! examples of Friswell, Penny, Garvey & Lees, "Dynamics of Rotating Machines", CUP 2010,
//! section 5.9 (numbers as listed in MODEL.md, "Published validation cases"). The eigenvalues,
//! whirl directions and mode types come from the tests' own modal analysis
//! (`common::eigen`: a general eigen-decomposition of the first-order state matrix built from
//! the assembled M, C, G and K), not from the library's `analysis::modal`.
//!
//! All these cases are undamped, so every eigenvalue is +-i omega and |lambda| (the undamped
//! natural frequency) equals the damped one; the comparisons use |lambda|.

mod common;
use common::analytic::*;
use common::eigen::{Mode, ModeType, Speeds, Whirl, modes, quadratic_eigen};

use dual_rotor_casing::fe::{BeamElement, Material, RigidDisc, Section};
use dual_rotor_casing::model::samples::{
    bearing_to_ground, disc, friswell_5_9_1, friswell_5_9_9, single_rotor, with_envelope,
};
use dual_rotor_casing::model::{Geometry, Model, ModelOptions};
use faer::{Mat, c64};

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

/// Relative difference |a - b| / |b|.
fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn build(g: &Geometry) -> Model {
    Model::build(g, ModelOptions::from_geometry(g)).expect("the test geometry builds")
}

fn at_rest() -> Speeds {
    Speeds { lp: 0.0, hp: 0.0 }
}

fn spin(lp: f64) -> Speeds {
    Speeds { lp, hp: 0.0 }
}

fn rpm(n: f64) -> f64 {
    n * std::f64::consts::PI / 30.0
}

/// Undamped natural frequency |lambda| (rad/s).
fn wn(m: &Mode) -> f64 {
    m.eigenvalue.norm()
}

/// The lateral modes, ascending in |lambda|.
fn lateral(model: &Model, speeds: Speeds) -> Vec<Mode> {
    modes(model, speeds)
        .expect("modal analysis succeeds")
        .into_iter()
        .filter(|m| m.mode_type == ModeType::Lateral)
        .collect()
}

fn torsional(model: &Model, speeds: Speeds) -> Vec<Mode> {
    modes(model, speeds)
        .expect("modal analysis succeeds")
        .into_iter()
        .filter(|m| m.mode_type == ModeType::Torsional)
        .collect()
}

/// A pair at rest (isotropic rotor) must be labelled one forward and one backward.
fn assert_one_forward_one_backward(a: &Mode, b: &Mode, what: &str) {
    let mut w = [a.whirl, b.whirl];
    w.sort_by_key(|x| *x == Whirl::Forward);
    assert_eq!(w, [Whirl::Backward, Whirl::Forward], "{what}");
}

/// Compare FE modes with published (rounded) values: |FE - published| <= `rel_tol` relative.
/// Returns the largest relative difference, for the report.
fn compare_published(case: &str, fe: &[Mode], published: &[f64], rel_tol: f64) -> f64 {
    assert!(
        fe.len() >= published.len(),
        "{case}: only {} modes",
        fe.len()
    );
    let mut worst = 0.0_f64;
    for (i, (m, &p)) in fe.iter().zip(published).enumerate() {
        let e = rel(wn(m), p);
        eprintln!(
            "{case}: mode {} FE {:.4} rad/s ({:?}) vs published {p} -> {e:.2e}",
            i + 1,
            wn(m),
            m.whirl
        );
        worst = worst.max(e);
        assert!(
            e <= rel_tol,
            "{case}: mode {} FE {} vs published {p} ({e:e} > {rel_tol:e})",
            i + 1,
            wn(m)
        );
    }
    worst
}

// ---------------------------------------------------------------------------
// Jeffcott rotor
// ---------------------------------------------------------------------------

#[test]
fn jeffcott_rotor_critical_speed() {
    // Expected: jeffcott_critical(E, I, L, m, Some(kappa G A)): massless simply supported
    // shaft with a mid-span point mass, bending plus shear flexibility L^3/(48 EI) + L/(4 kGA)
    // (Roark Table 8.1; Friswell et al. sec. 2.3). The shaft is stocky (L/d = 5) so shear
    // lowers the frequency by 4 %.
    //
    // Model: steel shaft with rho = 1e-2 kg/m^3 (shaft mass 3e-4 kg against the 100 kg disc:
    // effect ~7e-7), disc Id = 1e-4, Ip = 2e-4 kg m^2 (irrelevant: the disc does not tilt in
    // the symmetric first mode). The bearings are 100 times stiffer than the shaft and their
    // compliance is added exactly: each carries half the load, so the mid-span flexibility
    // gains 1 / (2 kb) (a 0.5 % correction). They are not made "rigid" (1e6 x) because
    // light nodes on very stiff springs make the eigenproblem ill-conditioned: the low
    // frequencies then carry a rounding error of about eps (w_max / w)^2, which was 3.5e-4 with
    // 1e6 x bearings (2 elements, rho = 1e-3).
    // The Timoshenko element is exact for static point loads, so the answer must not depend
    // on the mesh: checked with 2 and 8 elements. Tolerance 1e-5, above the shaft-mass and
    // rounding effects (each below 1e-6; a lighter shaft, rho = 1e-3, made the rounding
    // 1.3e-6 on 8 elements).
    let (e, g, length, d, mass) = (211e9, 81.2e9, 1.0, 0.2, 100.0);
    let section = Section { od: d, id: 0.0 };
    let kappa = section.cowper_kappa(e / (2.0 * g) - 1.0);
    let kga = kappa * g * section.area();
    let rigid = jeffcott_critical(e, section.inertia(), length, mass, Some(kga));
    let eb = jeffcott_critical(e, section.inertia(), length, mass, None);
    assert!(rel(rigid, eb) > 0.03, "shear must matter: {rigid} vs {eb}");
    let k_shaft = mass * rigid * rigid;
    let kb = 100.0 * k_shaft;
    let expected = (1.0 / (mass * (1.0 / k_shaft + 1.0 / (2.0 * kb)))).sqrt();
    for n in [2, 8] {
        let mut geo = single_rotor(e, g, 1e-2, length / n as f64, n, d, 0.0);
        geo.discs.push(disc(n / 2 + 1, mass, 1e-4, 2e-4));
        geo.bearings.push(bearing_to_ground(1, kb, kb));
        geo.bearings.push(bearing_to_ground(n + 1, kb, kb));
        let model = build(&geo);
        let lat = lateral(&model, at_rest());
        for m in &lat[..2] {
            let err = rel(wn(m), expected);
            eprintln!(
                "Jeffcott, {n} elements: FE {} vs analytic {expected} rad/s -> {err:.2e}",
                wn(m)
            );
            assert!(err < 1e-5, "{n} elements: FE {} vs {expected}", wn(m));
            assert!(rel(m.frequency_hz * 2.0 * std::f64::consts::PI, wn(m)) < 1e-12);
        }
        assert_one_forward_one_backward(&lat[0], &lat[1], "Jeffcott pair at rest");
        assert!(
            wn(&lat[2]) > 10.0 * expected,
            "a spurious low mode: {}",
            wn(&lat[2])
        );
    }
}

// ---------------------------------------------------------------------------
// Rigid rotor: gyroscopic splitting and whirl labels
// ---------------------------------------------------------------------------

/// The MODEL.md rigid rotor: disc m = 20 kg, Id = 0.2, Ip = 0.35 kg m^2 at the middle of a
/// 0.6 m shaft (a = 0.3 m) on two bearings k = 1e6 N/m. The shaft: 2 elements, d = 0.4 m,
/// Young's modulus `e`, G = e / 2.6, density `rho`.
fn rigid_rotor(e: f64, rho: f64) -> Model {
    let mut geo = single_rotor(e, e / 2.6, rho, 0.3, 2, 0.4, 0.0);
    geo.discs.push(disc(2, 20.0, 0.2, 0.35));
    geo.bearings.push(bearing_to_ground(1, 1e6, 1e6));
    geo.bearings.push(bearing_to_ground(3, 1e6, 1e6));
    build(&geo)
}

/// Shaft section of [`rigid_rotor`] and its Cowper shear rigidity kappa G A for G = e / 2.6.
fn rigid_rotor_shaft(e: f64) -> (Section, f64) {
    let s = Section { od: 0.4, id: 0.0 };
    let g = e / 2.6;
    (s, s.cowper_kappa(e / (2.0 * g) - 1.0) * g * s.area())
}

#[test]
fn rigid_rotor_gyroscopic_splitting_and_whirl_labels() {
    // Expected: rigid_rotor_cylindrical sqrt(2k/m) = 316.23 and rigid_rotor_conical
    // Id w^2 -+ Omega Ip w - 2 k a^2 = 0 (Friswell et al. sec. 3.5): 948.68 x2 at rest;
    // backward 607.20 and forward 1482.20 at Omega = 500 rad/s (published values in
    // MODEL.md, 5 significant digits).
    //
    // The shaft is made nearly rigid and massless: E = 2.13e11 Pa, rho = 7.95e-4 kg/m^3, so
    // its mid-span stiffness (bending and shear) is 3e4 times a bearing and its mass 3e-6 of
    // the disc. Not stiffer and lighter still (e.g. E = 2.11e13, rho = 1e-3, d = 0.2 m,
    // 4 elements): the rounding error of the low frequencies grows as eps (w_max / w)^2, and
    // (w_max / w)^2 ~ (shaft over bearing stiffness) / (shaft over disc mass) was ~1e13 there:
    // the cylindrical pair came out at 316.69 / 317.60 instead of a double 316.23.
    // Tolerance 1e-4: residual shaft flexibility (~3e-5 in the conical modes), shaft mass
    // (~5e-6: its tilt inertia m_s L^2 / 12 is 1e-5 of Id) and rounding (~1e-5). Against the published numbers: their half-unit of the last digit
    // (0.005 rad/s) plus the same 1e-4. The exact agreement, with the shaft flexibility
    // accounted for, is checked in rigid_rotor_on_a_flexible_shaft.
    //
    // This is the sign test of G: with the sign of the gyroscopic matrix reversed, the
    // 607.20 / 1482.20 pair would carry swapped labels (the higher branch must be forward).
    let (k, a, m, id, ip) = (1e6, 0.3, 20.0, 0.2, 0.35);
    let model = rigid_rotor(2.13e11, 7.95e-4);
    let tol = 1e-4;
    let cyl = rigid_rotor_cylindrical(k, m);
    for (omega, published) in [
        (0.0, [316.23, 316.23, 948.68, 948.68]),
        (500.0, [316.23, 316.23, 607.20, 1482.20]),
    ] {
        let (back, fwd) = rigid_rotor_conical(k, a, id, ip, omega);
        let lat = lateral(&model, spin(omega));
        let fe: Vec<f64> = lat.iter().take(4).map(wn).collect();
        let errors: Vec<String> = fe
            .iter()
            .zip([cyl, cyl, back, fwd])
            .map(|(f, x)| format!("{:.1e}", rel(*f, x)))
            .collect();
        eprintln!(
            "rigid rotor at {omega} rad/s: FE {fe:?}, analytic {cyl}, {back}, {fwd}: {errors:?}"
        );
        for (f, x) in fe.iter().zip([cyl, cyl, back, fwd]) {
            assert!(rel(*f, x) < tol, "Omega {omega}: FE {f} vs analytic {x}");
        }
        for (f, p) in fe.iter().zip(published) {
            assert!(
                (f - p).abs() <= 0.005 + tol * p,
                "Omega {omega}: FE {f} vs published {p}"
            );
        }
        // Cylindrical pair: one of each whirl (degenerate at any speed: the disc does not tilt).
        assert_one_forward_one_backward(&lat[0], &lat[1], "cylindrical pair");
        if omega == 0.0 {
            assert_one_forward_one_backward(&lat[2], &lat[3], "conical pair at rest");
        } else {
            assert_eq!(lat[2].whirl, Whirl::Backward, "607.20 must be backward");
            assert_eq!(lat[3].whirl, Whirl::Forward, "1482.20 must be forward");
        }
    }
    // Reversed spin (about -z): the same frequencies, and the whirl is judged against the
    // spin direction, so the labels stay with the frequencies.
    let lat = lateral(&model, spin(-500.0));
    let (back, fwd) = rigid_rotor_conical(k, a, id, ip, 500.0);
    assert!(rel(wn(&lat[2]), back) < tol && rel(wn(&lat[3]), fwd) < tol);
    assert_eq!(lat[2].whirl, Whirl::Backward);
    assert_eq!(lat[3].whirl, Whirl::Forward);
}

#[test]
fn rigid_rotor_on_a_flexible_shaft() {
    // Expected: the rigid-rotor formulas with the massless shaft's flexibility added in series
    // to the bearings (statics of a simply supported Timoshenko beam, Roark Table 8.1):
    // - cylindrical: a mid-span force P deflects the disc by P (1/(2 kb) + L^3/(48 EI)
    //   + L/(4 kGA)), so rigid_rotor_cylindrical(k_c, m) with 2 k_c = 1 / that flexibility;
    // - conical: a mid-span couple M tilts the disc by M (1/(2 kb a^2) + L/(12 EI)
    //   + 1/(L kGA)) (each half is a beam of length L/2 with end moment M/2, zero deflection
    //   at mid-span, shear force M/L), so rigid_rotor_conical(k_t, ...) with
    //   2 k_t a^2 = 1 / that flexibility.
    // The shaft here is only 100 times stiffer than a bearing (E = 7.1e8 Pa: the flexibility
    // changes the frequencies by 0.5 %), nearly massless (rho = 2.65e-4 kg/m^3, 1e-6 of the
    // disc), and well conditioned ((w_max / w)^2 ~ 1e8). The Timoshenko element is exact for
    // these static loads, so the FE must agree to the shaft-mass effect, which is largest in
    // the conical modes (the shaft's tilt inertia m_s L^2 / 12 is 3e-6 of Id: ~1.5e-6 in
    // frequency; measured max 2.7e-6): tolerance 1e-5.
    // Spins 0, 500 and 3000 rad/s (at 3000 the backward conical branch falls below the
    // cylindrical one).
    let (kb, a, m, id, ip): (f64, f64, f64, f64, f64) = (1e6, 0.3, 20.0, 0.2, 0.35);
    let e = 7.1e8;
    let model = rigid_rotor(e, 2.65e-4);
    let (s, kga) = rigid_rotor_shaft(e);
    let (l, ei) = (2.0 * a, e * s.inertia());
    let flex_c = 1.0 / (2.0 * kb) + l.powi(3) / (48.0 * ei) + l / (4.0 * kga);
    let flex_t = 1.0 / (2.0 * kb * a * a) + l / (12.0 * ei) + 1.0 / (l * kga);
    let k_c = 0.5 / flex_c;
    let k_t = 0.5 / (flex_t * a * a);
    assert!(
        rel(k_c, kb) > 4e-3 && rel(k_t, kb) > 4e-3,
        "the shaft flexibility must show"
    );
    let cyl = rigid_rotor_cylindrical(k_c, m);
    for omega in [0.0, 500.0, 3000.0] {
        let (back, fwd) = rigid_rotor_conical(k_t, a, id, ip, omega);
        let lat = lateral(&model, spin(omega));
        let mut expected = [(cyl, None), (cyl, None), (back, Some(Whirl::Backward))];
        expected.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut expected = expected.to_vec();
        expected.push((fwd, Some(Whirl::Forward)));
        for (i, (mode, (x, whirl))) in lat.iter().zip(&expected).enumerate() {
            let err = rel(wn(mode), *x);
            eprintln!(
                "flexible rigid rotor at {omega} rad/s: mode {} FE {} ({:?}) vs {x} -> {err:.2e}",
                i + 1,
                wn(mode),
                mode.whirl
            );
            assert!(err < 1e-5, "Omega {omega}: FE {} vs {x}", wn(mode));
            if omega > 0.0
                && let Some(w) = whirl
            {
                assert_eq!(mode.whirl, *w, "Omega {omega}: mode at {x}");
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Overhung disc on a cantilever, assembled from the element matrices
// ---------------------------------------------------------------------------

/// Whirl direction of a shape on lateral DOFs [ux, uy, rx, ry] per node: with
/// x(t) = Re(phi e^{i w t}), w > 0, an orbit turns about +z (forward for spin about +z) when
/// Im(conj(ux) uy) < 0 (ux = cos w t, uy = sin w t has phi = (1, -i)). Summed over nodes.
fn turns_about_plus_z(shape: &[c64]) -> bool {
    let mut s = 0.0;
    for node in shape.chunks(4) {
        s += (node[0].conj() * node[1]).im;
    }
    s < 0.0
}

#[test]
fn overhung_disc_on_cantilever_whirl_frequencies() {
    // Expected: cantilever_disc_whirl (massless cantilever, rigid tip disc, bending + shear
    // tip flexibility; Friswell et al. sec. 3.6): backward and forward roots of
    // (k11 - m w^2)(k22 - Id w^2 -+ Ip Omega w) - k12^2 = 0 at several spins.
    //
    // The rotor is assembled here from BeamElement::{stiffness, mass, gyroscopic} (3 elements,
    // root node clamped in all four lateral DOFs, which the bearings of a Model cannot do) plus
    // RigidDisc::{mass_matrix, gyroscopic_matrix} at the tip, and solved as a quadratic
    // eigenproblem. The shaft has rho = 0.01 kg/m^3 (mass 1e-5 kg against 10 kg; effect on
    // the frequencies ~2.4e-7, a quarter of the mass ratio), so the element G is negligible and
    // what is tested is the disc G and its sign with respect to the element DOFs, the whirl
    // direction of each branch, and the element stiffness (exact for tip loads, so no mesh
    // error). A lighter shaft would not help: rounding grows as eps (w_max / w)^2, here ~1e-7.
    // Tolerance 2e-6, several times those effects (measured max 4.6e-7). The shear term
    // changes the frequencies by up to 1.3 % (checked to exceed 0.1 %), far above it.
    let steel_massless = Material {
        e: 211e9,
        g: 81.2e9,
        rho: 0.01,
    };
    let (length, d, n) = (0.5, 0.05, 3);
    let section = Section { od: d, id: 0.0 };
    let el = BeamElement::new(length / n as f64, section, steel_massless);
    let tip_disc = RigidDisc {
        mass: 10.0,
        id: 0.05,
        ip: 0.1,
    };
    let kga = el.kappa * steel_massless.g * section.area();

    // Assembly: 4 lateral DOFs per node, nodes 0..=n; node 0 is clamped.
    let dofs = 4 * (n + 1);
    let mut k = Mat::<f64>::zeros(dofs, dofs);
    let mut m = Mat::<f64>::zeros(dofs, dofs);
    let mut g = Mat::<f64>::zeros(dofs, dofs);
    let (ke, me, ge) = (el.stiffness(), el.mass(), el.gyroscopic());
    for e in 0..n {
        for i in 0..8 {
            for j in 0..8 {
                k[(4 * e + i, 4 * e + j)] += ke[(i, j)];
                m[(4 * e + i, 4 * e + j)] += me[(i, j)];
                g[(4 * e + i, 4 * e + j)] += ge[(i, j)];
            }
        }
    }
    // The disc's 5x5 matrices are on [ux, uy, rx, ry, rz]; the first four are the lateral DOFs.
    let (md, gd) = (tip_disc.mass_matrix(), tip_disc.gyroscopic_matrix());
    for i in 0..4 {
        for j in 0..4 {
            m[(4 * n + i, 4 * n + j)] += md[(i, j)];
            g[(4 * n + i, 4 * n + j)] += gd[(i, j)];
        }
    }
    let free: Vec<usize> = (4..dofs).collect();
    let pick = |a: &Mat<f64>| Mat::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])]);
    let (k, m, g) = (pick(&k), pick(&m), pick(&g));

    let mut worst = 0.0_f64;
    let mut shear_effect = 0.0_f64;
    for omega in [0.0, 100.0, 1000.0, 3000.0, 10000.0] {
        let (back, fwd) = cantilever_disc_whirl(
            steel_massless.e,
            section.inertia(),
            Some(kga),
            length,
            tip_disc.mass,
            tip_disc.id,
            tip_disc.ip,
            omega,
        );
        let (back_eb, fwd_eb) = cantilever_disc_whirl(
            steel_massless.e,
            section.inertia(),
            None,
            length,
            tip_disc.mass,
            tip_disc.id,
            tip_disc.ip,
            omega,
        );
        assert_eq!((back.len(), fwd.len()), (2, 2));
        let d = Mat::from_fn(g.nrows(), g.ncols(), |i, j| omega * g[(i, j)]);
        let pairs = quadratic_eigen(&m, &d, &k);
        let lowest = &pairs[..4];
        // Everything else is a mode of the (nearly massless) shaft, far above.
        assert!(pairs[4].0.norm() > 100.0 * fwd[1].max(back[1]));
        let mut fe_back: Vec<f64> = Vec::new();
        let mut fe_fwd: Vec<f64> = Vec::new();
        for (lambda, shape) in lowest {
            assert!(
                lambda.re.abs() <= 1e-9 * lambda.norm(),
                "undamped: {lambda}"
            );
            if turns_about_plus_z(shape) {
                fe_fwd.push(lambda.norm());
            } else {
                fe_back.push(lambda.norm());
            }
        }
        if omega == 0.0 {
            // At rest every frequency is a double root; the solver's basis of each pair is
            // arbitrary, so only the frequencies are compared.
            let mut all: Vec<f64> = lowest.iter().map(|p| p.0.norm()).collect();
            all.sort_by(f64::total_cmp);
            for (f, x) in all.iter().zip([back[0], fwd[0], back[1], fwd[1]]) {
                let e = rel(*f, x);
                worst = worst.max(e);
                assert!(e < 2e-6, "at rest: FE {f} vs {x}");
            }
            continue;
        }
        eprintln!(
            "cantilever at {omega} rad/s: FE backward {fe_back:?} forward {fe_fwd:?}; analytic \
             backward {back:?} forward {fwd:?}"
        );
        assert_eq!(
            (fe_back.len(), fe_fwd.len()),
            (2, 2),
            "whirl directions at {omega}"
        );
        for (fe, exact, eb) in [(&fe_back, &back, &back_eb), (&fe_fwd, &fwd, &fwd_eb)] {
            for i in 0..2 {
                let e = rel(fe[i], exact[i]);
                worst = worst.max(e);
                assert!(
                    e < 2e-6,
                    "Omega {omega}: FE {} vs analytic {}",
                    fe[i],
                    exact[i]
                );
                shear_effect = shear_effect.max(rel(exact[i], eb[i]));
            }
        }
        // The forward branch is stiffened by the spin, the backward one softened.
        assert!(fe_fwd[1] > fe_back[1] && fe_fwd[0] > fe_back[0]);
    }
    eprintln!(
        "cantilever: worst relative error {worst:.2e}, shear effect up to {shear_effect:.2e}"
    );
    assert!(
        shear_effect > 1e-3,
        "the shear term must be visible above the tolerance"
    );
}

// ---------------------------------------------------------------------------
// Spinning shaft with distributed mass: the element gyroscopic matrix
// ---------------------------------------------------------------------------

/// Whirl frequency (rad/s) of mode `n` of a spinning, simply supported, uniform Timoshenko
/// shaft (shear, rotary inertia and the shaft's own gyroscopic moments), `forward` or
/// backward, at spin `omega`.
///
/// Derivation: per unit length the shaft is a disc of diametral inertia rho I and polar
/// inertia 2 rho I, so for a circular whirl at w the rotary-inertia term rho I w^2 of the
/// Timoshenko equations becomes rho I w (w -+ 2 Omega) (minus: forward, gyroscopic
/// stiffening; the same rule as the disc in rigid_rotor_conical). The pinned-end modes
/// w = W sin(k z), psi = P cos(k z), k = n pi / L, remain exact, and the 2x2 determinant of
/// timoshenko_pinned_pinned becomes
/// f(w) = (kGA k^2 - rho A w^2)(EI k^2 + kGA - rho I w^2 +- 2 rho I Omega w) - (kGA k)^2.
/// f(0) = kGA EI k^4 > 0 and f = -(kGA k)^2 < 0 at w = k sqrt(kGA / rho A), bracketing the
/// flexural root (for this shaft the second factor stays positive there, so the root is
/// unique). Derived here; it is the spinning-shaft form of the continuous-rotor equations in
/// Genta, "Dynamics of Rotating Systems" (2005), and reduces to timoshenko_pinned_pinned at
/// Omega = 0 (checked in the test).
fn spinning_pinned_shaft(p: &BeamProps, n: usize, omega: f64, forward: bool) -> f64 {
    let k = n as f64 * std::f64::consts::PI / p.length;
    let s = if forward { 1.0 } else { -1.0 };
    let (kga, ei, ra, ri) = (p.kga(), p.ei(), p.rho_a(), p.rho_i());
    let f = |w: f64| {
        (kga * k * k - ra * w * w) * (ei * k * k + kga - ri * w * w + s * 2.0 * ri * omega * w)
            - (kga * k).powi(2)
    };
    bisect(f, 0.0, k * (kga / ra).sqrt())
}

#[test]
fn spinning_shaft_gyroscopic_splitting() {
    // Expected: spinning_pinned_shaft above (exact for the continuous Timoshenko shaft).
    // Model: uniform steel shaft L = 1 m, d = 0.1 m (L/d = 10), 40 elements, bearings 1e6 x
    // the shaft stiffness at both ends (pinned), spin 3000 rad/s (2.3 x the first frequency).
    // Here the shaft's own G is the only gyroscopic term, so this checks the element G.
    // Tolerance: the element's h^2 discretisation error (see tests/elements.rs) is 4.6e-6 and
    // 6.7e-5 for modes 1 and 2 at rest on 40 elements; 1.5e-4 is twice the worst (measured
    // 4.4e-6 and 6.8e-5 at speed). The splitting w_F - w_B is about 2.7 % of w, and is
    // checked to 1 % of itself (measured 1.7e-4): an element G off by a factor 2 (e.g. rho I
    // instead of 2 rho I) would fail that by 50 %.
    let (e, g, rho, length, d, n) = (211e9, 81.2e9, 7810.0, 1.0, 0.1, 40);
    let geo0 = single_rotor(e, g, rho, length / n as f64, n, d, 0.0);
    let section = Section { od: d, id: 0.0 };
    let kappa = section.cowper_kappa(e / (2.0 * g) - 1.0);
    let p = BeamProps {
        e,
        g,
        rho,
        area: section.area(),
        inertia: section.inertia(),
        kappa,
        length,
    };
    let kb = 1e6 * 48.0 * e * section.inertia() / length.powi(3);
    let mut geo = geo0;
    geo.bearings.push(bearing_to_ground(1, kb, kb));
    geo.bearings.push(bearing_to_ground(n + 1, kb, kb));
    let model = build(&geo);
    for mode in 1..=3 {
        for forward in [false, true] {
            let still = spinning_pinned_shaft(&p, mode, 0.0, forward);
            assert!(rel(still, timoshenko_pinned_pinned(&p, mode)) < 1e-12);
        }
    }
    let omega = 3000.0;
    let lat = lateral(&model, spin(omega));
    for mode in 1..=2 {
        let b = spinning_pinned_shaft(&p, mode, omega, false);
        let f = spinning_pinned_shaft(&p, mode, omega, true);
        let (mb, mf) = (&lat[2 * mode - 2], &lat[2 * mode - 1]);
        let (eb, ef) = (rel(wn(mb), b), rel(wn(mf), f));
        let split_err = rel(wn(mf) - wn(mb), f - b);
        eprintln!(
            "spinning shaft mode {mode}: FE B {} F {} vs analytic B {b} F {f}: errors {eb:.2e}, \
             {ef:.2e}; splitting {} vs {} ({split_err:.2e})",
            wn(mb),
            wn(mf),
            wn(mf) - wn(mb),
            f - b
        );
        assert!(eb < 1.5e-4 && ef < 1.5e-4, "mode {mode}");
        assert!((f - b) / b > 0.02, "the splitting must be visible");
        assert!(split_err < 0.01, "mode {mode}: splitting error {split_err}");
        assert_eq!(mb.whirl, Whirl::Backward, "mode {mode} lower branch");
        assert_eq!(mf.whirl, Whirl::Forward, "mode {mode} upper branch");
    }
}

// ---------------------------------------------------------------------------
// Friswell et al. (2010), section 5.9
// ---------------------------------------------------------------------------

/// Tolerance for the published examples: 0.05 %. The published values have 4-5 significant
/// digits (rounding alone is up to 6e-5 for 82.65); the same model as the book's (6
/// Timoshenko elements, Cowper kappa, consistent mass) reproduces them to at most 8.4e-5
/// (5.9.9 at rest), so 5e-4 leaves a margin while still catching any modelling slip of
/// practical size (the measured differences are printed by each test).
const PUBLISHED: f64 = 5e-4;

#[test]
fn friswell_5_9_1_at_rest() {
    // Expected: Friswell et al. (2010) example 5.9.1, 0 rpm: 86.66 x2, 274.31 x2, 716.78 x2
    // rad/s (MODEL.md). Same model as the book (6 Timoshenko elements, Cowper kappa,
    // consistent mass), so only rounding of the published numbers should separate them.
    let model = build(&friswell_5_9_1(6, 1e6, 1e6));
    let lat = lateral(&model, at_rest());
    let worst = compare_published(
        "5.9.1 0 rpm",
        &lat,
        &[86.66, 86.66, 274.31, 274.31, 716.78, 716.78],
        PUBLISHED,
    );
    for pair in lat[..6].chunks(2) {
        assert_one_forward_one_backward(&pair[0], &pair[1], "5.9.1 pair at rest");
    }
    eprintln!("5.9.1 0 rpm: worst {worst:.2e}");
}

#[test]
fn friswell_5_9_1_at_4000_rpm_with_whirl_labels() {
    // Expected: example 5.9.1 at 4000 rpm: 85.39 B, 87.80 F, 251.78 B, 294.71 F, 600.18 B,
    // 827.08 F rad/s (MODEL.md).
    let model = build(&friswell_5_9_1(6, 1e6, 1e6));
    let lat = lateral(&model, spin(rpm(4000.0)));
    let worst = compare_published(
        "5.9.1 4000 rpm",
        &lat,
        &[85.39, 87.80, 251.78, 294.71, 600.18, 827.08],
        PUBLISHED,
    );
    let labels: Vec<Whirl> = lat[..6].iter().map(|m| m.whirl).collect();
    use Whirl::{Backward as B, Forward as F};
    assert_eq!(labels, [B, F, B, F, B, F]);
    eprintln!("5.9.1 4000 rpm: worst {worst:.2e}");
}

#[test]
fn friswell_5_9_1_torsion_mode() {
    // Expected: example 5.9.1 with free-free torsion (the rigid rotation removed): one
    // torsional mode at 650.41 rad/s at any speed (MODEL.md). The torsion DOFs are not
    // coupled to the lateral ones or to the spin, so the value must not move with speed.
    let model = build(&friswell_5_9_1(6, 1e6, 1e6));
    for speed in [0.0, rpm(4000.0)] {
        let all = modes(&model, spin(speed)).unwrap();
        let tor: Vec<&Mode> = all
            .iter()
            .filter(|m| m.mode_type == ModeType::Torsional)
            .collect();
        // No rigid-body torsion mode left, and the first torsional mode is the published one.
        assert!(
            all.iter().all(|m| wn(m) > 1.0),
            "a rigid-body mode survived"
        );
        let t = tor.first().expect("a torsional mode");
        let e = rel(wn(t), 650.41);
        eprintln!(
            "5.9.1 torsion at {speed:.1} rad/s: FE {} vs 650.41 -> {e:.2e}",
            wn(t)
        );
        assert!(e < PUBLISHED, "torsion {} vs 650.41", wn(t));
        assert_eq!(t.whirl, Whirl::None);
        assert!(t.torsion_share > 0.99);
    }
}

#[test]
fn friswell_5_9_2_anisotropic_bearings() {
    // Expected: example 5.9.2, kxx = 1e6, kyy = 0.8e6 N/m, 0 rpm: 82.65, 86.66, 254.52, 274.31,
    // 679.49, 716.79 rad/s (MODEL.md, which lists the case with 48 elements).
    // The book's example is "the same system as example 5.9.1" with its 6 elements, and the
    // 6-element model reproduces all six values to 2e-5. On 48 elements the third pair moves
    // down by 3e-4 (716.80 -> 716.58 in x, 679.50 -> 679.31 in y): the element's h^2 mesh
    // convergence (tests/elements.rs), while the published x value 716.79 is the 6-element one
    // of example 5.9.1 (716.78 +- rounding). Both meshes are checked at the 0.05 % tolerance.
    let published = [82.65, 86.66, 254.52, 274.31, 679.49, 716.79];
    for n in [6, 48] {
        let model = build(&friswell_5_9_1(n, 1e6, 0.8e6));
        let lat = lateral(&model, at_rest());
        let worst = compare_published(&format!("5.9.2 {n} elements"), &lat, &published, PUBLISHED);
        eprintln!("5.9.2 {n} elements: worst {worst:.2e}");
    }
}

/// Example 5.9.9 as published (MODEL.md): the 5.9.1 shaft (6 elements of 0.25 m, d = 0.05 m,
/// E = 211 GPa, G = 81.2 GPa, rho = 7810 kg/m^3), bearings of 10 MN/m at 0 and 1.0 m (nodes
/// 1 and 5), and a single disc, Do 0.35 m, 0.07 m wide, of the shaft's steel (51.52 kg, Id
/// 0.4235, Ip 0.805 kg m^2), at the free end 1.5 m (node 7).
fn overhung_5_9_9() -> Geometry {
    let mut g = single_rotor(211e9, 81.2e9, 7810.0, 0.25, 6, 0.05, 0.0);
    g.discs.push(with_envelope(
        disc(7, 51.52, 0.4235, 0.805),
        0.175,
        0.07,
        "m",
    ));
    g.bearings.push(bearing_to_ground(1, 10e6, 10e6));
    g.bearings.push(bearing_to_ground(5, 10e6, 10e6));
    g
}

#[test]
fn friswell_5_9_9_overhung_rotor() {
    // Expected: example 5.9.9 (overhung disc), 0 rpm: 90.14 x2, 630.73 x2, 830.43 x2;
    // 4000 rpm: 76.19, 103.91, 565.99, 634.23, 647.75, 1174.2 rad/s (MODEL.md), lateral modes.
    // Tolerance 0.05 % (measured max 8e-5).
    // Whirl labels are not published for this case; those implied by the numbers are checked:
    // 76.19 (below 90.14) and 565.99 (below 630.73) are backward, 103.91 and 1174.2 (above
    // every rest value they could come from) forward, and the middle two are one of each.
    let model = build(&overhung_5_9_9());
    let rest = lateral(&model, at_rest());
    let w0 = compare_published(
        "5.9.9 0 rpm",
        &rest,
        &[90.14, 90.14, 630.73, 630.73, 830.43, 830.43],
        PUBLISHED,
    );
    let lat = lateral(&model, spin(rpm(4000.0)));
    let w1 = compare_published(
        "5.9.9 4000 rpm",
        &lat,
        &[76.19, 103.91, 565.99, 634.23, 647.75, 1174.2],
        PUBLISHED,
    );
    assert_eq!(lat[0].whirl, Whirl::Backward);
    assert_eq!(lat[1].whirl, Whirl::Forward);
    assert_eq!(lat[2].whirl, Whirl::Backward);
    assert_one_forward_one_backward(&lat[3], &lat[4], "5.9.9 634.23 / 647.75");
    assert_eq!(lat[5].whirl, Whirl::Forward);
    eprintln!("5.9.9: worst {w0:.2e} (0 rpm), {w1:.2e} (4000 rpm)");
}

#[test]
fn friswell_5_9_9_sample_is_the_published_rotor() {
    // Expected: samples::friswell_5_9_9() describes example 5.9.9 as published (MODEL.md:
    // one disc, Do 0.35 m, at the free end; see overhung_5_9_9), so that callers of the sample
    // get the published frequencies (90.14 rad/s first, checked in
    // friswell_5_9_9_overhung_rotor).
    let sample = friswell_5_9_9();
    let published = overhung_5_9_9();
    assert_eq!(sample.lp, published.lp, "shaft");
    assert_eq!(sample.bearings, published.bearings, "bearings");
    assert_eq!(
        sample.discs, published.discs,
        "discs: example 5.9.9 has a single disc at the free end"
    );
}

// ---------------------------------------------------------------------------
// Torsion
// ---------------------------------------------------------------------------

#[test]
fn torsion_two_discs_on_a_massless_shaft() {
    // Expected: torsion_two_disc, w^2 = (G J / L)(1 / I1 + 1 / I2) (Timoshenko, Young &
    // Weaver sec. 1.7). Model: 4 elements of a steel shaft with rho = 1e-3 kg/m^3 (polar
    // inertia 6e-10 kg m^2 against 0.3 and 0.8), discs at both ends, free-free torsion with
    // the rigid rotation removed; lateral bearings at both ends only to hold the lateral
    // rigid-body modes (they do not touch torsion). Linear torsion elements are exact for a
    // massless shaft, so the tolerance is 1e-6, far above the shaft-inertia effect (~1e-9).
    // Torsion is independent of the spin: checked at rest and at 1000 rad/s.
    let (e, g, length, d, n) = (211e9, 81.2e9, 1.0, 0.05, 4);
    let (i1, i2) = (0.3, 0.8);
    let mut geo = single_rotor(e, g, 1e-3, length / n as f64, n, d, 0.0);
    geo.discs.push(disc(1, 10.0, 0.15, i1));
    geo.discs.push(disc(n + 1, 20.0, 0.4, i2));
    geo.bearings.push(bearing_to_ground(1, 1e7, 1e7));
    geo.bearings.push(bearing_to_ground(n + 1, 1e7, 1e7));
    let model = build(&geo);
    let section = Section { od: d, id: 0.0 };
    let expected = torsion_two_disc(g * section.polar() / length, i1, i2);
    for speed in [0.0, 1000.0] {
        let tor = torsional(&model, spin(speed));
        let t = &tor[0];
        let err = rel(wn(t), expected);
        eprintln!(
            "two-disc torsion at {speed} rad/s: FE {} vs {expected} -> {err:.2e}",
            wn(t)
        );
        assert!(err < 1e-6, "FE {} vs {expected}", wn(t));
        assert!(
            wn(&tor[1]) > 100.0 * expected,
            "next torsion mode {}",
            wn(&tor[1])
        );
    }
}
