// One-bounce interreflection at a receiver point: the SG chain of DESIGN.md §2, summed over
// the reflector triangles. Uses the entry's `frame`, `reflectors` and `radiance`, and its
// `const SG_METHOD: u32` (0 = ltc, the paper; 1 = taylor; 2 = exact).
//
// Per triangle T, the polygon T subtends is clipped to the receiver's hemisphere, then:
// - T's diffuse radiance L_d is a uniform polygonal light: for the diffuse receiver, the
//   exact Lambert form factor; for the glossy receiver, the GGX BRDF through its fitted LTC
//   (Heitz et al. 2016, wgsl/ggx_ltc.wgsl) — no SG on this path;
// - T's glossy radiance, one SG per light, times the receiver's lobe: for the diffuse
//   receiver the clamped-cosine SG, for the glossy one the warped GGX lobe, whose smooth
//   factor F G / (4 n·o) is taken at the lobe's axis. Each product is one SG, integrated
//   over T by the chosen method.

fn ir_sg_integral(lobe: Sg, poly: ptr<function, Polygon>) -> f32 {
    if (lobe.amplitude <= 0.0) {
        return 0.0;
    }
    var i: f32;
    switch (SG_METHOD) {
        case 0u: {
            i = sg_integral_ltc(lobe.sharpness, lobe.axis, poly);
        }
        case 1u: {
            i = sg_integral_taylor(lobe.sharpness, lobe.axis, poly);
        }
        default: {
            i = sg_integral_exact(lobe.sharpness, lobe.axis, poly);
        }
    }
    return lobe.amplitude * i;
}

// What the chain needs of the receiver point, computed once per pixel: its BRDF lobes in
// its local frame (z = n).
struct Receiver {
    x: vec3f,
    n: vec3f,
    o_local: vec3f,
    albedo: vec3f,
    f0: vec3f,
    alpha: f32,
    glossy: bool,
    spec_lobe: Sg,
    spec_h: vec3f,
    cos_lobe: Sg,
}

fn ir_receiver(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha: f32) -> Receiver {
    let n_o = max(dot(n, o), 1e-4);
    let o_local = frame_to_local(o, n);
    let up = vec3f(0.0, 0.0, 1.0);
    let spec_lobe = sg_warp_ndf(sg_ggx_ndf(up, alpha), o_local);
    let n_l = max(spec_lobe.axis.z, 1e-4);
    let h = normalize(spec_lobe.axis + o_local);
    let spec_h = brdf_schlick(f0, dot(h, o_local)) * (brdf_smith_g2(n_l, n_o, alpha) / (4.0 * n_o));
    let glossy = max(f0.r, max(f0.g, f0.b)) > 0.0;
    return Receiver(x, n, o_local, albedo, f0, alpha, glossy, spec_lobe, spec_h, sg_clamped_cosine(up));
}

// Radiance reflector triangle t sends to the receiver toward the viewer.
fn ir_triangle(r: Receiver, t: u32) -> vec3f {
    let tri = reflectors[t];
    let x = r.x;
    let n = r.n;
    // A reflector lights only its front side, and never its own plane.
    if (dot(tri.normal_area.xyz, x - tri.v0.xyz) <= 1e-4) {
        return vec3f(0.0);
    }
    // x is in front of T, where T's counter-clockwise vertices look clockwise: listed in
    // reverse they wind counter-clockwise seen from outside the sphere around x.
    var p: Polygon;
    p.n = 3u;
    p.v[0] = frame_to_local(tri.v0.xyz - x, n);
    p.v[1] = frame_to_local(tri.v2.xyz - x, n);
    p.v[2] = frame_to_local(tri.v1.xyz - x, n);
    var q = polygon_clip(&p, true);
    if (q.n < 3u) {
        return vec3f(0.0);
    }
    let rad = radiance[t];
    // Diffuse part of T: exact form factor for the Lambert receiver, the GGX LTC for the
    // glossy one.
    var c = r.albedo * rad.diffuse.rgb * ltc_integral(&q, 1.0);
    if (r.glossy) {
        c += rad.diffuse.rgb * ggx_ltc_integral(&q, r.o_local, r.alpha, r.f0);
    }
    // Glossy part of T: light arriving along ω left T along -ω.
    for (var l = 0u; l < frame.counts.x; l++) {
        let lobe = rad.lobes[l];
        let amp = lobe.amplitude.rgb;
        if (max(amp.r, max(amp.g, amp.b)) <= 0.0) {
            continue;
        }
        let incoming = Sg(-frame_to_local(lobe.axis_sharpness.xyz, n), lobe.axis_sharpness.w, 1.0);
        c += amp * r.albedo * (ir_sg_integral(sg_product(incoming, r.cos_lobe), &q) / BRDF_PI);
        if (r.glossy) {
            c += amp * r.spec_h * ir_sg_integral(sg_product(incoming, r.spec_lobe), &q);
        }
    }
    return c;
}

// Indirect radiance toward `o` at x (normal n) from reflector triangles [first, last).
fn ir_indirect(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha: f32, first: u32, last: u32) -> vec3f {
    let r = ir_receiver(x, n, o, albedo, f0, alpha);
    var sum = vec3f(0.0);
    for (var t = first; t < min(last, frame.counts.y); t++) {
        sum += ir_triangle(r, t);
    }
    return sum;
}

// The same over entries [first, last) of the list wgsl/cull.wgsl kept for the pixel's tile
// (the entry declares `tile_counts` and `tile_lists`; frame.cull = (on, ε, tiles per row,
// list capacity)).
fn ir_indirect_culled(x: vec3f, n: vec3f, o: vec3f, albedo: vec3f, f0: vec3f, alpha: f32, pixel: vec2u, first: u32, last: u32) -> vec3f {
    let tile = (pixel.y / CULL_TILE) * u32(frame.cull.z) + pixel.x / CULL_TILE;
    let capacity = u32(frame.cull.w);
    let count = min(min(tile_counts[tile], capacity), last);
    if (first >= count) {
        return vec3f(0.0);
    }
    let r = ir_receiver(x, n, o, albedo, f0, alpha);
    var sum = vec3f(0.0);
    for (var i = first; i < count; i++) {
        sum += ir_triangle(r, tile_lists[tile * capacity + i]);
    }
    return sum;
}
