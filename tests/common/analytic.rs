//! Independent analytic reference solutions for the finite-element tests.
//!
//! Everything in this module is derived from closed-form beam / rotor theory
//! (Euler-Bernoulli and Timoshenko beams, massless-shaft rotor models); no
//! finite elements are used anywhere.  All quantities are SI: lengths in m,
//! moduli in Pa, densities in kg/m^3, masses in kg, inertias in kg m^2,
//! stiffnesses in N/m (translational) or N m/rad (rotational), and every
//! returned frequency is a circular frequency in rad/s.
//!
//! Whirl sign convention (rotor functions): *forward* whirl is whirl in the
//! same direction as the spin, *backward* whirl is against it.  For a disc
//! with polar moment `ip` spinning at `spin` and whirling at `w > 0`, the
//! gyroscopic moment adds `+ip*spin*w` to the tilt stiffness for forward
//! whirl (gyroscopic stiffening, frequency rises with spin) and `-ip*spin*w`
//! for backward whirl (frequency falls with spin).
//!
//! References used throughout:
//! * [Blevins] R. D. Blevins, *Formulas for Natural Frequency and Mode Shape*,
//!   Van Nostrand Reinhold 1979 (Krieger reprint 2001), Table 8-1.
//! * [Rao] S. S. Rao, *Vibration of Continuous Systems*, Wiley 2007,
//!   ch. 11 (Euler-Bernoulli and Timoshenko beams).
//! * [HBW] S. M. Han, H. Benaroya, T. Wei, "Dynamics of transversely
//!   vibrating beams using four engineering theories", J. Sound Vib. 225(5)
//!   (1999) 935-988.
//! * [TNC] R. W. Traill-Nash, A. R. Collar, "The effects of shear flexibility
//!   and rotatory inertia on the bending vibrations of beams", Q. J. Mech.
//!   Appl. Math. 6 (1953) 186-222.
//! * [TYW] S. Timoshenko, D. H. Young, W. Weaver, *Vibration Problems in
//!   Engineering*, 4th ed., Wiley 1974, sec. 5.12.
//! * [FPGL] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees,
//!   *Dynamics of Rotating Machines*, Cambridge University Press 2010,
//!   ch. 2-3 (Jeffcott rotor, rigid rotors, gyroscopic effects).
//! * [Genta] G. Genta, *Dynamics of Rotating Systems*, Springer 2005, ch. 3-4.
//! * [Roark] W. C. Young, R. G. Budynas, *Roark's Formulas for Stress and
//!   Strain*, 7th ed., McGraw-Hill 2002, Table 8.1 (beam deflections,
//!   including the shear-deflection term).
//! * [Cowper] G. R. Cowper, "The shear coefficient in Timoshenko's beam
//!   theory", J. Appl. Mech. 33 (1966) 335-340, Table 1.

use std::f64::consts::PI;

/// Uniform beam properties (SI units).
///
/// `inertia` is the second moment of area I (m^4) and `kappa` the
/// Timoshenko shear coefficient, so the shear rigidity is `kappa * g * area`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamProps {
    pub e: f64,
    pub g: f64,
    pub rho: f64,
    pub area: f64,
    pub inertia: f64,
    pub kappa: f64,
    pub length: f64,
}

impl BeamProps {
    /// Bending rigidity E I (N m^2).
    pub fn ei(&self) -> f64 {
        self.e * self.inertia
    }

    /// Shear rigidity kappa G A (N).
    pub fn kga(&self) -> f64 {
        self.kappa * self.g * self.area
    }

    /// Mass per unit length rho A (kg/m).
    pub fn rho_a(&self) -> f64 {
        self.rho * self.area
    }

    /// Rotary inertia per unit length rho I (kg m).
    pub fn rho_i(&self) -> f64 {
        self.rho * self.inertia
    }

    /// Radius of gyration r = sqrt(I / A) (m).
    pub fn radius_of_gyration(&self) -> f64 {
        (self.inertia / self.area).sqrt()
    }

    /// Timoshenko cut-off frequency omega_c = sqrt(kappa G A / (rho I)) (rad/s),
    /// above which the second ("shear") spectrum appears [HBW, sec. 6].
    pub fn timoshenko_cutoff(&self) -> f64 {
        (self.kga() / self.rho_i()).sqrt()
    }
}

/// Root of a continuous scalar function by plain bisection on `[a, b]`
/// (`a < b`, `f(a)` and `f(b)` of opposite sign or one of them zero).
///
/// Iterates until the midpoint is no longer strictly inside the bracket,
/// i.e. to the last bit of f64 precision (relative accuracy ~1e-16).
/// Panics if the bracket does not contain a sign change.
pub fn bisect<F: Fn(f64) -> f64>(f: F, a: f64, b: f64) -> f64 {
    assert!(a < b, "bisect: need a < b, got a = {a}, b = {b}");
    let (mut lo, mut hi) = (a, b);
    let mut f_lo = f(lo);
    let f_hi = f(hi);
    if f_lo == 0.0 {
        return lo;
    }
    if f_hi == 0.0 {
        return hi;
    }
    assert!(
        (f_lo < 0.0) != (f_hi < 0.0),
        "bisect: no sign change on [{a}, {b}] (f = {f_lo}, {f_hi})"
    );
    for _ in 0..2200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let f_mid = f(mid);
        if f_mid == 0.0 {
            return mid;
        }
        if (f_mid < 0.0) == (f_lo < 0.0) {
            lo = mid;
            f_lo = f_mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Positive real roots of `a x^2 + b x + c = 0`, ascending, computed with the
/// cancellation-free form x = q / a, x = c / q, q = -(b + sgn(b) sqrt(b^2 - 4ac)) / 2
/// (Press et al., *Numerical Recipes*, 3rd ed., sec. 5.6).  Handles `a == 0`.
pub fn positive_quadratic_roots(a: f64, b: f64, c: f64) -> Vec<f64> {
    let mut roots = Vec::new();
    if a == 0.0 {
        if b != 0.0 {
            roots.push(-c / b);
        }
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc >= 0.0 {
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            if q != 0.0 {
                roots.push(q / a);
                roots.push(c / q);
            } else {
                // b == 0 and c == 0
                roots.push(0.0);
            }
        }
    }
    roots.retain(|&x| x > 0.0);
    roots.sort_by(f64::total_cmp);
    roots
}

// ---------------------------------------------------------------------------
// Euler-Bernoulli beams
// ---------------------------------------------------------------------------

/// Euler-Bernoulli simply supported (pinned-pinned) beam, mode `n >= 1`:
///
/// omega_n = (n pi / L)^2 sqrt(E I / (rho A))   [rad/s]
///
/// Source: [Blevins] Table 8-1 (pinned-pinned), [Rao] eq. (11.37).
pub fn eb_pinned_pinned(p: &BeamProps, n: usize) -> f64 {
    assert!(n >= 1, "eb_pinned_pinned: mode number n must be >= 1");
    let k = n as f64 * PI / p.length;
    k * k * (p.ei() / p.rho_a()).sqrt()
}

/// First `count` non-zero roots x = beta L of the free-free (and also the
/// clamped-clamped) Euler-Bernoulli frequency equation
///
/// cos(x) cosh(x) = 1,
///
/// evaluated in the well-scaled form cos(x) - 1/cosh(x) = 0.  For n >= 1 the
/// n-th root lies in (n pi, (n+1) pi) (the left side is -(+-1) - small and
/// +-1 - small at the ends, and cos is monotone there), so each is
/// bracketed exactly and bisected to full f64 precision.  The rigid-body
/// root x = 0 is excluded.  Reference values 4.730040745, 7.853204624,
/// 10.995607838: [Blevins] Table 8-1.
pub fn eb_free_free_roots(count: usize) -> Vec<f64> {
    let f = |x: f64| x.cos() - 1.0 / x.cosh();
    (1..=count)
        .map(|n| {
            let a = n as f64 * PI;
            bisect(f, a, a + PI)
        })
        .collect()
}

/// First `count` non-zero flexural natural frequencies (rad/s) of a
/// free-free Euler-Bernoulli beam:
///
/// omega_n = (beta_n L)^2 / L^2 sqrt(E I / (rho A)),  cos(beta L) cosh(beta L) = 1.
///
/// Source: [Blevins] Table 8-1, [Rao] sec. 11.5.  The two rigid-body
/// modes (omega = 0) are excluded.
pub fn eb_free_free(p: &BeamProps, count: usize) -> Vec<f64> {
    let c = (p.ei() / p.rho_a()).sqrt() / (p.length * p.length);
    eb_free_free_roots(count)
        .into_iter()
        .map(|x| x * x * c)
        .collect()
}

// ---------------------------------------------------------------------------
// Timoshenko beams
// ---------------------------------------------------------------------------

/// Timoshenko simply supported beam, flexural (lower) branch of mode `n >= 1`.
///
/// Governing equations ([HBW] eqs. (82)-(83), [Rao] sec. 11.8), with
/// w = deflection and psi = cross-section rotation:
///
/// rho A w_tt = kappa G A (w'' - psi'),
/// rho I psi_tt = E I psi'' + kappa G A (w' - psi).
///
/// Pinned ends (w = 0, E I psi' = 0) are satisfied exactly by
/// w = W sin(k z), psi = P cos(k z), k = n pi / L.  Substituting (time
/// factor e^{i omega t}) gives
///
/// [ kGA k^2 - rho A omega^2      -kGA k                          ] [W]   [0]
/// [ -kGA k                       E I k^2 + kGA - rho I omega^2   ] [P] = [0]
///
/// whose determinant is the quadratic in lambda = omega^2
///
/// rho A rho I lambda^2
///   - (kGA k^2 rho I + (E I k^2 + kGA) rho A) lambda
///   + kGA E I k^4 = 0
///
/// (the k^2 kGA^2 terms cancel).  The discriminant is (x+y+z)^2 - 4xy >= 0
/// with x = kGA k^2 rho I, y = E I k^2 rho A, z = kGA rho A, so both roots
/// are real and positive.  The lower root is the flexural frequency and is
/// computed as lambda = 2 C / (B + sqrt(B^2 - 4 A C)) (no cancellation, and
/// valid even when rho I = 0).
pub fn timoshenko_pinned_pinned(p: &BeamProps, n: usize) -> f64 {
    assert!(
        n >= 1,
        "timoshenko_pinned_pinned: mode number n must be >= 1"
    );
    let k = n as f64 * PI / p.length;
    let k2 = k * k;
    let (kga, ei, ra, ri) = (p.kga(), p.ei(), p.rho_a(), p.rho_i());
    let qa = ra * ri;
    let qb = kga * k2 * ri + (ei * k2 + kga) * ra;
    let qc = kga * ei * k2 * k2;
    let disc = (qb * qb - 4.0 * qa * qc).max(0.0);
    let lambda = 2.0 * qc / (qb + disc.sqrt());
    lambda.sqrt()
}

/// Wavenumbers (alpha, beta) of a Timoshenko beam vibrating at `omega`
/// below the cut-off frequency.
///
/// With w ~ e^{s z} the governing equations (see [`timoshenko_pinned_pinned`])
/// give the characteristic equation ([HBW] eq. (88), [TNC])
///
/// kGA E I s^4 + (kGA rho I + rho A E I) omega^2 s^2
///   + rho A omega^2 (rho I omega^2 - kGA) = 0.
///
/// As a quadratic in S = s^2 it has (for 0 < omega < omega_c) one positive
/// root S = alpha^2 and one negative root S = -beta^2, so the general
/// solution is w = C1 cosh(alpha z) + C2 sinh(alpha z) + C3 cos(beta z) + C4 sin(beta z).
/// alpha^2 is evaluated as -2c / (b + sqrt(b^2 - 4ac)) to avoid cancellation.
/// Returns alpha = 0 exactly at the cut-off.
pub fn timoshenko_wavenumbers(p: &BeamProps, omega: f64) -> (f64, f64) {
    let (kga, ei, ra, ri) = (p.kga(), p.ei(), p.rho_a(), p.rho_i());
    let w2 = omega * omega;
    let qa = kga * ei;
    let qb = (kga * ri + ra * ei) * w2;
    let qc = ra * w2 * (ri * w2 - kga);
    let disc = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
    let sum = qb + disc;
    if sum <= 0.0 {
        return (0.0, 0.0);
    }
    let alpha2 = (-2.0 * qc / sum).max(0.0);
    let beta2 = sum / (2.0 * qa);
    (alpha2.sqrt(), beta2.sqrt())
}

/// Well-scaled free-free Timoshenko frequency function; its zeros in
/// (0, omega_c] are the flexural natural frequencies.
///
/// Derivation.  From the first governing equation, an e^{s z} solution has
/// rotation amplitude psi = (s^2 + q)/s * w, q = rho A omega^2 / kGA.  Hence
/// (alpha, beta from [`timoshenko_wavenumbers`], lam = (alpha^2 + q)/alpha,
/// mu = (beta^2 - q)/beta)
///
/// w   = C1 ch + C2 sh + C3 c + C4 s,
/// psi = lam (C1 sh + C2 ch) + mu (-C3 s + C4 c),
///
/// with ch = cosh(alpha z), sh = sinh(alpha z), c = cos(beta z), s = sin(beta z).
/// Free-end conditions: bending moment E I psi' = 0 and shear force
/// kGA (w' - psi) = 0 at z = 0 and z = L.  Using alpha - lam = -q/alpha and
/// beta - mu = q/beta, the shear condition reads
/// -(C1 sh + C2 ch)/alpha + (-C3 s + C4 c)/beta = 0 (after dividing by q > 0).
/// With A = alpha^2 + q and B = beta^2 - q the conditions at z = 0 are
/// solved identically by C1 = B t1, C3 = A t1, C2 = alpha t2, C4 = beta t2
/// (A > 0, alpha, beta > 0, so this parametrisation is complete), and the
/// conditions at z = L reduce the 4x4 determinant to the 2x2 determinant
///
/// D = 2 A B (cosh(aL) cos(bL) - 1)
///     + sinh(aL) sin(bL) (A^2 alpha/beta - B^2 beta/alpha).
///
/// In the Euler-Bernoulli limit (q -> 0, alpha = beta, A = B) this becomes
/// 2 alpha^4 (cosh cos - 1), i.e. the classical cos cosh = 1.
///
/// Returned value: D / ((A^2 + B^2) cosh(alpha L)), a strictly positive
/// rescaling, evaluated with tanh, sech and tanh(aL)/alpha (series near the
/// cut-off where alpha -> 0) so it is finite and continuous on
/// (0, omega_c]: it has no poles, so every sign change is a genuine zero.
/// Cross-checked against the unreduced 4x4 determinant
/// [`timoshenko_free_free_det4`] in the self-check tests.
pub fn timoshenko_free_free_char(p: &BeamProps, omega: f64) -> f64 {
    let l = p.length;
    let (alpha, beta) = timoshenko_wavenumbers(p, omega);
    let q = p.rho_a() * omega * omega / p.kga();
    let big_a = alpha * alpha + q;
    let big_b = beta * beta - q;
    let al = alpha * l;
    let bl = beta * l;
    let tanh_al = al.tanh();
    // tanh(alpha L) / alpha, with its Taylor series near alpha = 0.
    let tanh_over_alpha = if al < 1e-4 {
        l * (1.0 - al * al / 3.0)
    } else {
        tanh_al / alpha
    };
    let sech_al = 1.0 / al.cosh();
    let num = 2.0 * big_a * big_b * (bl.cos() - sech_al)
        + bl.sin()
            * (big_a * big_a * alpha * tanh_al / beta - big_b * big_b * beta * tanh_over_alpha);
    num / (big_a * big_a + big_b * big_b)
}

/// Determinant of a 4x4 matrix by Gaussian elimination with partial pivoting.
pub fn det4(mut m: [[f64; 4]; 4]) -> f64 {
    let mut det = 1.0;
    for col in 0..4 {
        let mut piv = col;
        for row in col + 1..4 {
            if m[row][col].abs() > m[piv][col].abs() {
                piv = row;
            }
        }
        if m[piv][col] == 0.0 {
            return 0.0;
        }
        if piv != col {
            m.swap(piv, col);
            det = -det;
        }
        let pivot_row = m[col];
        det *= pivot_row[col];
        for row in m.iter_mut().skip(col + 1) {
            let factor = row[col] / pivot_row[col];
            for (x, &pv) in row.iter_mut().zip(pivot_row.iter()).skip(col) {
                *x -= factor * pv;
            }
        }
    }
    det
}

/// Unreduced, column-scaled 4x4 free-free Timoshenko boundary determinant at
/// `omega` (0 < omega < omega_c), used as an independent cross-check of
/// [`timoshenko_free_free_char`].
///
/// Columns correspond to C1..C4 of
/// w = C1 cosh(az) + C2 sinh(az) + C3 cos(bz) + C4 sin(bz), with psi built from psi = (kGA s^2 + rho A omega^2)/(kGA s) w
/// for each exponential e^{s z}.  Rows: psi'(0), w'(0) - psi(0), psi'(L),
/// w'(L) - psi(L) (moment and shear conditions divided by the positive
/// constants E I and kGA).  Columns 1 and 2 are multiplied by
/// alpha / cosh(alpha L) > 0 to remove the exponential growth and the
/// 1/alpha factor, so the determinant is continuous; positive scalings do
/// not move its zeros or change its sign pattern.
pub fn timoshenko_free_free_det4(p: &BeamProps, omega: f64) -> f64 {
    let l = p.length;
    let (alpha, beta) = timoshenko_wavenumbers(p, omega);
    assert!(
        alpha > 0.0 && beta > 0.0,
        "timoshenko_free_free_det4: omega must be in (0, cutoff)"
    );
    let q = p.rho_a() * omega * omega / p.kga();
    let lam = (alpha * alpha + q) / alpha;
    let mu = (beta * beta - q) / beta;
    // (w', psi, psi') of each basis function at z.
    let basis = |z: f64| -> [[f64; 3]; 4] {
        let (ch, sh) = ((alpha * z).cosh(), (alpha * z).sinh());
        let (c, s) = ((beta * z).cos(), (beta * z).sin());
        [
            [alpha * sh, lam * sh, lam * alpha * ch],
            [alpha * ch, lam * ch, lam * alpha * sh],
            [-beta * s, -mu * s, -mu * beta * c],
            [beta * c, mu * c, -mu * beta * s],
        ]
    };
    let b0 = basis(0.0);
    let bl = basis(l);
    let mut m = [[0.0; 4]; 4];
    for j in 0..4 {
        m[0][j] = b0[j][2];
        m[1][j] = b0[j][0] - b0[j][1];
        m[2][j] = bl[j][2];
        m[3][j] = bl[j][0] - bl[j][1];
    }
    let scale = alpha / (alpha * l).cosh();
    for row in m.iter_mut() {
        row[0] *= scale;
        row[1] *= scale;
    }
    det4(m)
}

/// First `count` non-zero flexural natural frequencies (rad/s) of a
/// free-free Timoshenko beam (shear deformation + rotary inertia), from the
/// exact frequency equation ([TNC]; [HBW] sec. 6.4, free-free case):
/// zeros of [`timoshenko_free_free_char`] (the 4x4 boundary determinant for
/// bending moment E I psi' = 0 and shear force kGA (w' - psi) = 0 at both
/// ends, reduced analytically and rescaled to be continuous, pole-free).
///
/// Method: scan omega upward from 1e-3 times the first Euler-Bernoulli
/// free-free frequency (the rigid-body double root omega = 0 is thereby
/// excluded; the Timoshenko frequencies are always below the EB ones and,
/// for any beam with L/r above ~0.1, far above this start) with steps
/// limited to 1 % in omega and 0.02 in beta L (consecutive roots are ~pi
/// apart in beta L), detect sign changes, refine each by bisection to full
/// f64 precision, and verify every root: |f(root)| must be < 1e-6 of |f| at
/// the bracket ends (a genuine zero crossing, not a pole or jump).
///
/// Only the regime below the cut-off omega_c = sqrt(kGA / (rho I)) is
/// supported; panics if fewer than `count` roots lie below it.
pub fn timoshenko_free_free(p: &BeamProps, count: usize) -> Vec<f64> {
    let mut roots = Vec::with_capacity(count);
    if count == 0 {
        return roots;
    }
    let wc = p.timoshenko_cutoff();
    let f = |w: f64| timoshenko_free_free_char(p, w);
    let beta_l = |w: f64| timoshenko_wavenumbers(p, w).1 * p.length;
    let mut w = 1e-3 * eb_free_free(p, 1)[0];
    assert!(
        w < wc,
        "timoshenko_free_free: beam so stocky that the scan start {w} rad/s exceeds the cutoff {wc} rad/s"
    );
    let mut fw = f(w);
    while roots.len() < count {
        if w >= wc {
            panic!(
                "timoshenko_free_free: requested {count} modes but only {} lie below the \
                 cutoff frequency sqrt(kappa G A / (rho I)) = {wc} rad/s (unsupported regime)",
                roots.len()
            );
        }
        let bl_w = beta_l(w);
        let mut h = 0.01 * w;
        while beta_l(w + h) - bl_w > 0.02 {
            h *= 0.5;
        }
        let w_next = (w + h).min(wc);
        let f_next = f(w_next);
        if fw != 0.0 && (f_next == 0.0 || (fw < 0.0) != (f_next < 0.0)) {
            let root = bisect(f, w, w_next);
            let f_root = f(root).abs();
            assert!(
                f_root <= 1e-6 * fw.abs().max(f_next.abs()),
                "timoshenko_free_free: sign change near {root} rad/s is not a genuine zero \
                 (|f| = {f_root:e}, bracket |f| = {:e}, {:e})",
                fw.abs(),
                f_next.abs()
            );
            roots.push(root);
        }
        w = w_next;
        fw = f_next;
    }
    roots
}

// ---------------------------------------------------------------------------
// Rotor models with massless shafts
// ---------------------------------------------------------------------------

/// Critical speed (rad/s) of a Jeffcott rotor: massless simply supported
/// shaft of length L with a point mass m at mid-span, omega_cr = sqrt(k/m).
///
/// * Euler-Bernoulli: k = 48 E I / L^3 (central point load on a simply
///   supported beam, delta = P L^3 / (48 E I), [Roark] Table 8.1 case 1e).
/// * With `kappa_g_a = Some(kGA)` the shear deflection of a Timoshenko beam
///   is added: each half carries shear force P/2, shear strain
///   P/(2 kGA) over length L/2 gives delta_s = P L / (4 kGA) ([Roark]
///   sec. 8.10), so k = 1 / (L^3/(48 E I) + L/(4 kGA)).
///
/// Jeffcott model: [FPGL] sec. 2.3-2.4.
pub fn jeffcott_critical(
    e: f64,
    inertia: f64,
    length: f64,
    mass: f64,
    kappa_g_a: Option<f64>,
) -> f64 {
    let flex_bending = length.powi(3) / (48.0 * e * inertia);
    let flex_shear = kappa_g_a.map_or(0.0, |kga| length / (4.0 * kga));
    (1.0 / ((flex_bending + flex_shear) * mass)).sqrt()
}

/// Steady unbalance response amplitude (m) of a damped Jeffcott rotor,
/// m r'' + c r' + k r = U Omega^2 e^{i Omega t}, U = unbalance (kg m,
/// i.e. the product m_u e of unbalance mass and radius, or m times the mass
/// eccentricity):
///
/// |r| = U Omega^2 / |k - m Omega^2 + i c Omega|
///     = U Omega^2 / sqrt((k - m Omega^2)^2 + (c Omega)^2).
///
/// At Omega = sqrt(k/m) this is U Omega / c.  Source: [FPGL] eq. (2.39)
/// (Jeffcott rotor with viscous damping), [Genta] sec. 3.4.
pub fn jeffcott_unbalance_amplitude(k: f64, m: f64, c: f64, u: f64, spin: f64) -> f64 {
    let re = k - m * spin * spin;
    let im = c * spin;
    u * spin * spin / re.hypot(im)
}

/// Cylindrical (bounce) mode sqrt(2 k / m) (rad/s) of a rigid rotor of mass m
/// on two identical isotropic bearings of stiffness k; it is not affected by
/// gyroscopic moments.  Source: [FPGL] sec. 3.5.
pub fn rigid_rotor_cylindrical(k: f64, m: f64) -> f64 {
    (2.0 * k / m).sqrt()
}

/// Conical (rocking) whirl frequencies (backward, forward) in rad/s of a
/// rigid rotor: rigid disc (diametral inertia `id`, polar `ip`) at the middle
/// of a rigid massless shaft of length 2a carried by two bearings of
/// stiffness k (tilt stiffness 2 k a^2), spinning at `spin` >= 0:
///
/// Id w^2 -+ spin Ip w - 2 k a^2 = 0,
///
/// minus sign: forward whirl, w_f = (spin Ip + sqrt((spin Ip)^2 + 8 Id k a^2)) / (2 Id);
/// plus sign:  backward whirl, w_b = 2 k a^2 / (Id w_f) (product of roots,
/// avoids cancellation).  Source: [FPGL] sec. 3.5, eq. (3.52); [Genta] sec. 4.
/// Check: k = 1e6, a = 0.3, Id = 0.2, Ip = 0.35 -> 948.68 rad/s at rest,
/// 607.20 / 1482.20 rad/s at spin 500 rad/s.
pub fn rigid_rotor_conical(k: f64, a: f64, id: f64, ip: f64, spin: f64) -> (f64, f64) {
    assert!(id > 0.0, "rigid_rotor_conical: id must be > 0");
    let kt = 2.0 * k * a * a;
    let g = spin * ip;
    let forward = (g + (g * g + 4.0 * id * kt).sqrt()) / (2.0 * id);
    let backward = kt / (id * forward);
    (backward, forward)
}

/// Tip stiffness matrix [[k11, k12], [k12, k22]] in (deflection, slope) of a
/// massless cantilever clamped at z = 0, obtained by inverting the tip
/// flexibility
///
/// [[L^3/(3EI) + L/kGA, L^2/(2EI)], [L^2/(2EI), L/(EI)]]
///
/// (tip force / tip moment influence coefficients, [Roark] Table 8.1 cases
/// 1a and 3a; shear term L/kGA from the Timoshenko shear strain
/// P/kGA over length L, dropped when `kappa_g_a` is `None`).
/// Without shear this gives the classical [[12, -6L], [-6L, 4L^2]] EI/L^3.
pub fn cantilever_tip_stiffness(
    e: f64,
    inertia: f64,
    kappa_g_a: Option<f64>,
    length: f64,
) -> [[f64; 2]; 2] {
    let ei = e * inertia;
    let l = length;
    let f11 = l.powi(3) / (3.0 * ei) + kappa_g_a.map_or(0.0, |kga| l / kga);
    let f12 = l * l / (2.0 * ei);
    let f22 = l / ei;
    let det = f11 * f22 - f12 * f12;
    [[f22 / det, -f12 / det], [-f12 / det, f11 / det]]
}

/// Whirl frequencies (rad/s) of a rigid disc (mass m, diametral inertia
/// `id`, polar inertia `ip`) at the free tip of a massless cantilever shaft
/// clamped at z = 0, spinning at `spin` >= 0 rad/s.  Returns
/// `(backward, forward)`, each sorted ascending, positive real roots only.
///
/// Sign convention: forward whirl = whirl in the direction of spin, for
/// which the gyroscopic moment stiffens the tilt (+Ip spin w); backward
/// whirl = against the spin (-Ip spin w).  With the tip stiffness K of
/// [`cantilever_tip_stiffness`], a whirl at frequency w > 0 exists when
///
/// f(w) = (k11 - m w^2)(k22 - Id w^2 + s Ip spin w) - k12^2 = 0,
/// s = +1 forward, s = -1 backward
///
/// ([FPGL] sec. 3.6 (overhung disc), [Genta] sec. 4.4).
///
/// Root finding (robust, no grid needed): f(0) = det K > 0 and
/// f(w0) = -k12^2 < 0 at w0 = sqrt(k11/m), so there is an odd number of
/// roots in (0, w0).  Expanded,
/// f = m Id w^4 - s m Ip spin w^3 - (k11 Id + m k22) w^2 + s k11 Ip spin w + det K,
/// whose coefficient
/// signs have at most two changes (Descartes' rule), hence exactly one root
/// in (0, w0), and one root in (w0, inf) iff the leading non-zero
/// coefficient is positive (always the case for Id > 0, so with a real
/// disc both branches always have two roots; with Id = 0 the forward
/// branch has only one).  Each root is bisected to full f64 precision; the
/// upper bracket is found by doubling from w0 until f > 0.
#[allow(clippy::too_many_arguments)]
pub fn cantilever_disc_whirl(
    e: f64,
    inertia: f64,
    kappa_g_a: Option<f64>,
    length: f64,
    m: f64,
    id: f64,
    ip: f64,
    spin: f64,
) -> (Vec<f64>, Vec<f64>) {
    assert!(m > 0.0, "cantilever_disc_whirl: m must be > 0");
    assert!(
        id >= 0.0 && ip >= 0.0 && spin >= 0.0,
        "cantilever_disc_whirl: id, ip and spin must be >= 0"
    );
    let [[k11, k12], [_, k22]] = cantilever_tip_stiffness(e, inertia, kappa_g_a, length);
    let w0 = (k11 / m).sqrt();
    let g = ip * spin;
    let branch = |s: f64| -> Vec<f64> {
        let f = |w: f64| (k11 - m * w * w) * (k22 - id * w * w + s * g * w) - k12 * k12;
        let mut roots = vec![bisect(f, 0.0, w0)];
        // Leading non-zero coefficient of the expanded polynomial.
        let leading = if id > 0.0 {
            m * id
        } else if g > 0.0 {
            -s * m * g
        } else {
            -m * k22
        };
        if leading > 0.0 {
            let mut hi = 2.0 * w0;
            let mut doublings = 0;
            while f(hi) <= 0.0 {
                hi *= 2.0;
                doublings += 1;
                assert!(
                    doublings < 2000,
                    "cantilever_disc_whirl: upper root not bracketed"
                );
            }
            roots.push(bisect(f, w0, hi));
        }
        roots
    };
    (branch(-1.0), branch(1.0))
}

/// Synchronous critical speeds (rad/s), i.e. spins at which a whirl
/// frequency of [`cantilever_disc_whirl`] equals the spin (w = spin).
/// Returns `(backward, forward)`, ascending, positive roots only.
///
/// Setting w = spin in the whirl equation gives a quadratic in lambda = w^2:
/// m d lambda^2 - (k11 d + m k22) lambda + det K = 0 with d = Id - Ip
/// (forward) or d = Id + Ip (backward).  For forward whirl with Ip > Id
/// (d < 0) the product of roots is negative and only one critical speed
/// exists; d = 0 also leaves one.  Source: [FPGL] sec. 3.6, [Genta] sec. 4.4.
pub fn cantilever_disc_critical_speeds(
    e: f64,
    inertia: f64,
    kappa_g_a: Option<f64>,
    length: f64,
    m: f64,
    id: f64,
    ip: f64,
) -> (Vec<f64>, Vec<f64>) {
    let [[k11, k12], [_, k22]] = cantilever_tip_stiffness(e, inertia, kappa_g_a, length);
    let det_k = k11 * k22 - k12 * k12;
    let crit = |d: f64| -> Vec<f64> {
        positive_quadratic_roots(m * d, -(k11 * d + m * k22), det_k)
            .into_iter()
            .map(f64::sqrt)
            .collect()
    };
    (crit(id + ip), crit(id - ip))
}

// ---------------------------------------------------------------------------
// Torsion and section properties
// ---------------------------------------------------------------------------

/// Torsional natural frequency (rad/s) of two rigid discs (polar inertias
/// I1, I2) on a massless shaft of torsional stiffness G J / L:
///
/// omega^2 = (G J / L) (1/I1 + 1/I2).
///
/// Source: [TYW] sec. 1.7 (two-rotor torsional system); [FPGL] sec. 2.2.
pub fn torsion_two_disc(g_j_over_l: f64, i1: f64, i2: f64) -> f64 {
    (g_j_over_l * (1.0 / i1 + 1.0 / i2)).sqrt()
}

/// Cowper's shear coefficient of a hollow circular tube with inner/outer
/// diameter ratio m = `inner_over_outer` and Poisson ratio nu:
///
/// kappa = 6 (1+nu) (1+m^2)^2 / ((7+6 nu)(1+m^2)^2 + (20+12 nu) m^2).
///
/// m = 0 gives the solid-circle value 6(1+nu)/(7+6nu); m -> 1 the thin
/// tube value 2(1+nu)/(4+3nu).  Source: [Cowper] Table 1.
pub fn cowper_kappa_hollow(nu: f64, inner_over_outer: f64) -> f64 {
    let m2 = inner_over_outer * inner_over_outer;
    let a = (1.0 + m2) * (1.0 + m2);
    6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2)
}
