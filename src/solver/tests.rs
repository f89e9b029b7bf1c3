//! The integrator against independently computed steps.

use faer::Mat;
use nalgebra::{DMatrix, DVector};

use super::*;

/// xorshift64*: reproducible numbers in [-1, 1), for the kernels' randomised tests.
pub(super) fn rng(state: &mut u64) -> f64 {
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    let x = state.wrapping_mul(0x2545_f491_4f6c_dd1d);
    (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
}

/// The bit patterns of x, to compare results bit for bit.
pub(super) fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

fn settings(alpha: f64) -> Settings {
    Settings {
        hht: Hht { alpha },
        refactor_relative: 0.0,
        max_displacement: 1.0,
    }
}

/// Undamped oscillator m x'' + k x = 0 over one period: average acceleration conserves
/// energy exactly and its period error is (omega h)^2 / 12 (Hughes, "The Finite Element
/// Method", 2000, section 9.3).
#[test]
fn oscillator_energy_and_period() {
    let (m, k) = (
        Mat::from_fn(1, 1, |_, _| 2.0),
        Mat::from_fn(1, 1, |_, _| 800.0),
    );
    let z = Mat::zeros(1, 1);
    let b = Mat::zeros(1, 0);
    let sys = LinearSystem {
        m: &m,
        k: &k,
        c: &z,
        g_lp: &z,
        g_hp: &z,
        b: &b,
    };
    let w = 20.0_f64;
    let h = 2.0 * std::f64::consts::PI / w / 64.0;
    let mut int = Integrator::new(&sys, settings(0.0), h, [0.0, 0.0], &[]).unwrap();
    let mut x = StepState::rest(1, 0);
    x.u[(0, 0)] = 1.0;
    x.a[(0, 0)] = -400.0;
    let step = Step {
        h,
        omega0: [0.0, 0.0],
        end: ElementContext::default(),
        acted: false,
    };
    let mut prev_v = 0.0;
    let mut crossing = None;
    for n in 1..=200 {
        int.step(&sys, &mut x, &step, &mut []).unwrap();
        let (u1, v1) = (x.u[(0, 0)], x.v[(0, 0)]);
        let e = 0.5 * 2.0 * v1 * v1 + 0.5 * 800.0 * u1 * u1;
        assert!((e - 400.0).abs() < 1e-9, "energy {e}");
        // A downward zero crossing of v is a maximum of u: one period after the start.
        if prev_v > 0.0 && v1 <= 0.0 && crossing.is_none() && n > 10 {
            let frac = prev_v / (prev_v - v1);
            crossing = Some((n as f64 - 1.0 + frac) * h);
        }
        prev_v = v1;
    }
    let period = crossing.unwrap();
    let exact = 2.0 * std::f64::consts::PI / w;
    let wh = w * h;
    let predicted = exact * (1.0 + wh * wh / 12.0);
    assert!(
        (period - predicted).abs() < 2e-4 * exact,
        "{period} vs {predicted}"
    );
}

/// A cubic spring between DOFs 0 and 1: `g = -k3 (q0 - q1)^3 [1, -1]`.
struct Cubic {
    dofs: [Option<usize>; 2],
    k3: f64,
}

impl NonlinearElement for Cubic {
    fn dofs(&self) -> &[Option<usize>] {
        &self.dofs
    }
    fn load_columns(&self) -> std::ops::Range<usize> {
        1..3
    }
    fn evaluate(
        &mut self,
        x: &LocalMotion<'_>,
        _: &ElementContext,
        out: &mut ElementResponse<'_>,
    ) -> bool {
        let d = x.q[0] - x.q[1];
        let f = self.k3 * d * d * d;
        out.force.copy_from_slice(&[-f, f]);
        let k = 3.0 * self.k3 * d * d;
        out.stiffness.copy_from_slice(&[k, -k, -k, k]);
        true
    }
}

/// Velocity and acceleration dependent forces on DOFs 1 and 2 (and a constrained third
/// coordinate): `g0 = -mu q0'' (1 + q1^2)`, `g1 = -eta q1' (1 + q0^2)`, `g2 = 0`.
struct Inertial {
    dofs: [Option<usize>; 3],
    mu: f64,
    eta: f64,
}

impl NonlinearElement for Inertial {
    fn dofs(&self) -> &[Option<usize>] {
        &self.dofs
    }
    fn load_columns(&self) -> std::ops::Range<usize> {
        3..6
    }
    fn evaluate(
        &mut self,
        x: &LocalMotion<'_>,
        _: &ElementContext,
        out: &mut ElementResponse<'_>,
    ) -> bool {
        let (q, qd, qdd) = (x.q, x.qd, x.qdd);
        out.force[0] = -self.mu * qdd[0] * (1.0 + q[1] * q[1]);
        out.force[1] = -self.eta * qd[1] * (1.0 + q[0] * q[0]);
        // Column-major 3 x 3: entry (i, j) at 3 j + i.
        out.stiffness[3] = 2.0 * self.mu * qdd[0] * q[1];
        out.stiffness[1] = 2.0 * self.eta * qd[1] * q[0];
        out.damping[4] = self.eta * (1.0 + q[0] * q[0]);
        out.mass[0] = self.mu * (1.0 + q[1] * q[1]);
        true
    }
}

/// Two elements sharing DOF 1, one with a mass-like tangent, in one condensed iteration:
/// the step equals a dense Newton solve of the full HHT step equations.
#[test]
fn two_elements_on_shared_dofs_match_a_dense_solve_of_the_step() {
    let n = 4;
    let m = Mat::from_fn(n, n, |i, j| match i.abs_diff(j) {
        0 => 2.0 + i as f64,
        1 => 0.3,
        _ => 0.0,
    });
    let k = Mat::from_fn(n, n, |i, j| match i.abs_diff(j) {
        0 => 4.0e4,
        1 => -1.5e4,
        _ => 0.0,
    });
    let c = Mat::from_fn(n, n, |i, j| if i == j { 3.0 } else { 0.0 });
    let g = Mat::zeros(n, n);
    // Column 0: an external load on DOF 0; 1, 2: the cubic spring; 3, 4, 5: the other element
    // (its third coordinate is constrained, its column unused).
    let b = Mat::from_fn(n, 6, |i, j| match (i, j) {
        (0, 0) | (0, 1) | (1, 2) | (1, 3) | (2, 4) | (3, 5) => 1.0,
        _ => 0.0,
    });
    let sys = LinearSystem {
        m: &m,
        k: &k,
        c: &c,
        g_lp: &g,
        g_hp: &g,
        b: &b,
    };
    let (alpha, h) = (-0.1, 2e-3);
    let mut cubic = Cubic {
        dofs: [Some(0), Some(1)],
        k3: 5e9,
    };
    let mut inertial = Inertial {
        dofs: [Some(1), Some(2), None],
        mu: 0.8,
        eta: 40.0,
    };
    let mut int =
        Integrator::new(&sys, settings(alpha), h, [0.0, 0.0], &[&cubic, &inertial]).unwrap();
    let mut x = StepState::rest(n, 6);
    let (u0, v0, a0) = (
        [2e-3, -1e-3, 5e-4, 1e-4],
        [0.3, 0.1, -0.2, 0.05],
        [5.0, -3.0, 1.0, 2.0],
    );
    for i in 0..n {
        (x.u[(i, 0)], x.v[(i, 0)], x.a[(i, 0)]) = (u0[i], v0[i], a0[i]);
    }
    let p0 = [10.0, -3.0, 3.0, 0.5, -0.7, 0.0];
    for (j, p) in p0.iter().enumerate() {
        x.p[(j, 0)] = *p;
    }
    let p1_ext = 12.0;
    int.next_loads().fill(0.0);
    int.next_loads()[(0, 0)] = p1_ext;
    let step = Step {
        h,
        omega0: [0.0, 0.0],
        end: ElementContext::default(),
        acted: true,
    };
    let x0 = x.clone();
    int.step(&sys, &mut x, &step, &mut [&mut cubic, &mut inertial])
        .unwrap();

    // The full step equations in u1, solved densely.
    let hht = Hht { alpha };
    let (beta, gamma) = (hht.beta(), hht.gamma());
    let (c0, c1) = (1.0 / (beta * h * h), gamma / (beta * h));
    let dm = |a: &Mat<f64>| DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)]);
    let (mm, kk, cc, bb) = (dm(&m), dm(&k), dm(&c), dm(&b));
    let dv = |v: &[f64]| DVector::from_column_slice(v);
    let (u0, v0, a0) = (dv(&u0), dv(&v0), dv(&a0));
    let ut = &u0 + &v0 * h + &a0 * (h * h * (0.5 - beta));
    let vt = &v0 + &a0 * (h * (1.0 - gamma));
    let forces = |u: &DVector<f64>| -> DVector<f64> {
        let a = (u - &ut) * c0;
        let v = &vt + (u - &ut) * c1;
        let d = u[0] - u[1];
        let f = 5e9 * d * d * d;
        let mut p = DVector::zeros(6);
        p[1] = -f;
        p[2] = f;
        p[3] = -0.8 * a[1] * (1.0 + u[2] * u[2]);
        p[4] = -40.0 * v[2] * (1.0 + u[1] * u[1]);
        p
    };
    let residual = |u: &DVector<f64>| -> DVector<f64> {
        let a = (u - &ut) * c0;
        let v = &vt + (u - &ut) * c1;
        let mut p1 = forces(u);
        p1[0] = p1_ext;
        let p0 = dv(&p0);
        &mm * a + (&cc * v + &kk * u) * (1.0 + alpha)
            - (&cc * &v0 + &kk * &u0) * alpha
            - &bb * (p1 * (1.0 + alpha) - p0 * alpha)
    };
    let mut u = ut.clone();
    for _ in 0..50 {
        let r = residual(&u);
        let jac = DMatrix::from_fn(n, n, |i, j| {
            let e = 1e-7 * u[j].abs().max(1e-6);
            let (mut up, mut um) = (u.clone(), u.clone());
            up[j] += e;
            um[j] -= e;
            (residual(&up)[i] - residual(&um)[i]) / (2.0 * e)
        });
        let du = jac.lu().solve(&(-r)).unwrap();
        u += &du;
        if du.norm() < 1e-15 {
            break;
        }
    }
    assert!(residual(&u).norm() < 1e-6, "reference converged");
    for i in 0..n {
        let got = x.u[(i, 0)];
        assert!(
            (got - u[i]).abs() < 1e-9 * u.norm(),
            "u1[{i}] = {got}, dense solve {}",
            u[i]
        );
    }
    // The converged forces are the amplitudes of the elements' columns.
    let f = forces(&u);
    for j in 1..6 {
        assert!((x.p[(j, 0)] - f[j]).abs() < 1e-6 * f.norm(), "p1[{j}]");
    }
    // The nonlinearity is felt: the step differs from the linear one.
    let mut lin = Integrator::new(&sys, settings(alpha), h, [0.0, 0.0], &[]).unwrap();
    let mut xl = x0.clone();
    lin.next_loads().fill(0.0);
    lin.next_loads()[(0, 0)] = p1_ext;
    lin.step(&sys, &mut xl, &step, &mut []).unwrap();
    assert!((xl.u[(0, 0)] - x.u[(0, 0)]).abs() > 1e-3 * x.u[(0, 0)].abs());
}

#[test]
fn an_element_outside_the_system_is_refused() {
    let (m, k) = (
        Mat::from_fn(2, 2, |i, j| if i == j { 1.0 } else { 0.0 }),
        Mat::from_fn(2, 2, |i, j| if i == j { 1e3 } else { 0.0 }),
    );
    let z = Mat::zeros(2, 2);
    let b = Mat::zeros(2, 3);
    let sys = LinearSystem {
        m: &m,
        k: &k,
        c: &z,
        g_lp: &z,
        g_hp: &z,
        b: &b,
    };
    let spring = Cubic {
        dofs: [Some(0), Some(5)],
        k3: 1.0,
    };
    let e = Integrator::new(&sys, settings(0.0), 1e-3, [0.0, 0.0], &[&spring]).unwrap_err();
    assert_eq!(e, StepError::BadElement { element: 0 });
}
