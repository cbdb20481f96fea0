// #import frame
// #import polygon
// #import ltc
// #import ggx_ltc
//
// Batch evaluation of ggx_ltc_integral, one invocation per case: what tests/ggx_ltc.rs
// compares with the f64 mirror (src/math/ggx_ltc.rs).

const MAX_POLY_VERTS: u32 = 8u;
const GGX_TABLE_GROUP: u32 = 0u;
const GGX_TABLE_BINDING: u32 = 0u;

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

@group(0) @binding(1) var<uniform> ggx_params: vec4u;
@group(0) @binding(2) var<storage, read> ggx_cases: array<GgxCase>;
@group(0) @binding(3) var<storage, read> ggx_vertices: array<vec4f>;
@group(0) @binding(4) var<storage, read_write> ggx_results: array<vec4f>;

@compute @workgroup_size(64)
fn ggx_ltc_batch(@builtin(global_invocation_id) id: vec3u) {
    if (id.x >= ggx_params.x) {
        return;
    }
    let c = ggx_cases[id.x];
    var p: Polygon;
    p.n = min(c.vertex_count, MAX_POLY_VERTS);
    for (var i = 0u; i < p.n; i++) {
        p.v[i] = ggx_vertices[c.first_vertex + i].xyz;
    }
    ggx_results[id.x] = vec4f(ggx_ltc_integral(&p, c.o_alpha.xyz, c.o_alpha.w, c.f0.xyz), 0.0);
}
