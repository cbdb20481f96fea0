//! Linear images and writing them: PFM (linear radiance, for comparisons), the error
//! figures, and files written through a temporary file, so a failure never leaves a partial
//! file. No GPU here (reading images back is `Renderer::read_hdr` and friends).

use thiserror::Error;

/// The most pixels an image file may have to be read (4096²): no render is larger (the
/// renderer's per-pixel buffers stop well before), and a header claiming more is refused
/// before anything is allocated.
pub const MAX_READ_PIXELS: u64 = 1 << 24;

/// An OpenEXR file could not be written or read.
#[cfg(feature = "exr")]
#[derive(Debug, Error)]
#[error("{label}: OpenEXR: {cause}")]
pub struct ExrError {
    /// The file's name.
    pub label: String,
    /// The exr crate's reason.
    pub cause: String,
}

/// A PFM file could not be read.
#[derive(Debug, Error, PartialEq)]
#[error("{label} is not a colour PFM file: {why}")]
pub struct PfmError {
    /// The file's name.
    pub label: String,
    /// What is wrong with it.
    pub why: String,
}

/// Linear RGB radiance, row-major from the top row.
#[derive(Clone, Debug, PartialEq)]
pub struct HdrImage {
    /// Pixels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// `width · height` pixels.
    pub rgb: Vec<[f32; 3]>,
}

pub use crate::files::{write_atomic, WriteError};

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

#[cfg(feature = "exr")]
impl HdrImage {
    /// OpenEXR bytes: one layer of 32-bit float R, G, B, top row first.
    pub fn to_exr(&self, label: &str) -> Result<Vec<u8>, ExrError> {
        use exr::prelude::*;
        let w = self.width as usize;
        let channels = SpecificChannels::rgb(|Vec2(x, y): Vec2<usize>| {
            let p = self.rgb[y * w + x];
            (p[0], p[1], p[2])
        });
        let mut out = std::io::Cursor::new(Vec::new());
        Image::from_channels((w, self.height as usize), channels)
            .write()
            .to_buffered(&mut out)
            .map_err(|e| ExrError { label: label.to_string(), cause: e.to_string() })?;
        Ok(out.into_inner())
    }

    /// Reads the first RGB(A) layer of an OpenEXR file (alpha ignored); `label` names it in
    /// errors.
    pub fn from_exr(bytes: &[u8], label: &str) -> Result<HdrImage, ExrError> {
        use exr::prelude::*;
        let fail = |e: exr::error::Error| ExrError { label: label.to_string(), cause: e.to_string() };
        // The header first: a corrupt or hostile one may claim any size, and the pixels are
        // allocated from it.
        let meta = exr::meta::MetaData::read_from_buffered(bytes, false).map_err(fail)?;
        for h in &meta.headers {
            let pixels = h.layer_size.width() as u64 * h.layer_size.height() as u64;
            if pixels > MAX_READ_PIXELS {
                return Err(ExrError {
                    label: label.to_string(),
                    cause: format!(
                        "a layer of {}x{} pixels is more than the {MAX_READ_PIXELS} read",
                        h.layer_size.width(),
                        h.layer_size.height()
                    ),
                });
            }
        }
        let image = read()
            .no_deep_data()
            .largest_resolution_level()
            .rgb_channels(
                |size: Vec2<usize>, _: &RgbChannels| (size, vec![[0f32; 3]; size.width() * size.height()]),
                |(size, px): &mut (Vec2<usize>, Vec<[f32; 3]>), at: Vec2<usize>, (r, g, b): (f32, f32, f32)| {
                    px[at.y() * size.width() + at.x()] = [r, g, b];
                },
            )
            .first_valid_layer()
            .all_attributes()
            .from_buffered(std::io::Cursor::new(bytes))
            .map_err(fail)?;
        let (size, rgb) = image.layer_data.channel_data.pixels;
        Ok(HdrImage { width: size.width() as u32, height: size.height() as u32, rgb })
    }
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

    /// Reads a colour PFM (either byte order); `label` names it in errors.
    pub fn from_pfm(bytes: &[u8], label: &str) -> Result<HdrImage, PfmError> {
        let bad = |why: &str| PfmError { label: label.to_string(), why: why.to_string() };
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
        if !(scale.is_finite() && scale != 0.0) {
            return Err(bad("the scale is zero or not finite"));
        }
        // Checked: a header may claim more pixels than any address space holds, and nothing
        // is allocated before the file is known to hold them.
        let n = (width as usize).checked_mul(height as usize).and_then(|p| p.checked_mul(3));
        let data = n
            .and_then(|n| n.checked_mul(4))
            .and_then(|len| bytes.get(pos..pos.checked_add(len)?))
            .ok_or_else(|| bad(&format!("the header says {width}x{height}, more pixels than the file holds")))?;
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
