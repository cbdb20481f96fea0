//! Bind groups built from the WGSL, so that a binding's number and type are written once.
//!
//! Every pipeline sees up to four bind groups, by number:
//!
//! | group | set | WGSL module | what |
//! |---|---|---|---|
//! | 0 | [`TABLES`] | `bindings/tables` | the fitted SG and GGX tables |
//! | 1 | [`SCENE`] | `bindings/scene` | the frame uniform, lights, materials, reflectors, shadow maps |
//! | 2 | [`DERIVED`] | `bindings/derived` | the G-buffer and the reflectors' radiance |
//! | 3 | the entry's own | the entry module | its outputs and inputs no other pass reads |
//!
//! Groups 0–2 are *sets*: one layout and one bind group each, shared by every pipeline that
//! imports the set's module. Group 3 is declared by each entry module itself. Layouts come
//! from naga's reading of the composed WGSL ([`super::reflect`]); Rust binds resources **by
//! name** ([`GroupLayout::bind`]), and each resource is checked against the binding's type
//! (buffer usage and size, texture kind), so a change on one side that the other does not
//! follow is an error naming the binding, not a wrong image.

use super::reflect::{Binding, BindingKind, Reflection};
use super::shader::{ShaderError, ShaderSpec};
use super::GpuError;

/// A bind group shared by several pipelines, declared by one WGSL bindings module.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SetSpec {
    /// Its name in errors.
    pub name: &'static str,
    /// The module that declares it.
    pub module: &'static str,
    /// Its `@group`.
    pub group: u32,
    /// The stages it is visible to.
    pub visibility: wgpu::ShaderStages,
}

/// Group 0: the fitted tables (`wgsl/bindings/tables.wgsl`).
pub const TABLES: SetSpec = SetSpec {
    name: "tables",
    module: "bindings/tables",
    group: 0,
    visibility: wgpu::ShaderStages::FRAGMENT.union(wgpu::ShaderStages::COMPUTE),
};
/// Group 1: the scene and the frame uniform (`wgsl/bindings/scene.wgsl`).
pub const SCENE: SetSpec = SetSpec {
    name: "scene",
    module: "bindings/scene",
    group: 1,
    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT.union(wgpu::ShaderStages::COMPUTE),
};
/// Group 2: what earlier passes made (`wgsl/bindings/derived.wgsl`).
pub const DERIVED: SetSpec = SetSpec {
    name: "derived",
    module: "bindings/derived",
    group: 2,
    visibility: wgpu::ShaderStages::FRAGMENT.union(wgpu::ShaderStages::COMPUTE),
};
/// The sets, by group number.
pub const SETS: [SetSpec; 3] = [TABLES, SCENE, DERIVED];
/// The group of an entry module's own bindings.
pub const OWN_GROUP: u32 = 3;

/// One bind group's layout, with the WGSL bindings it was made from.
#[derive(Debug)]
pub struct GroupLayout {
    label: String,
    group: u32,
    bindings: Vec<Binding>,
    dynamic: Vec<String>,
    /// The wgpu layout.
    pub layout: wgpu::BindGroupLayout,
}

impl GroupLayout {
    /// The layout of `bindings` (all in one group), visible to `visibility` or, where that is
    /// empty, to the stages that use each binding; `dynamic` names the uniforms bound at a
    /// dynamic offset.
    fn new(
        device: &wgpu::Device,
        label: &str,
        bindings: Vec<Binding>,
        visibility: wgpu::ShaderStages,
        dynamic: &[&str],
    ) -> Result<GroupLayout, GpuError> {
        for name in dynamic {
            match bindings.iter().find(|b| b.name == *name) {
                Some(b) if b.kind == BindingKind::Uniform => {}
                _ => {
                    return Err(binding_error(
                        label,
                        name,
                        "is not a uniform of this group, so it has no dynamic offset",
                    ))
                }
            }
        }
        let entries: Vec<wgpu::BindGroupLayoutEntry> = bindings
            .iter()
            .map(|b| wgpu::BindGroupLayoutEntry {
                binding: b.binding,
                visibility: if visibility.is_empty() { b.stages } else { visibility },
                ty: layout_type(b, dynamic.contains(&b.name.as_str())),
                count: None,
            })
            .collect();
        let layout =
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some(label), entries: &entries });
        Ok(GroupLayout {
            label: label.to_string(),
            group: bindings.first().map_or(OWN_GROUP, |b| b.group),
            bindings,
            dynamic: dynamic.iter().map(|s| s.to_string()).collect(),
            layout,
        })
    }

    /// The layout of a set, from its bindings module.
    pub fn set(device: &wgpu::Device, spec: &SetSpec) -> Result<GroupLayout, GpuError> {
        let reflection = Reflection::new(&ShaderSpec::new(spec.module).source()?, spec.module)?;
        let bindings: Vec<Binding> = reflection.bindings.into_iter().filter(|b| b.group == spec.group).collect();
        GroupLayout::new(device, spec.name, bindings, spec.visibility, &[])
    }

    /// The bindings, in declaration order.
    pub fn bindings(&self) -> &[Binding] {
        &self.bindings
    }

    /// The group number.
    pub fn group(&self) -> u32 {
        self.group
    }

    /// A bind group of `resources`, given by WGSL name: every binding of the layout exactly
    /// once, each of the right kind and size.
    pub fn bind(
        &self,
        device: &wgpu::Device,
        resources: &[(&str, wgpu::BindingResource<'_>)],
    ) -> Result<wgpu::BindGroup, GpuError> {
        for (name, _) in resources {
            if !self.bindings.iter().any(|b| b.name == *name) {
                return Err(binding_error(&self.label, name, "is supplied by Rust but not declared in the WGSL"));
            }
        }
        let mut entries = Vec::with_capacity(self.bindings.len());
        for b in &self.bindings {
            let mut found = resources.iter().filter(|(n, _)| *n == b.name);
            let Some((_, resource)) = found.next() else {
                return Err(binding_error(&self.label, &b.name, "is declared in the WGSL but Rust supplies nothing"));
            };
            if found.next().is_some() {
                return Err(binding_error(&self.label, &b.name, "is supplied twice"));
            }
            check(b, resource, self.dynamic.contains(&b.name))
                .map_err(|p| binding_error(&self.label, &b.name, &p.0))?;
            entries.push(wgpu::BindGroupEntry { binding: b.binding, resource: resource.clone() });
        }
        Ok(device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(&self.label),
            layout: &self.layout,
            entries: &entries,
        }))
    }

    /// `buffer` as the dynamic-offset binding `name`: a window the size of its WGSL type.
    pub fn dynamic_window<'a>(&self, name: &str, buffer: &'a wgpu::Buffer) -> wgpu::BindingResource<'a> {
        let size = self.bindings.iter().find(|b| b.name == name).and_then(|b| b.size).and_then(wgpu::BufferSize::new);
        wgpu::BindingResource::Buffer(wgpu::BufferBinding { buffer, offset: 0, size })
    }
}

fn binding_error(shader: &str, name: &str, problem: &str) -> GpuError {
    GpuError::Binding { shader: shader.to_string(), name: name.to_string(), problem: problem.to_string() }
}

fn layout_type(b: &Binding, dynamic: bool) -> wgpu::BindingType {
    let min_binding_size = b.size.and_then(wgpu::BufferSize::new);
    match b.kind {
        BindingKind::Uniform => wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: dynamic,
            min_binding_size,
        },
        BindingKind::Storage { read_only } => wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size,
        },
        // Textures read with `textureLoad` need no filtering layout; those an entry samples do.
        BindingKind::Texture { depth, dimension, filterable } => wgpu::BindingType::Texture {
            sample_type: if depth {
                wgpu::TextureSampleType::Depth
            } else {
                wgpu::TextureSampleType::Float { filterable }
            },
            view_dimension: dimension,
            multisampled: false,
        },
        BindingKind::Sampler { comparison, filtering } => wgpu::BindingType::Sampler(if comparison {
            wgpu::SamplerBindingType::Comparison
        } else if filtering {
            wgpu::SamplerBindingType::Filtering
        } else {
            wgpu::SamplerBindingType::NonFiltering
        }),
    }
}

/// Why a resource cannot be bound where it was offered, in words.
struct Mismatch(String);

impl From<String> for Mismatch {
    fn from(s: String) -> Mismatch {
        Mismatch(s)
    }
}

impl From<&str> for Mismatch {
    fn from(s: &str) -> Mismatch {
        Mismatch(s.to_string())
    }
}

/// Whether `resource` can be bound as `b`.
fn check(b: &Binding, resource: &wgpu::BindingResource<'_>, dynamic: bool) -> Result<(), Mismatch> {
    use wgpu::BindingResource as R;
    match (b.kind, resource) {
        (BindingKind::Uniform | BindingKind::Storage { .. }, R::Buffer(buf)) => {
            let (usage, what) = match b.kind {
                BindingKind::Uniform => (wgpu::BufferUsages::UNIFORM, "a uniform"),
                _ => (wgpu::BufferUsages::STORAGE, "a storage buffer"),
            };
            if !buf.buffer.usage().contains(usage) {
                return Err(format!(
                    "is {what} in the WGSL, but the buffer Rust binds has usage {:?}",
                    buf.buffer.usage()
                )
                .into());
            }
            if dynamic && buf.size.is_none() {
                return Err(
                    "has a dynamic offset, so Rust must bind a window of it (GroupLayout::dynamic_window)".into()
                );
            }
            let bound = buf.size.map_or(buf.buffer.size().saturating_sub(buf.offset), |s| s.get());
            match b.size {
                Some(need) if bound < need => {
                    Err(format!("its WGSL type needs {need} bytes, but Rust binds {bound} (a layout mismatch)").into())
                }
                _ => Ok(()),
            }
        }
        (BindingKind::Texture { depth, .. }, R::TextureView(view)) => {
            let t = view.texture();
            if !t.usage().contains(wgpu::TextureUsages::TEXTURE_BINDING) {
                return Err(format!("the texture Rust binds has no TEXTURE_BINDING usage ({:?})", t.usage()).into());
            }
            if t.format().is_depth_stencil_format() != depth {
                return Err(format!(
                    "is a {} texture in the WGSL, but Rust binds a {:?} texture",
                    if depth { "depth" } else { "float" },
                    t.format()
                )
                .into());
            }
            Ok(())
        }
        (BindingKind::Sampler { .. }, R::Sampler(_)) => Ok(()),
        (kind, _) => Err(format!("is {kind:?} in the WGSL, but Rust binds another kind of resource").into()),
    }
}

/// The layouts of the three sets on one device.
#[derive(Debug)]
pub struct SetLayouts {
    /// By group number.
    pub sets: [GroupLayout; 3],
}

impl SetLayouts {
    /// Reads the bindings modules and makes their layouts.
    pub fn new(device: &wgpu::Device) -> Result<SetLayouts, GpuError> {
        Ok(SetLayouts {
            sets: [
                GroupLayout::set(device, &TABLES)?,
                GroupLayout::set(device, &SCENE)?,
                GroupLayout::set(device, &DERIVED)?,
            ],
        })
    }
}

/// Something bind groups are set on: a compute or a render pass.
pub trait BindTarget {
    /// `set_bind_group`.
    fn set_group(&mut self, index: u32, group: &wgpu::BindGroup, offsets: &[u32]);
}

impl BindTarget for wgpu::ComputePass<'_> {
    fn set_group(&mut self, index: u32, group: &wgpu::BindGroup, offsets: &[u32]) {
        self.set_bind_group(index, group, offsets);
    }
}

impl BindTarget for wgpu::RenderPass<'_> {
    fn set_group(&mut self, index: u32, group: &wgpu::BindGroup, offsets: &[u32]) {
        self.set_bind_group(index, group, offsets);
    }
}

/// The bind groups of the three sets for one frame's resources (a set a caller does not
/// have is `None`; a shader that uses it then fails wgpu's validation).
#[derive(Clone, Copy, Debug, Default)]
pub struct SetGroups<'a> {
    /// By group number.
    pub groups: [Option<&'a wgpu::BindGroup>; 3],
}

/// A composed, specialised WGSL module on the device, with its pipeline layout.
#[derive(Debug)]
pub struct Shader {
    /// The spec's label, for errors.
    pub label: String,
    /// The wgpu module.
    pub module: wgpu::ShaderModule,
    /// What naga read of it.
    pub reflection: Reflection,
    /// The layout of the entry's own group ([`OWN_GROUP`]), if it declares bindings there.
    pub own: Option<GroupLayout>,
    /// Groups 0–3 as the entry uses them.
    pub pipeline_layout: wgpu::PipelineLayout,
    uses: [bool; 4],
}

impl Shader {
    /// Composes `spec`, reads it, and makes its module and pipeline layout; `dynamic` names
    /// own-group uniforms bound at a dynamic offset.
    pub fn new(
        device: &wgpu::Device,
        spec: &ShaderSpec,
        sets: &SetLayouts,
        dynamic: &[&str],
    ) -> Result<Shader, GpuError> {
        Shader::from_source(device, &spec.label(), &spec.source()?, sets, dynamic)
    }

    /// [`Shader::new`] from WGSL source (the tests feed it altered shaders).
    pub fn from_source(
        device: &wgpu::Device,
        label: &str,
        source: &str,
        sets: &SetLayouts,
        dynamic: &[&str],
    ) -> Result<Shader, GpuError> {
        let reflection = Reflection::new(source, label)?;
        let mut uses = [false; 4];
        let mut own = Vec::new();
        for b in &reflection.bindings {
            match b.group {
                g @ 0..=2 => {
                    let set = &sets.sets[g as usize];
                    if !set.bindings.iter().any(|s| s.name == b.name && s.binding == b.binding && s.kind == b.kind) {
                        return Err(binding_error(
                            label,
                            &b.name,
                            &format!(
                                "is declared at @group({g}) @binding({}), which belongs to the `{}` set (wgsl/{}.wgsl), \
                                 where no such binding is declared: import the set, or declare it in @group({OWN_GROUP})",
                                b.binding, SETS[g as usize].name, SETS[g as usize].module
                            ),
                        ));
                    }
                    uses[g as usize] = true;
                }
                OWN_GROUP => {
                    uses[OWN_GROUP as usize] = true;
                    own.push(b.clone());
                }
                g => {
                    return Err(binding_error(label, &b.name, &format!("is in @group({g}); sgltc uses groups 0 to 3")))
                }
            }
        }
        let own = if own.is_empty() {
            if let Some(d) = dynamic.first() {
                return Err(binding_error(label, d, "is named dynamic, but the entry declares no own bindings"));
            }
            None
        } else {
            Some(GroupLayout::new(device, label, own, wgpu::ShaderStages::NONE, dynamic)?)
        };
        let layouts: Vec<Option<&wgpu::BindGroupLayout>> = (0..4)
            .map(|g| match g {
                3 => own.as_ref().map(|o| &o.layout),
                _ => uses[g].then(|| &sets.sets[g].layout),
            })
            .collect();
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(label),
            bind_group_layouts: &layouts,
            immediate_size: 0,
        });
        let descriptor =
            wgpu::ShaderModuleDescriptor { label: Some(label), source: wgpu::ShaderSource::Wgsl(source.into()) };
        let module = if super::shader::loop_bounding() {
            device.create_shader_module(descriptor)
        } else {
            let mut checks = wgpu::ShaderRuntimeChecks::checked();
            checks.force_loop_bounding = false;
            // SAFETY: only bounds checks are kept on; every loop in wgsl/ ends by its own
            // bound (see `shader::without_loop_bounding`), which is what an unbounded module
            // must guarantee.
            unsafe { device.create_shader_module_trusted(descriptor, checks) }
        };
        Ok(Shader { label: label.to_string(), module, reflection, own, pipeline_layout, uses })
    }

    /// The layout of the own group; an error if the entry declares none.
    pub fn own(&self) -> Result<&GroupLayout, GpuError> {
        self.own.as_ref().ok_or_else(|| binding_error(&self.label, "(own group)", "the entry declares no own bindings"))
    }

    /// The compute pipeline of entry point `entry`.
    pub fn compute_pipeline(&self, device: &wgpu::Device, entry: &str) -> wgpu::ComputePipeline {
        device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(&self.label),
            layout: Some(&self.pipeline_layout),
            module: &self.module,
            entry_point: Some(entry),
            compilation_options: Default::default(),
            cache: None,
        })
    }

    /// A compute pipeline of entry point `entry` that is built the first time it is used.
    pub fn lazy_compute_pipeline(&self, device: &wgpu::Device, entry: &'static str) -> LazyPipeline {
        LazyPipeline { device: device.clone(), entry, pipeline: std::sync::OnceLock::new() }
    }

    /// Workgroups of compute entry `entry` that cover `invocations` (at least one per axis).
    pub fn workgroups(&self, entry: &str, invocations: [u32; 3]) -> Result<[u32; 3], GpuError> {
        let size = self.reflection.workgroup_size(entry).ok_or_else(|| {
            GpuError::Shader(ShaderError::UnknownModule(format!("{}: compute entry {entry}", self.label)))
        })?;
        Ok([0, 1, 2].map(|i| invocations[i].div_ceil(size[i].max(1)).max(1)))
    }

    /// Sets the set groups this pipeline uses, and its own group at `offsets`.
    pub fn bind(
        &self,
        pass: &mut impl BindTarget,
        sets: &SetGroups<'_>,
        own: Option<&wgpu::BindGroup>,
        offsets: &[u32],
    ) {
        for g in 0..3 {
            if let (true, Some(group)) = (self.uses[g], sets.groups[g]) {
                pass.set_group(g as u32, group, &[]);
            }
        }
        if let (true, Some(group)) = (self.uses[OWN_GROUP as usize], own) {
            pass.set_group(OWN_GROUP, group, offsets);
        }
    }
}

/// A compute pipeline built on first use ([`Shader::lazy_compute_pipeline`]). Compiling a
/// large pipeline is the slow part of a renderer's start on software adapters (SwiftShader
/// took minutes for all of them), and a frame uses one receiver variant, or the reference.
#[derive(Debug)]
pub struct LazyPipeline {
    device: wgpu::Device,
    entry: &'static str,
    pipeline: std::sync::OnceLock<wgpu::ComputePipeline>,
}

impl LazyPipeline {
    /// The pipeline of `shader` (the one this was made from), built now if it was not before.
    pub fn get(&self, shader: &Shader) -> &wgpu::ComputePipeline {
        self.pipeline.get_or_init(|| shader.compute_pipeline(&self.device, self.entry))
    }
}
