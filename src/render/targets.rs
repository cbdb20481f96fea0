//! Render targets of one image size: the G-buffer, the linear HDR image, the display image.

/// Format of the linear HDR image (RGB radiance, f32).
pub const HDR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
/// Format of the G-buffer targets: world position and material index, the shading normal,
/// albedo and α, F0 (f32).
pub const GBUFFER_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
/// Format of the G-buffer pass's depth buffer.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Format of the display image: tone-mapped, sRGB-encoded values in a linear `Rgba8Unorm` texture.
pub const LDR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// A 2D texture with one mip level and its default view.
pub struct Target {
    /// The texture.
    pub texture: wgpu::Texture,
    /// Its default view (the whole texture).
    pub view: wgpu::TextureView,
}

impl Target {
    fn new(
        device: &wgpu::Device,
        label: &str,
        w: u32,
        h: u32,
        format: wgpu::TextureFormat,
        extra: wgpu::TextureUsages,
    ) -> Target {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | extra,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        Target { texture, view }
    }
}

/// The render targets of one image size.
pub struct Targets {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// G-buffer: world position in `xyz`, the material index in `w` ([`GBUFFER_FORMAT`]).
    pub position: Target,
    /// G-buffer: unit shading normal in `xyz`, flipped for back faces ([`GBUFFER_FORMAT`]).
    pub normal: Target,
    /// G-buffer: albedo in `rgb`, GGX α in `w`, textures applied ([`GBUFFER_FORMAT`]).
    pub albedo: Target,
    /// G-buffer: F0 in `rgb`, textures applied ([`GBUFFER_FORMAT`]).
    pub f0: Target,
    /// Depth buffer of the G-buffer pass ([`DEPTH_FORMAT`]).
    pub depth: Target,
    /// The linear HDR image the passes compose into ([`HDR_FORMAT`]).
    pub hdr: Target,
    /// The display image, tone-mapped from `hdr` ([`LDR_FORMAT`]).
    pub ldr: Target,
}

impl Targets {
    /// Creates every target at `width × height` on `device`; all but `depth` can be sampled and copied from.
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Targets {
        let sampled = wgpu::TextureUsages::TEXTURE_BINDING;
        let copy = wgpu::TextureUsages::COPY_SRC;
        Targets {
            width,
            height,
            position: Target::new(device, "gbuffer_position", width, height, GBUFFER_FORMAT, sampled | copy),
            normal: Target::new(device, "gbuffer_normal", width, height, GBUFFER_FORMAT, sampled | copy),
            albedo: Target::new(device, "gbuffer_albedo", width, height, GBUFFER_FORMAT, sampled | copy),
            f0: Target::new(device, "gbuffer_f0", width, height, GBUFFER_FORMAT, sampled | copy),
            depth: Target::new(device, "depth", width, height, DEPTH_FORMAT, wgpu::TextureUsages::empty()),
            hdr: Target::new(device, "hdr", width, height, HDR_FORMAT, sampled | copy),
            ldr: Target::new(device, "ldr", width, height, LDR_FORMAT, sampled | copy),
        }
    }
}
