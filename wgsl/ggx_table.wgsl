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

// Bilinear in (√α, v), clamped to the grid (`GgxTable::locate` in src/math/ggx_table.rs).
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
