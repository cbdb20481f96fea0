//! The `sgltc` command line: thin wrappers over the library.

mod bench;
mod bench_accuracy;
mod bench_accuracy_asg;
pub mod compare;
mod debug_pixel;
mod error_budget;
mod integrate;
pub mod json;
mod montage;
mod render;
mod scene_files;
mod view;

use clap::{Parser, Subcommand, ValueEnum};
use sgltc::app::options::{Animate, ViewOutput};
use sgltc::math::method::Method;
use sgltc::render::{IndirectScale, Mode, Output};
use std::path::PathBuf;
use std::process::ExitCode;

/// Where `integrate` evaluates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Backend {
    /// The f64 Rust integrators.
    Cpu,
    /// The WGSL integrators, in a batch on the adapter wgpu finds.
    Gpu,
}

#[derive(Parser)]
#[command(name = "sgltc", version, about = "Glossy one-bounce interreflection with spherical Gaussians and LTCs")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Integrate SGs over polygons: JSON cases in (file or stdin), a JSON array of numbers out.
    Integrate {
        /// exact, ltc (the paper), taylor, or best (= taylor)
        #[arg(long, value_enum, default_value_t = Method::Taylor)]
        method: Method,
        /// cpu (f64 Rust) or gpu (the WGSL integrators)
        #[arg(long, value_enum, default_value_t = Backend::Cpu)]
        backend: Backend,
        /// Input file; standard input when absent
        #[arg(long)]
        input: Option<PathBuf>,
        /// sg, or asg (anisotropic: {"lambda", "mu", "axis", "tangent", "vertices"}; exact on
        /// the CPU only so far)
        #[arg(long, value_enum, default_value_t = integrate::Lobe::Sg)]
        lobe: integrate::Lobe,
    },
    /// Accuracy and cost of every method on random triangles, per λ band
    BenchAccuracy {
        /// Triangles per λ band
        #[arg(long, default_value_t = 4000)]
        count: usize,
        /// Triangles per GPU timing batch
        #[arg(long, default_value_t = 65536)]
        gpu_batch: usize,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Also write the figures as JSON
        #[arg(long)]
        json: Option<PathBuf>,
        /// Skip the GPU columns (for machines without an adapter)
        #[arg(long)]
        cpu_only: bool,
        /// The lobe: SGs, or anisotropic SGs (per λ band and anisotropy band μ/λ)
        #[arg(long, value_enum, default_value_t = integrate::Lobe::Sg)]
        lobe: integrate::Lobe,
    },
    /// Render a scene headless to PNG (and optionally linear OpenEXR or PFM)
    Render {
        /// Scene file (.json), OBJ, or glTF (.gltf, .glb); the built-in room when absent
        #[arg(long)]
        scene: Option<PathBuf>,
        /// ltc (the paper), taylor or best, exact, reference (Monte Carlo)
        #[arg(long, value_enum, default_value_t = Mode::Taylor)]
        mode: Mode,
        /// full, direct or indirect
        #[arg(long, value_enum, default_value_t = Output::Full)]
        output: Output,
        #[arg(long, default_value = "320x240")]
        size: String,
        /// Samples per pixel of the reference (and of the SG modes' visibility ratio)
        #[arg(long, default_value_t = 256)]
        spp: u32,
        #[arg(long, default_value_t = 1.0)]
        exposure: f32,
        /// Also write linear radiance: FILE.exr (OpenEXR, 32-bit float RGB) or FILE.pfm
        #[arg(long)]
        hdr: Option<PathBuf>,
        /// The per-tile cut of the reflector hierarchy with budget ε in [0, 1), or off (every
        /// reflector triangle at every pixel)
        #[arg(long, value_parser = cull_budget, default_value = DEFAULT_CULL_TEXT)]
        cull: CullBudget,
        /// The reference also samples the receiver's BRDF (multiple importance sampling):
        /// converges where glossy surfaces face each other, at the cost of a ray per sample
        #[arg(long)]
        mis: bool,
        /// Seed of the reference's random numbers: two seeds give independent estimates, whose
        /// difference measures its noise
        #[arg(long, default_value_t = 0)]
        seed: u32,
        /// Visibility between reflector and receiver: on, what stands between them casts its
        /// shadow (the reference casts a ray per sample; the SG modes scale their light by the
        /// share of it traced rays find unhidden, from --spp samples a pixel, filtered); off
        /// lets reflectors light receivers through anything
        #[arg(long, value_parser = on_off, default_value = "off", action = clap::ArgAction::Set)]
        visibility: bool,
        /// Resolution of the interreflection: 1, or 0.5 (one pixel in four shaded, the rest
        /// upsampled with depth- and normal-aware weights)
        #[arg(long, value_parser = indirect_scale, default_value = "1")]
        indirect_scale: IndirectScale,
        /// The PNG to write
        #[arg(long)]
        out: PathBuf,
    },
    /// Error image |a − b| of two linear renders (PFM or OpenEXR), and their RMSE and relative RMSE
    Compare {
        a: PathBuf,
        /// The reference
        b: PathBuf,
        #[arg(long)]
        out: PathBuf,
        /// Top of the colour scale (default: the largest error)
        #[arg(long)]
        scale: Option<f64>,
    },
    /// Frame cost of every mode on the default scene and on synthetic scenes of N reflector
    /// triangles, with and without the cost reductions
    Bench {
        /// Also write the figures as JSON here, and a plot of time against N beside it
        #[arg(long, default_value = "bench.json")]
        json: PathBuf,
        /// Frames per measurement (the median is reported)
        #[arg(long, default_value_t = 5)]
        frames: usize,
        /// Image size of the measurements
        #[arg(long, default_value = "512x512")]
        size: String,
        /// Largest synthetic scene (reflector triangles)
        #[arg(long, default_value_t = 16384)]
        max_triangles: u32,
        /// Modes to measure, comma-separated (ltc, taylor or best, exact)
        #[arg(long, value_enum, value_delimiter = ',', default_value = "ltc,taylor,exact")]
        modes: Vec<Mode>,
        /// Budget ε of the cut measurements
        #[arg(long, default_value_t = bench::CULL_EPSILON)]
        cull: f32,
        /// Smallest image half-resolution indirect is measured at (its error is that of
        /// pixels twice as large); 320x240, or the quick profile's own 64x64
        #[arg(long)]
        half_size: Option<String>,
        /// Skip the reference's equal-error measurement
        #[arg(long)]
        no_reference: bool,
        /// The small profile, under 15 minutes on a 2-core software adapter: 64x64, one frame,
        /// best only, N up to 65536 (uncut frames up to 16384, the uncut exact one up to 1024),
        /// half resolution at 64x64, no reference, the JSON document on stdout (overrides
        /// --size, --frames, --modes, --max-triangles)
        #[arg(long)]
        quick: bool,
    },
    /// The interactive viewer in a window (egui); with --frames N it renders N frames, writes
    /// its screenshots and exits
    View {
        /// Scene file (.json), OBJ, or glTF (.gltf, .glb); the built-in room when absent
        #[arg(long)]
        scene: Option<PathBuf>,
        #[arg(long, default_value = "320x240")]
        size: String,
        /// ltc (the paper), taylor or best, exact, reference (progressive Monte Carlo)
        #[arg(long, value_enum, default_value_t = Mode::Taylor)]
        mode: Mode,
        /// full, direct, indirect, or error (|mode − reference| of the indirect light)
        #[arg(long, value_parser = view_output, default_value = "full")]
        output: ViewOutput,
        /// The second mode of the error output
        #[arg(long, value_enum, default_value_t = Mode::Exact)]
        reference: Mode,
        #[arg(long, default_value_t = 1.0)]
        exposure: f32,
        /// Run this many frames with an image on screen, then exit
        #[arg(long)]
        frames: Option<u32>,
        /// With --frames: write the image as shown on screen to this PNG
        #[arg(long)]
        screenshot: Option<PathBuf>,
        /// With --frames: write the whole window to this PNG
        #[arg(long)]
        window_shot: Option<PathBuf>,
        /// Change something every frame, to time frames: none, orbit (camera), light or exposure
        #[arg(long, value_enum, default_value_t = Animate::None)]
        animate: Animate,
        /// The per-tile cut of the reflector hierarchy with budget ε, or off (as for render; the
        /// panel's checkbox)
        #[arg(long, value_parser = cull_budget, default_value = DEFAULT_CULL_TEXT)]
        cull: CullBudget,
        /// Resolution of the interreflection: 1, or 0.5 (one pixel in four shaded, the rest
        /// upsampled with depth- and normal-aware weights)
        #[arg(long, value_parser = indirect_scale, default_value = "1")]
        indirect_scale: IndirectScale,
        /// Visibility between reflector and receiver, on or off (as for render; the panel's
        /// checkbox)
        #[arg(long, value_parser = on_off, default_value = "off", action = clap::ArgAction::Set)]
        visibility: bool,
    },
    /// Write the built-in scene (OBJ, MTL, scene.json) into a folder
    MakeDefaultScene { dir: PathBuf },
    /// PNGs side by side, each `FILE.png` or `FILE.png=caption`, into one figure
    Montage {
        images: Vec<String>,
        #[arg(long)]
        out: PathBuf,
    },
    /// What each approximation of the SG chain costs against the reference, in the indirect
    /// image (the reference makes them one at a time)
    ErrorBudget {
        /// Scene file (.json), OBJ, or glTF; the built-in room when absent
        #[arg(long)]
        scene: Option<PathBuf>,
        #[arg(long, default_value = "96x72")]
        size: String,
        /// Samples per pixel of each reference variant
        #[arg(long, default_value_t = 4096)]
        spp: u32,
        /// Also write the figures as JSON
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// One pixel's indirect light from the shader and from the f64 mirror of its chain
    DebugPixel {
        #[arg(long)]
        scene: Option<PathBuf>,
        #[arg(long, default_value = "80x60")]
        size: String,
        #[arg(long)]
        x: u32,
        #[arg(long)]
        y: u32,
        /// Write the pixel's SG integrals as `integrate` input
        #[arg(long)]
        cases: Option<PathBuf>,
    },
}

/// `--output` of `view`: a light output or `error`.
fn on_off(s: &str) -> Result<bool, String> {
    sgltc::render::settings::parse_on_off(s).ok_or_else(|| format!("invalid value {s:?} (possible values: on, off)"))
}

/// `--cull`'s default as clap writes it: [`sgltc::render::settings::DEFAULT_CULL`], which a
/// test holds it to.
const DEFAULT_CULL_TEXT: &str = "1e-3";

/// `--cull`'s value: a budget, or `None` for off. An alias, so that clap takes what
/// [`cull_budget`] parses as the value rather than making the flag optional.
type CullBudget = Option<f32>;

fn cull_budget(s: &str) -> Result<CullBudget, String> {
    sgltc::render::settings::parse_cull(s)
}

fn indirect_scale(s: &str) -> Result<IndirectScale, String> {
    IndirectScale::parse(s).ok_or_else(|| format!("invalid value {s:?} (possible values: 1, 0.5)"))
}

fn view_output(s: &str) -> Result<ViewOutput, sgltc::app::AppError> {
    ViewOutput::parse(s).ok_or_else(|| sgltc::app::AppError::Option {
        option: "--output",
        problem: format!("invalid value {s:?} (possible values: full, direct, indirect, error)"),
    })
}

/// A failure, with the exit code it maps to (documented in the README):
/// 2 for bad input (flags, files, values), 3 for an output the system would not write
/// (a full disk, no permission), 1 for everything else (no adapter, a GPU error).
pub enum Failure {
    /// Bad input: exit code 2.
    Input(String),
    /// Writing an output failed: exit code 3.
    Io(String),
    /// Anything else: exit code 1.
    Runtime(String),
}

impl From<sgltc::files::WriteError> for Failure {
    fn from(e: sgltc::files::WriteError) -> Failure {
        if e.bad_path {
            Failure::Input(e.to_string())
        } else {
            Failure::Io(e.to_string())
        }
    }
}

impl From<sgltc::plot::PlotError> for Failure {
    fn from(e: sgltc::plot::PlotError) -> Failure {
        match e {
            sgltc::plot::PlotError::Write(w) => w.into(),
            other => Failure::Runtime(other.to_string()),
        }
    }
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Integrate { method, backend, input, lobe } => integrate::run(method, backend, input.as_deref(), lobe),
        Command::BenchAccuracy { count, gpu_batch, seed, json, cpu_only, lobe } => match lobe {
            integrate::Lobe::Sg => bench_accuracy::run(count, gpu_batch, seed, json.as_deref(), cpu_only),
            integrate::Lobe::Asg => bench_accuracy_asg::run(count, gpu_batch, seed, json.as_deref(), cpu_only),
        },
        Command::Render {
            scene,
            mode,
            output,
            size,
            spp,
            exposure,
            hdr,
            out,
            cull,
            mis,
            seed,
            visibility,
            indirect_scale,
        } => render::run(render::RenderArgs {
            scene: scene.as_deref(),
            mode,
            output,
            size: &size,
            spp,
            exposure,
            out: &out,
            hdr: hdr.as_deref(),
            cull,
            mis,
            seed,
            visibility,
            indirect_scale,
        }),
        Command::MakeDefaultScene { dir } => scene_files::run(&dir),
        Command::Montage { images, out } => montage::run(&images, &out),
        Command::View {
            scene,
            size,
            mode,
            output,
            reference,
            exposure,
            frames,
            screenshot,
            window_shot,
            animate,
            cull,
            indirect_scale,
            visibility,
        } => view::run(view::ViewArgs {
            scene: scene.as_deref(),
            size: &size,
            mode,
            output,
            reference,
            exposure,
            frames,
            screenshot: screenshot.as_deref(),
            window_shot: window_shot.as_deref(),
            animate,
            cull,
            indirect_scale,
            visibility,
        }),
        Command::Bench { json, frames, size, max_triangles, modes, cull, no_reference, quick, half_size } => {
            if modes.contains(&Mode::Reference) {
                Err(Failure::Input("--modes takes ltc, taylor, best, exact (the reference is measured apart)".into()))
            } else if quick {
                bench::run(bench::BenchArgs {
                    json: &json,
                    frames: 1,
                    size: "64x64",
                    max_triangles: 65536,
                    modes: vec![Mode::Taylor],
                    cull,
                    reference: false,
                    json_stdout: true,
                    exact_max_triangles: 1024,
                    unculled_max_triangles: 16384,
                    half_size: half_size.as_deref().unwrap_or("64x64"),
                })
            } else {
                bench::run(bench::BenchArgs {
                    json: &json,
                    frames,
                    size: &size,
                    max_triangles,
                    modes,
                    cull,
                    reference: !no_reference,
                    json_stdout: false,
                    exact_max_triangles: u32::MAX,
                    unculled_max_triangles: u32::MAX,
                    half_size: half_size.as_deref().unwrap_or(bench::HALF_MIN_SIZE),
                })
            }
        }
        Command::Compare { a, b, out, scale } => compare::run(&a, &b, &out, scale),
        Command::ErrorBudget { scene, size, spp, json } => {
            error_budget::run(scene.as_deref(), &size, spp, json.as_deref())
        }
        Command::DebugPixel { scene, size, x, y, cases } => {
            debug_pixel::run(scene.as_deref(), &size, x, y, cases.as_deref())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(msg)) => {
            eprintln!("sgltc: {msg}");
            ExitCode::from(2)
        }
        Err(Failure::Io(msg)) => {
            eprintln!("sgltc: {msg}");
            ExitCode::from(3)
        }
        Err(Failure::Runtime(msg)) => {
            eprintln!("sgltc: {msg}");
            ExitCode::FAILURE
        }
    }
}

/// Writes `bytes` to `path` atomically (nothing partial, nothing left behind).
pub fn write_atomic(path: &std::path::Path, bytes: &[u8]) -> Result<(), Failure> {
    Ok(sgltc::files::write_atomic(path, bytes)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cull_flag_defaults_to_the_renderer_default_and_takes_off() {
        assert_eq!(cull_budget(DEFAULT_CULL_TEXT), Ok(Some(sgltc::render::settings::DEFAULT_CULL)));
        assert_eq!(cull_budget("off"), Ok(None));
        for bad in ["1", "-1e-3", "NaN", "inf", "on", ""] {
            assert!(cull_budget(bad).is_err(), "{bad:?} should be refused");
        }
    }
}
