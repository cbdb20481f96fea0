// #import scene_types
// #import sg
//
// What a cluster of the reflector hierarchy sends (src/render/hierarchy.rs), given to its
// representative triangle: the mean diffuse radiance of its triangles, by area; and up to
// CLUSTER_LOBES glossy lobes of *intensity* — what the triangles send per steradian in each
// direction, I(ω) = Σ A_t (n_t·ω)⁺ L_t(ω), whatever the light — merged from its children's
// by moments. cluster_radiance.wgsl merges two children into their parent; cull.wgsl bounds
// what an entry can send; interreflection.wgsl reads a cluster's lobe as radiance over its
// representative (ir_cluster_view, ir_cluster_lobe).
//
// Why intensity, with its own facing: a glossy triangle sends its lobe where it faces, so
// its lobe and its projected area (n_t·ω)⁺ grow together; the mean radiance lobe times the
// mean projected area (what a representative of area-weighted radiance shows) under-estimates
// their product by 20–50% on the panel field. A lobe's intensity is therefore its integral
// over the sphere spread as its SG, times (N̄·ω)⁺, N̄ the mean normal of the triangles it
// merged weighted by what each sends: exact for coplanar triangles. Why several lobes: one
// per light merges lobes fanned over a wide band into one round lobe, and loses its peak.
//
// A cluster's lobe l: axis and sharpness as an SG's; amplitude.rgb its intensity at the axis
// seen along N̄ (I(axis) = amplitude (N̄·axis)⁺), amplitude.w the mean sharpness of the lobes
// it merged (for lobe_coherence); tangent_mu.xyz that mean normal N̄ (|N̄| ≤ 1), tangent_mu.w
// Σ A_t max_channel(amplitude_t) over them, which caps its radiance for the cut's bound.
// (A triangle's tangent_mu.w > 0 makes its lobe an ASG; a cluster's never is, and the
// receiver reads it as an SG.)

// Largest radiance a triangle's record can send in any direction, in any channel: the sum of
// its diffuse part's peak (diffuse.w, radiance.wgsl: the coupled diffuse term sends more
// than its mean toward some directions) and of the largest channels of each lobe at its axis
// (unused lobes are zero, so all MAX_LIGHTS are summed).
fn radiance_peak(rad: ReflectorRadiance) -> f32 {
    var p = rad.diffuse.w;
    for (var l = 0u; l < MAX_LIGHTS; l++) {
        p += max_channel(rad.lobes[l].amplitude.rgb);
    }
    return p;
}

fn max_channel(c: vec3f) -> f32 {
    return max(c.r, max(c.g, c.b));
}

// The power bound of an entry of `area`: Σ area × peak over its triangles. A triangle's is
// computed; a cluster's record keeps it in diffuse.w (a triangle's diffuse.w is its diffuse
// peak).
fn radiance_power_bound(rad: ReflectorRadiance, area: f32, is_cluster: bool) -> f32 {
    return select(area * radiance_peak(rad), rad.diffuse.w, is_cluster);
}

// The sharpness of the SG a lobe is merged as: its own, or for an anisotropic reflector's ASG
// the SG of the same solid angle, 2√(λμ) (π/√(λμ) against 2π/λ). Clusters are isotropic.
fn lobe_sg_sharpness(l: Lobe) -> f32 {
    return select(l.axis_sharpness.w, 2.0 * sqrt(l.axis_sharpness.w * l.tangent_mu.w), l.tangent_mu.w > 0.0);
}

// How well one lobe stands for the lobes it merged, in (0, 1]: its sharpness over their mean
// sharpness (1 when they all point one way; near 0 when they spread far wider than each is).
// A triangle's lobe merged nothing (its amplitude.w is its light's mean shadow, radiance.wgsl).
fn lobe_coherence(l: Lobe) -> f32 {
    if (l.amplitude.w <= 0.0) {
        return 1.0;
    }
    return clamp(l.axis_sharpness.w / l.amplitude.w, 0.0, 1.0);
}

// A lobe as the merge adds it: its intensity integrated over the sphere per channel
// (energy), its luminous energy E = Σ energy times its mean direction (its von Mises-Fisher
// reading: mean length coth λ − 1/λ), E times the mean sharpness of what it merged, E times
// the mean normal, and Σ A_t max_channel(amplitude_t).
struct LobeSum {
    energy: vec3f,
    mean: vec3f,
    sharpness: f32,
    normal: vec3f,
    area_peak: f32,
}

// Lobe l of a triangle of normal n and area `area`: its intensity A (n·ω)⁺ L(ω).
fn lobe_sum_of_triangle(l: Lobe, n: vec3f, area: f32) -> LobeSum {
    let lambda = lobe_sg_sharpness(l);
    let e = l.amplitude.rgb * (area * sg_total(lambda));
    let total = e.r + e.g + e.b;
    return LobeSum(e, total * sg_mean_length(lambda) * l.axis_sharpness.xyz, total * lambda, total * n, area * max_channel(l.amplitude.rgb));
}

fn lobe_sum_of_cluster(l: Lobe) -> LobeSum {
    let lambda = l.axis_sharpness.w;
    let e = l.amplitude.rgb * sg_total(lambda);
    let total = e.r + e.g + e.b;
    return LobeSum(e, total * sg_mean_length(lambda) * l.axis_sharpness.xyz, total * l.amplitude.w, total * l.tangent_mu.xyz, l.tangent_mu.w);
}

fn lobe_sum_add(a: LobeSum, b: LobeSum) -> LobeSum {
    return LobeSum(a.energy + b.energy, a.mean + b.mean, a.sharpness + b.sharpness, a.normal + b.normal, a.area_peak + b.area_peak);
}

fn lobe_sum_total(a: LobeSum) -> f32 {
    return a.energy.r + a.energy.g + a.energy.b;
}

// What merging two lobes loses (Ward's criterion on their mean directions): E_a E_b /
// (E_a + E_b) |m_a − m_b|², m the mean direction per unit energy.
fn lobe_merge_cost(a: LobeSum, b: LobeSum) -> f32 {
    let ea = lobe_sum_total(a);
    let eb = lobe_sum_total(b);
    let d = a.mean / max(ea, 1e-30) - b.mean / max(eb, 1e-30);
    return ea * eb / max(ea + eb, 1e-30) * dot(d, d);
}

// The SG lobe of a sum: the sharpness of its mean length (which matches the mixture's first
// moment), the intensity that keeps its integral.
fn lobe_from_sum(s: LobeSum) -> Lobe {
    let total = lobe_sum_total(s);
    let r = length(s.mean) / max(total, 1e-30);
    if (total <= 0.0 || r <= 1e-6) {
        return Lobe(vec4f(0.0, 0.0, 1.0, 1.0), vec4f(0.0), vec4f(0.0));
    }
    let lambda = sg_sharpness_for_mean_length(r);
    return Lobe(vec4f(s.mean / (r * total), lambda), vec4f(s.energy / sg_total(lambda), s.sharpness / total), vec4f(s.normal / total, s.area_peak));
}

// The lobes of two entries, reduced to CLUSTER_LOBES: the pair that loses least merged, until
// they fit.
var<private> lobe_sums: array<LobeSum, 8>;
var<private> lobe_count: u32;

fn lobes_add(s: LobeSum) {
    if (lobe_sum_total(s) > 0.0) {
        lobe_sums[lobe_count] = s;
        lobe_count++;
    }
}

fn lobes_reduce() {
    loop {
        if (lobe_count <= CLUSTER_LOBES) {
            break;
        }
        var best = 3.0e38;
        var bi = 0u;
        var bj = 1u;
        for (var i = 0u; i < lobe_count; i++) {
            for (var j = i + 1u; j < lobe_count; j++) {
                let cost = lobe_merge_cost(lobe_sums[i], lobe_sums[j]);
                if (cost < best) {
                    best = cost;
                    bi = i;
                    bj = j;
                }
            }
        }
        lobe_sums[bi] = lobe_sum_add(lobe_sums[bi], lobe_sums[bj]);
        lobe_count--;
        lobe_sums[bj] = lobe_sums[lobe_count];
    }
}

// Adds entry e's lobes: a triangle's (normal n, area) as intensity, a cluster's as they are.
fn lobes_add_entry(rad: ReflectorRadiance, is_cluster: bool, n: vec3f, area: f32) {
    for (var l = 0u; l < MAX_LIGHTS; l++) {
        if (is_cluster) {
            lobes_add(lobe_sum_of_cluster(rad.lobes[l]));
        } else {
            lobes_add(lobe_sum_of_triangle(rad.lobes[l], n, area));
        }
    }
}

// The record of a cluster from its children's (a of area wa, b of area wb; power bounds pa,
// pb; a triangle child's normal na or nb): the diffuse part by area, the lobes of both
// reduced to CLUSTER_LOBES (the record's other lobes zero), the power bound in diffuse.w.
fn cluster_merge(a: ReflectorRadiance, a_cluster: bool, na: vec3f, wa: f32, pa: f32, b: ReflectorRadiance, b_cluster: bool, nb: vec3f, wb: f32, pb: f32) -> ReflectorRadiance {
    var out: ReflectorRadiance;
    let w = max(wa + wb, 1e-30);
    out.diffuse = vec4f((wa * a.diffuse.rgb + wb * b.diffuse.rgb) / w, pa + pb);
    lobe_count = 0u;
    lobes_add_entry(a, a_cluster, na, wa);
    lobes_add_entry(b, b_cluster, nb, wb);
    lobes_reduce();
    for (var l = 0u; l < MAX_LIGHTS; l++) {
        if (l < lobe_count) {
            out.lobes[l] = lobe_from_sum(lobe_sums[l]);
        } else {
            out.lobes[l] = Lobe(vec4f(0.0, 0.0, 1.0, 1.0), vec4f(0.0), vec4f(0.0));
        }
    }
    return out;
}

// How far a cluster's merged lobes may be from the lobes they stand for, as a share of its
// power bound: each lobe's share (tangent_mu.w of diffuse.w) times its incoherence.
fn cluster_lobe_divergence(rad: ReflectorRadiance) -> f32 {
    let power = max(rad.diffuse.w, 1e-30);
    var d = 0.0;
    for (var l = 0u; l < MAX_LIGHTS; l++) {
        d += rad.lobes[l].tangent_mu.w / power * (1.0 - lobe_coherence(rad.lobes[l]));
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
// interreflection.wgsl's ir_cluster_view reads — the total area; the share of the weighted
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
