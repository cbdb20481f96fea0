//! Binding numbers and types are written once, in WGSL; Rust binds by name and checks each
//! resource against the WGSL type. These tests alter one binding of one shader (through
//! `shader::with_module_source`) and check that building the renderer fails with an error
//! naming that binding — or, for a renumbering inside an entry's own group, that nothing on
//! the Rust side needs to follow. On the adapter wgpu finds (lavapipe in CI).

mod common;
use sgltc::gpu::shader::{with_module_source, MODULES};
use sgltc::gpu::GpuError;
use sgltc::render::{RenderError, Renderer, RendererOptions};
use sgltc::scene::default_scene;

fn source(module: &str) -> String {
    MODULES.iter().find(|(n, _)| *n == module).map(|(_, s)| s.to_string()).unwrap()
}

/// Builds the renderer with `module`'s text edited by replacing `from` with `to`.
fn build_with(gpu: &sgltc::gpu::Gpu, module: &str, from: &str, to: &str) -> Result<Renderer, RenderError> {
    let text = source(module);
    assert!(text.contains(from), "{module} has no {from:?}");
    let edited = text.replace(from, to);
    with_module_source(module, &edited, || {
        Renderer::new(&gpu.device, &gpu.queue, RendererOptions::new(default_scene::load().unwrap(), 16, 12))
    })
    .unwrap()
}

fn binding_error(r: Result<Renderer, RenderError>) -> (String, String) {
    match r {
        Err(RenderError::Gpu(GpuError::Binding { name, problem, .. })) => (name, problem),
        Err(e) => panic!("expected a binding error, got: {e}"),
        Ok(_) => panic!("expected a binding error, but the renderer was built"),
    }
}

#[test]
fn a_binding_whose_type_differs_from_rust_is_an_error_naming_it() {
    let gpu = common::gpu();
    // The reference sums as a uniform in WGSL, while Rust binds a storage buffer.
    let (name, problem) = binding_error(build_with(
        &gpu,
        "compose",
        "@group(3) @binding(1) var<storage, read> reference_sum: array<vec4f>;",
        "@group(3) @binding(1) var<uniform> reference_sum: array<vec4f, 4>;",
    ));
    assert_eq!(name, "reference_sum");
    assert!(problem.contains("uniform") && problem.contains("STORAGE"), "{problem}");
    // A uniform struct that grew on the WGSL side only: Rust's buffer is too small.
    let (name, problem) = binding_error(build_with(
        &gpu,
        "scene_types",
        "    chain_visibility: u32,\n}",
        "    chain_visibility: u32,\n    extra: vec4f,\n}",
    ));
    assert_eq!(name, "frame");
    assert!(problem.contains("needs 176 bytes") && problem.contains("160"), "{problem}");
}

#[test]
fn a_binding_number_that_leaves_its_group_is_an_error_naming_it() {
    let gpu = common::gpu();
    // tile_cuts moved into group 1, which is the scene set's: no binding 12 there.
    let (name, problem) = binding_error(build_with(
        &gpu,
        "cull",
        "@group(3) @binding(0) var<storage, read_write> tile_cuts",
        "@group(1) @binding(12) var<storage, read_write> tile_cuts",
    ));
    assert_eq!(name, "tile_cuts");
    assert!(problem.contains("`scene` set"), "{problem}");
    // A binding renamed in WGSL (declaration and uses): Rust still supplies the old name.
    let (name, problem) = binding_error(build_with(&gpu, "cull", "tile_lists", "tile_list"));
    assert!(name == "tile_lists" || name == "tile_list", "{name}");
    assert!(problem.contains("not declared") || problem.contains("supplies nothing"), "{problem}");
}

#[test]
fn renumbering_within_an_entry_needs_no_rust_change() {
    let gpu = common::gpu();
    // Numbers live only in WGSL: swapping two of the receiver's own bindings still builds.
    let text = source("receiver")
        .replace(
            "@group(3) @binding(0) var<storage, read> tile_cuts",
            "@group(3) @binding(7) var<storage, read> tile_cuts",
        )
        .replace(
            "@group(3) @binding(2) var<storage, read_write> indirect_sum",
            "@group(3) @binding(0) var<storage, read_write> indirect_sum",
        );
    let r = with_module_source("receiver", &text, || {
        Renderer::new(&gpu.device, &gpu.queue, RendererOptions::new(default_scene::load().unwrap(), 16, 12))
    })
    .unwrap();
    assert!(r.is_ok(), "{:?}", r.err().map(|e| e.to_string()));
}
