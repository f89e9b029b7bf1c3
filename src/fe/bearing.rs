//! Linear bearing (spring-damper) acting on the lateral displacements `[ux, uy]`.
//!
//! To ground it acts on one node; between nodes a and b it acts on the relative displacement
//! `u_a - u_b` (the inter-shaft bearing): the force on node a is `-(K (u_a - u_b) + C (v_a - v_b))`
//! and on node b its opposite.

use nalgebra::{SMatrix, SVector};

pub type Mat2 = SMatrix<f64, 2, 2>;
pub type Mat4 = SMatrix<f64, 4, 4>;

/// Bearing coefficients in x and y: `K = [[kxx, kxy], [kyx, kyy]]`, same for C.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BearingCoefficients {
    pub k: Mat2,
    pub c: Mat2,
}

impl BearingCoefficients {
    /// Isotropic bearing: kxx = kyy = k, cxx = cyy = c, no cross-coupling.
    pub fn isotropic(k: f64, c: f64) -> Self {
        Self {
            k: Mat2::identity() * k,
            c: Mat2::identity() * c,
        }
    }

    /// 4x4 matrix on `[ux_a, uy_a, ux_b, uy_b]` for a 2x2 coefficient matrix.
    pub fn between(m: &Mat2) -> Mat4 {
        let mut out = Mat4::zeros();
        out.fixed_view_mut::<2, 2>(0, 0).copy_from(m);
        out.fixed_view_mut::<2, 2>(2, 2).copy_from(m);
        out.fixed_view_mut::<2, 2>(0, 2).copy_from(&(-m));
        out.fixed_view_mut::<2, 2>(2, 0).copy_from(&(-m));
        out
    }

    /// Force on node a (N) for relative displacement and velocity `u_a - u_b`, `v_a - v_b`.
    pub fn force(&self, du: SVector<f64, 2>, dv: SVector<f64, 2>) -> SVector<f64, 2> {
        -(self.k * du + self.c * dv)
    }
}
