//! The fitted ASG→LTC table (`assets/asg_table.json`, written by `sgltc-fit`) and its lookup,
//! bilinear in `log2 λ` and `log2 (μ/λ)`.
//!
//! An ASG (see [`super::asg`]) and an LTC of the form `M = diag(a_x, a_y, 1)` in its frame
//! are both symmetric about the frame's two planes, so one table cell per `(λ, μ/λ)` holds
//! - `paper_ax`, `paper_ay`: the paper's construction one dimension up, one LTC normalised by
//!   the ASG's total, fitted on the pointwise MSE over the hemisphere;
//! - `taylor_ux`, `taylor_uy`, `taylor_w` (5), `cosine_w`: sgltc's `best`, the five Taylor
//!   lobes of the anisotropic LTCs on the line from the clamped cosine `(1, 1)` through
//!   `(ux0, uy0)` in `(u_x, u_y)`, `ux0 = taylor_ux λ`, `uy0 = taylor_uy μ` (see
//!   [`super::ltc::AnisoLine::through_cosine`]), plus a clamped-cosine term
//!   for lobes broad across their tangent, fitted on the worst error over any region:
//!   `I ≈ total · (Σ_k w_k E_k(P) + cosine_w E(P; 1))`;
//! - `l1_half`: that worst region error as the fit estimated it, in units of the total.
//!
//! Format (JSON, one object): `format` = `"sgltc-asg-ltc-table"`, `version` = 1,
//! `log2_lambda_min`, `lambda_per_octave`, `lambda_count`, `log2_ratio_min`, `ratio_count`
//! (ratios `2^(log2_ratio_min (1 − j/(ratio_count − 1)))`, the last exactly 1), and `cells`,
//! `lambda_count × ratio_count` of them, λ-major.
//!
//! What is interpolated is scale-free (`a_x √λ`, `a_y √μ`, `ux0/λ`, `uy0/μ`, the weights), and
//! tends to the isotropic table's sharp limit as both sharpnesses grow; outside the grid the
//! lookup is clamped to its edge.

use super::sg_table::TAYLOR_TERMS;
use serde::{Deserialize, Serialize};

/// The `format` string every table file carries.
pub const FORMAT: &str = "sgltc-asg-ltc-table";

/// The ASG→LTC table as stored in `assets/asg_table.json`; the format is in the module docs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AsgTable {
    /// Always [`FORMAT`].
    pub format: String,
    /// Format version; 1 is the only one.
    pub version: u32,
    /// `log2 λ_0`, the first row's (larger) sharpness.
    pub log2_lambda_min: f64,
    /// Rows per doubling of λ (at least 1).
    pub lambda_per_octave: u32,
    /// Rows (at least 2).
    pub lambda_count: usize,
    /// `log2` of the smallest ratio μ/λ (negative).
    pub log2_ratio_min: f64,
    /// Columns (at least 2); the last is μ = λ.
    pub ratio_count: usize,
    /// `lambda_count × ratio_count` cells, λ-major.
    pub cells: Vec<AsgCell>,
}

/// The fitted parameters at one `(λ_i, μ_j/λ_i)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AsgCell {
    /// `λ_i`, for readers; checked against the grid on load.
    pub lambda: f64,
    /// `μ_j`, for readers; checked against the grid on load.
    pub mu: f64,
    /// The paper-form LTC `diag(a_x, a_y, 1)`: `a_x`.
    pub paper_ax: f64,
    /// … and `a_y`.
    pub paper_ay: f64,
    /// `ux0 / λ` of the Taylor lobes.
    pub taylor_ux: f64,
    /// `uy0 / μ` of the Taylor lobes.
    pub taylor_uy: f64,
    /// Weights of the Taylor lobes `E_k(P)`, orders 0 to 4.
    pub taylor_w: [f64; TAYLOR_TERMS],
    /// Weight of the clamped-cosine term `E(P; 1)` (zero for lobes sharp in both directions).
    pub cosine_w: f64,
    /// The fit's estimate of the worst region error, `½ ∫ |e| dω`, in units of the total.
    pub l1_half: f64,
}

/// The paper-form LTC at one lobe: `M = diag(ax, ay, 1)` in the lobe's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperLtc {
    /// `a_x`, along the tangent.
    pub ax: f64,
    /// `a_y`, across it.
    pub ay: f64,
}

/// The `best` method's parameters at one lobe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AsgTaylorParams {
    /// `u_x` of the expansion point.
    pub ux0: f64,
    /// `u_y` of the expansion point.
    pub uy0: f64,
    /// Weights of the Taylor lobes, orders 0 to 4.
    pub w: [f64; TAYLOR_TERMS],
    /// Weight of the clamped-cosine term.
    pub cosine_w: f64,
}

impl AsgTaylorParams {
    /// The line of LTCs whose Taylor lobes the method mixes: from the clamped cosine through
    /// `(ux0, uy0)`.
    pub fn line(&self) -> super::ltc::AnisoLine {
        super::ltc::AnisoLine::through_cosine(self.ux0, self.uy0)
    }

    /// The model's density, in units of the ASG's total, at the local unit direction `v`:
    /// what it integrates over a polygon in place of `A(v) / total`.
    pub fn density(&self, v: glam::DVec3) -> f64 {
        let b: [f64; TAYLOR_TERMS] = super::ltc::lobe_series_aniso(v, &self.line());
        let lobes: f64 = (0..TAYLOR_TERMS).map(|k| self.w[k] * b[k]).sum();
        lobes + self.cosine_w * v.z.max(0.0) / std::f64::consts::PI
    }
}

/// Why an ASG→LTC table could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum AsgTableError {
    /// The text is not JSON of the table's shape (serde's message).
    #[error("ASG→LTC table is not valid JSON: {0}")]
    Parse(String),
    /// The table parsed but is inconsistent.
    #[error("ASG→LTC table is inconsistent: {0}")]
    Invalid(String),
}

/// The table compiled into the binary (the browser build has no file system).
pub const EMBEDDED_JSON: &str = include_str!("../../assets/asg_table.json");

impl AsgTable {
    /// The table compiled into the binary, [`EMBEDDED_JSON`], parsed and validated.
    pub fn embedded() -> Result<AsgTable, AsgTableError> {
        Self::from_json(EMBEDDED_JSON)
    }

    /// Parses a table from JSON and validates it (format, version, grid, finite positive entries).
    pub fn from_json(text: &str) -> Result<AsgTable, AsgTableError> {
        let t: AsgTable = serde_json::from_str(text).map_err(|e| AsgTableError::Parse(e.to_string()))?;
        t.validate()?;
        Ok(t)
    }

    /// The table as pretty-printed JSON with a trailing newline, as `sgltc-fit` writes it.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    fn validate(&self) -> Result<(), AsgTableError> {
        let invalid = |m: String| Err(AsgTableError::Invalid(m));
        if self.format != FORMAT || self.version != 1 {
            return invalid(format!("unknown format {:?} version {}", self.format, self.version));
        }
        if self.lambda_count < 2
            || self.ratio_count < 2
            || self.lambda_per_octave == 0
            || !(self.log2_ratio_min.is_finite() && self.log2_ratio_min < 0.0)
            || !self.log2_lambda_min.is_finite()
            || self.lambda_count.checked_mul(self.ratio_count) != Some(self.cells.len())
        {
            return invalid(format!(
                "a grid of {} × {} needs that many cells (has {}) and a ratio range below 1; the fit tool writes \
                 it: cargo run --release -p sgltc-fit -- fit",
                self.lambda_count,
                self.ratio_count,
                self.cells.len()
            ));
        }
        for (k, c) in self.cells.iter().enumerate() {
            let (i, j) = (k / self.ratio_count, k % self.ratio_count);
            let (lambda, mu) = (self.lambda_at(i), self.lambda_at(i) * self.ratio_at(j));
            let positive = [c.paper_ax, c.paper_ay, c.taylor_ux, c.taylor_uy].iter().all(|v| v.is_finite() && *v > 0.0);
            let finite = c.taylor_w.iter().chain([&c.cosine_w, &c.l1_half]).all(|v| v.is_finite());
            let on_grid = (c.lambda / lambda - 1.0).abs() <= 1e-12 && (c.mu / mu - 1.0).abs() <= 1e-12;
            if !positive || !finite || !on_grid {
                return invalid(format!("cell {k} (lambda {}, mu {})", c.lambda, c.mu));
            }
        }
        Ok(())
    }

    /// `λ_i` of row `i`.
    pub fn lambda_at(&self, i: usize) -> f64 {
        (self.log2_lambda_min + i as f64 / self.lambda_per_octave as f64).exp2()
    }

    /// `μ_j / λ` of column `j` (exactly 1 for the last).
    pub fn ratio_at(&self, j: usize) -> f64 {
        let last = (self.ratio_count - 1) as f64;
        (self.log2_ratio_min * (1.0 - j as f64 / last)).exp2()
    }

    /// The cell at row `i`, column `j`.
    pub fn cell(&self, i: usize, j: usize) -> &AsgCell {
        &self.cells[i * self.ratio_count + j]
    }

    /// Row, column and their interpolation weights for a lobe: the shared lookup of
    /// `wgsl/asg_table.wgsl`.
    pub fn locate(&self, lambda: f64, mu: f64) -> ((usize, f64), (usize, f64)) {
        let axis = |x: f64, count: usize| {
            let x = x.clamp(0.0, (count - 1) as f64);
            let i = (x.floor() as usize).min(count - 2);
            (i, x - i as f64)
        };
        let row = (lambda.log2() - self.log2_lambda_min) * self.lambda_per_octave as f64;
        let ratio = (mu / lambda).log2();
        let col = (1.0 - ratio / self.log2_ratio_min) * (self.ratio_count - 1) as f64;
        (axis(row, self.lambda_count), axis(col, self.ratio_count))
    }

    /// The bilinear interpolation of `f` over the four cells around `(λ, μ)`.
    fn interpolate<const K: usize>(&self, lambda: f64, mu: f64, f: impl Fn(&AsgCell) -> [f64; K]) -> [f64; K] {
        let ((i, fi), (j, fj)) = self.locate(lambda, mu);
        let corner = |di: usize, dj: usize| f(self.cell(i + di, j + dj));
        let (c00, c01, c10, c11) = (corner(0, 0), corner(0, 1), corner(1, 0), corner(1, 1));
        std::array::from_fn(|k| {
            let lo = c00[k] + (c01[k] - c00[k]) * fj;
            let hi = c10[k] + (c11[k] - c10[k]) * fj;
            lo + (hi - lo) * fi
        })
    }

    /// The paper-form LTC for a lobe `(λ, μ)`, `λ ≥ μ`.
    pub fn paper(&self, lambda: f64, mu: f64) -> PaperLtc {
        let [sx, sy] = self.interpolate(lambda, mu, |c| [c.paper_ax * c.lambda.sqrt(), c.paper_ay * c.mu.sqrt()]);
        PaperLtc { ax: sx / lambda.sqrt(), ay: sy / mu.sqrt() }
    }

    /// The `best` method's parameters for a lobe `(λ, μ)`, `λ ≥ μ`.
    pub fn taylor(&self, lambda: f64, mu: f64) -> AsgTaylorParams {
        let v: [f64; 8] = self.interpolate(lambda, mu, |c| {
            let w = c.taylor_w;
            [c.taylor_ux, c.taylor_uy, w[0], w[1], w[2], w[3], w[4], c.cosine_w]
        });
        AsgTaylorParams { ux0: v[0] * lambda, uy0: v[1] * mu, w: [v[2], v[3], v[4], v[5], v[6]], cosine_w: v[7] }
    }
}
