//! The Timoshenko beam element for lateral motion: shear deformation, translational and rotary
//! inertia, and the gyroscopic matrix of a spinning shaft.
//!
//! # DOF order and sign convention
//!
//! Element DOFs, node 1 then node 2: `[ux1, uy1, rx1, ry1, ux2, uy2, rx2, ry2]`.
//! z is the shaft axis, `rx` is the section rotation about +x and `ry` about +y (right hand).
//! For a slender (Euler-Bernoulli) beam `rx = -duy/dz` and `ry = +dux/dz`: a rotation about +x
//! moves a point at +z towards -y. So the x-z plane uses `(ux, ry)` as the textbook pair
//! `(w, theta = dw/dz)` and the y-z plane uses `(uy, -rx)`. Tests check that rigid translations and
//! rigid rotations (`uy = -a z, rx = a`; `ux = b z, ry = b`) lie in the null space of K.
//!
//! Equations of motion: `M q'' + Omega G q' + K q = f`, with Omega the spin about +z.
//! G is skew-symmetric with `G[rx, ry] > 0`: a disc of polar inertia Ip contributes
//! `Ip` at `(rx, ry)` and `-Ip` at `(ry, rx)` (from dH/dt with H = Ip Omega times the axis
//! direction `(ry, -rx, 1)`). For the shaft the distributed polar inertia is 2 rho I.
//!
//! Matrices after Nelson, "A finite rotating shaft element using Timoshenko beam theory",
//! J. Mech. Des. 102 (1980) 793-803, and Friswell, Penny, Garvey, Lees, "Dynamics of Rotating
//! Machines", CUP 2010, section 5.4, with phi = 12 E I / (kappa G A L^2).

use nalgebra::{SMatrix, SVector};

use super::section::{Material, Section};

pub type Mat8 = SMatrix<f64, 8, 8>;
pub type Mat4 = SMatrix<f64, 4, 4>;
pub type Mat2 = SMatrix<f64, 2, 2>;

/// Element DOF indices of the x-z plane pair `(ux, ry)` at nodes 1 and 2.
const XZ: [usize; 4] = [0, 3, 4, 7];
/// Element DOF indices of the y-z plane pair `(uy, rx)` at nodes 1 and 2.
const YZ: [usize; 4] = [1, 2, 5, 6];
/// Sign that maps the y-z DOFs onto the textbook `(w, theta)`: theta = -rx.
const YZ_SIGN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

/// One Timoshenko beam element of a shaft or the casing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamElement {
    /// Length L (m).
    pub length: f64,
    pub section: Section,
    pub material: Material,
    /// Shear coefficient kappa; `f64::INFINITY` gives the Euler-Bernoulli element (phi = 0).
    pub kappa: f64,
}

impl BeamElement {
    /// Element with Cowper's shear coefficient for its section.
    pub fn new(length: f64, section: Section, material: Material) -> Self {
        let kappa = section.cowper_kappa(material.nu());
        Self {
            length,
            section,
            material,
            kappa,
        }
    }

    /// Shear parameter phi = 12 E I / (kappa G A L^2).
    pub fn phi(&self) -> f64 {
        let s = &self.section;
        12.0 * self.material.e * s.inertia()
            / (self.kappa * self.material.g * s.area() * self.length.powi(2))
    }

    /// Planar stiffness in textbook DOFs `(w1, theta1, w2, theta2)`.
    pub fn plane_stiffness(&self) -> Mat4 {
        let (l, p) = (self.length, self.phi());
        let c = self.material.e * self.section.inertia() / ((1.0 + p) * l.powi(3));
        let l2 = l * l;
        Mat4::new(
            12.0,
            6.0 * l,
            -12.0,
            6.0 * l, //
            6.0 * l,
            (4.0 + p) * l2,
            -6.0 * l,
            (2.0 - p) * l2, //
            -12.0,
            -6.0 * l,
            12.0,
            -6.0 * l, //
            6.0 * l,
            (2.0 - p) * l2,
            -6.0 * l,
            (4.0 + p) * l2,
        ) * c
    }

    /// Planar translational mass (consistent, with shear terms) in `(w1, theta1, w2, theta2)`.
    pub fn plane_translational_mass(&self) -> Mat4 {
        let (l, p) = (self.length, self.phi());
        let p2 = p * p;
        let m1 = 13.0 / 35.0 + 7.0 * p / 10.0 + p2 / 3.0;
        let m2 = 11.0 / 210.0 + 11.0 * p / 120.0 + p2 / 24.0;
        let m3 = 9.0 / 70.0 + 3.0 * p / 10.0 + p2 / 6.0;
        let m4 = 13.0 / 420.0 + 3.0 * p / 40.0 + p2 / 24.0;
        let m5 = 1.0 / 105.0 + p / 60.0 + p2 / 120.0;
        let m6 = 1.0 / 140.0 + p / 60.0 + p2 / 120.0;
        let c = self.material.rho * self.section.area() * l / (1.0 + p).powi(2);
        let l2 = l * l;
        Mat4::new(
            m1,
            m2 * l,
            m3,
            -m4 * l, //
            m2 * l,
            m5 * l2,
            m4 * l,
            -m6 * l2, //
            m3,
            m4 * l,
            m1,
            -m2 * l, //
            -m4 * l,
            -m6 * l2,
            -m2 * l,
            m5 * l2,
        ) * c
    }

    /// Planar rotary-inertia mass, rho I times the integral of the section-rotation shape
    /// functions' outer product, in `(w1, theta1, w2, theta2)`.
    pub fn plane_rotary_mass(&self) -> Mat4 {
        let (l, p) = (self.length, self.phi());
        let m7 = 6.0 / 5.0;
        let m8 = 1.0 / 10.0 - p / 2.0;
        let m9 = 2.0 / 15.0 + p / 6.0 + p * p / 3.0;
        let m10 = -1.0 / 30.0 - p / 6.0 + p * p / 6.0;
        let c = self.material.rho * self.section.inertia() / (l * (1.0 + p).powi(2));
        let l2 = l * l;
        Mat4::new(
            m7,
            m8 * l,
            -m7,
            m8 * l, //
            m8 * l,
            m9 * l2,
            -m8 * l,
            m10 * l2, //
            -m7,
            -m8 * l,
            m7,
            -m8 * l, //
            m8 * l,
            m10 * l2,
            -m8 * l,
            m9 * l2,
        ) * c
    }

    /// Place a planar matrix into both bending planes of the 8x8 element.
    fn both_planes(p: &Mat4) -> Mat8 {
        let mut out = Mat8::zeros();
        for i in 0..4 {
            for j in 0..4 {
                out[(XZ[i], XZ[j])] += p[(i, j)];
                out[(YZ[i], YZ[j])] += YZ_SIGN[i] * YZ_SIGN[j] * p[(i, j)];
            }
        }
        out
    }

    /// 8x8 stiffness matrix K.
    pub fn stiffness(&self) -> Mat8 {
        Self::both_planes(&self.plane_stiffness())
    }

    /// 8x8 mass matrix M (translational plus rotary inertia).
    pub fn mass(&self) -> Mat8 {
        Self::both_planes(&(self.plane_translational_mass() + self.plane_rotary_mass()))
    }

    /// 8x8 gyroscopic matrix G per unit spin (rad/s): the force is `Omega G q'`.
    ///
    /// The section tilts are alpha = rx = -theta_yz and beta = ry = theta_xz, both interpolated
    /// by the rotation shape functions N_theta. The gyroscopic moments per unit length,
    /// `M_x = 2 rho I Omega beta'` and `M_y = -2 rho I Omega alpha'`, give
    /// `G = 2 rho I int(N_alpha^T N_beta - N_beta^T N_alpha) dz`, and
    /// `rho I int(N_theta^T N_theta) dz` is the planar rotary mass.
    pub fn gyroscopic(&self) -> Mat8 {
        let r = self.plane_rotary_mass();
        let mut g = Mat8::zeros();
        for i in 0..4 {
            for j in 0..4 {
                // d(alpha)/dq[YZ[i]] = -YZ_SIGN[i] N_theta_i; d(beta)/dq[XZ[j]] = N_theta_j.
                let v = -YZ_SIGN[i] * 2.0 * r[(i, j)];
                g[(YZ[i], XZ[j])] += v;
                g[(XZ[j], YZ[i])] -= v;
            }
        }
        g
    }

    /// Torsion stiffness on `[rz1, rz2]`: G J / L [[1, -1], [-1, 1]].
    pub fn torsion_stiffness(&self) -> Mat2 {
        let k = self.material.g * self.section.polar() / self.length;
        Mat2::new(k, -k, -k, k)
    }

    /// Consistent torsion mass on `[rz1, rz2]`: rho J L / 6 [[2, 1], [1, 2]].
    pub fn torsion_mass(&self) -> Mat2 {
        let m = self.material.rho * self.section.polar() * self.length / 6.0;
        Mat2::new(2.0 * m, m, m, 2.0 * m)
    }

    /// Element mass, for checks: rho A L.
    pub fn total_mass(&self) -> f64 {
        self.material.rho * self.section.area() * self.length
    }
}

/// A rigid body motion of the 8 lateral element DOFs with node z coordinates 0 and L:
/// translation `(tx, ty)` plus small rotation `(ax, ay)` about x and y.
pub fn rigid_lateral_motion(length: f64, tx: f64, ty: f64, ax: f64, ay: f64) -> SVector<f64, 8> {
    // A rotation ax about x moves a point at z to uy = -ax z; ay about y to ux = ay z.
    SVector::<f64, 8>::from_column_slice(&[
        tx,
        ty,
        ax,
        ay,
        tx + ay * length,
        ty - ax * length,
        ax,
        ay,
    ])
}
