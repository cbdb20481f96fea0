// #import polygon
// #import sg_integrals
// #import asg_integrals
//
// Batch evaluation of SG- and ASG-over-polygon integrals: one invocation per case, one entry
// point per lobe and method. Used by `sgltc integrate --backend gpu`, `bench-accuracy` and the
// tests (src/gpu/batch.rs). The same four bindings as ggx_batch.wgsl (src/gpu/dispatch.rs).

struct BatchCase {
    // The lobe's axis (unit) and λ; for an ASG, its tangent (unit, across the axis) and μ.
    axis_lambda: vec4f,
    tangent_mu: vec4f,
    first_vertex: u32,
    vertex_count: u32,
    pad0: u32,
    pad1: u32,
}

struct BatchParams {
    count: u32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

@group(3) @binding(0) var<uniform> params: BatchParams;
@group(3) @binding(1) var<storage, read> cases: array<BatchCase>;
@group(3) @binding(2) var<storage, read> vertices: array<vec4f>;
@group(3) @binding(3) var<storage, read_write> results: array<f32>;

fn batch_polygon(c: BatchCase) -> Polygon {
    var p: Polygon;
    p.n = min(c.vertex_count, MAX_POLY_VERTS);
    for (var i = 0u; i < p.n; i++) {
        p.v[i] = vertices[c.first_vertex + i].xyz;
    }
    return p;
}

@compute @workgroup_size(64)
fn integrate_ltc(@builtin(global_invocation_id) id: vec3u) {
    if (id.x >= params.count) {
        return;
    }
    let c = cases[id.x];
    var p = batch_polygon(c);
    results[id.x] = sg_integral_ltc(c.axis_lambda.w, c.axis_lambda.xyz, &p);
}

@compute @workgroup_size(64)
fn integrate_taylor(@builtin(global_invocation_id) id: vec3u) {
    if (id.x >= params.count) {
        return;
    }
    let c = cases[id.x];
    var p = batch_polygon(c);
    results[id.x] = sg_integral_taylor(c.axis_lambda.w, c.axis_lambda.xyz, &p);
}

@compute @workgroup_size(64)
fn integrate_exact(@builtin(global_invocation_id) id: vec3u) {
    if (id.x >= params.count) {
        return;
    }
    let c = cases[id.x];
    var p = batch_polygon(c);
    results[id.x] = sg_integral_exact(c.axis_lambda.w, c.axis_lambda.xyz, &p);
}

@compute @workgroup_size(64)
fn integrate_asg_ltc(@builtin(global_invocation_id) id: vec3u) {
    if (id.x >= params.count) {
        return;
    }
    let c = cases[id.x];
    var p = batch_polygon(c);
    results[id.x] = asg_integral_ltc(c.axis_lambda.w, c.tangent_mu.w, c.tangent_mu.xyz, c.axis_lambda.xyz, &p);
}

@compute @workgroup_size(64)
fn integrate_asg_taylor(@builtin(global_invocation_id) id: vec3u) {
    if (id.x >= params.count) {
        return;
    }
    let c = cases[id.x];
    var p = batch_polygon(c);
    results[id.x] = asg_integral_taylor(c.axis_lambda.w, c.tangent_mu.w, c.tangent_mu.xyz, c.axis_lambda.xyz, &p);
}
