//! Reading images back from the GPU, and writing them: PNG (display transform applied) and
//! PFM (linear radiance, for comparisons). Writes go through a temporary file, so a failure
//! never leaves a partial file.

use super::RenderError;
use crate::gpu::Gpu;
use std::path::Path;

/// Linear RGB radiance, row-major from the top row.
#[derive(Clone, Debug, PartialEq)]
pub struct HdrImage {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<[f32; 3]>,
}

fn read_texture(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    width: u32,
    height: u32,
    texel: u32,
) -> Result<Vec<u8>, RenderError> {
    let row = width * texel;
    let padded = row.div_ceil(256) * 256;
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: padded as u64 * height as u64,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
    );
    gpu.queue.submit([encoder.finish()]);
    let bytes = gpu.read_buffer(&buffer).map_err(|e| RenderError(e.to_string()))?;
    let mut out = Vec::with_capacity((row * height) as usize);
    for y in 0..height as usize {
        out.extend_from_slice(&bytes[y * padded as usize..y * padded as usize + row as usize]);
    }
    Ok(out)
}

pub fn read_hdr(gpu: &Gpu, texture: &wgpu::Texture, width: u32, height: u32) -> Result<HdrImage, RenderError> {
    let bytes = read_texture(gpu, texture, width, height, 16)?;
    let floats: &[f32] = bytemuck::cast_slice(&bytes);
    let rgb = floats.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect();
    Ok(HdrImage { width, height, rgb })
}

pub fn read_hdr_rgba(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    width: u32,
    height: u32,
) -> Result<Vec<[f32; 4]>, RenderError> {
    let bytes = read_texture(gpu, texture, width, height, 16)?;
    Ok(bytemuck::cast_slice::<u8, [f32; 4]>(&bytes).to_vec())
}

pub fn read_ldr(gpu: &Gpu, texture: &wgpu::Texture, width: u32, height: u32) -> Result<image::RgbaImage, RenderError> {
    let bytes = read_texture(gpu, texture, width, height, 4)?;
    image::RgbaImage::from_raw(width, height, bytes)
        .ok_or_else(|| RenderError("display readback has the wrong size".into()))
}

/// Writes `bytes` to `path` via a temporary file in the same directory.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !dir.is_dir() {
        return Err(format!("cannot write {}: directory {} does not exist", path.display(), dir.display()));
    }
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    std::fs::write(&tmp, bytes).and_then(|_| std::fs::rename(&tmp, path)).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        format!("cannot write {}: {e}", path.display())
    })
}

/// RMSE of `a − b` over every pixel and channel, and that RMSE relative to the RMS of `b`
/// (the reference): the error figures of `sgltc compare`, the viewer and the tests.
pub fn rmse(a: &[[f32; 3]], b: &[[f32; 3]]) -> (f64, f64) {
    let n = (a.len() * 3).max(1) as f64;
    let (mut se, mut ss) = (0.0, 0.0);
    for (p, q) in a.iter().zip(b) {
        for c in 0..3 {
            se += (p[c] as f64 - q[c] as f64).powi(2);
            ss += (q[c] as f64).powi(2);
        }
    }
    let rmse = (se / n).sqrt();
    (rmse, if ss > 0.0 { rmse / (ss / n).sqrt() } else { f64::INFINITY })
}

impl HdrImage {
    /// Portable float map: `PF`, width height, `-1` (little endian), rows bottom to top.
    pub fn to_pfm(&self) -> Vec<u8> {
        let mut out = format!("PF\n{} {}\n-1.0\n", self.width, self.height).into_bytes();
        for y in (0..self.height as usize).rev() {
            for p in &self.rgb[y * self.width as usize..(y + 1) * self.width as usize] {
                for c in p {
                    out.extend_from_slice(&c.to_le_bytes());
                }
            }
        }
        out
    }

    pub fn from_pfm(bytes: &[u8], label: &str) -> Result<HdrImage, String> {
        let bad = |why: &str| format!("{label} is not a colour PFM file: {why}");
        let mut fields = Vec::new();
        let mut pos = 0;
        while fields.len() < 4 {
            while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
                pos += 1;
            }
            let start = pos;
            while pos < bytes.len() && !bytes[pos].is_ascii_whitespace() {
                pos += 1;
            }
            if start == pos {
                return Err(bad("truncated header"));
            }
            fields.push(String::from_utf8_lossy(&bytes[start..pos]).into_owned());
        }
        pos += 1; // the single whitespace byte after the scale
        if fields[0] != "PF" {
            return Err(bad("header is not PF"));
        }
        let width: u32 = fields[1].parse().map_err(|_| bad("bad width"))?;
        let height: u32 = fields[2].parse().map_err(|_| bad("bad height"))?;
        let scale: f32 = fields[3].parse().map_err(|_| bad("bad scale"))?;
        if width == 0 || height == 0 {
            return Err(bad("zero size"));
        }
        let n = width as usize * height as usize * 3;
        let data = bytes.get(pos..pos + n * 4).ok_or_else(|| bad("fewer pixels than the header says"))?;
        let value = |i: usize| {
            let b = [data[4 * i], data[4 * i + 1], data[4 * i + 2], data[4 * i + 3]];
            if scale < 0.0 {
                f32::from_le_bytes(b)
            } else {
                f32::from_be_bytes(b)
            }
        };
        let mut rgb = vec![[0.0; 3]; width as usize * height as usize];
        for y in 0..height as usize {
            let src = (height as usize - 1 - y) * width as usize;
            for x in 0..width as usize {
                let i = (src + x) * 3;
                rgb[y * width as usize + x] = [value(i), value(i + 1), value(i + 2)];
            }
        }
        Ok(HdrImage { width, height, rgb })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pfm_round_trip() {
        let img = HdrImage { width: 2, height: 3, rgb: (0..6).map(|i| [i as f32, 0.5, -1.0]).collect() };
        assert_eq!(HdrImage::from_pfm(&img.to_pfm(), "x").unwrap(), img);
        assert!(HdrImage::from_pfm(b"P6\n1 1\n255\n", "y").is_err());
    }
}
