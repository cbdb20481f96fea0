//! `sgltc view`: the interactive viewer (src/app/) in a native window. With `--frames N` it
//! runs N frames through the same loop, writes its screenshots and exits: the viewer test
//! and the frame-time measurement use that.

use super::render::{check_writable, load_scene, parse_size};
use super::Failure;
use sgltc::app::options::{Animate, ViewOutput, ViewerOptions};
use sgltc::app::{wgpu_options, Outcome, ViewerApp};
use sgltc::render::{IndirectScale, Mode};
use std::path::Path;
use std::sync::{Arc, Mutex};

pub struct ViewArgs<'a> {
    pub scene: Option<&'a Path>,
    pub size: &'a str,
    pub mode: Mode,
    pub output: ViewOutput,
    pub reference: Mode,
    pub exposure: f32,
    pub frames: Option<u32>,
    pub screenshot: Option<&'a Path>,
    pub window_shot: Option<&'a Path>,
    pub animate: Animate,
    pub cull: Option<f32>,
    pub indirect_scale: IndirectScale,
    pub visibility: bool,
}

pub fn run(args: ViewArgs) -> Result<(), Failure> {
    let (width, height) = parse_size(args.size)?;
    if (args.screenshot.is_some() || args.window_shot.is_some()) && args.frames.is_none() {
        return Err(Failure::Input("--screenshot and --window-shot need --frames N".into()));
    }
    for (p, flag) in [(args.screenshot, "--screenshot"), (args.window_shot, "--window-shot")] {
        if let Some(p) = p {
            super::render::check_extension(p, "png", flag)?;
            check_writable(p)?;
        }
    }
    let scene = match args.scene {
        Some(p) => Some(load_scene(Some(p))?),
        None => None,
    };
    let options = ViewerOptions {
        scene,
        scene_label: args.scene.map(|p| p.display().to_string()).unwrap_or_else(|| "default scene".into()),
        width,
        height,
        mode: args.mode,
        output: args.output,
        error_reference: args.reference,
        exposure: args.exposure,
        frames: args.frames,
        screenshot: args.screenshot.map(Path::to_path_buf),
        window_shot: args.window_shot.map(Path::to_path_buf),
        animate: args.animate,
        cull: args.cull,
        indirect_scale: args.indirect_scale,
        visibility: args.visibility,
    };
    options.validate().map_err(|e| Failure::Input(e.to_string()))?;
    // Room for the panel beside the image at its pixel size.
    let inner = [(width as f32 + 370.0).max(900.0), (height as f32 + 40.0).max(720.0)];
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default().with_title("sgltc viewer").with_inner_size(inner),
        renderer: eframe::Renderer::Wgpu,
        wgpu_options: wgpu_options(),
        ..Default::default()
    };
    let outcome: Outcome = Arc::new(Mutex::new(None));
    let sink = outcome.clone();
    let frames = args.frames;
    eframe::run_native("sgltc viewer", native, Box::new(move |cc| Ok(Box::new(ViewerApp::new(cc, options, sink)))))
        .map_err(|e| {
            Failure::Runtime(format!(
                "cannot open the viewer window ({e}); the viewer needs a display (X11 or Wayland; headless, \
                 run it under xvfb-run -a, from apt-get install -y xvfb xauth) and a GPU adapter: {}",
                sgltc::gpu::errors::INSTALL_HINT
            ))
        })?;
    let result = outcome.lock().ok().and_then(|mut o| o.take());
    match (frames, result) {
        (_, Some(Err(e))) => Err(Failure::Runtime(e.to_string())),
        (Some(_), None) => Err(Failure::Runtime("the viewer window closed before its frames were done".into())),
        _ => Ok(()),
    }
}
