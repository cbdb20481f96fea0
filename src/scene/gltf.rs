//! glTF 2.0 (`.gltf` with its buffers and images, or `.glb`) through the `gltf` crate.
//!
//! What is read, and how it maps to sgltc:
//!
//! - every triangle primitive of every node of the default scene (or the first), with the
//!   node's world transform (normals by its inverse transpose; a mirroring transform keeps
//!   the winding); primitives without normals get flat faces; strips and fans become lists;
//!   points and lines are left out, with a note;
//! - materials through the metallic-roughness mapping of [`super::texture`] (albedo =
//!   base · (1 − metallic), F0 = mix(0.04, base, metallic), α = roughness²), with the base
//!   colour and metallic-roughness textures on `TEXCOORD_0`; `emissiveFactor` (times
//!   `KHR_materials_emissive_strength`) makes the mesh an area light; a primitive without a
//!   material gets glTF's default (white, metallic 1, roughness 1);
//! - `KHR_materials_anisotropy`: its strength (`α` across the tangent, `mix(α, 1, s²)` along
//!   it) and rotation, about each vertex's normal from its `TANGENT` (bitangent `w · n × t`) or,
//!   without one, from the primitive's `TEXCOORD_0` (the direction of increasing u, per face,
//!   summed at the vertices); an anisotropic material on a primitive with neither is an error;
//!   `anisotropyTexture` is ignored, with a note;
//! - the first perspective camera; `KHR_lights_punctual` point lights (intensity in candela
//!   read as sgltc's W/sr; spot lights as point lights, directional lights left out, with a
//!   note);
//! - reflectors: a node, mesh or material whose `extras` hold `"reflector": true`, whose name
//!   the scene file lists, or a material named `reflector…` (the OBJ rule).
//!
//! Every accessor is checked against its buffer before it is read, so a truncated or
//! inconsistent file is an error naming the accessor, never a panic.

use super::texture::{self, srgb_to_linear, MetallicRoughness, Texture};
use super::{Anisotropy, Camera, Material, Mesh, Model, PointLight, SceneError};
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use gltf::accessor::{DataType, Dimensions};
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

/// Deepest node hierarchy read (a deeper or cyclic one is an error).
pub const MAX_NODE_DEPTH: usize = 64;

fn error(path: &str, cause: impl std::fmt::Display) -> SceneError {
    SceneError::Gltf { path: path.to_string(), cause: cause.to_string() }
}

/// Loads a `.gltf` or `.glb` file; `reflectors` are node, mesh or material names that reflect.
pub fn load_file(path: &Path, reflectors: &[String]) -> Result<Model, SceneError> {
    let label = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| SceneError::Read { path: label.clone(), cause: e.to_string() })?;
    load_slice(&bytes, path.parent(), &label, reflectors)
}

/// Loads glTF from `bytes`, resolving external buffers and images from `base` (none: only
/// embedded data and the GLB's binary chunk).
pub fn load_slice(bytes: &[u8], base: Option<&Path>, label: &str, reflectors: &[String]) -> Result<Model, SceneError> {
    let gltf::Gltf { document, blob } =
        gltf::Gltf::from_slice_without_validation(bytes).map_err(|e| error(label, e))?;
    // The crate's own validation indexes the accessors with each POSITION unchecked.
    let root = document.into_json();
    let accessors = root.accessors.len();
    for (i, mesh) in root.meshes.iter().enumerate() {
        if mesh.primitives.iter().flat_map(|p| p.attributes.values()).any(|a| a.value() >= accessors) {
            return Err(error(label, format!("mesh {i} names an accessor beyond the {accessors} there are")));
        }
    }
    let document = gltf::Document::from_json(root).map_err(|e| error(label, e))?;
    let external = |uri: &str| !uri.starts_with("data:");
    let json = document.as_json();
    if base.is_none()
        && (json.buffers.iter().any(|b| b.uri.as_deref().is_some_and(external))
            || json.images.iter().any(|i| i.uri.as_deref().is_some_and(external)))
    {
        return Err(error(label, "external buffers or images need the file's folder (drop a .glb instead)"));
    }
    // Without a folder only data URIs remain, which read no file.
    let base = match base {
        Some(b) if !b.as_os_str().is_empty() => b,
        _ => Path::new("."),
    };
    let buffers = gltf::import_buffers(&document, Some(base), blob).map_err(|e| error(label, e))?;
    let mut loader = Loader {
        label,
        reflectors,
        buffers: buffers.iter().map(|b| b.0.as_slice()).collect(),
        document: &document,
        base,
        model: Model::default(),
        textures: HashMap::new(),
        default_material: None,
        anisotropy_rotation: HashMap::new(),
    };
    loader.materials(&document)?;
    let scene = document.default_scene().or_else(|| document.scenes().next());
    let Some(scene) = scene else { return Err(error(label, "the file has no scene")) };
    let mut visited = vec![false; document.nodes().len()];
    for node in scene.nodes() {
        loader.node(&node, Mat4::IDENTITY, 0, &mut visited)?;
    }
    loader.finish_textures()?;
    Ok(loader.model)
}

struct Loader<'a> {
    label: &'a str,
    reflectors: &'a [String],
    buffers: Vec<&'a [u8]>,
    document: &'a gltf::Document,
    base: &'a Path,
    model: Model,
    /// Decoded textures by (image index, is sRGB), before they are brought to one size.
    textures: HashMap<(usize, bool), Arc<Texture>>,
    default_material: Option<usize>,
    /// `anisotropyRotation` of each anisotropic material, by index.
    anisotropy_rotation: HashMap<usize, f32>,
}

fn marked(extras: &gltf::json::Extras) -> bool {
    extras
        .as_ref()
        .and_then(|raw| serde_json::from_str::<serde_json::Value>(raw.get()).ok())
        .is_some_and(|v| v.get("reflector") == Some(&serde_json::Value::Bool(true)))
}

impl Loader<'_> {
    fn listed(&self, name: Option<&str>) -> bool {
        self.reflectors.iter().any(|r| r == super::EVERY_MESH)
            || name.is_some_and(|n| self.reflectors.iter().any(|r| r == n))
    }

    fn texture(
        &mut self,
        info: Option<gltf::texture::Info<'_>>,
        srgb: bool,
        what: &str,
    ) -> Result<Option<Arc<Texture>>, SceneError> {
        let Some(info) = info else { return Ok(None) };
        if info.tex_coord() != 0 {
            self.model.notes.push(format!("{what}: TEXCOORD_{} is not read; TEXCOORD_0 is used", info.tex_coord()));
        }
        if info.texture_transform().is_some() {
            self.model.notes.push(format!("{what}: KHR_texture_transform is ignored"));
        }
        let index = info.texture().source().index();
        if let Some(t) = self.textures.get(&(index, srgb)) {
            return Ok(Some(t.clone()));
        }
        let t = Arc::new(self.image(index, srgb)?);
        self.textures.insert((index, srgb), t.clone());
        Ok(Some(t))
    }

    /// Decodes image `index` as a linear texture, its buffer view checked first (the `gltf`
    /// crate would slice it unchecked).
    fn image(&self, index: usize, srgb: bool) -> Result<Texture, SceneError> {
        let fail = |why: String| error(self.label, format!("image {index}: {why}"));
        let json = self.document.as_json().images.get(index).ok_or_else(|| fail("missing".into()))?;
        let source = if let Some(view) = json.buffer_view {
            let view = self.document.views().nth(view.value()).ok_or_else(|| fail("no such bufferView".into()))?;
            let len = self.buffers.get(view.buffer().index()).map_or(0, |b| b.len());
            if view.offset() as u128 + view.length() as u128 > len as u128 {
                return Err(fail(format!("its bufferView runs past the end of a {len}-byte buffer")));
            }
            gltf::image::Source::View { view, mime_type: json.mime_type.as_ref().map_or("", |m| m.0.as_str()) }
        } else if let Some(uri) = &json.uri {
            gltf::image::Source::Uri { uri, mime_type: json.mime_type.as_ref().map(|m| m.0.as_str()) }
        } else {
            return Err(fail("neither a uri nor a bufferView".into()));
        };
        let buffers: Vec<gltf::buffer::Data> = Vec::new();
        let data = match source {
            gltf::image::Source::View { view, mime_type } => {
                let bytes = &self.buffers[view.buffer().index()][view.offset()..view.offset() + view.length()];
                let format = match mime_type {
                    "image/png" => Some(image::ImageFormat::Png),
                    "image/jpeg" => Some(image::ImageFormat::Jpeg),
                    _ => image::guess_format(bytes).ok(),
                };
                let format = format.ok_or_else(|| fail("neither PNG nor JPEG".into()))?;
                let img = image::load_from_memory_with_format(bytes, format).map_err(|e| fail(e.to_string()))?;
                let (w, h) = (img.width(), img.height());
                texture_from(w, h, 4, img.into_rgba32f().into_raw(), srgb)
            }
            uri => decode(
                &gltf::image::Data::from_source(uri, Some(self.base), &buffers).map_err(|e| fail(e.to_string()))?,
                srgb,
            ),
        };
        data.ok_or_else(|| fail("its pixels do not fill its size".into()))
    }

    fn materials(&mut self, doc: &gltf::Document) -> Result<(), SceneError> {
        for (i, m) in doc.materials().enumerate() {
            let name = m.name().map_or_else(|| format!("material{i}"), str::to_string);
            let pbr = m.pbr_metallic_roughness();
            let [r, g, b, _] = pbr.base_color_factor();
            let base_color_texture = self.texture(pbr.base_color_texture(), true, &format!("material {name:?}"))?;
            let metallic_roughness_texture =
                self.texture(pbr.metallic_roughness_texture(), false, &format!("material {name:?}"))?;
            let maps = MetallicRoughness {
                base_color: Vec3::new(r, g, b),
                metallic: pbr.metallic_factor(),
                roughness: pbr.roughness_factor(),
                base_color_texture,
                metallic_roughness_texture,
            };
            let emission = Vec3::from(m.emissive_factor()) * m.emissive_strength().unwrap_or(1.0);
            if m.emissive_texture().is_some() {
                self.model
                    .notes
                    .push(format!("material {name:?}: the emissive texture is ignored (its factor is used)"));
            }
            let mut mat = material(name, maps, emission);
            if let Some(ext) = m.extension_value("KHR_materials_anisotropy") {
                let what = format!("material {:?}: KHR_materials_anisotropy", mat.name);
                let number = |key: &str, default: f64| match ext.get(key) {
                    None => Ok(default),
                    Some(v) => v
                        .as_f64()
                        .filter(|x| x.is_finite())
                        .ok_or_else(|| error(self.label, format!("{what}: {key} must be a finite number, not {v}"))),
                };
                let strength = number("anisotropyStrength", 0.0)?;
                let rotation = number("anisotropyRotation", 0.0)?;
                if !(0.0..=1.0).contains(&strength) {
                    return Err(error(self.label, format!("{what}: anisotropyStrength {strength} must lie in [0, 1]")));
                }
                if ext.get("anisotropyTexture").is_some() {
                    self.model.notes.push(format!("{what}: anisotropyTexture is ignored (its strength is used)"));
                }
                if strength > 0.0 {
                    mat.anisotropy = Some(Anisotropy { strength: strength as f32, direction: Vec3::X });
                    self.anisotropy_rotation.insert(i, rotation as f32);
                }
            }
            self.model.materials.push(mat);
        }
        Ok(())
    }

    fn default_material(&mut self) -> usize {
        *self.default_material.get_or_insert_with(|| {
            let maps = MetallicRoughness {
                base_color: Vec3::ONE,
                metallic: 1.0,
                roughness: 1.0,
                base_color_texture: None,
                metallic_roughness_texture: None,
            };
            self.model.materials.push(material("default".into(), maps, Vec3::ZERO));
            self.model.materials.len() - 1
        })
    }

    fn node(
        &mut self,
        node: &gltf::Node<'_>,
        parent: Mat4,
        depth: usize,
        visited: &mut [bool],
    ) -> Result<(), SceneError> {
        if depth >= MAX_NODE_DEPTH || std::mem::replace(&mut visited[node.index()], true) {
            return Err(error(self.label, format!("node {} is reached twice or nested too deeply", node.index())));
        }
        let world = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
        if !world.is_finite() {
            return Err(error(self.label, format!("node {}: the transform is not finite", node.index())));
        }
        let node_name = node.name().map_or_else(|| format!("node{}", node.index()), str::to_string);
        if let Some(mesh) = node.mesh() {
            let reflector_node = marked(node.extras()) || self.listed(node.name());
            let reflector_mesh = reflector_node || marked(mesh.extras()) || self.listed(mesh.name());
            for (k, prim) in mesh.primitives().enumerate() {
                let name = if k == 0 { node_name.clone() } else { format!("{node_name}#{k}") };
                self.primitive(&prim, world, name, reflector_mesh)?;
            }
        }
        if let Some(cam) = node.camera() {
            self.camera(&cam, world, &node_name);
        }
        if let Some(light) = node.light() {
            let color = Vec3::from(light.color());
            let position = world.transform_point3(Vec3::ZERO);
            let what = format!("light {:?}", light.name().unwrap_or(&node_name));
            match light.kind() {
                gltf::khr_lights_punctual::Kind::Point => {}
                gltf::khr_lights_punctual::Kind::Spot { .. } => {
                    self.model.notes.push(format!("{what}: a spot light, taken as a point light (its cone ignored)"));
                }
                gltf::khr_lights_punctual::Kind::Directional => {
                    self.model.notes.push(format!("{what}: directional lights are not supported; left out"));
                    return self.children(node, world, depth, visited);
                }
            }
            self.model.lights.push(PointLight { position, color, intensity: light.intensity() });
        }
        self.children(node, world, depth, visited)
    }

    fn children(
        &mut self,
        node: &gltf::Node<'_>,
        world: Mat4,
        depth: usize,
        visited: &mut [bool],
    ) -> Result<(), SceneError> {
        for child in node.children() {
            self.node(&child, world, depth + 1, visited)?;
        }
        Ok(())
    }

    fn camera(&mut self, cam: &gltf::Camera<'_>, world: Mat4, node_name: &str) {
        if self.model.camera.is_some() {
            return;
        }
        // Read from the JSON: the crate's `projection()` unwraps a missing projection object.
        let json = &self.document.as_json().cameras[cam.index()];
        let perspective =
            matches!(json.type_, gltf::json::validation::Checked::Valid(gltf::json::camera::Type::Perspective));
        match (&json.perspective, perspective) {
            (Some(p), true) => {
                let eye = world.transform_point3(Vec3::ZERO);
                let forward = world.transform_vector3(-Vec3::Z).normalize_or_zero();
                let up = world.transform_vector3(Vec3::Y).normalize_or_zero();
                self.model.camera = Some(Camera { eye, target: eye + forward, up, fov_y: p.yfov.to_degrees() });
            }
            _ => self.model.notes.push(format!("camera of node {node_name:?}: only perspective cameras are read")),
        }
    }

    fn primitive(
        &mut self,
        prim: &gltf::Primitive<'_>,
        world: Mat4,
        name: String,
        reflector: bool,
    ) -> Result<(), SceneError> {
        use gltf::mesh::Mode;
        let mode = prim.mode();
        if !matches!(mode, Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan) {
            self.model.notes.push(format!("mesh {name:?}: a {mode:?} primitive, not triangles; left out"));
            return Ok(());
        }
        let what = |attr: &str| format!("mesh {name:?}: {attr}");
        let Some(pos_acc) = prim.get(&gltf::Semantic::Positions) else {
            return Err(error(self.label, what("a primitive without POSITION")));
        };
        self.check(&pos_acc, &[DataType::F32], Dimensions::Vec3, &what("POSITION"))?;
        let normal_acc = prim.get(&gltf::Semantic::Normals);
        if let Some(a) = &normal_acc {
            self.check(a, &[DataType::F32], Dimensions::Vec3, &what("NORMAL"))?;
            if a.count() != pos_acc.count() {
                return Err(error(self.label, what("NORMAL and POSITION counts differ")));
            }
        }
        let uv_acc = prim.get(&gltf::Semantic::TexCoords(0));
        if let Some(a) = &uv_acc {
            self.check(a, &[DataType::F32, DataType::U8, DataType::U16], Dimensions::Vec2, &what("TEXCOORD_0"))?;
            if a.count() != pos_acc.count() {
                return Err(error(self.label, what("TEXCOORD_0 and POSITION counts differ")));
            }
        }
        if let Some(a) = prim.indices() {
            self.check(&a, &[DataType::U8, DataType::U16, DataType::U32], Dimensions::Scalar, &what("indices"))?;
        }
        let tangent_acc = prim.get(&gltf::Semantic::Tangents);
        if let Some(a) = &tangent_acc {
            self.check(a, &[DataType::F32], Dimensions::Vec4, &what("TANGENT"))?;
            if a.count() != pos_acc.count() {
                return Err(error(self.label, what("TANGENT and POSITION counts differ")));
            }
        }
        let buffers = &self.buffers;
        let reader = prim.reader(|b| buffers.get(b.index()).copied());
        let positions: Vec<Vec3> = reader
            .read_positions()
            .ok_or_else(|| error(self.label, what("POSITION cannot be read")))?
            .map(|p| world.transform_point3(Vec3::from(p)))
            .collect();
        let normal_matrix = Mat3::from_mat4(world).inverse().transpose();
        let normals: Option<Vec<Vec3>> =
            reader.read_normals().map(|ns| ns.map(|n| (normal_matrix * Vec3::from(n)).normalize_or_zero()).collect());
        let uvs: Vec<Vec2> =
            reader.read_tex_coords(0).map_or_else(Vec::new, |t| t.into_f32().map(Vec2::from).collect());
        let file_tangents: Option<Vec<[f32; 4]>> = reader.read_tangents().map(|t| t.collect());
        let no_tangents = what("an anisotropic material needs TANGENT or TEXCOORD_0");
        let list: Vec<u32> = match reader.read_indices() {
            Some(i) => i.into_u32().collect(),
            None => (0..positions.len() as u32).collect(),
        };
        let mut indices = triangle_list(mode, &list);
        if let Some(&bad) = indices.iter().find(|&&i| i as usize >= positions.len()) {
            return Err(error(self.label, what(&format!("index {bad} is beyond its {} vertices", positions.len()))));
        }
        if Mat3::from_mat4(world).determinant() < 0.0 {
            for t in indices.chunks_exact_mut(3) {
                t.swap(1, 2);
            }
        }
        let material = match prim.material().index() {
            Some(i) => i,
            None => self.default_material(),
        };
        let m = &self.model.materials[material];
        let reflector = reflector
            || marked(prim.material().extras())
            || self.listed(prim.material().name())
            || m.name.to_ascii_lowercase().starts_with("reflector");
        let mut mesh =
            Mesh { name, material, positions, normals: Vec::new(), indices, reflector, uvs, tangents: Vec::new() };
        let smooth = match normals {
            Some(n) if n.iter().all(|v| v.length_squared() > 0.0) => {
                mesh.normals = n;
                true
            }
            _ => {
                flatten(&mut mesh);
                false
            }
        };
        if let Some(&rotation) = self.anisotropy_rotation.get(&material) {
            // (tangent, bitangent) per vertex; the file's only where its vertices were kept.
            let frames: Option<Vec<(Vec3, Vec3)>> = match file_tangents {
                Some(ts) if smooth => Some(
                    ts.iter()
                        .zip(&mesh.normals)
                        .map(|(t, n)| {
                            let tw = Mat3::from_mat4(world) * Vec3::new(t[0], t[1], t[2]);
                            (tw, t[3].signum() * n.cross(tw))
                        })
                        .collect(),
                ),
                _ => uv_frames(&mesh),
            };
            let Some(frames) = frames else { return Err(error(self.label, no_tangents)) };
            let (c, s) = (rotation.cos(), rotation.sin());
            mesh.tangents = frames.iter().map(|&(t, b)| c * t + s * b).map(|t| t.normalize_or_zero()).collect();
        }
        self.model.meshes.push(mesh);
        Ok(())
    }

    /// The accessor has one of `types` with `dims`, is dense, and lies inside its buffer.
    fn check(
        &self,
        a: &gltf::Accessor<'_>,
        types: &[DataType],
        dims: Dimensions,
        what: &str,
    ) -> Result<(), SceneError> {
        let fail = |why: String| Err(error(self.label, format!("{what} (accessor {}): {why}", a.index())));
        if a.sparse().is_some() {
            return fail("sparse accessors are not supported".into());
        }
        if !types.contains(&a.data_type()) || a.dimensions() != dims {
            return fail(format!("{:?} {:?} where {dims:?} of {types:?} is needed", a.dimensions(), a.data_type()));
        }
        if dims == Dimensions::Vec2 && a.data_type() != DataType::F32 && !a.normalized() {
            return fail("integer texture coordinates must be normalised".into());
        }
        let Some(view) = a.view() else { return fail("no bufferView".into()) };
        let size = a.size();
        let stride = view.stride().unwrap_or(size);
        if a.count() == 0 {
            return fail("no elements".into());
        }
        if stride < size {
            return fail(format!("stride {stride} is less than the element size {size}"));
        }
        let end = (a.count() as u128 - 1) * stride as u128 + size as u128 + a.offset() as u128;
        if end > view.length() as u128 {
            return fail(format!("it reaches byte {end} of a {}-byte bufferView", view.length()));
        }
        let buffer_len = self.buffers.get(view.buffer().index()).map_or(0, |b| b.len());
        if view.offset() as u128 + view.length() as u128 > buffer_len as u128 {
            return fail(format!("its bufferView runs past the end of a {buffer_len}-byte buffer"));
        }
        Ok(())
    }

    /// Brings every texture to one power-of-two size (what the GPU's texture array needs),
    /// within [`texture::MAX_TEXTURES`] and [`texture::MAX_TEXEL_BYTES`].
    fn finish_textures(&mut self) -> Result<(), SceneError> {
        if self.textures.is_empty() {
            return Ok(());
        }
        if self.textures.len() > texture::MAX_TEXTURES {
            return Err(error(
                self.label,
                format!("{} textures; at most {} are supported", self.textures.len(), texture::MAX_TEXTURES),
            ));
        }
        let largest = self.textures.values().map(|t| t.width.max(t.height)).max().unwrap_or(1);
        let mut side = largest.next_power_of_two().min(texture::MAX_TEXTURE_SIDE);
        while side > 1 && self.textures.len() as u64 * (side as u64).pow(2) * 16 > texture::MAX_TEXEL_BYTES {
            side /= 2;
        }
        let resized: HashMap<*const Texture, Arc<Texture>> =
            self.textures.values().map(|t| (Arc::as_ptr(t), Arc::new(t.resized(side, side)))).collect();
        let swap = |t: &mut Option<Arc<Texture>>| {
            if let Some(old) = t {
                *t = Some(resized[&Arc::as_ptr(old)].clone());
            }
        };
        for m in &mut self.model.materials {
            if let Some(maps) = &mut m.maps {
                swap(&mut maps.base_color_texture);
                swap(&mut maps.metallic_roughness_texture);
            }
        }
        Ok(())
    }
}

/// An sgltc material from glTF's parameters: the untextured values in the plain fields, the
/// maps kept when there are textures.
fn material(name: String, maps: MetallicRoughness, emission: Vec3) -> Material {
    let p = maps.untextured();
    Material {
        name,
        albedo: p.albedo,
        f0: p.f0,
        roughness: p.alpha,
        emission,
        maps: maps.is_textured().then_some(maps),
        anisotropy: None,
    }
}

/// A glTF image as linear RGBA (base colours are sRGB-encoded).
fn decode(data: &gltf::image::Data, srgb: bool) -> Option<Texture> {
    use gltf::image::Format;
    let (w, h) = (data.width, data.height);
    let channels = match data.format {
        Format::R8 | Format::R16 => 1,
        Format::R8G8 | Format::R16G16 => 2,
        Format::R8G8B8 | Format::R16G16B16 | Format::R32G32B32FLOAT => 3,
        Format::R8G8B8A8 | Format::R16G16B16A16 | Format::R32G32B32A32FLOAT => 4,
    };
    let values: Vec<f32> = match data.format {
        Format::R8 | Format::R8G8 | Format::R8G8B8 | Format::R8G8B8A8 => {
            data.pixels.iter().map(|&b| b as f32 / 255.0).collect()
        }
        Format::R16 | Format::R16G16 | Format::R16G16B16 | Format::R16G16B16A16 => {
            data.pixels.chunks_exact(2).map(|c| u16::from_le_bytes([c[0], c[1]]) as f32 / 65535.0).collect()
        }
        Format::R32G32B32FLOAT | Format::R32G32B32A32FLOAT => {
            data.pixels.chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect()
        }
    };
    texture_from(w, h, channels, values, srgb)
}

/// `channels` values a texel (grey, grey + alpha, RGB or RGBA), row by row, as a linear
/// texture; `None` when they do not fill `w × h`.
fn texture_from(w: u32, h: u32, channels: u64, values: Vec<f32>, srgb: bool) -> Option<Texture> {
    if values.len() as u64 != w as u64 * h as u64 * channels {
        return None;
    }
    let texels = values
        .chunks_exact(channels as usize)
        .map(|c| {
            let v = match c.len() {
                1 => Vec4::new(c[0], c[0], c[0], 1.0),
                2 => Vec4::new(c[0], c[0], c[0], c[1]),
                3 => Vec4::new(c[0], c[1], c[2], 1.0),
                _ => Vec4::new(c[0], c[1], c[2], c[3]),
            };
            let v = if v.is_finite() { v.clamp(Vec4::ZERO, Vec4::ONE) } else { Vec4::ZERO };
            if srgb {
                Vec4::new(srgb_to_linear(v.x), srgb_to_linear(v.y), srgb_to_linear(v.z), v.w)
            } else {
                v
            }
        })
        .collect();
    Texture::new(w, h, texels)
}

/// Strips and fans as triangle lists.
fn triangle_list(mode: gltf::mesh::Mode, list: &[u32]) -> Vec<u32> {
    use gltf::mesh::Mode;
    match mode {
        Mode::TriangleStrip => (2..list.len())
            .flat_map(|i| {
                if i % 2 == 0 {
                    [list[i - 2], list[i - 1], list[i]]
                } else {
                    [list[i - 1], list[i - 2], list[i]]
                }
            })
            .collect(),
        Mode::TriangleFan => (2..list.len()).flat_map(|i| [list[0], list[i - 1], list[i]]).collect(),
        _ => list[..list.len() / 3 * 3].to_vec(),
    }
}

/// Per vertex, the directions of increasing u and v summed over its faces (the tangent frame
/// of the texture coordinates), or `None` without texture coordinates.
fn uv_frames(mesh: &Mesh) -> Option<Vec<(Vec3, Vec3)>> {
    if mesh.uvs.len() != mesh.positions.len() {
        return None;
    }
    let mut frames = vec![(Vec3::ZERO, Vec3::ZERO); mesh.positions.len()];
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| t[k] as usize);
        let (e1, e2) = (mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        let (d1, d2) = (mesh.uvs[b] - mesh.uvs[a], mesh.uvs[c] - mesh.uvs[a]);
        let det = d1.x * d2.y - d2.x * d1.y;
        if !(det.abs() > 1e-20 && det.is_finite()) {
            continue;
        }
        let du = (e1 * d2.y - e2 * d1.y) / det;
        let dv = (e2 * d1.x - e1 * d2.x) / det;
        if !(du.is_finite() && dv.is_finite()) {
            continue;
        }
        for v in [a, b, c] {
            frames[v].0 += du;
            frames[v].1 += dv;
        }
    }
    Some(frames)
}

/// Flat faces: each triangle its own three vertices with the face normal (glTF's rule for a
/// primitive without normals).
fn flatten(mesh: &mut Mesh) {
    let (positions, uvs) = (std::mem::take(&mut mesh.positions), std::mem::take(&mut mesh.uvs));
    let indices = std::mem::take(&mut mesh.indices);
    for t in indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| positions[t[k] as usize]);
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or(Vec3::Z);
        for k in 0..3 {
            mesh.indices.push(mesh.positions.len() as u32);
            mesh.positions.push(p[k]);
            mesh.normals.push(n);
            if !uvs.is_empty() {
                mesh.uvs.push(uvs[t[k] as usize]);
            }
        }
    }
}
