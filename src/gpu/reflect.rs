//! What a composed WGSL module declares, read with naga: its bindings (group, number, type,
//! which entry points use them), its entry points (stage, workgroup size), its constants and
//! the layout of its structs. Bind-group layouts are built from this ([`super::bind`]), so a
//! binding's number and type are written once, in WGSL.

use super::shader::ShaderError;
use naga::valid::{Capabilities, ValidationFlags, Validator};

/// What a binding holds, as far as a bind-group layout cares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BindingKind {
    /// `var<uniform>`.
    Uniform,
    /// `var<storage, read>` or `var<storage, read_write>`.
    Storage {
        /// Declared `read`.
        read_only: bool,
    },
    /// A sampled texture (read with `textureLoad`, filtered, or compared for depth).
    Texture {
        /// `texture_depth_*`.
        depth: bool,
        /// `2d`, `2d_array`, …
        dimension: wgpu::TextureViewDimension,
        /// A float texture some entry point samples with a `sampler` (so its layout must be
        /// filterable); textures read with `textureLoad` are not.
        filterable: bool,
    },
    /// `sampler` or `sampler_comparison`.
    Sampler {
        /// `sampler_comparison`.
        comparison: bool,
        /// A `sampler` some entry point samples a float texture with (a filtering layout).
        filtering: bool,
    },
}

/// One `@group(g) @binding(b) var … name: T` of a module.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Binding {
    /// The global's name: Rust binds resources by it.
    pub name: String,
    /// `@group`.
    pub group: u32,
    /// `@binding`.
    pub binding: u32,
    /// What it holds.
    pub kind: BindingKind,
    /// Bytes of its type (uniforms, and storage buffers of a fixed size); `None` for
    /// runtime-sized arrays and handles.
    pub size: Option<u64>,
    /// The stages of the entry points that use it (empty in a bindings-only module).
    pub stages: wgpu::ShaderStages,
}

/// One entry point.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EntryPoint {
    /// Its function name.
    pub name: String,
    /// Vertex, fragment or compute.
    pub stage: wgpu::ShaderStages,
    /// `@workgroup_size` of a compute entry (`[0; 3]` otherwise).
    pub workgroup_size: [u32; 3],
}

/// The reflection of one composed module.
#[derive(Clone, Debug)]
pub struct Reflection {
    /// Every resource binding, in declaration order.
    pub bindings: Vec<Binding>,
    /// Every entry point.
    pub entry_points: Vec<EntryPoint>,
    module: naga::Module,
}

impl Reflection {
    /// Parses and validates `source` (named `label` in errors).
    pub fn new(source: &str, label: &str) -> Result<Reflection, ShaderError> {
        let invalid = |message: String| ShaderError::Invalid { shader: label.to_string(), message };
        let module = naga::front::wgsl::parse_str(source).map_err(|e| invalid(e.emit_to_string(source)))?;
        // Every capability: what the adapter accepts is wgpu's check, and tests/wgsl_modules.rs
        // validates every shader against WebGPU's.
        let info = Validator::new(ValidationFlags::all(), Capabilities::all())
            .validate(&module)
            .map_err(|e| invalid(e.emit_to_string(source)))?;
        let mut layouter = naga::proc::Layouter::default();
        layouter.update(module.to_ctx()).map_err(|e| invalid(e.to_string()))?;
        let entry_points: Vec<EntryPoint> = module
            .entry_points
            .iter()
            .map(|e| EntryPoint { name: e.name.clone(), stage: stage(e.stage), workgroup_size: e.workgroup_size })
            .collect();
        // (texture, sampler) pairs the entry points sample with: their layouts filter.
        let sampled: Vec<(naga::Handle<naga::GlobalVariable>, naga::Handle<naga::GlobalVariable>)> = (0..entry_points
            .len())
            .flat_map(|i| info.get_entry_point(i).sampling_set.iter().map(|k| (k.image, k.sampler)))
            .filter(|(_, sampler)| {
                matches!(
                    module.types[module.global_variables[*sampler].ty].inner,
                    naga::TypeInner::Sampler { comparison: false }
                )
            })
            .collect();
        let mut bindings = Vec::new();
        for (handle, global) in module.global_variables.iter() {
            let Some(rb) = &global.binding else { continue };
            let name = global.name.clone().unwrap_or_default();
            let unsupported = |what: &str| ShaderError::UnsupportedBinding {
                shader: label.to_string(),
                name: name.clone(),
                what: what.to_string(),
            };
            let inner = &module.types[global.ty].inner;
            let kind = match (global.space, inner) {
                (naga::AddressSpace::Uniform, _) => BindingKind::Uniform,
                (naga::AddressSpace::Storage { access }, _) => {
                    BindingKind::Storage { read_only: !access.contains(naga::StorageAccess::STORE) }
                }
                (naga::AddressSpace::Handle, naga::TypeInner::Sampler { comparison }) => BindingKind::Sampler {
                    comparison: *comparison,
                    filtering: sampled.iter().any(|(_, s)| *s == handle),
                },
                (naga::AddressSpace::Handle, naga::TypeInner::Image { dim, arrayed, class }) => {
                    let depth = match class {
                        naga::ImageClass::Sampled { kind: naga::ScalarKind::Float, multi: false } => false,
                        naga::ImageClass::Depth { multi: false } => true,
                        _ => return Err(unsupported("a texture other than 2D float or depth")),
                    };
                    let dimension = match (dim, arrayed) {
                        (naga::ImageDimension::D2, false) => wgpu::TextureViewDimension::D2,
                        (naga::ImageDimension::D2, true) => wgpu::TextureViewDimension::D2Array,
                        _ => return Err(unsupported("a texture that is not 2d or 2d_array")),
                    };
                    let filterable = !depth && sampled.iter().any(|(t, _)| *t == handle);
                    BindingKind::Texture { depth, dimension, filterable }
                }
                _ => return Err(unsupported("neither a buffer, a texture nor a sampler")),
            };
            let size = match kind {
                BindingKind::Uniform | BindingKind::Storage { .. } => fixed_size(&module, &layouter, global.ty),
                _ => None,
            };
            let mut stages = wgpu::ShaderStages::NONE;
            for (i, e) in entry_points.iter().enumerate() {
                if !info.get_entry_point(i)[handle].is_empty() {
                    stages |= e.stage;
                }
            }
            bindings.push(Binding { name, group: rb.group, binding: rb.binding, kind, size, stages });
        }
        Ok(Reflection { bindings, entry_points, module })
    }

    /// The binding named `name`.
    pub fn binding(&self, name: &str) -> Option<&Binding> {
        self.bindings.iter().find(|b| b.name == name)
    }

    /// The workgroup size of compute entry point `entry`.
    pub fn workgroup_size(&self, entry: &str) -> Option<[u32; 3]> {
        self.entry_points
            .iter()
            .find(|e| e.name == entry && e.stage == wgpu::ShaderStages::COMPUTE)
            .map(|e| e.workgroup_size)
    }

    /// The value of a scalar `const` (u32, i32, f32 or bool, as f64), for the tests that
    /// check WGSL and Rust agree on shared constants.
    pub fn constant(&self, name: &str) -> Option<f64> {
        let (_, c) = self.module.constants.iter().find(|(_, c)| c.name.as_deref() == Some(name))?;
        match self.module.global_expressions[c.init] {
            naga::Expression::Literal(l) => match l {
                naga::Literal::U32(v) => Some(v as f64),
                naga::Literal::I32(v) => Some(v as f64),
                naga::Literal::F32(v) => Some(v as f64),
                naga::Literal::Bool(v) => Some(v as u8 as f64),
                _ => None,
            },
            _ => None,
        }
    }

    /// How many call statements anywhere in the module (functions and entry points) call the
    /// function named `name`: lavapipe inlines each, so the receiver's large functions are
    /// called from one place (`tests/wgsl_modules.rs`).
    pub fn call_sites(&self, name: &str) -> usize {
        fn walk(block: &naga::Block, module: &naga::Module, name: &str) -> usize {
            block
                .iter()
                .map(|statement| match statement {
                    naga::Statement::Call { function, .. } => {
                        (module.functions[*function].name.as_deref() == Some(name)) as usize
                    }
                    naga::Statement::Block(b) => walk(b, module, name),
                    naga::Statement::If { accept, reject, .. } => {
                        walk(accept, module, name) + walk(reject, module, name)
                    }
                    naga::Statement::Switch { cases, .. } => cases.iter().map(|c| walk(&c.body, module, name)).sum(),
                    naga::Statement::Loop { body, continuing, .. } => {
                        walk(body, module, name) + walk(continuing, module, name)
                    }
                    _ => 0,
                })
                .sum()
        }
        let m = &self.module;
        m.functions.iter().map(|(_, f)| walk(&f.body, m, name)).sum::<usize>()
            + m.entry_points.iter().map(|e| walk(&e.function.body, m, name)).sum::<usize>()
    }

    /// Size and `(member, offset)` list of struct `name`, as naga lays it out for WGSL.
    pub fn struct_layout(&self, name: &str) -> Option<(u64, Vec<(String, u64)>)> {
        self.module.types.iter().find_map(|(_, t)| match (&t.name, &t.inner) {
            (Some(n), naga::TypeInner::Struct { members, span }) if n == name => Some((
                *span as u64,
                members.iter().map(|m| (m.name.clone().unwrap_or_default(), m.offset as u64)).collect(),
            )),
            _ => None,
        })
    }
}

fn stage(s: naga::ShaderStage) -> wgpu::ShaderStages {
    match s {
        naga::ShaderStage::Vertex => wgpu::ShaderStages::VERTEX,
        naga::ShaderStage::Fragment => wgpu::ShaderStages::FRAGMENT,
        naga::ShaderStage::Compute => wgpu::ShaderStages::COMPUTE,
        _ => wgpu::ShaderStages::NONE,
    }
}

/// The byte size of a type that has one (not a runtime-sized array, nor a struct ending in one).
fn fixed_size(module: &naga::Module, layouter: &naga::proc::Layouter, ty: naga::Handle<naga::Type>) -> Option<u64> {
    let runtime_sized = |t: naga::Handle<naga::Type>| {
        matches!(module.types[t].inner, naga::TypeInner::Array { size: naga::ArraySize::Dynamic, .. })
    };
    match &module.types[ty].inner {
        naga::TypeInner::Array { size: naga::ArraySize::Dynamic, .. } => None,
        naga::TypeInner::Struct { members, .. } if members.last().is_some_and(|m| runtime_sized(m.ty)) => None,
        _ => Some(layouter[ty].size as u64),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_bindings_stages_and_constants() {
        let src = "
            const N: u32 = 7u;
            struct S { a: vec3f, b: u32, c: vec2f }
            @group(1) @binding(2) var<uniform> s: S;
            @group(1) @binding(3) var<storage, read> xs: array<f32>;
            @group(3) @binding(0) var<storage, read_write> out: array<f32>;
            @group(3) @binding(1) var t: texture_depth_2d_array;
            @group(3) @binding(5) var unused: sampler_comparison;
            @compute @workgroup_size(8, 4)
            fn main(@builtin(global_invocation_id) id: vec3u) { out[id.x] = xs[id.x] * s.c.x + textureLoad(t, vec2i(0), 0, 0); }
        ";
        let r = Reflection::new(src, "test").unwrap();
        let s = r.binding("s").unwrap();
        assert_eq!((s.group, s.binding, s.kind, s.size), (1, 2, BindingKind::Uniform, Some(32)));
        assert_eq!(s.stages, wgpu::ShaderStages::COMPUTE);
        assert_eq!(r.binding("xs").unwrap().kind, BindingKind::Storage { read_only: true });
        assert_eq!(r.binding("xs").unwrap().size, None);
        assert_eq!(r.binding("out").unwrap().kind, BindingKind::Storage { read_only: false });
        assert_eq!(
            r.binding("t").unwrap().kind,
            BindingKind::Texture { depth: true, dimension: wgpu::TextureViewDimension::D2Array, filterable: false }
        );
        assert_eq!(r.binding("unused").unwrap().stages, wgpu::ShaderStages::NONE);
        assert_eq!(r.workgroup_size("main"), Some([8, 4, 1]));
        assert_eq!(r.constant("N"), Some(7.0));
        assert_eq!(
            r.struct_layout("S"),
            Some((32, vec![("a".to_string(), 0), ("b".to_string(), 12), ("c".to_string(), 16)]))
        );
        assert!(matches!(Reflection::new("fn f( {", "bad"), Err(ShaderError::Invalid { .. })));
    }
}
