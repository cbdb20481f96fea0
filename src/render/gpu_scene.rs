//! The scene on the GPU: receiver geometry, reflector triangles, materials and lights, each
//! in its own buffer so that a change re-uploads only what changed (a light move touches the
//! light buffer alone). Upload counters make that testable.

use super::RenderError;
use crate::scene::{subdivide::subdivide, Material, PointLight, Scene};
use bytemuck::{Pod, Zeroable};
use glam::Vec3;
use wgpu::util::DeviceExt;

use crate::scene::AreaLight;
pub use crate::scene::{MAX_EMITTER_TRIANGLES, MAX_LIGHTS};

/// A receiver vertex (`VertexIn` of `wgsl/gbuffer.wgsl`; the shadow pass reads `position`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct Vertex {
    /// World position.
    pub position: [f32; 3],
    /// Shading normal.
    pub normal: [f32; 3],
    /// Material index.
    pub material: u32,
}

/// `Reflector` of `wgsl/scene_types.wgsl`: a subdivided reflector triangle.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable, Debug, PartialEq)]
pub struct GpuReflector {
    /// First vertex; `w` is the material index.
    pub v0: [f32; 4],
    /// Second vertex; `w` is the area.
    pub v1: [f32; 4],
    /// Third vertex.
    pub v2: [f32; 4],
    /// Unit normal (counter-clockwise winding) and area.
    pub normal_area: [f32; 4],
}

/// `Material` of `wgsl/scene_types.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuMaterial {
    /// Kd and GGX α.
    pub albedo_roughness: [f32; 4],
    /// Ks.
    pub f0: [f32; 4],
    /// Ke, the emitted radiance.
    pub emission: [f32; 4],
}

/// `Light` of `wgsl/scene_types.wgsl`: a point light, or an area light (an emitting mesh).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuLight {
    /// Point light: its position; area light: where its shadow map is drawn from (the
    /// centroid, lifted off the surface). w = 1.
    pub position: [f32; 4],
    /// Point light: radiant intensity per channel (W/sr); area light: emitted radiance.
    pub intensity: [f32; 4],
    /// `(is area light, first emitter triangle, triangle count, 0)`.
    pub area: [u32; 4],
}

/// `EmitterTriangle` of `wgsl/scene_types.wgsl`: one triangle of an area light, wound
/// counter-clockwise seen from the side that emits.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct GpuEmitterTriangle {
    /// First vertex (w unused).
    pub v0: [f32; 4],
    /// Second vertex.
    pub v1: [f32; 4],
    /// Third vertex.
    pub v2: [f32; 4],
}

/// `Lobe` of `wgsl/scene_types.wgsl`: one SG of a reflector's outgoing radiance.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuLobe {
    /// Axis and sharpness λ.
    pub axis_sharpness: [f32; 4],
    /// RGB amplitude.
    pub amplitude: [f32; 4],
}

/// `ReflectorRadiance` of `wgsl/scene_types.wgsl`: what the radiance pass writes per
/// reflector triangle.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuRadiance {
    /// Diffuse outgoing radiance (RGB).
    pub diffuse: [f32; 4],
    /// One glossy lobe per light.
    pub lobes: [GpuLobe; MAX_LIGHTS],
}

/// Bytes per reflector of the radiance buffer.
pub const RADIANCE_STRIDE: u64 = std::mem::size_of::<GpuRadiance>() as u64;

/// How often each buffer has been (re)written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UploadCounts {
    /// Receiver vertices.
    pub geometry: u32,
    /// Reflector triangles (and their radiance buffer).
    pub reflectors: u32,
    /// Materials.
    pub materials: u32,
    /// Lights.
    pub lights: u32,
}

/// The scene's buffers.
#[derive(Debug)]
pub struct GpuScene {
    /// Every mesh's triangles, unindexed ([`Vertex`]).
    pub vertices: wgpu::Buffer,
    /// Vertices in `vertices`.
    pub vertex_count: u32,
    /// [`GpuReflector`]s.
    pub reflectors: wgpu::Buffer,
    /// Cumulative reflector areas, normalised to 1.
    pub reflector_cdf: wgpu::Buffer,
    /// Reflector triangles.
    pub reflector_count: u32,
    /// Their total area.
    pub reflector_area: f32,
    /// [`GpuRadiance`] per reflector, written by the radiance pass.
    pub radiance: wgpu::Buffer,
    /// [`GpuMaterial`]s.
    pub materials: wgpu::Buffer,
    /// [`GpuLight`]s, [`MAX_LIGHTS`] of them: the point lights, then the area lights.
    pub lights: wgpu::Buffer,
    /// [`GpuEmitterTriangle`]s, [`MAX_EMITTER_TRIANGLES`] of them (a uniform).
    pub emitters: wgpu::Buffer,
    /// Lights in use.
    pub light_count: u32,
    /// How often each buffer was written.
    pub uploads: UploadCounts,
}

/// Reflector triangles of the scene, subdivided to `scene.reflector_edge`; the face normal
/// is oriented like the mesh's vertex normals.
pub fn reflector_triangles(scene: &Scene) -> Vec<GpuReflector> {
    let mut out = Vec::new();
    for mesh in scene.meshes.iter().filter(|m| m.reflector) {
        for tri in mesh.indices.chunks_exact(3) {
            let p = [0, 1, 2].map(|k| mesh.positions[tri[k] as usize]);
            let vn: Vec3 = [0, 1, 2].map(|k| mesh.normals[tri[k] as usize]).iter().sum();
            let flip = (p[1] - p[0]).cross(p[2] - p[0]).dot(vn) < 0.0;
            for piece in subdivide(p[0], p[1], p[2], scene.reflector_edge) {
                let (a, b, c) = if flip { (piece[0], piece[2], piece[1]) } else { (piece[0], piece[1], piece[2]) };
                let cross = (b - a).cross(c - a);
                let area = 0.5 * cross.length();
                if area <= 0.0 || !area.is_finite() {
                    continue;
                }
                let n = cross.normalize();
                out.push(GpuReflector {
                    v0: [a.x, a.y, a.z, mesh.material as f32],
                    v1: [b.x, b.y, b.z, area],
                    v2: [c.x, c.y, c.z, 0.0],
                    normal_area: [n.x, n.y, n.z, area],
                });
            }
        }
    }
    out
}

fn storage(device: &wgpu::Device, label: &str, bytes: &[u8]) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: bytes,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::VERTEX,
    })
}

fn material_data(materials: &[Material]) -> Vec<GpuMaterial> {
    materials
        .iter()
        .map(|m| GpuMaterial {
            albedo_roughness: [m.albedo.x, m.albedo.y, m.albedo.z, m.roughness],
            f0: [m.f0.x, m.f0.y, m.f0.z, 0.0],
            emission: [m.emission.x, m.emission.y, m.emission.z, 0.0],
        })
        .collect()
}

/// How far an area light's shadow map is drawn from its surface, in units of the scene's extent
/// (`render::resources` keeps the extent at about 1).
pub const AREA_SHADOW_LIFT: f32 = 1e-3;

/// Where area light `a`'s shadow map is drawn from: its centroid, lifted off the surface.
pub fn area_shadow_origin(a: &AreaLight, extent: f32) -> Vec3 {
    a.centroid + a.normal * AREA_SHADOW_LIFT * extent
}

fn light_data(points: &[PointLight], areas: &[AreaLight], extent: f32) -> Vec<GpuLight> {
    let mut out: Vec<GpuLight> = points
        .iter()
        .map(|l| {
            let i = l.color * l.intensity;
            GpuLight {
                position: [l.position.x, l.position.y, l.position.z, 1.0],
                intensity: [i.x, i.y, i.z, 0.0],
                area: [0; 4],
            }
        })
        .collect();
    let mut first = 0u32;
    for a in areas {
        let p = area_shadow_origin(a, extent);
        let le = a.radiance;
        out.push(GpuLight {
            position: [p.x, p.y, p.z, 1.0],
            intensity: [le.x, le.y, le.z, 0.0],
            area: [1, first, a.triangles.len() as u32, 0],
        });
        first += a.triangles.len() as u32;
    }
    out.resize(MAX_LIGHTS, GpuLight::zeroed());
    out
}

fn emitter_data(areas: &[AreaLight]) -> Vec<GpuEmitterTriangle> {
    let v = |p: Vec3| [p.x, p.y, p.z, 0.0];
    let mut out: Vec<GpuEmitterTriangle> = areas
        .iter()
        .flat_map(|a| a.triangles.iter())
        .map(|t| GpuEmitterTriangle { v0: v(t[0]), v1: v(t[1]), v2: v(t[2]) })
        .collect();
    out.resize(MAX_EMITTER_TRIANGLES, GpuEmitterTriangle::default());
    out
}

impl GpuScene {
    /// Uploads `scene` (in GPU units) with its area lights `areas`.
    pub fn new(device: &wgpu::Device, scene: &Scene, areas: &[AreaLight]) -> Result<GpuScene, RenderError> {
        if scene.lights.len() + areas.len() > MAX_LIGHTS {
            return Err(RenderError::TooManyLights { count: scene.lights.len() + areas.len(), max: MAX_LIGHTS });
        }
        let extent = scene.extent();
        let mut vertices = Vec::new();
        for mesh in &scene.meshes {
            for &i in &mesh.indices {
                let (p, n) = (mesh.positions[i as usize], mesh.normals[i as usize]);
                vertices.push(Vertex { position: p.into(), normal: n.into(), material: mesh.material as u32 });
            }
        }
        let placeholder = [0u8; 256];
        let vbuf = storage(
            device,
            "vertices",
            if vertices.is_empty() { &placeholder } else { bytemuck::cast_slice(&vertices) },
        );
        let mut gs = GpuScene {
            vertices: vbuf,
            vertex_count: vertices.len() as u32,
            reflectors: storage(device, "reflectors", &placeholder),
            reflector_cdf: storage(device, "reflector_cdf", &placeholder),
            reflector_count: 0,
            reflector_area: 0.0,
            radiance: storage(device, "radiance", &placeholder),
            materials: storage(device, "materials", bytemuck::cast_slice(&material_data(&scene.materials))),
            lights: storage(device, "lights", bytemuck::cast_slice(&light_data(&scene.lights, areas, extent))),
            emitters: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("emitters"),
                contents: bytemuck::cast_slice(&emitter_data(areas)),
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            }),
            light_count: (scene.lights.len() + areas.len()) as u32,
            uploads: UploadCounts { geometry: 1, reflectors: 0, materials: 1, lights: 1 },
        };
        gs.set_reflectors(device, scene);
        Ok(gs)
    }

    /// Re-subdivides and uploads the reflector triangles (after a change of
    /// `reflector_edge` or of the geometry).
    pub fn set_reflectors(&mut self, device: &wgpu::Device, scene: &Scene) {
        let tris = reflector_triangles(scene);
        let mut cdf = Vec::with_capacity(tris.len());
        let mut total = 0.0f64;
        for t in &tris {
            total += t.normal_area[3] as f64;
            cdf.push(total);
        }
        let cdf: Vec<f32> = cdf.iter().map(|c| (c / total.max(1e-30)) as f32).collect();
        let placeholder = [0u8; 256];
        self.reflectors =
            storage(device, "reflectors", if tris.is_empty() { &placeholder } else { bytemuck::cast_slice(&tris) });
        self.reflector_cdf =
            storage(device, "reflector_cdf", if cdf.is_empty() { &placeholder } else { bytemuck::cast_slice(&cdf) });
        self.radiance = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("radiance"),
            size: RADIANCE_STRIDE * tris.len().max(1) as u64,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        self.reflector_count = tris.len() as u32;
        self.reflector_area = total as f32;
        self.uploads.reflectors += 1;
    }

    /// Rewrites the light buffers: the point lights `lights` and the area lights `areas` (in
    /// GPU units, in a scene of diagonal `extent`).
    pub fn set_lights(
        &mut self,
        queue: &wgpu::Queue,
        lights: &[PointLight],
        areas: &[AreaLight],
        extent: f32,
    ) -> Result<(), RenderError> {
        if lights.len() + areas.len() > MAX_LIGHTS {
            return Err(RenderError::TooManyLights { count: lights.len() + areas.len(), max: MAX_LIGHTS });
        }
        queue.write_buffer(&self.lights, 0, bytemuck::cast_slice(&light_data(lights, areas, extent)));
        queue.write_buffer(&self.emitters, 0, bytemuck::cast_slice(&emitter_data(areas)));
        self.light_count = (lights.len() + areas.len()) as u32;
        self.uploads.lights += 1;
        Ok(())
    }

    /// Rewrites the material buffer (same count).
    pub fn set_materials(&mut self, queue: &wgpu::Queue, materials: &[Material]) {
        queue.write_buffer(&self.materials, 0, bytemuck::cast_slice(&material_data(materials)));
        self.uploads.materials += 1;
    }
}
