//! Circular cross-sections (solid or hollow) and the shear coefficient.

use std::f64::consts::PI;

/// Isotropic linear-elastic material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus E (Pa).
    pub e: f64,
    /// Shear modulus G (Pa).
    pub g: f64,
    /// Density rho (kg/m^3).
    pub rho: f64,
}

impl Material {
    /// Poisson's ratio implied by E and G: nu = E / (2 G) - 1.
    pub fn nu(&self) -> f64 {
        self.e / (2.0 * self.g) - 1.0
    }
}

/// A circular tube (inner diameter 0 for a solid section).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Outer diameter (m).
    pub od: f64,
    /// Inner diameter (m), 0 for solid.
    pub id: f64,
}

impl Section {
    pub fn area(&self) -> f64 {
        PI / 4.0 * (self.od.powi(2) - self.id.powi(2))
    }
    /// Second moment of area about a diameter, I = pi (od^4 - id^4) / 64.
    pub fn inertia(&self) -> f64 {
        PI / 64.0 * (self.od.powi(4) - self.id.powi(4))
    }
    /// Polar moment of area J = 2 I (torsion constant of a circular tube).
    pub fn polar(&self) -> f64 {
        2.0 * self.inertia()
    }
    /// Shear coefficient of a hollow circle after Cowper (1966), "The shear coefficient in
    /// Timoshenko's beam theory", J. Appl. Mech. 33, 335-340:
    /// kappa = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu) (1 + m^2)^2 + (20 + 12 nu) m^2), m = id / od.
    /// For a solid section it reduces to 6 (1 + nu) / (7 + 6 nu).
    pub fn cowper_kappa(&self, nu: f64) -> f64 {
        let m = self.id / self.od;
        let a = (1.0 + m * m).powi(2);
        6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m * m)
    }
}
