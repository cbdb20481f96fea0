// #import bindings/scene
// #import brdf_coupled
// #import shadow
// #import frame
// #import polygon_light
//
// Direct lighting of a surface point by the lights, with shadows: point lights through the
// true BRDF; area lights (emitting meshes) as uniform polygonal lights, exactly (the form
// factor, the GGX LTC; the coupled diffuse term's factor for light arriving at each
// triangle's mean direction), shadowed by the cube map drawn from their centroid. An anisotropic
// surface (roughness alpha_t along the unit tangent t, alpha across) takes point lights
// through its true BRDF and area lights through the isotropic LTC of roughness √(α_t α),
// the one approximation of direct light (docs/method.md §5.7).

fn direct_light(x: vec3f, n: vec3f, v: vec3f, albedo: vec3f, f0: vec3f, alpha: f32, alpha_t: f32, t: vec3f) -> vec3f {
    var sum = vec3f(0.0);
    let tf = brdf_tangent_frame(n, t);
    for (var i = 0u; i < frame.light_count; i++) {
        let lp = lights[i].position.xyz;
        if (lights[i].area.x != 0u) {
            sum += area_light(i, x, n, v, albedo, f0, sqrt(alpha * alpha_t));
            continue;
        }
        let d = lp - x;
        let dist2 = max(dot(d, d), 1e-8);
        let l = d * inverseSqrt(dist2);
        if (dot(n, l) <= 0.0) {
            continue;
        }
        let vis = shadow_visibility(i, lp, x, n, frame.shadow_bias);
        sum += vis * lights[i].intensity.rgb / dist2 * brdf_eval_cos_aniso(tf, l, v, albedo, f0, alpha_t, alpha);
    }
    return sum;
}

// Area light i: Σ over its triangles of the uniform polygonal light they are.
fn area_light(i: u32, x: vec3f, n: vec3f, v: vec3f, albedo: vec3f, f0: vec3f, alpha: f32) -> vec3f {
    let light = lights[i];
    let vis = shadow_visibility(i, light.position.xyz, x, n, frame.shadow_bias);
    if (vis <= 0.0) {
        return vec3f(0.0);
    }
    let o_local = frame_to_local(v, n);
    let glossy = max(f0.r, max(f0.g, f0.b)) > 0.0;
    let albedo_out = albedo * brdf_diffuse_exitance(f0, alpha, o_local.z);
    var sum = vec3f(0.0);
    for (var t = light.area.y; t < light.area.y + light.area.z; t++) {
        var q = emitter_polygon(t, x, n);
        if (q.n >= 3u) {
            let kd = brdf_coupled_albedo(albedo_out, f0, alpha, polygon_mean_direction(&q).z);
            sum += polygon_light(light.intensity.rgb, &q, ltc_integral(&q, 1.0), o_local, kd, f0, alpha, glossy);
        }
    }
    return vis * sum;
}
