// #import polygon
//
// The SG integral over a spherical polygon by its boundary integrals (src/math/exact.rs):
// the upper clipped polygon against F(z)/ρ², the lower against G(z)/ρ², each edge a great
// arc parametrised from the point of its circle nearest the lobe axis, so that
// z(τ) = √(1 - n_z²) cos τ and ρ²(τ) = n_z² + (1 - n_z²) sin² τ. Where Rust adapts, this
// uses fixed Gauss–Legendre rules: upper arcs in s with τ = σ sinh s (σ the width of the
// peak at τ = 0, split there), lower arcs (smooth, and negligible once λ is large) in τ.

// The 16-point Gauss–Legendre rule on [-1, 1]: nodes ±x_i, weights w_i, i = 0..7, applied
// unrolled rather than in a loop (lavapipe caps the loop iterations of an invocation).
const EXACT_GL_X0: vec4f = vec4f(0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438);
const EXACT_GL_X1: vec4f = vec4f(0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499);
const EXACT_GL_W0: vec4f = vec4f(0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767);
const EXACT_GL_W1: vec4f = vec4f(0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541);

// (1 - e^{-x}) / x
fn exact_phi1(x: f32) -> f32 {
    if (x < 1e-3) {
        return 1.0 - 0.5 * x + x * x / 6.0;
    }
    return (1.0 - exp(-x)) / x;
}

fn exact_upper_kernel(z: f32, rho2: f32, lambda: f32) -> f32 {
    return exact_phi1(lambda * rho2 / (1.0 + z)) / (1.0 + z);
}

fn exact_lower_kernel(z: f32, rho2: f32, lambda: f32) -> f32 {
    let one_minus_z = 1.0 - z;
    let v = lambda * rho2 / one_minus_z;
    var e: f32;
    if (v < 1e-3) {
        e = exp(-2.0 * lambda) * (1.0 + 0.5 * v);
    } else {
        e = (exp(v - 2.0 * lambda) - exp(-2.0 * lambda)) / v;
    }
    return -e / one_minus_z;
}

struct ExactArc {
    nz: f32,
    mz: f32,
    tau_a: f32,
    len: f32,
}

fn exact_arc(a0: vec3f, b0: vec3f) -> ExactArc {
    let a = normalize(a0);
    let b = normalize(b0);
    let c = cross(a, b);
    let sl = length(c);
    if (!(sl > 0.0)) {
        return ExactArc(0.0, 0.0, 0.0, 0.0);
    }
    let n = c / sl;
    let mz = sqrt(n.x * n.x + n.y * n.y);
    var m = a;
    if (mz > 1e-6) {
        m = (vec3f(0.0, 0.0, 1.0) - n.z * n) / mz;
    }
    let e = cross(n, m);
    return ExactArc(n.z, mz, atan2(dot(a, e), dot(a, m)), atan2(sl, dot(a, b)));
}

fn exact_rho2(arc: ExactArc, tau: f32) -> f32 {
    let s = sin(tau);
    return arc.nz * arc.nz + arc.mz * arc.mz * s * s;
}

// ∫ over τ in [t0, t1] of n_z F/ρ², with τ = σ sinh s.
fn exact_upper_node(arc: ExactArc, s: f32, sigma: f32, lambda: f32) -> f32 {
    let tau = sigma * sinh(s);
    let z = arc.mz * cos(tau);
    return sigma * cosh(s) * exact_upper_kernel(z, exact_rho2(arc, tau), lambda);
}

fn exact_upper_pair(arc: ExactArc, mid: f32, half: f32, x: f32, sigma: f32, lambda: f32) -> f32 {
    return exact_upper_node(arc, mid - half * x, sigma, lambda) + exact_upper_node(arc, mid + half * x, sigma, lambda);
}

fn exact_upper_piece(arc: ExactArc, t0: f32, t1: f32, sigma: f32, lambda: f32) -> f32 {
    let s0 = asinh(t0 / sigma);
    let s1 = asinh(t1 / sigma);
    let mid = 0.5 * (s0 + s1);
    let half = 0.5 * (s1 - s0);
    let a = vec4f(
        exact_upper_pair(arc, mid, half, EXACT_GL_X0.x, sigma, lambda),
        exact_upper_pair(arc, mid, half, EXACT_GL_X0.y, sigma, lambda),
        exact_upper_pair(arc, mid, half, EXACT_GL_X0.z, sigma, lambda),
        exact_upper_pair(arc, mid, half, EXACT_GL_X0.w, sigma, lambda),
    );
    let b = vec4f(
        exact_upper_pair(arc, mid, half, EXACT_GL_X1.x, sigma, lambda),
        exact_upper_pair(arc, mid, half, EXACT_GL_X1.y, sigma, lambda),
        exact_upper_pair(arc, mid, half, EXACT_GL_X1.z, sigma, lambda),
        exact_upper_pair(arc, mid, half, EXACT_GL_X1.w, sigma, lambda),
    );
    return arc.nz * (dot(a, EXACT_GL_W0) + dot(b, EXACT_GL_W1)) * half;
}

fn exact_upper_arc(a: vec3f, b: vec3f, lambda: f32) -> f32 {
    let arc = exact_arc(a, b);
    if (arc.len == 0.0) {
        return 0.0;
    }
    // Width of the peak at τ = 0: 1 - z ≈ (1 - m_z) + τ²/2 against the lobe's 1/λ.
    let sigma = sqrt(2.0 * arc.nz * arc.nz / (1.0 + arc.mz) + 2.0 / lambda);
    let t0 = arc.tau_a;
    let t1 = arc.tau_a + arc.len;
    if (t0 < 0.0 && t1 > 0.0) {
        return exact_upper_piece(arc, t0, 0.0, sigma, lambda) + exact_upper_piece(arc, 0.0, t1, sigma, lambda);
    }
    return exact_upper_piece(arc, t0, t1, sigma, lambda);
}

fn exact_lower_node(arc: ExactArc, tau: f32, lambda: f32) -> f32 {
    return exact_lower_kernel(arc.mz * cos(tau), exact_rho2(arc, tau), lambda);
}

fn exact_lower_pair(arc: ExactArc, mid: f32, half: f32, x: f32, lambda: f32) -> f32 {
    return exact_lower_node(arc, mid - half * x, lambda) + exact_lower_node(arc, mid + half * x, lambda);
}

fn exact_lower_arc(a: vec3f, b: vec3f, lambda: f32) -> f32 {
    let arc = exact_arc(a, b);
    if (arc.len == 0.0) {
        return 0.0;
    }
    let mid = arc.tau_a + 0.5 * arc.len;
    let half = 0.5 * arc.len;
    let p = vec4f(
        exact_lower_pair(arc, mid, half, EXACT_GL_X0.x, lambda),
        exact_lower_pair(arc, mid, half, EXACT_GL_X0.y, lambda),
        exact_lower_pair(arc, mid, half, EXACT_GL_X0.z, lambda),
        exact_lower_pair(arc, mid, half, EXACT_GL_X0.w, lambda),
    );
    let q = vec4f(
        exact_lower_pair(arc, mid, half, EXACT_GL_X1.x, lambda),
        exact_lower_pair(arc, mid, half, EXACT_GL_X1.y, lambda),
        exact_lower_pair(arc, mid, half, EXACT_GL_X1.z, lambda),
        exact_lower_pair(arc, mid, half, EXACT_GL_X1.w, lambda),
    );
    return arc.nz * (dot(p, EXACT_GL_W0) + dot(q, EXACT_GL_W1)) * half;
}

// ∫_P exp(λ(z - 1)) dω for a local, oriented polygon.
fn exact_integral(p: ptr<function, Polygon>, lambda: f32) -> f32 {
    var up = polygon_clip(p, true);
    var lo = polygon_clip(p, false);
    var sum = 0.0;
    for (var i = 0u; i < up.n; i++) {
        sum += exact_upper_arc(up.v[i], up.v[(i + 1u) % up.n], lambda);
    }
    for (var i = 0u; i < lo.n; i++) {
        sum += exact_lower_arc(lo.v[i], lo.v[(i + 1u) % lo.n], lambda);
    }
    return sum;
}
