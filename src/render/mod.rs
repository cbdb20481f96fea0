//! The interreflection renderer on wgpu: the same code path headless, in the viewer and in
//! the browser.
//!
//! Per frame, each step only when its inputs changed:
//! 1. cube shadow maps of the point lights (`wgsl/shadow_depth.wgsl`);
//! 2. outgoing radiance of every reflector triangle, a diffuse part and one SG per light
//!    (`wgsl/radiance.wgsl`, compute);
//! 3. the G-buffer of all receivers (`wgsl/gbuffer.wgsl`);
//! 4. for `reference`, more Monte Carlo samples (`wgsl/reference_accumulate.wgsl`, compute);
//! 5. the receiver pass: direct lighting plus the SG chain summed over reflector triangles
//!    (`wgsl/shade.wgsl`, one pipeline per method) into a linear HDR image;
//! 6. the display transform into an 8-bit image (`wgsl/tonemap.wgsl`).

pub mod camera;
pub mod chain;
pub mod gpu_scene;
pub mod output;
mod pipelines;
pub mod targets;

use crate::gpu::Gpu;
use crate::math::table::SgLtcTable;
use crate::scene::{Camera, Material, PointLight, Scene};
use bytemuck::{Pod, Zeroable};
use gpu_scene::{GpuScene, UploadCounts, MAX_LIGHTS};
use pipelines::Pipelines;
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
}

impl Default for Settings {
    fn default() -> Self {
        Settings { mode: Mode::Taylor, output: Output::Full, exposure: 1.0, reference_samples_per_frame: 16 }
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
}

#[derive(Clone, Copy, Debug, Default)]
struct Dirty {
    shadows: bool,
    radiance: bool,
    gbuffer: bool,
    reference: bool,
}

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
    reference_frames: u32,
    reference_samples: u32,
    last_mode: Option<Mode>,
    dirty: Dirty,
}

/// Largest image side the renderer accepts.
pub const MAX_SIZE: u32 = 8192;

impl Renderer {
    pub fn new(gpu: &Gpu, scene: Scene, table: &SgLtcTable, width: u32, height: u32) -> Result<Renderer, RenderError> {
        check_size(gpu, width, height)?;
        let device = &gpu.device;
        let gpu_scene = GpuScene::new(device, &scene).map_err(RenderError)?;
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
        let table = crate::gpu::table::create_buffer(device, table).map_err(RenderError)?;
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
            reference_frames: 0,
            reference_samples: 0,
            last_mode: None,
            dirty: Dirty { shadows: true, radiance: true, gbuffer: true, reference: true },
        };
        r.pipelines.rebind(device, &r.gpu_scene, &r.targets, &r.frame, &r.exposure, &r.table, &r.reference_sum);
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
                self.reference_frames,
            ],
            params: [
                settings.exposure,
                self.extent * 0.002,
                settings.reference_samples_per_frame.max(1) as f32,
                self.gpu_scene.reflector_area,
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
        if self.dirty.gbuffer {
            self.pipelines.encode_gbuffer(&mut encoder, &self.targets, &self.gpu_scene);
            self.dirty.gbuffer = false;
        }
        if settings.mode == Mode::Reference && settings.output != Output::Direct {
            self.pipelines.encode_reference(&mut encoder, &self.targets);
            self.reference_frames += 1;
            self.reference_samples += settings.reference_samples_per_frame.max(1);
        }
        self.pipelines.encode_shade(&mut encoder, &self.targets, settings.mode.shader_index(), timer);
        if let Some(t) = timer {
            t.resolve(&mut encoder);
        }
        self.pipelines.encode_tonemap(&mut encoder, &self.targets);
        gpu.queue.submit([encoder.finish()]);
        gpu_check(gpu)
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

    /// The display texture, for the viewer.
    pub fn display_view(&self) -> &wgpu::TextureView {
        &self.targets.ldr.view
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

fn reference_buffer(device: &wgpu::Device, width: u32, height: u32) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("reference_sum"),
        size: (width as u64 * height as u64 * 16).max(16),
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}
