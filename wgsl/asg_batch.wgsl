// #import polygon
// #import asg_integrals
//
// Batch evaluation of ASG-over-polygon integrals: one invocation per case, one entry point per
// method (src/gpu/batch.rs `BatchIntegrator::run_asg`). The same four bindings as batch.wgsl.

struct AsgBatchCase {
    // The lobe's frame (tangent x and axis z, orthonormal, computed in f64) and sharpnesses.
    x_lambda: vec4f,
    z_mu: vec4f,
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
@group(3) @binding(1) var<storage, read> cases: array<AsgBatchCase>;
@group(3) @binding(2) var<storage, read> vertices: array<vec4f>;
@group(3) @binding(3) var<storage, read_write> results: array<f32>;

fn asg_batch_polygon(c: AsgBatchCase) -> Polygon {
    var p: Polygon;
    p.n = min(c.vertex_count, MAX_POLY_VERTS);
    for (var i = 0u; i < p.n; i++) {
        p.v[i] = vertices[c.first_vertex + i].xyz;
    }
    return p;
}

@compute @workgroup_size(64)
fn integrate_asg_ltc(@builtin(global_invocation_id) id: vec3u) {
    if (id.x >= params.count) {
        return;
    }
    let c = cases[id.x];
    var p = asg_batch_polygon(c);
    results[id.x] = asg_integral_ltc(c.x_lambda.w, c.z_mu.w, c.x_lambda.xyz, c.z_mu.xyz, &p);
}

@compute @workgroup_size(64)
fn integrate_asg_taylor(@builtin(global_invocation_id) id: vec3u) {
    if (id.x >= params.count) {
        return;
    }
    let c = cases[id.x];
    var p = asg_batch_polygon(c);
    results[id.x] = asg_integral_taylor(c.x_lambda.w, c.z_mu.w, c.x_lambda.xyz, c.z_mu.xyz, &p);
}
