//! Render targets of one image size: the G-buffer, the linear HDR image, the display image.

pub const HDR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
pub const GBUFFER_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
pub const LDR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

pub struct Target {
    pub texture: wgpu::Texture,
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

pub struct Targets {
    pub width: u32,
    pub height: u32,
    pub position: Target,
    pub normal: Target,
    pub depth: Target,
    pub hdr: Target,
    pub ldr: Target,
}

impl Targets {
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Targets {
        let sampled = wgpu::TextureUsages::TEXTURE_BINDING;
        let copy = wgpu::TextureUsages::COPY_SRC;
        Targets {
            width,
            height,
            position: Target::new(device, "gbuffer_position", width, height, GBUFFER_FORMAT, sampled | copy),
            normal: Target::new(device, "gbuffer_normal", width, height, GBUFFER_FORMAT, sampled | copy),
            depth: Target::new(device, "depth", width, height, DEPTH_FORMAT, wgpu::TextureUsages::empty()),
            hdr: Target::new(device, "hdr", width, height, HDR_FORMAT, sampled | copy),
            ldr: Target::new(device, "ldr", width, height, LDR_FORMAT, sampled | copy),
        }
    }
}
