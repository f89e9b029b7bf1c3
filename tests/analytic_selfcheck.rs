mod common;
use common::analytic::*;

use std::f64::consts::PI;

/// Relative difference |a - b| / |b|.
fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Solid circular steel shaft, diameter `d`, length `l`, Cowper shear
/// coefficient for a solid circle.
fn steel_shaft(d: f64, l: f64) -> BeamProps {
    let e = 2.1e11;
    let nu = 0.3;
    let r = 0.5 * d;
    BeamProps {
        e,
        g: e / (2.0 * (1.0 + nu)),
        rho: 7850.0,
        area: PI * r * r,
        inertia: PI * r.powi(4) / 4.0,
        kappa: cowper_kappa_hollow(nu, 0.0),
        length: l,
    }
}

/// Beam with a prescribed slenderness L/r (r = radius of gyration) and
/// shear modulus G = g_factor * E.
fn beam_with_slenderness(l_over_r: f64, g_factor: f64) -> BeamProps {
    let l = 1.0;
    let r = l / l_over_r;
    let area = 1e-3;
    let e = 2.0e11;
    BeamProps {
        e,
        g: g_factor * e,
        rho: 7800.0,
        area,
        inertia: area * r * r,
        kappa: 5.0 / 6.0,
        length: l,
    }
}

// ---------------------------------------------------------------------------
// Euler-Bernoulli
// ---------------------------------------------------------------------------

#[test]
fn eb_free_free_roots_match_tabulated_values() {
    // Expected: Blevins, Formulas for Natural Frequency and Mode Shape,
    // Table 8-1 (free-free / clamped-clamped): 4.730040745, 7.853204624,
    // 10.995607838 (given to 1e-9).
    let roots = eb_free_free_roots(3);
    let expected = [4.730040745, 7.853204624, 10.995607838];
    for (x, x_ref) in roots.iter().zip(expected) {
        assert!((x - x_ref).abs() < 1e-9, "root {x} vs tabulated {x_ref}");
    }
    // Residual of cos x cosh x = 1 (scaled form) at full precision: ~1e-13
    // relative or better on the root itself.
    for x in eb_free_free_roots(8) {
        assert!((x.cos() - 1.0 / x.cosh()).abs() < 1e-14, "residual at {x}");
    }
    // Higher roots approach (2n+1) pi / 2 with error ~2 exp(-(2n+1) pi / 2)
    // (Blevins Table 8-1 note); for n >= 5 that is < 1e-7.
    for (i, x) in eb_free_free_roots(10).iter().enumerate().skip(4) {
        let n = (i + 1) as f64;
        assert!((x - (2.0 * n + 1.0) * PI / 2.0).abs() < 1e-7);
    }
}

#[test]
fn eb_frequencies_hand_values() {
    // Steel shaft d = 50 mm, L = 1 m: sqrt(EI/(rho A)) = (d/4) sqrt(E/rho)
    // = 0.0125 * sqrt(2.1e11/7850) = 64.6517 m^2/s (hand calculation).
    let p = steel_shaft(0.05, 1.0);
    let c = 0.0125 * (2.1e11_f64 / 7850.0).sqrt();
    // Pinned-pinned: (n pi / L)^2 c, i.e. 638.09 rad/s for n = 1 (Blevins
    // Table 8-1), scaling with n^2.
    assert!(rel(eb_pinned_pinned(&p, 1), PI * PI * c) < 1e-14);
    assert!((eb_pinned_pinned(&p, 1) - 638.09).abs() < 0.01);
    assert!(rel(eb_pinned_pinned(&p, 3), 9.0 * eb_pinned_pinned(&p, 1)) < 1e-14);
    // Free-free: (beta L)^2 c with beta L = 4.730040745 -> 1446.5 rad/s.
    let ff = eb_free_free(&p, 2);
    assert!(rel(ff[0], 4.730040745_f64.powi(2) * c) < 1e-9);
    assert!(rel(ff[1], 7.853204624_f64.powi(2) * c) < 1e-9);
}

// ---------------------------------------------------------------------------
// Timoshenko pinned-pinned
// ---------------------------------------------------------------------------

#[test]
fn timoshenko_pinned_pinned_tends_to_eb_for_slender_rigid_shear_beam() {
    // L/r = 1e5 and G = 1e6 E: the Timoshenko correction
    // (1/2)(n pi r/L)^2 (1 + E/(kappa G)) is <= 1.3e-8 for n <= 5, so the
    // Timoshenko and EB values must agree to 1e-7 relative.
    let p = beam_with_slenderness(1e5, 1e6);
    for n in 1..=5 {
        let t = timoshenko_pinned_pinned(&p, n);
        let e = eb_pinned_pinned(&p, n);
        assert!(rel(t, e) < 1e-7, "n = {n}: {t} vs {e}");
        assert!(t <= e);
    }
}

#[test]
fn timoshenko_pinned_pinned_first_order_correction() {
    // Expected: Timoshenko, Young & Weaver, Vibration Problems in
    // Engineering, sec. 5.12: omega_EB / omega_T ~= 1 + delta,
    // delta = (1/2)(n pi r/L)^2 (1 + E/(kappa G)), valid to first order in
    // delta.  The remainder is O(delta^2) (about -0.87 delta^2 for these
    // beams), so the stated tolerance is |omega_EB/omega_T - 1 - delta| <= delta^2,
    // checked for moderately stocky steel shafts (L/r = 50 and 100).
    for (l_over_d, modes) in [(12.5, 1..=2), (25.0, 1..=3)] {
        let d = 0.05;
        let p = steel_shaft(d, l_over_d * d); // r = d/4, so L/r = 4 L/d
        let r = p.radius_of_gyration();
        for n in modes {
            let t = timoshenko_pinned_pinned(&p, n);
            let e = eb_pinned_pinned(&p, n);
            let delta =
                0.5 * (n as f64 * PI * r / p.length).powi(2) * (1.0 + p.e / (p.kappa * p.g));
            let err = e / t - 1.0 - delta;
            assert!(t < e);
            assert!(
                err.abs() <= delta * delta,
                "L/d {l_over_d} n {n}: err {err} delta {delta}"
            );
        }
    }
    // Stockier (L/r = 20): still within 5 % of delta for n = 1.
    let p = steel_shaft(0.05, 0.25);
    let r = p.radius_of_gyration();
    let delta = 0.5 * (PI * r / p.length).powi(2) * (1.0 + p.e / (p.kappa * p.g));
    let ratio = eb_pinned_pinned(&p, 1) / timoshenko_pinned_pinned(&p, 1) - 1.0;
    assert!(rel(ratio, delta) < 0.05);
}

#[test]
fn timoshenko_pinned_pinned_root_satisfies_determinant() {
    // Substituting the returned omega back into the 2x2 determinant of the
    // sin/cos ansatz (w = W sin kz, psi = P cos kz) must give ~0, and the
    // returned root must be the lower (flexural) one: below the cutoff.
    let p = steel_shaft(0.1, 0.4);
    for n in 1..=4 {
        let w = timoshenko_pinned_pinned(&p, n);
        let k = n as f64 * PI / p.length;
        let a11 = p.kga() * k * k - p.rho_a() * w * w;
        let a12 = -p.kga() * k;
        let a22 = p.ei() * k * k + p.kga() - p.rho_i() * w * w;
        let det = a11 * a22 - a12 * a12;
        let scale = (p.kga() * k).powi(2);
        assert!(
            det.abs() < 1e-9 * scale,
            "n = {n}: det/scale = {}",
            det / scale
        );
        assert!(w < eb_pinned_pinned(&p, n));
    }
}

// ---------------------------------------------------------------------------
// Timoshenko free-free
// ---------------------------------------------------------------------------

#[test]
fn timoshenko_free_free_tends_to_eb_for_slender_rigid_shear_beam() {
    // Same slender, shear-rigid beam as the pinned-pinned limit test
    // (L/r = 1e5, G = 1e6 E): corrections of order (beta L r / L)^2 <= 1e-8
    // for the first 5 modes, so agreement to 1e-7 relative with the
    // cos cosh = 1 values is required.
    let p = beam_with_slenderness(1e5, 1e6);
    let t = timoshenko_free_free(&p, 5);
    let e = eb_free_free(&p, 5);
    assert_eq!(t.len(), 5);
    for (i, (ti, ei)) in t.iter().zip(&e).enumerate() {
        assert!(rel(*ti, *ei) < 1e-7, "mode {}: {ti} vs {ei}", i + 1);
    }
}

#[test]
fn timoshenko_free_free_roots_are_zeros_of_unreduced_4x4_determinant() {
    // Independent check of the analytic reduction: every returned root must
    // be a sign change of the raw (column-scaled) 4x4 boundary determinant,
    // the 4x4 determinant must have no other sign changes below the last
    // root (no missed/spurious roots), every root must lie below the EB
    // value (shear and rotary inertia only lower frequencies: Rayleigh
    // quotient argument, Han-Benaroya-Wei 1999) and below the cutoff.
    for l_over_r in [5.0, 20.0, 60.0] {
        let p = beam_with_slenderness(l_over_r, 0.4);
        let wc = p.timoshenko_cutoff();
        let count = if l_over_r < 10.0 { 1 } else { 5 };
        let roots = timoshenko_free_free(&p, count);
        let eb = eb_free_free(&p, count);
        assert_eq!(roots.len(), count);
        for (w, e) in roots.iter().zip(&eb) {
            assert!(*w < *e && *w < wc);
            let lo = timoshenko_free_free_det4(&p, w * (1.0 - 1e-6));
            let hi = timoshenko_free_free_det4(&p, w * (1.0 + 1e-6));
            assert!(lo * hi < 0.0, "L/r {l_over_r}: no 4x4 sign change at {w}");
        }
        // Count sign changes of the 4x4 determinant on a fine grid from
        // 1e-3 of the first EB frequency to just above the last root.
        let w_start = 1e-3 * eb[0];
        let w_end = roots[count - 1] * 1.0005;
        let steps = 200_000;
        let mut changes = 0;
        let mut prev = timoshenko_free_free_det4(&p, w_start);
        for i in 1..=steps {
            let w = w_start + (w_end - w_start) * i as f64 / steps as f64;
            let cur = timoshenko_free_free_det4(&p, w);
            if (cur < 0.0) != (prev < 0.0) {
                changes += 1;
            }
            prev = cur;
        }
        assert_eq!(changes, count, "L/r {l_over_r}");
    }
}

#[test]
fn timoshenko_free_free_shear_lowers_frequencies_monotonically() {
    // Softening the shear modulus must lower every frequency (Rayleigh
    // quotient: the shear strain energy term decreases).
    let stiff = beam_with_slenderness(30.0, 0.4);
    let soft = BeamProps {
        g: 0.1 * stiff.g,
        ..stiff
    };
    let a = timoshenko_free_free(&stiff, 4);
    let b = timoshenko_free_free(&soft, 4);
    for (x, y) in a.iter().zip(&b) {
        assert!(y < x);
    }
}

#[test]
#[should_panic(expected = "cutoff")]
fn timoshenko_free_free_panics_beyond_cutoff() {
    // L/r = 5: omega_c = sqrt(kappa G / rho) / r; only a few modes fit below.
    let p = beam_with_slenderness(5.0, 0.4);
    let _ = timoshenko_free_free(&p, 50);
}

// ---------------------------------------------------------------------------
// Rotors
// ---------------------------------------------------------------------------

#[test]
fn rigid_rotor_reference_numbers() {
    // Expected numbers from the brief, verified by hand from
    // Id w^2 -+ spin Ip w - 2 k a^2 = 0 (Friswell et al. 2010, sec. 3.5):
    // 2 k a^2 = 1.8e5, at rest w = sqrt(1.8e5/0.2) = 948.68;
    // spin 500: w = (-+175 + sqrt(175^2 + 0.8*1.8e5)) / 0.4 = 607.20 / 1482.20.
    // Cylindrical mode sqrt(2k/m) = sqrt(1e5) = 316.23.
    let (k, a, m, id, ip) = (1e6, 0.3, 20.0, 0.2, 0.35);
    assert!((rigid_rotor_cylindrical(k, m) - 316.23).abs() < 0.01);
    let (b0, f0) = rigid_rotor_conical(k, a, id, ip, 0.0);
    assert!((b0 - 948.68).abs() < 0.01 && (f0 - 948.68).abs() < 0.01);
    let (b, f) = rigid_rotor_conical(k, a, id, ip, 500.0);
    assert!((b - 607.20).abs() < 0.01, "backward {b}");
    assert!((f - 1482.20).abs() < 0.01, "forward {f}");
    // Both satisfy their quadratics.
    assert!((id * f * f - 500.0 * ip * f - 2.0 * k * a * a).abs() < 1e-6 * 2.0 * k * a * a);
    assert!((id * b * b + 500.0 * ip * b - 2.0 * k * a * a).abs() < 1e-6 * 2.0 * k * a * a);
}

#[test]
fn jeffcott_critical_speed() {
    // EB: k = 48 EI/L^3 (Roark Table 8.1, central load on simply supported
    // beam).  Steel d = 50 mm, L = 1 m: EI = 2.1e11 * pi 0.05^4/64
    // = 64427.2 N m^2, k = 3.0925e6 N/m; m = 30 kg -> sqrt(k/m) = 321.07 rad/s.
    let p = steel_shaft(0.05, 1.0);
    let m = 30.0;
    let w_eb = jeffcott_critical(p.e, p.inertia, p.length, m, None);
    assert!(rel(w_eb, (48.0 * p.ei() / (m * p.length.powi(3))).sqrt()) < 1e-14);
    assert!((w_eb - 321.07).abs() < 0.01, "{w_eb}");
    // Shear adds flexibility L/(4 kGA): lower critical speed, and the
    // shear-rigid limit recovers EB.
    let w_t = jeffcott_critical(p.e, p.inertia, p.length, m, Some(p.kga()));
    assert!(w_t < w_eb);
    let flex = p.length.powi(3) / (48.0 * p.ei()) + p.length / (4.0 * p.kga());
    assert!(rel(w_t, (1.0 / (flex * m)).sqrt()) < 1e-14);
    let w_rigid = jeffcott_critical(p.e, p.inertia, p.length, m, Some(1e30));
    assert!(rel(w_rigid, w_eb) < 1e-14);
}

#[test]
fn jeffcott_unbalance_response() {
    // |r| = U Omega^2 / |k - m Omega^2 + i c Omega| (Friswell et al. 2010,
    // sec. 2.4).  At resonance Omega = sqrt(k/m) the real part vanishes and
    // |r| = U Omega / c.  At Omega = 0 the response is 0, and for
    // Omega -> infinity |r| -> U/m (rotor spins about its mass centre).
    let (k, m, c, u): (f64, f64, f64, f64) = (4e6, 25.0, 800.0, 1e-4);
    let wn = (k / m).sqrt();
    let r = jeffcott_unbalance_amplitude(k, m, c, u, wn);
    assert!(rel(r, u * wn / c) < 1e-12, "{r} vs {}", u * wn / c);
    assert_eq!(jeffcott_unbalance_amplitude(k, m, c, u, 0.0), 0.0);
    assert!(rel(jeffcott_unbalance_amplitude(k, m, c, u, 1e6 * wn), u / m) < 1e-6);
    // Undamped, below resonance: U Omega^2 / (k - m Omega^2).
    let s = 0.5 * wn;
    assert!(
        rel(
            jeffcott_unbalance_amplitude(k, m, 0.0, u, s),
            u * s * s / (k - m * s * s)
        ) < 1e-14
    );
}

/// Cantilever test case: steel shaft d = 40 mm, L = 0.5 m, disc m = 10 kg,
/// Id = 0.05 kg m^2, Ip = 0.1 kg m^2.
fn cantilever_case() -> (BeamProps, f64, f64, f64) {
    (steel_shaft(0.04, 0.5), 10.0, 0.05, 0.1)
}

#[test]
fn cantilever_tip_stiffness_classical_form() {
    // Without shear the inverse flexibility is EI/L^3 [[12, -6L], [-6L, 4L^2]]
    // (standard cantilever stiffness, e.g. Przemieniecki, Theory of Matrix
    // Structural Analysis, 1968, eq. 5.110 with the root dofs eliminated).
    let (p, ..) = cantilever_case();
    let l = p.length;
    let k = cantilever_tip_stiffness(p.e, p.inertia, None, l);
    let s = p.ei() / l.powi(3);
    assert!(rel(k[0][0], 12.0 * s) < 1e-12);
    assert!(rel(k[0][1], -6.0 * l * s) < 1e-12);
    assert!(rel(k[1][0], -6.0 * l * s) < 1e-12);
    assert!(rel(k[1][1], 4.0 * l * l * s) < 1e-12);
}

#[test]
fn cantilever_disc_whirl_at_rest_matches_2x2_eigenproblem() {
    // At spin 0 forward and backward whirl coincide and must equal the
    // natural frequencies of det(K - w^2 diag(m, Id)) = 0, solved here in
    // closed form: m Id L^2 - (k11 Id + k22 m) L + det K = 0, L = w^2.
    let (p, m, id, ip) = cantilever_case();
    for kga in [None, Some(p.kga())] {
        let (bw, fw) = cantilever_disc_whirl(p.e, p.inertia, kga, p.length, m, id, ip, 0.0);
        assert_eq!(bw.len(), 2);
        assert_eq!(fw.len(), 2);
        let [[k11, k12], [_, k22]] = cantilever_tip_stiffness(p.e, p.inertia, kga, p.length);
        let qa = m * id;
        let qb = -(k11 * id + k22 * m);
        let qc = k11 * k22 - k12 * k12;
        let disc = (qb * qb - 4.0 * qa * qc).sqrt();
        let w1 = ((-qb - disc) / (2.0 * qa)).sqrt();
        let w2 = ((-qb + disc) / (2.0 * qa)).sqrt();
        for list in [&bw, &fw] {
            assert!(rel(list[0], w1) < 1e-12, "{} vs {w1}", list[0]);
            assert!(rel(list[1], w2) < 1e-12, "{} vs {w2}", list[1]);
        }
    }
}

#[test]
fn cantilever_point_mass_limit() {
    // Id = Ip = 0: single mode sqrt(3 EI / (m L^3)) (Blevins Table 6-2,
    // massless cantilever with tip mass); with shear the tip flexibility is
    // L^3/(3EI) + L/kGA.
    let (p, m, ..) = cantilever_case();
    let (bw, fw) = cantilever_disc_whirl(p.e, p.inertia, None, p.length, m, 0.0, 0.0, 0.0);
    let expected = (3.0 * p.ei() / (m * p.length.powi(3))).sqrt();
    assert_eq!(bw.len(), 1);
    assert_eq!(fw.len(), 1);
    assert!(rel(bw[0], expected) < 1e-12 && rel(fw[0], expected) < 1e-12);
    let (_, fw_t) =
        cantilever_disc_whirl(p.e, p.inertia, Some(p.kga()), p.length, m, 0.0, 0.0, 0.0);
    let flex = p.length.powi(3) / (3.0 * p.ei()) + p.length / p.kga();
    assert!(rel(fw_t[0], (1.0 / (m * flex)).sqrt()) < 1e-12);
}

#[test]
fn cantilever_disc_whirl_gyroscopic_trends_and_residual() {
    // Forward roots must rise and backward roots fall with spin (gyroscopic
    // stiffening / softening, Friswell et al. 2010 sec. 3.6 Campbell
    // diagram of the overhung rotor), and every root must satisfy
    // (k11 - m w^2)(k22 - Id w^2 +- Ip spin w) = k12^2.
    let (p, m, id, ip) = cantilever_case();
    let kga = Some(p.kga());
    let [[k11, k12], [_, k22]] = cantilever_tip_stiffness(p.e, p.inertia, kga, p.length);
    let mut prev: Option<(Vec<f64>, Vec<f64>)> = None;
    for i in 0..=20 {
        let spin = 100.0 * i as f64;
        let (bw, fw) = cantilever_disc_whirl(p.e, p.inertia, kga, p.length, m, id, ip, spin);
        assert_eq!(bw.len(), 2);
        assert_eq!(fw.len(), 2);
        for (list, s) in [(&bw, -1.0), (&fw, 1.0)] {
            for &w in list.iter() {
                let a = k11 - m * w * w;
                let b = k22 - id * w * w + s * ip * spin * w;
                let scale = (k11 * k22).max(k12 * k12);
                assert!((a * b - k12 * k12).abs() < 1e-9 * scale);
            }
        }
        if let Some((pb, pf)) = &prev {
            for j in 0..2 {
                assert!(
                    bw[j] < pb[j],
                    "backward mode {j} not falling at spin {spin}"
                );
                assert!(fw[j] > pf[j], "forward mode {j} not rising at spin {spin}");
            }
        }
        prev = Some((bw, fw));
    }
}

#[test]
fn cantilever_critical_speeds_consistent_with_whirl() {
    // At a synchronous critical speed the whirl frequency equals the spin.
    // Ip = 2 Id (disc-like, Ip > Id): only one forward critical speed
    // exists (Friswell et al. 2010 sec. 3.6), two backward ones.
    let (p, m, id, ip) = cantilever_case();
    let kga = Some(p.kga());
    let (bc, fc) = cantilever_disc_critical_speeds(p.e, p.inertia, kga, p.length, m, id, ip);
    assert_eq!(bc.len(), 2);
    assert_eq!(fc.len(), 1);
    for &spin in &bc {
        let (bw, _) = cantilever_disc_whirl(p.e, p.inertia, kga, p.length, m, id, ip, spin);
        assert!(bw.iter().any(|&w| rel(w, spin) < 1e-10), "{bw:?} vs {spin}");
    }
    let (_, fw) = cantilever_disc_whirl(p.e, p.inertia, kga, p.length, m, id, ip, fc[0]);
    assert!(fw.iter().any(|&w| rel(w, fc[0]) < 1e-10));
    // With Ip < Id two forward critical speeds exist.
    let (_, fc2) = cantilever_disc_critical_speeds(p.e, p.inertia, kga, p.length, m, id, 0.5 * id);
    assert_eq!(fc2.len(), 2);
}

// ---------------------------------------------------------------------------
// Torsion and shear coefficient
// ---------------------------------------------------------------------------

#[test]
fn torsion_two_disc_values() {
    // omega^2 = (GJ/L)(1/I1 + 1/I2) (Timoshenko, Young & Weaver sec. 1.7):
    // GJ/L = 1e4, I1 = I2 = 1 -> sqrt(2e4) = 141.421356; I2 -> infinity gives
    // the single disc on a fixed shaft sqrt(GJ/(L I1)) = 100.
    assert!((torsion_two_disc(1e4, 1.0, 1.0) - 141.421356).abs() < 1e-6);
    assert!((torsion_two_disc(1e4, 1.0, 1e30) - 100.0).abs() < 1e-9);
    // GJ/L = 5e4, I1 = 0.2, I2 = 0.8: 5e4 * 6.25 = 312500 -> 559.017.
    assert!((torsion_two_disc(5e4, 0.2, 0.8) - 559.016994).abs() < 1e-6);
}

#[test]
fn cowper_kappa_limits() {
    // Cowper (1966) Table 1: solid circle 6(1+nu)/(7+6nu) = 7.8/8.8 for
    // nu = 0.3; thin-walled tube 2(1+nu)/(4+3nu) = 2.6/4.9.
    assert!((cowper_kappa_hollow(0.3, 0.0) - 7.8 / 8.8).abs() < 1e-15);
    assert!((cowper_kappa_hollow(0.3, 1.0) - 2.6 / 4.9).abs() < 1e-15);
    // nu = 0: 6/7 solid.
    assert!((cowper_kappa_hollow(0.0, 0.0) - 6.0 / 7.0).abs() < 1e-15);
    // Monotone decrease from solid to thin-walled.
    let mut last = cowper_kappa_hollow(0.3, 0.0);
    for i in 1..=10 {
        let k = cowper_kappa_hollow(0.3, 0.1 * i as f64);
        assert!(k < last);
        last = k;
    }
}

#[test]
fn timoshenko_free_free_first_order_rayleigh_correction() {
    // Independent first-order check (Rayleigh quotient perturbation, e.g.
    // Timoshenko, Young & Weaver sec. 5.12 applied to a general mode): with
    // the EB free-free mode phi, rotary inertia adds r^2 int(phi'^2)/int(phi^2)
    // and shear flexibility adds (E/(kappa G)) r^2 int(phi'''^2)/int(phi''^2)
    // to the relative drop of omega^2, so omega_EB/omega_T ~= 1 + delta with
    // delta = (r^2/2) [R1 + (E/(kappa G)) R3].  (For sin modes this is exactly
    // the pinned-pinned formula.)  Tolerance: remainder <= delta^2, as in the
    // pinned-pinned check.
    for l_over_r in [100.0, 200.0] {
        let p = beam_with_slenderness(l_over_r, 0.4);
        let l = p.length;
        let r2 = p.inertia / p.area;
        let t = timoshenko_free_free(&p, 3);
        let e = eb_free_free(&p, 3);
        for (i, x) in eb_free_free_roots(3).into_iter().enumerate() {
            let b = x / l;
            let sigma = (x.cosh() - x.cos()) / (x.sinh() - x.sin());
            let phi = |z: f64| {
                let (ch, sh, c, s) = ((b * z).cosh(), (b * z).sinh(), (b * z).cos(), (b * z).sin());
                [
                    ch + c - sigma * (sh + s),
                    b * (sh - s - sigma * (ch + c)),
                    b * b * (ch - c - sigma * (sh - s)),
                    b * b * b * (sh + s - sigma * (ch - c)),
                ]
            };
            // Composite Simpson rule, 2000 panels.
            let n = 2000;
            let h = l / n as f64;
            let mut ints = [0.0; 4];
            for j in 0..=n {
                let wgt = if j == 0 || j == n {
                    1.0
                } else if j % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                let v = phi(j as f64 * h);
                for (acc, vk) in ints.iter_mut().zip(v) {
                    *acc += wgt * vk * vk;
                }
            }
            let r1 = ints[1] / ints[0];
            let r3 = ints[3] / ints[2];
            let delta = 0.5 * r2 * (r1 + p.e / (p.kappa * p.g) * r3);
            let err = e[i] / t[i] - 1.0 - delta;
            assert!(
                err.abs() <= delta * delta,
                "L/r {l_over_r} mode {}: err {err:e}, delta {delta:e}",
                i + 1
            );
        }
    }
}
