//! The ASG→LTC fits (`assets/asg_table.json`): per `(λ, μ/λ)`, the paper-form LTC
//! `diag(a_x, a_y, 1)` and sgltc's `best`, five anisotropic Taylor lobes plus a clamped-cosine
//! term.
//!
//! Both lobe families and the ASG are symmetric about the frame's `xz` and `yz` planes, so
//! every fit works on one quadrant of the upper hemisphere (neither has mass below it), on
//! the tensor grid `v = (sin α, cos α sin β, cos α cos β)`, `dω = cos α dα dβ`, whose α nodes
//! are dense on the lobe's scale `1/√λ` along the tangent and β nodes on `1/√μ` across it.
//!
//! - paper form: the pointwise MSE of `total · D − A` over `(θ, φ)` uniform on the
//!   hemisphere, the paper's metric with azimuth added;
//! - `best`: as for SGs (`taylor`), the L1 norm of the density error, whose half bounds the
//!   error over every region of the sphere, with the total held exact; five Taylor lobes
//!   along the line of LTCs from the clamped cosine through `(ux0, uy0)`, and below
//!   [`BROAD_MU`] the clamped cosine; weights by iteratively reweighted least squares,
//!   `(ux0/λ, uy0/μ)` by scans and alternating golden sections.
//!
//! The objective has many minima, and cells fitted apart land in different ones, whose
//! parameters do not interpolate; so the fit is a continuation. The most anisotropic column
//! is fitted from the sharpest lobe down, each cell starting from its neighbour's optimum;
//! then each row, from that column towards the isotropic one. Rows are independent given the
//! first column, so the refit test can refit that column and a few rows alone.

use crate::lsq;
use glam::DVec3;
use sgltc::math::asg::Asg;
use sgltc::math::asg_table::{AsgCell, AsgTable, AsgTaylorParams, FORMAT};
use sgltc::math::ltc::{lobe_series_aniso, AnisoLine};
use sgltc::math::sg_table::TAYLOR_TERMS;
use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::atomic::{AtomicUsize, Ordering};

/// λ from 2^-1 to 2^14, two rows per octave.
pub const LOG2_LAMBDA_MIN: f64 = -1.0;
pub const LAMBDA_PER_OCTAVE: u32 = 2;
pub const LAMBDA_COUNT: usize = 31;
/// μ/λ from 1/20 to 1.
pub const LOG2_RATIO_MIN: f64 = -4.321928094887363; // log2(0.05)
pub const RATIO_COUNT: usize = 9;

/// Below this μ the clamped-cosine term is fitted; above it the lobe's mass at the horizon
/// (`≤ e^{−8}` of the peak across the tangent) is left to the lobes, and the term is zero,
/// which lets shaders skip it.
pub const BROAD_MU: f64 = 8.0;

const IRLS_ITERATIONS: usize = 30;
const FIT_DENSITY: usize = 20;
/// The report's nodes: three times as dense, so its error estimate is independent of the fit's.
pub const REPORT_DENSITY: usize = 60;

/// Quadrature nodes on one quadrant of the upper hemisphere, weights multiplied by four (the
/// whole hemisphere, by symmetry).
pub struct Nodes {
    pub v: Vec<DVec3>,
    pub weight: Vec<f64>,
}

impl Nodes {
    pub fn for_lobe(lambda: f64, mu: f64, density: usize) -> Nodes {
        let alpha = graded(lambda, density);
        let beta = graded(mu, density);
        let mut nodes = Nodes { v: Vec::new(), weight: Vec::new() };
        for &(a, wa) in &alpha {
            let (sa, ca) = a.sin_cos();
            for &(b, wb) in &beta {
                let (sb, cb) = b.sin_cos();
                nodes.v.push(DVec3::new(sa, ca * sb, ca * cb));
                nodes.weight.push(4.0 * ca * wa * wb);
            }
        }
        nodes
    }
}

/// Midpoint nodes on `[0, π/2]`, `3 density` of them within `8/√k` of zero (where
/// `exp(−k x²)` lives) and `density` beyond.
fn graded(k: f64, density: usize) -> Vec<(f64, f64)> {
    let core = (8.0 / k.sqrt()).min(FRAC_PI_2);
    let mut segments = vec![(0.0, core, 3 * density)];
    if core < FRAC_PI_2 {
        segments.push((core, FRAC_PI_2, density));
    }
    let mut out = Vec::new();
    for (lo, hi, n) in segments {
        let h = (hi - lo) / n as f64;
        out.extend((0..n).map(|i| (lo + (i as f64 + 0.5) * h, h)));
    }
    out
}

/// The lobe `(λ, μ)` in its own frame.
pub fn lobe(lambda: f64, mu: f64) -> Asg {
    Asg::new(DVec3::Z, DVec3::X, lambda, mu).expect("the grid's lobes are valid")
}

// ---------------------------------------------------------------------------------------
// The paper form.

const PAPER_THETA: usize = 64;
const PAPER_PHI: usize = 32;

/// The paper's MSE, `mean_{θ, φ} (total · D_{a_x, a_y} − A)²` over `[0, π/2] × [0, π/2]`.
pub fn paper_mse(asg: &Asg, total: f64, ax: f64, ay: f64) -> f64 {
    let line = AnisoLine::at(1.0 / (ax * ax), 1.0 / (ay * ay));
    let mut sum = 0.0;
    for i in 0..PAPER_THETA {
        let (st, ct) = ((i as f64 + 0.5) / PAPER_THETA as f64 * FRAC_PI_2).sin_cos();
        for j in 0..PAPER_PHI {
            let (sp, cp) = ((j as f64 + 0.5) / PAPER_PHI as f64 * FRAC_PI_2).sin_cos();
            let v = DVec3::new(st * cp, st * sp, ct);
            let d = total * lobe_series_aniso::<1>(v, &line)[0] - asg.eval(v);
            sum += d * d;
        }
    }
    sum / (PAPER_THETA * PAPER_PHI) as f64
}

/// The paper-form fit in `g = ln √(a_x a_y)` and `d = ln √(a_x/a_y)` (the MSE's valley runs
/// along `d`, and at μ = λ it is symmetric in `d`, so the fit finds `a_x = a_y` there): a scan
/// around `a_x = √(1/λ)`, `a_y = √(1/μ)`, then alternating golden sections.
pub fn paper_fit(lambda: f64, mu: f64) -> (f64, f64) {
    let asg = lobe(lambda, mu);
    let total = asg.total();
    let f = |g: f64, d: f64| paper_mse(&asg, total, (g + d).exp(), (g - d).exp());
    let (lx, ly) = ((1.0 / lambda).sqrt().ln(), (1.0 / mu).sqrt().ln());
    let (cg, cd) = (0.5 * (lx + ly), 0.5 * (lx - ly));
    let (mut bg, mut bd) = (cg, cd);
    let mut best = f(bg, bd);
    for i in 0..=16 {
        for j in 0..=16 {
            let (g, d) = (cg - 1.6 + 0.2 * i as f64, cd - 1.6 + 0.2 * j as f64);
            let v = f(g, d);
            if v < best {
                (best, bg, bd) = (v, g, d);
            }
        }
    }
    let mut width = 0.2;
    for _ in 0..6 {
        bg = crate::golden_min(|g| f(g, bd), bg - width, bg + width, 30);
        bd = crate::golden_min(|d| f(bg, d), bd - width, bd + width, 30);
        width *= 0.5;
    }
    ((bg + bd).exp(), (bg - bd).exp())
}

// ---------------------------------------------------------------------------------------
// sgltc's best.

#[derive(Clone, Copy, Debug)]
pub struct TaylorFit {
    pub params: AsgTaylorParams,
    /// `½ ∫ |e| dω` on the fitting nodes, in units of the ASG's total.
    pub l1_half: f64,
}

/// The L1-optimal weights at a given expansion point, with `w0 + cosine_w = 1` (the lobe `E_0`
/// and the cosine term integrate to one, the other lobes to zero, so the total is exact).
pub fn weights(asg: &Asg, total: f64, ux0: f64, uy0: f64, nodes: &Nodes) -> TaylorFit {
    let broad = asg.mu < BROAD_MU;
    let line = AnisoLine::through_cosine(ux0, uy0);
    let n = nodes.v.len();
    let cols = TAYLOR_TERMS - 1 + usize::from(broad);
    let mut y = vec![0.0; n];
    let mut basis = vec![0.0; n * cols];
    for i in 0..n {
        let v = nodes.v[i];
        let b: [f64; TAYLOR_TERMS] = lobe_series_aniso(v, &line);
        y[i] = asg.eval(v) / total - b[0];
        basis[i * cols..i * cols + TAYLOR_TERMS - 1].copy_from_slice(&b[1..]);
        if broad {
            basis[i * cols + TAYLOR_TERMS - 1] = v.z / PI - b[0];
        }
    }
    let (x, l1) = lsq::irls_l1(&basis, &y, &nodes.weight, cols, IRLS_ITERATIONS);
    let mut w = [0.0; TAYLOR_TERMS];
    w[1..].copy_from_slice(&x[..TAYLOR_TERMS - 1]);
    let cosine_w = if broad { x[TAYLOR_TERMS - 1] } else { 0.0 };
    w[0] = 1.0 - cosine_w;
    TaylorFit { params: AsgTaylorParams { ux0, uy0, w, cosine_w }, l1_half: 0.5 * l1 }
}

/// `½ ∫ |A/total − model| dω` on `nodes`.
pub fn l1_half(asg: &Asg, total: f64, model: impl Fn(DVec3) -> f64, nodes: &Nodes) -> f64 {
    let sum: f64 = nodes.v.iter().zip(&nodes.weight).map(|(&v, &w)| w * (asg.eval(v) / total - model(v)).abs()).sum();
    0.5 * sum
}

/// Where a fit's nonlinear search ends: `g = ln √(ux0 uy0 / λμ)` and `d = ln √(ux0 μ / (uy0 λ))`.
#[derive(Clone, Copy, Debug)]
pub struct Start {
    pub g: f64,
    pub d: f64,
}

/// sgltc's fit for one lobe. With no `start`, a global search: a fine scan of `g` at `d = 0`
/// (the objective has several minima, and a coarse scan misses the narrow best one), then a
/// scan of `d`; from there (or from `start`, a neighbour's optimum) alternating golden
/// sections in `g` and `d` within a window, so that cells fitted one from the next stay in
/// one basin and their parameters interpolate.
pub fn taylor_fit(lambda: f64, mu: f64, start: Option<Start>) -> (TaylorFit, Start) {
    let asg = lobe(lambda, mu);
    let total = asg.total();
    let nodes = Nodes::for_lobe(lambda, mu, FIT_DENSITY);
    let fit = |g: f64, d: f64| weights(&asg, total, (g + d).exp() * lambda, (g - d).exp() * mu, &nodes);
    let f = |g: f64, d: f64| fit(g, d).l1_half;
    let scan = |f: &dyn Fn(f64) -> f64, lo: f64, step: f64, n: usize| {
        let mut best = (f64::INFINITY, lo);
        for i in 0..=n {
            let x = lo + step * i as f64;
            let v = f(x);
            if v < best.0 {
                best = (v, x);
            }
        }
        best.1
    };
    let Start { mut g, mut d } = start.unwrap_or_else(|| {
        let g = scan(&|g| f(g, 0.0), -3.5, 0.125, 48);
        Start { g, d: scan(&|d| f(g, d), -2.5, 0.25, 20) }
    });
    let mut width = 0.25;
    for _ in 0..3 {
        g = crate::golden_min(|g| f(g, d), g - width, g + width, 14);
        d = crate::golden_min(|d| f(g, d), d - width, d + width, 14);
        width *= 0.5;
    }
    (fit(g, d), Start { g, d })
}

/// The search start a fitted cell gives its neighbour, from the cell as stored (so that a
/// refit from a committed cell retraces the fit's steps bit for bit).
pub fn start_of(cell: &AsgCell) -> Start {
    let (ux, uy) = (cell.taylor_ux, cell.taylor_uy);
    Start { g: 0.5 * (ux * uy).ln(), d: 0.5 * (ux / uy).ln() }
}

/// Fits cell `(i, j)`, its `best` search starting from `start` (a global search without one).
pub fn fit_cell(i: usize, j: usize, start: Option<Start>) -> AsgCell {
    let lambda = lambda_at(i);
    let mu = lambda * ratio_at(j);
    let (ax, ay) = paper_fit(lambda, mu);
    let (t, _) = taylor_fit(lambda, mu, start);
    AsgCell {
        lambda,
        mu,
        paper_ax: ax,
        paper_ay: ay,
        taylor_ux: t.params.ux0 / lambda,
        taylor_uy: t.params.uy0 / mu,
        taylor_w: t.params.w,
        cosine_w: t.params.cosine_w,
        l1_half: t.l1_half,
    }
}

/// Fits the most anisotropic column (`j = 0`) from the sharpest lobe to the broadest, each
/// cell starting from its sharper neighbour (the first from a global search).
pub fn fit_first_column() -> Vec<AsgCell> {
    let mut cells: Vec<AsgCell> = Vec::with_capacity(LAMBDA_COUNT);
    for i in (0..LAMBDA_COUNT).rev() {
        let start = cells.last().map(start_of);
        cells.push(fit_cell(i, 0, start));
    }
    cells.reverse();
    cells
}

/// Fits row `i` past its first cell `first` (column 0), from anisotropic to isotropic, each
/// cell starting from its more anisotropic neighbour.
pub fn fit_row(i: usize, first: &AsgCell) -> Vec<AsgCell> {
    let mut cells = vec![first.clone()];
    for j in 1..RATIO_COUNT {
        let start = start_of(cells.last().expect("the row has its first cell"));
        cells.push(fit_cell(i, j, Some(start)));
    }
    cells
}

/// `λ_i`, as [`AsgTable::lambda_at`] computes it.
pub fn lambda_at(i: usize) -> f64 {
    (LOG2_LAMBDA_MIN + i as f64 / LAMBDA_PER_OCTAVE as f64).exp2()
}

/// `μ_j/λ`, as [`AsgTable::ratio_at`] computes it.
pub fn ratio_at(j: usize) -> f64 {
    (LOG2_RATIO_MIN * (1.0 - j as f64 / (RATIO_COUNT - 1) as f64)).exp2()
}

/// Fits the first column, then every row on worker threads. Deterministic: the same bits for
/// any thread count. `progress(rows_done, rows)` is called on the calling thread.
pub fn fit_table(mut progress: impl FnMut(usize, usize)) -> AsgTable {
    let first = fit_first_column();
    let next = AtomicUsize::new(0);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).clamp(1, 8);
    let mut rows: Vec<Option<Vec<AsgCell>>> = vec![None; LAMBDA_COUNT];
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::channel();
        for _ in 0..threads {
            let tx = tx.clone();
            let (next, first) = (&next, &first);
            scope.spawn(move || loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= LAMBDA_COUNT {
                    break;
                }
                let _ = tx.send((i, fit_row(i, &first[i])));
            });
        }
        drop(tx);
        for (done, (i, row)) in rx.iter().enumerate() {
            rows[i] = Some(row);
            progress(done + 1, LAMBDA_COUNT);
        }
    });
    AsgTable {
        format: FORMAT.to_string(),
        version: 1,
        log2_lambda_min: LOG2_LAMBDA_MIN,
        lambda_per_octave: LAMBDA_PER_OCTAVE,
        lambda_count: LAMBDA_COUNT,
        log2_ratio_min: LOG2_RATIO_MIN,
        ratio_count: RATIO_COUNT,
        cells: rows.into_iter().flat_map(|r| r.expect("every row was fitted")).collect(),
    }
}
