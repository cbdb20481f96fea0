// #import bindings/scene
// #import bindings/derived
// #import frame
//
// The G-buffer's surface at a pixel, as the receiver, compose and reference passes see it.

struct Surface {
    x: vec3f,
    n: vec3f,
    o: vec3f,
    albedo: vec3f,
    f0: vec3f,
    alpha: f32,
    // GGX roughness along `tangent` (unit, across n); `alpha` is across it. Equal: isotropic.
    alpha_t: f32,
    tangent: vec3f,
    // Emitted radiance (an area light's own surface).
    emission: vec3f,
    // Row-major pixel index into the per-pixel buffers.
    index: u32,
    background: bool,
}

fn surface_at(px: vec2i) -> Surface {
    let g = textureLoad(gbuffer_position, px, 0);
    let index = u32(px.y) * u32(frame.size.x) + u32(px.x);
    if (g.w < 0.0) {
        return Surface(vec3f(0.0), vec3f(0.0, 0.0, 1.0), vec3f(0.0, 0.0, 1.0), vec3f(0.0), vec3f(0.0), 1.0, 1.0, vec3f(1.0, 0.0, 0.0), vec3f(0.0), index, true);
    }
    let m = materials[u32(g.w)];
    let nw = textureLoad(gbuffer_normal, px, 0);
    let n = normalize(nw.xyz);
    let a = textureLoad(gbuffer_albedo, px, 0);
    let f0 = textureLoad(gbuffer_f0, px, 0);
    let tangent = frame_to_world(vec3f(cos(nw.w), sin(nw.w), 0.0), n);
    return Surface(g.xyz, n, normalize(frame.eye - g.xyz), a.rgb, f0.rgb, a.w, f0.w, tangent, m.emission.rgb, index, false);
}
