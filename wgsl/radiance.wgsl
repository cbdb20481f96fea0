// #import bindings/scene
// #import brdf
// #import sg
// #import shadow
// #import polygon_light
//
// Outgoing radiance of each reflector triangle (docs/method.md §2): irradiance at its
// centroid from each light (with its shadow), giving a diffuse part and, per light, the
// GGX lobe as an SG warped to outgoing directions, times F G / (4 cos) at the lobe's axis.
// Mirrored in f64 by src/render/mirror/radiance.rs.

// One record per reflector triangle; read by later passes through bindings/derived.wgsl.
@group(3) @binding(0) var<storage, read_write> radiance: array<ReflectorRadiance>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let t = id.x;
    if (t >= frame.reflector_count) {
        return;
    }
    let tri = reflectors[t];
    let m = materials[u32(tri.v0.w)];
    let n = tri.normal_area.xyz;
    let c = (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0;
    let alpha = m.albedo_roughness.w;
    var out: ReflectorRadiance;
    out.diffuse = vec4f(0.0);
    for (var i = 0u; i < MAX_LIGHTS; i++) {
        out.lobes[i] = Lobe(vec4f(n, 1.0), vec4f(0.0));
    }
    for (var i = 0u; i < frame.light_count; i++) {
        let lp = lights[i].position.xyz;
        let d = lp - c;
        let dist2 = max(dot(d, d), 1e-8);
        let l = d * inverseSqrt(dist2);
        let n_l = dot(n, l);
        if (lights[i].area.x != 0u) {
            out = area_light_radiance(out, i, m, n, c, l, n_l);
            continue;
        }
        if (n_l <= 0.0) {
            continue;
        }
        let vis = shadow_visibility(i, lp, c, n, frame.shadow_bias);
        let e = vis * lights[i].intensity.rgb / dist2; // irradiance / cos
        out.diffuse += vec4f(m.albedo_roughness.rgb / PI * e * n_l, 0.0);
        // D F G / (4 n·l n·o) · E with E = I n·l / d², n·o = n·l at the mirror direction.
        let lobe = sg_warp_ndf(sg_ggx_ndf(n, alpha), l);
        let cos_l = max(n_l, 1e-3);
        let f = brdf_schlick(m.f0.rgb, cos_l);
        let g = brdf_smith_g2(cos_l, cos_l, alpha);
        out.lobes[i] = Lobe(vec4f(lobe.axis, lobe.sharpness), vec4f(lobe.amplitude * f * g / (4.0 * cos_l) * e, 0.0));
    }
    radiance[t] = out;
}

// The radiance that area light i (seen along l from the centroid c) adds to `out`: the
// diffuse part from its exact irradiance, and its glossy lobe as for a point light along l,
// widened by the light's own extent: its radiance arrives over a solid angle Ω, taken as an
// SG of sharpness 2π/Ω (the SG of that effective solid angle) convolved with the lobe, whose
// sharpness then becomes λλ'/(λ + λ'), its integral kept (docs/method.md §2.1).
fn area_light_radiance(acc: ReflectorRadiance, i: u32, m: Material, n: vec3f, c: vec3f, l: vec3f, n_l: f32) -> ReflectorRadiance {
    var out = acc;
    let vis = shadow_visibility(i, lights[i].position.xyz, c, n, frame.shadow_bias);
    let a = emitter_irradiance(i, c, n);
    let irradiance = vis * a.rgb;
    out.diffuse += vec4f(m.albedo_roughness.rgb / PI * irradiance, 0.0);
    if (n_l <= 0.0 || max(irradiance.r, max(irradiance.g, irradiance.b)) <= 0.0) {
        return out;
    }
    let alpha = m.albedo_roughness.w;
    let cos_l = max(n_l, 1e-3);
    var lobe = sg_warp_ndf(sg_ggx_ndf(n, alpha), l);
    let lambda_e = 2.0 * PI / max(a.w, 1e-6);
    let sharpness = lobe.sharpness * lambda_e / (lobe.sharpness + lambda_e);
    lobe.amplitude *= sharpness / lobe.sharpness;
    lobe.sharpness = sharpness;
    let f = brdf_schlick(m.f0.rgb, cos_l);
    let g = brdf_smith_g2(cos_l, cos_l, alpha);
    out.lobes[i] = Lobe(vec4f(lobe.axis, lobe.sharpness), vec4f(lobe.amplitude * f * g / (4.0 * cos_l) * irradiance / cos_l, 0.0));
    return out;
}
