//! The GPU side of the viewer: the [`Renderer`] on eframe's own device, the texture egui
//! shows, the error view, and frame timing.
//!
//! Frames are slow on software adapters (seconds), so nothing is rendered unless something
//! changed: each UI frame does at most one step of work ([`Viewport::step`]), and the
//! `reference` mode adds samples only until it reaches its cap.

use super::clock;
use super::controls::{Choices, Controls};
use super::error::AppError;
use super::error_view::{ErrorView, Slot};
use super::options::ViewOutput;
use crate::gpu::Gpu;
use crate::math::sg_table::SgTable;
use crate::render::{gpu_scene::UploadCounts, Mode, Output, RenderError, Renderer, RendererOptions, Settings};
use crate::scene::Scene;
use std::sync::{Arc, Mutex};

/// How long the last finished step took.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameStats {
    /// Submit to completion on the CPU clock, seconds.
    pub wall: f64,
    /// The receiver passes on the GPU clock, seconds, where the adapter has timestamps.
    pub gpu: Option<f64>,
    /// Renderer frames in the step (two for a fresh error image; none when only the display
    /// transform or the error colouring ran).
    pub renders: u32,
}

/// Which texture egui shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Shown {
    Display,
    Error,
}

/// What the renderer's display image was made from: when it equals the wanted one, only
/// the reference (accumulation) or the exposure (display transform) can still need work.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct LightKey {
    generation: u64,
    mode: Mode,
    output: Output,
    choices: Choices,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct ErrorKey {
    generation: u64,
    a: Mode,
    b: Mode,
    choices: Choices,
}

/// A step submitted in the browser, where completion arrives by callback.
struct InFlight {
    start: f64,
    renders: u32,
    done: Arc<Mutex<Option<f64>>>,
}

/// The GPU side of the viewer: the renderer on eframe's device, the texture egui shows and the error view.
pub struct Viewport {
    /// eframe's adapter, device and queue.
    pub gpu: Gpu,
    renderer: Renderer,
    table: SgTable,
    render_state: egui_wgpu::RenderState,
    ctx: egui::Context,
    error: Option<ErrorView>,
    texture: egui::TextureId,
    /// `(what, targets generation)` the egui texture points at.
    registered: (Shown, u64),
    targets_generation: u64,
    /// Bumped by every change of what the image depends on (lights, camera, …).
    generation: u64,
    light_key: Option<LightKey>,
    error_key: Option<ErrorKey>,
    shown: Shown,
    toned_exposure: f32,
    drawn_error_scale: f32,
    in_flight: Option<InFlight>,
    finished: Option<FrameStats>,
    /// Timing of the last finished step.
    pub last: Option<FrameStats>,
    /// RMSE and relative RMSE of the error view (native only).
    pub error_rmse: Option<(f64, f64)>,
}

impl Viewport {
    /// A renderer for `scene` at `width × height` on eframe's device, its display image registered with egui.
    pub fn new(
        render_state: &egui_wgpu::RenderState,
        ctx: &egui::Context,
        scene: Scene,
        width: u32,
        height: u32,
    ) -> Result<Viewport, AppError> {
        let gpu =
            Gpu::from_device(render_state.adapter.clone(), render_state.device.clone(), render_state.queue.clone());
        let table = SgTable::embedded().map_err(|e| RenderError::Table(e.to_string()))?;
        let options = RendererOptions { sg_table: Some(table.clone()), ..RendererOptions::new(scene, width, height) };
        let renderer = Renderer::new(&gpu.device, &gpu.queue, options)?;
        let texture = render_state.renderer.write().register_native_texture(
            &gpu.device,
            renderer.display_view(),
            wgpu::FilterMode::Nearest,
        );
        Ok(Viewport {
            gpu,
            renderer,
            table,
            render_state: render_state.clone(),
            ctx: ctx.clone(),
            error: None,
            texture,
            registered: (Shown::Display, 0),
            targets_generation: 0,
            generation: 0,
            light_key: None,
            error_key: None,
            shown: Shown::Display,
            toned_exposure: f32::NAN,
            drawn_error_scale: f32::NAN,
            in_flight: None,
            finished: None,
            last: None,
            error_rmse: None,
        })
    }

    /// The SG→LTC table the renderer uses (the lobe plot shows its fits).
    pub fn table(&self) -> &SgTable {
        &self.table
    }

    /// The scene as the renderer has it.
    pub fn scene(&self) -> &Scene {
        self.renderer.scene()
    }

    /// Image width and height in pixels.
    pub fn size(&self) -> (u32, u32) {
        self.renderer.size()
    }

    /// How often each scene buffer was uploaded.
    pub fn uploads(&self) -> UploadCounts {
        self.renderer.uploads()
    }

    /// Reflector triangles after subdivision.
    pub fn reflector_count(&self) -> u32 {
        self.renderer.reflector_count()
    }

    /// Reference samples per pixel accumulated so far.
    pub fn reference_samples(&self) -> u32 {
        self.renderer.reference_samples()
    }

    /// Diagonal of the scene's bounds (zoom limits).
    pub fn extent(&self) -> f32 {
        let (lo, hi) = self.renderer.scene().bounds();
        (hi - lo).length().max(1e-3)
    }

    /// Replaces the scene: a new renderer, so new geometry buffers (the one change that
    /// needs them).
    pub fn set_scene(&mut self, scene: Scene) -> Result<(), AppError> {
        let (w, h) = self.size();
        let options = RendererOptions { sg_table: Some(self.table.clone()), ..RendererOptions::new(scene, w, h) };
        self.renderer = Renderer::new(&self.gpu.device, &self.gpu.queue, options)?;
        self.targets_generation += 1;
        self.generation += 1;
        self.light_key = None;
        self.error_key = None;
        self.error = None;
        Ok(())
    }

    /// Puts back into `c` what the renderer really has, after a change it refused.
    pub fn sync_controls(&self, c: &mut Controls) {
        let s = self.renderer.scene();
        c.lights = s.lights.clone();
        c.materials = s.materials.clone();
        c.reflector_edge = s.reflector_edge;
        c.contact_levels = s.contact_levels;
        (c.width, c.height) = self.size();
    }

    /// Whether a step would do anything (so the panel can say "rendering…" first).
    pub fn needs_work(&self, c: &Controls) -> bool {
        if self.in_flight.is_some() {
            return false;
        }
        if self.differs(c) {
            return true;
        }
        match c.output {
            ViewOutput::Light(output) => {
                let key = LightKey { generation: self.generation, mode: c.mode, output, choices: c.choices() };
                self.light_key != Some(key)
                    || self.shown != Shown::Display
                    || self.accumulating(c, c.mode, output)
                    || self.toned_exposure != c.exposure
            }
            ViewOutput::Error => {
                let key =
                    ErrorKey { generation: self.generation, a: c.mode, b: c.error_reference, choices: c.choices() };
                self.error_key != Some(key)
                    || self.shown != Shown::Error
                    || progressive(c.mode, c.error_reference)
                        .is_some_and(|(m, _)| self.accumulating(c, m, Output::Indirect))
                    || self.drawn_error_scale != c.error_scale
            }
        }
    }

    /// Whether the reference, or the chain's visibility ratio, would still add samples.
    fn accumulating(&self, c: &Controls, mode: Mode, output: Output) -> bool {
        c.settings(mode, output).accumulates() && self.renderer.reference_samples() < c.reference_cap
    }

    /// Whether `c` asks for scene changes the renderer does not have yet.
    fn differs(&self, c: &Controls) -> bool {
        let s = self.renderer.scene();
        (c.width, c.height) != self.size()
            || c.lights != s.lights
            || c.materials != s.materials
            || c.reflector_edge != s.reflector_edge
            || c.contact_levels != s.contact_levels
            || c.orbit.camera() != s.camera
    }

    /// Pushes changed controls into the renderer, each through its cheapest call.
    fn apply(&mut self, c: &Controls) -> Result<(), AppError> {
        if (c.width, c.height) != self.size() {
            self.renderer.resize(c.width, c.height)?;
            self.error = None;
            self.targets_generation += 1;
            self.generation += 1;
        }
        if c.lights != self.renderer.scene().lights {
            self.renderer.set_lights(c.lights.clone())?;
            self.generation += 1;
        }
        if c.materials != self.renderer.scene().materials {
            self.renderer.set_materials(c.materials.clone())?;
            self.generation += 1;
        }
        if c.reflector_edge != self.renderer.scene().reflector_edge {
            self.renderer.set_reflector_edge(c.reflector_edge)?;
            self.generation += 1;
        }
        if c.contact_levels != self.renderer.scene().contact_levels {
            self.renderer.set_contact_levels(c.contact_levels)?;
            self.generation += 1;
        }
        let camera = c.orbit.camera();
        if camera != self.renderer.scene().camera {
            self.renderer.set_camera(camera)?;
            self.generation += 1;
        }
        Ok(())
    }

    /// Does at most one step of work: a frame (or the two of a fresh error image), more
    /// reference samples, or only the display transform. In the browser the step completes
    /// later; [`Viewport::take_finished`] reports it once it has.
    pub fn step(&mut self, c: &Controls) -> Result<(), AppError> {
        self.poll();
        if self.in_flight.is_some() || !self.needs_work(c) {
            return Ok(());
        }
        self.apply(c)?;
        let start = clock::now();
        let mut stats = FrameStats::default();
        match c.output {
            ViewOutput::Light(output) => self.step_light(c, output, &mut stats)?,
            ViewOutput::Error => self.step_error(c, &mut stats)?,
        }
        self.finish(start, stats);
        Ok(())
    }

    fn step_light(&mut self, c: &Controls, output: Output, stats: &mut FrameStats) -> Result<(), AppError> {
        let key = LightKey { generation: self.generation, mode: c.mode, output, choices: c.choices() };
        let settings = c.settings(c.mode, output);
        if self.light_key != Some(key) || self.accumulating(c, c.mode, output) {
            self.frame(&settings, stats)?;
            self.light_key = Some(key);
            self.error_key = None;
            self.toned_exposure = c.exposure;
        } else if self.toned_exposure != c.exposure {
            self.renderer.retonemap(c.exposure)?;
            self.toned_exposure = c.exposure;
        }
        self.shown = Shown::Display;
        Ok(())
    }

    fn step_error(&mut self, c: &Controls, stats: &mut FrameStats) -> Result<(), AppError> {
        let (w, h) = self.size();
        if self.error.as_ref().is_none_or(|v| (v.width, v.height) != (w, h)) {
            self.error = Some(ErrorView::new(&self.gpu, w, h)?);
            self.targets_generation += 1;
            self.error_key = None;
        }
        let key = ErrorKey { generation: self.generation, a: c.mode, b: c.error_reference, choices: c.choices() };
        let progressive = progressive(c.mode, c.error_reference);
        let mut drew = false;
        if self.error_key != Some(key) {
            // The image rendered once first, then the progressive one (if any) last, so
            // that later steps keep accumulating it.
            let (first, first_slot, last) = match progressive {
                Some((m, Slot::A)) => (c.error_reference, Slot::B, Some((m, Slot::A))),
                Some((m, Slot::B)) => (c.mode, Slot::A, Some((m, Slot::B))),
                None => (c.mode, Slot::A, None),
            };
            self.frame(&c.settings(first, Output::Indirect), stats)?;
            self.capture(first_slot);
            match last {
                Some((m, slot)) => {
                    self.frame(&c.settings(m, Output::Indirect), stats)?;
                    self.capture(slot);
                }
                None if c.error_reference != c.mode => {
                    self.frame(&c.settings(c.error_reference, Output::Indirect), stats)?;
                    self.capture(Slot::B);
                }
                None => self.capture(Slot::B),
            }
            self.error_key = Some(key);
            self.light_key = None;
            drew = true;
        } else if let Some((m, slot)) = progressive.filter(|(m, _)| self.accumulating(c, *m, Output::Indirect)) {
            self.frame(&c.settings(m, Output::Indirect), stats)?;
            self.capture(slot);
            drew = true;
        }
        if drew || self.drawn_error_scale != c.error_scale || self.shown != Shown::Error {
            if let Some(v) = &self.error {
                v.draw(&self.gpu, c.error_scale);
            }
            self.drawn_error_scale = c.error_scale;
        }
        if drew {
            self.error_rmse = self.read_rmse();
        }
        self.shown = Shown::Error;
        Ok(())
    }

    fn capture(&self, slot: Slot) {
        if let Some(v) = &self.error {
            v.capture(&self.gpu, &self.renderer, slot);
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn read_rmse(&self) -> Option<(f64, f64)> {
        self.error.as_ref().and_then(|v| v.rmse(&self.gpu).ok())
    }

    #[cfg(target_arch = "wasm32")]
    fn read_rmse(&self) -> Option<(f64, f64)> {
        None
    }

    /// One renderer frame: natively timed and waited for; in the browser only submitted.
    #[cfg(not(target_arch = "wasm32"))]
    fn frame(&mut self, settings: &Settings, stats: &mut FrameStats) -> Result<(), AppError> {
        let t = self.renderer.render_timed(settings)?;
        stats.renders += 1;
        stats.wall += t.wall.as_secs_f64();
        // A zero reading means the adapter's timestamps do not tick: shown as n/a.
        if let Some(g) = t.gpu.filter(|g| !g.is_zero()) {
            stats.gpu = Some(stats.gpu.unwrap_or(0.0) + g.as_secs_f64());
        }
        Ok(())
    }

    #[cfg(target_arch = "wasm32")]
    fn frame(&mut self, settings: &Settings, stats: &mut FrameStats) -> Result<(), AppError> {
        self.renderer.render(settings)?;
        stats.renders += 1;
        Ok(())
    }

    /// Natively the step is done; in the browser, completion is a queue callback.
    #[cfg(not(target_arch = "wasm32"))]
    fn finish(&mut self, start: f64, mut stats: FrameStats) {
        let _ = self.gpu.wait();
        if stats.renders == 0 {
            stats.wall = clock::now() - start;
        }
        self.finished = Some(stats);
        self.last = Some(stats);
    }

    #[cfg(target_arch = "wasm32")]
    fn finish(&mut self, start: f64, stats: FrameStats) {
        let done = Arc::new(Mutex::new(None));
        let sink = done.clone();
        let ctx = self.ctx.clone();
        self.gpu.queue.on_submitted_work_done(move || {
            if let Ok(mut d) = sink.lock() {
                *d = Some(clock::now());
            }
            ctx.request_repaint();
        });
        self.in_flight = Some(InFlight { start, renders: stats.renders, done });
    }

    /// Moves a completed in-flight step to `finished`.
    fn poll(&mut self) {
        let Some(f) = &self.in_flight else { return };
        let end = f.done.lock().ok().and_then(|d| *d);
        if let Some(end) = end {
            let stats = FrameStats { wall: end - f.start, gpu: None, renders: f.renders };
            self.in_flight = None;
            self.finished = Some(stats);
            self.last = Some(stats);
        }
    }

    /// The step that completed since the last call, if any: its image is what egui shows
    /// from this frame on.
    pub fn take_finished(&mut self) -> Option<FrameStats> {
        self.poll();
        self.finished.take()
    }

    /// Whether a submitted step is still running (browser).
    pub fn busy(&self) -> bool {
        self.in_flight.is_some()
    }

    /// The egui texture of the current image, pointing at the right GPU texture.
    pub fn texture(&mut self) -> egui::TextureId {
        let want = (self.shown, self.targets_generation);
        if self.registered != want {
            let view = match (&self.error, self.shown) {
                (Some(v), Shown::Error) => &v.out_view,
                _ => self.renderer.display_view(),
            };
            self.render_state.renderer.write().update_egui_texture_from_wgpu_texture(
                &self.gpu.device,
                view,
                wgpu::FilterMode::Nearest,
                self.texture,
            );
            self.registered = want;
        }
        self.texture
    }

    /// The context the viewport repaints (browser callbacks).
    pub fn ctx(&self) -> &egui::Context {
        &self.ctx
    }
}

/// The reference-mode image of an error pair and its slot, if exactly one is `reference`.
fn progressive(a: Mode, b: Mode) -> Option<(Mode, Slot)> {
    match (a == Mode::Reference, b == Mode::Reference) {
        (true, false) => Some((a, Slot::A)),
        (false, true) => Some((b, Slot::B)),
        _ => None,
    }
}
