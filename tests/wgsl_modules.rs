//! The WGSL tree: every shader the code builds validates for WebGPU and compiles to SPIR-V,
//! every module says what it needs, and constants that Rust also knows agree on both sides.

use naga::valid::{Capabilities, ValidationFlags, Validator};
use sgltc::gpu::reflect::Reflection;
use sgltc::gpu::shader::{self, ShaderSpec, MODULES};

/// What wgpu grants a device with no optional features on an adapter that meets WebGPU's
/// baseline (`wgpu-naga-bridge`'s mapping of `Features::empty()` and compliant downlevel flags).
fn webgpu() -> Capabilities {
    Capabilities::MULTISAMPLED_SHADING | Capabilities::CUBE_ARRAY_TEXTURES
}

fn validate(label: &str, code: &str) {
    let module = naga::front::wgsl::parse_str(code)
        .unwrap_or_else(|e| panic!("{label} does not parse:\n{}", e.emit_to_string(code)));
    let info = Validator::new(ValidationFlags::all(), webgpu())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{label} does not validate for WebGPU:\n{}", e.emit_to_string(code)));
    // Vulkan (lavapipe, and most native GPUs) takes it as SPIR-V, whose writer has failed on
    // WGSL that validates ("Expression [n] is not cached": comments in the WGSL): it panics
    // here as it would at pipeline creation.
    let spirv = std::panic::catch_unwind(|| {
        naga::back::spv::write_vec(&module, &info, &naga::back::spv::Options::default(), None)
    });
    match spirv {
        Ok(Ok(_)) => {}
        Ok(Err(e)) => panic!("{label} does not compile to SPIR-V: {e}"),
        Err(_) => panic!("naga's SPIR-V writer panicked on {label} (its message is above)"),
    }
}

/// Every specialisation the code builds: the renderer's passes, the batch kernels, the
/// viewer's error view.
fn every_spec() -> Vec<ShaderSpec> {
    let mut all = sgltc::render::passes::shaders();
    all.extend(sgltc::gpu::batch::SHADERS);
    all.extend(sgltc::gpu::batch::GGX_SHADERS);
    all.push(sgltc::app::error_view::SHADER);
    all
}

#[test]
fn every_specialisation_validates_for_webgpu() {
    let specs = every_spec();
    assert!(specs.len() >= 14, "{} specs", specs.len());
    for spec in &specs {
        validate(&spec.label(), &spec.source().unwrap_or_else(|e| panic!("{e}")));
    }
    // Each method's receiver and the triangle batch are specialised as the code claims.
    let receiver = sgltc::render::passes::receiver::SHADERS.iter().map(|s| (s, false));
    let anisotropic = sgltc::render::passes::receiver::ANISOTROPIC_SHADERS.iter().map(|s| (s, true));
    for (m, (spec, aniso)) in receiver.chain(anisotropic).enumerate() {
        let source = spec.source().unwrap();
        let r = Reflection::new(&source, &spec.label()).unwrap();
        assert_eq!(r.constant("SG_METHOD"), Some((m % 3) as f64));
        assert_eq!(r.constant("MAX_POLY_VERTS"), Some(3.0));
        assert!(source.contains(&format!("const ANISOTROPIC: bool = {aniso};")), "{}", spec.label());
    }
    let tri = &sgltc::gpu::batch::SHADERS[0];
    assert_eq!(Reflection::new(&tri.source().unwrap(), "tri").unwrap().constant("MAX_POLY_VERTS"), Some(3.0));
}

#[test]
fn every_module_says_what_it_needs() {
    // Composed on its own (its imports and theirs, nothing else), every module is complete
    // WGSL: a module that used something it does not import would fail here.
    for (name, _) in MODULES {
        validate(name, &shader::compose(name).unwrap_or_else(|e| panic!("{e}")));
    }
}

#[test]
fn every_module_is_used_by_some_shader() {
    let composed: Vec<String> = every_spec().iter().map(|s| s.source().unwrap()).collect();
    for (name, _) in MODULES {
        let marker = format!("// ---- module {name} ----\n");
        assert!(
            composed.iter().any(|c| c.contains(&marker)),
            "module {name} is not part of any shader the code builds"
        );
    }
}

#[test]
fn constants_agree_with_rust() {
    use sgltc::render::{passes, Mode, Output};
    let receiver = Reflection::new(&passes::receiver::SHADERS[1].source().unwrap(), "receiver").unwrap();
    let compose = Reflection::new(&passes::compose::SHADER.source().unwrap(), "compose").unwrap();
    let batch = Reflection::new(&ShaderSpec::new("batch").source().unwrap(), "batch").unwrap();
    let mut checked = 0;
    let mut check = |r: &Reflection, name: &str, rust: f64| {
        assert_eq!(r.constant(name), Some(rust), "WGSL `{name}` differs from Rust");
        checked += 1;
    };
    check(&receiver, "MAX_LIGHTS", sgltc::render::gpu_scene::MAX_LIGHTS as f64);
    check(&receiver, "SHADOW_LAYERS", passes::shadow::SHADOW_LAYERS as f64);
    check(&receiver, "MAX_EMITTER_TRIANGLES", sgltc::scene::MAX_EMITTER_TRIANGLES as f64);
    check(&receiver, "CULL_TILE", sgltc::render::CULL_TILE as f64);
    let cull = Reflection::new(&passes::cull::SHADER.source().unwrap(), "cull").unwrap();
    check(&cull, "CUT_HEAP", sgltc::render::CULL_CAPACITY as f64);
    check(&receiver, "SG_TABLE_MAX_ENTRIES", sgltc::gpu::sg_table::MAX_ENTRIES as f64);
    check(&receiver, "GGX_TABLE_MAX_CELLS", sgltc::gpu::ggx_table::MAX_CELLS as f64);
    check(&receiver, "BRDF_F90_PER_F0", sgltc::math::brdf::F90_PER_F0);
    check(&receiver, "PI", std::f32::consts::PI as f64);
    check(&receiver, "SPLIT_DEPTH", sgltc::render::mirror::chain::SPLIT_DEPTH as f64);
    check(&receiver, "SPLIT_BUDGET", sgltc::render::mirror::chain::SPLIT_BUDGET as f64);
    check(&receiver, "SG_NEGLIGIBLE", sgltc::math::sg::NEGLIGIBLE_EXPONENT);
    for (name, mode) in
        [("SG_METHOD_LTC", Mode::Ltc), ("SG_METHOD_TAYLOR", Mode::Taylor), ("SG_METHOD_EXACT", Mode::Exact)]
    {
        check(&receiver, name, mode.sg_method().unwrap() as f64);
    }
    for (name, output) in
        [("OUTPUT_FULL", Output::Full), ("OUTPUT_DIRECT", Output::Direct), ("OUTPUT_INDIRECT", Output::Indirect)]
    {
        check(&compose, name, output.index() as f64);
    }
    check(&compose, "INDIRECT_REFERENCE", 1.0);
    check(&batch, "MAX_POLY_VERTS", sgltc::gpu::batch::MAX_POLY_VERTS as f64);
    // The reference's approximation bits: each WGSL bit is the Rust set's own bit.
    use sgltc::render::Approximations as A;
    let reference = Reflection::new(&passes::reference::SHADER.source().unwrap(), "reference").unwrap();
    for (name, set) in [
        ("REF_APPROX_CONSTANT", A::CONSTANT_PER_TRIANGLE),
        ("REF_APPROX_REFLECTOR_SG", A::REFLECTOR_SG),
        ("REF_APPROX_REFLECTOR_AXIS", A::EACH[2].0),
        ("REF_APPROX_RECEIVER_SG", A::RECEIVER_SG),
        ("REF_APPROX_RECEIVER_AXIS", A::EACH[4].0),
        ("REF_APPROX_RECEIVER_LTC", A::RECEIVER_LTC),
    ] {
        check(&reference, name, set.bits() as f64);
    }
    assert_eq!(A::EACH.iter().fold(A::NONE, |s, e| s.union(e.0)), A::ALL);
    assert_eq!(checked, 26);
}

#[test]
fn one_pi_and_one_f90_rule() {
    // Literal π and the F90 factor appear in exactly one module each.
    for (needle, home) in [("3.14159", "consts"), ("50.0", "brdf")] {
        let homes: Vec<&str> = MODULES.iter().filter(|(_, src)| src.contains(needle)).map(|(n, _)| *n).collect();
        assert_eq!(homes, vec![home], "{needle} is written in {homes:?}");
    }
}

#[test]
fn the_receiver_calls_each_large_function_once() {
    // lavapipe's compiler inlines every call, and each inlined copy of the chain costs time
    // whether it runs or not: a receiver pass with two call sites of ir_piece and two loops
    // over the triangles took 11.3 s a frame where the one-call form takes 5.4 s (the orbit
    // command of the README on the default scene). So each of these has one call site.
    let receivers = sgltc::render::passes::receiver::SHADERS.iter();
    for spec in receivers.chain(&sgltc::render::passes::receiver::ANISOTROPIC_SHADERS) {
        let r = Reflection::new(&spec.source().unwrap(), &spec.label()).unwrap();
        for name in ["ir_receiver", "ir_triangle", "ir_piece", "ir_term_integral", "lobe_shadow", "polygon_light"] {
            assert_eq!(r.call_sites(name), 1, "{}: call sites of {name}", spec.label());
        }
    }
}
