// #import bindings/scene
// #import cluster
//
// The clusters' radiance records (src/render/passes/cluster.rs): after the radiance pass, one
// dispatch per level of the hierarchy, deepest first, each cluster merging its two children's
// records (cluster.wgsl). A level is a contiguous range of clusters, so a dispatch reads
// only records that earlier dispatches (or the radiance pass) finished.

// Triangles' records [0, N), then clusters' [N, 2N - 1).
@group(3) @binding(0) var<storage, read_write> radiance: array<ReflectorRadiance>;
@group(3) @binding(1) var<storage, read> clusters: array<Cluster>;
// The level's clusters, at a dynamic offset.
@group(3) @binding(2) var<uniform> level: IndexRange;

// Area of entry e: a triangle's, or a cluster's triangles' total.
fn entry_area(e: u32) -> f32 {
    let n = frame.reflector_count;
    if (e < n) {
        return reflectors[e].normal_area.w;
    }
    return clusters[e - n].lo.w;
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let k = level.first + id.x;
    if (k >= level.last) {
        return;
    }
    let n = frame.reflector_count;
    let c = clusters[k];
    let a = c.children.x;
    let b = c.children.y;
    let ra = radiance[a];
    let rb = radiance[b];
    let wa = entry_area(a);
    let wb = entry_area(b);
    let pa = radiance_power_bound(ra, wa, a >= n);
    let pb = radiance_power_bound(rb, wb, b >= n);
    radiance[n + k] = cluster_merge(ra, wa, pa, rb, wb, pb);
}
