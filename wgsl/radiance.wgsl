// #import bindings/scene
// #import brdf
// #import sg
// #import shadow
//
// Outgoing radiance of each reflector triangle (docs/method.md §2): irradiance at its
// centroid from each point light (with its shadow), giving a diffuse part and, per light, the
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
