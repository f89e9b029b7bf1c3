//! From parameters to a simulation: the geometry file that `model.geometry` names, the
//! explicitly set parameters that override it, and the simulation's configuration. No FFI:
//! where the FMU's `resources/` folder is comes in as [`Resources`].

use std::fmt;
use std::path::{Path, PathBuf};

use super::params::Params;
use super::spec_of;
use super::table::{Axis, BEARINGS, CASING_NODES, DISCS, Fixed, HP_NODES, LP_NODES, Tunable, Var};
use super::value::Value;
use super::{default_geometry, engine_scale_geometry};
use crate::model::Structure;
use crate::model::geometry::{self, CasingModel, Geometry, TorsionBc};
use crate::sim::{SimConfig, SimError, Simulation};

/// Where the FMU's unpacked `resources/` folder is, as the importer said.
#[derive(Debug, Clone, PartialEq)]
pub enum Resources {
    /// No resource location (NULL or empty).
    None,
    Dir(PathBuf),
    /// A location that names no usable folder, and why.
    Unusable(String),
}

/// A bundled geometry stands in for a shipped geometry's missing file.
#[derive(Debug, Clone, PartialEq)]
pub struct Fallback {
    pub why: String,
    /// Which bundled geometry: `default` or `engine-scale`.
    pub bundled: &'static str,
}

impl fmt::Display for Fallback {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}; using the bundled {} geometry",
            self.why, self.bundled
        )
    }
}

/// Why the geometry named by `model.geometry` cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub enum GeometryFileError {
    /// The file cannot be read or is not a valid geometry.
    Load {
        name: String,
        path: PathBuf,
        error: geometry::GeometryError,
    },
    /// A relative name without a resource location.
    NoResources { name: String },
    /// A relative name with a resource location that is no usable folder.
    Resources { name: String, why: String },
    /// A structure with another node count than the interface's.
    Nodes {
        name: String,
        structure: Structure,
        nodes: usize,
        needs: usize,
    },
    /// Another number of discs or bearings than the interface's, or no rub pair.
    Parts { name: String },
    /// The geometry with the explicit parameters applied is not valid.
    Invalid(geometry::GeometryError),
}

impl fmt::Display for GeometryFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let resources = "names a file in the FMU's resources/, but";
        let instead = "give the file's absolute path instead";
        match self {
            GeometryFileError::Load { name, path, error } => {
                write!(
                    f,
                    "`model.geometry` = \"{name}\" ({}): {error}",
                    path.display()
                )
            }
            GeometryFileError::NoResources { name } => write!(
                f,
                "`model.geometry` = \"{name}\" {resources} the importer gave no resource \
                 location (fmuResourceLocation is NULL): {instead}"
            ),
            GeometryFileError::Resources { name, why } => {
                write!(
                    f,
                    "`model.geometry` = \"{name}\" {resources} {why}: {instead}"
                )
            }
            GeometryFileError::Nodes {
                name,
                structure,
                nodes,
                needs,
            } => write!(
                f,
                "model.geometry `{name}`: {structure} has {nodes} nodes, the FMU's interface \
                 needs {needs}"
            ),
            GeometryFileError::Parts { name } => write!(
                f,
                "model.geometry `{name}`: the FMU needs {DISCS} discs, {BEARINGS} bearings and \
                 a rub pair"
            ),
            GeometryFileError::Invalid(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for GeometryFileError {}

/// Why no simulation could be built.
#[derive(Debug, Clone, PartialEq)]
pub enum BuildError {
    Geometry(GeometryFileError),
    Sim(SimError),
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildError::Geometry(e) => e.fmt(f),
            BuildError::Sim(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for BuildError {}

impl From<GeometryFileError> for BuildError {
    fn from(e: GeometryFileError) -> Self {
        BuildError::Geometry(e)
    }
}

impl From<SimError> for BuildError {
    fn from(e: SimError) -> Self {
        BuildError::Sim(e)
    }
}

/// Check that a geometry has the interface's sizes.
fn check_sizes(name: &str, g: &Geometry) -> Result<(), GeometryFileError> {
    for (structure, needs) in [
        (Structure::Lp, LP_NODES),
        (Structure::Hp, HP_NODES),
        (Structure::Casing, CASING_NODES),
    ] {
        let nodes = g.node_count(structure);
        if nodes != needs {
            return Err(GeometryFileError::Nodes {
                name: name.into(),
                structure,
                nodes,
                needs,
            });
        }
    }
    if g.discs.len() != DISCS || g.bearings.len() != BEARINGS || g.rub.is_none() {
        return Err(GeometryFileError::Parts { name: name.into() });
    }
    Ok(())
}

impl Params {
    /// The geometry file that `model.geometry` names: an absolute path, or a name in the
    /// FMU's resources. The shipped names (the default and the engine-scale geometry) need no
    /// file: the same geometries are bundled in the binary, and stand in (reported to
    /// `fallback`) when the resources lack them.
    fn geometry_file(
        &self,
        resources: &Resources,
        fallback: &mut dyn FnMut(Fallback),
    ) -> Result<Geometry, GeometryFileError> {
        let var = Var::Fixed(Fixed::Geometry);
        let name = self.string(var).to_string();
        let default =
            spec_of(var).is_some_and(|s| matches!(&s.start, Some(Value::Str(d)) if *d == name));
        let shipped: Option<(&'static str, &'static Geometry)> = if default {
            Some(("default", default_geometry()))
        } else if name == geometry::ENGINE_SCALE_GEOMETRY_FILE {
            Some(("engine-scale", engine_scale_geometry()))
        } else {
            None
        };
        let mut bundled = |(which, g): (&'static str, &'static Geometry), why: String| {
            fallback(Fallback {
                why,
                bundled: which,
            });
            g.clone()
        };
        let load = |file: &Path| {
            Geometry::from_file(file).map_err(|error| GeometryFileError::Load {
                name: name.clone(),
                path: file.to_path_buf(),
                error,
            })
        };
        let path = PathBuf::from(&name);
        if path.is_absolute() {
            return load(&path);
        }
        match (resources, shipped) {
            (Resources::Dir(dir), shipped) => {
                let file = dir.join(&path);
                match shipped {
                    Some(s) if !file.is_file() => {
                        Ok(bundled(s, format!("{} does not exist", file.display())))
                    }
                    _ => load(&file),
                }
            }
            (Resources::None, Some((_, g))) => Ok(g.clone()),
            (Resources::None, None) => Err(GeometryFileError::NoResources { name }),
            (Resources::Unusable(why), Some(s)) => Ok(bundled(s, why.clone())),
            (Resources::Unusable(why), None) => Err(GeometryFileError::Resources {
                name,
                why: why.clone(),
            }),
        }
    }

    /// The geometry named by `model.geometry`, checked against the interface's sizes, with
    /// the explicitly set parameters applied.
    pub fn geometry(
        &self,
        resources: &Resources,
        fallback: &mut dyn FnMut(Fallback),
    ) -> Result<Geometry, GeometryFileError> {
        let mut g = self.geometry_file(resources, fallback)?;
        check_sizes(self.string(Var::Fixed(Fixed::Geometry)), &g)?;
        let set = |var: Fixed| {
            let var = Var::Fixed(var);
            self.is_explicit(var).then(|| self.real(var))
        };
        for (j, b) in g.bearings.iter_mut().enumerate() {
            for (var, slot) in [
                (Fixed::BearingStiffness(j, Axis::X), &mut b.kxx_N_per_m),
                (Fixed::BearingStiffness(j, Axis::Y), &mut b.kyy_N_per_m),
                (Fixed::BearingDamping(j, Axis::X), &mut b.cxx_N_s_per_m),
                (Fixed::BearingDamping(j, Axis::Y), &mut b.cyy_N_s_per_m),
            ] {
                if let Some(v) = set(var) {
                    *slot = v;
                }
            }
        }
        for (k, d) in g.discs.iter_mut().enumerate() {
            if let Some(v) = set(Fixed::UnbalancePhase(k)) {
                d.unbalance_phase_rad = v;
            }
        }
        for (var, slot) in [
            (Fixed::RayleighAlpha, &mut g.damping.rayleigh_alpha_per_s),
            (Fixed::RayleighBeta, &mut g.damping.rayleigh_beta_s),
        ] {
            if let Some(v) = set(var) {
                *slot = v;
            }
        }
        if let Some(rub) = g.rub.as_mut() {
            for (var, slot) in [
                (Tunable::RubStiffness, &mut rub.stiffness_N_per_m),
                (Tunable::RubFriction, &mut rub.friction_coefficient),
                (Tunable::RubClearance, &mut rub.clearance_m),
                (Tunable::RubOffset(Axis::X), &mut rub.casing_offset_x_m),
                (Tunable::RubOffset(Axis::Y), &mut rub.casing_offset_y_m),
                (
                    Tunable::RubRegularisation,
                    &mut rub.friction_regularisation_m_per_s,
                ),
            ] {
                let var = Var::Tunable(var);
                if self.is_explicit(var) {
                    *slot = self.real(var);
                }
            }
        }
        g.validate().map_err(GeometryFileError::Invalid)?;
        Ok(g)
    }

    /// The simulation's configuration for geometry `g`.
    pub fn sim_config(&self, g: Geometry) -> SimConfig {
        let mut cfg = SimConfig::new(g);
        cfg.casing = if self.integer(Var::Fixed(Fixed::CasingModel)) == 2 {
            CasingModel::PointMass
        } else {
            CasingModel::Beam
        };
        let torsion = Var::Fixed(Fixed::TorsionBoundary);
        if self.is_explicit(torsion) {
            cfg.torsion = if self.integer(torsion) == 2 {
                TorsionBc::FreeFree
            } else {
                TorsionBc::DriveClamped
            };
        }
        cfg.step = self.real(Var::Fixed(Fixed::SolverStep));
        cfg.hht_alpha = self.real(Var::Fixed(Fixed::SolverHhtAlpha));
        cfg.start_steady = self.boolean(Var::Fixed(Fixed::SolverStartSteady));
        // The setter keeps it in [0, MAX_MODES].
        cfg.modes = usize::try_from(self.integer(Var::Fixed(Fixed::SolverModes))).unwrap_or(0);
        cfg.unbalance_coupling = self.boolean(Var::Fixed(Fixed::UnbalanceCoupling));
        cfg.rub_enabled = self.boolean(Var::Tunable(Tunable::RubEnabled));
        cfg
    }

    /// The simulation these values describe, started at `t0` with the inputs and their rates.
    pub fn build(
        &self,
        resources: &Resources,
        t0: f64,
        fallback: &mut dyn FnMut(Fallback),
    ) -> Result<Simulation, BuildError> {
        let cfg = self.sim_config(self.geometry(resources, fallback)?);
        Ok(Simulation::new(cfg, t0, self.inputs())?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vars::by_name;
    use crate::vars::params::Phase;

    fn set(p: &mut Params, name: &str, v: Value) {
        p.set(by_name(name).unwrap(), v, Phase::Configuring)
            .unwrap();
    }

    #[test]
    fn explicit_parameters_override_the_geometry() {
        let mut p = Params::new();
        let none = &mut |f: Fallback| panic!("no fallback expected: {f}");
        assert_eq!(
            p.geometry(&Resources::None, none).unwrap(),
            *default_geometry()
        );
        set(&mut p, "bearing[2].kyy", Value::Real(2e7));
        set(&mut p, "damping.alpha", Value::Real(3.0));
        set(&mut p, "rub.clearance", Value::Real(5e-5));
        let g = p.geometry(&Resources::None, none).unwrap();
        assert_eq!(g.bearings[1].kyy_N_per_m, 2e7);
        assert_eq!(
            g.bearings[1].kxx_N_per_m,
            default_geometry().bearings[1].kxx_N_per_m
        );
        assert_eq!(g.damping.rayleigh_alpha_per_s, 3.0);
        assert_eq!(g.rub.as_ref().unwrap().clearance_m, 5e-5);
        set(&mut p, "casing.model", Value::Integer(2));
        set(&mut p, "solver.step", Value::Real(5e-5));
        let cfg = p.sim_config(g);
        assert_eq!(cfg.casing, CasingModel::PointMass);
        assert_eq!(cfg.step, 5e-5);
        assert_eq!(cfg.torsion, default_geometry().torsion);
    }

    #[test]
    fn where_the_geometry_file_comes_from() {
        let mut p = Params::new();
        let mut warned = Vec::new();
        let r = Resources::Unusable("no folder".into());
        assert!(p.geometry(&r, &mut |f| warned.push(f.to_string())).is_ok());
        assert_eq!(warned, ["no folder; using the bundled default geometry"]);
        set(
            &mut p,
            "model.geometry",
            Value::Str("engine-scale-geometry.json".into()),
        );
        let g = p.geometry(&Resources::None, &mut |_| {}).unwrap();
        assert_eq!(g, *engine_scale_geometry());
        assert_ne!(g, *default_geometry());
        warned.clear();
        assert!(p.geometry(&r, &mut |f| warned.push(f.to_string())).is_ok());
        assert_eq!(
            warned,
            ["no folder; using the bundled engine-scale geometry"]
        );
        set(&mut p, "model.geometry", Value::Str("mine.json".into()));
        let e = p.geometry(&Resources::None, &mut |_| {}).unwrap_err();
        assert!(matches!(e, GeometryFileError::NoResources { .. }), "{e}");
        assert!(e.to_string().contains("fmuResourceLocation is NULL"), "{e}");
        set(
            &mut p,
            "model.geometry",
            Value::Str("/no/such/file.json".into()),
        );
        let e = p.geometry(&Resources::None, &mut |_| {}).unwrap_err();
        assert!(matches!(e, GeometryFileError::Load { .. }), "{e}");
    }
}
