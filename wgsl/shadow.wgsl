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

// Fraction of light `light` reaching triangle (a, b, c) of normal n: the mean of
// shadow_visibility at seven points spread over it (its centroid, and halfway from it to each
// corner and to each edge's midpoint), so that a triangle across a shadow's edge sends the part
// of its light its lit part does rather than all or none of it. Mirrored by
// `TRIANGLE_SHADOW_POINTS` in src/render/mirror/radiance.rs.
fn shadow_visibility_triangle(light: u32, light_pos: vec3f, a: vec3f, b: vec3f, c: vec3f, n: vec3f, bias: f32) -> f32 {
    let g = (a + b + c) / 3.0;
    var sum = shadow_visibility(light, light_pos, g, n, bias);
    let corners = array<vec3f, 3>(a, b, c);
    for (var k = 0u; k < 3u; k++) {
        let v = corners[k];
        let mid = 0.5 * (v + corners[(k + 1u) % 3u]);
        sum += shadow_visibility(light, light_pos, 0.5 * (g + v), n, bias);
        sum += shadow_visibility(light, light_pos, 0.5 * (g + mid), n, bias);
    }
    return sum / 7.0;
}
