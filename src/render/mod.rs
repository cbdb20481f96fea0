//! The interreflection renderer on wgpu: the same code path headless, in the viewer and in
//! the browser.
//!
//! Per frame, each step only when its inputs changed ([`passes`] has one module per step):
//! 1. cube shadow maps of the point lights;
//! 2. outgoing radiance of every reflector triangle, a diffuse part and one SG per light,
//!    and of every cluster of the reflector hierarchy ([`hierarchy`]);
//! 3. the G-buffer of all receivers;
//! 4. with [`Settings::cull`], per 8×8 tile a cut of the hierarchy: the triangles, and the
//!    clusters standing for many, whose bounded contributions meet the budget ε;
//! 5. for `reference`, more Monte Carlo samples; otherwise the receiver passes: the SG chain
//!    summed over the reflector triangles (or the tile's list) in chunks;
//! 6. direct lighting plus that sum into a linear HDR image;
//! 7. the display transform into an 8-bit image.
//!
//! ```no_run
//! # fn demo(device: &wgpu::Device, queue: &wgpu::Queue) -> Result<(), sgltc::render::RenderError> {
//! use sgltc::render::{Mode, Renderer, RendererOptions, Settings};
//! let scene = sgltc::scene::default_scene::load().expect("the built-in room");
//! let mut renderer = Renderer::new(device, queue, RendererOptions::new(scene, 320, 240))?;
//! renderer.render(&Settings { mode: Mode::Taylor, ..Default::default() })?;
//! // renderer.display_view() is an Rgba8Unorm texture holding sRGB-encoded values.
//! # Ok(()) }
//! ```

pub mod budget;
pub mod camera;
pub mod error;
#[cfg(not(target_arch = "wasm32"))]
pub mod error_budget;
pub mod frame;
pub mod gpu_scene;
pub mod hierarchy;
pub mod mirror;
pub mod occluders;
pub mod output;
pub mod passes;
#[cfg(not(target_arch = "wasm32"))]
pub mod readback;
pub mod resources;
pub mod settings;
pub mod targets;

pub use error::RenderError;
pub use passes::cull::{TileCut, CULL_CAPACITY, CULL_TILE};
pub use passes::receiver::CHUNK;
pub use resources::RendererOptions;
pub use settings::{Approximations, FrameTime, IndirectScale, Mode, Output, Settings};

use crate::gpu::context::Timer;
use crate::gpu::errors::checked;
use crate::scene::{Camera, Material, PointLight, Scene};
use gpu_scene::{UploadCounts, MAX_LIGHTS};
use resources::Resources;

pub use budget::MAX_SIZE;

/// What must be redone before the next image.
#[derive(Clone, Copy, Debug)]
struct Dirty {
    shadows: bool,
    radiance: bool,
    gbuffer: bool,
    reference: bool,
    cull: bool,
}

/// The renderer: a scene on one wgpu device, its passes, and what changed since the last
/// frame. Every method that records GPU work checks it in a validation error scope and
/// returns what wgpu reported (the host's uncaptured-error handler is left alone).
pub struct Renderer {
    res: Resources,
    reference_frames: u32,
    reference_samples: u32,
    last_mode: Option<Mode>,
    /// The reference's approximations and sampling of the last frame: a change restarts its
    /// sums.
    last_estimator: (Approximations, bool, bool),
    last_cull: Option<f32>,
    /// The settings whose SG chain the receiver passes' sums hold, while frames only add
    /// visibility samples to it ([`Settings::chain_visibility`]); `None` otherwise.
    last_chain: Option<Settings>,
    dirty: Dirty,
}

impl Renderer {
    /// Uploads `options.scene` to `device` and builds every pass for an image of
    /// `options.width` × `options.height`, with the embedded tables unless the options name
    /// others.
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, options: RendererOptions) -> Result<Renderer, RenderError> {
        let pieces = options.scene.reflector_pieces() as u64;
        budget::check(&device.limits(), options.width, options.height, pieces)?;
        let log = crate::gpu::errors::ErrorLog::default();
        let res = checked(device, &log, || Resources::new(device, queue, log.clone(), options))?;
        Ok(Renderer {
            res,
            reference_frames: 0,
            reference_samples: 0,
            last_mode: None,
            last_estimator: (Approximations::NONE, false, false),
            last_cull: None,
            last_chain: None,
            dirty: Dirty { shadows: true, radiance: true, gbuffer: true, reference: true, cull: true },
        })
    }

    /// The scene as the renderer has it, in the caller's units.
    pub fn scene(&self) -> &Scene {
        &self.res.scene
    }

    /// The scene in the units the GPU works in ([`resources::unit_scale`]): what the f64
    /// mirrors take, so that they see the numbers the shaders see.
    pub fn gpu_units_scene(&self) -> Scene {
        self.res.scene.scaled(self.res.unit)
    }

    /// Image width and height.
    pub fn size(&self) -> (u32, u32) {
        (self.res.targets.width, self.res.targets.height)
    }

    /// How often each scene buffer was uploaded.
    pub fn uploads(&self) -> UploadCounts {
        self.res.gpu_scene.uploads
    }

    /// Reflector triangles after subdivision.
    pub fn reflector_count(&self) -> u32 {
        self.res.gpu_scene.reflector_count
    }

    /// Reference samples per pixel accumulated so far.
    pub fn reference_samples(&self) -> u32 {
        self.reference_samples
    }

    /// New targets for another image size.
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), RenderError> {
        budget::check(&self.res.device.limits(), width, height, self.reflector_count() as u64)?;
        if (width, height) == self.size() {
            return Ok(());
        }
        self.checked(|r| r.res.resize(width, height))?;
        self.dirty.gbuffer = true;
        self.dirty.reference = true;
        Ok(())
    }

    /// A new camera (checked like a scene file's): the next frame redraws the G-buffer.
    pub fn set_camera(&mut self, camera: Camera) -> Result<(), RenderError> {
        if camera != self.res.scene.camera {
            self.res.scene.check_camera(&camera)?;
            self.res.scene.camera = camera;
            self.dirty.gbuffer = true;
            self.dirty.reference = true;
        }
        Ok(())
    }

    /// New lights: uploads the light buffer only (no geometry).
    pub fn set_lights(&mut self, lights: Vec<PointLight>) -> Result<(), RenderError> {
        if lights.len() > MAX_LIGHTS {
            return Err(RenderError::TooManyLights { count: lights.len(), max: MAX_LIGHTS });
        }
        self.res.set_lights(lights)?;
        self.dirty.shadows = true;
        self.dirty.radiance = true;
        self.dirty.reference = true;
        Ok(())
    }

    /// New material parameters (same count): uploads the material buffer only.
    pub fn set_materials(&mut self, materials: Vec<Material>) -> Result<(), RenderError> {
        let expected = self.res.scene.materials.len();
        if materials.len() != expected {
            return Err(RenderError::MaterialCount { expected, got: materials.len() });
        }
        self.dirty.shadows |= self.res.set_materials(materials)?;
        self.dirty.radiance = true;
        self.dirty.reference = true;
        Ok(())
    }

    /// Re-subdivides the reflectors to a new target edge length.
    pub fn set_reflector_edge(&mut self, edge: f32) -> Result<(), RenderError> {
        if !(edge.is_finite() && edge > 0.0) {
            return Err(RenderError::ReflectorEdge(edge));
        }
        self.set_subdivision(edge, self.res.scene.contact_levels)
    }

    /// Refines the reflectors near other surfaces `levels` times instead (`scene::refine`),
    /// refusing what [`Renderer::set_reflector_edge`] refuses.
    pub fn set_contact_levels(&mut self, levels: u32) -> Result<(), RenderError> {
        let max = crate::scene::file::MAX_CONTACT_LEVELS;
        if levels > max {
            return Err(RenderError::ContactLevels { got: levels, max });
        }
        self.set_subdivision(self.res.scene.reflector_edge, levels)
    }

    /// Subdivides the reflectors anew, keeping the old subdivision if the new one does not fit.
    fn set_subdivision(&mut self, edge: f32, levels: u32) -> Result<(), RenderError> {
        let scene = &mut self.res.scene;
        let previous = (scene.reflector_edge, scene.contact_levels);
        (scene.reflector_edge, scene.contact_levels) = (edge, levels);
        let (w, h) = self.size();
        let fits = self
            .res
            .scene
            .check_reflector_edge()
            .map_err(RenderError::from)
            .and_then(|_| budget::check(&self.res.device.limits(), w, h, self.res.scene.reflector_pieces() as u64));
        if let Err(e) = fits {
            (self.res.scene.reflector_edge, self.res.scene.contact_levels) = previous;
            return Err(e);
        }
        self.checked(|r| r.res.set_reflectors())?;
        self.dirty.radiance = true;
        self.dirty.reference = true;
        Ok(())
    }

    /// Renders one frame into the HDR and display targets (and, in `reference` mode, adds
    /// `reference_samples_per_frame` samples per pixel first).
    pub fn render(&mut self, settings: &Settings) -> Result<(), RenderError> {
        self.checked(|r| r.encode_frame(settings, None))
    }

    /// Builds the pipeline that `settings`' mode draws with (pipelines are built on first
    /// use), so that a timed frame measures drawing, not compiling.
    pub fn prepare(&mut self, settings: &Settings) -> Result<(), RenderError> {
        self.checked(|r| {
            match settings.mode {
                Mode::Reference => r.res.reference.prepare(),
                _ => {
                    r.res.receiver.prepare(settings);
                    if settings.chain_visibility() {
                        r.res.reference.prepare();
                    }
                }
            }
            Ok(())
        })
    }

    /// [`Renderer::render`], then waits: the wall time of submit-and-wait, and the GPU time of
    /// culling, reference samples, receiver and compose passes from timestamp queries where
    /// the device has them.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn render_timed(&mut self, settings: &Settings) -> Result<FrameTime, RenderError> {
        let timer = self.res.timestamps.then(|| Timer::new(&self.res.device, &self.res.queue));
        let start = std::time::Instant::now();
        self.checked(|r| r.encode_frame(settings, timer.as_ref()))?;
        crate::gpu::context::wait(&self.res.device)?;
        let wall = start.elapsed();
        let gpu = match &timer {
            Some(t) => Some(t.read(&self.res.device)?),
            None => None,
        };
        Ok(FrameTime { wall, gpu })
    }

    /// Renders until the reference, or the SG chain's visibility ratio, has `samples` samples
    /// per pixel (otherwise one frame), waiting between frames (native only).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn render_converged(&mut self, settings: &Settings, samples: u32) -> Result<(), RenderError> {
        self.render(settings)?;
        while settings.accumulates() && self.reference_samples < samples {
            crate::gpu::context::wait(&self.res.device)?;
            self.render(settings)?;
        }
        Ok(crate::gpu::context::wait(&self.res.device)?)
    }

    /// Makes the next culled frame rebuild its tile lists, as a moving camera would.
    pub fn invalidate_culling(&mut self) {
        self.dirty.cull = true;
    }

    /// Only the display transform, with a new exposure: the HDR image is left as the last
    /// frame made it, so an exposure change costs one cheap pass instead of a frame.
    pub fn retonemap(&mut self, exposure: f32) -> Result<(), RenderError> {
        self.checked(|r| {
            let mut encoder =
                r.res.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("tonemap") });
            r.res.tonemap.encode(&r.res.queue, &mut encoder, &r.res.targets, exposure);
            r.res.queue.submit([encoder.finish()]);
            Ok(())
        })
    }

    /// The display texture (`Rgba8Unorm` holding sRGB-encoded values), for the viewer.
    pub fn display_view(&self) -> &wgpu::TextureView {
        &self.res.targets.ldr.view
    }

    /// The linear HDR target (`Rgba32Float`, `COPY_SRC`), for viewer passes that read the last
    /// frame (the error view copies it).
    pub fn hdr_texture(&self) -> &wgpu::Texture {
        &self.res.targets.hdr.texture
    }

    /// Runs `work` in an error scope of the renderer's device.
    fn checked(&mut self, work: impl FnOnce(&mut Renderer) -> Result<(), RenderError>) -> Result<(), RenderError> {
        let (device, log) = (self.res.device.clone(), self.res.errors.clone());
        checked(&device, &log, || work(self))
    }

    /// Records and submits one frame: the passes whose inputs changed, then the receiver (or
    /// reference), compose and tonemap passes.
    fn encode_frame(&mut self, settings: &Settings, timer: Option<&Timer>) -> Result<(), RenderError> {
        let estimator = (settings.reference_approximations, settings.reference_mis, settings.visibility);
        if self.last_mode != Some(settings.mode) || self.last_estimator != estimator {
            self.dirty.reference |= settings.accumulates();
            self.last_mode = Some(settings.mode);
            self.last_estimator = estimator;
        }
        // With the chain's visibility, a frame that changes nothing but adds samples keeps the
        // receiver passes' sums: only the visibility ratio converges.
        let chain = Settings { exposure: 1.0, reference_seed: 0, reference_samples_per_frame: 0, ..*settings };
        let d = self.dirty;
        let chain_current = settings.chain_visibility()
            && !(d.reference || d.shadows || d.radiance || d.gbuffer || (d.cull && settings.cull.is_some()))
            && self.last_chain == Some(chain);
        let res = &self.res;
        let mut encoder = res.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        if self.dirty.reference {
            encoder.clear_buffer(&res.reference.sum, 0, None);
            self.reference_frames = 0;
            self.reference_samples = 0;
            self.dirty.reference = false;
        }
        res.write_frame(settings, self.reference_frames);
        let sets = res.set_groups();
        // Culling bounds depend on the reflectors' radiance and on the G-buffer.
        self.dirty.cull |= self.dirty.radiance || self.dirty.gbuffer;
        if self.dirty.shadows {
            res.shadow.encode(&res.queue, &mut encoder, &res.gpu_scene, &res.shadow_faces());
            self.dirty.shadows = false;
        }
        if self.dirty.radiance {
            res.radiance.encode(&mut encoder, &sets, res.gpu_scene.reflector_count)?;
            res.clusters.encode(&mut encoder, &sets, &res.gpu_scene)?;
            self.dirty.radiance = false;
        }
        if self.dirty.gbuffer {
            res.gbuffer.encode(&mut encoder, &sets, &res.targets, &res.gpu_scene);
            self.dirty.gbuffer = false;
        }
        // The GPU time runs from the first of culling, reference samples or receiver passes
        // (whichever takes `begin`) to the end of the compose pass.
        let mut begin = timer.map(|t| t.compute_begin());
        let reference = settings.mode == Mode::Reference;
        if settings.cull.is_some() && !reference && (self.dirty.cull || self.last_cull != settings.cull) {
            res.cull.encode(&mut encoder, &sets, &res.tiles, begin.take())?;
            self.dirty.cull = false;
            self.last_cull = settings.cull;
        }
        let size = (res.targets.width, res.targets.height);
        if settings.output != Output::Direct {
            if !reference && !chain_current {
                let total = if settings.cull.is_some() { res.tiles.capacity } else { res.gpu_scene.reflector_count };
                let chunks = res.receiver.write_chunks(&res.queue, total);
                res.receiver.encode(&mut encoder, &sets, settings, size, chunks, &mut begin)?;
            }
            if settings.accumulates() {
                res.reference.encode(&mut encoder, &sets, size, begin.take())?;
                self.reference_frames += 1;
                self.reference_samples += frame::reference_samples_per_pass(settings);
            }
        }
        self.last_chain = settings.chain_visibility().then_some(chain);
        let started = begin.is_none();
        let compose_ts = timer.map(|t| if started { t.render_end() } else { t.render_writes() });
        res.compose.encode(&mut encoder, &sets, &res.targets, compose_ts);
        if let Some(t) = timer {
            t.resolve(&mut encoder);
        }
        res.tonemap.encode(&res.queue, &mut encoder, &res.targets, settings.exposure);
        res.queue.submit([encoder.finish()]);
        Ok(())
    }
}
