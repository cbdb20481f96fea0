// #import consts
// #import polygon
// #import ltc
//
// Clamped-cosine integrals under the anisotropic LTC M = diag(a_x, a_y, 1) in a lobe's frame,
// u = (1/a_x², 1/a_y²), and their Taylor series along a line of such LTCs,
// u(t) = u0 + du t. Mirrors src/math/ltc.rs (AnisoLine, edge_series_aniso,
// clipped_series_aniso), where the formulas are derived. For an edge a -> b with c = a x b:
// S = c.x² u.y + c.y² u.x + c.z² u.x u.y (quadratic in t), X = a.x b.x u.x + a.y b.y u.y + a.z b.z
// (linear), and the term is √(u.x u.y) · atan2(√S, X) c.z / √S, whose first factor is the
// same for every edge.

struct AnisoLine {
    u0: vec2f,
    du: vec2f,
}

// The single LTC u's edge term, without the normalisation √(u.x u.y).
fn asg_ltc_edge(a: vec3f, b: vec3f, u: vec2f) -> f32 {
    let c = cross(a, b);
    let s0 = c.x * c.x * u.y + c.y * c.y * u.x + c.z * c.z * u.x * u.y;
    if (!(s0 > 0.0)) {
        return 0.0;
    }
    let x0 = a.x * b.x * u.x + a.y * b.y * u.y + a.z * b.z;
    let r = inverseSqrt(s0);
    return atan2(s0 * r, x0) * c.z * r;
}

// E(P; u): the normalised anisotropic LTC lobe integrated over a clipped (upper) polygon.
fn asg_ltc_integral(p: ptr<function, Polygon>, u: vec2f) -> f32 {
    var sum = 0.0;
    let n = (*p).n;
    for (var i = 0u; i < n; i++) {
        sum += asg_ltc_edge((*p).v[i], (*p).v[(i + 1u) % n], u);
    }
    return sum * sqrt(u.x * u.y) * INV_TWO_PI;
}

// One edge's atan2(√S, X) c.z / √S along the line, in powers of t.
fn asg_ltc_edge_series(a: vec3f, b: vec3f, line: AnisoLine) -> Series5 {
    let c = cross(a, b);
    let c2 = c * c;
    let u0 = line.u0;
    let du = line.du;
    var s = vec3f(
        c2.x * u0.y + c2.y * u0.x + c2.z * u0.x * u0.y,
        c2.x * du.y + c2.y * du.x + c2.z * (u0.x * du.y + u0.y * du.x),
        c2.z * du.x * du.y,
    );
    let live = s.x > 0.0;
    if (!live) {
        s = vec3f(1.0, 0.0, 0.0);
    }
    let pxy = vec2f(a.x * b.x, a.y * b.y);
    let x = vec2f(dot(pxy, u0) + a.z * b.z, dot(pxy, du));
    // dθ/dt = (X S' − 2 S X') / (2 √S (X² + S)), a linear numerator.
    let l = vec2f(0.5 * (x.x * s.y - 2.0 * s.x * x.y), 0.5 * (2.0 * x.x * s.z - x.y * s.y));
    let m = ltc_theta_over_root_s(s, x, l);
    let scale = select(0.0, c.z, live);
    return Series5(scale * m.lo, scale * m.hi);
}

// The series of the lobes' normalisation √(u.x(t) u.y(t)).
fn asg_ltc_normalisation(line: AnisoLine) -> Series5 {
    let p = vec3f(
        line.u0.x * line.u0.y,
        line.u0.x * line.du.y + line.u0.y * line.du.x,
        line.du.x * line.du.y,
    );
    return ltc_series_mul(Series5(vec4f(p, 0.0), 0.0), ltc_inv_sqrt_quadratic(p));
}

// The Taylor series along the line of the LTC integral over a clipped (upper) polygon.
fn asg_ltc_series(p: ptr<function, Polygon>, line: AnisoLine) -> Series5 {
    var sum = Series5(vec4f(0.0), 0.0);
    let n = (*p).n;
    for (var i = 0u; i < n; i++) {
        let e = asg_ltc_edge_series((*p).v[i], (*p).v[(i + 1u) % n], line);
        sum.lo += e.lo;
        sum.hi += e.hi;
    }
    let e = ltc_series_mul(asg_ltc_normalisation(line), sum);
    return Series5(e.lo * INV_TWO_PI, e.hi * INV_TWO_PI);
}
