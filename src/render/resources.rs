//! What the passes of a frame share: the device, the scene's buffers, the targets, the frame
//! uniform, and the bind groups of the three sets ([`crate::gpu::bind`]), rebuilt whenever a
//! buffer or target they hold is replaced.

use super::frame::{FrameInputs, FrameUniform};
use super::gpu_scene::GpuScene;
use super::passes::cluster::ClusterPass;
use super::passes::compose::ComposePass;
use super::passes::cull::{CullPass, Tiles};
use super::passes::gbuffer::GBufferPass;
use super::passes::radiance::RadiancePass;
use super::passes::receiver::ReceiverPass;
use super::passes::reference::ReferencePass;
use super::passes::shadow::ShadowPass;
use super::passes::tonemap::TonemapPass;
use super::settings::Settings;
use super::targets::Targets;
use super::{camera, RenderError};
use crate::gpu::bind::{SetGroups, SetLayouts};
use crate::gpu::errors::ErrorLog;
use crate::gpu::tables::Tables;
use crate::math::ggx_table::GgxTable;
use crate::math::sg_table::SgTable;
use crate::scene::{AreaLight, Scene};

/// The power of two `k` that brings a scene of diagonal `extent` to a diagonal in [1, 2):
/// the renderer draws the scene scaled by `k` (lights by `k²`), so its image does not depend
/// on the unit of length — a scene in millimetres or in light years draws the same — and every
/// length is scaled exactly.
pub fn unit_scale(extent: f32) -> f32 {
    2f32.powi(-(extent.log2().floor() as i32))
}

/// What a [`super::Renderer`] is made of.
#[derive(Clone, Debug)]
pub struct RendererOptions {
    /// The scene to upload.
    pub scene: Scene,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The SG→LTC table; the embedded one when `None`.
    pub sg_table: Option<SgTable>,
    /// The GGX LTC table; the embedded one when `None`.
    pub ggx_table: Option<GgxTable>,
}

impl RendererOptions {
    /// `scene` at `width` × `height`, with the embedded tables.
    pub fn new(scene: Scene, width: u32, height: u32) -> RendererOptions {
        RendererOptions { scene, width, height, sg_table: None, ggx_table: None }
    }
}

/// The device, the scene's data on it, and every pass.
pub(super) struct Resources {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub errors: ErrorLog,
    /// Whether the device has timestamp queries (timed frames are native only).
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))]
    pub timestamps: bool,
    /// The scene in the caller's units.
    pub scene: Scene,
    /// GPU lengths are the scene's times this power of two ([`unit_scale`]).
    pub unit: f32,
    /// Diagonal of the scene's bounds in GPU units, in [1, 2): sets near planes and the
    /// shadow bias.
    pub extent: f32,
    /// The emitting meshes, in GPU units (the lights after the point lights).
    pub area_lights: Vec<AreaLight>,
    sets: SetLayouts,
    tables: Tables,
    frame: wgpu::Buffer,
    pub gpu_scene: GpuScene,
    pub targets: Targets,
    pub tiles: Tiles,
    scene_group: Option<wgpu::BindGroup>,
    derived_group: Option<wgpu::BindGroup>,
    pub shadow: ShadowPass,
    pub radiance: RadiancePass,
    pub clusters: ClusterPass,
    pub gbuffer: GBufferPass,
    pub cull: CullPass,
    pub reference: ReferencePass,
    pub receiver: ReceiverPass,
    pub compose: ComposePass,
    pub tonemap: TonemapPass,
}

impl Resources {
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        errors: ErrorLog,
        options: RendererOptions,
    ) -> Result<Resources, RenderError> {
        let RendererOptions { scene, width, height, sg_table, ggx_table } = options;
        let sets = SetLayouts::new(device)?;
        let sg = match sg_table {
            Some(t) => t,
            None => SgTable::embedded().map_err(|e| RenderError::Table(e.to_string()))?,
        };
        let ggx = ggx_table.as_ref().unwrap_or_else(|| crate::math::ggx_table::embedded_table());
        let tables = Tables::new(device, &sets, &sg, ggx)?;
        scene.validate("the scene")?;
        let unit = unit_scale(scene.extent());
        let scaled = scene.scaled(unit);
        let area_lights = scaled.area_lights();
        let gpu_scene = GpuScene::new(device, queue, &scaled, &area_lights)?;
        let reflectors = gpu_scene.reflector_count;
        let anisotropic = scene.has_anisotropy();
        let mut res = Resources {
            device: device.clone(),
            queue: queue.clone(),
            errors,
            timestamps: device.features().contains(wgpu::Features::TIMESTAMP_QUERY),
            extent: scene.extent() * unit,
            unit,
            area_lights,
            scene,
            frame: device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("frame"),
                size: std::mem::size_of::<FrameUniform>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
            targets: Targets::new(device, width, height),
            tiles: Tiles::new(device, width, height, gpu_scene.entry_count),
            scene_group: None,
            derived_group: None,
            shadow: ShadowPass::new(device, &sets)?,
            radiance: RadiancePass::new(device, &sets)?,
            clusters: ClusterPass::new(device, &sets)?,
            gbuffer: GBufferPass::new(device, &sets)?,
            cull: CullPass::new(device, &sets)?,
            reference: ReferencePass::new(device, &sets, &gpu_scene, width, height)?,
            receiver: ReceiverPass::new(device, &sets, width, height, reflectors, anisotropic)?,
            compose: ComposePass::new(device, &sets)?,
            tonemap: TonemapPass::new(device, &sets)?,
            gpu_scene,
            sets,
            tables,
        };
        res.rebind()?;
        Ok(res)
    }

    /// New targets and per-pixel buffers.
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), RenderError> {
        self.targets = Targets::new(&self.device, width, height);
        self.tiles = Tiles::new(&self.device, width, height, self.gpu_scene.entry_count);
        self.reference.resize(&self.device, width, height);
        self.receiver.resize(&self.device, width, height);
        self.rebind()
    }

    /// Re-subdivides and uploads the reflectors (after `scene.reflector_edge` changed).
    pub fn set_reflectors(&mut self) -> Result<(), RenderError> {
        self.scene.check_reflector_edge()?;
        self.gpu_scene.set_reflectors(&self.device, &self.scene.scaled(self.unit));
        let n = self.gpu_scene.reflector_count;
        self.tiles = Tiles::new(&self.device, self.targets.width, self.targets.height, self.gpu_scene.entry_count);
        self.receiver.set_reflector_count(&self.device, n);
        self.rebind()
    }

    /// The sets' bind groups and every pass's own, over the current buffers and targets.
    fn rebind(&mut self) -> Result<(), RenderError> {
        use wgpu::BindingResource as R;
        let (device, scene, targets) = (&self.device, &self.gpu_scene, &self.targets);
        self.scene_group = Some(self.sets.sets[1].bind(
            device,
            &[
                ("frame", self.frame.as_entire_binding()),
                ("lights", scene.lights.as_entire_binding()),
                ("materials", scene.materials.as_entire_binding()),
                ("reflectors", scene.reflectors.as_entire_binding()),
                ("reflector_cdf", scene.reflector_cdf.as_entire_binding()),
                ("shadow_maps", R::TextureView(&self.shadow.array)),
                ("shadow_sampler", R::Sampler(&self.shadow.sampler)),
                ("shadow_matrices", self.shadow.matrices.as_entire_binding()),
                ("emitters", scene.emitters.as_entire_binding()),
            ],
        )?);
        self.derived_group = Some(self.sets.sets[2].bind(
            device,
            &[
                ("gbuffer_position", R::TextureView(&targets.position.view)),
                ("gbuffer_normal", R::TextureView(&targets.normal.view)),
                ("radiance", scene.radiance.as_entire_binding()),
                ("gbuffer_albedo", R::TextureView(&targets.albedo.view)),
                ("gbuffer_f0", R::TextureView(&targets.f0.view)),
            ],
        )?);
        self.radiance.rebind(device, scene)?;
        self.reference.rebind(device, scene)?;
        self.clusters.rebind(device, &self.queue, scene)?;
        self.gbuffer.rebind(device, scene)?;
        self.cull.rebind(device, &self.tiles, &scene.clusters)?;
        self.receiver.rebind(device, &self.tiles)?;
        self.compose.rebind(device, &self.receiver.indirect_sum, &self.reference.sum)?;
        self.tonemap.rebind(device, targets)?;
        Ok(())
    }

    /// The camera in GPU units.
    pub fn gpu_camera(&self) -> crate::scene::Camera {
        let c = self.scene.camera;
        crate::scene::Camera { eye: c.eye * self.unit, target: c.target * self.unit, ..c }
    }

    /// New lights, checked, uploaded in GPU units.
    pub fn set_lights(&mut self, lights: Vec<crate::scene::PointLight>) -> Result<(), RenderError> {
        self.scene.check_lights(&lights)?;
        let k = self.unit;
        let gpu: Vec<_> = lights
            .iter()
            .map(|l| crate::scene::PointLight { position: l.position * k, intensity: l.intensity * k * k, ..*l })
            .collect();
        self.gpu_scene.set_lights(&self.queue, &gpu, &self.area_lights, self.extent)?;
        self.scene.lights = lights;
        Ok(())
    }

    /// New materials (same count): their buffer, and the area lights, whose radiance they
    /// give. Returns whether the set of lights changed (an emitter switched on or off), which
    /// the shadow maps must follow.
    pub fn set_materials(&mut self, materials: Vec<crate::scene::Material>) -> Result<bool, RenderError> {
        self.scene.check_materials(&materials)?;
        let previous = std::mem::replace(&mut self.scene.materials, materials);
        if let Err(e) = self.scene.check_lights(&self.scene.lights) {
            self.scene.materials = previous;
            return Err(e.into());
        }
        let areas: Vec<AreaLight> = self.scene.area_lights().iter().map(|a| a.scaled(self.unit)).collect();
        let changed = areas.len() != self.area_lights.len();
        self.area_lights = areas;
        self.gpu_scene.set_materials(&self.queue, &self.scene.scaled(self.unit));
        let lights = self.scene.lights.clone();
        self.set_lights(lights)?;
        if self.scene.has_anisotropy() != self.receiver.anisotropic {
            // The receiver shaders with (or without) the anisotropic paths.
            let (w, h) = (self.targets.width, self.targets.height);
            let n = self.gpu_scene.reflector_count;
            self.receiver = ReceiverPass::new(&self.device, &self.sets, w, h, n, self.scene.has_anisotropy())?;
            self.rebind()?;
        }
        Ok(changed)
    }

    /// The cube-map faces of every light, in GPU units: point lights, then area lights (from
    /// their lifted centroids).
    pub fn shadow_faces(&self) -> Vec<[glam::Mat4; 6]> {
        let points = self.scene.lights.iter().map(|l| l.position * self.unit);
        let areas = self.area_lights.iter().map(|a| crate::render::gpu_scene::area_shadow_origin(a, self.extent));
        points.chain(areas).map(|p| camera::cube_faces(p, self.extent)).collect()
    }

    /// The three sets' bind groups.
    pub fn set_groups(&self) -> SetGroups<'_> {
        SetGroups { groups: [Some(&self.tables.group), self.scene_group.as_ref(), self.derived_group.as_ref()] }
    }

    /// Writes the frame uniform for `settings`.
    pub fn write_frame(&self, settings: &Settings, reference_frames: u32) {
        let (w, h) = (self.targets.width, self.targets.height);
        let cam = self.gpu_camera();
        let view_proj = camera::view_proj(&cam, w as f32 / h as f32, self.extent);
        let inputs = FrameInputs {
            view_proj,
            eye: cam.eye,
            size: (w, h),
            light_count: self.gpu_scene.light_count,
            reflector_count: self.gpu_scene.reflector_count,
            reflector_area: self.gpu_scene.reflector_area,
            extent: self.extent,
            reference_frames,
            tiles_across: self.tiles.across,
            tile_capacity: self.tiles.capacity,
        };
        self.queue.write_buffer(&self.frame, 0, bytemuck::bytes_of(&FrameUniform::new(&inputs, settings)));
    }
}
