//! The fitted SG→LTC tables (`assets/sg_table.json`, written by `sgltc-fit`) and their
//! lookup, interpolated linearly in `log2 λ`.
//!
//! Format (JSON, one object): `format` = `"sgltc-sg-ltc-table"`, `version` = 1,
//! `log2_lambda_min`, `samples_per_octave`, and `entries`, one per `λ_i = 2^(log2_lambda_min
//! + i / samples_per_octave)`, each with
//! - `lambda`: `λ_i`, for readers;
//! - `paper_a`: the paper's `a(λ)`, `M = diag(a, a, 1)`, normalisation `2π/λ (1 − e^{−2λ})`;
//! - `taylor_u0`, `taylor_w` (5 numbers), `solid_w`, `moment_w`: the `taylor` method,
//!   `I ≈ 2π/λ (1 − e^{−2λ}) · (Σ_k w_k E_k(P) + solid_w Ω(P)/4π + moment_w Z(P)/π)` with
//!   `E_k` the Taylor coefficients of the LTC integral at `u = u0 (1 + t)` (see [`super::ltc`]).
//!
//! What is interpolated is scale-free: `a √λ`, `u0 / λ` and the weights, which tend to
//! constants as λ grows (a sharp SG is a Gaussian in `θ √λ`); beyond the last entry they are
//! held constant, which is the exact self-similar limit; below the first they are clamped.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Number of Taylor lobes in the `taylor` method (orders 0 to 4).
pub const TAYLOR_TERMS: usize = 5;

/// The `format` string every table file carries.
pub const FORMAT: &str = "sgltc-sg-ltc-table";

/// The SG→LTC table as stored in `assets/sg_table.json`; the format is in the module docs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SgTable {
    /// Always [`FORMAT`].
    pub format: String,
    /// Format version; 1 is the only one.
    pub version: u32,
    /// `log2 λ_0`, the base-2 logarithm of the first entry's sharpness.
    pub log2_lambda_min: f64,
    /// Entries per doubling of λ (at least 1).
    pub samples_per_octave: u32,
    /// One entry per `λ_i = 2^(log2_lambda_min + i / samples_per_octave)`, at least 2.
    pub entries: Vec<Entry>,
}

/// The fitted parameters at one `λ_i`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Entry {
    /// `λ_i`, for readers; checked against the grid on load.
    pub lambda: f64,
    /// The paper's `a(λ_i)`, the LTC `M = diag(a, a, 1)`; positive.
    pub paper_a: f64,
    /// The `taylor` method's expansion point `u0` in the LTC parameter `u = 1/a²`; positive.
    pub taylor_u0: f64,
    /// Weights `w_k` of the Taylor lobes `E_k(P)`, orders 0 to 4.
    pub taylor_w: [f64; TAYLOR_TERMS],
    /// Weight of the solid-angle term `Ω(P)/4π`.
    pub solid_w: f64,
    /// Weight of the first-moment term `Z(P)/π`, `Z(P) = ∫_P z dω`.
    pub moment_w: f64,
}

/// Parameters of the `taylor` method at one λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaylorParams {
    /// Expansion point `u0` of the Taylor lobes (`u = u0 (1 + t)`).
    pub u0: f64,
    /// Weights `w_k` of the Taylor lobes `E_k(P)`, orders 0 to 4.
    pub w: [f64; TAYLOR_TERMS],
    /// Weight of the solid-angle term `Ω(P)/4π`.
    pub solid_w: f64,
    /// Weight of the first-moment term `Z(P)/π`.
    pub moment_w: f64,
}

impl TaylorParams {
    /// The method's radial profile, in units of the SG's total, at `cos θ = z`: what it
    /// integrates over a polygon in place of `exp(λ(z − 1)) / (2π/λ (1 − e^{−2λ}))`.
    pub fn density(&self, z: f64) -> f64 {
        let b: [f64; TAYLOR_TERMS] = super::ltc::lobe_series(z, self.u0);
        let lobes: f64 = (0..TAYLOR_TERMS).map(|k| self.w[k] * b[k]).sum();
        lobes + self.solid_w / (4.0 * std::f64::consts::PI) + self.moment_w * z / std::f64::consts::PI
    }
}

/// Why an SG→LTC table could not be loaded.
#[derive(Debug)]
pub enum SgTableError {
    /// The text is not JSON of the table's shape (serde's message).
    Parse(String),
    /// The table parsed but is inconsistent: unknown format or version, under 2 entries, or a bad entry.
    Invalid(String),
}

impl fmt::Display for SgTableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SgTableError::Parse(e) => write!(f, "SG→LTC table is not valid JSON: {e}"),
            SgTableError::Invalid(e) => write!(f, "SG→LTC table is inconsistent: {e}"),
        }
    }
}

impl std::error::Error for SgTableError {}

/// The table compiled into the binary (the browser build has no file system).
pub const EMBEDDED_JSON: &str = include_str!("../../assets/sg_table.json");

impl SgTable {
    /// The table compiled into the binary, [`EMBEDDED_JSON`], parsed and validated.
    pub fn embedded() -> Result<SgTable, SgTableError> {
        Self::from_json(EMBEDDED_JSON)
    }

    /// Parses a table from JSON and validates it (format, version, grid and finite, positive entries).
    pub fn from_json(text: &str) -> Result<SgTable, SgTableError> {
        let t: SgTable = serde_json::from_str(text).map_err(|e| SgTableError::Parse(e.to_string()))?;
        t.validate()?;
        Ok(t)
    }

    /// The table as pretty-printed JSON with a trailing newline, as `sgltc-fit` writes it.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    fn validate(&self) -> Result<(), SgTableError> {
        if self.format != FORMAT || self.version != 1 {
            return Err(SgTableError::Invalid(format!("unknown format {:?} version {}", self.format, self.version)));
        }
        if self.entries.len() < 2 || self.samples_per_octave == 0 {
            return Err(SgTableError::Invalid(format!(
                "needs at least 2 entries (has {}); the fit tool writes it: cargo run --release -p sgltc-fit -- fit",
                self.entries.len()
            )));
        }
        for (i, e) in self.entries.iter().enumerate() {
            let expect = self.lambda_at(i);
            let finite = e.paper_a.is_finite()
                && e.taylor_u0.is_finite()
                && e.taylor_w.iter().all(|w| w.is_finite())
                && e.solid_w.is_finite()
                && e.moment_w.is_finite();
            if !finite || e.paper_a <= 0.0 || e.taylor_u0 <= 0.0 || (e.lambda / expect - 1.0).abs() > 1e-12 {
                return Err(SgTableError::Invalid(format!("entry {i} (lambda {})", e.lambda)));
            }
        }
        Ok(())
    }

    /// `λ_i` of entry `i`.
    pub fn lambda_at(&self, i: usize) -> f64 {
        (self.log2_lambda_min + i as f64 / self.samples_per_octave as f64).exp2()
    }

    /// Entry index and interpolation weight for λ: the shared lookup of `wgsl/sg_table.wgsl`.
    pub fn locate(&self, lambda: f64) -> (usize, f64) {
        let last = (self.entries.len() - 1) as f64;
        let x = ((lambda.log2() - self.log2_lambda_min) * self.samples_per_octave as f64).clamp(0.0, last);
        let i = (x.floor() as usize).min(self.entries.len() - 2);
        (i, x - i as f64)
    }

    /// The paper's `a(λ)`.
    pub fn paper_a(&self, lambda: f64) -> f64 {
        let (i, f) = self.locate(lambda);
        let s = |e: &Entry| e.paper_a * e.lambda.sqrt();
        lerp(s(&self.entries[i]), s(&self.entries[i + 1]), f) / lambda.sqrt()
    }

    /// The `taylor` method's parameters at λ.
    pub fn taylor(&self, lambda: f64) -> TaylorParams {
        let (i, f) = self.locate(lambda);
        let (e0, e1) = (&self.entries[i], &self.entries[i + 1]);
        let w = std::array::from_fn(|k| lerp(e0.taylor_w[k], e1.taylor_w[k], f));
        TaylorParams {
            u0: lerp(e0.taylor_u0 / e0.lambda, e1.taylor_u0 / e1.lambda, f) * lambda,
            w,
            solid_w: lerp(e0.solid_w, e1.solid_w, f),
            moment_w: lerp(e0.moment_w, e1.moment_w, f),
        }
    }
}

fn lerp(a: f64, b: f64, f: f64) -> f64 {
    a + (b - a) * f
}
