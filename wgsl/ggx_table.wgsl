// #import bindings/tables
//
// The GGX LTC lookup: the fitted table interpolated bilinearly in (√α, √(1 − cos θ_o)).
// Mirrors src/math/ggx_table.rs; packed by src/gpu/ggx_table.rs (layout in
// bindings/tables.wgsl).

struct GgxLtc {
    // (m00, m02, m20, m22) of M⁻¹
    minv: vec4f,
    // (n1 / u, n2 / u, n1, 0)
    scale: vec4f,
}

// Where (α, cos θ_o) falls: the first row of the cell's corner (i, j) and of (i + 1, j),
// and the bilinear weights of its corners (i, j), (i, j + 1), (i + 1, j), (i + 1, j + 1).
struct GgxTableCell {
    k00: u32,
    k10: u32,
    w: vec4f,
    // Row i and the weight fx of row i + 1 (the albedo means are linear in it).
    i: u32,
    fx: f32,
}

// Bilinear in (√α, v), clamped to the grid (`GgxTable::locate` in src/math/ggx_table.rs).
fn ggx_table_locate(alpha: f32, cos_o: f32) -> GgxTableCell {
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
    let w = vec4f((1.0 - fx) * (1.0 - fy), (1.0 - fx) * fy, fx * (1.0 - fy), fx * fy);
    return GgxTableCell(k00, k00 + 2u * u32(h.z), w, i, fx);
}

fn ggx_table_lookup(alpha: f32, cos_o: f32) -> GgxLtc {
    let c = ggx_table_locate(alpha, cos_o);
    let w = c.w;
    var out: GgxLtc;
    out.minv = w.x * ggx_table.rows[c.k00] + w.y * ggx_table.rows[c.k00 + 2u] + w.z * ggx_table.rows[c.k10]
        + w.w * ggx_table.rows[c.k10 + 2u];
    out.scale = w.x * ggx_table.rows[c.k00 + 1u] + w.y * ggx_table.rows[c.k00 + 3u]
        + w.z * ggx_table.rows[c.k10 + 1u] + w.w * ggx_table.rows[c.k10 + 3u];
    return out;
}

// The GGX lobe's directional albedo split by Schlick's Fresnel, (n1 − n2, n2): the albedo
// is F0 (n1 − n2) + F90 n2 (`GgxTable::albedo`).
fn ggx_table_albedo(alpha: f32, cos_o: f32) -> vec2f {
    let c = ggx_table_locate(alpha, cos_o);
    let w = c.w;
    let s = w.x * ggx_table.rows[c.k00 + 1u].zw + w.y * ggx_table.rows[c.k00 + 3u].zw
        + w.z * ggx_table.rows[c.k10 + 1u].zw + w.w * ggx_table.rows[c.k10 + 3u].zw;
    return vec2f(s.x - s.y, s.y);
}

// The cosine-weighted hemispherical mean of ggx_table_albedo (`GgxTable::albedo_average`).
fn ggx_table_albedo_mean(alpha: f32) -> vec2f {
    let c = ggx_table_locate(alpha, 1.0);
    return mix(ggx_table.albedo_means[c.i].xy, ggx_table.albedo_means[c.i + 1u].xy, c.fx);
}
