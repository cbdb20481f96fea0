//! Textured materials: glTF's metallic-roughness model mapped to sgltc's BRDF parameters.
//!
//! A glTF material has a base colour `b`, a metallic weight `m` and a perceptual roughness
//! `r`, each a factor times an optional texture. sgltc's BRDF is Lambert plus GGX, so at every
//! surface point
//!
//! - albedo = b · (1 − m) (metals have no diffuse part),
//! - F0 = mix(0.04, b, m) (dielectrics reflect 4 % at normal incidence, metals their colour),
//! - α = max(r², [`MIN_ALPHA`]) (glTF's roughness is perceptual, α its square).
//!
//! Receivers evaluate this per pixel in the G-buffer (`wgsl/material.wgsl`, from the GPU's
//! copy of the textures); a reflector triangle carries the mean of each parameter over its
//! area ([`MetallicRoughness::mean_over`]), since its radiance is one record per triangle.
//!
//! Texels are linear RGBA, rounded to f16 when loaded: the GPU holds them as `rgba16float`, so
//! the CPU's numbers and the GPU's are the same. Sampling is bilinear with repeat wrapping at
//! level 0 here, trilinear on the GPU (glTF's per-texture samplers are not honoured).

use glam::{Vec2, Vec3, Vec4};
use std::sync::Arc;

/// Smallest GGX α a glTF material gets: roughness 0 (a perfect mirror) is not a lobe.
pub const MIN_ALPHA: f32 = 1e-3;
/// Largest side of a texture: larger images are downsampled when loaded.
pub const MAX_TEXTURE_SIDE: u32 = 1024;
/// Most textures a scene may have (the GPU's texture array layers).
pub const MAX_TEXTURES: usize = 32;
/// Most texel bytes (f32 RGBA) all of a scene's textures may hold together: beyond it the
/// loader picks a smaller common side.
pub const MAX_TEXEL_BYTES: u64 = 1 << 27;

/// A linear RGBA image, every texel exactly representable in f16.
#[derive(Clone, PartialEq)]
pub struct Texture {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Row-major texels, top row first (glTF's UV origin is the image's top-left corner).
    pub texels: Vec<Vec4>,
}

impl std::fmt::Debug for Texture {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Texture({}×{})", self.width, self.height)
    }
}

/// sRGB-encoded 8-bit or normalised value to linear.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// `v` rounded to the nearest f16 (what an `rgba16float` texel holds).
pub fn to_f16(v: f32) -> f32 {
    half::f16::from_f32(v).to_f32()
}

impl Texture {
    /// A texture of `width × height` texels (rounded to f16); `None` when the sizes disagree or
    /// a side is zero.
    pub fn new(width: u32, height: u32, texels: Vec<Vec4>) -> Option<Texture> {
        if width == 0 || height == 0 || texels.len() as u64 != width as u64 * height as u64 {
            return None;
        }
        let texels = texels.into_iter().map(|t| Vec4::from_array(t.to_array().map(to_f16))).collect();
        Some(Texture { width, height, texels })
    }

    /// The texture resampled to `width × height` by averaging (downsampling) or bilinear
    /// interpolation (upsampling); each output texel is the mean over its footprint.
    pub fn resized(&self, width: u32, height: u32) -> Texture {
        if (width, height) == (self.width, self.height) {
            return self.clone();
        }
        let mut out = Vec::with_capacity(width as usize * height as usize);
        // Sub-samples per output texel and axis: enough to cover the footprint.
        let sx = self.width.div_ceil(width).max(1);
        let sy = self.height.div_ceil(height).max(1);
        for y in 0..height {
            for x in 0..width {
                let mut sum = Vec4::ZERO;
                for j in 0..sy {
                    for i in 0..sx {
                        let u = (x as f32 + (i as f32 + 0.5) / sx as f32) / width as f32;
                        let v = (y as f32 + (j as f32 + 0.5) / sy as f32) / height as f32;
                        sum += self.sample(Vec2::new(u, v));
                    }
                }
                out.push(sum / (sx * sy) as f32);
            }
        }
        Texture::new(width, height, out).expect("sizes agree")
    }

    fn texel(&self, x: i64, y: i64) -> Vec4 {
        let (w, h) = (self.width as i64, self.height as i64);
        self.texels[(y.rem_euclid(h) * w + x.rem_euclid(w)) as usize]
    }

    /// Bilinear sample at `uv` with repeat wrapping (texel centres at `(i + ½) / width`),
    /// as a WebGPU sampler with `Repeat` and `Linear` filtering reads level 0.
    pub fn sample(&self, uv: Vec2) -> Vec4 {
        if !uv.is_finite() {
            return self.texels[0];
        }
        // Wrap first so that huge coordinates keep their fraction.
        let u = uv.x.rem_euclid(1.0) as f64 * self.width as f64 - 0.5;
        let v = uv.y.rem_euclid(1.0) as f64 * self.height as f64 - 0.5;
        let (x0, y0) = (u.floor(), v.floor());
        let (fx, fy) = ((u - x0) as f32, (v - y0) as f32);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let top = self.texel(x0, y0).lerp(self.texel(x0 + 1, y0), fx);
        let bottom = self.texel(x0, y0 + 1).lerp(self.texel(x0 + 1, y0 + 1), fx);
        top.lerp(bottom, fy)
    }
}

/// sgltc's BRDF parameters at a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrdfParams {
    /// Diffuse albedo.
    pub albedo: Vec3,
    /// Specular reflectance at normal incidence.
    pub f0: Vec3,
    /// GGX α.
    pub alpha: f32,
}

/// glTF's metallic-roughness material: factors and optional textures (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct MetallicRoughness {
    /// Base colour factor (linear RGB).
    pub base_color: Vec3,
    /// Metallic factor.
    pub metallic: f32,
    /// Perceptual roughness factor.
    pub roughness: f32,
    /// Base colour texture (linear, decoded from sRGB), multiplied by `base_color`.
    pub base_color_texture: Option<Arc<Texture>>,
    /// Metallic (blue) and roughness (green) texture, multiplying the factors.
    pub metallic_roughness_texture: Option<Arc<Texture>>,
}

impl MetallicRoughness {
    /// Whether any parameter varies over the surface.
    pub fn is_textured(&self) -> bool {
        self.base_color_texture.is_some() || self.metallic_roughness_texture.is_some()
    }

    /// The mapping for base colour `b`, metallic `m` and roughness `r` (`material_params` in
    /// `wgsl/material.wgsl`).
    pub fn params_of(b: Vec3, m: f32, r: f32) -> BrdfParams {
        let (b, m, r) = (b.clamp(Vec3::ZERO, Vec3::ONE), m.clamp(0.0, 1.0), r.clamp(0.0, 1.0));
        BrdfParams { albedo: b * (1.0 - m), f0: Vec3::splat(0.04).lerp(b, m), alpha: (r * r).max(MIN_ALPHA) }
    }

    /// The parameters at texture coordinate `uv` (level-0 bilinear samples).
    pub fn at(&self, uv: Vec2) -> BrdfParams {
        let b = self.base_color_texture.as_ref().map_or(Vec3::ONE, |t| t.sample(uv).truncate());
        let mr = self.metallic_roughness_texture.as_ref().map_or(Vec4::ONE, |t| t.sample(uv));
        Self::params_of(self.base_color * b, self.metallic * mr.z, self.roughness * mr.y)
    }

    /// The parameters without textures (the factors alone).
    pub fn untextured(&self) -> BrdfParams {
        Self::params_of(self.base_color, self.metallic, self.roughness)
    }

    /// Each parameter's mean over the triangle with texture coordinates `uv`: the midpoint
    /// rule on a regular split into `n²` equal triangles, `n` growing with the triangle's
    /// footprint in texels (at least 4, at most 64 per side).
    pub fn mean_over(&self, uv: [Vec2; 3]) -> BrdfParams {
        let texels = [&self.base_color_texture, &self.metallic_roughness_texture]
            .iter()
            .filter_map(|t| t.as_ref())
            .map(|t| {
                let s = Vec2::new(t.width as f32, t.height as f32);
                0.5 * ((uv[1] - uv[0]) * s).perp_dot((uv[2] - uv[0]) * s).abs()
            })
            .fold(0.0f32, f32::max);
        let n = if texels.is_finite() { (2.0 * texels.sqrt()).ceil().clamp(4.0, 64.0) as u32 } else { 64 };
        let (mut albedo, mut f0, mut alpha, mut count) = (Vec3::ZERO, Vec3::ZERO, 0.0f64, 0u32);
        let at = |i: f32, j: f32| uv[0] + (uv[1] - uv[0]) * (i / n as f32) + (uv[2] - uv[0]) * (j / n as f32);
        for j in 0..n {
            for i in 0..n - j {
                let (fi, fj) = (i as f32, j as f32);
                // The upright small triangle (i, j), (i+1, j), (i, j+1), and the inverted one
                // beside it when it exists: each sampled at its centroid.
                let mut centroids = vec![(at(fi, fj) + at(fi + 1.0, fj) + at(fi, fj + 1.0)) / 3.0];
                if i + j + 1 < n {
                    centroids.push((at(fi + 1.0, fj) + at(fi, fj + 1.0) + at(fi + 1.0, fj + 1.0)) / 3.0);
                }
                for c in centroids {
                    let p = self.at(c);
                    albedo += p.albedo;
                    f0 += p.f0;
                    alpha += p.alpha as f64;
                    count += 1;
                }
            }
        }
        let k = 1.0 / count as f32;
        BrdfParams { albedo: albedo * k, f0: f0 * k, alpha: (alpha / count as f64) as f32 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checker() -> Texture {
        let t = [Vec4::ONE, Vec4::new(0.0, 0.0, 0.0, 1.0)];
        Texture::new(2, 2, vec![t[0], t[1], t[1], t[0]]).unwrap()
    }

    #[test]
    fn samples_texel_centres_exactly_and_wraps() {
        let t = checker();
        assert_eq!(t.sample(Vec2::new(0.25, 0.25)), Vec4::ONE);
        assert_eq!(t.sample(Vec2::new(0.75, 0.25)), Vec4::new(0.0, 0.0, 0.0, 1.0));
        assert_eq!(t.sample(Vec2::new(3.25, -0.75)), Vec4::ONE);
        // Halfway between a white and a black centre.
        assert_eq!(t.sample(Vec2::new(0.5, 0.25)), Vec4::new(0.5, 0.5, 0.5, 1.0));
    }

    #[test]
    fn maps_metallic_roughness_as_documented() {
        let p = MetallicRoughness::params_of(Vec3::new(1.0, 0.5, 0.0), 0.25, 0.5);
        assert!((p.albedo - Vec3::new(0.75, 0.375, 0.0)).length() < 1e-7);
        assert!((p.f0 - Vec3::new(0.28, 0.155, 0.03)).length() < 1e-7);
        assert_eq!(p.alpha, 0.25);
        assert_eq!(MetallicRoughness::params_of(Vec3::ONE, 0.0, 0.0).alpha, MIN_ALPHA);
    }

    #[test]
    fn a_triangle_covering_whole_checker_periods_averages_to_grey() {
        let m = MetallicRoughness {
            base_color: Vec3::ONE,
            metallic: 0.0,
            roughness: 1.0,
            base_color_texture: Some(Arc::new(checker())),
            metallic_roughness_texture: None,
        };
        // Half of a 4 × 4 block of periods: a bilinear checker's mean is ½ over any whole period.
        let mean = m.mean_over([Vec2::ZERO, Vec2::new(4.0, 0.0), Vec2::new(0.0, 4.0)]);
        assert!((mean.albedo - Vec3::splat(0.5)).abs().max_element() < 2e-2, "{:?}", mean.albedo);
        // A uniform texture's mean is its value.
        let flat = MetallicRoughness { base_color_texture: None, ..m };
        assert_eq!(flat.mean_over([Vec2::ZERO, Vec2::X, Vec2::Y]).albedo, Vec3::ONE);
    }

    #[test]
    fn resizing_keeps_the_mean() {
        let t = checker().resized(8, 8);
        let mean: Vec4 = t.texels.iter().copied().sum::<Vec4>() / 64.0;
        assert!((mean.x - 0.5).abs() < 1e-3, "{mean}");
        let down = t.resized(1, 1);
        assert!((down.texels[0].x - 0.5).abs() < 1e-2);
    }
}
