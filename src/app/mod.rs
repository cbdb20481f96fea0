//! The viewer: one eframe app for the native window (`sgltc view`) and the browser demo
//! (`src/web.rs`). It draws with the same [`crate::render::Renderer`] as `sgltc render`, on
//! the wgpu device eframe created, and shows the renderer's display texture through egui.
//!
//! - [`options`]: what the command line or the page asks for;
//! - [`controls`]: the state the panel edits;
//! - [`viewport`]: the GPU side (renderer, shown texture, error view, timing);
//! - [`error_view`]: `|a − b|` of two modes, colour-mapped on the GPU;
//! - [`orbit`]: the orbit/pan/zoom camera;
//! - `panel`: the side panel;
//! - [`lobe_plot`]: the SG and its LTC fits;
//! - [`scene_input`]: scenes from dialogs, paths and dropped files;
//! - [`shot`]: screenshots of the image as shown;
//! - [`clock`]: wall time on both platforms.

pub mod clock;
pub mod controls;
pub mod error;
pub mod error_view;
pub mod lobe_plot;
pub mod options;
pub mod orbit;
mod panel;
pub mod scene_input;
pub mod shot;
pub mod viewport;

use crate::scene::default_scene;
use controls::Controls;
pub use error::AppError;
use options::{Animate, ViewerOptions};
use shot::{Capture, PixelRect};
use std::sync::{Arc, Mutex};
use viewport::{FrameStats, Viewport};

/// What the page (or a test) can learn after each frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameSignal {
    /// Frames with a finished image on screen so far.
    pub frames: u32,
    /// The image on screen, in points (CSS pixels in the browser).
    pub image_rect: Option<[f32; 4]>,
    /// A failure that stops the viewer (no adapter, no renderer).
    pub fatal: Option<String>,
    /// The last message of the panel (scene loaded, bad OBJ, …).
    pub message: String,
    /// Where the scene came from (a path, a dropped file's name, or "default scene").
    pub scene: String,
    /// The adapter in one line ([`adapter_label`]); empty until the renderer has started.
    pub adapter: String,
}

/// Called after every frame with the current [`FrameSignal`] (the browser sets page
/// attributes from it).
pub type FrameHook = Box<dyn FnMut(&FrameSignal)>;

/// How a `--frames` run ended: `Ok` after its screenshots, `Err` with why not.
pub type Outcome = Arc<Mutex<Option<Result<(), AppError>>>>;

/// Where a requested window capture goes.
enum CaptureUse {
    /// The panel's button: the image, to this path (a download in the browser).
    User(std::path::PathBuf),
    /// The end of a `--frames` run.
    Exit,
}

/// The eframe app of the viewer: its renderer, the panel's state and the `--frames` bookkeeping.
pub struct ViewerApp {
    viewport: Option<Viewport>,
    fatal: Option<String>,
    controls: Controls,
    options: ViewerOptions,
    scene_label: String,
    message: String,
    /// "rendering…" has been on screen for one frame: the slow step may run now.
    announced: bool,
    frames: u32,
    times: Vec<FrameStats>,
    capture: Capture,
    capture_use: Option<CaptureUse>,
    image_px: Option<PixelRect>,
    image_rect: Option<egui::Rect>,
    shot_path: String,
    outcome: Outcome,
    hook: Option<FrameHook>,
    last_signal: FrameSignal,
    dropped: Arc<Mutex<Vec<Result<scene_input::InputFile, AppError>>>>,
    drops_expected: usize,
    #[cfg(not(target_arch = "wasm32"))]
    picker: scene_input::Picker,
    #[cfg(not(target_arch = "wasm32"))]
    path_text: String,
}

/// eframe's wgpu set-up with what the renderer needs: the adapter's own limits (storage
/// buffers in fragment shaders, large bindings) and timestamp queries where there are any;
/// in the browser only WebGPU (the renderer needs compute passes and storage buffers).
pub fn wgpu_options() -> egui_wgpu::WgpuConfiguration {
    let mut config = egui_wgpu::WgpuConfiguration::default();
    if let egui_wgpu::WgpuSetup::CreateNew(setup) = &mut config.wgpu_setup {
        setup.device_descriptor = Arc::new(|adapter: &wgpu::Adapter| {
            let timestamps = adapter.features().contains(wgpu::Features::TIMESTAMP_QUERY);
            wgpu::DeviceDescriptor {
                label: Some("sgltc viewer"),
                required_features: if timestamps { wgpu::Features::TIMESTAMP_QUERY } else { wgpu::Features::empty() },
                required_limits: adapter.limits(),
                ..Default::default()
            }
        });
        #[cfg(target_arch = "wasm32")]
        {
            setup.instance_descriptor.backends = wgpu::Backends::BROWSER_WEBGPU;
        }
    }
    config
}

impl ViewerApp {
    /// Loads the options' scene (or the built-in room) and starts the renderer on eframe's device; a failure
    /// is shown in the panel (and reported through `outcome` by a `--frames` run), not returned.
    pub fn new(cc: &eframe::CreationContext<'_>, mut options: ViewerOptions, outcome: Outcome) -> ViewerApp {
        // One look on every platform (the browser would follow the system's light theme).
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        let scene = match options.scene.take() {
            Some(s) => Ok(s),
            None => default_scene::load().map_err(AppError::from),
        };
        let (viewport, fatal, controls) = match scene {
            Ok(scene) => {
                let controls = Controls::new(&scene, &options);
                let vp = match &cc.wgpu_render_state {
                    Some(rs) => Viewport::new(rs, &cc.egui_ctx, scene, options.width, options.height),
                    None => Err(AppError::NoDevice),
                };
                match vp {
                    Ok(v) => (Some(v), None, controls),
                    Err(e) => (None, Some(format!("cannot start the renderer: {e}")), controls),
                }
            }
            Err(e) => (None, Some(e.to_string()), Controls::new(&empty_scene(), &options)),
        };
        ViewerApp {
            viewport,
            fatal,
            controls,
            scene_label: options.scene_label.clone(),
            options,
            message: String::new(),
            announced: false,
            frames: 0,
            times: Vec::new(),
            capture: Capture::default(),
            capture_use: None,
            image_px: None,
            image_rect: None,
            shot_path: "sgltc-view.png".into(),
            outcome,
            hook: None,
            last_signal: FrameSignal::default(),
            dropped: Arc::new(Mutex::new(Vec::new())),
            drops_expected: 0,
            #[cfg(not(target_arch = "wasm32"))]
            picker: scene_input::Picker::new(),
            #[cfg(not(target_arch = "wasm32"))]
            path_text: String::new(),
        }
    }

    /// Installs the per-frame hook (the browser's page signal).
    pub fn with_hook(mut self, hook: FrameHook) -> ViewerApp {
        self.hook = Some(hook);
        self
    }

    /// Timing of every finished step so far.
    pub fn times(&self) -> &[FrameStats] {
        &self.times
    }

    /// Ends a `--frames` run (or, interactively, reports a failure in the panel).
    fn end(&mut self, ctx: &egui::Context, result: Result<(), AppError>) {
        if self.options.frames.is_none() {
            if let Err(e) = result {
                self.message = e.to_string();
            }
            return;
        }
        if let Ok(mut o) = self.outcome.lock() {
            if o.is_some() {
                return; // already ending; the window closes with the next frame
            }
            *o = Some(result);
        }
        print_times(&self.times);
        if let Some(vp) = &self.viewport {
            let u = vp.uploads();
            eprintln!(
                "sgltc view: buffer uploads: geometry {}, reflectors {}, materials {}, lights {}",
                u.geometry, u.reflectors, u.materials, u.lights
            );
        }
        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
    }

    /// Loads a scene into the renderer and the controls; failures go to the panel.
    fn load_scene(&mut self, loaded: Result<(crate::scene::Scene, String), AppError>) {
        let Some(vp) = &mut self.viewport else { return };
        match loaded.and_then(|(scene, label)| {
            let c = scene.clone();
            vp.set_scene(scene).map(|_| (c, label))
        }) {
            Ok((scene, label)) => {
                self.controls.take_scene(&scene);
                self.message = format!("loaded {label}: {} reflector triangles", vp.reflector_count());
                self.scene_label = label;
            }
            Err(e) => self.message = format!("could not load the scene: {e}"),
        }
    }

    /// Files dropped on the window or the page: read (asynchronously in the browser), then
    /// loaded together as one scene.
    fn take_drops(&mut self, ctx: &egui::Context) {
        let files = ctx.input(|i| i.raw.dropped_files.clone());
        if !files.is_empty() {
            self.drops_expected = files.len();
            if let Ok(mut d) = self.dropped.lock() {
                d.clear();
            }
            for f in files {
                let sink = self.dropped.clone();
                #[cfg(not(target_arch = "wasm32"))]
                {
                    // A path on disk: MTL files next to the OBJ are found there.
                    let name = f.path().display().to_string();
                    let read = f
                        .bytes()
                        .map(|bytes| scene_input::InputFile { name: name.clone(), bytes })
                        .map_err(|cause| AppError::Read { name, cause });
                    if let Ok(mut d) = sink.lock() {
                        d.push(read);
                    };
                }
                #[cfg(target_arch = "wasm32")]
                {
                    // The browser gives only the file name and reads asynchronously.
                    let name = f.path().file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
                    let ctx = ctx.clone();
                    wasm_bindgen_futures::spawn_local(async move {
                        let r = f
                            .bytes_async()
                            .await
                            .map(|bytes| scene_input::InputFile { name: name.clone(), bytes })
                            .map_err(|cause| AppError::Read { name, cause });
                        if let Ok(mut d) = sink.lock() {
                            d.push(r);
                        }
                        ctx.request_repaint();
                    });
                }
            }
        }
        if self.drops_expected == 0 {
            return;
        }
        let ready = self.dropped.lock().map(|d| d.len() >= self.drops_expected).unwrap_or(true);
        if !ready {
            return;
        }
        self.drops_expected = 0;
        let got: Vec<_> = self.dropped.lock().map(|mut d| std::mem::take(&mut *d)).unwrap_or_default();
        let files: Result<Vec<_>, AppError> = got.into_iter().collect();
        let loaded = files.and_then(|files| self.scene_from_drop(&files));
        self.load_scene(loaded);
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn scene_from_drop(&self, files: &[scene_input::InputFile]) -> Result<(crate::scene::Scene, String), AppError> {
        // One OBJ or scene file dropped from disk: load it from there (its MTL beside it).
        if let [one] = files {
            return scene_input::from_path(std::path::Path::new(&one.name));
        }
        scene_input::from_files(files)
    }

    #[cfg(target_arch = "wasm32")]
    fn scene_from_drop(&self, files: &[scene_input::InputFile]) -> Result<(crate::scene::Scene, String), AppError> {
        scene_input::from_files(files)
    }

    /// The image at its pixel size (smaller only if it does not fit) or, when asked, scaled to
    /// the viewport; aligned to physical pixels so that at its size the screen shows exactly
    /// the rendered pixels; drags move the camera.
    fn image(&mut self, ui: &mut egui::Ui) {
        self.status(ui);
        let Some(vp) = &mut self.viewport else {
            ui.centered_and_justified(|ui| {
                ui.colored_label(egui::Color32::LIGHT_RED, self.fatal.clone().unwrap_or_default());
            });
            return;
        };
        let avail = ui.available_rect_before_wrap();
        let ppp = ui.ctx().pixels_per_point();
        let (w, h) = vp.size();
        let full = egui::vec2(w as f32, h as f32) / ppp;
        let fits = (avail.width() / full.x).min(avail.height() / full.y);
        let scale = if self.controls.fit_to_view { fits.max(0.05) } else { fits.clamp(0.05, 1.0) };
        let size = full * scale;
        let snap = |v: f32| (v * ppp).round() / ppp;
        let min = egui::pos2(
            snap((avail.center().x - 0.5 * size.x).max(avail.min.x)),
            snap((avail.center().y - 0.5 * size.y).max(avail.min.y)),
        );
        let rect = egui::Rect::from_min_size(min, size);
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let texture = vp.texture();
        let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
        ui.painter().image(texture, rect, uv, egui::Color32::WHITE);
        self.image_rect = Some(rect);
        self.image_px = Some(PixelRect {
            x: (rect.min.x * ppp).round() as u32,
            y: (rect.min.y * ppp).round() as u32,
            width: (size.x * ppp).round() as u32,
            height: (size.y * ppp).round() as u32,
        });

        // Camera: drag to orbit, right/middle or shift-drag to pan, wheel or pinch to zoom,
        // double-click to go back to the scene's camera.
        let height = rect.height().max(1.0);
        let delta = response.drag_delta() / height;
        let shift = ui.input(|i| i.modifiers.shift);
        if response.dragged_by(egui::PointerButton::Primary) && !shift {
            self.controls.orbit.rotate(delta.x, delta.y);
        } else if response.dragged_by(egui::PointerButton::Secondary)
            || response.dragged_by(egui::PointerButton::Middle)
            || (response.dragged_by(egui::PointerButton::Primary) && shift)
        {
            self.controls.orbit.pan(delta.x, delta.y);
        }
        if response.hovered() {
            let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            let factor = (-scroll * 0.002).exp() / pinch;
            if factor != 1.0 {
                self.controls.orbit.zoom(factor, vp.extent());
            }
        }
        if response.double_clicked() {
            self.controls.orbit = orbit::Orbit::from_camera(&vp.scene().camera);
        }
    }

    /// One line above the image: what the viewer is doing (never drawn over the image, so
    /// screenshots hold only rendered pixels).
    fn status(&self, ui: &mut egui::Ui) {
        let Some(vp) = &self.viewport else { return };
        let c = &self.controls;
        let text = if vp.busy() || self.announced || vp.needs_work(c) {
            "rendering…".to_string()
        } else if let Some(t) = vp.last {
            format!("idle · last frame {:.1} ms", t.wall * 1e3)
        } else {
            String::new()
        };
        ui.label(text);
    }

    /// At most one renderer step per UI frame, after one frame that says "rendering…".
    fn work(&mut self, ctx: &egui::Context) {
        let Some(vp) = &mut self.viewport else { return };
        if self.options.frames.is_some_and(|n| self.frames >= n) {
            // A --frames run is over: hold the image for its screenshot.
            return;
        }
        if self.options.animate != Animate::None && !vp.busy() && !vp.needs_work(&self.controls) && self.frames > 0 {
            animate(&mut self.controls, self.options.animate);
        }
        if vp.needs_work(&self.controls) {
            if !self.announced {
                self.announced = true;
                ctx.request_repaint();
                return;
            }
            self.announced = false;
            if let Err(e) = vp.step(&self.controls) {
                vp.sync_controls(&mut self.controls);
                self.end(ctx, Err(e));
            }
            ctx.request_repaint();
        }
    }

    /// Frame counting, `--frames` screenshots and exit, and the page signal.
    fn after_frame(&mut self, ctx: &egui::Context) {
        let Some(vp) = &mut self.viewport else {
            if let Some(f) = self.fatal.clone() {
                self.end(ctx, Err(AppError::Start(f)));
            }
            self.signal();
            return;
        };
        let finished = vp.take_finished();
        let idle = !vp.busy() && !vp.needs_work(&self.controls) && !self.announced;
        if let Some(stats) = finished {
            self.times.push(stats);
            if self.options.frames.is_some() {
                print_frame(self.times.len(), &stats);
            }
            self.frames += 1;
        } else if idle && self.frames > 0 && self.options.frames.is_some() && !self.capture.pending() {
            self.frames += 1;
        }
        if let Some(image) = self.capture.take() {
            let result = self.use_capture(&image);
            match self.capture_use.take() {
                Some(CaptureUse::Exit) => {
                    let result = result.map(|m| {
                        if !m.is_empty() {
                            eprintln!("sgltc view: {m}");
                        }
                    });
                    self.end(ctx, result)
                }
                _ => {
                    self.message = result.unwrap_or_else(|e| e.to_string());
                }
            }
        }
        if let Some(n) = self.options.frames {
            if self.frames >= n && !self.capture.pending() && self.capture_use.is_none() {
                if self.options.screenshot.is_some() || self.options.window_shot.is_some() {
                    self.capture_use = Some(CaptureUse::Exit);
                    self.capture.request(ctx);
                } else {
                    self.end(ctx, Ok(()));
                }
            }
            ctx.request_repaint();
        }
        self.signal();
    }

    /// Writes a window capture where it was asked for; `Ok` says what was written.
    fn use_capture(&self, image: &egui::ColorImage) -> Result<String, AppError> {
        let rect = self.image_px.ok_or_else(|| AppError::Screenshot("no image on screen".into()))?;
        match &self.capture_use {
            Some(CaptureUse::User(path)) => shot::save(&shot::crop(image, rect)?, path),
            Some(CaptureUse::Exit) => {
                let mut done = Vec::new();
                if let Some(p) = &self.options.screenshot {
                    done.push(shot::save(&shot::crop(image, rect)?, p)?);
                }
                if let Some(p) = &self.options.window_shot {
                    done.push(shot::save(&shot::window_rgb(image), p)?);
                }
                Ok(done.join(", "))
            }
            None => Err(AppError::Screenshot("no screenshot was asked for".into())),
        }
    }

    fn signal(&mut self) {
        let Some(hook) = &mut self.hook else { return };
        let s = FrameSignal {
            frames: self.frames,
            image_rect: self.image_rect.map(|r| [r.min.x, r.min.y, r.width(), r.height()]),
            fatal: self.fatal.clone(),
            message: self.message.clone(),
            scene: self.scene_label.clone(),
            adapter: self.viewport.as_ref().map(|v| adapter_label(&v.gpu)).unwrap_or_default(),
        };
        if s != self.last_signal {
            hook(&s);
            self.last_signal = s;
        }
    }
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.take_drops(&ctx);
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(picked) = self.picker.poll() {
            match picked {
                Some(path) => self.load_scene(scene_input::from_path(&path)),
                None => {
                    self.message =
                        "no file picked (the dialog needs xdg-desktop-portal or zenity; you can type a path or drop a file)"
                            .into()
                }
            }
        }
        egui::Panel::left("controls").resizable(true).default_size(330.0).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| self.panel(ui));
        });
        self.work(&ctx);
        egui::CentralPanel::default_margins().show(ui, |ui| self.image(ui));
        self.after_frame(&ctx);
    }
}

/// The adapter in one line; browsers may keep its name to themselves.
pub fn adapter_label(gpu: &crate::gpu::Gpu) -> String {
    if gpu.info.name.is_empty() {
        format!("unnamed adapter ({:?}, {:?})", gpu.info.backend, gpu.info.device_type)
    } else {
        gpu.describe()
    }
}

/// One frame's change of `--animate`.
fn animate(c: &mut Controls, a: Animate) {
    match a {
        Animate::None => {}
        Animate::Orbit => c.orbit.spin(0.05),
        Animate::Exposure => c.exposure = if c.exposure > 4.0 { 0.5 } else { c.exposure * 1.25 },
        Animate::Light => {
            if let Some(l) = c.lights.first_mut() {
                let r = glam::Vec2::new(l.position.x - c.orbit.target.x, l.position.z - c.orbit.target.z);
                let turned = glam::Vec2::from_angle(0.1).rotate(r);
                l.position.x = c.orbit.target.x + turned.x;
                l.position.z = c.orbit.target.z + turned.y;
            }
        }
    }
}

/// One finished step of a `--frames` run, on stderr as it happens.
fn print_frame(n: usize, t: &FrameStats) {
    let gpu = t.gpu.map(|g| format!(", GPU {:.1} ms", g * 1e3)).unwrap_or_default();
    eprintln!("sgltc view: frame {n} ({} render(s)): {:.1} ms wall{gpu}", t.renders, t.wall * 1e3);
}

/// The median frame time of a `--frames` run over the frames after the first (which also
/// compiles pipelines), on stderr.
fn print_times(times: &[FrameStats]) {
    if times.is_empty() {
        return;
    }
    let ms = |s: f64| s * 1e3;
    let rest = if times.len() > 1 { &times[1..] } else { times };
    let median = |mut v: Vec<f64>| {
        v.sort_by(|a, b| a.total_cmp(b));
        v[v.len() / 2]
    };
    let wall = median(rest.iter().map(|t| t.wall).collect());
    let gpu: Vec<f64> = rest.iter().filter_map(|t| t.gpu).collect();
    let gpu = if gpu.is_empty() { String::new() } else { format!(", GPU {:.1} ms", ms(median(gpu))) };
    eprintln!("sgltc view: median frame time over {} frame(s): {:.1} ms wall{gpu}", rest.len(), ms(wall));
}

/// A stand-in scene for the controls when none could be loaded (the panel shows why).
fn empty_scene() -> crate::scene::Scene {
    crate::scene::Scene {
        meshes: Vec::new(),
        materials: Vec::new(),
        camera: crate::scene::Camera { eye: glam::Vec3::Z, target: glam::Vec3::ZERO, up: glam::Vec3::Y, fov_y: 45.0 },
        lights: Vec::new(),
        reflector_edge: 1.0,
        contact_levels: 0,
    }
}
