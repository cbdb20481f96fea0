//! The scene on the GPU: receiver geometry, reflector triangles, materials and lights, each
//! in its own buffer so that a change re-uploads only what changed (a light move touches the
//! light buffer alone). Upload counters make that testable.

use super::hierarchy::Hierarchy;
use super::RenderError;
use crate::scene::{refine, texture::Texture, Material, PointLight, Scene, MAX_REFLECTORS};
use bytemuck::{Pod, Zeroable};
use glam::Vec3;
use wgpu::util::DeviceExt;

pub use super::hierarchy::{GpuCluster, GpuClusterMoments, GpuClusterShape};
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
    /// Texture coordinates (zero on an untextured mesh).
    pub uv: [f32; 2],
    /// Anisotropy tangent, not yet projected across the normal (zero on an isotropic mesh).
    pub tangent: [f32; 3],
}

impl Vertex {
    /// Its attributes at the shaders' locations: 0 position, 1 normal, 2 material, 3 uv,
    /// 4 tangent. A pipeline may list all of them whatever its shader reads.
    pub const ATTRIBUTES: [wgpu::VertexAttribute; 5] = [
        wgpu::VertexAttribute {
            format: wgpu::VertexFormat::Float32x3,
            offset: std::mem::offset_of!(Vertex, position) as u64,
            shader_location: 0,
        },
        wgpu::VertexAttribute {
            format: wgpu::VertexFormat::Float32x3,
            offset: std::mem::offset_of!(Vertex, normal) as u64,
            shader_location: 1,
        },
        wgpu::VertexAttribute {
            format: wgpu::VertexFormat::Uint32,
            offset: std::mem::offset_of!(Vertex, material) as u64,
            shader_location: 2,
        },
        wgpu::VertexAttribute {
            format: wgpu::VertexFormat::Float32x2,
            offset: std::mem::offset_of!(Vertex, uv) as u64,
            shader_location: 3,
        },
        wgpu::VertexAttribute {
            format: wgpu::VertexFormat::Float32x3,
            offset: std::mem::offset_of!(Vertex, tangent) as u64,
            shader_location: 4,
        },
    ];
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
    /// glTF base colour factor and metallic factor (textured materials).
    pub base_metallic: [f32; 4],
    /// Texture layers of the base colour and metallic-roughness maps (-1: none), the roughness
    /// factor, and 1 for a textured material (0: the G-buffer copies the plain values).
    pub maps: [f32; 4],
    /// Anisotropy: the tangent in scene space (a reflector's: projected onto its plane by the
    /// radiance pass) and the strength `s` (0: isotropic).
    pub anisotropy: [f32; 4],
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

/// `Lobe` of `wgsl/scene_types.wgsl`: one SG, or one ASG, of a reflector's outgoing radiance.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuLobe {
    /// Axis and sharpness λ.
    pub axis_sharpness: [f32; 4],
    /// RGB amplitude.
    pub amplitude: [f32; 4],
    /// An ASG's tangent and its sharpness μ across it; μ = 0 for an SG.
    pub tangent_mu: [f32; 4],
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
    /// [`GpuReflector`]s: the reflector triangles, then the hierarchy's representatives.
    pub reflectors: wgpu::Buffer,
    /// The hierarchy's [`GpuCluster`]s (their boxes widened by the cluster pass).
    pub clusters: wgpu::Buffer,
    /// Per cluster, its [`GpuClusterShape`] (read by the cluster pass).
    pub cluster_shapes: wgpu::Buffer,
    /// Per cluster, its [`GpuClusterMoments`] (the cluster pass's own).
    pub cluster_moments: wgpu::Buffer,
    /// Per depth of the hierarchy, its clusters `[first, last)`, root first.
    pub levels: Vec<(u32, u32)>,
    /// Triangles and clusters together: the entries of the radiance buffer.
    pub entry_count: u32,
    /// Cumulative reflector areas, normalised to 1.
    pub reflector_cdf: wgpu::Buffer,
    /// Reflector triangles.
    pub reflector_count: u32,
    /// The ray casts' hierarchy ([`super::occluders::GpuOccluderNode`]s).
    pub occluder_nodes: wgpu::Buffer,
    /// Its triangles ([`super::occluders::GpuOccluder`]s): the reflector pieces and every
    /// other triangle.
    pub occluders: wgpu::Buffer,
    /// Their total area.
    pub reflector_area: f32,
    /// [`GpuRadiance`] per entry: the triangles' written by the radiance pass, the clusters'
    /// by the cluster pass.
    pub radiance: wgpu::Buffer,
    /// [`GpuMaterial`]s: the scene's, then the textured reflector triangles' own
    /// ([`Reflectors::materials`]).
    pub materials: wgpu::Buffer,
    /// Every material texture, for the G-buffer.
    pub material_textures: MaterialTextures,
    /// The scene's textures in layer order.
    textures: Vec<std::sync::Arc<Texture>>,
    /// [`GpuLight`]s, [`MAX_LIGHTS`] of them: the point lights, then the area lights.
    pub lights: wgpu::Buffer,
    /// [`GpuEmitterTriangle`]s, [`MAX_EMITTER_TRIANGLES`] of them (a uniform).
    pub emitters: wgpu::Buffer,
    /// Lights in use.
    pub light_count: u32,
    /// How often each buffer was written.
    pub uploads: UploadCounts,
}

/// The reflector triangles of a scene with the materials they refer to.
#[derive(Clone, Debug, Default)]
pub struct Reflectors {
    /// Subdivided reflector triangles; `v0.w` indexes `materials`.
    pub triangles: Vec<GpuReflector>,
    /// The scene's materials, then one per textured reflector triangle holding the textures'
    /// means over it (untextured, so that the radiance pass reads plain values).
    pub materials: Vec<Material>,
}

/// The face's texture coordinate at `p`, a point of the triangle `tri` with coordinates `uv`
/// (barycentric, in f64).
fn uv_at(tri: [Vec3; 3], uv: [glam::Vec2; 3], p: Vec3) -> glam::Vec2 {
    let [a, b, c] = tri.map(|v| v.as_dvec3());
    let (e1, e2, d) = (b - a, c - a, p.as_dvec3() - a);
    let (d11, d12, d22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
    let det = d11 * d22 - d12 * d12;
    if det <= 0.0 {
        return uv[0];
    }
    let (x, y) = (d.dot(e1), d.dot(e2));
    let v = (d22 * x - d12 * y) / det;
    let w = (d11 * y - d12 * x) / det;
    let [ua, ub, uc] = uv.map(|t| t.as_dvec2());
    (ua + (ub - ua) * v + (uc - ua) * w).as_vec2()
}

/// Reflector triangles of the scene, subdivided to `scene.reflector_edge` and refined near other
/// surfaces (`scene::refine`); the face normal
/// is oriented like the mesh's vertex normals. A triangle of a textured material gets a
/// material of its own: the mean of albedo, F0 and α over it; so does one of an anisotropic
/// mesh with tangents, with their sum over the face as its direction.
pub fn reflectors(scene: &Scene) -> Reflectors {
    let mut out = Reflectors { triangles: Vec::new(), materials: scene.materials.clone() };
    let surfaces = refine::scene_surfaces(scene);
    let mut pieces = Vec::new();
    for mesh in scene.meshes.iter().filter(|m| m.reflector) {
        let base = &scene.materials[mesh.material];
        let maps = base.maps.as_ref().filter(|m| m.is_textured());
        for tri in mesh.indices.chunks_exact(3) {
            let p = [0, 1, 2].map(|k| mesh.positions[tri[k] as usize]);
            let uv = [0, 1, 2].map(|k| mesh.uvs.get(tri[k] as usize).copied().unwrap_or_default());
            let vn: Vec3 = [0, 1, 2].map(|k| mesh.normals[tri[k] as usize]).iter().sum();
            let flip = (p[1] - p[0]).cross(p[2] - p[0]).dot(vn) < 0.0;
            // An anisotropic mesh with tangents of its own: each reflector triangle takes their
            // sum over its face (its material of its own carries it).
            let tangent = (base.anisotropy.is_some() && !mesh.tangents.is_empty()).then(|| {
                let t: Vec3 = [0, 1, 2].map(|k| mesh.tangents[tri[k] as usize]).iter().sum();
                if t == Vec3::ZERO {
                    mesh.tangents[tri[0] as usize]
                } else {
                    t
                }
            });
            pieces.clear();
            let budget = (MAX_REFLECTORS as usize).saturating_sub(out.triangles.len());
            refine::pieces(scene, p, surfaces.as_ref(), budget, &mut pieces);
            for piece in &pieces {
                let (a, b, c) = if flip { (piece[0], piece[2], piece[1]) } else { (piece[0], piece[1], piece[2]) };
                let cross = (b - a).cross(c - a);
                let area = 0.5 * cross.length();
                if area <= 0.0 || !area.is_finite() {
                    continue;
                }
                let material = if maps.is_some() || tangent.is_some() {
                    let mut own = Material { maps: None, ..base.clone() };
                    if let Some(maps) = maps {
                        let mean = maps.mean_over([a, b, c].map(|q| uv_at(p, uv, q)));
                        (own.albedo, own.f0, own.roughness) = (mean.albedo, mean.f0, mean.alpha);
                    }
                    if let (Some(aniso), Some(t)) = (own.anisotropy.as_mut(), tangent) {
                        aniso.direction = t;
                    }
                    out.materials.push(own);
                    out.materials.len() - 1
                } else {
                    mesh.material
                };
                let n = cross.normalize();
                out.triangles.push(GpuReflector {
                    v0: [a.x, a.y, a.z, material as f32],
                    v1: [b.x, b.y, b.z, area],
                    v2: [c.x, c.y, c.z, 0.0],
                    normal_area: [n.x, n.y, n.z, area],
                });
            }
        }
    }
    out
}

/// [`reflectors`]' triangles alone.
pub fn reflector_triangles(scene: &Scene) -> Vec<GpuReflector> {
    reflectors(scene).triangles
}

/// A storage buffer of `items`, or of 256 zero bytes when there are none (WebGPU has no empty
/// bindings).
fn storage_of<T: Pod>(device: &wgpu::Device, label: &str, items: &[T]) -> wgpu::Buffer {
    let placeholder = [0u8; 256];
    storage(device, label, if items.is_empty() { &placeholder } else { bytemuck::cast_slice(items) })
}

fn storage(device: &wgpu::Device, label: &str, bytes: &[u8]) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: bytes,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::VERTEX,
    })
}

/// Materials as the GPU reads them, with each texture's layer in `textures` (the order of
/// [`Scene::textures`]).
fn material_data(materials: &[Material], textures: &[std::sync::Arc<Texture>]) -> Vec<GpuMaterial> {
    let layer = |t: &Option<std::sync::Arc<Texture>>| {
        t.as_ref().and_then(|t| textures.iter().position(|o| std::sync::Arc::ptr_eq(o, t))).map_or(-1.0, |i| i as f32)
    };
    materials
        .iter()
        .map(|m| {
            let (base_metallic, maps) = match m.maps.as_ref().filter(|p| p.is_textured()) {
                Some(p) => (
                    [p.base_color.x, p.base_color.y, p.base_color.z, p.metallic],
                    [layer(&p.base_color_texture), layer(&p.metallic_roughness_texture), p.roughness, 1.0],
                ),
                None => ([0.0; 4], [-1.0, -1.0, 0.0, 0.0]),
            };
            let anisotropy =
                m.anisotropy.map_or([0.0; 4], |a| [a.direction.x, a.direction.y, a.direction.z, a.strength]);
            GpuMaterial {
                albedo_roughness: [m.albedo.x, m.albedo.y, m.albedo.z, m.roughness],
                f0: [m.f0.x, m.f0.y, m.f0.z, 0.0],
                emission: [m.emission.x, m.emission.y, m.emission.z, 0.0],
                base_metallic,
                maps,
                anisotropy,
            }
        })
        .collect()
}

/// Every material texture as one `rgba16float` 2D array, mip-mapped, with a repeating
/// trilinear sampler (`material_textures` of `wgsl/gbuffer_material.wgsl`). A scene without
/// textures gets one white texel.
#[derive(Debug)]
pub struct MaterialTextures {
    /// The array.
    pub texture: wgpu::Texture,
    /// Its `D2Array` view.
    pub view: wgpu::TextureView,
    /// Repeat, linear, linear between mips.
    pub sampler: wgpu::Sampler,
}

impl MaterialTextures {
    /// Uploads `textures` (all one size, as [`Scene::check_textures`] makes sure).
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, textures: &[std::sync::Arc<Texture>]) -> MaterialTextures {
        let white = Texture::new(1, 1, vec![glam::Vec4::ONE]).expect("one texel");
        let layers: Vec<&Texture> =
            if textures.is_empty() { vec![&white] } else { textures.iter().map(|t| t.as_ref()).collect() };
        let (w, h) = (layers[0].width, layers[0].height);
        let mips = 32 - w.max(h).leading_zeros();
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("material_textures"),
            size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: layers.len() as u32 },
            mip_level_count: mips,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba16Float,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        for (i, layer) in layers.iter().enumerate() {
            let mut level = (*layer).clone();
            for mip in 0..mips {
                let texels: Vec<u16> =
                    level.texels.iter().flat_map(|t| t.to_array().map(|v| half::f16::from_f32(v).to_bits())).collect();
                queue.write_texture(
                    wgpu::TexelCopyTextureInfo {
                        texture: &texture,
                        mip_level: mip,
                        origin: wgpu::Origin3d { x: 0, y: 0, z: i as u32 },
                        aspect: wgpu::TextureAspect::All,
                    },
                    bytemuck::cast_slice(&texels),
                    wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(level.width * 8),
                        rows_per_image: Some(level.height),
                    },
                    wgpu::Extent3d { width: level.width, height: level.height, depth_or_array_layers: 1 },
                );
                level = level.resized((level.width / 2).max(1), (level.height / 2).max(1));
            }
        }
        let view = texture.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::D2Array),
            ..Default::default()
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("material_sampler"),
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });
        MaterialTextures { texture, view, sampler }
    }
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
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        areas: &[AreaLight],
    ) -> Result<GpuScene, RenderError> {
        if scene.lights.len() + areas.len() > MAX_LIGHTS {
            return Err(RenderError::TooManyLights { count: scene.lights.len() + areas.len(), max: MAX_LIGHTS });
        }
        let extent = scene.extent();
        let mut vertices = Vec::new();
        for mesh in &scene.meshes {
            for &i in &mesh.indices {
                let (p, n) = (mesh.positions[i as usize], mesh.normals[i as usize]);
                let uv = mesh.uvs.get(i as usize).copied().unwrap_or_default();
                let tangent = match &scene.materials[mesh.material].anisotropy {
                    Some(a) => mesh.tangents.get(i as usize).copied().unwrap_or(a.direction),
                    None => Vec3::ZERO,
                };
                vertices.push(Vertex {
                    position: p.into(),
                    normal: n.into(),
                    material: mesh.material as u32,
                    uv: uv.into(),
                    tangent: tangent.into(),
                });
            }
        }
        let placeholder = [0u8; 256];
        let vbuf = storage_of(device, "vertices", &vertices);
        let textures = scene.textures();
        let mut gs = GpuScene {
            vertices: vbuf,
            vertex_count: vertices.len() as u32,
            reflectors: storage(device, "reflectors", &placeholder),
            clusters: storage(device, "clusters", &placeholder),
            cluster_shapes: storage(device, "cluster_shapes", &placeholder),
            cluster_moments: storage(device, "cluster_moments", &placeholder),
            levels: Vec::new(),
            entry_count: 0,
            reflector_cdf: storage(device, "reflector_cdf", &placeholder),
            reflector_count: 0,
            occluder_nodes: storage(device, "occluder_nodes", &placeholder),
            occluders: storage(device, "occluders", &placeholder),
            reflector_area: 0.0,
            radiance: storage(device, "radiance", &placeholder),
            materials: storage(device, "materials", &placeholder),
            material_textures: MaterialTextures::new(device, queue, &textures),
            textures,
            lights: storage(device, "lights", bytemuck::cast_slice(&light_data(&scene.lights, areas, extent))),
            emitters: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("emitters"),
                contents: bytemuck::cast_slice(&emitter_data(areas)),
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            }),
            light_count: (scene.lights.len() + areas.len()) as u32,
            uploads: UploadCounts { geometry: 1, reflectors: 0, materials: 0, lights: 1 },
        };
        gs.set_reflectors(device, scene);
        Ok(gs)
    }

    /// Re-subdivides and uploads the reflector triangles and the materials (after a change of
    /// `reflector_edge` or of the geometry).
    pub fn set_reflectors(&mut self, device: &wgpu::Device, scene: &Scene) {
        let Reflectors { triangles: tris, materials } = reflectors(scene);
        let mut cdf = Vec::with_capacity(tris.len());
        let mut total = 0.0f64;
        for t in &tris {
            total += t.normal_area[3] as f64;
            cdf.push(total);
        }
        let cdf: Vec<f32> = cdf.iter().map(|c| (c / total.max(1e-30)) as f32).collect();
        let hierarchy = Hierarchy::build(&tris);
        let entries = [tris.as_slice(), &hierarchy.representatives].concat();
        self.reflectors = storage_of(device, "reflectors", &entries);
        self.clusters = storage_of(device, "clusters", &hierarchy.clusters);
        self.cluster_shapes = storage_of(device, "cluster_shapes", &hierarchy.shapes);
        self.cluster_moments = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("cluster_moments"),
            size: (std::mem::size_of::<GpuClusterMoments>() * hierarchy.clusters.len().max(1)) as u64,
            usage: wgpu::BufferUsages::STORAGE,
            mapped_at_creation: false,
        });
        self.levels = hierarchy.levels;
        self.entry_count = entries.len() as u32;
        self.reflector_cdf = storage_of(device, "reflector_cdf", &cdf);
        self.radiance = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("radiance"),
            size: RADIANCE_STRIDE * entries.len().max(1) as u64,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        self.materials = storage(device, "materials", bytemuck::cast_slice(&material_data(&materials, &self.textures)));
        let occ = super::occluders::occluders(scene, &tris);
        self.occluder_nodes = storage_of(device, "occluder_nodes", &occ.nodes);
        self.occluders = storage_of(device, "occluders", &occ.triangles);
        self.reflector_count = tris.len() as u32;
        self.reflector_area = total as f32;
        self.uploads.reflectors += 1;
        self.uploads.materials += 1;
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

    /// Rewrites the material buffer for `scene`'s new materials (same count, same textures).
    pub fn set_materials(&mut self, queue: &wgpu::Queue, scene: &Scene) {
        let textured_reflector = scene
            .meshes
            .iter()
            .any(|m| m.reflector && scene.materials[m.material].maps.as_ref().is_some_and(|p| p.is_textured()));
        let own_tangents = scene
            .meshes
            .iter()
            .any(|m| m.reflector && !m.tangents.is_empty() && scene.materials[m.material].anisotropy.is_some());
        // Only textured or tangent-carrying reflectors have materials of their own, to redo.
        let materials =
            if textured_reflector || own_tangents { reflectors(scene).materials } else { scene.materials.clone() };
        queue.write_buffer(&self.materials, 0, bytemuck::cast_slice(&material_data(&materials, &self.textures)));
        self.uploads.materials += 1;
    }
}
