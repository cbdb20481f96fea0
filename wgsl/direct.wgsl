// #import bindings/scene
// #import brdf
// #import shadow
//
// Direct lighting of a surface point by the point lights, with shadows.

fn direct_light(x: vec3f, n: vec3f, v: vec3f, albedo: vec3f, f0: vec3f, alpha: f32) -> vec3f {
    var sum = vec3f(0.0);
    for (var i = 0u; i < frame.light_count; i++) {
        let lp = lights[i].position.xyz;
        let d = lp - x;
        let dist2 = max(dot(d, d), 1e-8);
        let l = d * inverseSqrt(dist2);
        if (dot(n, l) <= 0.0) {
            continue;
        }
        let vis = shadow_visibility(i, lp, x, n, frame.shadow_bias);
        sum += vis * lights[i].intensity.rgb / dist2 * brdf_eval_cos(n, l, v, albedo, f0, alpha);
    }
    return sum;
}
