// #import cluster
//
// The clusters' records (src/render/passes/cluster.rs): after the radiance pass, one dispatch
// per level of the hierarchy, deepest first, each cluster merging its two children's
// records (cluster.wgsl): their diffuse radiance and glossy lobes, and the moments of their light, from which it
// places its representative triangle (and widens its box to hold it). A level is a
// contiguous range of clusters, so a dispatch reads only what earlier dispatches (or the
// radiance pass) finished.
//
// This pass writes the representatives into the reflector buffer the other passes read
// through the scene set, so it binds none of the sets: everything it needs is its own.

// Triangles' records [0, N), then clusters' [N, 2N - 1); the same for the reflectors (the
// representatives are rewritten here).
@group(3) @binding(0) var<storage, read_write> radiance: array<ReflectorRadiance>;
@group(3) @binding(1) var<storage, read_write> clusters: array<Cluster>;
@group(3) @binding(2) var<storage, read> shapes: array<ClusterShape>;
@group(3) @binding(3) var<storage, read_write> moments: array<ClusterMoments>;
@group(3) @binding(4) var<storage, read_write> reflectors: array<Reflector>;
// The level's clusters, at a dynamic offset.
@group(3) @binding(5) var<uniform> level: IndexRange;
// N, the reflector triangles (x).
@group(3) @binding(6) var<uniform> counts: vec4u;

// Area of entry e: a triangle's, or a cluster's triangles' total.
fn entry_area(e: u32) -> f32 {
    let n = counts.x;
    if (e < n) {
        return reflectors[e].normal_area.w;
    }
    return clusters[e - n].lo.w;
}

// The moments of entry e's light: a triangle's from its geometry and radiance, a
// cluster's as an earlier dispatch left them.
fn entry_moments(e: u32) -> ClusterMoments {
    let n = counts.x;
    if (e >= n) {
        return moments[e - n];
    }
    let t = reflectors[e];
    let w = t.normal_area.w * radiance_weight(radiance[e]);
    return triangle_moments(t.v0.xyz, t.v1.xyz, t.v2.xyz, t.normal_area.xyz, w);
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let k = level.first + id.x;
    if (k >= level.last) {
        return;
    }
    let n = counts.x;
    let c = clusters[k];
    let a = c.children.x;
    let b = c.children.y;
    let ra = radiance[a];
    let rb = radiance[b];
    let wa = entry_area(a);
    let wb = entry_area(b);
    let pa = radiance_power_bound(ra, wa, a >= n);
    let pb = radiance_power_bound(rb, wb, b >= n);
    // A triangle child's normal (a cluster child's, its representative's, goes unused).
    radiance[n + k] = cluster_merge(ra, a >= n, reflectors[a].normal_area.xyz, wa, pa, rb, b >= n, reflectors[b].normal_area.xyz, wb, pb);
    let m = moments_merge(entry_moments(a), wa, entry_moments(b), wb);
    moments[k] = m;
    let shape = shapes[k];
    let rep = representative_from_moments(shape, m, c.lo.w);
    reflectors[n + k] = rep;
    // The box: the triangles', and the representative where it now sits.
    let lo = min(shape.lo.xyz, min(rep.v0.xyz, min(rep.v1.xyz, rep.v2.xyz)));
    let hi = max(shape.hi.xyz, max(rep.v0.xyz, max(rep.v1.xyz, rep.v2.xyz)));
    clusters[k] = Cluster(vec4f(lo, c.lo.w), vec4f(hi, c.hi.w), c.children, c.facing);
}
