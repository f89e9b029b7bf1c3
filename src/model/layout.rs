//! Node and DOF numbering of the assembled model.
//!
//! Global DOF order: all LP nodes, then all HP nodes, then all casing nodes, each node's DOFs
//! contiguous. Rotor nodes carry `[ux, uy, rx, ry, rz]`, casing beam nodes `[ux, uy, rx, ry]`,
//! the `point_mass` casing one node with `[ux, uy]`. Node indices in code are 0-based; the
//! geometry file, the command-line tool and the FMU speak 1-based.
//!
//! The *full* numbering holds every DOF; the *free* (reduced) numbering leaves out DOFs held by
//! a constraint (the drive-clamped torsion DOFs). All matrices of [`super::Model`] are in the free
//! numbering; `free_of_full` maps between the two.

use super::geometry::Structure;

/// A DOF of a node.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dof {
    Ux = 0,
    Uy = 1,
    Rx = 2,
    Ry = 3,
    Rz = 4,
}

impl Dof {
    /// The DOF's name in outputs and messages: `ux`, `uy`, `rx`, `ry`, `rz`.
    pub fn name(self) -> &'static str {
        match self {
            Dof::Ux => "ux",
            Dof::Uy => "uy",
            Dof::Rx => "rx",
            Dof::Ry => "ry",
            Dof::Rz => "rz",
        }
    }
}

/// Numbering of one structure's nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct StructureLayout {
    pub structure: Structure,
    /// Axial coordinate of each node (m).
    pub node_z: Vec<f64>,
    /// DOFs per node: 5 (rotor), 4 (casing beam) or 2 (point-mass casing).
    pub dofs_per_node: usize,
    /// First full DOF index of node 0.
    pub first_dof: usize,
}

impl StructureLayout {
    pub fn nodes(&self) -> usize {
        self.node_z.len()
    }
    pub fn has(&self, d: Dof) -> bool {
        (d as usize) < self.dofs_per_node
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub structures: Vec<StructureLayout>,
    /// Total number of full DOFs.
    pub n_full: usize,
    /// Full index of each free DOF, ascending.
    pub full_of_free: Vec<usize>,
    /// Free index of each full DOF, `None` where constrained.
    pub free_of_full: Vec<Option<usize>>,
}

impl Layout {
    pub fn new(structures: Vec<StructureLayout>, constrained: &[usize]) -> Self {
        let n_full = structures.iter().map(|s| s.nodes() * s.dofs_per_node).sum();
        let mut free_of_full = vec![None; n_full];
        let mut full_of_free = Vec::with_capacity(n_full);
        for (i, slot) in free_of_full.iter_mut().enumerate() {
            if !constrained.contains(&i) {
                *slot = Some(full_of_free.len());
                full_of_free.push(i);
            }
        }
        Self {
            structures,
            n_full,
            full_of_free,
            free_of_full,
        }
    }

    pub fn n_free(&self) -> usize {
        self.full_of_free.len()
    }

    pub fn structure(&self, s: Structure) -> Option<&StructureLayout> {
        self.structures.iter().find(|l| l.structure == s)
    }

    /// Full DOF index of `dof` at 0-based `node` of `s`, if that DOF exists.
    pub fn full_dof(&self, s: Structure, node: usize, dof: Dof) -> Option<usize> {
        let l = self.structure(s)?;
        (node < l.nodes() && l.has(dof))
            .then(|| l.first_dof + node * l.dofs_per_node + dof as usize)
    }

    /// Free DOF index of `dof` at 0-based `node` of `s`, if it exists and is not constrained.
    pub fn free_dof(&self, s: Structure, node: usize, dof: Dof) -> Option<usize> {
        self.full_dof(s, node, dof)
            .and_then(|i| self.free_of_full[i])
    }

    /// The structure, 0-based node and DOF of a free DOF index, if it is one.
    pub fn describe_free(&self, i: usize) -> Option<(Structure, usize, Dof)> {
        let full = *self.full_of_free.get(i)?;
        self.structures.iter().find_map(|l| {
            let r = full.checked_sub(l.first_dof)?;
            (r < l.nodes() * l.dofs_per_node).then(|| {
                let dof = [Dof::Ux, Dof::Uy, Dof::Rx, Dof::Ry, Dof::Rz][r % l.dofs_per_node];
                (l.structure, r / l.dofs_per_node, dof)
            })
        })
    }

    /// The structure, 0-based node and DOF of a full DOF index.
    pub fn describe_full(&self, i: usize) -> (Structure, usize, Dof) {
        for l in &self.structures {
            let n = l.nodes() * l.dofs_per_node;
            if i >= l.first_dof && i < l.first_dof + n {
                let r = i - l.first_dof;
                let dof = [Dof::Ux, Dof::Uy, Dof::Rx, Dof::Ry, Dof::Rz][r % l.dofs_per_node];
                return (l.structure, r / l.dofs_per_node, dof);
            }
        }
        panic!("DOF {i} is outside the layout of {} DOFs", self.n_full)
    }
}
