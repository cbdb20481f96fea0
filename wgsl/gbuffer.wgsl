// #import bindings/scene
//
// Rasterises every mesh (every mesh is a receiver) into the G-buffer: world position and
// material index, and the shading normal. gbuffer_material.wgsl then adds the material
// parameters over the same depth.

struct VertexIn {
    @location(0) position: vec3f,
    @location(1) normal: vec3f,
    @location(2) material: u32,
}

struct VertexOut {
    @invariant @builtin(position) clip: vec4f,
    @location(0) world: vec3f,
    @location(1) normal: vec3f,
    @location(2) @interpolate(flat) material: u32,
}

@vertex
fn vs(v: VertexIn) -> VertexOut {
    var out: VertexOut;
    out.clip = frame.view_proj * vec4f(v.position, 1.0);
    out.world = v.position;
    out.normal = v.normal;
    out.material = v.material;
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
    return GBuffer(vec4f(v.world, f32(v.material)), vec4f(n, 0.0));
}
