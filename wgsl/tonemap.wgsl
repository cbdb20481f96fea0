// #import fullscreen
//
// Display transform: exposure, the ACES filmic fit of Narkowicz (2015), sRGB encoding.
// The HDR input stays linear; this only makes the PNG and the on-screen image.

@group(3) @binding(0) var hdr: texture_2d<f32>;
// x: the exposure
@group(3) @binding(1) var<uniform> exposure: vec4f;

fn aces(x: vec3f) -> vec3f {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), vec3f(0.0), vec3f(1.0));
}

fn srgb_encode(c: vec3f) -> vec3f {
    let lo = c * 12.92;
    let hi = 1.055 * pow(c, vec3f(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3f(0.0031308));
}

@fragment
fn fs(@builtin(position) pixel: vec4f) -> @location(0) vec4f {
    let c = textureLoad(hdr, vec2i(pixel.xy), 0).rgb * exposure.x;
    return vec4f(srgb_encode(aces(max(c, vec3f(0.0)))), 1.0);
}
