// #import scene_types
// #import brdf
// #import sg
// #import shadow
//
// Outgoing radiance of each reflector triangle (DESIGN.md §2): irradiance at its centroid
// from each point light (with its shadow), giving a diffuse part and, per light, the GGX lobe
// as an SG warped to outgoing directions, times F G / (4 cos) at the lobe's axis.

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<storage, read> lights: array<Light>;
@group(0) @binding(2) var<storage, read> materials: array<Material>;
@group(0) @binding(3) var<storage, read> reflectors: array<Reflector>;
@group(0) @binding(4) var<storage, read_write> radiance: array<ReflectorRadiance>;
@group(0) @binding(5) var shadow_maps: texture_depth_2d_array;
@group(0) @binding(6) var shadow_sampler: sampler_comparison;
@group(0) @binding(7) var<uniform> shadow_matrices: array<mat4x4f, 24>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let t = id.x;
    if (t >= frame.counts.y) {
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
    for (var i = 0u; i < frame.counts.x; i++) {
        let lp = lights[i].position.xyz;
        let d = lp - c;
        let dist2 = max(dot(d, d), 1e-8);
        let l = d * inverseSqrt(dist2);
        let n_l = dot(n, l);
        if (n_l <= 0.0) {
            continue;
        }
        let vis = shadow_visibility(i, lp, c, n, frame.params.y);
        let e = vis * lights[i].intensity.rgb / dist2; // irradiance / cos
        out.diffuse += vec4f(m.albedo_roughness.rgb / BRDF_PI * e * n_l, 0.0);
        // D F G / (4 n·l n·o) · E with E = I n·l / d², n·o = n·l at the mirror direction.
        let lobe = sg_warp_ndf(sg_ggx_ndf(n, alpha), l);
        let cos_l = max(n_l, 1e-3);
        let f = brdf_schlick(m.f0.rgb, cos_l);
        let g = brdf_smith_g2(cos_l, cos_l, alpha);
        out.lobes[i] = Lobe(vec4f(lobe.axis, lobe.sharpness), vec4f(lobe.amplitude * f * g / (4.0 * cos_l) * e, 0.0));
    }
    radiance[t] = out;
}
