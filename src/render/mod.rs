//! The interreflection renderer on wgpu: the same code path headless, in the viewer and in
//! the browser.
//!
//! Per frame, each step only when its inputs changed:
//! 1. cube shadow maps of the point lights (`wgsl/shadow_depth.wgsl`);
//! 2. outgoing radiance of every reflector triangle, a diffuse part and one SG per light
//!    (`wgsl/radiance.wgsl`, compute);
//! 3. the G-buffer of all receivers (`wgsl/gbuffer.wgsl`);
//! 4. with `Settings::cull`, per 16×16 tile the list of reflector triangles whose bounded
//!    contribution matters (`wgsl/cull.wgsl`, compute);
//! 5. for `reference`, more Monte Carlo samples (`wgsl/reference_accumulate.wgsl`, compute);
//!    otherwise the receiver passes: the SG chain summed over the reflector triangles (or the
//!    tile's list) in chunks of [`CHUNK`] into a buffer (`wgsl/shade.wgsl` `fs_indirect`, one
//!    pipeline per method);
//! 6. direct lighting plus that sum into a linear HDR image (`fs_compose`);
//! 7. the display transform into an 8-bit image (`wgsl/tonemap.wgsl`).

pub mod camera;
pub mod chain;
pub mod gpu_scene;
pub mod output;
mod pipelines;
pub mod targets;

use crate::gpu::Gpu;
use crate::math::sg_table::SgTable;
use crate::scene::{Camera, Material, PointLight, Scene};
use bytemuck::{Pod, Zeroable};
use gpu_scene::{GpuScene, UploadCounts, MAX_LIGHTS};
use pipelines::{Pipelines, CHUNK_STRIDE};
use std::fmt;
use targets::Targets;

/// How the interreflection is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    /// The paper: one LTC per λ.
    Ltc,
    /// sgltc's `taylor` method (`best`).
    Taylor,
    /// The same SG chain with the SG integrals exact.
    Exact,
    /// Monte Carlo with the true BRDFs and no SGs, progressive.
    Reference,
}

impl Mode {
    pub const ALL: [Mode; 4] = [Mode::Ltc, Mode::Taylor, Mode::Exact, Mode::Reference];

    pub fn name(self) -> &'static str {
        match self {
            Mode::Ltc => "ltc",
            Mode::Taylor => "taylor",
            Mode::Exact => "exact",
            Mode::Reference => "reference",
        }
    }

    pub fn parse(s: &str) -> Option<Mode> {
        match s {
            "ltc" | "paper" => Some(Mode::Ltc),
            "taylor" | "best" => Some(Mode::Taylor),
            "exact" => Some(Mode::Exact),
            "reference" => Some(Mode::Reference),
            _ => None,
        }
    }

    /// `SG_METHOD` of `wgsl/shade.wgsl`.
    fn shader_index(self) -> usize {
        match self {
            Mode::Ltc => 0,
            Mode::Taylor => 1,
            Mode::Exact => 2,
            Mode::Reference => 3,
        }
    }
}

/// Which part of the light is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Output {
    Full,
    Direct,
    Indirect,
}

impl Output {
    pub const ALL: [Output; 3] = [Output::Full, Output::Direct, Output::Indirect];

    pub fn name(self) -> &'static str {
        match self {
            Output::Full => "full",
            Output::Direct => "direct",
            Output::Indirect => "indirect",
        }
    }

    pub fn parse(s: &str) -> Option<Output> {
        match s {
            "full" => Some(Output::Full),
            "direct" => Some(Output::Direct),
            "indirect" => Some(Output::Indirect),
            _ => None,
        }
    }

    fn index(self) -> u32 {
        match self {
            Output::Full => 0,
            Output::Direct => 1,
            Output::Indirect => 2,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub mode: Mode,
    pub output: Output,
    /// Multiplies linear radiance before the display transform.
    pub exposure: f32,
    /// Reference samples per pixel added by each frame.
    pub reference_samples_per_frame: u32,
    /// Seeds the reference's random numbers: two seeds give independent estimates.
    pub reference_seed: u32,
    /// Per-tile culling of reflector triangles with budget ε (`wgsl/cull.wgsl`), or off.
    pub cull: Option<f32>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            mode: Mode::Taylor,
            output: Output::Full,
            exposure: 1.0,
            reference_samples_per_frame: 16,
            reference_seed: 0,
            cull: None,
        }
    }
}

/// How long a frame took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameTime {
    /// Submit to completion, on the CPU clock.
    pub wall: std::time::Duration,
    /// The receiver pass on the GPU clock, where timestamp queries exist.
    pub gpu: Option<std::time::Duration>,
}

#[derive(Debug)]
pub struct RenderError(pub String);

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for RenderError {}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct FrameUniform {
    view_proj: [[f32; 4]; 4],
    inv_view_proj: [[f32; 4]; 4],
    camera: [f32; 4],
    size: [f32; 4],
    counts: [u32; 4],
    params: [f32; 4],
    cull: [f32; 4],
}

#[derive(Clone, Copy, Debug, Default)]
struct Dirty {
    shadows: bool,
    radiance: bool,
    gbuffer: bool,
    reference: bool,
    cull: bool,
}

/// Most triangles a culling tile can list (less when there are fewer reflectors, or when the
/// lists would pass a 128 MiB storage binding).
pub const CULL_CAPACITY: u32 = 8192;
/// Reflector triangles per receiver pass. lavapipe ends all loops of an invocation once they
/// have run 65535 iterations together, and one triangle costs up to ~150 inner iterations.
pub const CHUNK: u32 = 256;
/// Side of a culling tile (`CULL_TILE` in `wgsl/scene_types.wgsl`).
pub const CULL_TILE: u32 = 16;

pub struct Renderer {
    scene: Scene,
    extent: f32,
    gpu_scene: GpuScene,
    targets: Targets,
    pipelines: Pipelines,
    frame: wgpu::Buffer,
    exposure: wgpu::Buffer,
    table: wgpu::Buffer,
    reference_sum: wgpu::Buffer,
    tiles: Tiles,
    last_cull: Option<f32>,
    indirect_sum: wgpu::Buffer,
    chunks: wgpu::Buffer,
    ggx_table: wgpu::Buffer,
    reference_frames: u32,
    reference_samples: u32,
    last_mode: Option<Mode>,
    dirty: Dirty,
}

/// Largest image side the renderer accepts.
pub const MAX_SIZE: u32 = 8192;

impl Renderer {
    pub fn new(gpu: &Gpu, scene: Scene, table: &SgTable, width: u32, height: u32) -> Result<Renderer, RenderError> {
        check_size(gpu, width, height)?;
        let device = &gpu.device;
        let gpu_scene = GpuScene::new(device, &scene).map_err(RenderError)?;
        let gpu_scene_reflectors = gpu_scene.reflector_count;
        let (lo, hi) = scene.bounds();
        let extent = (hi - lo).length().max(1e-3);
        let uniform = |label, size| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let table = crate::gpu::sg_table::create_buffer(device, table).map_err(RenderError)?;
        let ggx = crate::math::ggx_table::GgxTable::embedded().map_err(|e| RenderError(e.to_string()))?;
        let ggx_table = crate::gpu::ggx_table::create_buffer(device, &ggx).map_err(RenderError)?;
        let pipelines = Pipelines::new(device).map_err(RenderError)?;
        let mut r = Renderer {
            scene,
            extent,
            gpu_scene,
            targets: Targets::new(device, width, height),
            pipelines,
            frame: uniform("frame", std::mem::size_of::<FrameUniform>() as u64),
            exposure: uniform("exposure", 16),
            table,
            reference_sum: reference_buffer(device, width, height),
            tiles: Tiles::new(device, width, height, gpu_scene_reflectors),
            last_cull: None,
            indirect_sum: reference_buffer(device, width, height),
            chunks: chunk_buffer(device, gpu_scene_reflectors),
            ggx_table,
            reference_frames: 0,
            reference_samples: 0,
            last_mode: None,
            dirty: Dirty { shadows: true, radiance: true, gbuffer: true, reference: true, cull: true },
        };
        r.pipelines.rebind(
            &gpu.device,
            &r.gpu_scene,
            &r.targets,
            &r.frame,
            &r.exposure,
            &r.table,
            &r.reference_sum,
            &r.tiles,
            &r.indirect_sum,
            &r.chunks,
            &r.ggx_table,
        );
        gpu_check(gpu)?;
        Ok(r)
    }

    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    pub fn size(&self) -> (u32, u32) {
        (self.targets.width, self.targets.height)
    }

    pub fn uploads(&self) -> UploadCounts {
        self.gpu_scene.uploads
    }

    pub fn reflector_count(&self) -> u32 {
        self.gpu_scene.reflector_count
    }

    /// Reference samples per pixel accumulated so far.
    pub fn reference_samples(&self) -> u32 {
        self.reference_samples
    }

    pub fn resize(&mut self, gpu: &Gpu, width: u32, height: u32) -> Result<(), RenderError> {
        check_size(gpu, width, height)?;
        if (width, height) == self.size() {
            return Ok(());
        }
        self.targets = Targets::new(&gpu.device, width, height);
        self.reference_sum = reference_buffer(&gpu.device, width, height);
        self.indirect_sum = reference_buffer(&gpu.device, width, height);
        self.tiles = Tiles::new(&gpu.device, width, height, self.gpu_scene.reflector_count);
        self.dirty.gbuffer = true;
        self.dirty.reference = true;
        self.rebind(gpu);
        Ok(())
    }

    pub fn set_camera(&mut self, camera: Camera) {
        if camera != self.scene.camera {
            self.scene.camera = camera;
            self.dirty.gbuffer = true;
            self.dirty.reference = true;
        }
    }

    /// New lights: uploads the light buffer only (no geometry).
    pub fn set_lights(&mut self, gpu: &Gpu, lights: Vec<PointLight>) -> Result<(), RenderError> {
        if lights.len() > MAX_LIGHTS {
            return Err(RenderError(format!("at most {MAX_LIGHTS} lights")));
        }
        self.gpu_scene.set_lights(&gpu.queue, &lights).map_err(RenderError)?;
        self.scene.lights = lights;
        self.dirty.shadows = true;
        self.dirty.radiance = true;
        self.dirty.reference = true;
        Ok(())
    }

    /// New material parameters (same count): uploads the material buffer only.
    pub fn set_materials(&mut self, gpu: &Gpu, materials: Vec<Material>) -> Result<(), RenderError> {
        if materials.len() != self.scene.materials.len() {
            return Err(RenderError("set_materials needs as many materials as the scene has".into()));
        }
        self.gpu_scene.set_materials(&gpu.queue, &materials);
        self.scene.materials = materials;
        self.dirty.radiance = true;
        self.dirty.reference = true;
        Ok(())
    }

    /// Re-subdivides the reflectors to a new target edge length.
    pub fn set_reflector_edge(&mut self, gpu: &Gpu, edge: f32) -> Result<(), RenderError> {
        if !(edge.is_finite() && edge > 0.0) {
            return Err(RenderError(format!("reflector edge must be positive, got {edge}")));
        }
        self.scene.reflector_edge = edge;
        self.gpu_scene.set_reflectors(&gpu.device, &self.scene);
        self.chunks = chunk_buffer(&gpu.device, self.gpu_scene.reflector_count);
        let (w, h) = self.size();
        self.tiles = Tiles::new(&gpu.device, w, h, self.gpu_scene.reflector_count);
        self.dirty.radiance = true;
        self.dirty.reference = true;
        self.rebind(gpu);
        Ok(())
    }

    fn rebind(&mut self, gpu: &Gpu) {
        self.pipelines.rebind(
            &gpu.device,
            &self.gpu_scene,
            &self.targets,
            &self.frame,
            &self.exposure,
            &self.table,
            &self.reference_sum,
            &self.tiles,
            &self.indirect_sum,
            &self.chunks,
            &self.ggx_table,
        );
    }

    fn frame_uniform(&self, settings: &Settings) -> FrameUniform {
        let (w, h) = self.size();
        let (vp, inv) = camera::view_proj(&self.scene.camera, w as f32 / h as f32, self.extent);
        let eye = self.scene.camera.eye;
        FrameUniform {
            view_proj: vp.to_cols_array_2d(),
            inv_view_proj: inv.to_cols_array_2d(),
            camera: [eye.x, eye.y, eye.z, 1.0],
            size: [w as f32, h as f32, 1.0 / w as f32, 1.0 / h as f32],
            counts: [
                self.gpu_scene.light_count,
                self.gpu_scene.reflector_count,
                settings.output.index(),
                self.reference_frames.wrapping_add(settings.reference_seed.wrapping_mul(0x9E37_79B9)),
            ],
            params: [
                settings.exposure,
                self.extent * 0.002,
                settings.reference_samples_per_frame.max(1) as f32,
                self.gpu_scene.reflector_area,
            ],
            cull: [
                settings.cull.is_some() as u32 as f32,
                settings.cull.unwrap_or(0.0),
                self.tiles.across as f32,
                self.tiles.capacity as f32,
            ],
        }
    }

    /// Renders one frame into the HDR and display targets (and, in `reference` mode, adds
    /// `reference_samples_per_frame` samples per pixel first).
    pub fn render(&mut self, gpu: &Gpu, settings: &Settings) -> Result<(), RenderError> {
        self.render_with(gpu, settings, None)
    }

    /// [`Renderer::render`], then waits: the wall time of submit-and-wait, and the GPU time
    /// of the receiver pass (plus reference samples) from timestamp queries where the adapter
    /// has them.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn render_timed(&mut self, gpu: &Gpu, settings: &Settings) -> Result<FrameTime, RenderError> {
        let timer = gpu.timestamps.then(|| crate::gpu::context::Timer::new(gpu));
        let start = std::time::Instant::now();
        self.render_with(gpu, settings, timer.as_ref())?;
        gpu.wait().map_err(|e| RenderError(e.to_string()))?;
        let wall = start.elapsed();
        let gpu_time = match &timer {
            Some(t) => Some(t.read(gpu).map_err(|e| RenderError(e.to_string()))?),
            None => None,
        };
        Ok(FrameTime { wall, gpu: gpu_time })
    }

    fn render_with(
        &mut self,
        gpu: &Gpu,
        settings: &Settings,
        timer: Option<&crate::gpu::context::Timer>,
    ) -> Result<(), RenderError> {
        if self.last_mode != Some(settings.mode) {
            self.dirty.reference |= settings.mode == Mode::Reference;
            self.last_mode = Some(settings.mode);
        }
        let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        if self.dirty.reference {
            encoder.clear_buffer(&self.reference_sum, 0, None);
            self.reference_frames = 0;
            self.reference_samples = 0;
            self.dirty.reference = false;
        }
        gpu.queue.write_buffer(&self.frame, 0, bytemuck::bytes_of(&self.frame_uniform(settings)));
        gpu.queue.write_buffer(&self.exposure, 0, bytemuck::cast_slice(&[settings.exposure, 0.0, 0.0, 0.0]));
        if self.dirty.shadows {
            let faces: Vec<[glam::Mat4; 6]> =
                self.scene.lights.iter().map(|l| camera::cube_faces(l.position, self.extent)).collect();
            self.pipelines.encode_shadows(&gpu.queue, &mut encoder, &self.gpu_scene, &faces);
            self.dirty.shadows = false;
        }
        if self.dirty.radiance {
            self.pipelines.encode_radiance(&mut encoder, self.gpu_scene.reflector_count);
            self.dirty.radiance = false;
        }
        if self.dirty.radiance || self.dirty.gbuffer {
            self.dirty.cull = true;
        }
        if self.dirty.gbuffer {
            self.pipelines.encode_gbuffer(&mut encoder, &self.targets, &self.gpu_scene);
            self.dirty.gbuffer = false;
        }
        // The frame time covers culling (when it runs) or the reference's samples, and the
        // receiver passes.
        let mut started = false;
        if settings.cull.is_some()
            && settings.mode != Mode::Reference
            && (self.dirty.cull || self.last_cull != settings.cull)
        {
            self.pipelines.encode_cull(&mut encoder, self.tiles.count(), timer.map(|t| t.compute_begin()));
            started = timer.is_some();
            self.dirty.cull = false;
            self.last_cull = settings.cull;
        }
        if settings.mode == Mode::Reference && settings.output != Output::Direct {
            let ts = if started { None } else { timer.map(|t| t.compute_begin()) };
            started |= timer.is_some();
            self.pipelines.encode_reference(&mut encoder, &self.targets, ts);
            self.reference_frames += 1;
            self.reference_samples += settings.reference_samples_per_frame.max(1);
        }
        // Interreflection in chunks of CHUNK triangles (or tile-list entries), then compose.
        let sum_indirect = settings.mode != Mode::Reference && settings.output != Output::Direct;
        let total = if settings.cull.is_some() { self.tiles.capacity } else { self.gpu_scene.reflector_count };
        let chunks = if sum_indirect { total.div_ceil(CHUNK) } else { 0 };
        let mut ranges = vec![[0, 0, (settings.mode == Mode::Reference) as u32, 0]];
        ranges.extend((0..chunks).map(|k| [k * CHUNK, (k + 1) * CHUNK, 0, 0]));
        let mut bytes = vec![0u8; ranges.len() * CHUNK_STRIDE as usize];
        for (i, r) in ranges.iter().enumerate() {
            bytes[i * CHUNK_STRIDE as usize..i * CHUNK_STRIDE as usize + 16].copy_from_slice(bytemuck::cast_slice(r));
        }
        gpu.queue.write_buffer(&self.chunks, 0, &bytes);
        if sum_indirect {
            encoder.clear_buffer(&self.indirect_sum, 0, None);
        }
        for k in 0..chunks {
            let ts = if started { None } else { timer.map(|t| t.render_begin()) };
            started |= timer.is_some();
            self.pipelines.encode_indirect(&mut encoder, &self.targets, settings.mode.shader_index(), k + 1, ts);
        }
        let compose_ts = timer.map(|t| if started { t.render_end() } else { t.render_writes() });
        self.pipelines.encode_compose(&mut encoder, &self.targets, compose_ts);
        if let Some(t) = timer {
            t.resolve(&mut encoder);
        }
        self.pipelines.encode_tonemap(&mut encoder, &self.targets);
        gpu.queue.submit([encoder.finish()]);
        gpu_check(gpu)
    }

    /// Makes the next culled frame rebuild its tile lists, as a moving camera would.
    pub fn invalidate_culling(&mut self) {
        self.dirty.cull = true;
    }

    /// Renders until the reference has `samples` samples per pixel (other modes: one frame).
    pub fn render_converged(&mut self, gpu: &Gpu, settings: &Settings, samples: u32) -> Result<(), RenderError> {
        self.render(gpu, settings)?;
        while settings.mode == Mode::Reference && settings.output != Output::Direct && self.reference_samples < samples
        {
            gpu.wait().map_err(|e| RenderError(e.to_string()))?;
            self.render(gpu, settings)?;
        }
        gpu.wait().map_err(|e| RenderError(e.to_string()))
    }

    /// The linear HDR image, row-major RGB.
    pub fn read_hdr(&self, gpu: &Gpu) -> Result<output::HdrImage, RenderError> {
        output::read_hdr(gpu, &self.targets.hdr.texture, self.targets.width, self.targets.height)
    }

    /// The display image (exposure, ACES, sRGB).
    pub fn read_ldr(&self, gpu: &Gpu) -> Result<image::RgbaImage, RenderError> {
        output::read_ldr(gpu, &self.targets.ldr.texture, self.targets.width, self.targets.height)
    }

    /// The G-buffer at pixel `(x, y)`: world position, material index and normal, or `None`
    /// for background.
    pub fn read_gbuffer_pixel(
        &self,
        gpu: &Gpu,
        x: u32,
        y: u32,
    ) -> Result<Option<(glam::Vec3, usize, glam::Vec3)>, RenderError> {
        let (w, h) = self.size();
        if x >= w || y >= h {
            return Err(RenderError(format!("pixel ({x}, {y}) is outside the {w}x{h} image")));
        }
        let p = output::read_hdr_rgba(gpu, &self.targets.position.texture, w, h)?;
        let n = output::read_hdr_rgba(gpu, &self.targets.normal.texture, w, h)?;
        let i = (y * w + x) as usize;
        if p[i][3] < 0.0 {
            return Ok(None);
        }
        Ok(Some((
            glam::Vec3::new(p[i][0], p[i][1], p[i][2]),
            p[i][3] as usize,
            glam::Vec3::new(n[i][0], n[i][1], n[i][2]),
        )))
    }

    /// Every reflector's outgoing radiance as the radiance pass left it.
    pub fn read_radiance(&self, gpu: &Gpu) -> Result<Vec<chain::Radiance>, RenderError> {
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("radiance_readback"),
            size: self.gpu_scene.radiance.size(),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        encoder.copy_buffer_to_buffer(&self.gpu_scene.radiance, 0, &buffer, 0, buffer.size());
        gpu.queue.submit([encoder.finish()]);
        let bytes = gpu.read_buffer(&buffer).map_err(|e| RenderError(e.to_string()))?;
        let floats: &[f32] = bytemuck::cast_slice(&bytes);
        let stride = (gpu_scene::RADIANCE_STRIDE / 4) as usize;
        Ok(floats
            .chunks_exact(stride)
            .take(self.gpu_scene.reflector_count as usize)
            .map(chain::Radiance::from_gpu)
            .collect())
    }

    /// Per-tile counts of the triangles culling kept (after a culled frame), and the pixels
    /// each tile covers: Σ count × pixels is the frame's pixel-triangle evaluations.
    pub fn read_tile_counts(&self, gpu: &Gpu) -> Result<Vec<(u32, u32)>, RenderError> {
        let n = self.tiles.count() as u64;
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("tile_counts_readback"),
            size: n * 4,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        encoder.copy_buffer_to_buffer(&self.tiles.counts, 0, &buffer, 0, n * 4);
        gpu.queue.submit([encoder.finish()]);
        let bytes = gpu.read_buffer(&buffer).map_err(|e| RenderError(e.to_string()))?;
        let (w, h) = self.size();
        Ok(bytemuck::cast_slice::<u8, u32>(&bytes)
            .iter()
            .enumerate()
            .map(|(i, &c)| {
                let (tx, ty) = (i as u32 % self.tiles.across, i as u32 / self.tiles.across);
                let pw = (w - tx * CULL_TILE).min(CULL_TILE);
                let ph = (h - ty * CULL_TILE).min(CULL_TILE);
                (c, pw * ph)
            })
            .collect())
    }

    /// The display texture, for the viewer.
    pub fn display_view(&self) -> &wgpu::TextureView {
        &self.targets.ldr.view
    }

    /// The linear HDR target (`Rgba32Float`, `COPY_SRC`), for viewer passes that read the last
    /// frame (the error view copies it).
    pub fn hdr_texture(&self) -> &wgpu::Texture {
        &self.targets.hdr.texture
    }

    /// Only the display transform, with a new exposure: the HDR image is left as the last
    /// frame made it, so an exposure change costs one cheap pass instead of a frame.
    pub fn retonemap(&mut self, gpu: &Gpu, exposure: f32) -> Result<(), RenderError> {
        gpu.queue.write_buffer(&self.exposure, 0, bytemuck::cast_slice(&[exposure, 0.0, 0.0, 0.0]));
        let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("tonemap") });
        self.pipelines.encode_tonemap(&mut encoder, &self.targets);
        gpu.queue.submit([encoder.finish()]);
        gpu_check(gpu)
    }
}

/// Turns a wgpu validation error into a [`RenderError`].
fn gpu_check(gpu: &Gpu) -> Result<(), RenderError> {
    match gpu.take_error() {
        Some(e) => Err(RenderError(format!("GPU error: {e}"))),
        None => Ok(()),
    }
}

fn check_size(gpu: &Gpu, width: u32, height: u32) -> Result<(), RenderError> {
    let max = gpu.device.limits().max_texture_dimension_2d.min(MAX_SIZE);
    if width == 0 || height == 0 || width > max || height > max {
        return Err(RenderError(format!("image size {width}x{height} is not within 1x1 to {max}x{max}")));
    }
    Ok(())
}

/// Per-tile lists of the culling pass.
pub(crate) struct Tiles {
    pub across: u32,
    pub down: u32,
    pub capacity: u32,
    pub counts: wgpu::Buffer,
    pub lists: wgpu::Buffer,
}

impl Tiles {
    fn new(device: &wgpu::Device, width: u32, height: u32, reflectors: u32) -> Tiles {
        let (across, down) = (width.div_ceil(CULL_TILE), height.div_ceil(CULL_TILE));
        let fits = ((128u64 << 20) / (4 * (across * down) as u64)) as u32;
        let capacity = CULL_CAPACITY.min(reflectors.max(1)).min(fits);
        let storage = |label, size: u64| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: size.max(4),
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
                mapped_at_creation: false,
            })
        };
        let n = (across * down) as u64;
        Tiles {
            across,
            down,
            capacity,
            counts: storage("tile_counts", n * 4),
            lists: storage("tile_lists", n * capacity as u64 * 4),
        }
    }

    fn count(&self) -> u32 {
        self.across * self.down
    }
}

/// The chunk uniforms of the receiver passes: entry 0 for composing, one per chunk after it.
fn chunk_buffer(device: &wgpu::Device, reflectors: u32) -> wgpu::Buffer {
    let chunks = reflectors.max(1).div_ceil(CHUNK) as u64 + 1;
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("chunks"),
        size: chunks * pipelines::CHUNK_STRIDE,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn reference_buffer(device: &wgpu::Device, width: u32, height: u32) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("reference_sum"),
        size: (width as u64 * height as u64 * 16).max(16),
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}
