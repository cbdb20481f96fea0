//! The exact-tool path for a **glossy receiver lit by a diffuse reflector triangle**: a
//! uniform polygonal light integrated against the GGX BRDF through a fitted LTC table
//! (Heitz et al. 2016, "Real-Time Polygonal-Light Shading with Linearly Transformed
//! Cosines"). No SG is involved: the reflector's outgoing radiance is constant over the
//! triangle, so the receiver's glossy term is `L · ∫_P f_spec cos dω`, which this module
//! evaluates. `wgsl/ggx_ltc.wgsl` is its f32 mirror; the table is fitted by `sgltc-fit`
//! (`fit/src/ggx.rs`, never copied from Heitz's published data).
//!
//! The BRDF is the project's (`wgsl/brdf.wgsl`): `f_spec = D·G1(i)·G1(o) / (4 cos θ_i cos θ_o)`
//! with the GGX `D` and separable Smith `G1`. Per grid cell (α, θ_o) the table holds an LTC
//! `D_M` fitted to the normalised lobe `p(ω) = f_spec(ω, o) cos θ_ω / n1` (Fresnel factored
//! out), and two moments:
//! - `n1 = ∫_{H+} f_spec cos dω` (F = 1), the directional albedo;
//! - `n2 = ∫_{H+} f_spec cos (1 − cos θ_d)^5 dω` (`θ_d` between ω and the half vector),
//!
//! so that with Schlick's Fresnel `F = F0 + (F90 − F0)(1 − cos θ_d)^5` (F90 = saturate(50 ·
//! mean F0), `brdf_schlick`), `∫_P f_spec F cos dω ≈ (F0 (n1 − n2) + F90 n2) · ∫_P D_M / u`.
//! `u = ∫_{H+} D_M` is the mass of the fitted lobe above the receiver's horizon (the fit
//! leaks a little below it, where `p` is zero); dividing by it makes the integral over the
//! whole hemisphere exactly `n1 F` (energy exact for large reflectors).
//!
//! # Table format (`assets/ggx_ltc_table.json`)
//!
//! One JSON object: `format` = `"sgltc-ggx-ltc-table"`, `version` = 1, `alpha_min`,
//! `alpha_count` (N_α), `view_count` (N_v), and `cells`, `N_α · N_v` objects in row-major
//! order (cell `k = i · N_v + j`), cell `(i, j)` at
//! - `α_i = (√α_min + (1 − √α_min) · i / (N_α − 1))²` (uniform in `√α`, "perceptual
//!   roughness", from `alpha_min` to 1),
//! - `v_j = j / N_v` with `v = √(1 − cos θ_o)` (so `cos θ_o = 1 − v_j²`, from normal
//!   incidence to `v = (N_v − 1)/N_v`, θ_o ≈ 86.5° for N_v = 32),
//!
//! each with `alpha` and `cos_theta` (for readers, checked against the grid), `minv` =
//! `[m00, m02, m20, m22]`: the LTC's inverse matrix in the frame where `o` lies in the
//! xz-plane with `o.x ≥ 0`, `M⁻¹ = [[m00, 0, m02], [0, 1, 0], [m20, 0, m22]]` (scaled so
//! that `m11 = 1`: a scale of `M⁻¹` changes nothing), `n1`, `n2`, `upper` (`u` above,
//! checked against `minv` on load) and `l1`, the fit's estimate of `∫_{S²} |D_M − p| dω`.
//!
//! Lookup is bilinear in `(√α, v)` on `minv`, `n1/u` and `n2/u`, clamped to the grid at
//! both ends (α < `alpha_min` uses the sharpest fit; grazing views beyond the last column
//! use the last column).
//!
//! # Accuracy
//!
//! Half the fit's L1 error bounds the error of any polygon's integral (in units of `n1`),
//! up to interpolation. It is below 0.04 for most of the grid (median L1 0.037), and grows
//! towards grazing views of sharp lobes, where an LTC cannot follow the lobe's shape (max
//! L1 0.48 at α ≈ 0.1, θ_o ≈ 86°): `sgltc-fit report` prints the figures, and the tests
//! below compare with brute-force integration.

use super::ltc::clipped_integral;
use super::polygon::{equator_crossing, local_polygon};
/// Re-exported so that `sgltc-fit`, which has no `glam` dependency of its own, can name them.
pub use glam::{DMat3, DVec3};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt;
use std::sync::OnceLock;

pub const FORMAT: &str = "sgltc-ggx-ltc-table";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GgxLtcTable {
    pub format: String,
    pub version: u32,
    pub alpha_min: f64,
    pub alpha_count: usize,
    pub view_count: usize,
    pub cells: Vec<Cell>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    pub alpha: f64,
    pub cos_theta: f64,
    /// `[m00, m02, m20, m22]` of `M⁻¹` (with `m11 = 1`).
    pub minv: [f64; 4],
    pub n1: f64,
    pub n2: f64,
    pub upper: f64,
    pub l1: f64,
}

/// The table's values at one `(α, cos θ_o)`, interpolated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lookup {
    /// `[m00, m02, m20, m22]` of `M⁻¹`.
    pub minv: [f64; 4],
    /// `n1 / u`: multiplies `∫_P D_M` to give `∫_P f_spec cos` with F = 1.
    pub s1: f64,
    /// `n2 / u`: the Schlick term's share.
    pub s2: f64,
    /// `n1`, the directional albedo with F = 1 (interpolated on its own).
    pub n1: f64,
}

#[derive(Debug)]
pub enum GgxTableError {
    Parse(String),
    Invalid(String),
}

impl fmt::Display for GgxTableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GgxTableError::Parse(e) => write!(f, "GGX LTC table is not valid JSON: {e}"),
            GgxTableError::Invalid(e) => write!(
                f,
                "GGX LTC table is inconsistent: {e} (the fit tool writes it: cargo run --release -p sgltc-fit -- fit)"
            ),
        }
    }
}

impl std::error::Error for GgxTableError {}

/// The table compiled into the binary (the browser build has no file system).
pub const EMBEDDED_JSON: &str = include_str!("../../assets/ggx_ltc_table.json");

/// The embedded table, parsed once. Panics if it is invalid (`tests` check it is not).
pub fn embedded_table() -> &'static GgxLtcTable {
    static TABLE: OnceLock<GgxLtcTable> = OnceLock::new();
    TABLE.get_or_init(|| GgxLtcTable::embedded().unwrap_or_else(|e| panic!("{e}")))
}

impl GgxLtcTable {
    pub fn embedded() -> Result<GgxLtcTable, GgxTableError> {
        Self::from_json(EMBEDDED_JSON)
    }

    pub fn from_json(text: &str) -> Result<GgxLtcTable, GgxTableError> {
        let t: GgxLtcTable = serde_json::from_str(text).map_err(|e| GgxTableError::Parse(e.to_string()))?;
        t.validate()?;
        Ok(t)
    }

    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    fn validate(&self) -> Result<(), GgxTableError> {
        let bad = |m: String| Err(GgxTableError::Invalid(m));
        if self.format != FORMAT || self.version != 1 {
            return bad(format!("unknown format {:?} version {}", self.format, self.version));
        }
        if self.alpha_count < 2 || self.view_count < 2 || !(self.alpha_min > 0.0 && self.alpha_min < 1.0) {
            return bad(format!(
                "grid {} x {} from alpha {} (needs at least 2 x 2, 0 < alpha_min < 1)",
                self.alpha_count, self.view_count, self.alpha_min
            ));
        }
        if self.cells.len() != self.alpha_count * self.view_count {
            return bad(format!("{} cells for a {} x {} grid", self.cells.len(), self.alpha_count, self.view_count));
        }
        for (k, c) in self.cells.iter().enumerate() {
            let (i, j) = (k / self.view_count, k % self.view_count);
            let m = c.minv;
            let finite = m.iter().all(|x| x.is_finite())
                && [c.alpha, c.cos_theta, c.n1, c.n2, c.upper, c.l1].iter().all(|x| x.is_finite());
            let grid_ok = (c.alpha - self.alpha_at(i)).abs() <= 1e-12 && (c.cos_theta - self.cos_at(j)).abs() <= 1e-12;
            let values_ok = c.n1 > 0.0 && c.n1 <= 1.0 + 1e-9 && c.n2 >= 0.0 && c.n2 <= c.n1 && c.l1 >= 0.0;
            // det M⁻¹ > 0: the LTC keeps the winding, which the clamped-cosine integral needs.
            let det_ok = m[0] * m[3] - m[1] * m[2] > 0.0;
            if !(finite && grid_ok && values_ok && det_ok) {
                return bad(format!("cell {k} (alpha {}, cos_theta {})", c.alpha, c.cos_theta));
            }
            let u = upper_mass(m);
            if !(c.upper > 0.0 && (c.upper - u).abs() <= 1e-9) {
                return bad(format!("cell {k}: upper {} but minv gives {u}", c.upper));
            }
        }
        Ok(())
    }

    /// `√α_min`, the grid's first `√α`.
    pub fn sqrt_alpha_min(&self) -> f64 {
        self.alpha_min.sqrt()
    }

    /// `α_i`.
    pub fn alpha_at(&self, i: usize) -> f64 {
        alpha_grid(self.alpha_min, self.alpha_count, i)
    }

    /// `cos θ_o` of column `j`.
    pub fn cos_at(&self, j: usize) -> f64 {
        cos_grid(self.view_count, j)
    }

    pub fn cell(&self, i: usize, j: usize) -> &Cell {
        &self.cells[i * self.view_count + j]
    }

    /// Row, column and interpolation weights for `(α, cos θ_o)`: the lookup
    /// `wgsl/ggx_ltc.wgsl` shares.
    pub fn locate(&self, alpha: f64, cos_o: f64) -> (usize, f64, usize, f64) {
        let r0 = self.sqrt_alpha_min();
        let last_a = (self.alpha_count - 1) as f64;
        let x = ((alpha.max(0.0).sqrt() - r0) / (1.0 - r0) * last_a).clamp(0.0, last_a);
        let last_v = (self.view_count - 1) as f64;
        let y = ((1.0 - cos_o.clamp(0.0, 1.0)).sqrt() * self.view_count as f64).clamp(0.0, last_v);
        let i = (x.floor() as usize).min(self.alpha_count - 2);
        let j = (y.floor() as usize).min(self.view_count - 2);
        (i, x - i as f64, j, y - j as f64)
    }

    /// The interpolated LTC and moments at `(α, cos θ_o)`.
    pub fn lookup(&self, alpha: f64, cos_o: f64) -> Lookup {
        let (i, fx, j, fy) = self.locate(alpha, cos_o);
        let w = [(1.0 - fx) * (1.0 - fy), (1.0 - fx) * fy, fx * (1.0 - fy), fx * fy];
        let cells = [self.cell(i, j), self.cell(i, j + 1), self.cell(i + 1, j), self.cell(i + 1, j + 1)];
        let mut out = Lookup { minv: [0.0; 4], s1: 0.0, s2: 0.0, n1: 0.0 };
        for (c, w) in cells.iter().zip(w) {
            for k in 0..4 {
                out.minv[k] += w * c.minv[k];
            }
            out.s1 += w * c.n1 / c.upper;
            out.s2 += w * c.n2 / c.upper;
            out.n1 += w * c.n1;
        }
        out
    }

    /// [`polygon_integral`] with this table.
    pub fn polygon_integral(&self, poly_receiver_frame: &[DVec3], o_local: DVec3, alpha: f64, f0: DVec3) -> DVec3 {
        if o_local.z <= 0.0 || poly_receiver_frame.len() < 3 {
            return DVec3::ZERO;
        }
        let l = self.lookup(alpha, o_local.z / o_local.length());
        let e = ltc_polygon_integral(poly_receiver_frame, o_local, l.minv);
        let f90 = (50.0 * (f0.x + f0.y + f0.z) / 3.0).clamp(0.0, 1.0);
        (f0 * (l.s1 - l.s2) + DVec3::splat(f90 * l.s2)) * e
    }
}

/// `α_i` of a grid of `count` rows from `alpha_min` to 1, uniform in `√α`.
pub fn alpha_grid(alpha_min: f64, count: usize, i: usize) -> f64 {
    let r0 = alpha_min.sqrt();
    let r = r0 + (1.0 - r0) * i as f64 / (count - 1) as f64;
    r * r
}

/// `cos θ_o = 1 − v_j²` with `v_j = j / count`.
pub fn cos_grid(count: usize, j: usize) -> f64 {
    let v = j as f64 / count as f64;
    1.0 - v * v
}

/// `∫_P f_spec F cos dω` (RGB) for the GGX BRDF of roughness `alpha` and Schlick F0 `f0`,
/// from the embedded table.
///
/// - `poly_receiver_frame`: the polygon's vertices relative to the shading point, in the
///   receiver's frame (z = the normal), at any distance, in either winding, **not**
///   necessarily clipped: the part below the receiver's horizon is clipped off here. A
///   polygon whose plane holds the shading point gives zero.
/// - `o_local`: the direction to the viewer in the same frame (any azimuth; need not be
///   unit length); zero is returned for `o_local.z ≤ 0`.
///
/// Steps: the polygon is rotated about z so that `o` lies in the xz-plane (`o.x ≥ 0`), the
/// frame of the table's `M⁻¹`; clipped to the receiver's hemisphere; transformed by `M⁻¹`;
/// clipped again at `z = 0` (the LTC lobe's own horizon, which `M⁻¹` moves) and its clamped
/// cosine integral taken (`ltc::clipped_integral(·, 1)`).
pub fn polygon_integral(poly_receiver_frame: &[DVec3], o_local: DVec3, alpha: f64, f0: DVec3) -> DVec3 {
    embedded_table().polygon_integral(poly_receiver_frame, o_local, alpha, f0)
}

/// `∫_P D_M dω` over the part of `P` above the receiver's horizon, for the LTC `minv` of
/// the frame in which `o_local` lies in the xz-plane (see [`polygon_integral`]).
pub fn ltc_polygon_integral(poly_receiver_frame: &[DVec3], o_local: DVec3, minv: [f64; 4]) -> f64 {
    let unit = local_polygon(DVec3::Z, poly_receiver_frame);
    if unit.is_empty() {
        return 0.0;
    }
    let (c, s) = azimuth(o_local);
    let rotated: Vec<DVec3> = unit.iter().map(|v| DVec3::new(c * v.x + s * v.y, c * v.y - s * v.x, v.z)).collect();
    let clipped = clip_upper(&rotated);
    let transformed: Vec<DVec3> = clipped.iter().map(|&v| apply_minv(minv, v)).collect();
    clipped_integral(&transformed, 1.0)
}

/// `(cos φ, sin φ)` of the azimuth of `o` (`(1, 0)` at normal incidence).
pub fn azimuth(o: DVec3) -> (f64, f64) {
    let r = (o.x * o.x + o.y * o.y).sqrt();
    if r > 0.0 {
        (o.x / r, o.y / r)
    } else {
        (1.0, 0.0)
    }
}

/// `M⁻¹ v` for `minv = [m00, m02, m20, m22]` (and `m11 = 1`).
pub fn apply_minv(minv: [f64; 4], v: DVec3) -> DVec3 {
    DVec3::new(minv[0] * v.x + minv[1] * v.z, v.y, minv[2] * v.x + minv[3] * v.z)
}

/// The full `M⁻¹`.
pub fn minv_matrix(minv: [f64; 4]) -> DMat3 {
    DMat3::from_cols(DVec3::new(minv[0], 0.0, minv[2]), DVec3::Y, DVec3::new(minv[1], 0.0, minv[3]))
}

/// Sutherland–Hodgman against `z ≥ 0`: `polygon_clip(p, true)` of `wgsl/polygon.wgsl`,
/// vertex for vertex. (`polygon::split_at_equator` streams edges rather than vertices; the
/// second transform needs the clipped polygon's vertices.)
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

/// The normalised LTC density `D_M(ω)` for unit `ω` (zero where `M⁻¹ω` is below the
/// horizon): `D_o(M⁻¹ω / |M⁻¹ω|) · det M⁻¹ / |M⁻¹ω|³`.
pub fn ltc_density(minv: [f64; 4], w: DVec3) -> f64 {
    let m = apply_minv(minv, w);
    let det = minv[0] * minv[3] - minv[1] * minv[2];
    let l2 = m.length_squared();
    if m.z <= 0.0 {
        0.0
    } else {
        m.z * det / (PI * l2 * l2)
    }
}

/// `∫_{H+} D_M dω`: the mass of the LTC above the receiver's horizon, as the LTC integral
/// of the four upper octant triangles.
pub fn upper_mass(minv: [f64; 4]) -> f64 {
    let mut total = 0.0;
    for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
        // Counter-clockwise seen from outside.
        let (a, b) = if sx * sy > 0.0 {
            (DVec3::new(sx, 0.0, 0.0), DVec3::new(0.0, sy, 0.0))
        } else {
            (DVec3::new(0.0, sy, 0.0), DVec3::new(sx, 0.0, 0.0))
        };
        let face = [apply_minv(minv, a), apply_minv(minv, b), apply_minv(minv, DVec3::Z)];
        total += clipped_integral(&face, 1.0);
    }
    total
}

/// GGX NDF `D(h)` at `cos θ_h = n_h` (`brdf_ggx_d`).
pub fn ggx_d(n_h: f64, alpha: f64) -> f64 {
    let a2 = alpha * alpha;
    let d = n_h * n_h * (a2 - 1.0) + 1.0;
    a2 / (PI * d * d)
}

/// Smith G1 for GGX (`brdf_smith_g1`), with its clamp of `n·v` at 1e-4.
pub fn smith_g1(n_v: f64, alpha: f64) -> f64 {
    let c = n_v.max(1e-4);
    let a2 = alpha * alpha;
    2.0 * c / (c + (a2 + (1.0 - a2) * c * c).sqrt())
}

/// `f_spec(i, o) cos θ_i` with F = 1, for unit `i`, `o` in the receiver frame; zero below
/// either horizon.
pub fn spec_cos(i: DVec3, o: DVec3, alpha: f64) -> f64 {
    if i.z <= 0.0 || o.z <= 0.0 {
        return 0.0;
    }
    let h = (i + o).normalize();
    ggx_d(h.z.max(0.0), alpha) * smith_g1(i.z, alpha) * smith_g1(o.z, alpha) / (4.0 * o.z)
}

/// Samples a half vector from the distribution of visible normals for view `o` (unit,
/// `o.z > 0`), Heitz 2018 ("Sampling the GGX Distribution of Visible Normals", JCGT 7(4)),
/// from `(u1, u2) ∈ [0, 1)²`. Its density is [`vndf_pdf`].
pub fn sample_vndf(o: DVec3, alpha: f64, u1: f64, u2: f64) -> DVec3 {
    let vh = DVec3::new(alpha * o.x, alpha * o.y, o.z).normalize();
    let lensq = vh.x * vh.x + vh.y * vh.y;
    let t1 = if lensq > 0.0 { DVec3::new(-vh.y, vh.x, 0.0) / lensq.sqrt() } else { DVec3::X };
    let t2 = vh.cross(t1);
    let r = u1.sqrt();
    let phi = 2.0 * PI * u2;
    let p1 = r * phi.cos();
    let mut p2 = r * phi.sin();
    let s = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - s) * (1.0 - p1 * p1).sqrt() + s * p2;
    let nh = p1 * t1 + p2 * t2 + (1.0 - p1 * p1 - p2 * p2).max(0.0).sqrt() * vh;
    DVec3::new(alpha * nh.x, alpha * nh.y, nh.z.max(0.0)).normalize()
}

/// Density (per solid angle of the reflected direction `i = reflect(o, h)`) of
/// [`sample_vndf`]: `G1(o) D(h) / (4 cos θ_o)`, `h = normalize(i + o)` (zero if `h.z ≤ 0`).
pub fn vndf_pdf(i: DVec3, o: DVec3, alpha: f64) -> f64 {
    let h = i + o;
    let len = h.length();
    if h.z.is_nan() || h.z <= 0.0 {
        return 0.0;
    }
    ggx_d(h.z / len, alpha) * smith_g1(o.z, alpha) / (4.0 * o.z)
}

/// `2 (o·h) h − o`.
pub fn reflect(o: DVec3, h: DVec3) -> DVec3 {
    2.0 * o.dot(h) * h - o
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::accuracy::Rng;

    fn view(cos_o: f64, azimuth: f64) -> DVec3 {
        let s = (1.0 - cos_o * cos_o).sqrt();
        DVec3::new(s * azimuth.cos(), s * azimuth.sin(), cos_o)
    }

    fn schlick(f0: DVec3, c: f64) -> DVec3 {
        let m = 1.0 - c.clamp(0.0, 1.0);
        let f90 = (50.0 * (f0.x + f0.y + f0.z) / 3.0).clamp(0.0, 1.0);
        f0 + (DVec3::splat(f90) - f0) * m.powi(5)
    }

    /// `∫_T f_spec F cos dω` over the spherical triangle `tri` (counter-clockwise, in the
    /// receiver frame), by visible-normal sampling on an `n × n` midpoint grid:
    /// `∫ f cos F = E[G1(i) F 1_T(i)]`. Error ~ n^{-3/2} of n1 (the indicator's edge).
    fn brute_force(tri: &[DVec3; 3], o: DVec3, alpha: f64, f0: DVec3, n: usize) -> DVec3 {
        let normals = [tri[0].cross(tri[1]), tri[1].cross(tri[2]), tri[2].cross(tri[0])];
        let mut sum = DVec3::ZERO;
        for a in 0..n {
            for b in 0..n {
                let h = sample_vndf(o, alpha, (a as f64 + 0.5) / n as f64, (b as f64 + 0.5) / n as f64);
                let i = reflect(o, h);
                if i.z > 0.0 && normals.iter().all(|m| m.dot(i) >= 0.0) {
                    sum += smith_g1(i.z, alpha) * schlick(f0, o.dot(h));
                }
            }
        }
        sum / (n * n) as f64
    }

    fn random_triangle(rng: &mut Rng) -> [DVec3; 3] {
        // A centre in the upper hemisphere (some near the horizon), a size up to ~1 rad.
        let z = 1.0 - rng.uniform() * 1.05;
        let phi = 2.0 * PI * rng.uniform();
        let s = (1.0 - z * z).max(0.0).sqrt();
        let centre = DVec3::new(s * phi.cos(), s * phi.sin(), z);
        let size = 0.05 + 0.9 * rng.uniform();
        let (t, b) = crate::math::frame::basis(centre);
        let mut v = [DVec3::ZERO; 3];
        for (k, vk) in v.iter_mut().enumerate() {
            let ang = 2.0 * PI * (k as f64 + 0.3 * rng.uniform()) / 3.0;
            *vk = (centre + size * (1.0 + 0.5 * rng.uniform()) * (ang.cos() * t + ang.sin() * b)).normalize();
        }
        v
    }

    #[test]
    fn embedded_table_is_valid() {
        let t = GgxLtcTable::embedded().unwrap();
        assert_eq!(t.cells.len(), t.alpha_count * t.view_count);
        assert!(GgxLtcTable::from_json(&t.to_json()).unwrap() == t);
        let mut broken = t.clone();
        broken.cells[5].upper *= 1.01;
        assert!(GgxLtcTable::from_json(&broken.to_json()).is_err());
    }

    #[test]
    fn upper_hemisphere_integrates_to_n1() {
        // The four upper octant faces tile the hemisphere; F0 = 1 gives F = 1. At grid
        // points the result is n1 to rounding (the table divides by the lobe's mass above
        // the horizon); between them it is the interpolated n1/u times the interpolated
        // lobe's mass, close to the interpolated n1.
        let t = embedded_table();
        let hemisphere = |alpha: f64, cos_o: f64| {
            let o = view(cos_o, 0.7);
            let mut total = DVec3::ZERO;
            for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
                let face = [DVec3::new(sx, 0.0, 0.0), DVec3::new(0.0, sy, 0.0), DVec3::Z];
                total += polygon_integral(&face, o, alpha, DVec3::ONE);
            }
            assert!((total.x - total.z).abs() < 1e-15 && (total.x - total.y).abs() < 1e-15);
            (total.x - t.lookup(alpha, cos_o).n1).abs() / t.lookup(alpha, cos_o).n1
        };
        for (i, j) in [(0, 0), (0, 31), (10, 20), (20, 31), (31, 5)] {
            let err = hemisphere(t.alpha_at(i), t.cos_at(j));
            assert!(err < 1e-12, "cell ({i}, {j}): relative error {err}");
        }
        let mut rng = Rng::new(3);
        let mut worst = 0.0f64;
        for _ in 0..50 {
            let alpha = (t.sqrt_alpha_min() + (1.0 - t.sqrt_alpha_min()) * rng.uniform()).powi(2);
            let err = hemisphere(alpha, 0.05 + 0.95 * rng.uniform());
            assert!(err < 2e-3, "alpha {alpha}: relative error {err}");
            worst = worst.max(err);
        }
        eprintln!("hemisphere between grid points: max |∫ − n1| / n1 = {worst:.2e}");
    }

    /// A triangle around `centre` (unit), of angular radius about `size`, randomly turned.
    fn triangle_around(rng: &mut Rng, centre: DVec3, size: f64) -> [DVec3; 3] {
        let (t, b) = crate::math::frame::basis(centre);
        let turn = 2.0 * PI * rng.uniform();
        let mut v = [DVec3::ZERO; 3];
        for (k, vk) in v.iter_mut().enumerate() {
            let ang = turn + 2.0 * PI * (k as f64 + 0.3 * rng.uniform()) / 3.0;
            let r = size.tan() * (0.7 + 0.6 * rng.uniform());
            *vk = (centre + r * (ang.cos() * t + ang.sin() * b)).normalize();
        }
        v
    }

    /// Compares with brute force; returns (error / n1, relative error, cell L1).
    fn compare(t: &GgxLtcTable, tri: &[DVec3; 3], o: DVec3, alpha: f64, f0: DVec3) -> (f64, f64, f64) {
        let ltc = polygon_integral(tri, o, alpha, f0);
        // Reversed winding gives the same.
        let rev = [tri[2], tri[1], tri[0]];
        assert!((polygon_integral(&rev, o, alpha, f0) - ltc).abs().max_element() < 1e-14);
        let reference = brute_force(tri, o, alpha, f0, 800);
        let n1 = t.lookup(alpha, o.z).n1;
        let err = (ltc - reference).abs().max_element();
        (err / n1, err / reference.max_element().max(1e-300), cell_l1_near(t, alpha, o.z))
    }

    #[test]
    fn matches_brute_force_on_random_triangles() {
        // The error of any region is at most ½ ∫|D_M − p| (plus the mass leaked below the
        // horizon and the interpolation error): the tolerance is that bound, with the
        // largest L1 of the four cells around (α, θ_o), plus 2e-3 for interpolation and
        // the brute force's own error.
        let t = embedded_table();
        let mut rng = Rng::new(7);
        let (mut worst, mut sum2, mut worst_rel) = (0.0f64, 0.0, 0.0f64);
        let count = 48;
        for case in 0..count {
            let alpha = (t.sqrt_alpha_min() + (1.0 - t.sqrt_alpha_min()) * rng.uniform()).powi(2);
            let cos_o = 0.08 + 0.92 * rng.uniform();
            let o = view(cos_o, 2.0 * PI * rng.uniform());
            // Even cases: anywhere, any size (some across the horizon); odd cases: on the
            // lobe's peak (the mirror direction), on the lobe's scale.
            let tri = if case % 2 == 0 {
                random_triangle(&mut rng)
            } else {
                let mirror = DVec3::new(-o.x, -o.y, o.z);
                let size = (2.0 * alpha * (0.5 + rng.uniform())).min(1.0);
                triangle_around(&mut rng, mirror, size)
            };
            let f0 = if case % 4 < 2 { DVec3::ONE } else { DVec3::new(0.04, 0.5, 0.9) };
            let (err, rel, l1) = compare(t, &tri, o, alpha, f0);
            eprintln!(
                "case {case}: alpha {alpha:.3} cos_o {cos_o:.3} err/n1 {err:.2e} rel {rel:.2e} (cell L1 {l1:.3})"
            );
            assert!(err <= 0.5 * l1 + 2e-3, "case {case}: err/n1 {err} for cell L1 {l1}");
            sum2 += err * err;
            worst = worst.max(err);
            if case % 2 == 1 {
                worst_rel = worst_rel.max(rel);
            }
        }
        eprintln!(
            "random triangles: RMS err/n1 {:.2e}, max {worst:.2e}; on the peak: max relative {worst_rel:.2e}",
            (sum2 / count as f64).sqrt()
        );
    }

    fn cell_l1_near(t: &GgxLtcTable, alpha: f64, cos_o: f64) -> f64 {
        let (i, _, j, _) = t.locate(alpha, cos_o);
        [(i, j), (i, j + 1), (i + 1, j), (i + 1, j + 1)].iter().map(|&(a, b)| t.cell(a, b).l1).fold(0.0, f64::max)
    }

    #[test]
    fn vndf_pdf_integrates_to_one() {
        // Σ over a grid of G1(i) 1(i.z > 0) estimates n1 ≤ 1; the pdf's own total is 1.
        let o = view(0.4, 0.3);
        let alpha = 0.35;
        let n = 300;
        let mut total = 0.0;
        // Integrate the pdf over the sphere in (cos θ, φ).
        for a in 0..n {
            for b in 0..2 * n {
                let z = -1.0 + 2.0 * (a as f64 + 0.5) / n as f64;
                let phi = PI * (b as f64 + 0.5) / n as f64;
                let s = (1.0 - z * z).sqrt();
                let i = DVec3::new(s * phi.cos(), s * phi.sin(), z);
                total += vndf_pdf(i, o, alpha) * (2.0 / n as f64) * (PI / n as f64);
            }
        }
        assert!((total - 1.0).abs() < 2e-3, "{total}");
    }

    #[test]
    fn sampling_agrees_with_direct_quadrature() {
        // The visible-normal sampler (used by the fit's moments and the brute force) against
        // a plain (cos θ, φ) midpoint rule of f_spec cos, for a lobe broad enough for it.
        let t = embedded_table();
        let (i, j) = (20, 12);
        let (alpha, cos_o) = (t.alpha_at(i), t.cos_at(j));
        let o = view(cos_o, 0.0);
        let tri = [
            DVec3::new(-0.5, -0.3, 0.8).normalize(),
            DVec3::new(0.1, -0.2, 1.0).normalize(),
            DVec3::new(-0.3, 0.5, 0.7).normalize(),
        ];
        let normals = [tri[0].cross(tri[1]), tri[1].cross(tri[2]), tri[2].cross(tri[0])];
        let n = 1000;
        let (mut hemi, mut part) = (0.0, 0.0);
        for a in 0..n {
            for b in 0..2 * n {
                let z = (a as f64 + 0.5) / n as f64;
                let phi = PI * (b as f64 + 0.5) / n as f64;
                let s = (1.0 - z * z).sqrt();
                let w = DVec3::new(s * phi.cos(), s * phi.sin(), z);
                let v = spec_cos(w, o, alpha) * (1.0 / n as f64) * (PI / n as f64);
                hemi += v;
                if normals.iter().all(|m| m.dot(w) >= 0.0) {
                    part += v;
                }
            }
        }
        let n1 = t.cell(i, j).n1;
        assert!((hemi - n1).abs() < 1e-5 * n1, "n1: quadrature {hemi} vs table {n1}");
        let sampled = brute_force(&tri, o, alpha, DVec3::ONE, 800).x;
        assert!((sampled - part).abs() < 2e-4 * n1, "triangle: sampled {sampled} vs quadrature {part}");
    }

    #[test]
    fn clipping_matches_wgsl_order_and_degenerate_is_zero() {
        let poly = [DVec3::new(0.0, -0.5, 1.0), DVec3::new(1.0, 0.3, -0.5), DVec3::new(-1.0, 0.3, -0.5)];
        let c = clip_upper(&poly);
        assert_eq!(c.len(), 3);
        assert!(c.iter().all(|v| v.z >= 0.0));
        let flat = [DVec3::X, DVec3::Y, -DVec3::X];
        assert_eq!(polygon_integral(&flat, DVec3::Z, 0.3, DVec3::ONE), DVec3::ZERO);
        let below = [DVec3::new(0.1, 0.0, -1.0), DVec3::new(0.0, 0.1, -1.0), DVec3::new(-0.1, -0.1, -1.0)];
        assert_eq!(polygon_integral(&below, DVec3::Z, 0.3, DVec3::ONE), DVec3::ZERO);
    }
}
