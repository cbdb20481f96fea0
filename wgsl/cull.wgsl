// #import bindings/scene
// #import bindings/derived
// #import brdf
// #import consts
// #import cluster
//
// The per-tile cut of the reflector hierarchy (src/render/hierarchy.rs), one invocation per
// 16×16-pixel tile, so that each list comes out the same every frame.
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
// angle the cluster subtends: the cut ranks clusters by their estimated error B · min(1, r/d)
// (r the box's half diagonal, d the distance between the boxes), starts at the root and
// opens the cluster of largest estimate, replacing it by its children, until the estimates
// left sum to at most ε times an estimate of the tile's total (each entry's power over its
// squared distance from the tile's centre), or the list is full.
//
// At most CUT_HEAP entries, so about 15000 loop iterations per invocation: within the 65535
// that lavapipe allows, whatever the scene's size.

// Per tile, what its cut holds; and the lists, `frame.tile_capacity` entries apiece.
@group(3) @binding(0) var<storage, read_write> tile_cuts: array<TileCut>;
@group(3) @binding(1) var<storage, read_write> tile_lists: array<u32>;
@group(3) @binding(2) var<storage, read> clusters: array<Cluster>;

// Longest list (src/render/passes/cull.rs `CULL_CAPACITY`), and the cut's heap.
const CUT_HEAP: u32 = 512u;
const CULL_KEEP: f32 = 3.0e38; // "no bound"

struct TileBox {
    centre: vec3f,
    half: vec3f,
    // Largest f(ω, o) cos θ_ω over the tile's receivers, for any ω.
    brdf: f32,
    empty: bool,
}

fn cull_tile_box(tile: vec2u) -> TileBox {
    let w = u32(frame.size.x);
    let h = u32(frame.size.y);
    var lo = vec3f(3.0e38);
    var hi = vec3f(-3.0e38);
    var brdf = 0.0;
    for (var y = tile.y * CULL_TILE; y < min((tile.y + 1u) * CULL_TILE, h); y++) {
        for (var x = tile.x * CULL_TILE; x < min((tile.x + 1u) * CULL_TILE, w); x++) {
            let g = textureLoad(gbuffer_position, vec2i(i32(x), i32(y)), 0);
            if (g.w < 0.0) {
                continue;
            }
            lo = min(lo, g.xyz);
            hi = max(hi, g.xyz);
            let p = vec2i(i32(x), i32(y));
            let albedo_roughness = textureLoad(gbuffer_albedo, p, 0);
            let f0 = textureLoad(gbuffer_f0, p, 0).rgb;
            let n = normalize(textureLoad(gbuffer_normal, p, 0).xyz);
            let n_o = max(dot(n, normalize(frame.eye - g.xyz)), 0.05);
            let a = albedo_roughness.w;
            let f = max(max(f0.r, f0.g), f0.b);
            // Lambert ≤ albedo/π, and the chain's clamped-cosine SG peaks at 1.17 (sg.wgsl);
            // GGX·cos = D F G / (4 n·o) ≤ (1/(πα²)) · F90 / (4 n·o), n·o taken ≥ 0.05.
            let spec = select(0.0, max(f, brdf_f90(f0)) / (PI * a * a * 4.0 * n_o), f > 0.0);
            let kd = max(max(albedo_roughness.r, albedo_roughness.g), albedo_roughness.b);
            brdf = max(brdf, 1.17 * kd / PI + spec);
        }
    }
    return TileBox(0.5 * (lo + hi), 0.5 * (hi - lo), brdf, brdf == 0.0 && lo.x > hi.x);
}

// Bound of reflector triangle t.
fn cull_triangle_bound(t: u32, b: TileBox) -> f32 {
    let tri = reflectors[t];
    let n = tri.normal_area.xyz;
    // The whole box behind T's plane: nothing, exactly.
    if (dot(n, b.centre - tri.v0.xyz) + dot(abs(n), b.half) <= 1e-4) {
        return 0.0;
    }
    let c = (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0;
    let r = sqrt(max(max(dot(tri.v0.xyz - c, tri.v0.xyz - c), dot(tri.v1.xyz - c, tri.v1.xyz - c)), dot(tri.v2.xyz - c, tri.v2.xyz - c)));
    let d = length(max(abs(c - b.centre) - b.half, vec3f(0.0))) - r;
    if (d <= 0.0) {
        return CULL_KEEP;
    }
    let omega = min(2.0 * PI, tri.normal_area.w / (d * d));
    return radiance_peak(radiance[t]) * omega * b.brdf;
}

// Bound of cluster k: its power bound over the squared distance between the boxes.
fn cull_cluster_bound(k: u32, b: TileBox) -> f32 {
    let c = clusters[k];
    let gap = abs(0.5 * (c.lo.xyz + c.hi.xyz) - b.centre) - 0.5 * (c.hi.xyz - c.lo.xyz) - b.half;
    let d = length(max(gap, vec3f(0.0)));
    if (d <= 0.0) {
        return CULL_KEEP;
    }
    return radiance[frame.reflector_count + k].diffuse.w / (d * d) * b.brdf;
}

// How far cluster k's representative may be from its triangles, relative to its bound: the
// angle its box subtends from the tile's, its half diagonal over the distance between the
// boxes, at most 1 (the far-field error of a representative falls with that angle).
fn cull_cluster_spread(k: u32, b: TileBox) -> f32 {
    let c = clusters[k];
    let gap = abs(0.5 * (c.lo.xyz + c.hi.xyz) - b.centre) - 0.5 * (c.hi.xyz - c.lo.xyz) - b.half;
    let d = length(max(gap, vec3f(0.0)));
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
        heap_key[i] = heap_key[parent];
        heap_entry[i] = heap_entry[parent];
        heap_bound[i] = heap_bound[parent];
        i = parent;
    }
    heap_key[i] = key;
    heap_entry[i] = entry;
    heap_bound[i] = bound;
}

// Removes the top (read it first at index 0).
fn heap_pop() {
    heap_size--;
    let key = heap_key[heap_size];
    let entry = heap_entry[heap_size];
    let bound = heap_bound[heap_size];
    var i = 0u;
    loop {
        var child = 2u * i + 1u;
        if (child >= heap_size) {
            break;
        }
        if (child + 1u < heap_size && heap_key[child + 1u] > heap_key[child]) {
            child++;
        }
        if (heap_key[child] <= key) {
            break;
        }
        heap_key[i] = heap_key[child];
        heap_entry[i] = heap_entry[child];
        heap_bound[i] = heap_bound[child];
        i = child;
    }
    heap_key[i] = key;
    heap_entry[i] = entry;
    heap_bound[i] = bound;
}

// The cut's running state: where its list starts and how much is written, Σ of all its
// bounds, Σ of its clusters' estimated errors, how many clusters have no bound, and the
// estimate of the tile's total.
struct Cut {
    base: u32,
    written: u32,
    total: f32,
    error: f32,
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
    if (finite) {
        (*cut).total += bound;
    }
    (*cut).estimate += cull_entry_estimate(e, b);
    if (cluster) {
        let estimate = select(bound, bound * cull_cluster_spread(e - n, b), finite);
        heap_push(estimate, e, bound);
        if (finite) {
            (*cut).error += estimate;
        } else {
            (*cut).unbounded++;
        }
    } else {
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
    var cut = Cut(tile * frame.tile_capacity, 0u, 0.0, 0.0, 0u, 0.0);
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
        if (top < CULL_KEEP && cut.error <= frame.cull_epsilon * cut.estimate) {
            break;
        }
        // Opening trades one entry for up to two.
        if (cut.written + heap_size + 1u > capacity) {
            break;
        }
        let k = heap_entry[0] - n;
        let top_b = heap_bound[0];
        cut.estimate -= cull_entry_estimate(heap_entry[0], b);
        heap_pop();
        if (top < CULL_KEEP) {
            cut.total -= top_b;
            cut.error -= top;
        } else {
            cut.unbounded--;
        }
        opened++;
        let c = clusters[k];
        cut_add(&cut, c.children.x, b);
        cut_add(&cut, c.children.y, b);
    }
    // The clusters left, each as its representative; their bounds summed afresh.
    var error = 0.0;
    for (var i = 0u; i < heap_size; i++) {
        tile_lists[cut.base + cut.written + i] = heap_entry[i];
        error += heap_bound[i];
    }
    let bound = select(error, CULL_KEEP, cut.unbounded > 0u);
    tile_cuts[tile] = TileCut(cut.written + heap_size, bound, max(cut.total, 0.0), opened);
}
