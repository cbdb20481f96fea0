//! Crash-safe PNG output.
//!
//! Figures are often written by long runs and read by other tools (viewers,
//! CI diffing) while those runs go on; the bytes are written by
//! [`crate::files::write_atomic`], so readers see either the old file or the
//! complete new one, never a truncated PNG.

use std::path::Path;

use image::codecs::png::PngEncoder;
use image::{ImageBuffer, ImageEncoder, Pixel, PixelWithColorType};

use super::error::PlotError;

/// Writes `img` as a PNG at `path` atomically ([`crate::files::write_atomic`]).
///
/// Works for any 8-bit pixel type the PNG encoder knows, in particular
/// [`image::RgbImage`] and [`image::RgbaImage`]. On any error nothing is left
/// behind: an existing file at `path` is untouched.
pub fn write_png_atomic<P>(path: &Path, img: &ImageBuffer<P, Vec<u8>>) -> Result<(), PlotError>
where
    P: Pixel<Subpixel = u8> + PixelWithColorType,
{
    // Encode in memory first so encoder errors never touch the filesystem.
    let mut bytes = Vec::new();
    PngEncoder::new(&mut bytes)
        .write_image(img.as_raw(), img.width(), img.height(), P::COLOR_TYPE)
        .map_err(|source| PlotError::Encode { path: path.to_path_buf(), source })?;
    Ok(crate::files::write_atomic(path, &bytes)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::{Rgb, RgbImage, Rgba, RgbaImage};
    use std::fs;
    use std::path::PathBuf;
    use std::sync::atomic::{AtomicU64, Ordering};

    static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

    /// Fresh empty directory under the system temp dir, removed on drop.
    struct Scratch(PathBuf);

    impl Scratch {
        fn new(tag: &str) -> Self {
            let unique = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
            let dir = std::env::temp_dir().join(format!("plot-png-test-{tag}-{}-{unique}", std::process::id()));
            let _ = fs::remove_dir_all(&dir);
            fs::create_dir_all(&dir).expect("create scratch dir");
            Scratch(dir)
        }

        fn entries(&self) -> Vec<String> {
            let mut names: Vec<String> = fs::read_dir(&self.0)
                .expect("read scratch dir")
                .map(|e| e.expect("dir entry").file_name().to_string_lossy().into_owned())
                .collect();
            names.sort();
            names
        }
    }

    impl Drop for Scratch {
        fn drop(&mut self) {
            let _ = fs::remove_dir_all(&self.0);
        }
    }

    #[test]
    fn writes_rgb_and_rgba_pngs_that_decode() {
        let dir = Scratch::new("ok");
        let rgb = RgbImage::from_pixel(3, 2, Rgb([10, 20, 30]));
        let rgba = RgbaImage::from_pixel(2, 3, Rgba([1, 2, 3, 128]));
        write_png_atomic(&dir.0.join("a.png"), &rgb).expect("write rgb");
        write_png_atomic(&dir.0.join("b.png"), &rgba).expect("write rgba");
        assert_eq!(dir.entries(), ["a.png", "b.png"]);
        let back = image::open(dir.0.join("a.png")).expect("decode").to_rgb8();
        assert_eq!(back, rgb);
        let back = image::open(dir.0.join("b.png")).expect("decode").to_rgba8();
        assert_eq!(back, rgba);
        // Overwriting an existing file works too.
        write_png_atomic(&dir.0.join("a.png"), &RgbImage::new(1, 1)).expect("overwrite");
        assert_eq!(dir.entries(), ["a.png", "b.png"]);
    }

    #[test]
    fn failed_rename_leaves_no_file_behind() {
        let dir = Scratch::new("rename");
        // A directory at the target path makes the final rename fail.
        let target = dir.0.join("figure.png");
        fs::create_dir(&target).expect("create blocking dir");
        fs::write(target.join("keep"), b"x").expect("populate blocking dir");
        let err = write_png_atomic(&target, &RgbImage::new(4, 4)).expect_err("must fail");
        assert!(matches!(err, PlotError::Write(_)), "{err}");
        assert!(err.to_string().contains("figure.png"), "{err}");
        assert_eq!(dir.entries(), ["figure.png"]);
        assert!(target.is_dir());
    }

    #[test]
    fn encode_failure_creates_nothing() {
        let dir = Scratch::new("encode");
        let err =
            write_png_atomic(&dir.0.join("empty.png"), &RgbImage::new(0, 0)).expect_err("zero-sized PNG must fail");
        assert!(matches!(err, PlotError::Encode { .. }), "{err}");
        assert!(dir.entries().is_empty());
    }

    #[test]
    fn missing_directory_is_a_clear_error() {
        let dir = Scratch::new("missing");
        let path = dir.0.join("no/such/dir/x.png");
        let err = write_png_atomic(&path, &RgbImage::new(2, 2)).expect_err("must fail");
        assert!(matches!(&err, PlotError::Write(w) if w.bad_path));
        let msg = err.to_string();
        assert!(msg.contains("x.png") && msg.contains("does not exist"), "{msg}");
        assert!(dir.entries().is_empty());
        let err = write_png_atomic(Path::new("/"), &RgbImage::new(2, 2)).expect_err("not a file");
        assert!(matches!(&err, PlotError::Write(w) if w.bad_path));
    }
}
