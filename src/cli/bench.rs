//! `sgltc bench`: frame cost of every mode on the default scene, the glossy Cornell box and
//! synthetic scenes of N reflector triangles, with and without the per-tile cut of the
//! reflector hierarchy, and what the cut costs in error (against the uncut image of the same
//! mode and against the uncut `exact` one); plus the time the Monte Carlo reference needs to
//! reach the error of `best`. `--quick` is the small profile: 64×64, one frame, `best`, N up
//! to 65536, the JSON on stdout.
//!
//! Times are medians over `--frames` frames of the `indirect` output: GPU time from timestamp
//! queries where the adapter has them (culling pass + receiver passes), else wall time of
//! submit + wait.

use super::render::parse_size;
use super::Failure;
use sgltc::gpu::Gpu;
use sgltc::plot::{write_png_atomic, LinePlot, Series};
use sgltc::progress::Progress;
use sgltc::render::{IndirectScale, Mode, Output, Renderer, RendererOptions, Settings};
use sgltc::scene::{default_scene, synthetic, Scene};
use std::path::Path;
use std::time::Duration;

/// Default budget ε of the benchmark's cut (`Settings::cull`).
pub const CULL_EPSILON: f32 = 1e-3;
const COUNTS: [u32; 6] = [64, 256, 1024, 4096, 16384, 65536];
/// Smallest image half-resolution indirect is measured at, by default (`--half-size`).
pub const HALF_MIN_SIZE: &str = "320x240";

/// What `sgltc bench` measures.
pub struct BenchArgs<'a> {
    pub json: &'a Path,
    pub frames: usize,
    pub size: &'a str,
    pub max_triangles: u32,
    pub modes: Vec<Mode>,
    pub cull: f32,
    pub reference: bool,
    /// Print the JSON document on stdout (the table goes to stderr).
    pub json_stdout: bool,
    /// Largest scene for which an uncut `exact` frame is rendered when `exact` is not among
    /// the modes (the error of the cut frames against it).
    pub exact_max_triangles: u32,
    /// Largest synthetic field with an uncut frame of each mode; above it only the cut frame
    /// is rendered (the uncut one at 65536 takes 11 minutes on lavapipe), without its error.
    pub unculled_max_triangles: u32,
    /// Smallest image half-resolution indirect is measured at (`WxH`).
    pub half_size: &'a str,
}

#[derive(Clone)]
struct Row {
    scene: String,
    size: (u32, u32),
    triangles: u32,
    mode: Mode,
    culled: bool,
    ms: f64,
    evaluations: f64,
    error: Option<f64>,
    error_vs_exact: Option<f64>,
    /// The interreflection's resolution; at half, `error` is against the full-resolution
    /// frame with the same cut.
    scale: IndirectScale,
}

fn fail(e: impl std::fmt::Display) -> Failure {
    Failure::Runtime(e.to_string())
}

pub fn run(args: BenchArgs) -> Result<(), Failure> {
    let BenchArgs {
        json,
        frames,
        size,
        max_triangles,
        modes,
        cull,
        reference,
        json_stdout,
        exact_max_triangles,
        unculled_max_triangles,
        half_size,
    } = args;
    if !sgltc::render::settings::CULL_RANGE.contains(&cull) {
        return Err(Failure::Input(format!("--cull takes a budget ε in [0, 1), got {cull}")));
    }
    let (w, h) = parse_size(size)?;
    let half_min = parse_size(half_size).map_err(|_| {
        Failure::Input(format!("--half-size must be WIDTHxHEIGHT with both at least 1 (got {half_size:?})"))
    })?;
    let frames = frames.max(1);
    super::render::check_writable(json)?;
    let plot_path = json.with_extension("png");
    let gpu = Gpu::new_blocking().map_err(fail)?;
    let timing = if gpu_timed(&gpu) { "GPU timestamps" } else { "wall time of submit + wait" };
    eprintln!(
        "sgltc bench: {w}x{h}, median of {frames} frames, adapter {} ({timing}), cut budget ε = {cull}",
        gpu.describe()
    );
    let mut sizes = vec![(w, h)];
    if gpu.info.device_type != wgpu::DeviceType::Cpu && (w, h) != (1920, 1080) {
        sizes.push((1920, 1080));
    }
    let mut rows = Vec::new();
    let counts: Vec<u32> = COUNTS.iter().copied().filter(|&n| n <= max_triangles).collect();
    // Half resolution on the real scenes (the synthetic field only measures the cut), at no
    // less than `half_min`: its error is that of pixels twice as large, and grows as they
    // coarsen. Smaller images measure it apart, at `half_min`.
    let big_enough = w * h >= half_min.0 * half_min.1;
    let apart = if big_enough { 0 } else { 4 };
    let bar =
        Progress::new((sizes.len() * (counts.len() + 4 + apart) * modes.len()) as u64, "scene × mode measurements");
    for &(w, h) in &sizes {
        let cornell = super::render::load_scene(Some(Path::new("assets/cornell/glossy.json"))).or_else(|_| {
            super::render::load_scene(Some(&Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/cornell/glossy.json")))
        })?;
        let default = default_scene::load().map_err(fail)?;
        // Each real scene also without contact refinement (`scene::refine`), the baseline of
        // what it costs.
        let uniform = |s: &Scene| Scene { contact_levels: 0, ..s.clone() };
        let mut scenes: Vec<(String, Scene)> = vec![
            ("default-uniform".into(), uniform(&default)),
            ("default".into(), default),
            ("cornell-glossy-uniform".into(), uniform(&cornell)),
            ("cornell-glossy".into(), cornell),
        ];
        for &n in &counts {
            scenes.push((format!("synthetic-{n}"), synthetic::panel_field(n, 7)));
        }
        let mut studies = Vec::new();
        for (name, scene) in scenes {
            let real = !name.starts_with("synthetic");
            if real && !big_enough {
                studies.push((name.clone(), scene.clone()));
            }
            let plan = Plan {
                frames,
                modes: &modes,
                eps: cull,
                exact_max_triangles,
                unculled_max_triangles: if real { u32::MAX } else { unculled_max_triangles },
                half: real && big_enough,
            };
            rows.extend(bench_scene(&gpu, scene, &name, (w, h), &plan, &bar)?);
        }
        for (name, scene) in studies {
            let plan = Plan {
                frames,
                modes: &modes,
                eps: cull,
                exact_max_triangles,
                unculled_max_triangles: u32::MAX,
                half: true,
            };
            rows.extend(bench_scene(&gpu, scene, &name, half_min, &plan, &bar)?);
        }
    }
    bar.finish();
    print_rows(&rows, json_stdout);
    let bounding = loop_bounding_study(&gpu, (w, h), &counts, &modes, cull, frames, json_stdout)?;
    let reference =
        if reference { reference_equal_error(&gpu, w.min(256), h.min(256))? } else { serde_json::Value::Null };
    plot(&rows, &modes, w, h, &plot_path)?;
    let doc = serde_json::json!({
        "adapter": gpu.describe(),
        "timing": timing,
        "size": [w, h],
        "frames": frames,
        "cull_epsilon": cull,
        "rows": rows.iter().map(|r| serde_json::json!({
            "scene": r.scene, "size": [r.size.0, r.size.1], "reflector_triangles": r.triangles, "mode": r.mode.name(), "culled": r.culled,
            "ms_per_frame": r.ms, "pixel_triangle_evaluations": r.evaluations,
            "evaluations_per_pixel": r.evaluations / (r.size.0 as f64 * r.size.1 as f64),
            "evaluations_per_second": r.evaluations / (r.ms * 1e-3), "relative_rmse_vs_unculled": r.error,
            "relative_rmse_vs_unculled_exact": r.error_vs_exact, "indirect_scale": r.scale.value(),
        })).collect::<Vec<_>>(),
        "reference_equal_error": reference,
        "loop_bounding": bounding,
    });
    let text = serde_json::to_string_pretty(&doc).map_err(fail)?;
    super::write_atomic(json, text.as_bytes())?;
    if json_stdout {
        println!("{}", serde_json::to_string(&doc).map_err(fail)?);
    }
    eprintln!("bench: wrote {} and {}", json.display(), plot_path.display());
    Ok(())
}

fn settings(mode: Mode, cull: Option<f32>) -> Settings {
    Settings { mode, output: Output::Full, cull, ..Default::default() }
}

/// The `indirect` output of `mode` at `scale`, cut with `cull`.
fn indirect(mode: Mode, cull: Option<f32>, scale: IndirectScale) -> Settings {
    Settings { output: Output::Indirect, indirect_scale: scale, ..settings(mode, cull) }
}

/// Whether frames are timed by GPU timestamps: where the device has them, except on a CPU
/// adapter, whose timestamps (lavapipe's) cover only part of the work it does on its threads.
fn gpu_timed(gpu: &Gpu) -> bool {
    gpu.timestamps && gpu.info.device_type != wgpu::DeviceType::Cpu
}

/// Median frame time of `frames` frames (the cut redone every frame, as when the view moves).
fn median_ms(gpu: &Gpu, r: &mut Renderer, s: &Settings, frames: usize) -> Result<f64, Failure> {
    r.prepare(s).map_err(fail)?;
    let mut t = Vec::new();
    for _ in 0..frames {
        r.invalidate_culling();
        let ft = r.render_timed(s).map_err(fail)?;
        t.push(if gpu_timed(gpu) { ft.gpu.unwrap_or(ft.wall) } else { ft.wall });
    }
    t.sort();
    Ok(t[t.len() / 2].as_secs_f64() * 1e3)
}

/// Median frame time of the `indirect` output, and the last frame's linear image: the timed
/// frames double as the image the culling error is measured on (a frame at 16k triangles
/// takes minutes on a software adapter).
fn timed_indirect(
    gpu: &Gpu,
    r: &mut Renderer,
    s: &Settings,
    frames: usize,
) -> Result<(f64, sgltc::render::output::HdrImage), Failure> {
    if s.cull.is_some() || s.indirect_scale != IndirectScale::Full {
        // One frame untimed first: a software adapter may compile a pipeline's code path on
        // its first use (seen: a first cut frame of 28 s where the next took 2.6 s), and
        // these frames are cheap.
        r.render(s).map_err(fail)?;
        gpu.wait().map_err(fail)?;
    }
    let ms = median_ms(gpu, r, s, frames)?;
    gpu.wait().map_err(fail)?;
    Ok((ms, r.read_hdr().map_err(fail)?))
}

/// What to measure on each scene.
struct Plan<'a> {
    frames: usize,
    modes: &'a [Mode],
    eps: f32,
    exact_max_triangles: u32,
    /// Largest scene with uncut frames (the cut's error needs them).
    unculled_max_triangles: u32,
    /// Also measure half-resolution indirect, cut and uncut.
    half: bool,
}

fn bench_scene(
    gpu: &Gpu,
    scene: Scene,
    name: &str,
    size: (u32, u32),
    plan: &Plan,
    bar: &Progress,
) -> Result<Vec<Row>, Failure> {
    let Plan { frames, modes, eps, exact_max_triangles, unculled_max_triangles, half } = *plan;
    bar.note(&format!("bench: {name} at {}x{} ...", size.0, size.1));
    let r = &mut Renderer::new(&gpu.device, &gpu.queue, RendererOptions::new(scene, size.0, size.1)).map_err(fail)?;
    let n = r.reflector_count();
    let uncut = n <= unculled_max_triangles;
    let with_exact = uncut && n <= exact_max_triangles;
    let (w, h) = r.size();
    // Shadows, radiance and G-buffer once, outside the timings (through the cut where there
    // is to be no uncut frame: at 65536 triangles an uncut one takes minutes).
    r.render(&settings(Mode::Ltc, if uncut { None } else { Some(eps) })).map_err(fail)?;
    gpu.wait().map_err(fail)?;
    let mut rows = Vec::new();
    let mut exact = None;
    for &mode in modes {
        // The cut frames first: their untimed first frame (timed_indirect) also readies the
        // mode's pipeline for the uncut ones (in the quick profile, the first uncut frame of
        // the default scene without contact refinement took 6.8 s this way, 2.4 s warm).
        let (culled_ms, culled) = timed_indirect(gpu, r, &indirect(mode, Some(eps), IndirectScale::Full), frames)?;
        let kept: f64 = r.read_tile_counts().map_err(fail)?.iter().map(|&(c, px)| c as f64 * px as f64).sum();
        let full = if uncut {
            Some(timed_indirect(gpu, r, &indirect(mode, None, IndirectScale::Full), frames)?)
        } else {
            None
        };
        let error = full.as_ref().map(|(_, f)| super::compare::rmse(&culled, f).1);
        if mode == Mode::Exact {
            exact = full.as_ref().map(|(_, f)| f.clone());
        }
        if exact.is_none() && with_exact {
            // One uncut `exact` frame, the chain's best image, for the error of the cut frames.
            r.render(&indirect(Mode::Exact, None, IndirectScale::Full)).map_err(fail)?;
            gpu.wait().map_err(fail)?;
            exact = Some(r.read_hdr().map_err(fail)?);
        }
        let error_vs_exact = exact.as_ref().map(|e| super::compare::rmse(&culled, e).1);
        let all = (w * h) as f64 * n as f64;
        match &full {
            Some((unculled_ms, full)) => {
                bar.note(&format!(
                    "bench: {name} {}: {unculled_ms:.1} ms, culled {culled_ms:.1} ms (error {:.2e})",
                    mode.name(),
                    error.unwrap_or_default()
                ));
                rows.push(Row {
                    scene: name.into(),
                    size,
                    triangles: n,
                    mode,
                    culled: false,
                    ms: *unculled_ms,
                    evaluations: all,
                    error: None,
                    error_vs_exact: exact
                        .as_ref()
                        .filter(|_| mode != Mode::Exact)
                        .map(|e| super::compare::rmse(full, e).1),
                    scale: IndirectScale::Full,
                });
            }
            None => bar.note(&format!("bench: {name} {}: culled {culled_ms:.1} ms (no uncut frame)", mode.name())),
        }
        bar.step();
        rows.push(Row {
            scene: name.into(),
            size,
            triangles: n,
            mode,
            culled: true,
            ms: culled_ms,
            evaluations: kept,
            error,
            error_vs_exact,
            scale: IndirectScale::Full,
        });
        if let (true, Some((_, full))) = (half, &full) {
            // A quarter of the pixels shaded: the evaluations scale with the shaded pixels.
            let shaded = (w.div_ceil(2) * h.div_ceil(2)) as f64 / (w * h) as f64;
            for (cull, whole, evaluations) in [(None, full, all), (Some(eps), &culled, kept)] {
                let (ms, image) = timed_indirect(gpu, r, &indirect(mode, cull, IndirectScale::Half), frames)?;
                let error = super::compare::rmse(&image, whole).1;
                bar.note(&format!(
                    "bench: {name} {} at half resolution{}: {ms:.1} ms (error vs full {error:.2e})",
                    mode.name(),
                    if cull.is_some() { ", cut" } else { "" }
                ));
                rows.push(Row {
                    scene: name.into(),
                    size,
                    triangles: n,
                    mode,
                    culled: cull.is_some(),
                    ms,
                    evaluations: evaluations * shaded,
                    error: Some(error),
                    error_vs_exact: exact.as_ref().map(|e| super::compare::rmse(&image, e).1),
                    scale: IndirectScale::Half,
                });
            }
        }
    }
    Ok(rows)
}

/// The full-resolution row of `like`'s scene, size and mode, cut or not.
fn find<'a>(rows: &'a [Row], like: &Row, culled: bool) -> Option<&'a Row> {
    rows.iter().find(|r| {
        (&r.scene, r.size, r.mode) == (&like.scene, like.size, like.mode)
            && r.culled == culled
            && r.scale == IndirectScale::Full
    })
}

/// A table cell: the figure, or "-" where it was not measured.
fn figure(v: Option<f64>, show: impl Fn(f64) -> String) -> String {
    v.filter(|v| v.is_finite()).map_or_else(|| "-".into(), show)
}

fn print_rows(rows: &[Row], to_stderr: bool) {
    let out = |line: String| if to_stderr { eprintln!("{line}") } else { println!("{line}") };
    out(String::new());
    out(format!(
        "{:<16} {:>9} {:>6} {:<7} {:>11} {:>10} {:>9} {:>9} {:>10} {:>10}",
        "scene", "size", "N", "mode", "ms/frame", "cut ms", "speed-up", "evals/px", "cut err", "vs exact"
    ));
    // One line per scene and mode: its uncut row, or its cut row where there is no uncut one.
    let lines = rows.iter().filter(|r| r.scale == IndirectScale::Full && (!r.culled || find(rows, r, false).is_none()));
    for line in lines {
        let (u, c) = if line.culled { (None, Some(line)) } else { (Some(line), find(rows, line, true)) };
        let per_pixel = (line.size.0 as f64) * (line.size.1 as f64);
        out(format!(
            "{:<16} {:>9} {:>6} {:<7} {:>11} {:>10} {:>9} {:>9} {:>10} {:>10}",
            line.scene,
            format!("{}x{}", line.size.0, line.size.1),
            line.triangles,
            line.mode.name(),
            figure(u.map(|u| u.ms), |v| format!("{v:.1}")),
            figure(c.map(|c| c.ms), |v| format!("{v:.1}")),
            figure(u.zip(c).map(|(u, c)| u.ms / c.ms), |v| format!("{v:.2}")),
            figure(c.map(|c| c.evaluations / per_pixel), |v| format!("{v:.1}")),
            figure(c.and_then(|c| c.error), |v| format!("{v:.2e}")),
            figure(c.and_then(|c| c.error_vs_exact), |v| format!("{v:.2e}"))
        ));
    }
    if rows.iter().any(|r| r.scale == IndirectScale::Half) {
        out(String::new());
        out("half-resolution indirect (--indirect-scale 0.5) against full resolution, same cut, same run:".into());
        out(format!(
            "{:<16} {:>9} {:<7} {:<5} {:>11} {:>11} {:>9} {:>12}",
            "scene", "size", "mode", "cut", "full ms", "half ms", "speed-up", "err vs full"
        ));
        for h in rows.iter().filter(|r| r.scale == IndirectScale::Half) {
            let f = find(rows, h, h.culled);
            out(format!(
                "{:<16} {:>9} {:<7} {:<5} {:>11} {:>11.1} {:>9} {:>12}",
                h.scene,
                format!("{}x{}", h.size.0, h.size.1),
                h.mode.name(),
                if h.culled { "yes" } else { "no" },
                figure(f.map(|f| f.ms), |v| format!("{v:.1}")),
                h.ms,
                figure(f.map(|f| f.ms / h.ms), |v| format!("{v:.2}")),
                figure(h.error, |v| format!("{v:.2e}"))
            ));
        }
    }
    out(String::new());
    out("contact refinement (scene::refine) against uniform subdivision, same run:".into());
    for r in rows.iter().filter(|r| r.scale == IndirectScale::Full && r.scene.ends_with("-uniform")) {
        let name = r.scene.trim_end_matches("-uniform");
        let refined = rows.iter().find(|o| {
            o.scene == name && o.mode == r.mode && o.culled == r.culled && o.size == r.size && o.scale == r.scale
        });
        if let Some(o) = refined {
            out(format!(
                "  {name:<16} {:<7} {:<5} {:>6} -> {:>6} triangles, {:>9.1} -> {:>9.1} ms ({:.2}x)",
                r.mode.name(),
                if r.culled { "cut" } else { "uncut" },
                r.triangles,
                o.triangles,
                r.ms,
                o.ms,
                o.ms / r.ms
            ));
        }
    }
    if ![Mode::Ltc, Mode::Taylor, Mode::Exact].iter().all(|m| rows.iter().any(|r| r.mode == *m)) {
        return;
    }
    out(String::new());
    out("cost per pixel-triangle evaluation, unculled, same run:".into());
    for r in rows.iter().filter(|r| !r.culled && r.scale == IndirectScale::Full && r.mode == Mode::Ltc) {
        let s = format!("{} {}x{}", r.scene, r.size.0, r.size.1);
        let per = |mode| find(rows, &Row { mode, ..r.clone() }, false).map(|r| r.ms * 1e6 / r.evaluations);
        if let (Some(l), Some(t), Some(e)) = (per(Mode::Ltc), per(Mode::Taylor), per(Mode::Exact)) {
            out(format!(
                "  {s:<26} ltc {l:.2} ns, taylor {t:.2} ns, exact {e:.2} ns; ltc/exact {:.3}, best/ltc {:.2}",
                l / e,
                t / l
            ));
        }
    }
}

fn plot(rows: &[Row], modes: &[Mode], w: u32, h: u32, path: &Path) -> Result<(), Failure> {
    let mut plot = LinePlot::new()
        .title(format!("Frame time vs reflector triangles ({w}x{h}, synthetic panel field)"))
        .x_label("reflector triangles")
        .y_label("ms per frame")
        .log_x(true)
        .log_y(true);
    let colours = [[220, 60, 40], [30, 110, 220], [40, 160, 60]];
    for (mode, colour) in modes.iter().zip(colours) {
        for culled in [false, true] {
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| {
                    r.scene.starts_with("synthetic")
                        && r.size == (w, h)
                        && r.mode == *mode
                        && r.culled == culled
                        && r.scale == IndirectScale::Full
                })
                .map(|r| (r.triangles as f64, r.ms))
                .collect();
            let label = format!("{}{}", mode.name(), if culled { ", culled" } else { "" });
            let s = Series::new(label, pts).color(colour);
            plot = plot.series(if culled { s.dashed() } else { s });
        }
    }
    write_png_atomic(path, &plot.render(820, 520)).map_err(Failure::from)
}

/// What wgpu's runtime loop bounding costs: the same frames from shader modules made with and
/// without it (`shader::without_loop_bounding`), back to back, on the default scene (cut and
/// uncut) and on the largest synthetic field up to 16384 triangles (cut); and whether the
/// images agree (they must: every loop ends by its own bound before wgpu's would).
fn loop_bounding_study(
    gpu: &Gpu,
    size: (u32, u32),
    counts: &[u32],
    modes: &[Mode],
    eps: f32,
    frames: usize,
    to_stderr: bool,
) -> Result<serde_json::Value, Failure> {
    let mode = if modes.contains(&Mode::Taylor) { Mode::Taylor } else { modes[0] };
    let mut cases = vec![("default".to_string(), default_scene::load().map_err(fail)?, None)];
    cases.push(("default".to_string(), default_scene::load().map_err(fail)?, Some(eps)));
    if let Some(&n) = counts.iter().filter(|&&n| n <= 16384).max() {
        cases.push((format!("synthetic-{n}"), synthetic::panel_field(n, 7), Some(eps)));
    }
    let out = |line: String| if to_stderr { eprintln!("{line}") } else { println!("{line}") };
    out(format!("\nwgpu's runtime loop bounding ({}, {}x{}), same frames, back to back:", mode.name(), size.0, size.1));
    let mut results = Vec::new();
    for (name, scene, cull) in cases {
        let s = indirect(mode, cull, IndirectScale::Full);
        let mut timed = Vec::new();
        for bounded in [true, false] {
            let make = || Renderer::new(&gpu.device, &gpu.queue, RendererOptions::new(scene.clone(), size.0, size.1));
            let mut r = if bounded { make() } else { sgltc::gpu::shader::without_loop_bounding(make) }.map_err(fail)?;
            r.render(&s).map_err(fail)?;
            gpu.wait().map_err(fail)?;
            timed.push(timed_indirect(gpu, &mut r, &s, frames)?);
        }
        let ((on_ms, on), (off_ms, off)) = (&timed[0], &timed[1]);
        let same = on.rgb == off.rgb;
        out(format!(
            "  {name:<16} {:<5} bounded {on_ms:>9.1} ms, unbounded {off_ms:>9.1} ms, bounded/unbounded {:.3}, images {}",
            if cull.is_some() { "cut" } else { "uncut" },
            on_ms / off_ms,
            if same { "identical" } else { "DIFFER" }
        ));
        results.push(serde_json::json!({
            "scene": name, "culled": cull.is_some(), "mode": mode.name(), "bounded_ms": on_ms, "unbounded_ms": off_ms,
            "ratio": on_ms / off_ms, "identical": same,
        }));
    }
    Ok(serde_json::Value::Array(results))
}

/// On the default scene: the error of `best` against a converged reference, and how long
/// a second, independent reference run takes to get as close (equal-error time).
fn reference_equal_error(gpu: &Gpu, w: u32, h: u32) -> Result<serde_json::Value, Failure> {
    const TRUTH_SPP: u32 = 8192;
    eprintln!("bench: reference at {w}x{h}, {TRUTH_SPP} spp for the ground truth ...");
    let mut r =
        Renderer::new(&gpu.device, &gpu.queue, RendererOptions::new(default_scene::load().map_err(fail)?, w, h))
            .map_err(fail)?;
    // `best` uncut, as the README's figures of this study were measured.
    let base = Settings { output: Output::Indirect, reference_samples_per_frame: 64, cull: None, ..Default::default() };
    r.render_converged(&Settings { mode: Mode::Reference, reference_seed: 1, ..base }, TRUTH_SPP).map_err(fail)?;
    let truth = r.read_hdr().map_err(fail)?;
    let best_ms = median_ms(gpu, &mut r, &Settings { mode: Mode::Taylor, output: Output::Full, ..base }, 3)?;
    r.render(&Settings { mode: Mode::Taylor, ..base }).map_err(fail)?;
    gpu.wait().map_err(fail)?;
    let best_error = super::compare::rmse(&r.read_hdr().map_err(fail)?, &truth).1;
    let reference = Settings { mode: Mode::Reference, reference_seed: 2, reference_samples_per_frame: 4, ..base };
    let mut elapsed = Duration::ZERO;
    let mut checkpoints = Vec::new();
    let mut next = 4;
    loop {
        let ft = r.render_timed(&reference).map_err(fail)?;
        elapsed += if gpu_timed(gpu) { ft.gpu.unwrap_or(ft.wall) } else { ft.wall };
        let spp = r.reference_samples();
        if spp >= next {
            let e = super::compare::rmse(&r.read_hdr().map_err(fail)?, &truth).1;
            checkpoints.push(serde_json::json!({"spp": spp, "ms": elapsed.as_secs_f64() * 1e3, "relative_rmse": e}));
            eprintln!(
                "bench: reference {spp} spp, {:.0} ms, relative RMSE {e:.4} (best: {best_error:.4})",
                elapsed.as_secs_f64() * 1e3
            );
            if e <= best_error || spp >= TRUTH_SPP / 2 {
                let reached = e <= best_error;
                let ms = elapsed.as_secs_f64() * 1e3;
                println!(
                    "\nreference vs best on the default scene ({w}x{h}): best's relative RMSE vs converged reference {best_error:.4} in {best_ms:.1} ms; \
                     the reference {} it after {spp} spp, {ms:.0} ms: equal-error speed-up {:.1}×",
                    if reached { "reaches" } else { "has not reached" },
                    ms / best_ms
                );
                return Ok(serde_json::json!({
                    "size": [w, h], "truth_spp": TRUTH_SPP, "best_relative_rmse": best_error, "best_ms": best_ms,
                    "reference_spp": spp, "reference_ms": ms, "reached": reached, "speedup": ms / best_ms, "checkpoints": checkpoints,
                }));
            }
            next *= 2;
        }
    }
}
