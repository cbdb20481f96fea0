//! `sgltc render`: one image of a scene, headless, on whatever adapter wgpu finds.

use super::Failure;
use sgltc::gpu::Gpu;
use sgltc::plot::write_png_atomic;
use sgltc::render::output::write_atomic;
use sgltc::render::{IndirectScale, Mode, Output, Renderer, RendererOptions, Settings};
use sgltc::scene::{default_scene, file, Scene};
use std::path::Path;
use std::time::Instant;

pub struct RenderArgs<'a> {
    pub scene: Option<&'a Path>,
    pub mode: Mode,
    pub output: Output,
    pub size: &'a str,
    pub spp: u32,
    pub exposure: f32,
    pub out: &'a Path,
    pub hdr: Option<&'a Path>,
    pub cull: Option<f32>,
    pub mis: bool,
    pub seed: u32,
    pub visibility: bool,
    pub indirect_scale: IndirectScale,
}

pub fn parse_size(s: &str) -> Result<(u32, u32), Failure> {
    let bad = || Failure::Input(format!("--size must be WIDTHxHEIGHT with both at least 1, e.g. 320x240 (got {s:?})"));
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if w == 0 || h == 0 {
        return Err(bad());
    }
    Ok((w, h))
}

/// The scene named on the command line: a file, `synthetic:N` (the benchmark's panel field
/// of N reflector triangles), or the built-in room.
pub fn load_scene(path: Option<&Path>) -> Result<Scene, Failure> {
    if let Some(n) = path.and_then(|p| p.to_str()).and_then(|s| s.strip_prefix("synthetic:")) {
        let n: u32 = n.parse().map_err(|_| Failure::Input(format!("synthetic:N needs a triangle count, got {n:?}")))?;
        let max = sgltc::scene::MAX_REFLECTORS;
        if n as u64 > max {
            return Err(Failure::Input(format!("synthetic:{n} has more reflector triangles than the {max} allowed")));
        }
        return Ok(sgltc::scene::synthetic::panel_field(n.max(2), 7));
    }
    match path {
        Some(p) => {
            let (scene, notes) = file::load_with_notes(p).map_err(|e| Failure::Input(e.to_string()))?;
            for note in notes {
                eprintln!("sgltc: note: {note}");
            }
            Ok(scene)
        }
        None => default_scene::load().map_err(|e| Failure::Runtime(e.to_string())),
    }
}

/// Fails early if an output file could not be written, before any rendering time is spent.
pub fn check_writable(path: &Path) -> Result<(), Failure> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !dir.is_dir() {
        return Err(Failure::Input(format!(
            "cannot write {}: directory {} does not exist",
            path.display(),
            dir.display()
        )));
    }
    if path.is_dir() {
        return Err(Failure::Input(format!("cannot write {}: it is a directory", path.display())));
    }
    let probe = dir.join(format!(".sgltc-probe-{}", std::process::id()));
    std::fs::write(&probe, b"").map_err(|e| Failure::Io(format!("cannot write {}: {e}", path.display()))).map(|_| {
        let _ = std::fs::remove_file(&probe);
    })
}

/// Whether `path` ends in `.ext` (any case).
pub fn has_extension(path: &Path, ext: &str) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case(ext))
}

/// `path` ends in `.ext` (any case): the file written is what its name says.
pub fn check_extension(path: &Path, ext: &str, flag: &str) -> Result<(), Failure> {
    if has_extension(path, ext) {
        Ok(())
    } else {
        Err(Failure::Input(format!(
            "{flag} {} must end in .{ext} (it is written as {})",
            path.display(),
            ext.to_uppercase()
        )))
    }
}

pub fn run(args: RenderArgs) -> Result<(), Failure> {
    let (mode, output) = (args.mode, args.output);
    let (w, h) = parse_size(args.size)?;
    if !(args.exposure.is_finite() && args.exposure > 0.0) {
        return Err(Failure::Input("--exposure must be a positive number".into()));
    }
    check_extension(args.out, "png", "--out")?;
    check_writable(args.out)?;
    if let Some(p) = args.hdr {
        if !has_extension(p, "exr") {
            check_extension(p, "pfm", "--hdr")?;
        }
        check_writable(p)?;
    }
    let scene = load_scene(args.scene)?;
    let gpu = Gpu::new_blocking().map_err(|e| Failure::Runtime(e.to_string()))?;
    eprintln!("sgltc: adapter {}", gpu.describe());
    let start = Instant::now();
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue, RendererOptions::new(scene, w, h))
        .map_err(|e| Failure::Input(e.to_string()))?;
    eprintln!(
        "sgltc: {} reflector triangles, {w}x{h}, mode {}, output {}",
        renderer.reflector_count(),
        mode.name(),
        output.name()
    );
    let settings = Settings {
        mode,
        output,
        exposure: args.exposure,
        reference_samples_per_frame: 16.min(args.spp.max(1)),
        cull: args.cull,
        reference_mis: args.mis,
        reference_seed: args.seed,
        visibility: args.visibility,
        indirect_scale: args.indirect_scale,
        ..Default::default()
    };
    renderer.render(&settings).map_err(|e| Failure::Runtime(e.to_string()))?;
    gpu.wait().map_err(|e| Failure::Runtime(e.to_string()))?;
    // The reference, or the SG chain's visibility ratio, converges over frames.
    let converging = settings.accumulates();
    let what = if mode == Mode::Reference { "reference" } else { "visibility" };
    let bar = sgltc::progress::Progress::new(args.spp as u64, "samples per pixel");
    let mut next_note = 1;
    while converging && renderer.reference_samples() < args.spp {
        let done = renderer.reference_samples();
        bar.set(done as u64, args.spp as u64);
        // A line at each doubling, for logs (the bar shows the rest).
        if done >= next_note {
            bar.note(&format!(
                "sgltc: {what} {done}/{} samples per pixel ({:.1} s)",
                args.spp,
                start.elapsed().as_secs_f64()
            ));
            next_note = done * 2;
        }
        renderer.render(&settings).map_err(|e| Failure::Runtime(e.to_string()))?;
        gpu.wait().map_err(|e| Failure::Runtime(e.to_string()))?;
    }
    bar.finish();
    let ldr = renderer.read_ldr().map_err(|e| Failure::Runtime(e.to_string()))?;
    eprintln!("sgltc: rendered in {:.2} s", start.elapsed().as_secs_f64());
    let rgb = image::DynamicImage::ImageRgba8(ldr).to_rgb8();
    write_png_atomic(args.out, &rgb).map_err(Failure::from)?;
    eprintln!("sgltc: wrote {}", args.out.display());
    if let Some(p) = args.hdr {
        let hdr = renderer.read_hdr().map_err(|e| Failure::Runtime(e.to_string()))?;
        let bytes = if has_extension(p, "exr") {
            hdr.to_exr(&p.display().to_string()).map_err(|e| Failure::Runtime(e.to_string()))?
        } else {
            hdr.to_pfm()
        };
        write_atomic(p, &bytes).map_err(Failure::from)?;
        eprintln!("sgltc: wrote {}", p.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// `--size` and `bench --half-size` take any text: either a size of at least 1×1 that
        /// reads back as the text said, or a refusal that names the flag and echoes the input.
        #[test]
        fn sizes_parse_or_are_refused_by_name(s in "[0-9]{0,11}[xX ]?[0-9+-]{0,11}|.{0,16}") {
            match parse_size(&s) {
                Ok((w, h)) => {
                    prop_assert!(w >= 1 && h >= 1, "{s:?} gave {w}x{h}");
                    let (a, b) = s.split_once(['x', 'X']).unwrap();
                    prop_assert_eq!((a.trim().parse::<u32>().ok(), b.trim().parse::<u32>().ok()), (Some(w), Some(h)));
                }
                Err(Failure::Input(m)) => prop_assert!(m.contains("--size") && m.contains(&format!("{s:?}")), "{m}"),
                Err(_) => prop_assert!(false, "{s:?}: a bad size is bad input (exit code 2)"),
            }
        }
    }
}
