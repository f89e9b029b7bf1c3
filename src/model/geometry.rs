//! The geometry file: the data that defines a dual-rotor-casing model, and its validation.
//!
//! The file is JSON with SI units named in the keys. Node numbers in the file are 1-based along
//! each structure, counted from its front (smallest z). Elements may be given with a `count` to
//! repeat them. `hp` and `casing` are optional so that the same code builds single-rotor
//! validation cases; the dual-rotor-casing product needs all three.

// Field names are the JSON keys, which carry their SI unit (N, Pa) in its usual case.
#![allow(non_snake_case)]

use std::collections::BTreeMap;
use std::fmt;
use std::io::Read;
use std::path::Path;

use serde::{Deserialize, Serialize};

pub use super::bounds::BoundsError;

/// The three structures of the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Structure {
    Lp,
    Hp,
    Casing,
}

impl Structure {
    pub const ALL: [Structure; 3] = [Structure::Lp, Structure::Hp, Structure::Casing];

    pub fn name(self) -> &'static str {
        match self {
            Structure::Lp => "lp",
            Structure::Hp => "hp",
            Structure::Casing => "casing",
        }
    }

    pub fn is_rotor(self) -> bool {
        !matches!(self, Structure::Casing)
    }
}

impl fmt::Display for Structure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Where a bearing end attaches: a node of a structure, or the ground.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Attachment {
    Lp,
    Hp,
    Casing,
    Ground,
}

impl Attachment {
    pub fn structure(self) -> Option<Structure> {
        match self {
            Attachment::Lp => Some(Structure::Lp),
            Attachment::Hp => Some(Structure::Hp),
            Attachment::Casing => Some(Structure::Casing),
            Attachment::Ground => None,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    #[serde(rename = "E_Pa")]
    pub e_pa: f64,
    /// Poisson's ratio; G = E / (2 (1 + nu)) unless `G_Pa` is given.
    pub nu: Option<f64>,
    #[serde(rename = "G_Pa")]
    pub g_pa: Option<f64>,
    pub rho_kg_per_m3: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementSpec {
    /// How many identical consecutive elements this entry stands for (default 1).
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub count: usize,
    pub length_m: f64,
    pub outer_diameter_m: f64,
    #[serde(default)]
    pub inner_diameter_m: f64,
}

fn one() -> usize {
    1
}
fn is_one(n: &usize) -> bool {
    *n == 1
}

/// A shaft or the casing beam: elements from front to rear, starting at `z_start_m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamSpec {
    pub material: String,
    pub z_start_m: f64,
    /// Rotor only: the node whose torsion is held by the drive (the turbine disc) when torsion is
    /// drive-clamped. 1-based.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drive_node: Option<usize>,
    pub elements: Vec<ElementSpec>,
}

/// The `point_mass` casing variant: one lumped mass at the rub plane on springs to ground.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMassSpec {
    pub mass_kg: f64,
    pub kxx_N_per_m: f64,
    pub kyy_N_per_m: f64,
    pub cxx_N_s_per_m: f64,
    pub cyy_N_s_per_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CasingSpec {
    #[serde(flatten)]
    pub beam: BeamSpec,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub point_mass: Option<PointMassSpec>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiscSpec {
    pub name: String,
    pub structure: Structure,
    /// 1-based node of `structure`.
    pub node: usize,
    pub mass_kg: f64,
    #[serde(rename = "Id_kg_m2")]
    pub id_kg_m2: f64,
    #[serde(rename = "Ip_kg_m2")]
    pub ip_kg_m2: f64,
    /// The disc's envelope: all of its mass lies within `outer_radius_m` of the axis and within
    /// `width_m` along it, and is of `material` (a name in the file's `materials`, which gives
    /// its density). The rub disc's outer radius is the rub radius.
    pub outer_radius_m: f64,
    pub width_m: f64,
    pub material: String,
    /// Default unbalance U = m e (kg m) and its phase (rad) relative to the spool angle.
    #[serde(default)]
    pub unbalance_kg_m: f64,
    #[serde(default)]
    pub unbalance_phase_rad: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EndSpec {
    pub structure: Attachment,
    /// 1-based node; absent for ground.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub node: Option<usize>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingSpec {
    pub name: String,
    pub a: EndSpec,
    pub b: EndSpec,
    pub kxx_N_per_m: f64,
    pub kyy_N_per_m: f64,
    #[serde(default)]
    pub kxy_N_per_m: f64,
    #[serde(default)]
    pub kyx_N_per_m: f64,
    #[serde(default)]
    pub cxx_N_s_per_m: f64,
    #[serde(default)]
    pub cyy_N_s_per_m: f64,
    #[serde(default)]
    pub cxy_N_s_per_m: f64,
    #[serde(default)]
    pub cyx_N_s_per_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingSpec {
    /// Rayleigh damping C += alpha M + beta K of the whole assembled system.
    pub rayleigh_alpha_per_s: f64,
    pub rayleigh_beta_s: f64,
}

/// Torsional boundary condition of the rotors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TorsionBc {
    /// Torsion held at each rotor's `drive_node` (the turbine disc), where the speed is imposed.
    #[default]
    DriveClamped,
    /// Free-free torsion; the rigid-body torsion modes are removed (inertia relief).
    FreeFree,
}

/// Casing variant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum CasingModel {
    #[default]
    Beam,
    PointMass,
}

/// The rub pair (paper, section 1.2) and the Table 2 defaults of its law.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RubSpec {
    /// 1-based index into `discs` of the rubbing disc.
    pub disc: usize,
    /// 1-based casing node opposite the disc.
    pub casing_node: usize,
    pub disc_radius_m: f64,
    pub clearance_m: f64,
    pub stiffness_N_per_m: f64,
    pub friction_coefficient: f64,
    pub casing_offset_x_m: f64,
    pub casing_offset_y_m: f64,
    /// Velocity scale of the friction sign regularisation v / sqrt(v^2 + v_eps^2).
    pub friction_regularisation_m_per_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    pub title: String,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    pub materials: BTreeMap<String, MaterialSpec>,
    pub lp: BeamSpec,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hp: Option<BeamSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub casing: Option<CasingSpec>,
    #[serde(default)]
    pub discs: Vec<DiscSpec>,
    #[serde(default)]
    pub bearings: Vec<BearingSpec>,
    pub damping: DampingSpec,
    #[serde(default)]
    pub torsion: TorsionBc,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rub: Option<RubSpec>,
}

/// A geometry that fails to load or validate: which field, what value, and why.
#[derive(Debug, Clone, PartialEq)]
pub enum GeometryError {
    Io {
        path: String,
        reason: String,
    },
    Parse {
        reason: String,
    },
    Invalid {
        field: String,
        value: String,
        reason: String,
    },
    /// Valid values that describe a body that cannot exist (`super::bounds`); boxed, as it
    /// carries the disc's name and the values compared.
    Bounds(Box<BoundsError>),
}

impl fmt::Display for GeometryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GeometryError::Io { path, reason } => {
                write!(f, "cannot read geometry file {path}: {reason}")
            }
            GeometryError::Parse { reason } => write!(f, "geometry file is not valid: {reason}"),
            GeometryError::Invalid {
                field,
                value,
                reason,
            } => {
                write!(f, "geometry field `{field}` = {value}: {reason}")
            }
            GeometryError::Bounds(b) => write!(f, "geometry: {b}"),
        }
    }
}

impl std::error::Error for GeometryError {}

fn invalid(
    field: impl Into<String>,
    value: impl fmt::Display,
    reason: impl Into<String>,
) -> GeometryError {
    GeometryError::Invalid {
        field: field.into(),
        value: value.to_string(),
        reason: reason.into(),
    }
}

fn positive(field: &str, v: f64) -> Result<(), GeometryError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(field, v, "must be a finite number > 0"))
    }
}

fn non_negative(field: &str, v: f64) -> Result<(), GeometryError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(invalid(field, v, "must be a finite number >= 0"))
    }
}

fn finite(field: &str, v: f64) -> Result<(), GeometryError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(invalid(field, v, "must be finite"))
    }
}

/// Most beam elements a geometry may have, all structures together. The assembled matrices are
/// dense, n x n for n DOFs (five per rotor node, four per casing node): 1000 elements are about
/// 5000 DOFs and 200 MB per matrix, far beyond the models this crate is for (the default has
/// 34). A larger count is a typing error or a hostile file that would exhaust memory in the
/// build, so it is rejected.
pub const MAX_ELEMENTS: usize = 1000;

/// Largest geometry file read (bytes); the default is about 6 kB.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// The default geometry shipped with the crate (`data/default-geometry.json`): the paper-fit
/// design, which reproduces the paper's speed-dependent rub study.
pub const DEFAULT_GEOMETRY_JSON: &str = include_str!("../../data/default-geometry.json");

/// The default geometry's file name in the FMU's resources (`model.geometry`'s start value).
pub const DEFAULT_GEOMETRY_FILE: &str = "default-geometry.json";

/// The engine-scale geometry shipped beside the default (`data/engine-scale-geometry.json`):
/// plausible engine-scale sections and masses, Table 1 matched, rub only near 3000 rev/min.
pub const ENGINE_SCALE_GEOMETRY_JSON: &str = include_str!("../../data/engine-scale-geometry.json");

/// The engine-scale geometry's file name in the FMU's resources.
pub const ENGINE_SCALE_GEOMETRY_FILE: &str = "engine-scale-geometry.json";

impl Geometry {
    /// Parse and validate geometry JSON text.
    pub fn from_json(text: &str) -> Result<Self, GeometryError> {
        let g: Geometry = serde_json::from_str(text).map_err(|e| GeometryError::Parse {
            reason: e.to_string(),
        })?;
        g.validate()?;
        Ok(g)
    }

    /// Read, parse and validate a geometry file. Only a regular file of at most
    /// [`MAX_FILE_BYTES`] is read: a device (`/dev/zero`) or a pipe would never end.
    pub fn from_file(path: &Path) -> Result<Self, GeometryError> {
        let io = |reason: String| GeometryError::Io {
            path: path.display().to_string(),
            reason,
        };
        // Look before opening: opening a named pipe blocks until someone writes to it.
        let meta = std::fs::metadata(path).map_err(|e| io(e.to_string()))?;
        if !meta.is_file() {
            return Err(io("not a regular file".into()));
        }
        let file = std::fs::File::open(path).map_err(|e| io(e.to_string()))?;
        let mut text = String::new();
        file.take(MAX_FILE_BYTES + 1)
            .read_to_string(&mut text)
            .map_err(|e| io(e.to_string()))?;
        if text.len() as u64 > MAX_FILE_BYTES {
            return Err(io(format!("larger than {MAX_FILE_BYTES} bytes")));
        }
        Self::from_json(&text)
    }

    /// The default dual-rotor-casing geometry.
    pub fn default_model() -> Self {
        Self::from_json(DEFAULT_GEOMETRY_JSON).expect("the bundled default geometry is valid")
    }

    /// The engine-scale dual-rotor-casing geometry (`data/engine-scale-geometry.json`).
    pub fn engine_scale() -> Self {
        Self::from_json(ENGINE_SCALE_GEOMETRY_JSON)
            .expect("the bundled engine-scale geometry is valid")
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("geometry serialises")
    }

    pub fn beam(&self, s: Structure) -> Option<&BeamSpec> {
        match s {
            Structure::Lp => Some(&self.lp),
            Structure::Hp => self.hp.as_ref(),
            Structure::Casing => self.casing.as_ref().map(|c| &c.beam),
        }
    }

    fn beam_mut(&mut self, s: Structure) -> Option<&mut BeamSpec> {
        match s {
            Structure::Lp => Some(&mut self.lp),
            Structure::Hp => self.hp.as_mut(),
            Structure::Casing => self.casing.as_mut().map(|c| &mut c.beam),
        }
    }

    /// Number of nodes of a beam structure (0 if absent).
    pub fn node_count(&self, s: Structure) -> usize {
        self.beam(s)
            .map_or(0, |b| b.elements.iter().map(|e| e.count).sum::<usize>() + 1)
    }

    /// Axial coordinates of a beam structure's nodes, front to rear.
    pub fn node_z(&self, s: Structure) -> Vec<f64> {
        let Some(b) = self.beam(s) else {
            return Vec::new();
        };
        let mut z = vec![b.z_start_m];
        for e in &b.elements {
            for _ in 0..e.count {
                z.push(z.last().unwrap() + e.length_m);
            }
        }
        z
    }

    /// Check every value and cross-reference; the error names the field and the value. Then
    /// the physical bounds of `super::bounds`: discs that can exist in their envelopes, the rub
    /// radius at the rub disc's rim, a casing bore that encloses the rub disc.
    pub fn validate(&self) -> Result<(), GeometryError> {
        for (name, m) in &self.materials {
            let f = |k: &str| format!("materials.{name}.{k}");
            positive(&f("E_Pa"), m.e_pa)?;
            positive(&f("rho_kg_per_m3"), m.rho_kg_per_m3)?;
            match (m.nu, m.g_pa) {
                (_, Some(g)) => positive(&f("G_Pa"), g)?,
                (Some(nu), None) => {
                    if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
                        return Err(invalid(f("nu"), nu, "must lie in (-1, 0.5)"));
                    }
                }
                (None, None) => return Err(invalid(f("G_Pa"), "missing", "give nu or G_Pa")),
            }
        }
        let mut elements: usize = 0;
        for s in Structure::ALL {
            let Some(b) = self.beam(s) else { continue };
            let p = s.name();
            if !self.materials.contains_key(&b.material) {
                return Err(invalid(
                    format!("{p}.material"),
                    &b.material,
                    "no such entry in `materials`",
                ));
            }
            finite(&format!("{p}.z_start_m"), b.z_start_m)?;
            if b.elements.is_empty() {
                return Err(invalid(
                    format!("{p}.elements"),
                    "[]",
                    "needs at least one element",
                ));
            }
            for (i, e) in b.elements.iter().enumerate() {
                let f = |k: &str| format!("{p}.elements[{i}].{k}");
                if e.count == 0 {
                    return Err(invalid(f("count"), 0, "must be at least 1"));
                }
                elements = elements
                    .checked_add(e.count)
                    .filter(|&n| n <= MAX_ELEMENTS)
                    .ok_or_else(|| {
                        invalid(
                            f("count"),
                            e.count,
                            format!(
                                "the geometry would have more than {MAX_ELEMENTS} elements in all"
                            ),
                        )
                    })?;
                positive(&f("length_m"), e.length_m)?;
                positive(&f("outer_diameter_m"), e.outer_diameter_m)?;
                non_negative(&f("inner_diameter_m"), e.inner_diameter_m)?;
                if e.inner_diameter_m >= e.outer_diameter_m {
                    return Err(invalid(
                        f("inner_diameter_m"),
                        e.inner_diameter_m,
                        format!(
                            "must be smaller than outer_diameter_m = {}",
                            e.outer_diameter_m
                        ),
                    ));
                }
            }
            let n = self.node_count(s);
            match (s.is_rotor(), b.drive_node) {
                (true, Some(d)) if d == 0 || d > n => {
                    return Err(invalid(
                        format!("{p}.drive_node"),
                        d,
                        format!("must be in 1..={n}"),
                    ));
                }
                (true, None) if self.torsion == TorsionBc::DriveClamped => {
                    return Err(invalid(
                        format!("{p}.drive_node"),
                        "missing",
                        "drive-clamped torsion needs the node of the drive (turbine disc)",
                    ));
                }
                (false, Some(d)) => {
                    return Err(invalid(
                        format!("{p}.drive_node"),
                        d,
                        "the casing does not spin",
                    ));
                }
                _ => {}
            }
        }
        if let Some(pm) = self.casing.as_ref().and_then(|c| c.point_mass.as_ref()) {
            positive("casing.point_mass.mass_kg", pm.mass_kg)?;
            positive("casing.point_mass.kxx_N_per_m", pm.kxx_N_per_m)?;
            positive("casing.point_mass.kyy_N_per_m", pm.kyy_N_per_m)?;
            non_negative("casing.point_mass.cxx_N_s_per_m", pm.cxx_N_s_per_m)?;
            non_negative("casing.point_mass.cyy_N_s_per_m", pm.cyy_N_s_per_m)?;
        }
        for (i, d) in self.discs.iter().enumerate() {
            let f = |k: &str| format!("discs[{i}].{k}");
            if !d.structure.is_rotor() {
                return Err(invalid(
                    f("structure"),
                    d.structure,
                    "discs sit on `lp` or `hp`",
                ));
            }
            self.check_node(&f("node"), d.structure, d.node)?;
            positive(&f("mass_kg"), d.mass_kg)?;
            non_negative(&f("Id_kg_m2"), d.id_kg_m2)?;
            non_negative(&f("Ip_kg_m2"), d.ip_kg_m2)?;
            positive(&f("outer_radius_m"), d.outer_radius_m)?;
            positive(&f("width_m"), d.width_m)?;
            if !self.materials.contains_key(&d.material) {
                return Err(invalid(
                    f("material"),
                    &d.material,
                    "no such entry in `materials`",
                ));
            }
            non_negative(&f("unbalance_kg_m"), d.unbalance_kg_m)?;
            finite(&f("unbalance_phase_rad"), d.unbalance_phase_rad)?;
        }
        for (i, b) in self.bearings.iter().enumerate() {
            let f = |k: &str| format!("bearings[{i}].{k}");
            let mut z = [None, None];
            for (j, (end, key)) in [(b.a, "a"), (b.b, "b")].into_iter().enumerate() {
                match (end.structure.structure(), end.node) {
                    (Some(s), Some(n)) => {
                        self.check_node(&f(&format!("{key}.node")), s, n)?;
                        z[j] = Some(self.node_z(s)[n - 1]);
                    }
                    (Some(_), None) => {
                        return Err(invalid(
                            f(&format!("{key}.node")),
                            "missing",
                            "give the node",
                        ));
                    }
                    (None, Some(n)) => {
                        return Err(invalid(f(&format!("{key}.node")), n, "ground has no node"));
                    }
                    (None, None) => {}
                }
            }
            if b.a.structure == Attachment::Ground {
                return Err(invalid(f("a.structure"), "ground", "put ground at end `b`"));
            }
            if b.a.structure == b.b.structure {
                return Err(invalid(
                    f("b.structure"),
                    b.b.structure.structure().unwrap(),
                    "a bearing joins two different structures or a structure and ground",
                ));
            }
            if let [Some(za), Some(zb)] = z
                && (za - zb).abs() > 1e-6
            {
                return Err(invalid(
                    f("b.node"),
                    b.b.node.unwrap(),
                    format!(
                        "is at z = {zb} m but end a is at z = {za} m; a bearing joins nodes in one plane"
                    ),
                ));
            }
            positive(&f("kxx_N_per_m"), b.kxx_N_per_m)?;
            positive(&f("kyy_N_per_m"), b.kyy_N_per_m)?;
            finite(&f("kxy_N_per_m"), b.kxy_N_per_m)?;
            finite(&f("kyx_N_per_m"), b.kyx_N_per_m)?;
            non_negative(&f("cxx_N_s_per_m"), b.cxx_N_s_per_m)?;
            non_negative(&f("cyy_N_s_per_m"), b.cyy_N_s_per_m)?;
            finite(&f("cxy_N_s_per_m"), b.cxy_N_s_per_m)?;
            finite(&f("cyx_N_s_per_m"), b.cyx_N_s_per_m)?;
        }
        non_negative(
            "damping.rayleigh_alpha_per_s",
            self.damping.rayleigh_alpha_per_s,
        )?;
        non_negative("damping.rayleigh_beta_s", self.damping.rayleigh_beta_s)?;
        if let Some(r) = &self.rub {
            if r.disc == 0 || r.disc > self.discs.len() {
                return Err(invalid(
                    "rub.disc",
                    r.disc,
                    format!("must be in 1..={}", self.discs.len()),
                ));
            }
            if self.casing.is_none() {
                return Err(invalid(
                    "rub.casing_node",
                    r.casing_node,
                    "the geometry has no casing",
                ));
            }
            self.check_node("rub.casing_node", Structure::Casing, r.casing_node)?;
            let d = &self.discs[r.disc - 1];
            let zd = self.node_z(d.structure)[d.node - 1];
            let zc = self.node_z(Structure::Casing)[r.casing_node - 1];
            if (zd - zc).abs() > 1e-6 {
                return Err(invalid(
                    "rub.casing_node",
                    r.casing_node,
                    format!("is at z = {zc} m but the rub disc is at z = {zd} m"),
                ));
            }
            positive("rub.disc_radius_m", r.disc_radius_m)?;
            positive("rub.clearance_m", r.clearance_m)?;
            non_negative("rub.stiffness_N_per_m", r.stiffness_N_per_m)?;
            non_negative("rub.friction_coefficient", r.friction_coefficient)?;
            finite("rub.casing_offset_x_m", r.casing_offset_x_m)?;
            finite("rub.casing_offset_y_m", r.casing_offset_y_m)?;
            positive(
                "rub.friction_regularisation_m_per_s",
                r.friction_regularisation_m_per_s,
            )?;
        }
        super::bounds::check(self).map_err(|e| GeometryError::Bounds(Box::new(e)))
    }

    fn check_node(&self, field: &str, s: Structure, node: usize) -> Result<(), GeometryError> {
        let n = self.node_count(s);
        if n == 0 {
            return Err(invalid(
                field,
                node,
                format!("the geometry has no `{s}` structure"),
            ));
        }
        if node == 0 || node > n {
            return Err(invalid(field, node, format!("{s} has nodes 1..={n}")));
        }
        Ok(())
    }

    /// The same geometry with every element split into `factor` equal elements (mesh
    /// refinement). Nodes are renumbered: old node i becomes (i - 1) factor + 1.
    pub fn refined(&self, factor: usize) -> Geometry {
        assert!(factor >= 1, "refinement factor must be at least 1");
        let mut g = self.clone();
        let map = |n: usize| (n - 1) * factor + 1;
        for s in Structure::ALL {
            if let Some(b) = g.beam_mut(s) {
                for e in &mut b.elements {
                    e.count *= factor;
                    e.length_m /= factor as f64;
                }
                b.drive_node = b.drive_node.map(map);
            }
        }
        for d in &mut g.discs {
            d.node = map(d.node);
        }
        for b in &mut g.bearings {
            b.a.node = b.a.node.map(map);
            b.b.node = b.b.node.map(map);
        }
        if let Some(r) = &mut g.rub {
            r.casing_node = map(r.casing_node);
        }
        g
    }
}
