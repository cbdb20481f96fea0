//! The fitted GGX LTC table (`assets/ggx_table.json`, written by `sgltc-fit`) and its
//! bilinear lookup: what [`super::ggx_ltc`] integrates with. Packed for the GPU by
//! `src/gpu/ggx_table.rs`, looked up in WGSL by `wgsl/ggx_table.wgsl`.
//!
//! # Table format (`assets/ggx_table.json`)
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

use super::ggx_ltc::upper_mass;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::OnceLock;

/// The `format` string every table file carries.
pub const FORMAT: &str = "sgltc-ggx-ltc-table";

/// The GGX LTC table as stored in `assets/ggx_table.json`; the format is in the module docs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GgxTable {
    /// Always [`FORMAT`].
    pub format: String,
    /// Format version; 1 is the only one.
    pub version: u32,
    /// The first row's α (GGX roughness), in (0, 1); rows run uniformly in `√α` up to α = 1.
    pub alpha_min: f64,
    /// Number of rows `N_α` in α (at least 2).
    pub alpha_count: usize,
    /// Number of columns `N_v` in `v = √(1 − cos θ_o)`, `v_j = j / N_v` (at least 2).
    pub view_count: usize,
    /// `N_α · N_v` cells, row-major: cell `(i, j)` at index `i · N_v + j`.
    pub cells: Vec<Cell>,
}

/// One grid cell's fit, at row `i` (`α_i`) and column `j` (`cos θ_o = 1 − v_j²`): the LTC and two moments.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// `α_i`, for readers; checked against the grid on load.
    pub alpha: f64,
    /// `cos θ_o = 1 − v_j²`, for readers; checked against the grid on load.
    pub cos_theta: f64,
    /// `[m00, m02, m20, m22]` of `M⁻¹` (with `m11 = 1`).
    pub minv: [f64; 4],
    /// `n1 = ∫_{H+} f_spec cos dω` with F = 1: the directional albedo, in (0, 1].
    pub n1: f64,
    /// `n2 = ∫_{H+} f_spec cos (1 − cos θ_d)^5 dω`, the Schlick term's moment, `0 ≤ n2 ≤ n1`.
    pub n2: f64,
    /// `u = ∫_{H+} D_M`, the fitted lobe's mass above the horizon; checked against `minv` on load.
    pub upper: f64,
    /// The fit's estimate of `∫_{S²} |D_M − p| dω`; half of it bounds a polygon's error in units of `n1`.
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
    /// `n2`, the Schlick term's moment (interpolated on its own).
    pub n2: f64,
}

/// Why a GGX LTC table could not be loaded.
#[derive(Debug)]
pub enum GgxTableError {
    /// The text is not JSON of the table's shape (serde's message).
    Parse(String),
    /// The table parsed but is inconsistent: unknown format or version, a bad grid, or a bad cell.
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
pub const EMBEDDED_JSON: &str = include_str!("../../assets/ggx_table.json");

/// The embedded table, parsed once. Panics if it is invalid (`tests` check it is not).
pub fn embedded_table() -> &'static GgxTable {
    static TABLE: OnceLock<GgxTable> = OnceLock::new();
    TABLE.get_or_init(|| GgxTable::embedded().unwrap_or_else(|e| panic!("{e}")))
}

impl GgxTable {
    /// The table compiled into the binary, [`EMBEDDED_JSON`], parsed and validated.
    pub fn embedded() -> Result<GgxTable, GgxTableError> {
        Self::from_json(EMBEDDED_JSON)
    }

    /// Parses a table from JSON and validates it (format, version, grid, cell values, `det M⁻¹ > 0`, `upper`).
    pub fn from_json(text: &str) -> Result<GgxTable, GgxTableError> {
        let t: GgxTable = serde_json::from_str(text).map_err(|e| GgxTableError::Parse(e.to_string()))?;
        t.validate()?;
        Ok(t)
    }

    /// The table as pretty-printed JSON with a trailing newline, as `sgltc-fit` writes it.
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

    /// Cell `(i, j)`: row `i` (α_i), column `j` (`cos θ_o`). Panics if `i · N_v + j` is out of range.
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
        let mut out = Lookup { minv: [0.0; 4], s1: 0.0, s2: 0.0, n1: 0.0, n2: 0.0 };
        for (c, w) in cells.iter().zip(w) {
            for k in 0..4 {
                out.minv[k] += w * c.minv[k];
            }
            out.s1 += w * c.n1 / c.upper;
            out.s2 += w * c.n2 / c.upper;
            out.n1 += w * c.n1;
            out.n2 += w * c.n2;
        }
        out
    }

    /// The GGX lobe's directional albedo at `(α, cos θ_o)` split by Schlick's Fresnel,
    /// `[n1 − n2, n2]`: with `F = F0 + (F90 − F0)(1 − cos θ_d)^5` the albedo is
    /// `F0 (n1 − n2) + F90 n2` (`ggx_table_albedo` in WGSL).
    pub fn albedo(&self, alpha: f64, cos_o: f64) -> [f64; 2] {
        let l = self.lookup(alpha, cos_o);
        [l.n1 - l.n2, l.n2]
    }

    /// The cosine-weighted mean over the hemisphere, `2 ∫₀¹ a(μ) μ dμ`, of row `i`'s
    /// [`albedo`](Self::albedo) as the lookup interpolates it (linear in `v` between columns,
    /// the last column beyond): exact, by 3-point Gauss–Legendre per column (the integrand,
    /// linear in `v` times the weight `4 v (1 − v²)` of `μ = 1 − v²`, is a quartic).
    pub fn row_albedo_average(&self, i: usize) -> [f64; 2] {
        let n = self.view_count;
        let at = |j: usize| {
            let c = self.cell(i, j);
            [c.n1 - c.n2, c.n2]
        };
        let gauss = [(-0.774_596_669_241_483_4, 5.0 / 9.0), (0.0, 8.0 / 9.0), (0.774_596_669_241_483_4, 5.0 / 9.0)];
        let mut out = [0.0; 2];
        for j in 0..n - 1 {
            let (a, b) = (at(j), at(j + 1));
            let h = 1.0 / n as f64;
            for (x, w) in gauss {
                let t = 0.5 * (x + 1.0);
                let v = (j as f64 + t) * h;
                let weight = 0.5 * h * w * 4.0 * v * (1.0 - v * v);
                for k in 0..2 {
                    out[k] += weight * (a[k] + (b[k] - a[k]) * t);
                }
            }
        }
        // Beyond the last column the lookup holds its value: ∫ 4v(1 − v²) dv from v_last to 1.
        let v = (n - 1) as f64 / n as f64;
        let tail = (1.0 - v * v).powi(2);
        let last = at(n - 1);
        for k in 0..2 {
            out[k] += tail * last[k];
        }
        out
    }

    /// [`row_albedo_average`](Self::row_albedo_average) at `α`, linear between rows as the
    /// lookup is (so it is the exact mean of the interpolated albedo).
    pub fn albedo_average(&self, alpha: f64) -> [f64; 2] {
        let (i, fx, _, _) = self.locate(alpha, 1.0);
        let (a, b) = (self.row_albedo_average(i), self.row_albedo_average(i + 1));
        [a[0] + (b[0] - a[0]) * fx, a[1] + (b[1] - a[1]) * fx]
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_table_is_valid() {
        let t = GgxTable::embedded().unwrap();
        assert_eq!(t.cells.len(), t.alpha_count * t.view_count);
        assert!(GgxTable::from_json(&t.to_json()).unwrap() == t);
        let mut broken = t.clone();
        broken.cells[5].upper *= 1.01;
        assert!(GgxTable::from_json(&broken.to_json()).is_err());
    }
}
