//! Physical bounds on a geometry: every disc is a body that can exist in its envelope, the rub
//! disc's rim is the rub radius, and the casing's bore at the rub node encloses the rub disc.
//!
//! For an axisymmetric body about its centre, Ip = integral of r^2 dm and
//! Id = integral of (r^2 / 2 + z^2) dm, so Ip <= 2 Id, with equality only for a disc of no
//! width. All of its mass lies within its outer radius R_o, so Ip <= m R_o^2 (equality for a
//! thin ring), and within its envelope, a cylinder of radius R_o and width w filled with its
//! material at most: m <= rho pi R_o^2 w (equality for a solid uniform disc).
//!
//! The rub law (`contact`) touches the casing at the disc's radius R_d, so R_d is the disc's
//! outer radius: a smaller R_d would leave material of the disc outside the circle that rubs,
//! and that material would touch the casing first. The file gives both (`rub.disc_radius_m` and
//! the rub disc's `outer_radius_m`) and they must agree.
//!
//! The casing's bore at the rub node must enclose the rub disc: its radius may not be smaller
//! than R_d. The rub law's own bore, the circle R_d + c + e that the rim reaches before it
//! touches (c the clearance, e the casing offset's magnitude), is set by the rub parameters,
//! which a user may tune before and during a run (a liner's thickness, a sweep over the
//! clearance); the shipped files make the beam's bore equal to that circle. The bore is
//! the inner radius of the beam casing's elements at that node (the smaller one where two
//! elements of different bores meet). The `point_mass` casing variant has no bore; only the
//! file's beam casing, which every file carries whichever variant a run selects, is checked.
//!
//! Every comparison allows a relative [`BOUND_TOLERANCE`], so that the equality cases (a thin
//! disc with Ip = 2 Id exactly, a mass computed from its envelope, a bore equal to the rub
//! disc's radius) pass despite rounding.

use std::fmt;

use super::geometry::{Geometry, Structure};

/// Relative tolerance of every bound: `a <= b` passes when `a <= b (1 + BOUND_TOLERANCE)`.
pub const BOUND_TOLERANCE: f64 = 1e-9;

/// One of the three bounds every rigid disc satisfies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DiscBound {
    /// Ip <= 2 Id (any axisymmetric body).
    PolarAtMostTwiceDiametral,
    /// Ip <= m R_o^2 (all mass within the outer radius).
    PolarWithinOuterRadius,
    /// m <= rho pi R_o^2 w (the mass fits its envelope of its material).
    MassWithinEnvelope,
}

impl DiscBound {
    /// The bound as a formula, `Ip <= 2 Id`.
    pub fn formula(self) -> &'static str {
        match self {
            DiscBound::PolarAtMostTwiceDiametral => "Ip <= 2 Id",
            DiscBound::PolarWithinOuterRadius => "Ip <= m R_o^2",
            DiscBound::MassWithinEnvelope => "m <= rho pi R_o^2 w",
        }
    }

    fn why(self) -> &'static str {
        match self {
            DiscBound::PolarAtMostTwiceDiametral => {
                "no axisymmetric body has a polar inertia above twice its diametral one"
            }
            DiscBound::PolarWithinOuterRadius => {
                "a body whose mass lies within R_o of the axis has Ip <= m R_o^2"
            }
            DiscBound::MassWithinEnvelope => {
                "the mass does not fit its envelope (outer radius, width) of its material"
            }
        }
    }
}

/// A geometry that describes something that cannot exist. Each variant carries the values it
/// compared; the message names the disc or node, the bound and the values.
#[derive(Debug, Clone, PartialEq)]
pub enum BoundsError {
    /// Disc `disc` (1-based index into `discs`) breaks `bound`: `value` exceeds `limit`.
    Disc {
        disc: usize,
        name: String,
        bound: DiscBound,
        /// The left side of the bound (Ip in kg m^2, or m in kg).
        value: f64,
        /// The right side (2 Id, m R_o^2 in kg m^2, or rho pi R_o^2 w in kg).
        limit: f64,
        /// The quantities the limit is made of, for the message (`R_o = 0.2331 m, ...`).
        terms: String,
    },
    /// `rub.disc_radius_m` is not the rub disc's `outer_radius_m`.
    RubRadius {
        disc: usize,
        name: String,
        rub_radius: f64,
        outer_radius: f64,
    },
    /// The beam casing's bore at `casing_node` is smaller than the rub disc's radius R_d.
    CasingBore {
        casing_node: usize,
        bore_radius: f64,
        disc_radius: f64,
        clearance: f64,
        offset: f64,
    },
}

impl BoundsError {
    /// The rub circle R_d + c + e of a [`BoundsError::CasingBore`].
    pub fn rub_circle(&self) -> Option<f64> {
        match self {
            BoundsError::CasingBore {
                disc_radius,
                clearance,
                offset,
                ..
            } => Some(disc_radius + clearance + offset),
            _ => None,
        }
    }
}

impl fmt::Display for BoundsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BoundsError::Disc {
                disc,
                name,
                bound,
                value,
                limit,
                terms,
            } => {
                let (lhs, rhs, unit) = match bound {
                    DiscBound::PolarAtMostTwiceDiametral => ("Ip", "2 Id", "kg m^2"),
                    DiscBound::PolarWithinOuterRadius => ("Ip", "m R_o^2", "kg m^2"),
                    DiscBound::MassWithinEnvelope => ("m", "rho pi R_o^2 w", "kg"),
                };
                write!(
                    f,
                    "disc {disc} (`{name}`, discs[{}]) cannot exist: it breaks {}: \
                     {lhs} = {value} {unit} > {rhs} = {limit} {unit} ({terms}); {}",
                    disc - 1,
                    bound.formula(),
                    bound.why()
                )
            }
            BoundsError::RubRadius {
                disc,
                name,
                rub_radius,
                outer_radius,
            } => write!(
                f,
                "rub.disc_radius_m = {rub_radius} m differs from the rub disc {disc} (`{name}`)'s \
                 outer_radius_m = {outer_radius} m: the rub radius is the disc's outer radius"
            ),
            BoundsError::CasingBore {
                casing_node,
                bore_radius,
                disc_radius,
                clearance,
                offset,
                ..
            } => write!(
                f,
                "the casing's bore at rub casing node {casing_node} (inner radius {bore_radius} m) \
                 does not enclose the rub disc: it is smaller than the disc's outer radius R_d = \
                 {disc_radius} m (the rub law's bore R_d + c + e = {} m, with c = {clearance} m \
                 and e = {offset} m)",
                disc_radius + clearance + offset
            ),
        }
    }
}

impl std::error::Error for BoundsError {}

/// `value <= limit` within [`BOUND_TOLERANCE`].
fn within(value: f64, limit: f64) -> bool {
    value <= limit * (1.0 + BOUND_TOLERANCE)
}

/// Check the bounds of a geometry whose values and references are already valid (positive
/// masses and radii, materials that exist, nodes in range): see the module documentation.
pub fn check(g: &Geometry) -> Result<(), BoundsError> {
    for (i, d) in g.discs.iter().enumerate() {
        let rho = g.materials[&d.material].rho_kg_per_m3;
        let (m, r, w) = (d.mass_kg, d.outer_radius_m, d.width_m);
        let cases = [
            (
                DiscBound::PolarAtMostTwiceDiametral,
                d.ip_kg_m2,
                2.0 * d.id_kg_m2,
                format!("Id = {} kg m^2", d.id_kg_m2),
            ),
            (
                DiscBound::PolarWithinOuterRadius,
                d.ip_kg_m2,
                m * r * r,
                format!("m = {m} kg, R_o = {r} m"),
            ),
            (
                DiscBound::MassWithinEnvelope,
                m,
                rho * std::f64::consts::PI * r * r * w,
                format!(
                    "rho = {rho} kg/m^3 of `{}`, R_o = {r} m, w = {w} m",
                    d.material
                ),
            ),
        ];
        for (bound, value, limit, terms) in cases {
            if !within(value, limit) {
                return Err(BoundsError::Disc {
                    disc: i + 1,
                    name: d.name.clone(),
                    bound,
                    value,
                    limit,
                    terms,
                });
            }
        }
    }
    let Some(rub) = &g.rub else { return Ok(()) };
    let d = &g.discs[rub.disc - 1];
    let (a, b) = (rub.disc_radius_m, d.outer_radius_m);
    if !(within(a, b) && within(b, a)) {
        return Err(BoundsError::RubRadius {
            disc: rub.disc,
            name: d.name.clone(),
            rub_radius: a,
            outer_radius: b,
        });
    }
    let Some(bore) = bore_radius(g, rub.casing_node) else {
        return Ok(());
    };
    let offset = rub.casing_offset_x_m.hypot(rub.casing_offset_y_m);
    if !within(rub.disc_radius_m, bore) {
        return Err(BoundsError::CasingBore {
            casing_node: rub.casing_node,
            bore_radius: bore,
            disc_radius: rub.disc_radius_m,
            clearance: rub.clearance_m,
            offset,
        });
    }
    Ok(())
}

/// The beam casing's bore radius at 1-based `node`: the smaller inner radius of the (one or
/// two) elements that meet there. `None` without a casing.
pub fn bore_radius(g: &Geometry, node: usize) -> Option<f64> {
    let beam = g.beam(Structure::Casing)?;
    let mut bore = f64::INFINITY;
    let mut first = 1; // 1-based node at the front of the current element
    for e in &beam.elements {
        let last = first + e.count; // node at the rear of this entry's last element
        if (first..=last).contains(&node) {
            bore = bore.min(e.inner_diameter_m / 2.0);
        }
        first = last;
    }
    bore.is_finite().then_some(bore)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::geometry::{DiscSpec, ElementSpec};
    use crate::model::samples;

    fn two_tube_casing() -> Geometry {
        let mut g = samples::friswell_5_9_1(6, 1e6, 1e6);
        let mut casing = g.lp.clone();
        casing.elements = vec![
            ElementSpec {
                count: 2,
                length_m: 0.25,
                outer_diameter_m: 0.5,
                inner_diameter_m: 0.4,
            },
            ElementSpec {
                count: 4,
                length_m: 0.25,
                outer_diameter_m: 0.5,
                inner_diameter_m: 0.3,
            },
        ];
        g.casing = Some(crate::model::geometry::CasingSpec {
            beam: casing,
            point_mass: None,
        });
        g
    }

    #[test]
    fn bore_is_the_smaller_inner_radius_at_the_node() {
        let g = two_tube_casing();
        assert_eq!(bore_radius(&g, 1), Some(0.2));
        assert_eq!(bore_radius(&g, 2), Some(0.2));
        // Node 3 joins the 0.4 m and the 0.3 m bores.
        assert_eq!(bore_radius(&g, 3), Some(0.15));
        assert_eq!(bore_radius(&g, 7), Some(0.15));
        assert_eq!(bore_radius(&g, 8), None);
        assert_eq!(bore_radius(&samples::friswell_5_9_9(), 1), None);
    }

    #[test]
    fn friswell_discs_and_sample_discs_pass() {
        // Friswell et al. (2010), 5.9: Do 0.28 and 0.35 m, 0.07 m wide, Di 0.05 m, of the
        // shaft's steel; the sample disc is the uniform steel disc of its m and Ip.
        check(&samples::friswell_5_9_1(6, 1e6, 1e6)).unwrap();
        check(&samples::friswell_5_9_9()).unwrap();
        let mut g = samples::friswell_5_9_9();
        g.discs.push(samples::disc(3, 20.0, 0.2, 0.35));
        check(&g).unwrap();
    }

    #[test]
    fn the_tolerance_is_relative_and_tiny() {
        let mut g = samples::friswell_5_9_9();
        let d: &mut DiscSpec = &mut g.discs[0];
        d.ip_kg_m2 = 2.0 * d.id_kg_m2;
        check(&g).unwrap();
        g.discs[0].ip_kg_m2 = 2.0 * g.discs[0].id_kg_m2 * (1.0 + 1e-8);
        let e = check(&g).unwrap_err();
        assert!(
            matches!(
                e,
                BoundsError::Disc {
                    bound: DiscBound::PolarAtMostTwiceDiametral,
                    ..
                }
            ),
            "{e}"
        );
    }
}
