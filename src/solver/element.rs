//! Nonlinear elements: generalised forces `g(q, q', q'')` on a few DOFs that depend nonlinearly
//! on their displacements, velocities and accelerations (a rub contact, an unbalance's
//! lateral-torsional coupling), with their exact tangent
//! `K_t = -dg/dq`, `C_t = -dg/dq'`, `M_t = -dg/dq''`.
//!
//! An element names the free DOF of each of its local coordinates (`None` for a constrained
//! one, held at zero) and the columns of the load matrix B through which its local forces act,
//! one per coordinate. Several elements, on different or shared DOFs, are solved together in
//! one condensed Newton iteration over the union of their DOFs ([`super::newton`]); with the
//! HHT relations `q' = vt + c1 (q - ut)` and `q'' = c0 (q - ut)` the tangent of an element
//! there is `K_t + c1 C_t + c0 M_t`.

use std::ops::Range;

/// Spool kinematics at the end of a step, which an element's law may depend on.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ElementContext {
    /// Time at the end of the step (s).
    pub t: f64,
    /// Spool angles (rad), `[LP, HP]`.
    pub phi: [f64; 2],
    /// Spool speeds (rad/s).
    pub omega: [f64; 2],
    /// Spool accelerations (rad/s^2).
    pub accel: [f64; 2],
}

/// Displacements, velocities and accelerations of an element's local coordinates, in the order
/// of [`NonlinearElement::dofs`] (0 for a constrained one).
#[derive(Debug, Clone, Copy)]
pub struct LocalMotion<'a> {
    pub q: &'a [f64],
    pub qd: &'a [f64],
    pub qdd: &'a [f64],
}

/// Where an element writes its forces and tangent for n local coordinates; the matrices are
/// n x n, column-major. For an element without a [`NonlinearElement::tangent_pattern`] every
/// entry arrives zeroed. For one with a pattern the entries outside it arrive zeroed, the
/// forces and the pattern's entries hold what the element wrote when it last acted (zero if it
/// did not act at its last evaluation). An element that does not act leaves it untouched.
#[derive(Debug)]
pub struct ElementResponse<'a> {
    /// Generalised forces g on the local coordinates.
    pub force: &'a mut [f64],
    /// `-dg/dq`.
    pub stiffness: &'a mut [f64],
    /// `-dg/dq'`.
    pub damping: &'a mut [f64],
    /// `-dg/dq''`.
    pub mass: &'a mut [f64],
}

/// An element's converged state outside the range its law models: the measure and its limit
/// (for the rub, the penetration and the largest one the penalty law is trusted with).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutOfRange {
    pub value: f64,
    pub limit: f64,
}

/// A force with its exact tangent, condensed into the implicit step.
pub trait NonlinearElement {
    /// The free DOF of each local coordinate (`None`: constrained, held at zero).
    fn dofs(&self) -> &[Option<usize>];

    /// The columns of B through which the local forces act, one per local coordinate, in
    /// order (as many as [`Self::dofs`]).
    fn load_columns(&self) -> Range<usize>;

    /// The entries of the n x n tangent (positions `n j + i`, column-major, increasing) that
    /// may be nonzero, fixed for the element's life; `None` (the default) for all of them.
    /// An element that declares them promises, whenever it acts, to write all of its forces
    /// and, in each of the three matrices, the same entries of the pattern every time (zero
    /// ones included); it never writes outside the pattern. The iteration then neither
    /// clears its buffers before each evaluation nor works on the entries outside it.
    fn tangent_pattern(&self) -> Option<&[usize]> {
        None
    }

    /// Write the forces and the tangent at `x` into `out`; `true` if the element acts there
    /// (its force may be nonzero: a rub in contact). One that does not act has zero force and
    /// tangent there and leaves `out` untouched. The element keeps what it reports of its
    /// last evaluation; after a converged step that is the accepted state.
    fn evaluate(
        &mut self,
        x: &LocalMotion<'_>,
        ctx: &ElementContext,
        out: &mut ElementResponse<'_>,
    ) -> bool;

    /// Whether the last evaluation lies in the range the law models; a step ending outside
    /// it is refused.
    fn check(&self) -> Result<(), OutOfRange> {
        Ok(())
    }
}
