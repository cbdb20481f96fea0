// #import polygon
// #import ggx_ltc
//
// Batch evaluation of ggx_ltc_integral, one invocation per case: what tests/ggx_ltc.rs
// compares with the f64 mirror (src/math/ggx_ltc.rs), with MAX_POLY_VERTS specialised to 8.

struct BatchParams {
    count: u32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

struct GgxCase {
    // view direction (receiver frame) and α
    o_alpha: vec4f,
    // F0 and 0
    f0: vec4f,
    first_vertex: u32,
    vertex_count: u32,
    pad0: u32,
    pad1: u32,
}

@group(3) @binding(0) var<uniform> params: BatchParams;
@group(3) @binding(1) var<storage, read> cases: array<GgxCase>;
@group(3) @binding(2) var<storage, read> vertices: array<vec4f>;
@group(3) @binding(3) var<storage, read_write> results: array<vec4f>;

@compute @workgroup_size(64)
fn ggx_ltc_batch(@builtin(global_invocation_id) id: vec3u) {
    if (id.x >= params.count) {
        return;
    }
    let c = cases[id.x];
    var p: Polygon;
    p.n = min(c.vertex_count, MAX_POLY_VERTS);
    for (var i = 0u; i < p.n; i++) {
        p.v[i] = vertices[c.first_vertex + i].xyz;
    }
    results[id.x] = vec4f(ggx_ltc_integral(&p, c.o_alpha.xyz, c.o_alpha.w, c.f0.xyz), 0.0);
}
