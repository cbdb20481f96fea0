// Glossy receiver lit by a uniform polygon (a diffuse reflector triangle): the GGX BRDF
// integrated over the polygon through a fitted LTC (Heitz et al. 2016). Mirrors
// src/math/ggx_ltc.rs, where the table and the steps are documented; the table is packed by
// src/gpu/ggx_table.rs. Uses polygon.wgsl (with frame.wgsl) and ltc.wgsl. The entry module
// declares `const GGX_TABLE_GROUP: u32` and `const GGX_TABLE_BINDING: u32`.
//
// Layout: header = (√α_min, alpha_count, view_count, 0); cell k = i · view_count + j (row i
// of √α, column j of v = √(1 − cos θ_o)) has two vec4 rows:
//   rows[2k]     = (m00, m02, m20, m22) of M⁻¹ (m11 = 1), in the frame where o is in the xz-plane
//   rows[2k + 1] = (n1 / u, n2 / u, n1, 0)

const GGX_TABLE_MAX_CELLS: u32 = 1024u;

struct GgxTable {
    header: vec4f,
    rows: array<vec4f, 2048>,
}

@group(GGX_TABLE_GROUP) @binding(GGX_TABLE_BINDING) var<uniform> ggx_table: GgxTable;

struct GgxLtc {
    // (m00, m02, m20, m22) of M⁻¹
    minv: vec4f,
    // (n1 / u, n2 / u, n1, 0)
    scale: vec4f,
}

// Bilinear in (√α, v), clamped to the grid (src/math/ggx_ltc.rs::GgxTable::locate).
fn ggx_table_lookup(alpha: f32, cos_o: f32) -> GgxLtc {
    let h = ggx_table.header;
    let last_a = h.y - 1.0;
    let last_v = h.z - 1.0;
    let x = clamp((sqrt(max(alpha, 0.0)) - h.x) / (1.0 - h.x) * last_a, 0.0, last_a);
    let y = clamp(sqrt(1.0 - clamp(cos_o, 0.0, 1.0)) * h.z, 0.0, last_v);
    let i = min(u32(floor(x)), u32(last_a) - 1u);
    let j = min(u32(floor(y)), u32(last_v) - 1u);
    let fx = x - f32(i);
    let fy = y - f32(j);
    let k00 = 2u * (i * u32(h.z) + j);
    let k10 = k00 + 2u * u32(h.z);
    let w = vec4f((1.0 - fx) * (1.0 - fy), (1.0 - fx) * fy, fx * (1.0 - fy), fx * fy);
    var out: GgxLtc;
    out.minv = w.x * ggx_table.rows[k00] + w.y * ggx_table.rows[k00 + 2u] + w.z * ggx_table.rows[k10]
        + w.w * ggx_table.rows[k10 + 2u];
    out.scale = w.x * ggx_table.rows[k00 + 1u] + w.y * ggx_table.rows[k00 + 3u] + w.z * ggx_table.rows[k10 + 1u]
        + w.w * ggx_table.rows[k10 + 3u];
    return out;
}

// ∫_P f_spec F cos dω (RGB) for GGX roughness `alpha` and Schlick `f0` (F90 = saturate(50 ·
// mean F0), as brdf_schlick). `p`: the polygon's points relative to the shading point in the
// receiver's frame (z = normal), any distance, either winding, NOT necessarily clipped (the
// part below the receiver's horizon is clipped here); `*p` is not modified. `o_local`: the
// view direction in the same frame, any azimuth; zero for o_local.z <= 0.
// Needs MAX_CLIP_VERTS >= n + 2 (a convex polygon gains one vertex per clip).
fn ggx_ltc_integral(p: ptr<function, Polygon>, o_local: vec3f, alpha: f32, f0: vec3f) -> vec3f {
    let cos_o = o_local.z / max(length(o_local), 1e-30);
    // Unit directions, counter-clockwise (n = 0 for a polygon seen edge-on).
    var poly = polygon_local(p, vec3f(0.0, 0.0, 1.0));
    // Rotate about z so that o lies in the xz-plane with o.x >= 0: the table's frame.
    let r = length(o_local.xy);
    let cs = select(vec2f(1.0, 0.0), o_local.xy / r, r > 0.0);
    for (var i = 0u; i < poly.n; i++) {
        let v = poly.v[i];
        poly.v[i] = vec3f(cs.x * v.x + cs.y * v.y, cs.x * v.y - cs.y * v.x, v.z);
    }
    // The receiver's hemisphere, then M⁻¹, then the LTC lobe's own horizon.
    var upper = polygon_clip(&poly, true);
    let t = ggx_table_lookup(alpha, cos_o);
    for (var i = 0u; i < upper.n; i++) {
        let v = upper.v[i];
        upper.v[i] = vec3f(t.minv.x * v.x + t.minv.y * v.z, v.y, t.minv.z * v.x + t.minv.w * v.z);
    }
    var lobe = polygon_clip(&upper, true);
    let e = ltc_integral(&lobe, 1.0);
    let f90 = clamp(50.0 * (f0.r + f0.g + f0.b) / 3.0, 0.0, 1.0);
    let scale = f0 * (t.scale.x - t.scale.y) + vec3f(f90 * t.scale.y);
    return select(vec3f(0.0), scale * e, cos_o > 0.0);
}
