//! The GGX LTC table (`assets/ggx_table.json`, format in `sgltc::math::ggx_ltc`): per
//! cell `(α, θ_o)` an LTC `D_M` fitted to the normalised lobe `p(ω) = f_spec(ω, o) cos θ_ω / n1`
//! of the project's GGX BRDF (Smith G1 separable, Fresnel factored out), after Heitz et al.
//! 2016, but fitted here from scratch.
//!
//! **Parameterisation.** `M = R_y(φ) · [[a, 0, b], [0, c, 0], [0, 0, 1]]` with `a, c > 0`:
//! the QR form of every matrix that keeps the xz-plane (the isotropic lobe with `o` in that
//! plane is symmetric under `y → −y`) up to scale, so it is as general as the 4-number
//! `M⁻¹ = [[m00, 0, m02], [0, 1, 0], [m20, 0, m22]]`, but unlike normalising `m22 = 1` it stays
//! well-conditioned when the lobe tilts towards the horizon (`m22 → 0` at grazing views).
//! `φ` is the tilt of the lobe's frame (Heitz's "average direction" frame, here fitted
//! rather than fixed), `a, c` its widths and `b` the skew. Fitted as `(φ, ln a, b, ln c)`.
//! At normal incidence the lobe is rotationally symmetric, and only `a = c` is fitted.
//!
//! **Objective.** `∫_{S²} |D_M − p| dω`: for an error of total ≈ 0 half of it bounds the
//! error of the integral over every region (every polygon) at once — what rendering needs,
//! as for the SG fits. It is estimated by multiple importance sampling with a fixed set of
//! stratified random numbers (the same in every cell): `N` samples from `D_M` (cosine
//! samples mapped by `M`, so they move with `M`) and `N` from the GGX distribution of visible
//! normals (fixed per cell), balance heuristic, `(1/N) Σ |D_M − p| / (D_M + q)` with `q` the
//! visible-normal density of the reflected direction. (`q` is the true density of those
//! samples; using `p` in its place would bias the estimate, because `q ≠ p`: they differ by
//! `G1(i) / n1` and `q` puts mass below the horizon.)
//!
//! **Search.** Nelder–Mead (deterministic, [`nelder_mead`]) with one restart, each cell
//! started from its neighbour's solution: the normal-incidence column from rough to smooth
//! (α = 1 first, from `M = I`), then each row from normal incidence to grazing. The rows are
//! independent once the first column is known, so they run on worker threads; the result
//! does not depend on the number of threads.
//!
//! **Moments.** `n1 = E_q[G1(i) 1(i_z > 0)]` and `n2 = E_q[G1(i) 1(i_z > 0) (1 − o·h)^5]`
//! (since `f_spec cos / q = G1(i)`), by the midpoint rule on a `MOMENT_GRID²` grid of the
//! visible-normal sampler's unit square: the integrand is continuous (G1 vanishes at the
//! horizon), so this is far more accurate than Monte Carlo.

use sgltc::accuracy::Rng;
use sgltc::math::brdf::{self, sample_vndf, smith_g1};
use sgltc::math::ggx_ltc::{ltc_density, minv_matrix, upper_mass, DVec3};
use sgltc::math::ggx_table::{alpha_grid, cos_grid, Cell, GgxTable, FORMAT};
use std::f64::consts::PI;
use std::sync::atomic::{AtomicUsize, Ordering};

pub const ALPHA_MIN: f64 = 0.02;
pub const ALPHA_COUNT: usize = 32;
pub const VIEW_COUNT: usize = 32;
/// Fit samples per strategy: `FIT_STRATA²` jittered strata.
pub const FIT_STRATA: usize = 24;
/// Midpoint grid for `n1`, `n2`: `MOMENT_GRID²` nodes.
pub const MOMENT_GRID: usize = 256;
const FIT_SEED: u64 = 0x6767_785f_6c74_6301;
const MAX_EVALS: usize = 500;

/// `M = R_y(φ) · [[a, 0, b], [0, c, 0], [0, 0, 1]]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    pub phi: f64,
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

impl Params {
    pub const IDENTITY: Params = Params { phi: 0.0, a: 1.0, b: 0.0, c: 1.0 };

    /// `M⁻¹ = U⁻¹ R_y(−φ)`, scaled by `c` so that `m11 = 1`: `[m00, m02, m20, m22]`.
    pub fn minv(&self) -> [f64; 4] {
        let (s, co) = self.phi.sin_cos();
        let k = self.c / self.a;
        [k * (co - self.b * s), -k * (s + self.b * co), self.c * s, self.c * co]
    }

    fn to_x(self) -> [f64; 4] {
        [self.phi, self.a.ln(), self.b, self.c.ln()]
    }

    fn from_x(x: &[f64]) -> Params {
        if x.len() == 1 {
            Params { phi: 0.0, a: x[0].exp(), b: 0.0, c: x[0].exp() }
        } else {
            Params { phi: x[0], a: x[1].exp(), b: x[2], c: x[3].exp() }
        }
    }
}

/// `n × n` jittered strata of the unit square.
pub fn stratified(n: usize, seed: u64) -> Vec<(f64, f64)> {
    let mut rng = Rng::new(seed);
    let mut out = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            let u1 = (i as f64 + rng.uniform()) / n as f64;
            let u2 = (j as f64 + rng.uniform()) / n as f64;
            out.push((u1, u2));
        }
    }
    out
}

/// The fixed random numbers of the fit (or of an independent check, with another seed).
pub struct Samples {
    /// Cosine-distributed directions `ω_c` (mapped by `M` to sample `D_M`).
    cosine: Vec<DVec3>,
    /// Unit-square points for the visible-normal sampler.
    vndf: Vec<(f64, f64)>,
}

impl Samples {
    pub fn new(strata: usize, seed: u64) -> Samples {
        let cosine = stratified(strata, seed)
            .into_iter()
            .map(|(u1, u2)| {
                let r = u1.sqrt();
                let phi = 2.0 * PI * u2;
                DVec3::new(r * phi.cos(), r * phi.sin(), (1.0 - u1).max(0.0).sqrt())
            })
            .collect();
        Samples { cosine, vndf: stratified(strata, seed ^ 0xA5A5_5A5A_0F0F_F0F0) }
    }

    pub fn cosine(&self) -> &[DVec3] {
        &self.cosine
    }
}

/// The lobe `p` of one cell, and the precomputed visible-normal samples.
pub struct Lobe {
    pub alpha: f64,
    pub o: DVec3,
    pub n1: f64,
    pub n2: f64,
    g1o: f64,
    /// `(ω, p(ω), q(ω))` for the fixed visible-normal samples.
    vndf: Vec<(DVec3, f64, f64)>,
}

impl Lobe {
    pub fn new(alpha: f64, cos_o: f64) -> Lobe {
        let o = DVec3::new((1.0 - cos_o * cos_o).max(0.0).sqrt(), 0.0, cos_o);
        let (n1, n2) = moments(alpha, o, MOMENT_GRID);
        Lobe { alpha, o, n1, n2, g1o: smith_g1(o.z, alpha), vndf: Vec::new() }
    }

    /// Draws the fixed visible-normal samples of `samples` for this lobe.
    pub fn with_samples(mut self, samples: &Samples) -> Lobe {
        self.vndf = samples
            .vndf
            .iter()
            .filter_map(|&(u1, u2)| {
                let w = brdf::reflect(self.o, sample_vndf(self.o, self.alpha, u1, u2));
                let (p, q) = self.p_q(w);
                (q > 0.0).then_some((w, p, q))
            })
            .collect();
        self
    }

    /// `p(ω)` and the visible-normal density `q(ω)` for unit `ω`.
    fn p_q(&self, w: DVec3) -> (f64, f64) {
        let h = w + self.o;
        let len = h.length();
        if h.z.is_nan() || h.z <= 0.0 {
            return (0.0, 0.0);
        }
        let q = brdf::ggx_d(h.z / len, self.alpha) * self.g1o / (4.0 * self.o.z);
        let p = if w.z > 0.0 { q * smith_g1(w.z, self.alpha) / self.n1 } else { 0.0 };
        (p, q)
    }

    /// The MIS estimate of `∫ |D_M − p| dω` for the LTC with inverse `minv`, from the
    /// cosine samples `cosine` (mapped by `M`) and the visible-normal samples fixed by
    /// [`Lobe::with_samples`] (their counts must agree).
    pub fn l1(&self, minv: [f64; 4], cosine: &[DVec3]) -> f64 {
        let m = minv_matrix(minv).inverse();
        let mut sum = 0.0;
        for &wc in cosine {
            let w = (m * wc).normalize();
            let dm = ltc_density(minv, w);
            let (p, q) = self.p_q(w);
            sum += (dm - p).abs() / (dm + q);
        }
        for &(w, p, q) in &self.vndf {
            let dm = ltc_density(minv, w);
            sum += (dm - p).abs() / (dm + q);
        }
        sum / cosine.len() as f64
    }
}

/// `(n1, n2)` by the midpoint rule on `n × n` nodes of the visible-normal sampler.
pub fn moments(alpha: f64, o: DVec3, n: usize) -> (f64, f64) {
    let (mut n1, mut n2) = (0.0, 0.0);
    for a in 0..n {
        for b in 0..n {
            let h = sample_vndf(o, alpha, (a as f64 + 0.5) / n as f64, (b as f64 + 0.5) / n as f64);
            let i = brdf::reflect(o, h);
            if i.z > 0.0 {
                let g1 = smith_g1(i.z, alpha);
                let m = 1.0 - o.dot(h).clamp(0.0, 1.0);
                n1 += g1;
                n2 += g1 * (m * m) * (m * m) * m;
            }
        }
    }
    let nn = (n * n) as f64;
    (n1 / nn, n2 / nn)
}

/// Nelder–Mead minimisation of `f` from `x0` with initial simplex steps `step`
/// (standard coefficients 1, 2, ½, ½; ties keep their order, so it is deterministic).
/// Stops after `max_evals` evaluations or when the simplex's values agree to `ftol`
/// (relative). Returns the best point and its value.
pub fn nelder_mead(
    f: impl Fn(&[f64]) -> f64,
    x0: &[f64],
    step: &[f64],
    max_evals: usize,
    ftol: f64,
) -> (Vec<f64>, f64) {
    let n = x0.len();
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(n + 1);
    simplex.push((x0.to_vec(), f(x0)));
    for k in 0..n {
        let mut x = x0.to_vec();
        x[k] += step[k];
        let v = f(&x);
        simplex.push((x, v));
    }
    let mut evals = n + 1;
    let lerp = |a: &[f64], b: &[f64], t: f64| -> Vec<f64> { a.iter().zip(b).map(|(a, b)| a + t * (b - a)).collect() };
    while evals < max_evals {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let (best, worst) = (simplex[0].1, simplex[n].1);
        if worst - best <= ftol * best.abs().max(1e-300) {
            break;
        }
        let mut centroid = vec![0.0; n];
        for (x, _) in &simplex[..n] {
            for k in 0..n {
                centroid[k] += x[k] / n as f64;
            }
        }
        let xw = simplex[n].0.clone();
        let xr = lerp(&centroid, &xw, -1.0);
        let fr = f(&xr);
        evals += 1;
        if fr < best {
            let xe = lerp(&centroid, &xw, -2.0);
            let fe = f(&xe);
            evals += 1;
            simplex[n] = if fe < fr { (xe, fe) } else { (xr, fr) };
        } else if fr < simplex[n - 1].1 {
            simplex[n] = (xr, fr);
        } else {
            let (xc, fc) = if fr < worst {
                let xc = lerp(&centroid, &xr, 0.5);
                let fc = f(&xc);
                (xc, fc)
            } else {
                let xc = lerp(&centroid, &xw, 0.5);
                let fc = f(&xc);
                (xc, fc)
            };
            evals += 1;
            if fc < fr.min(worst) {
                simplex[n] = (xc, fc);
            } else {
                let x0 = simplex[0].0.clone();
                for s in simplex.iter_mut().skip(1) {
                    s.0 = lerp(&x0, &s.0, 0.5);
                    s.1 = f(&s.0);
                }
                evals += n;
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    let (x, v) = simplex.swap_remove(0);
    (x, v)
}

/// Fits one cell from `start`; `symmetric` fits `a = c` only (normal incidence).
pub fn fit_cell(lobe: &Lobe, samples: &Samples, start: Params, symmetric: bool) -> (Params, f64) {
    let objective = |x: &[f64]| lobe.l1(Params::from_x(x).minv(), &samples.cosine);
    let width = start.a.min(start.c);
    let mut x: Vec<f64> = if symmetric { vec![start.a.ln()] } else { start.to_x().to_vec() };
    let step: Vec<f64> = if symmetric { vec![0.1] } else { vec![(0.5 * width).min(0.1), 0.1, 0.5 * width, 0.1] };
    let mut value = f64::INFINITY;
    // One restart from the optimum with a fresh simplex guards against a collapsed one.
    for _ in 0..2 {
        let (xn, vn) = nelder_mead(objective, &x, &step, MAX_EVALS, 1e-7);
        if vn < value {
            x = xn;
            value = vn;
        }
    }
    (Params::from_x(&x), value)
}

fn cell(lobe: &Lobe, p: Params, l1: f64) -> Cell {
    let minv = p.minv();
    Cell { alpha: lobe.alpha, cos_theta: lobe.o.z, minv, n1: lobe.n1, n2: lobe.n2, upper: upper_mass(minv), l1 }
}

/// Fits every cell. Deterministic: the same bits on every run, for any thread count.
/// `progress(rows_done, rows)` is called on the calling thread.
pub fn fit_table(mut progress: impl FnMut(usize, usize)) -> GgxTable {
    let samples = Samples::new(FIT_STRATA, FIT_SEED);
    // Normal incidence, rough to smooth.
    let mut first = vec![Params::IDENTITY; ALPHA_COUNT];
    let mut start = Params::IDENTITY;
    for i in (0..ALPHA_COUNT).rev() {
        let lobe = Lobe::new(alpha_grid(ALPHA_MIN, ALPHA_COUNT, i), cos_grid(VIEW_COUNT, 0)).with_samples(&samples);
        start = fit_cell(&lobe, &samples, start, true).0;
        first[i] = start;
    }
    let next_row = AtomicUsize::new(0);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).clamp(1, 8);
    let mut rows: Vec<Option<Vec<Cell>>> = vec![None; ALPHA_COUNT];
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::channel();
        for _ in 0..threads {
            let tx = tx.clone();
            let (next_row, first, samples) = (&next_row, &first, &samples);
            scope.spawn(move || loop {
                let i = next_row.fetch_add(1, Ordering::Relaxed);
                if i >= ALPHA_COUNT {
                    break;
                }
                let _ = tx.send((i, fit_row(i, first[i], samples)));
            });
        }
        drop(tx);
        for (done, (i, row)) in rx.iter().enumerate() {
            rows[i] = Some(row);
            progress(done + 1, ALPHA_COUNT);
        }
    });
    GgxTable {
        format: FORMAT.to_string(),
        version: 1,
        alpha_min: ALPHA_MIN,
        alpha_count: ALPHA_COUNT,
        view_count: VIEW_COUNT,
        cells: rows.into_iter().flat_map(|r| r.expect("every row was fitted")).collect(),
    }
}

/// Row `i`: normal incidence (already fitted as `start`) to grazing.
fn fit_row(i: usize, start: Params, samples: &Samples) -> Vec<Cell> {
    let alpha = alpha_grid(ALPHA_MIN, ALPHA_COUNT, i);
    let mut out = Vec::with_capacity(VIEW_COUNT);
    let mut p = start;
    for j in 0..VIEW_COUNT {
        let lobe = Lobe::new(alpha, cos_grid(VIEW_COUNT, j)).with_samples(samples);
        let l1 = if j == 0 {
            lobe.l1(p.minv(), &samples.cosine)
        } else {
            let (q, v) = fit_cell(&lobe, samples, p, false);
            p = q;
            v
        };
        out.push(cell(&lobe, p, l1));
    }
    out
}

/// Accuracy figures of a table, with random numbers independent of the fit's.
pub struct Accuracy {
    /// `∫|D_M − p|` per cell (row-major), re-estimated with `strata²` fresh samples per
    /// strategy.
    pub l1: Vec<f64>,
    /// `1 − ∫_{H+} D_M` per cell: the fitted lobe's mass below the receiver's horizon.
    pub leak: Vec<f64>,
}

pub fn accuracy(table: &GgxTable, strata: usize) -> Accuracy {
    let samples = Samples::new(strata, FIT_SEED ^ 0x1234_5678_9ABC_DEF0);
    let l1 = table
        .cells
        .iter()
        .map(|c| Lobe::new(c.alpha, c.cos_theta).with_samples(&samples).l1(c.minv, &samples.cosine))
        .collect();
    let leak = table.cells.iter().map(|c| 1.0 - c.upper).collect();
    Accuracy { l1, leak }
}

/// The heatmap of `∫|D_M − p|` over the grid (rows: α from `alpha_min` at the top to 1;
/// columns: `v = √(1 − cos θ_o)`).
pub fn l1_figure(table: &GgxTable, l1: &[f64]) -> Result<image::RgbImage, String> {
    use sgltc::plot::{Colormap, Heatmap};
    Heatmap::new(l1, table.view_count, table.alpha_count)
        .map(|h| {
            h.colormap(Colormap::Viridis)
                .title("GGX LTC L1 per cell: rows sqrt(alpha) .14..1 down, cols v 0..1")
                .upscale(12)
                .render()
        })
        .map_err(|e| e.to_string())
}
