//! Every struct the host writes for a shader has naga's WGSL layout: the same size and, member
//! by member, the same offsets (padding members aside). A field added on one side only, or
//! reordered, fails here instead of shifting every value after it.

use sgltc::gpu::reflect::Reflection;
use sgltc::gpu::shader::ShaderSpec;
use sgltc::render::frame::FrameUniform;
use sgltc::render::gpu_scene::{GpuEmitterTriangle, GpuLight, GpuLobe, GpuMaterial, GpuRadiance, GpuReflector};

/// `(size, [(field, offset)])` of a Rust struct.
macro_rules! rust_layout {
    ($t:ty { $($f:ident),* $(,)? }) => {
        (std::mem::size_of::<$t>() as u64, vec![$((stringify!($f), std::mem::offset_of!($t, $f) as u64)),*])
    };
}

fn check(shader: &Reflection, wgsl: &str, (size, fields): (u64, Vec<(&str, u64)>)) {
    let (wgsl_size, members) = shader.struct_layout(wgsl).unwrap_or_else(|| panic!("no WGSL struct {wgsl}"));
    assert_eq!(wgsl_size, size, "{wgsl}: WGSL size {wgsl_size}, Rust {size}");
    let members: Vec<(String, u64)> = members.into_iter().filter(|(n, _)| !n.starts_with("pad")).collect();
    for (name, offset) in &members {
        let rust = fields.iter().find(|(f, _)| f == name).unwrap_or_else(|| panic!("{wgsl}.{name} has no Rust field"));
        assert_eq!(rust.1, *offset, "{wgsl}.{name}: WGSL offset {offset}, Rust {}", rust.1);
    }
    for (field, _) in &fields {
        assert!(
            field.starts_with("pad") || field.starts_with("_pad") || members.iter().any(|(n, _)| n == field),
            "Rust field {field} is not in WGSL {wgsl}"
        );
    }
}

fn reflect(module: &'static str) -> Reflection {
    let spec = ShaderSpec::new(module);
    Reflection::new(&spec.source().unwrap(), module).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn host_structs_match_wgsl_layouts() {
    let scene = reflect("receiver");
    check(
        &scene,
        "Frame",
        rust_layout!(FrameUniform {
            view_proj,
            eye,
            light_count,
            size,
            reflector_count,
            output,
            reference_seed,
            reference_samples,
            shadow_bias,
            reflector_area,
            culling,
            cull_epsilon,
            tiles_across,
            tile_capacity,
            indirect_source,
            reference_approx,
            reference_mis,
            indirect_step,
            reference_visibility,
            chain_visibility
        }),
    );
    check(
        &scene,
        "Material",
        rust_layout!(GpuMaterial { albedo_roughness, f0, emission, base_metallic, maps, anisotropy }),
    );
    check(&scene, "Reflector", rust_layout!(GpuReflector { v0, v1, v2, normal_area }));
    let reference = reflect("reference_accumulate");
    check(&reference, "OccluderNode", rust_layout!(sgltc::render::occluders::GpuOccluderNode { lo, first, hi, count }));
    check(&reference, "Occluder", rust_layout!(sgltc::render::occluders::GpuOccluder { v0, v1, v2 }));
    check(&scene, "Light", rust_layout!(GpuLight { position, intensity, area }));
    check(&scene, "EmitterTriangle", rust_layout!(GpuEmitterTriangle { v0, v1, v2 }));
    check(&scene, "Lobe", rust_layout!(GpuLobe { axis_sharpness, amplitude, tangent_mu }));
    check(&scene, "ReflectorRadiance", rust_layout!(GpuRadiance { diffuse, lobes }));
    check(&scene, "IndexRange", rust_layout!(sgltc::render::passes::ranges::IndexRange { first, last }));
    check(&scene, "TileCut", rust_layout!(sgltc::render::TileCut { count, error_bound, bound_total, opened }));
    check(&scene, "Cluster", rust_layout!(sgltc::render::gpu_scene::GpuCluster { lo, hi, children, facing }));
    check(&scene, "ClusterShape", rust_layout!(sgltc::render::gpu_scene::GpuClusterShape { lo, hi, corners }));
    check(&scene, "Sym3", rust_layout!(sgltc::render::hierarchy::GpuSym3 { diagonal, off }));
    check(
        &scene,
        "ClusterMoments",
        rust_layout!(sgltc::render::gpu_scene::GpuClusterMoments { mean_weight, normal, normal_outer, covariance }),
    );
    let batch = reflect("batch");
    check(
        &batch,
        "BatchCase",
        rust_layout!(sgltc::gpu::batch::GpuCase { axis_lambda, tangent_mu, first_vertex, vertex_count, pad }),
    );
}

#[test]
fn packed_tables_fill_their_uniforms_exactly() {
    let tables = reflect("bindings/tables");
    let sg = sgltc::gpu::sg_table::pack(&sgltc::math::sg_table::SgTable::embedded().unwrap()).unwrap();
    let ggx = sgltc::gpu::ggx_table::pack(sgltc::math::ggx_table::embedded_table()).unwrap();
    let asg = sgltc::gpu::asg_table::pack(&sgltc::math::asg_table::AsgTable::embedded().unwrap()).unwrap();
    for (name, rows) in [("sg_table", sg.len()), ("ggx_table", ggx.len()), ("asg_table", asg.len())] {
        let b = tables.binding(name).unwrap();
        assert_eq!(b.size, Some(16 * rows as u64), "{name}: WGSL {:?} bytes, packed {} rows", b.size, rows);
    }
}
