// #import scene_types
// #import sg
//
// What a cluster of the reflector hierarchy sends (src/render/hierarchy.rs): the mean radiance
// of its triangles, by area, given to its representative triangle. cluster_radiance.wgsl
// merges two children into their parent; cull.wgsl bounds what an entry can send.

// Largest radiance an entry can send in any direction, in any channel: its diffuse part
// plus every lobe at its axis (unused lobes are zero, so all MAX_LIGHTS are summed).
fn radiance_peak(rad: ReflectorRadiance) -> f32 {
    let p = rad.diffuse.rgb + rad.lobes[0].amplitude.rgb + rad.lobes[1].amplitude.rgb + rad.lobes[2].amplitude.rgb
        + rad.lobes[3].amplitude.rgb;
    return max(p.r, max(p.g, p.b));
}

// The power bound of an entry of `area`: Σ area × peak over its triangles. A triangle's is
// computed; a cluster's record keeps it in diffuse.w (a triangle's diffuse.w is 0).
fn radiance_power_bound(rad: ReflectorRadiance, area: f32, is_cluster: bool) -> f32 {
    return select(area * radiance_peak(rad), rad.diffuse.w, is_cluster);
}

// Two lobes of one light, from children of areas wa and wb, as one lobe of the mean radiance
// over wa + wb: its integral the sum of theirs (by area), its axis and sharpness from the
// sum of their mean directions weighted by those integrals (the lobes read as von
// Mises-Fisher distributions, whose mixture this matches in its first moment).
fn lobe_merge(a: Lobe, wa: f32, b: Lobe, wb: f32) -> Lobe {
    let ea = a.amplitude.rgb * (wa * sg_total(a.axis_sharpness.w));
    let eb = b.amplitude.rgb * (wb * sg_total(b.axis_sharpness.w));
    let sa = ea.r + ea.g + ea.b;
    let sb = eb.r + eb.g + eb.b;
    if (sa + sb <= 0.0) {
        return Lobe(a.axis_sharpness, vec4f(0.0));
    }
    let m = (sa * sg_mean_length(a.axis_sharpness.w) * a.axis_sharpness.xyz
        + sb * sg_mean_length(b.axis_sharpness.w) * b.axis_sharpness.xyz) / (sa + sb);
    let r = length(m);
    let axis = select(select(b.axis_sharpness.xyz, a.axis_sharpness.xyz, sa >= sb), m / r, r > 1e-6);
    let lambda = sg_sharpness_for_mean_length(r);
    return Lobe(vec4f(axis, lambda), vec4f((ea + eb) / ((wa + wb) * sg_total(lambda)), 0.0));
}

// The record of a cluster from its children's (a of area wa, b of area wb; power bounds pa,
// pb). Its lobes are scaled down where needed so that area × peak stays within the power
// bound, which the cut's error bound takes for what the representative can send.
fn cluster_merge(a: ReflectorRadiance, wa: f32, pa: f32, b: ReflectorRadiance, wb: f32, pb: f32) -> ReflectorRadiance {
    var out: ReflectorRadiance;
    let w = max(wa + wb, 1e-30);
    let power = pa + pb;
    out.diffuse = vec4f((wa * a.diffuse.rgb + wb * b.diffuse.rgb) / w, 0.0);
    for (var l = 0u; l < MAX_LIGHTS; l++) {
        out.lobes[l] = lobe_merge(a.lobes[l], wa, b.lobes[l], wb);
    }
    let d = out.diffuse.rgb;
    let lobes = radiance_peak(out) - max(d.r, max(d.g, d.b));
    let room = power / w - max(d.r, max(d.g, d.b));
    if (lobes > 0.0 && lobes > room) {
        let k = max(room, 0.0) / lobes;
        for (var l = 0u; l < MAX_LIGHTS; l++) {
            out.lobes[l].amplitude *= k;
        }
    }
    out.diffuse.w = power;
    return out;
}
