//! Assembly of the global mass, stiffness, damping and gyroscopic matrices.
//!
//! Equations of motion in the free DOFs (see [`super::layout`]):
//! `M q'' + (C + Omega_L G_lp + Omega_H G_hp) q' + K q = f(t)`,
//! with `C = C_bearings + alpha M + beta K` (Rayleigh damping of the whole assembly) and each
//! rotor's gyroscopic matrix scaled by its own spin (rad/s, signed; negative is rotation about -z).

use std::fmt;

use faer::Mat;
use nalgebra::SMatrix;

use super::geometry::{Attachment, CasingModel, Geometry, GeometryError, Structure, TorsionBc};
use super::layout::{Dof, Layout, StructureLayout};
use crate::fe::{BeamElement, BearingCoefficients, Material, RigidDisc, Section};

/// Choices made when building a model from a geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelOptions {
    pub casing: CasingModel,
    pub torsion: TorsionBc,
}

impl ModelOptions {
    /// The geometry's own torsion condition and the beam casing.
    pub fn from_geometry(g: &Geometry) -> Self {
        Self {
            casing: CasingModel::Beam,
            torsion: g.torsion,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    Geometry(GeometryError),
    /// The options ask for something the geometry does not provide.
    Option {
        option: String,
        reason: String,
    },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Geometry(e) => e.fmt(f),
            ModelError::Option { option, reason } => write!(f, "model option `{option}`: {reason}"),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<GeometryError> for ModelError {
    fn from(e: GeometryError) -> Self {
        ModelError::Geometry(e)
    }
}

/// A beam element placed in the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedElement {
    pub structure: Structure,
    /// 0-based first node; the element joins `node` and `node + 1`.
    pub node: usize,
    pub element: BeamElement,
}

/// A disc placed in the model.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedDisc {
    pub name: String,
    pub structure: Structure,
    /// 0-based node.
    pub node: usize,
    pub disc: RigidDisc,
    pub unbalance_kg_m: f64,
    pub unbalance_phase_rad: f64,
}

/// A bearing placed in the model; `b = None` is ground.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedBearing {
    pub name: String,
    pub a: (Structure, usize),
    pub b: Option<(Structure, usize)>,
    pub coefficients: BearingCoefficients,
}

/// The rub pair in model numbering.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RubPair {
    /// Index into `Model::discs`.
    pub disc: usize,
    /// 0-based casing node opposite the disc.
    pub casing_node: usize,
}

/// The assembled model. Matrices are dense, in the free DOF numbering.
#[derive(Debug, Clone)]
pub struct Model {
    pub geometry: Geometry,
    pub options: ModelOptions,
    pub layout: Layout,
    pub elements: Vec<PlacedElement>,
    pub discs: Vec<PlacedDisc>,
    pub bearings: Vec<PlacedBearing>,
    pub rub: Option<RubPair>,
    pub m: Mat<f64>,
    pub k: Mat<f64>,
    /// Bearing damping plus Rayleigh damping.
    pub c: Mat<f64>,
    /// Gyroscopic matrix of the LP rotor per unit LP spin.
    pub g_lp: Mat<f64>,
    /// Gyroscopic matrix of the HP rotor per unit HP spin.
    pub g_hp: Mat<f64>,
    /// The same matrices in the full numbering (constrained DOFs included), for reactions.
    pub full: FullMatrices,
}

#[derive(Debug, Clone)]
pub struct FullMatrices {
    pub m: Mat<f64>,
    pub k: Mat<f64>,
    pub c: Mat<f64>,
    pub g_lp: Mat<f64>,
    pub g_hp: Mat<f64>,
}

fn material(g: &Geometry, name: &str) -> Material {
    let m = &g.materials[name];
    let shear = m
        .g_pa
        .unwrap_or_else(|| m.e_pa / (2.0 * (1.0 + m.nu.unwrap_or(0.3))));
    Material {
        e: m.e_pa,
        g: shear,
        rho: m.rho_kg_per_m3,
    }
}

fn add_block<const R: usize>(target: &mut Mat<f64>, dofs: &[usize; R], block: &SMatrix<f64, R, R>) {
    for i in 0..R {
        for j in 0..R {
            target[(dofs[i], dofs[j])] += block[(i, j)];
        }
    }
}

impl Model {
    /// The default dual-rotor-casing model (beam casing, drive-clamped torsion).
    pub fn default_model() -> Self {
        let g = Geometry::default_model();
        let o = ModelOptions::from_geometry(&g);
        Self::build(&g, o).expect("the default model builds")
    }

    /// Validate `geometry` and assemble the model.
    pub fn build(geometry: &Geometry, options: ModelOptions) -> Result<Self, ModelError> {
        geometry.validate()?;
        let point_mass = options.casing == CasingModel::PointMass;
        let pm_spec = if point_mass {
            let spec = geometry
                .casing
                .as_ref()
                .and_then(|c| c.point_mass.as_ref())
                .ok_or_else(|| ModelError::Option {
                    option: "casing.model".into(),
                    reason: "point_mass needs `casing.point_mass` in the geometry".into(),
                })?;
            Some(spec)
        } else {
            None
        };
        if options.torsion == TorsionBc::DriveClamped {
            for s in [Structure::Lp, Structure::Hp] {
                if let Some(b) = geometry.beam(s)
                    && b.drive_node.is_none()
                {
                    return Err(ModelError::Option {
                        option: "torsion".into(),
                        reason: format!("drive-clamped torsion needs `{s}.drive_node`"),
                    });
                }
            }
        }

        // Node numbering.
        let mut structures = Vec::new();
        let mut first = 0;
        for s in Structure::ALL {
            let Some(_) = geometry.beam(s) else { continue };
            let (node_z, dofs) = match (s, point_mass) {
                (Structure::Casing, true) => {
                    let z = geometry.rub.as_ref().map_or_else(
                        || {
                            let z = geometry.node_z(s);
                            0.5 * (z[0] + z[z.len() - 1])
                        },
                        |r| geometry.node_z(s)[r.casing_node - 1],
                    );
                    (vec![z], 2)
                }
                (Structure::Casing, false) => (geometry.node_z(s), 4),
                _ => (geometry.node_z(s), 5),
            };
            let n = node_z.len() * dofs;
            structures.push(StructureLayout {
                structure: s,
                node_z,
                dofs_per_node: dofs,
                first_dof: first,
            });
            first += n;
        }
        let provisional = Layout::new(structures.clone(), &[]);
        let mut constrained = Vec::new();
        if options.torsion == TorsionBc::DriveClamped {
            for s in [Structure::Lp, Structure::Hp] {
                if let Some(d) = geometry.beam(s).and_then(|b| b.drive_node) {
                    constrained.push(provisional.full_dof(s, d - 1, Dof::Rz).unwrap());
                }
            }
        }
        let layout = Layout::new(structures, &constrained);
        let nf = layout.n_full;
        let mut m = Mat::<f64>::zeros(nf, nf);
        let mut k = Mat::<f64>::zeros(nf, nf);
        let mut cb = Mat::<f64>::zeros(nf, nf);
        let mut g_lp = Mat::<f64>::zeros(nf, nf);
        let mut g_hp = Mat::<f64>::zeros(nf, nf);

        // Beam elements.
        let mut elements = Vec::new();
        for s in Structure::ALL {
            let Some(b) = geometry.beam(s) else { continue };
            if s == Structure::Casing && point_mass {
                continue;
            }
            let mat = material(geometry, &b.material);
            let mut node = 0;
            for e in &b.elements {
                let section = Section {
                    od: e.outer_diameter_m,
                    id: e.inner_diameter_m,
                };
                for _ in 0..e.count {
                    let el = BeamElement::new(e.length_m, section, mat);
                    let fd = |n: usize, d: Dof| layout.full_dof(s, n, d).unwrap();
                    let lat = [
                        fd(node, Dof::Ux),
                        fd(node, Dof::Uy),
                        fd(node, Dof::Rx),
                        fd(node, Dof::Ry),
                        fd(node + 1, Dof::Ux),
                        fd(node + 1, Dof::Uy),
                        fd(node + 1, Dof::Rx),
                        fd(node + 1, Dof::Ry),
                    ];
                    add_block(&mut k, &lat, &el.stiffness());
                    add_block(&mut m, &lat, &el.mass());
                    if s.is_rotor() {
                        let g = if s == Structure::Lp {
                            &mut g_lp
                        } else {
                            &mut g_hp
                        };
                        add_block(g, &lat, &el.gyroscopic());
                        let tor = [fd(node, Dof::Rz), fd(node + 1, Dof::Rz)];
                        add_block(&mut k, &tor, &el.torsion_stiffness());
                        add_block(&mut m, &tor, &el.torsion_mass());
                    }
                    elements.push(PlacedElement {
                        structure: s,
                        node,
                        element: el,
                    });
                    node += 1;
                }
            }
        }

        // Discs.
        let mut discs = Vec::new();
        for d in &geometry.discs {
            let disc = RigidDisc {
                mass: d.mass_kg,
                id: d.id_kg_m2,
                ip: d.ip_kg_m2,
            };
            let node = d.node - 1;
            let dofs = [Dof::Ux, Dof::Uy, Dof::Rx, Dof::Ry, Dof::Rz]
                .map(|x| layout.full_dof(d.structure, node, x).unwrap());
            add_block(&mut m, &dofs, &disc.mass_matrix());
            let g = if d.structure == Structure::Lp {
                &mut g_lp
            } else {
                &mut g_hp
            };
            add_block(g, &dofs, &disc.gyroscopic_matrix());
            discs.push(PlacedDisc {
                name: d.name.clone(),
                structure: d.structure,
                node,
                disc,
                unbalance_kg_m: d.unbalance_kg_m,
                unbalance_phase_rad: d.unbalance_phase_rad,
            });
        }

        // Bearings. With the point-mass casing the rotor bearings attach to ground and the
        // casing mounts are replaced by the point mass's own springs.
        let mut bearings = Vec::new();
        for b in &geometry.bearings {
            let a = (b.a.structure.structure().unwrap(), b.a.node.unwrap() - 1);
            let mut other =
                b.b.structure
                    .structure()
                    .map(|s| (s, b.b.node.unwrap() - 1));
            if point_mass {
                let touches_casing =
                    a.0 == Structure::Casing || b.b.structure == Attachment::Casing;
                if a.0 == Structure::Casing && other.is_none() {
                    continue;
                }
                if touches_casing {
                    other = None;
                }
            }
            let (a, other) = if point_mass && a.0 == Structure::Casing {
                (other.expect("casing-to-rotor bearing"), None)
            } else {
                (a, other)
            };
            let coefficients = BearingCoefficients {
                k: SMatrix::<f64, 2, 2>::new(
                    b.kxx_N_per_m,
                    b.kxy_N_per_m,
                    b.kyx_N_per_m,
                    b.kyy_N_per_m,
                ),
                c: SMatrix::<f64, 2, 2>::new(
                    b.cxx_N_s_per_m,
                    b.cxy_N_s_per_m,
                    b.cyx_N_s_per_m,
                    b.cyy_N_s_per_m,
                ),
            };
            let pa = [Dof::Ux, Dof::Uy].map(|x| layout.full_dof(a.0, a.1, x).unwrap());
            match other {
                Some(o) => {
                    let pb = [Dof::Ux, Dof::Uy].map(|x| layout.full_dof(o.0, o.1, x).unwrap());
                    let dofs = [pa[0], pa[1], pb[0], pb[1]];
                    add_block(
                        &mut k,
                        &dofs,
                        &BearingCoefficients::between(&coefficients.k),
                    );
                    add_block(
                        &mut cb,
                        &dofs,
                        &BearingCoefficients::between(&coefficients.c),
                    );
                }
                None => {
                    add_block(&mut k, &pa, &coefficients.k);
                    add_block(&mut cb, &pa, &coefficients.c);
                }
            }
            bearings.push(PlacedBearing {
                name: b.name.clone(),
                a,
                b: other,
                coefficients,
            });
        }
        if let Some(pm) = pm_spec {
            let dofs =
                [Dof::Ux, Dof::Uy].map(|x| layout.full_dof(Structure::Casing, 0, x).unwrap());
            let mm = SMatrix::<f64, 2, 2>::identity() * pm.mass_kg;
            add_block(&mut m, &dofs, &mm);
            let coefficients = BearingCoefficients {
                k: SMatrix::<f64, 2, 2>::new(pm.kxx_N_per_m, 0.0, 0.0, pm.kyy_N_per_m),
                c: SMatrix::<f64, 2, 2>::new(pm.cxx_N_s_per_m, 0.0, 0.0, pm.cyy_N_s_per_m),
            };
            add_block(&mut k, &dofs, &coefficients.k);
            add_block(&mut cb, &dofs, &coefficients.c);
            bearings.push(PlacedBearing {
                name: "casing point-mass mount".into(),
                a: (Structure::Casing, 0),
                b: None,
                coefficients,
            });
        }

        let (alpha, beta) = (
            geometry.damping.rayleigh_alpha_per_s,
            geometry.damping.rayleigh_beta_s,
        );
        let c = Mat::from_fn(nf, nf, |i, j| {
            cb[(i, j)] + alpha * m[(i, j)] + beta * k[(i, j)]
        });
        let full = FullMatrices {
            m,
            k,
            c,
            g_lp,
            g_hp,
        };
        let reduce = |a: &Mat<f64>| {
            let f = &layout.full_of_free;
            Mat::from_fn(f.len(), f.len(), |i, j| a[(f[i], f[j])])
        };
        let rub = geometry.rub.as_ref().map(|r| RubPair {
            disc: r.disc - 1,
            casing_node: if point_mass { 0 } else { r.casing_node - 1 },
        });
        Ok(Model {
            geometry: geometry.clone(),
            options,
            m: reduce(&full.m),
            k: reduce(&full.k),
            c: reduce(&full.c),
            g_lp: reduce(&full.g_lp),
            g_hp: reduce(&full.g_hp),
            full,
            layout,
            elements,
            discs,
            bearings,
            rub,
        })
    }

    /// Number of free DOFs.
    pub fn n(&self) -> usize {
        self.layout.n_free()
    }

    /// The velocity matrix `C + Omega_L G_lp + Omega_H G_hp` for spins in rad/s.
    pub fn damping_gyroscopic(&self, omega_lp: f64, omega_hp: f64) -> Mat<f64> {
        let n = self.n();
        Mat::from_fn(n, n, |i, j| {
            self.c[(i, j)] + omega_lp * self.g_lp[(i, j)] + omega_hp * self.g_hp[(i, j)]
        })
    }
}
