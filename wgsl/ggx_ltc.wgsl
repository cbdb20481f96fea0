// #import polygon
// #import ltc
// #import brdf
// #import ggx_table
//
// Glossy receiver lit by a uniform polygon (a diffuse reflector triangle): the GGX BRDF
// integrated over the polygon through a fitted LTC (Heitz et al. 2016). Mirrors
// src/math/ggx_ltc.rs, where the steps are documented.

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
    let scale = f0 * (t.scale.x - t.scale.y) + vec3f(brdf_f90(f0) * t.scale.y);
    return select(vec3f(0.0), scale * e, cos_o > 0.0);
}
