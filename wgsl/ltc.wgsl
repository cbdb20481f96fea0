// #import consts
// #import polygon
//
// Clamped-cosine integrals under M = diag(a, a, 1), u = 1/a², and their Taylor series in u.
// Mirrors src/math/ltc.rs, where the formulas are derived. For an edge a -> b with
// c = a x b, h² = c.x² + c.y²:  S(u) = h² u + c.z² u²,  X(u) = (a.x b.x + a.y b.y) u + a.z b.z,
// and the edge term is atan2(√S, X) c.z u / √S.

fn ltc_edge(a: vec3f, b: vec3f, u: f32) -> f32 {
    let c = cross(a, b);
    let s0 = (c.x * c.x + c.y * c.y) * u + c.z * c.z * u * u;
    if (!(s0 > 0.0)) {
        return 0.0;
    }
    let x0 = (a.x * b.x + a.y * b.y) * u + a.z * b.z;
    let r = inverseSqrt(s0);
    return atan2(s0 * r, x0) * c.z * u * r;
}

// E(P; u): the normalised LTC lobe integrated over a clipped (upper) polygon.
fn ltc_integral(p: ptr<function, Polygon>, u: f32) -> f32 {
    var sum = 0.0;
    let n = (*p).n;
    for (var i = 0u; i < n; i++) {
        sum += ltc_edge((*p).v[i], (*p).v[(i + 1u) % n], u);
    }
    return sum * INV_TWO_PI;
}

// Five Taylor coefficients: t^0..t^3 in `lo`, t^4 in `hi`. Held in registers, not arrays,
// and the recurrences below unrolled by hand: no local memory, no loop iterations (which
// lavapipe caps per invocation).
struct Series5 {
    lo: vec4f,
    hi: f32,
}

// Truncated product of two series.
fn ltc_series_mul(a: Series5, b: Series5) -> Series5 {
    let x = a.lo;
    let y = b.lo;
    return Series5(
        vec4f(
            x.x * y.x,
            x.x * y.y + x.y * y.x,
            x.x * y.z + x.y * y.y + x.z * y.x,
            x.x * y.w + x.y * y.z + x.z * y.y + x.w * y.x,
        ),
        x.x * b.hi + x.y * y.w + x.z * y.z + x.w * y.y + a.hi * y.x,
    );
}

// The series of S^(-1/2) for S = s.x + s.y t + s.z t² (s.x > 0), by
// k s0 r_k = (1/2 - k) s1 r_{k-1} + (1 - k) s2 r_{k-2} (src/math/jet.rs::inv_sqrt_quadratic).
fn ltc_inv_sqrt_quadratic(s: vec3f) -> Series5 {
    let i0 = 1.0 / s.x;
    let r0 = sqrt(i0);
    let r1 = -0.5 * s.y * r0 * i0;
    let r2 = (-1.5 * s.y * r1 - s.z * r0) * i0 * 0.5;
    let r3 = (-2.5 * s.y * r2 - 2.0 * s.z * r1) * i0 / 3.0;
    let r4 = (-3.5 * s.y * r3 - 3.0 * s.z * r2) * i0 * 0.25;
    return Series5(vec4f(r0, r1, r2, r3), r4);
}

// The series of atan2(√S, X) / √S for S = s.x + s.y t + s.z t² (s.x > 0) and X = x.x + x.y t,
// given dθ/dt · √S (X² + S) = l.x + l.y t (src/math/ltc.rs::theta_over_root_s): r = S^(-1/2),
// w = 1/(X² + S), dθ/dt = L w r.
fn ltc_theta_over_root_s(s: vec3f, x: vec2f, l: vec2f) -> Series5 {
    let r = ltc_inv_sqrt_quadratic(s);
    let qq = vec3f(x.x * x.x + s.x, 2.0 * x.x * x.y + s.y, x.y * x.y + s.z);
    let j0 = 1.0 / qq.x;
    let w0 = j0;
    let w1 = -qq.y * w0 * j0;
    let w2 = (-qq.y * w1 - qq.z * w0) * j0;
    let w3 = (-qq.y * w2 - qq.z * w1) * j0;
    let lw = Series5(vec4f(l.x * w0, l.x * w1 + l.y * w0, l.x * w2 + l.y * w1, l.x * w3 + l.y * w2), 0.0);
    let d = ltc_series_mul(lw, r);
    let theta = Series5(vec4f(atan2(s.x * r.lo.x, x.x), d.lo.x, d.lo.y * 0.5, d.lo.z / 3.0), d.lo.w * 0.25);
    return ltc_series_mul(theta, r);
}

// Taylor coefficients in t of the edge term at u = u0 (1 + t) (src/math/ltc.rs::edge_series):
// in τ = 1 + t, S = h² u0 τ + c.z² u0² τ², X = p u0 τ + q, L = (q h² u0 + (2 q c.z² - p h²) u0² τ) / 2,
// and the term is c.z u0 τ · atan2(√S, X) / √S.
fn ltc_edge_series(a: vec3f, b: vec3f, u0: f32) -> Series5 {
    let c = cross(a, b);
    let h2 = c.x * c.x + c.y * c.y;
    let cz2 = c.z * c.z;
    let p = a.x * b.x + a.y * b.y;
    let q = a.z * b.z;
    var s = vec3f(h2 * u0 + cz2 * u0 * u0, h2 * u0 + 2.0 * cz2 * u0 * u0, cz2 * u0 * u0);
    // A zero-length edge contributes nothing (computed without an early return).
    let live = s.x > 0.0;
    if (!live) {
        s = vec3f(1.0, 0.0, 0.0);
    }
    let x = vec2f(p * u0 + q, p * u0);
    let l1 = (2.0 * q * cz2 - p * h2) * u0 * 0.5;
    let m = ltc_theta_over_root_s(s, x, vec2f(u0 * (q * h2 * 0.5 + l1), u0 * l1));
    let scale = select(0.0, c.z * u0, live);
    return Series5(scale * (m.lo + vec4f(0.0, m.lo.xyz)), scale * (m.hi + m.lo.w));
}

fn ltc_series(p: ptr<function, Polygon>, u0: f32) -> Series5 {
    var sum = Series5(vec4f(0.0), 0.0);
    let n = (*p).n;
    for (var i = 0u; i < n; i++) {
        let e = ltc_edge_series((*p).v[i], (*p).v[(i + 1u) % n], u0);
        sum.lo += e.lo;
        sum.hi += e.hi;
    }
    return Series5(sum.lo * INV_TWO_PI, sum.hi * INV_TWO_PI);
}
