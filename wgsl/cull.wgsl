// #import bindings/scene
// #import bindings/derived
// #import brdf
// #import consts
//
// Per-tile culling of reflector triangles (one invocation per 16×16-pixel tile, so that
// each list comes out in triangle order and frames are reproducible). For every triangle
// a bound B on what it can add to any pixel of the tile — its peak outgoing radiance ×
// its largest solid angle from the tile's box × the tile's largest receiver BRDF·cos — is
// binned by log2 B; the smallest bins whose bounds sum to at most ε · Σ B are dropped (and
// more if the list would overflow), and the rest are listed for the receiver pass
// (receiver.wgsl). Triangles with the whole tile behind
// their plane are dropped outright; triangles touching the tile are always kept.
// On lavapipe, whose invocations stop looping after 65535 iterations in all, this pass
// handles up to about 32000 reflector triangles.

// Per tile: how many entries its list holds, and the lists, `frame.tile_capacity` apiece.
@group(3) @binding(0) var<storage, read_write> tile_counts: array<u32>;
@group(3) @binding(1) var<storage, read_write> tile_lists: array<u32>;

const CULL_BINS: u32 = 128u;
const CULL_KEEP: f32 = 3.0e38; // "always keep"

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
            // Lambert ≤ albedo/π; GGX·cos = D F G / (4 n·o) ≤ (1/(πα²)) · F90 / (4 n·o).
            let spec = select(0.0, max(f, brdf_f90(f0)) / (PI * a * a * 4.0 * n_o), f > 0.0);
            let kd = max(max(albedo_roughness.r, albedo_roughness.g), albedo_roughness.b);
            brdf = max(brdf, kd / PI + spec);
        }
    }
    return TileBox(0.5 * (lo + hi), 0.5 * (hi - lo), brdf, brdf == 0.0 && lo.x > hi.x);
}

fn cull_bound(t: u32, b: TileBox) -> f32 {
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
    // Unused lobes are zero, so all MAX_LIGHTS = 4 are summed, without a loop: lavapipe caps
    // the loop iterations of an invocation at 65535 in total, and the triangle loops below
    // already take 2 per triangle.
    let rad = radiance[t];
    let peak = rad.diffuse.rgb + rad.lobes[0].amplitude.rgb + rad.lobes[1].amplitude.rgb + rad.lobes[2].amplitude.rgb
        + rad.lobes[3].amplitude.rgb;
    let omega = min(2.0 * PI, tri.normal_area.w / (d * d));
    return max(peak.r, max(peak.g, peak.b)) * omega * b.brdf;
}

fn cull_bin(bound: f32) -> u32 {
    return u32(clamp(floor(log2(max(bound, 1e-30))) + 64.0, 0.0, f32(CULL_BINS - 1u)));
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let tiles_x = frame.tiles_across;
    let tiles_y = (u32(frame.size.y) + CULL_TILE - 1u) / CULL_TILE;
    let tile = id.x;
    if (tile >= tiles_x * tiles_y) {
        return;
    }
    let capacity = frame.tile_capacity;
    let b = cull_tile_box(vec2u(tile % tiles_x, tile / tiles_x));
    if (b.empty) {
        tile_counts[tile] = 0u;
        return;
    }
    let n = frame.reflector_count;
    var sums: array<f32, CULL_BINS>;
    var counts: array<u32, CULL_BINS>;
    var always = 0u;
    var total = 0.0;
    for (var t = 0u; t < n; t++) {
        let bound = cull_bound(t, b);
        if (bound >= CULL_KEEP) {
            always++;
        } else if (bound > 0.0) {
            let k = cull_bin(bound);
            sums[k] += bound;
            counts[k]++;
            total += bound;
        }
    }
    // Drop the smallest bins within the budget ε · Σ B, then more while the list overflows.
    var first = 0u;
    var dropped = 0.0;
    var kept = always;
    for (var k = 0u; k < CULL_BINS; k++) {
        kept += counts[k];
    }
    loop {
        if (first >= CULL_BINS) {
            break;
        }
        let within_budget = dropped + sums[first] <= frame.cull_epsilon * total;
        if (!within_budget && kept <= capacity) {
            break;
        }
        dropped += sums[first];
        kept -= counts[first];
        first++;
    }
    var written = 0u;
    for (var t = 0u; t < n; t++) {
        let bound = cull_bound(t, b);
        let keep = bound >= CULL_KEEP || (bound > 0.0 && cull_bin(bound) >= first);
        if (keep && written < capacity) {
            tile_lists[tile * capacity + written] = t;
            written++;
        }
    }
    tile_counts[tile] = written;
}
