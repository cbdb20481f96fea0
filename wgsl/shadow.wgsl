// #import bindings/scene
//
// Point-light shadows from cube maps stored as six layers per light of a depth array
// (rendered by shadow_depth.wgsl, src/render/passes/shadow.rs).

// Which cube face sees `d` (light to point): +x, -x, +y, -y, +z, -z.
fn shadow_face(d: vec3f) -> u32 {
    let a = abs(d);
    if (a.x >= a.y && a.x >= a.z) {
        return select(1u, 0u, d.x > 0.0);
    }
    if (a.y >= a.z) {
        return select(3u, 2u, d.y > 0.0);
    }
    return select(5u, 4u, d.z > 0.0);
}

// Fraction of light `light` (at `light_pos`) reaching `p` with normal `n`: 2×2 PCF.
fn shadow_visibility(light: u32, light_pos: vec3f, p: vec3f, n: vec3f, bias: f32) -> f32 {
    let to_light = light_pos - p;
    let lift = n * bias * (1.0 + 4.0 * (1.0 - abs(dot(n, normalize(to_light)))));
    let q = p + lift;
    let layer = light * 6u + shadow_face(q - light_pos);
    let clip = shadow_matrices[layer] * vec4f(q, 1.0);
    let ndc = clip.xyz / clip.w;
    let uv = vec2f(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
    return textureSampleCompareLevel(shadow_maps, shadow_sampler, uv, i32(layer), ndc.z);
}
