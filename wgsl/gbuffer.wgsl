// #import bindings/scene
// #import frame
//
// Rasterises every mesh (every mesh is a receiver) into the G-buffer: world position and
// material index, and the shading normal with, in w, the anisotropy tangent's angle in the
// normal's frame (frame_basis; 0 where there is none). gbuffer_material.wgsl then adds the
// material parameters over the same depth.

struct VertexIn {
    @location(0) position: vec3f,
    @location(1) normal: vec3f,
    @location(2) material: u32,
    @location(4) tangent: vec3f,
}

struct VertexOut {
    @invariant @builtin(position) clip: vec4f,
    @location(0) world: vec3f,
    @location(1) normal: vec3f,
    @location(2) @interpolate(flat) material: u32,
    @location(3) tangent: vec3f,
}

@vertex
fn vs(v: VertexIn) -> VertexOut {
    var out: VertexOut;
    out.clip = frame.view_proj * vec4f(v.position, 1.0);
    out.world = v.position;
    out.normal = v.normal;
    out.material = v.material;
    out.tangent = v.tangent;
    return out;
}

struct GBuffer {
    @location(0) position_material: vec4f,
    @location(1) normal: vec4f,
}

@fragment
fn fs(v: VertexOut, @builtin(front_facing) front: bool) -> GBuffer {
    var n = normalize(v.normal);
    // Seen from behind, a surface shades as its other side.
    if (!front) {
        n = -n;
    }
    let b = frame_basis(n);
    let t = vec2f(dot(v.tangent, b[0]), dot(v.tangent, b[1]));
    let angle = select(0.0, atan2(t.y, t.x), dot(t, t) > 1e-12);
    return GBuffer(vec4f(v.world, f32(v.material)), vec4f(n, angle));
}
