//! The scene on the GPU: receiver geometry, reflector triangles, materials and lights, each
//! in its own buffer so that a change re-uploads only what changed (a light move touches the
//! light buffer alone). Upload counters make that testable.

use crate::scene::{subdivide::subdivide, Material, PointLight, Scene};
use bytemuck::{Pod, Zeroable};
use glam::Vec3;
use wgpu::util::DeviceExt;

pub const MAX_LIGHTS: usize = 4;

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub material: u32,
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable, Debug, PartialEq)]
pub struct GpuReflector {
    pub v0: [f32; 4],
    pub v1: [f32; 4],
    pub v2: [f32; 4],
    pub normal_area: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct GpuMaterial {
    albedo_roughness: [f32; 4],
    f0: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct GpuLight {
    position: [f32; 4],
    intensity: [f32; 4],
}

/// Bytes per reflector of the radiance buffer (`ReflectorRadiance` in WGSL).
pub const RADIANCE_STRIDE: u64 = 16 + 32 * MAX_LIGHTS as u64;

/// How often each buffer has been (re)written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UploadCounts {
    pub geometry: u32,
    pub reflectors: u32,
    pub materials: u32,
    pub lights: u32,
}

pub struct GpuScene {
    pub vertices: wgpu::Buffer,
    pub vertex_count: u32,
    pub reflectors: wgpu::Buffer,
    pub reflector_cdf: wgpu::Buffer,
    pub reflector_count: u32,
    pub reflector_area: f32,
    pub radiance: wgpu::Buffer,
    pub materials: wgpu::Buffer,
    pub lights: wgpu::Buffer,
    pub light_count: u32,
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
        })
        .collect()
}

fn light_data(lights: &[PointLight]) -> Vec<GpuLight> {
    let mut out: Vec<GpuLight> = lights
        .iter()
        .map(|l| {
            let i = l.color * l.intensity;
            GpuLight { position: [l.position.x, l.position.y, l.position.z, 1.0], intensity: [i.x, i.y, i.z, 0.0] }
        })
        .collect();
    out.resize(MAX_LIGHTS, GpuLight::zeroed());
    out
}

impl GpuScene {
    pub fn new(device: &wgpu::Device, scene: &Scene) -> Result<GpuScene, String> {
        if scene.lights.len() > MAX_LIGHTS {
            return Err(format!(
                "the scene has {} lights; the renderer takes at most {MAX_LIGHTS}",
                scene.lights.len()
            ));
        }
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
            lights: storage(device, "lights", bytemuck::cast_slice(&light_data(&scene.lights))),
            light_count: scene.lights.len() as u32,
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

    pub fn set_lights(&mut self, queue: &wgpu::Queue, lights: &[PointLight]) -> Result<(), String> {
        if lights.len() > MAX_LIGHTS {
            return Err(format!("{} lights; the renderer takes at most {MAX_LIGHTS}", lights.len()));
        }
        queue.write_buffer(&self.lights, 0, bytemuck::cast_slice(&light_data(lights)));
        self.light_count = lights.len() as u32;
        self.uploads.lights += 1;
        Ok(())
    }

    pub fn set_materials(&mut self, queue: &wgpu::Queue, materials: &[Material]) {
        queue.write_buffer(&self.materials, 0, bytemuck::cast_slice(&material_data(materials)));
        self.uploads.materials += 1;
    }
}
