//! Linear images and writing them: PFM (linear radiance, for comparisons), the error
//! figures, and files written through a temporary file, so a failure never leaves a partial
//! file. No GPU here (reading images back is `Renderer::read_hdr` and friends).

use thiserror::Error;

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
