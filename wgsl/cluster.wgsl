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

// The sharpness of the SG a lobe is merged as: its own, or for an anisotropic reflector's ASG
// the SG of the same solid angle, 2√(λμ) (π/√(λμ) against 2π/λ). Clusters are isotropic.
fn lobe_sg_sharpness(l: Lobe) -> f32 {
    return select(l.axis_sharpness.w, 2.0 * sqrt(l.axis_sharpness.w * l.tangent_mu.w), l.tangent_mu.w > 0.0);
}

// The mean sharpness of the lobes a lobe stands for, by their integrals: a triangle's own
// (its amplitude.w is 0), a merged lobe's amplitude.w.
fn lobe_mean_sharpness(l: Lobe) -> f32 {
    return select(lobe_sg_sharpness(l), l.amplitude.w, l.amplitude.w > 0.0);
}

// How well one lobe stands for the lobes it merged, in (0, 1]: its sharpness over their mean
// sharpness (1 when they all point one way; near 0 when they spread far wider than each is).
fn lobe_coherence(l: Lobe) -> f32 {
    return clamp(l.axis_sharpness.w / max(lobe_mean_sharpness(l), 1e-30), 0.0, 1.0);
}

// Two lobes of one light, from children of areas wa and wb, as one lobe of the mean radiance
// over wa + wb: its integral the sum of theirs (by area), its axis and sharpness from the
// sum of their mean directions weighted by those integrals (the lobes read as von
// Mises-Fisher distributions, whose mixture this matches in its first moment). Its
// amplitude.w keeps the merged lobes' mean sharpness, for `lobe_coherence`.
fn lobe_merge(a: Lobe, wa: f32, b: Lobe, wb: f32) -> Lobe {
    let la = lobe_sg_sharpness(a);
    let lb = lobe_sg_sharpness(b);
    let ea = a.amplitude.rgb * (wa * sg_total(la));
    let eb = b.amplitude.rgb * (wb * sg_total(lb));
    let sa = ea.r + ea.g + ea.b;
    let sb = eb.r + eb.g + eb.b;
    if (sa + sb <= 0.0) {
        return Lobe(vec4f(a.axis_sharpness.xyz, la), vec4f(0.0), vec4f(0.0));
    }
    let m = (sa * sg_mean_length(la) * a.axis_sharpness.xyz + sb * sg_mean_length(lb) * b.axis_sharpness.xyz) / (sa + sb);
    let r = length(m);
    let axis = select(select(b.axis_sharpness.xyz, a.axis_sharpness.xyz, sa >= sb), m / r, r > 1e-6);
    let lambda = sg_sharpness_for_mean_length(r);
    let mean = (sa * lobe_mean_sharpness(a) + sb * lobe_mean_sharpness(b)) / (sa + sb);
    return Lobe(vec4f(axis, lambda), vec4f((ea + eb) / ((wa + wb) * sg_total(lambda)), mean), vec4f(0.0));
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
            out.lobes[l].amplitude = vec4f(out.lobes[l].amplitude.rgb * k, out.lobes[l].amplitude.w);
        }
    }
    out.diffuse.w = power;
    return out;
}

// How far a cluster's merged lobes may be from the lobes they stand for, as a share of its
// peak radiance: each lobe's share of the peak times its incoherence (1 - lobe_coherence).
fn cluster_lobe_divergence(rad: ReflectorRadiance) -> f32 {
    let peak = max(radiance_peak(rad), 1e-30);
    var d = 0.0;
    for (var l = 0u; l < MAX_LIGHTS; l++) {
        let a = rad.lobes[l].amplitude.rgb;
        d += max(a.r, max(a.g, a.b)) / peak * (1.0 - lobe_coherence(rad.lobes[l]));
    }
    return min(d, 1.0);
}

// What an entry's moments are weighted by, per unit area: its light, the sum over channels
// of its diffuse radiance and of each lobe's integral over π (a diffuse surface's cosine
// integral is π), so that a lobe weighs what it sends, not its peak.
fn radiance_weight(rad: ReflectorRadiance) -> f32 {
    var e = rad.diffuse.rgb;
    for (var l = 0u; l < MAX_LIGHTS; l++) {
        let a = rad.lobes[l].amplitude.rgb;
        if (max(a.r, max(a.g, a.b)) > 0.0) {
            e += a * (sg_total(lobe_sg_sharpness(rad.lobes[l])) / PI);
        }
    }
    return max(e.r + e.g + e.b, 0.0);
}

fn sym3_outer(a: vec3f, b: vec3f) -> Sym3 {
    return Sym3(vec4f(a * b, 0.0), vec4f(a.x * b.y, a.x * b.z, a.y * b.z, 0.0));
}

fn sym3_add(a: Sym3, b: Sym3) -> Sym3 {
    return Sym3(a.diagonal + b.diagonal, a.off + b.off);
}

fn sym3_scale(a: Sym3, k: f32) -> Sym3 {
    return Sym3(a.diagonal * k, a.off * k);
}

// vᵀ A v.
fn sym3_quadratic(a: Sym3, v: vec3f) -> f32 {
    let d = a.diagonal.xyz;
    let o = a.off.xyz;
    return dot(d, v * v) + 2.0 * (o.x * v.x * v.y + o.y * v.x * v.z + o.z * v.y * v.z);
}

// A triangle's moments (corners v0, v1, v2, unit normal n) with weight w: its centroid, its
// normal, and the covariance of a uniform point on it, Σ (v_i − g)(v_i − g)ᵀ / 12.
fn triangle_moments(v0: vec3f, v1: vec3f, v2: vec3f, n: vec3f, w: f32) -> ClusterMoments {
    let g = (v0 + v1 + v2) / 3.0;
    let c = sym3_scale(sym3_add(sym3_add(sym3_outer(v0 - g, v0 - g), sym3_outer(v1 - g, v1 - g)), sym3_outer(v2 - g, v2 - g)), 1.0 / 12.0);
    return ClusterMoments(vec4f(g, w), vec4f(n, 0.0), sym3_outer(n, n), c);
}

// The moments of two entries together, weighted by their weights; by ua and ub (their areas)
// where both weigh nothing, so that an unlit cluster still has a centre and a spread.
fn moments_merge(a: ClusterMoments, ua: f32, b: ClusterMoments, ub: f32) -> ClusterMoments {
    let lit = a.mean_weight.w + b.mean_weight.w > 0.0;
    let wa = select(ua, a.mean_weight.w, lit);
    let wb = select(ub, b.mean_weight.w, lit);
    let k = 1.0 / max(wa + wb, 1e-30);
    let fa = wa * k;
    let fb = wb * k;
    let m = fa * a.mean_weight.xyz + fb * b.mean_weight.xyz;
    let da = a.mean_weight.xyz - m;
    let db = b.mean_weight.xyz - m;
    let cov = sym3_add(sym3_scale(sym3_add(a.covariance, sym3_outer(da, da)), fa), sym3_scale(sym3_add(b.covariance, sym3_outer(db, db)), fb));
    return ClusterMoments(
        vec4f(m, a.mean_weight.w + b.mean_weight.w),
        fa * a.normal + fb * b.normal,
        sym3_add(sym3_scale(a.normal_outer, fa), sym3_scale(b.normal_outer, fb)),
        cov,
    );
}

// A cluster's representative placed by its moments `m` (area `area`, host shape `shape`): the
// shape's corners about the weighted centre, facing the shape's normal n̄, with the `w`s that
// interreflection.wgsl's ir_cluster_weight reads — the total area; the share of the weighted
// normals along n̄, n̄ᵀ⟨n nᵀ⟩n̄; the weighted vector area along n̄, area · ⟨n⟩·n̄; and the
// weighted spread in depth, n̄ᵀ C n̄.
fn representative_from_moments(shape: ClusterShape, m: ClusterMoments, area: f32) -> Reflector {
    let c = m.mean_weight.xyz;
    let e1 = shape.corners[1].xyz - shape.corners[0].xyz;
    let e2 = shape.corners[2].xyz - shape.corners[0].xyz;
    let n = normalize(cross(e1, e2));
    return Reflector(
        vec4f(c + shape.corners[0].xyz, area),
        vec4f(c + shape.corners[1].xyz, clamp(sym3_quadratic(m.normal_outer, n), 0.0, 1.0)),
        vec4f(c + shape.corners[2].xyz, area * dot(m.normal.xyz, n)),
        vec4f(n, max(sym3_quadratic(m.covariance, n), 0.0)),
    );
}
