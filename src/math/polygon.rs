//! Polygons as the integrators see them: validated, oriented, expressed in the lobe frame,
//! and split at the lobe's equator.
//!
//! A polygon is given by points relative to the shading point, at any distance, in either
//! winding. What is integrated is the spherical polygon those points subtend: its edges are
//! the great arcs between consecutive directions (the projections of the straight edges).

use super::frame;
use glam::DVec3;
use std::fmt;

/// One validated integration problem: `∫_P exp(λ(μ·ω − 1)) dω` over the spherical
/// polygon `P` subtended by `vertices`.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Lobe sharpness λ, finite and positive.
    pub lambda: f64,
    /// Unit lobe axis μ.
    pub axis: DVec3,
    /// The polygon's points relative to the shading point (any distance, either winding): at least 3, none zero.
    pub vertices: Vec<DVec3>,
}

/// Why a case was rejected. Each message names the offending value.
#[derive(Clone, Debug, PartialEq)]
pub enum CaseError {
    /// λ is NaN or infinite.
    NonFiniteLambda(f64),
    /// λ is zero or negative.
    NonPositiveLambda(f64),
    /// λ is beyond [`super::method::MAX_LAMBDA`].
    LambdaTooLarge(f64),
    /// λ is below [`super::method::MIN_LAMBDA`].
    LambdaTooSmall(f64),
    /// The axis has a NaN or infinite component.
    NonFiniteAxis,
    /// The axis is the zero vector (or its length is not finite).
    ZeroAxis,
    /// Fewer than 3 vertices (the count given).
    TooFewVertices(usize),
    /// Vertex `i` has a NaN or infinite component.
    NonFiniteVertex(usize),
    /// Vertex `i` is at the shading point, where it has no direction.
    VertexAtOrigin(usize),
}

impl fmt::Display for CaseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CaseError::NonFiniteLambda(l) => write!(f, "lambda is not a finite number ({l})"),
            CaseError::NonPositiveLambda(l) => write!(f, "lambda must be > 0 (got {l})"),
            CaseError::LambdaTooLarge(l) => {
                write!(f, "lambda {l:e} is beyond {:e}, the largest the integrators take", super::method::MAX_LAMBDA)
            }
            CaseError::LambdaTooSmall(l) => {
                write!(f, "lambda {l:e} is below {:e}, the smallest the integrators take", super::method::MIN_LAMBDA)
            }
            CaseError::NonFiniteAxis => write!(f, "axis has a NaN or infinite component"),
            CaseError::ZeroAxis => write!(f, "axis is the zero vector"),
            CaseError::TooFewVertices(n) => {
                write!(f, "a polygon needs at least 3 vertices (got {n})")
            }
            CaseError::NonFiniteVertex(i) => {
                write!(f, "vertex {i} has a NaN or infinite component")
            }
            CaseError::VertexAtOrigin(i) => {
                write!(f, "vertex {i} is at the shading point (the origin), where it has no direction")
            }
        }
    }
}

impl std::error::Error for CaseError {}

impl Case {
    /// Validates the raw input; the axis need not be unit length.
    pub fn new(lambda: f64, axis: DVec3, vertices: Vec<DVec3>) -> Result<Case, CaseError> {
        if !lambda.is_finite() {
            return Err(CaseError::NonFiniteLambda(lambda));
        }
        if lambda <= 0.0 {
            return Err(CaseError::NonPositiveLambda(lambda));
        }
        if lambda > super::method::MAX_LAMBDA {
            return Err(CaseError::LambdaTooLarge(lambda));
        }
        if lambda < super::method::MIN_LAMBDA {
            return Err(CaseError::LambdaTooSmall(lambda));
        }
        if !axis.is_finite() {
            return Err(CaseError::NonFiniteAxis);
        }
        // Compared with zero, not by its length: |axis|² of 1e-170 underflows and of 1e308
        // overflows, and both are valid axes.
        if axis == DVec3::ZERO {
            return Err(CaseError::ZeroAxis);
        }
        if vertices.len() < 3 {
            return Err(CaseError::TooFewVertices(vertices.len()));
        }
        for (i, v) in vertices.iter().enumerate() {
            if !v.is_finite() {
                return Err(CaseError::NonFiniteVertex(i));
            }
            if *v == DVec3::ZERO {
                return Err(CaseError::VertexAtOrigin(i));
            }
        }
        // Scale by the largest component first so that |axis| cannot overflow or underflow.
        let axis = (axis / axis.abs().max_element()).normalize();
        Ok(Case { lambda, axis, vertices })
    }

    /// The polygon's unit directions in the lobe frame, oriented counter-clockwise as seen
    /// from outside the sphere. Empty when the polygon's plane contains the shading point
    /// (it subtends no solid angle).
    pub fn local_polygon(&self) -> Vec<DVec3> {
        local_polygon(self.axis, &self.vertices)
    }
}

/// See [`Case::local_polygon`].
pub fn local_polygon(axis: DVec3, vertices: &[DVec3]) -> Vec<DVec3> {
    oriented_directions(vertices).iter().map(|&u| frame::to_local(u, axis)).collect()
}

/// The polygon's unit directions in its own frame, counter-clockwise seen from outside the
/// sphere, or none when its plane contains the shading point: decided in f64, so that the
/// GPU batch, which gets these directions, need not decide it again in f32.
pub fn oriented_directions(vertices: &[DVec3]) -> Vec<DVec3> {
    // Each scaled by its largest component first, so that no length under- or overflows.
    let mut units: Vec<DVec3> = vertices.iter().map(|v| (*v / v.abs().max_element()).normalize()).collect();
    match orientation(&units) {
        Orientation::Degenerate => Vec::new(),
        Orientation::Clockwise => {
            units.reverse();
            units
        }
        Orientation::CounterClockwise => units,
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Orientation {
    CounterClockwise,
    Clockwise,
    Degenerate,
}

/// Winding of the spherical polygon seen from outside the sphere.
///
/// `Σ det(u0, u_i, u_{i+1})` is six times the signed volume of the fan of tetrahedra from
/// the origin; its sign is the winding for any polygon within a hemisphere, which is what a
/// planar polygon not through the origin subtends. Zero (to rounding) means the origin lies
/// in the polygon's plane. Each determinant is taken as `det(u0, u_i − u0, u_{i+1} − u0)`,
/// which keeps its precision for tiny polygons (`wgsl/polygon.wgsl` does the same), and
/// compared with `Σ |u_i − u0| |u_{i+1} − u0|`: the ratio is the sine of the polygon's tilt
/// away from the origin, so the test does not depend on its size.
fn orientation(units: &[DVec3]) -> Orientation {
    let mut volume = 0.0;
    let mut scale = 0.0;
    for i in 1..units.len() - 1 {
        let (e1, e2) = (units[i] - units[0], units[i + 1] - units[0]);
        volume += units[0].dot(e1.cross(e2));
        scale += e1.length() * e2.length();
    }
    if volume.is_nan() || volume.abs() <= 1e-12 * scale {
        Orientation::Degenerate
    } else if volume > 0.0 {
        Orientation::CounterClockwise
    } else {
        Orientation::Clockwise
    }
}

/// A piece of the polygon's boundary after splitting at the lobe's equator `z = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Piece {
    /// An edge, or part of one, with `z ≥ 0`.
    Upper(DVec3, DVec3),
    /// An edge, or part of one, with `z ≤ 0`.
    Lower(DVec3, DVec3),
    /// A segment along the equator closing the upper part (the lower part closes with the
    /// same segment reversed).
    Horizon(DVec3, DVec3),
}

/// Walks the polygon's edges once, splitting at `z = 0` and pairing each exit from the upper
/// hemisphere with the next entry: the streaming form of Sutherland–Hodgman clipping that
/// `wgsl/polygon.wgsl` also uses, so no clipped copy of the polygon is ever stored.
///
/// The upper clipped polygon is the `Upper` and `Horizon` pieces; for a non-convex polygon
/// the horizon segments may overlap, which changes nothing in an edge-integral sum.
pub fn split_at_equator(poly: &[DVec3], mut emit: impl FnMut(Piece)) {
    let n = poly.len();
    let mut first_entry = None;
    let mut pending_exit = None;
    for i in 0..n {
        let a = poly[i];
        let b = poly[(i + 1) % n];
        match (a.z >= 0.0, b.z >= 0.0) {
            (true, true) => emit(Piece::Upper(a, b)),
            (false, false) => emit(Piece::Lower(a, b)),
            (true, false) => {
                let p = equator_crossing(a, b);
                emit(Piece::Upper(a, p));
                emit(Piece::Lower(p, b));
                pending_exit = Some(p);
            }
            (false, true) => {
                let q = equator_crossing(a, b);
                emit(Piece::Lower(a, q));
                emit(Piece::Upper(q, b));
                match pending_exit.take() {
                    Some(p) => emit(Piece::Horizon(p, q)),
                    None => first_entry = Some(q),
                }
            }
        }
    }
    if let (Some(p), Some(q)) = (pending_exit, first_entry) {
        emit(Piece::Horizon(p, q));
    }
}

/// Sutherland–Hodgman against `z ≥ 0`: `polygon_clip(p, true)` of `wgsl/polygon.wgsl`,
/// vertex for vertex. ([`split_at_equator`] streams edges rather than vertices; the receiver
/// chain and the GGX LTC need the clipped polygon's vertices.)
pub fn clip_upper(poly: &[DVec3]) -> Vec<DVec3> {
    let n = poly.len();
    let mut out = Vec::with_capacity(n + 2);
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let (a_in, b_in) = (a.z >= 0.0, b.z >= 0.0);
        if a_in != b_in {
            out.push(equator_crossing(a, b));
        }
        if b_in {
            out.push(b);
        }
    }
    out
}
/// The point where segment `a → b` crosses `z = 0` (`a.z` and `b.z` of opposite signs).
pub fn equator_crossing(a: DVec3, b: DVec3) -> DVec3 {
    let t = a.z / (a.z - b.z);
    let p = a + (b - a) * t;
    DVec3::new(p.x, p.y, 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_input_with_named_problem() {
        let tri = vec![DVec3::X, DVec3::Y, DVec3::Z];
        assert!(matches!(Case::new(f64::NAN, DVec3::Z, tri.clone()), Err(CaseError::NonFiniteLambda(_))));
        assert!(matches!(Case::new(0.0, DVec3::Z, tri.clone()), Err(CaseError::NonPositiveLambda(_))));
        assert!(matches!(Case::new(1.0, DVec3::ZERO, tri.clone()), Err(CaseError::ZeroAxis)));
        assert!(matches!(Case::new(1.0, DVec3::Z, tri[..2].to_vec()), Err(CaseError::TooFewVertices(2))));
        let mut bad = tri.clone();
        bad[1] = DVec3::new(0.0, f64::INFINITY, 0.0);
        assert!(matches!(Case::new(1.0, DVec3::Z, bad), Err(CaseError::NonFiniteVertex(1))));
        let mut origin = tri;
        origin[2] = DVec3::ZERO;
        assert!(matches!(Case::new(1.0, DVec3::Z, origin), Err(CaseError::VertexAtOrigin(2))));
    }

    #[test]
    fn winding_is_normalised() {
        let ccw = vec![DVec3::new(1.0, 0.0, 1.0), DVec3::new(0.0, 1.0, 1.0), DVec3::new(-1.0, -1.0, 1.0)];
        let mut cw = ccw.clone();
        cw.reverse();
        let a = local_polygon(DVec3::Z, &ccw);
        let b = local_polygon(DVec3::Z, &cw);
        // Same cyclic sequence up to rotation.
        let idx = b.iter().position(|v| (*v - a[0]).length() < 1e-15).unwrap();
        for i in 0..3 {
            assert!((a[i] - b[(idx + i) % 3]).length() < 1e-15);
        }
        // A polygon whose plane holds the origin is empty.
        let flat = vec![DVec3::X, DVec3::Y, -DVec3::X];
        assert!(local_polygon(DVec3::Z, &flat).is_empty());
    }

    #[test]
    fn split_closes_both_halves() {
        // A triangle straddling the equator: one exit, one entry, one horizon segment.
        let poly = vec![DVec3::new(0.0, -0.5, 1.0), DVec3::new(1.0, 0.3, -0.5), DVec3::new(-1.0, 0.3, -0.5)];
        let mut pieces = Vec::new();
        split_at_equator(&poly, |p| pieces.push(p));
        let horizons: Vec<_> = pieces.iter().filter(|p| matches!(p, Piece::Horizon(..))).collect();
        assert_eq!(horizons.len(), 1);
        // Upper pieces plus horizon form a closed chain.
        let mut ends = Vec::new();
        for p in &pieces {
            if let Piece::Upper(a, b) | Piece::Horizon(a, b) = p {
                ends.push((*a, *b));
            }
        }
        for (a, _) in &ends {
            assert!(ends.iter().any(|(_, b)| (*a - *b).length() < 1e-15));
        }
    }
}
