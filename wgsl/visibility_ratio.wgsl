// The SG modes' visibility (`--visibility on`): what the chain sends a pixel, which lets every
// reflector light it through anything, times the share of that light no surface stands in
// front of — a ratio estimator (Heitz, Hill & McGuire 2018). The reference pass sums, per
// pixel and from the same samples, the light with and without visibility (ref_sample_pair in
// reference.wgsl); both sums are filtered over the alike pixels around (the same weights as
// half-resolution upsampling: same material, normals close, near the tangent plane), and
// their ratio taken per channel. The chain keeps the detail of the shading, the ratio only
// needs to be smooth: its noise and blur fall on the shadow alone, and as the samples grow it
// tends to the true share wherever that share is constant over the filter.

// Pixels each way the ratio's sums are filtered over at most: a 9×9 window.
const VISIBILITY_RADIUS: i32 = 4;
// Samples the filter gathers where it can: the window narrows as a pixel's own samples grow
// (side √(VISIBILITY_SAMPLES / n)), so that a still view's shadows sharpen as it converges,
// down to the pixel alone from VISIBILITY_SAMPLES samples.
const VISIBILITY_SAMPLES: f32 = 1024.0;

// Pixels each way the filter reaches for a pixel of `samples` samples.
fn visibility_radius(samples: f32) -> i32 {
    let side = sqrt(VISIBILITY_SAMPLES / max(samples, 1.0));
    return clamp(i32(floor(0.5 * side)), 0, VISIBILITY_RADIUS);
}

// The share of the light that reaches a pixel, per channel, from the filtered means of its
// shadowed and unshadowed samples: 1 where no sample found light (the chain's light there is
// the reflectors' through anything, and no sample says how much of it is hidden).
fn visibility_share(shadowed: vec3f, unshadowed: vec3f) -> vec3f {
    let share = clamp(shadowed / max(unshadowed, vec3f(1e-30)), vec3f(0.0), vec3f(1.0));
    return select(vec3f(1.0), share, unshadowed > vec3f(0.0));
}
