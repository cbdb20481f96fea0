// #import bindings/scene
// #import bindings/derived
// #import brdf
// #import consts
// #import cluster
//
// The per-tile cut of the reflector hierarchy (src/render/hierarchy.rs), one invocation per
// CULL_TILE × CULL_TILE-pixel tile, so that each list comes out the same every frame.
//
// The bound. For every entry — a triangle or a cluster — B bounds what it can add to any
// pixel of the tile, in any channel: its power bound Σ area × peak radiance over its
// triangles, over the squared distance from its box to the tile's box, times the tile's
// largest receiver BRDF·cos. A cluster is listed as its representative triangle; both the
// representative and the triangles it stands for send between 0 and B, so the tile's image
// is within Σ B over its listed clusters of the image without the hierarchy. That sum is the
// tile's `TileCut.error_bound`. Entries with B = 0 (a triangle with the tile behind its
// plane, an unlit cluster) are dropped, exactly; a box touching the tile's has no bound: such
// a cluster is always opened, such a triangle always listed.
//
// The cut. B is far above what a representative is actually off by, which falls with the
// angle the cluster subtends: the cut ranks clusters by their estimated error
// B · max(r/d, g)² (r the box's half diagonal, d the distance between the boxes, g how far the
// merged lobes may be off: cluster_lobe_divergence), starts at the root and opens the cluster
// of largest estimate, replacing it by its children, until every cluster left is estimated
// within ε of the tile's total (each entry's power over its squared distance from the
// tile's centre) — lightcuts' criterion — or the list is full.
//
// Squared, the estimate follows a representative's error better where it is small (a
// far cluster's error falls faster than its angle): on the default scene the cut at ε = 2e-4
// is as close to the reference as the linear key at 8e-4, at a frame 15% cheaper; coarse
// cuts, which keep clusters the square under-rates, are less accurate (the glossy panel
// field at ε = 1e-2: 3.0e-2 off the uncut image against 2.1e-2).
//
// At most CUT_HEAP entries, so about 30000 loop iterations per invocation: within the 65535
// that lavapipe allows, whatever the scene's size.

// Per tile, what its cut holds; and the lists, `frame.tile_capacity` entries apiece.
@group(3) @binding(0) var<storage, read_write> tile_cuts: array<TileCut>;
@group(3) @binding(1) var<storage, read_write> tile_lists: array<u32>;
@group(3) @binding(2) var<storage, read> clusters: array<Cluster>;

// Longest list (src/render/passes/cull.rs `CULL_CAPACITY`), and the cut's heap.
const CUT_HEAP: u32 = 1024u;
const CULL_KEEP: f32 = 3.0e38; // "no bound"

// Depth slabs of a tile: its pixels are split by distance from the eye into this many
// boxes, so that a tile seeing both near and far surfaces (a silhouette, the horizon) does
// not bound everything between them as touching.
const TILE_SLABS: u32 = 4u;

struct TileBox {
    // The whole tile: for the estimates.
    centre: vec3f,
    half: vec3f,
    // Largest f(ω, o) cos θ_ω over the tile's receivers, for any ω.
    brdf: f32,
    empty: bool,
    // Per slab (empty where lo > hi): its box and its largest BRDF·cos.
    slab_lo: array<vec3f, TILE_SLABS>,
    slab_hi: array<vec3f, TILE_SLABS>,
    slab_brdf: array<f32, TILE_SLABS>,
}

// Bounds on the GGX table's albedo means over its rows, (Ā, B̄) (src/math/brdf.rs
// `ALBEDO_MEAN_BOUNDS`, which a test checks against the table and this line). The pass binds
// no tables: with bind group 0 in its layout, lavapipe (Mesa, LLVM 15) crashed running it.
const CULL_ALBEDO_MEANS: vec2f = vec2f(0.96, 0.05);

// Largest f(ω, o) cos θ_ω, for any ω, at the receiver of pixel p.
fn cull_pixel_brdf(p: vec2i, x: vec3f) -> f32 {
    let albedo_roughness = textureLoad(gbuffer_albedo, p, 0);
    let f0 = textureLoad(gbuffer_f0, p, 0).rgb;
    let n = normalize(textureLoad(gbuffer_normal, p, 0).xyz);
    let n_o = max(dot(n, normalize(frame.eye - x)), 0.05);
    let a = albedo_roughness.w;
    let f = max(max(f0.r, f0.g), f0.b);
    // The coupled diffuse term ≤ albedo / (1 − Ē) / π (brdf_coupled.wgsl), Ē ≤ F0 Ā + F90 B̄
    // with Ā, B̄ the largest means of the GGX table's rows (CULL_ALBEDO_MEANS; this pass binds
    // no tables), and the chain's clamped-cosine SG peaks at 1.17 (sg.wgsl);
    // GGX·cos = D F G / (4 n·o) ≤ (1/(πα²)) · F90 / (4 n·o), n·o taken ≥ 0.05.
    let spec = select(0.0, max(f, brdf_f90(f0)) / (PI * a * a * 4.0 * n_o), f > 0.0);
    let mean = f0 * CULL_ALBEDO_MEANS.x + vec3f(brdf_f90(f0) * CULL_ALBEDO_MEANS.y);
    let albedo = albedo_roughness.rgb / max(vec3f(1.0) - mean, vec3f(1e-3));
    let kd = max(max(albedo.r, albedo.g), albedo.b);
    return 1.17 * kd / PI + spec;
}

fn cull_tile_box(tile: vec2u) -> TileBox {
    let w = u32(frame.size.x);
    let h = u32(frame.size.y);
    let x0 = tile.x * CULL_TILE;
    let y0 = tile.y * CULL_TILE;
    let x1 = min(x0 + CULL_TILE, w);
    let y1 = min(y0 + CULL_TILE, h);
    var b: TileBox;
    var lo = vec3f(3.0e38);
    var hi = vec3f(-3.0e38);
    var near = 3.0e38;
    var far = 0.0;
    b.brdf = 0.0;
    for (var k = 0u; k < TILE_SLABS; k++) {
        b.slab_lo[k] = vec3f(3.0e38);
        b.slab_hi[k] = vec3f(-3.0e38);
        b.slab_brdf[k] = 0.0;
    }
    for (var y = y0; y < y1; y++) {
        for (var x = x0; x < x1; x++) {
            let g = textureLoad(gbuffer_position, vec2i(i32(x), i32(y)), 0);
            if (g.w >= 0.0) {
                lo = min(lo, g.xyz);
                hi = max(hi, g.xyz);
                let s = distance(g.xyz, frame.eye);
                near = min(near, s);
                far = max(far, s);
            }
        }
    }
    b.centre = 0.5 * (lo + hi);
    b.half = 0.5 * (hi - lo);
    b.empty = lo.x > hi.x;
    if (b.empty) {
        return b;
    }
    // Slabs of equal ratio of distances.
    let span = log(max(far, near * 1.0001) / max(near, 1e-30));
    for (var y = y0; y < y1; y++) {
        for (var x = x0; x < x1; x++) {
            let p = vec2i(i32(x), i32(y));
            let g = textureLoad(gbuffer_position, p, 0);
            if (g.w >= 0.0) {
                let t = log(max(distance(g.xyz, frame.eye), near) / max(near, 1e-30)) / span;
                let k = min(u32(f32(TILE_SLABS) * t), TILE_SLABS - 1u);
                let f = cull_pixel_brdf(p, g.xyz);
                b.slab_lo[k] = min(b.slab_lo[k], g.xyz);
                b.slab_hi[k] = max(b.slab_hi[k], g.xyz);
                b.slab_brdf[k] = max(b.slab_brdf[k], f);
                b.brdf = max(b.brdf, f);
            }
        }
    }
    return b;
}

// Distance between an entry's box (centre c, half extents e) and slab k's box; -1 for an
// empty slab.
fn cull_slab_gap(b: TileBox, k: u32, c: vec3f, e: vec3f) -> f32 {
    let lo = b.slab_lo[k];
    let hi = b.slab_hi[k];
    if (lo.x > hi.x) {
        return -1.0;
    }
    return length(max(abs(c - 0.5 * (lo + hi)) - e - 0.5 * (hi - lo), vec3f(0.0)));
}

// max over the slabs of power / d² × BRDF for an entry's box: CULL_KEEP where it touches
// one; 0 for slabs `behind` says send nothing (bit k).
fn cull_box_bound(b: TileBox, c: vec3f, e: vec3f, power: f32, behind: u32) -> f32 {
    var bound = 0.0;
    for (var k = 0u; k < TILE_SLABS; k++) {
        let d = cull_slab_gap(b, k, c, e);
        if (d < 0.0 || (behind & (1u << k)) != 0u) {
            continue;
        }
        if (d <= 0.0) {
            return CULL_KEEP;
        }
        bound = max(bound, power / (d * d) * b.slab_brdf[k]);
    }
    return bound;
}

// The smallest distance from an entry's box to a slab's (3e38 when all are empty).
fn cull_box_distance(b: TileBox, c: vec3f, e: vec3f) -> f32 {
    var d = 3.0e38;
    for (var k = 0u; k < TILE_SLABS; k++) {
        let g = cull_slab_gap(b, k, c, e);
        if (g >= 0.0) {
            d = min(d, g);
        }
    }
    return d;
}

// Bound of reflector triangle t: its box is the sphere about its centroid through its
// farthest vertex (taken as a cube of that radius), and slabs wholly behind its plane get
// nothing, exactly.
fn cull_triangle_bound(t: u32, b: TileBox) -> f32 {
    let tri = reflectors[t];
    let n = tri.normal_area.xyz;
    var behind = 0u;
    for (var k = 0u; k < TILE_SLABS; k++) {
        let centre = 0.5 * (b.slab_lo[k] + b.slab_hi[k]);
        let half = 0.5 * (b.slab_hi[k] - b.slab_lo[k]);
        if (dot(n, centre - tri.v0.xyz) + dot(abs(n), half) <= 1e-4) {
            behind |= 1u << k;
        }
    }
    let c = (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0;
    let r = sqrt(max(max(dot(tri.v0.xyz - c, tri.v0.xyz - c), dot(tri.v1.xyz - c, tri.v1.xyz - c)), dot(tri.v2.xyz - c, tri.v2.xyz - c)));
    // Ω ≤ area / d² from a distance d, and Ω ≤ 2π.
    let bound = cull_box_bound(b, c, vec3f(r), radiance_peak(radiance[t]) * tri.normal_area.w, behind);
    if (bound >= CULL_KEEP) {
        return CULL_KEEP;
    }
    return min(bound, 2.0 * PI * radiance_peak(radiance[t]) * b.brdf);
}

// Bound of cluster k: its power bound over the squared distance between the boxes.
fn cull_cluster_bound(k: u32, b: TileBox) -> f32 {
    let c = clusters[k];
    return cull_box_bound(b, 0.5 * (c.lo.xyz + c.hi.xyz), 0.5 * (c.hi.xyz - c.lo.xyz), radiance[frame.reflector_count + k].diffuse.w, 0u);
}

// How far cluster k's representative may be from its triangles, relative to its bound: the
// angle its box subtends from the tile's pixels, its half diagonal over the distance between
// the boxes, at most 1 (the far-field error of a representative falls with that angle).
fn cull_cluster_spread(k: u32, b: TileBox) -> f32 {
    let c = clusters[k];
    let d = cull_box_distance(b, 0.5 * (c.lo.xyz + c.hi.xyz), 0.5 * (c.hi.xyz - c.lo.xyz));
    let r = 0.5 * length(c.hi.xyz - c.lo.xyz);
    return min(1.0, r / max(d, 1e-30));
}

// A rough guess of what entry e (power bound `power`, centre c, radius r) sends to the
// tile's pixels: its power over the squared distance from the tile's centre (plus the two
// extents), which unlike the bound does not grow without limit for what is near.
fn cull_estimate(power: f32, c: vec3f, r: f32, b: TileBox) -> f32 {
    let d = c - b.centre;
    return power / (dot(d, d) + r * r + dot(b.half, b.half)) * b.brdf;
}

fn cull_entry_estimate(e: u32, b: TileBox) -> f32 {
    let n = frame.reflector_count;
    if (e >= n) {
        let c = clusters[e - n];
        return cull_estimate(radiance[e].diffuse.w, 0.5 * (c.lo.xyz + c.hi.xyz), 0.5 * length(c.hi.xyz - c.lo.xyz), b);
    }
    let tri = reflectors[e];
    let c = (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0;
    let r = length(tri.v0.xyz - c);
    return cull_estimate(radiance_peak(radiance[e]) * tri.normal_area.w, c, r, b);
}

// The clusters of the cut, largest estimated error (heap_key) on top, with their bounds.
var<private> heap_key: array<f32, CUT_HEAP>;
var<private> heap_entry: array<u32, CUT_HEAP>;
var<private> heap_bound: array<f32, CUT_HEAP>;
var<private> heap_size: u32;

fn heap_set(i: u32, key: f32, entry: u32, bound: f32) {
    heap_key[i] = key;
    heap_entry[i] = entry;
    heap_bound[i] = bound;
}

fn heap_copy(to: u32, source: u32) {
    heap_set(to, heap_key[source], heap_entry[source], heap_bound[source]);
}

fn heap_push(key: f32, entry: u32, bound: f32) {
    var i = heap_size;
    heap_size++;
    loop {
        if (i == 0u) {
            break;
        }
        let parent = (i - 1u) / 2u;
        if (heap_key[parent] >= key) {
            break;
        }
        heap_copy(i, parent);
        i = parent;
    }
    heap_set(i, key, entry, bound);
}

// Removes the top (read it first at index 0).
fn heap_pop() {
    heap_size--;
    let last = heap_size;
    var i = 0u;
    loop {
        var child = 2u * i + 1u;
        if (child >= heap_size) {
            break;
        }
        if (child + 1u < heap_size && heap_key[child + 1u] > heap_key[child]) {
            child++;
        }
        if (heap_key[child] <= heap_key[last]) {
            break;
        }
        heap_copy(i, child);
        i = child;
    }
    heap_copy(i, last);
}

// The cut's running state: where its list starts and how much is written, Σ of the listed
// triangles' bounds, how many clusters have no bound, and the estimate of the tile's total.
// Nothing bounded is ever subtracted from a sum: a near entry's bound can be 10¹⁰ times a far
// one's, and in f32 taking it back out would leave nothing of the rest.
struct Cut {
    base: u32,
    written: u32,
    triangles: f32,
    unbounded: u32,
    estimate: f32,
}

// Adds entry e to the cut: a triangle to the list, a cluster to the heap.
fn cut_add(cut: ptr<function, Cut>, e: u32, b: TileBox) {
    let n = frame.reflector_count;
    let cluster = e >= n;
    let bound = select(cull_triangle_bound(e, b), cull_cluster_bound(e - n, b), cluster);
    if (bound <= 0.0) {
        return;
    }
    let finite = bound < CULL_KEEP;
    (*cut).estimate += cull_entry_estimate(e, b);
    if (cluster) {
        let inexact = max(cull_cluster_spread(e - n, b), cluster_lobe_divergence(radiance[e]));
        heap_push(select(bound, bound * inexact * inexact, finite), e, bound);
        if (!finite) {
            (*cut).unbounded++;
        }
    } else {
        if (finite) {
            (*cut).triangles += bound;
        }
        tile_lists[(*cut).base + (*cut).written] = e;
        (*cut).written++;
    }
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let tiles_x = frame.tiles_across;
    let tiles_y = (u32(frame.size.y) + CULL_TILE - 1u) / CULL_TILE;
    let tile = id.x;
    if (tile >= tiles_x * tiles_y) {
        return;
    }
    let b = cull_tile_box(vec2u(tile % tiles_x, tile / tiles_x));
    let n = frame.reflector_count;
    if (b.empty || n == 0u) {
        tile_cuts[tile] = TileCut(0u, 0.0, 0.0, 0u);
        return;
    }
    let capacity = min(frame.tile_capacity, CUT_HEAP);
    var cut = Cut(tile * frame.tile_capacity, 0u, 0.0, 0u, 0.0);
    heap_size = 0u;
    // The root: cluster 0, or the only triangle.
    cut_add(&cut, select(0u, n, n >= 2u), b);
    var opened = 0u;
    loop {
        if (heap_size == 0u) {
            break;
        }
        let top = heap_key[0];
        // Bounded clusters sit below unbounded ones, so a finite top means none is left.
        if (top < CULL_KEEP && top <= frame.cull_epsilon * cut.estimate) {
            break;
        }
        // Opening trades one entry for up to two.
        if (cut.written + heap_size + 1u > capacity) {
            break;
        }
        let e = heap_entry[0];
        cut.estimate = max(cut.estimate - cull_entry_estimate(e, b), 0.0);
        if (top >= CULL_KEEP) {
            cut.unbounded--;
        }
        heap_pop();
        opened++;
        let c = clusters[e - n];
        cut_add(&cut, c.children.x, b);
        cut_add(&cut, c.children.y, b);
    }
    // The clusters left, each as its representative, and the sum of their bounds.
    var error = 0.0;
    for (var i = 0u; i < heap_size; i++) {
        tile_lists[cut.base + cut.written + i] = heap_entry[i];
        error += heap_bound[i];
    }
    let bound = select(error, CULL_KEEP, cut.unbounded > 0u);
    tile_cuts[tile] = TileCut(cut.written + heap_size, bound, cut.triangles + error, opened);
}
