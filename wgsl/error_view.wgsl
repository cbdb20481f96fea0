// #import fullscreen
//
// The viewer's error image: per pixel the mean over channels of |a - b| (linear radiance,
// as `sgltc compare` maps it), divided by the scale and looked up in a 256-entry colour map
// whose entries are already sRGB-encoded (the display texture holds encoded values).

@group(3) @binding(0) var image_a: texture_2d<f32>;
@group(3) @binding(1) var image_b: texture_2d<f32>;
@group(3) @binding(2) var lut: texture_2d<f32>;
// x: 1 / scale
@group(3) @binding(3) var<uniform> params: vec4f;

@fragment
fn fs(@builtin(position) pixel: vec4f) -> @location(0) vec4f {
    let p = vec2i(pixel.xy);
    let d = abs(textureLoad(image_a, p, 0).rgb - textureLoad(image_b, p, 0).rgb);
    let e = (d.x + d.y + d.z) / 3.0;
    if !(e == e) {
        return vec4f(1.0, 0.0, 1.0, 1.0);
    }
    let t = clamp(e * params.x, 0.0, 1.0);
    return vec4f(textureLoad(lut, vec2i(i32(round(t * 255.0)), 0), 0).rgb, 1.0);
}
