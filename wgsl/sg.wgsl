// #import consts
//
// Spherical Gaussians G(v; μ, λ, c) = c exp(λ(μ·v - 1)) with a scalar amplitude (colour is
// carried beside them). Mirrors src/math/sg.rs (docs/method.md §1).

struct Sg {
    axis: vec3f,
    sharpness: f32,
    amplitude: f32,
}

// The SG's value c exp(λ(μ·v − 1)) along unit v.
fn sg_eval(s: Sg, v: vec3f) -> f32 {
    return s.amplitude * exp(s.sharpness * (dot(s.axis, v) - 1.0));
}

// The exponent past which an SG counts as nothing: e^-20 = 2e-9 of its amplitude, below f32's
// resolution of a sum that holds the lobe's own integral.
const SG_NEGLIGIBLE: f32 = 20.0;

// Whether SG s is below e^-SG_NEGLIGIBLE of its amplitude over the whole cap of unit axis m
// and cosine radius cap_cos (a radius under 90°): at the cap's point nearest its axis, at
// angle θ − r from it, λ(1 − cos(θ − r)) > SG_NEGLIGIBLE. Used to leave out an integral over a
// polygon the cap holds (interreflection.wgsl).
fn sg_negligible_in_cap(s: Sg, m: vec3f, cap_cos: f32) -> bool {
    let c = dot(s.axis, m);
    if (cap_cos <= 0.0 || c >= cap_cos) {
        return false;
    }
    let nearest = c * cap_cos + sqrt(max(1.0 - c * c, 0.0) * max(1.0 - cap_cos * cap_cos, 0.0));
    return s.sharpness * (1.0 - nearest) > SG_NEGLIGIBLE;
}

fn sg_product(a: Sg, b: Sg) -> Sg {
    let u = a.axis * a.sharpness + b.axis * b.sharpness;
    let lambda = length(u);
    var axis = a.axis;
    if (lambda > 0.0) {
        axis = u / lambda;
    }
    return Sg(axis, lambda, a.amplitude * b.amplitude * exp(lambda - a.sharpness - b.sharpness));
}

// max(n·v, 0) ≈ 1.17 exp(2.133 (n·v - 1))
fn sg_clamped_cosine(n: vec3f) -> Sg {
    return Sg(n, 2.133, 1.17);
}

// GGX D(h) ≈ SG(h; n, 2/α², 1/(πα²))
fn sg_ggx_ndf(n: vec3f, alpha: f32) -> Sg {
    let a2 = alpha * alpha;
    return Sg(n, 2.0 / a2, 1.0 / (PI * a2));
}

// The NDF lobe warped to reflected directions for direction d (away from the surface):
// μ = 2(n·d)n - d, λ = λ_D / (4|n·d|), c = c_D.
fn sg_warp_ndf(ndf: Sg, d: vec3f) -> Sg {
    let nd = dot(ndf.axis, d);
    return Sg(normalize(2.0 * nd * ndf.axis - d), ndf.sharpness / (4.0 * max(abs(nd), 1e-4)), ndf.amplitude);
}

// ∫ exp(λ(μ·v - 1)) dv over the sphere.
fn sg_total(lambda: f32) -> f32 {
    return 2.0 * PI * (1.0 - exp(-2.0 * lambda)) / lambda;
}

// Length of the mean direction of the normalised lobe, coth λ - 1/λ (its von Mises-Fisher
// reading): 1 for a sharp lobe, 0 for a uniform one. Merged lobes add these vectors.
fn sg_mean_length(lambda: f32) -> f32 {
    if (lambda < 1e-2) {
        return lambda / 3.0;
    }
    return 1.0 / tanh(lambda) - 1.0 / lambda;
}

// The sharpness whose mean length is r (sg_mean_length's inverse): Banerjee's estimate
// r(3 - r²)/(1 - r²), then Newton steps; 1/(1 - r) where the lobe is sharp.
fn sg_sharpness_for_mean_length(r: f32) -> f32 {
    let m = clamp(r, 1e-6, 1.0 - 1e-7);
    if (m < 0.03) {
        return 3.0 * m;
    }
    if (m > 0.995) {
        return 1.0 / (1.0 - m);
    }
    var lambda = m * (3.0 - m * m) / (1.0 - m * m);
    for (var i = 0; i < 3; i++) {
        let s = sinh(lambda);
        let slope = 1.0 / (lambda * lambda) - 1.0 / (s * s);
        lambda = max(lambda - (sg_mean_length(lambda) - m) / max(slope, 1e-12), 0.5 * lambda);
    }
    return lambda;
}
