//! Rigid disc lumped at a rotor node.
//!
//! Node DOF order `[ux, uy, rx, ry, rz]` (see [`super::timoshenko`] for the sign convention).
//! Mass m on `ux, uy`, diametral inertia Id on `rx, ry`, polar inertia Ip on `rz`.
//! Gyroscopic matrix per unit spin: `G[rx, ry] = Ip`, `G[ry, rx] = -Ip`.

use nalgebra::SMatrix;

pub type Mat5 = SMatrix<f64, 5, 5>;

/// A rigid disc: mass m (kg), diametral inertia Id and polar inertia Ip (kg m^2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidDisc {
    pub mass: f64,
    pub id: f64,
    pub ip: f64,
}

impl RigidDisc {
    /// 5x5 nodal mass matrix on `[ux, uy, rx, ry, rz]`.
    pub fn mass_matrix(&self) -> Mat5 {
        Mat5::from_diagonal(&nalgebra::SVector::<f64, 5>::from_column_slice(&[
            self.mass, self.mass, self.id, self.id, self.ip,
        ]))
    }

    /// 5x5 nodal gyroscopic matrix per unit spin on `[ux, uy, rx, ry, rz]`.
    pub fn gyroscopic_matrix(&self) -> Mat5 {
        let mut g = Mat5::zeros();
        g[(2, 3)] = self.ip;
        g[(3, 2)] = -self.ip;
        g
    }
}
