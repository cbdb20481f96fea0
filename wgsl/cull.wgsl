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
// largest receiver BRDF·cos toward the box (cull_slab_brdf: a glossy receiver's GGX falls
// off away from its mirror direction, src/math/brdf.rs `spec_falloff_bound`). A cluster is
// listed as its representative triangle; both the representative and the triangles it stands
// for send between 0 and B, so the tile's image is within Σ B over its listed clusters of the
// image without the hierarchy. That sum is the tile's `TileCut.error_bound`. Entries with
// B = 0 (a triangle or a cluster with the tile behind all it faces, an unlit cluster) are
// dropped, exactly; a box touching the tile's has no bound: such
// a cluster is always opened, such a triangle always listed.
//
// The cut. B is far above what a representative is actually off by, which falls with the
// angle the cluster subtends: the cut ranks clusters by their estimated error
// B_d · max(r/d, g)² + B_s · max(r/(d w), r/d, g)² (B_s the bound's GGX part, B_d the rest;
// r the box's half diagonal, d the distance between the boxes, g how far the merged lobes
// may be off: cluster_lobe_divergence; w the narrowest GGX lobe of the tile's slab, which
// resolves what is wider), starts at the root and opens the cluster of largest estimate,
// replacing it by its children, until every cluster left is estimated within ε of the tile's
// total (each entry's power over its squared distance from the tile's centre, times the same
// BRDF) — lightcuts' criterion — or the list is full.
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
    // Per slab (empty where lo > hi): its box; its receivers' largest diffuse and GGX parts of
    // BRDF·cos (`spec` the GGX's peak over ω); and the cone of its receivers'
    // mirror directions, about which their GGX falls off (cull_slab_brdf): its axis, its
    // half-angle β as cos β (-1 where a receiver's GGX does not fall off so, or β > π/2: too
    // wide to gain), and the largest roughness of the slab, which sets how fast.
    slab_lo: array<vec3f, TILE_SLABS>,
    slab_hi: array<vec3f, TILE_SLABS>,
    slab_diffuse: array<f32, TILE_SLABS>,
    slab_spec: array<f32, TILE_SLABS>,
    slab_mirror: array<vec4f, TILE_SLABS>,
    slab_alpha: array<f32, TILE_SLABS>,
    // The narrowest GGX lobe of its receivers, in radians (PixelBrdf.width).
    slab_width: array<f32, TILE_SLABS>,
}

// Bounds on the GGX table's albedo means over its rows, (Ā, B̄) (src/math/brdf.rs
// `ALBEDO_MEAN_BOUNDS`, which a test checks against the table and this line). The pass binds
// no tables: with bind group 0 in its layout, lavapipe (Mesa, LLVM 15) crashed running it.
const CULL_ALBEDO_MEANS: vec2f = vec2f(0.96, 0.05);

// What bounds f(ω, o) cos θ_ω at the receiver of a pixel: its diffuse part's largest value,
// its GGX part's peak over ω, its larger roughness, and — `directed` — whether its GGX part
// falls off about the mirror direction of its view as cull_spec_falloff says (isotropic, and
// seen from in front: an anisotropic receiver takes its ASG lobe and the GGX LTC, which that
// falloff does not bound).
struct PixelBrdf {
    diffuse: f32,
    spec: f32,
    alpha_max: f32,
    mirror: vec3f,
    directed: bool,
    // About how wide its GGX lobe is: the warped SG's angular deviation 1/√λ = α √(2 n·o),
    // taken at n·o = ½ (at grazing views the lobe narrows in one direction only).
    width: f32,
}

// The mirror direction of the view about the normal at pixel p (receiver at x), and n·o in w.
fn cull_pixel_mirror(p: vec2i, x: vec3f) -> vec4f {
    let n = normalize(textureLoad(gbuffer_normal, p, 0).xyz);
    let o = normalize(frame.eye - x);
    let cos_o = dot(n, o);
    return vec4f(2.0 * cos_o * n - o, cos_o);
}

fn cull_pixel_brdf(p: vec2i, x: vec3f) -> PixelBrdf {
    let albedo_roughness = textureLoad(gbuffer_albedo, p, 0);
    let f0 = textureLoad(gbuffer_f0, p, 0);
    let mirror = cull_pixel_mirror(p, x);
    let cos_o = mirror.w;
    let n_o = max(cos_o, 0.05);
    // Across the tangent and along it (f0.w, surface.wgsl).
    let a = min(albedo_roughness.w, f0.w);
    let f = max(max(f0.r, f0.g), f0.b);
    // The coupled diffuse term ≤ albedo / (1 − Ē) / π (brdf_coupled.wgsl), Ē ≤ F0 Ā + F90 B̄
    // with Ā, B̄ the largest means of the GGX table's rows (CULL_ALBEDO_MEANS; this pass binds
    // no tables), and the chain's clamped-cosine SG peaks at 1.17 (sg.wgsl);
    // GGX·cos = D F G / (4 n·o) ≤ (1/(π α_x α_y)) · F90 / (4 n·o), n·o taken ≥ 0.05.
    let spec = select(0.0, max(f, brdf_f90(f0.rgb)) / (PI * a * a * 4.0 * n_o), f > 0.0);
    let mean = f0.rgb * CULL_ALBEDO_MEANS.x + vec3f(brdf_f90(f0.rgb) * CULL_ALBEDO_MEANS.y);
    let albedo = albedo_roughness.rgb / max(vec3f(1.0) - mean, vec3f(1e-3));
    let kd = max(max(albedo.r, albedo.g), albedo.b);
    let directed = albedo_roughness.w == f0.w && cos_o > 0.05;
    return PixelBrdf(1.17 * kd / PI, spec, max(albedo_roughness.w, f0.w), mirror.xyz, directed, a);
}

// How far the GGX·cos of an isotropic receiver of roughness at most alpha_max can be below
// its peak toward a direction at an angle from its view's mirror direction whose cosine is
// `cos_gap`, in the chain's two forms (src/math/brdf.rs `spec_falloff_bound`, which a test
// checks against both):
// - the true GGX: the half vector is at least half that angle from the normal (reflecting
//   the view about h moves the reflected direction at most twice as fast as h), and
//   D(θ_h) / D(0) ≤ 1 / (sin²θ_h / α² + cos²θ_h)², decreasing in θ_h and increasing in α;
// - its warped SG (sg_warp_ndf), of sharpness 1/(2α² n·o) ≥ 1/(2α²) about that direction.
fn cull_spec_falloff(cos_gap: f32, alpha_max: f32) -> f32 {
    let a2 = alpha_max * alpha_max;
    let s2 = 0.5 * (1.0 - cos_gap);
    let ggx = 1.0 / (s2 / a2 + 1.0 - s2);
    let sg = exp((cos_gap - 1.0) / (2.0 * a2));
    return max(ggx * ggx, sg);
}

// The largest sin² of the angle a box may subtend from every receiver for the chain to take
// what it sends through the refined receiver alone: a cone of half-angle δ has solid angle
// 2π(1 − cos δ) ≤ REFINED_FULL_SOLID_ANGLE.
const CULL_REFINED_SIN2: f32 = 1.0 - (1.0 - REFINED_FULL_SOLID_ANGLE / (2.0 * PI)) * (1.0 - REFINED_FULL_SOLID_ANGLE / (2.0 * PI));

// Largest BRDF·cos over slab k's receivers toward any point of a box (centre c, half extents
// e), as its diffuse and GGX parts. The directions from the slab to the box lie within
// δ = asin((|e| + r_k)/dist) of their axis (r_k the slab's half diagonal, dist between the
// centres), so at least angle(axis, mirror axis) − δ − β from every receiver's mirror
// direction (β the mirror cone's half-angle); that gap's cosine comes from the angles'
// sines and cosines. The falloff holds only for what the chain takes through the refined
// receiver, its SG lobe and GGX's rest: the box must look smaller to every receiver than
// REFINED_FULL_SOLID_ANGLE (an entry's polygon then does too; larger ones blend in the GGX
// LTC of polygon_light.wgsl).
fn cull_slab_brdf(b: TileBox, k: u32, c: vec3f, e: vec3f) -> vec2f {
    let mirror = b.slab_mirror[k];
    let r_slab = 0.5 * length(b.slab_hi[k] - b.slab_lo[k]);
    let r_box = length(e);
    let to = c - 0.5 * (b.slab_lo[k] + b.slab_hi[k]);
    let dist = length(to);
    var cos_gap = 1.0;
    if (mirror.w >= 0.0 && dist > r_slab + r_box) {
        // From any receiver the box is within asin(r_box / (dist − r_slab)) of its centre.
        let seen = r_box / (dist - r_slab);
        if (seen * seen <= CULL_REFINED_SIN2) {
            let sin_d = (r_slab + r_box) / dist;
            let cos_d = sqrt(max(1.0 - sin_d * sin_d, 0.0));
            let sin_b = sqrt(max(1.0 - mirror.w * mirror.w, 0.0));
            // ψ = δ + β, both within π/2.
            let cos_p = cos_d * mirror.w - sin_d * sin_b;
            let sin_p = sin_d * mirror.w + cos_d * sin_b;
            let cos_t = clamp(dot(to, mirror.xyz) / dist, -1.0, 1.0);
            if (cos_t < cos_p) {
                cos_gap = cos_t * cos_p + sqrt(max(1.0 - cos_t * cos_t, 0.0)) * sin_p;
            }
        }
    }
    return vec2f(b.slab_diffuse[k], b.slab_spec[k] * cull_spec_falloff(cos_gap, b.slab_alpha[k]));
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
        b.slab_diffuse[k] = 0.0;
        b.slab_spec[k] = 0.0;
        b.slab_mirror[k] = vec4f(0.0);
        b.slab_alpha[k] = 0.0;
        b.slab_width[k] = 3.0e38;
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
    // Slabs of equal ratio of distances. The second sweep fills them and sums each one's
    // mirror directions (w counts the receivers that do not fall off about theirs); the third
    // finds how far from that sum's axis they reach.
    let span = log(max(far, near * 1.0001) / max(near, 1e-30));
    for (var sweep = 0u; sweep < 2u; sweep++) {
        for (var y = y0; y < y1; y++) {
            for (var x = x0; x < x1; x++) {
                let p = vec2i(i32(x), i32(y));
                let g = textureLoad(gbuffer_position, p, 0);
                if (g.w < 0.0) {
                    continue;
                }
                let t = log(max(distance(g.xyz, frame.eye), near) / max(near, 1e-30)) / span;
                let k = min(u32(f32(TILE_SLABS) * t), TILE_SLABS - 1u);
                if (sweep == 0u) {
                    let f = cull_pixel_brdf(p, g.xyz);
                    b.slab_lo[k] = min(b.slab_lo[k], g.xyz);
                    b.slab_hi[k] = max(b.slab_hi[k], g.xyz);
                    b.slab_diffuse[k] = max(b.slab_diffuse[k], f.diffuse);
                    b.slab_spec[k] = max(b.slab_spec[k], f.spec);
                    b.slab_alpha[k] = max(b.slab_alpha[k], f.alpha_max);
                    b.slab_width[k] = min(b.slab_width[k], select(3.0e38, f.width, f.spec > 0.0));
                    b.slab_mirror[k] += select(vec4f(0.0, 0.0, 0.0, 1.0), vec4f(f.mirror, 0.0), f.directed);
                    b.brdf = max(b.brdf, f.diffuse + f.spec);
                } else {
                    // The cosine of the widest angle from the axis, kept (negated, below) in w.
                    let mirror = cull_pixel_mirror(p, g.xyz).xyz;
                    b.slab_mirror[k].w = max(b.slab_mirror[k].w, -dot(mirror, b.slab_mirror[k].xyz));
                }
            }
        }
        for (var k = 0u; k < TILE_SLABS; k++) {
            let m = b.slab_mirror[k];
            if (sweep == 0u) {
                // -2: none of its receivers has yet been compared with the axis.
                b.slab_mirror[k] = select(vec4f(normalize(m.xyz), -2.0), vec4f(0.0, 0.0, 1.0, 2.0), m.w > 0.0 || dot(m.xyz, m.xyz) < 1e-12);
            } else {
                // cos β, or -1: no falloff (as for β > π/2).
                b.slab_mirror[k].w = select(-m.w, -1.0, m.w > 0.0);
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

// What an entry can send the tile: its bound, the bound's GGX part alone (`spec`, the
// largest over the slabs) and the narrowest lobe among the receivers of that slab (`width`),
// a rough guess of what it sends (the estimate), its box's distance from the nearest slab
// (`near`, 3e38 when all are empty) and its radius.
struct Reach {
    bound: f32,
    spec: f32,
    width: f32,
    estimate: f32,
    near: f32,
    radius: f32,
}

// The Reach of an entry's box (centre c, half extents e) of power bound `power`: the bound
// is the max over the slabs of power / d² × their BRDF toward the box (cull_slab_brdf),
// CULL_KEEP where it touches one, and slabs `behind` says get nothing (bit k). The estimate
// is its power over the squared distance from the tile's centre (plus the two extents, the
// entry's as the radius `r`), which unlike the bound does not grow without limit for what is
// near, times the largest of those BRDFs.
fn cull_reach(b: TileBox, c: vec3f, e: vec3f, r: f32, power: f32, behind: u32) -> Reach {
    var reach = Reach(0.0, 0.0, 1.0, 0.0, 3.0e38, r);
    var brdf = 0.0;
    for (var k = 0u; k < TILE_SLABS; k++) {
        let d = cull_slab_gap(b, k, c, e);
        if (d < 0.0) {
            continue;
        }
        reach.near = min(reach.near, d);
        if ((behind & (1u << k)) != 0u) {
            continue;
        }
        let f = cull_slab_brdf(b, k, c, e);
        brdf = max(brdf, f.x + f.y);
        let spec = power / (d * d) * f.y;
        if (spec > reach.spec) {
            reach.spec = spec;
            reach.width = b.slab_width[k];
        }
        reach.bound = select(max(reach.bound, power / (d * d) * (f.x + f.y)), CULL_KEEP, d <= 0.0 || reach.bound >= CULL_KEEP);
    }
    let to = c - b.centre;
    reach.estimate = power / (dot(to, to) + r * r + dot(b.half, b.half)) * brdf;
    return reach;
}

// Reach of entry e. A triangle's box is the sphere about its centroid through its farthest
// vertex (taken as a cube of that radius), and its bound is at most 2π × its peak × the
// tile's BRDF (Ω ≤ 2π). A cluster's is its power bound over the squared distance between the
// boxes. Slabs wholly behind the entry get nothing, exactly: behind a triangle's plane, or
// behind every triangle of a cluster (its cone of normals, Cluster.facing: a floor's cluster
// lights nothing on the floor, nor can it touch the floor's tiles). (One call of cull_reach
// and one test of the slabs for both: lavapipe's compiler inlines every call, and the cut
// took minutes to compile with one per kind and call site.)
fn cull_entry_reach(e: u32, b: TileBox) -> Reach {
    let n = frame.reflector_count;
    var c: vec3f;
    var ext: vec3f;
    var r: f32;
    var power: f32;
    var peak = 3.0e38;
    // The plane every front lies above (normal, offset) and how far the normals may stray
    // from it: a point p is behind them all where normal·p − offset + slack |p − v| ≤ 0 for
    // every vertex v (src/render/hierarchy.rs `normal_cone`).
    var normal: vec3f;
    var offset: f32;
    var slack = 0.0;
    if (e >= n) {
        let cl = clusters[e - n];
        c = 0.5 * (cl.lo.xyz + cl.hi.xyz);
        ext = 0.5 * (cl.hi.xyz - cl.lo.xyz);
        r = length(ext);
        power = radiance[e].diffuse.w;
        normal = cl.facing.xyz;
        offset = cl.hi.w;
        slack = cl.facing.w;
    } else {
        let tri = reflectors[e];
        c = (tri.v0.xyz + tri.v1.xyz + tri.v2.xyz) / 3.0;
        ext = vec3f(sqrt(max(max(dot(tri.v0.xyz - c, tri.v0.xyz - c), dot(tri.v1.xyz - c, tri.v1.xyz - c)), dot(tri.v2.xyz - c, tri.v2.xyz - c))));
        r = length(tri.v0.xyz - c);
        peak = radiance_peak(radiance[e]);
        power = peak * tri.normal_area.w;
        normal = tri.normal_area.xyz;
        offset = dot(normal, tri.v0.xyz);
    }
    var behind = 0u;
    for (var k = 0u; k < TILE_SLABS; k++) {
        let centre = 0.5 * (b.slab_lo[k] + b.slab_hi[k]);
        let half = 0.5 * (b.slab_hi[k] - b.slab_lo[k]);
        let stray = slack * (length(centre - c) + length(half) + r);
        if (dot(normal, centre) + dot(abs(normal), half) - offset + stray <= 1e-4) {
            behind |= 1u << k;
        }
    }
    var reach = cull_reach(b, c, ext, r, power, behind);
    if (reach.bound < CULL_KEEP) {
        reach.bound = min(reach.bound, 2.0 * PI * peak * b.brdf);
    }
    return reach;
}

// The clusters of the cut, largest estimated error (heap_key) on top, with their bounds and
// estimates.
var<private> heap_key: array<f32, CUT_HEAP>;
var<private> heap_entry: array<u32, CUT_HEAP>;
var<private> heap_bound: array<f32, CUT_HEAP>;
var<private> heap_estimate: array<f32, CUT_HEAP>;
var<private> heap_size: u32;

fn heap_set(i: u32, key: f32, entry: u32, bound: f32, estimate: f32) {
    heap_key[i] = key;
    heap_entry[i] = entry;
    heap_bound[i] = bound;
    heap_estimate[i] = estimate;
}

fn heap_copy(to: u32, source: u32) {
    heap_set(to, heap_key[source], heap_entry[source], heap_bound[source], heap_estimate[source]);
}

fn heap_push(key: f32, entry: u32, bound: f32, estimate: f32) {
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
    heap_set(i, key, entry, bound, estimate);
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
    let reach = cull_entry_reach(e, b);
    let bound = reach.bound;
    if (bound <= 0.0) {
        return;
    }
    let finite = bound < CULL_KEEP;
    (*cut).estimate += reach.estimate;
    if (e >= frame.reflector_count) {
        // How far the representative may be from its triangles, relative to the bound: the
        // angle its box subtends from the tile's pixels, its half diagonal over the distance
        // between the boxes, at most 1 (the far-field error of a representative falls with
        // that angle), or how far its merged lobes may be off. A glossy receiver resolves
        // what is wider than its lobe: toward it the angle counts in lobe widths.
        let spread = min(1.0, reach.radius / max(reach.near, 1e-30));
        let inexact = max(spread, cluster_lobe_divergence(radiance[e]));
        let resolved = max(inexact, min(spread / max(reach.width, 1e-4), 1.0));
        let key = max(bound - reach.spec, 0.0) * inexact * inexact + min(reach.spec, bound) * resolved * resolved;
        heap_push(select(bound, key, finite), e, bound, reach.estimate);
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

// Eight tiles a workgroup, not 64: lavapipe runs each workgroup on one thread, and a small
// frame has few tiles (48 at 64×48), which 64 a workgroup put on one core. Set while the
// cut's BRDF bound was new; not measured apart from it. On a GPU the pass is short either way.
@compute @workgroup_size(8)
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
    // The entries to add: first the root, cluster 0 or the only triangle; then the children
    // of each cluster opened. (One call of cut_add, as of cull_reach.)
    var adding = vec2u(select(0u, n, n >= 2u), 0u);
    var adding_count = 1u;
    var opened = 0u;
    loop {
        for (var j = 0u; j < adding_count; j++) {
            cut_add(&cut, adding[j], b);
        }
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
        cut.estimate = max(cut.estimate - heap_estimate[0], 0.0);
        if (top >= CULL_KEEP) {
            cut.unbounded--;
        }
        heap_pop();
        opened++;
        adding = clusters[e - n].children.xy;
        adding_count = 2u;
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
