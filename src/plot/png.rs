//! Crash-safe PNG output.
//!
//! Figures are often written by long runs and read by other tools (viewers,
//! CI diffing) while those runs go on. Writing to a temporary file in the
//! destination directory and renaming it over the target means readers see
//! either the old file or the complete new one, never a truncated PNG.

use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use image::codecs::png::PngEncoder;
use image::{ImageBuffer, ImageEncoder, Pixel, PixelWithColorType};

use super::error::PlotError;

/// Writes `img` as a PNG at `path` atomically (temporary file + rename).
///
/// Works for any 8-bit pixel type the PNG encoder knows, in particular
/// [`image::RgbImage`] and [`image::RgbaImage`]. On any error nothing is left
/// behind: an existing file at `path` is untouched and the temporary file is
/// removed.
pub fn write_png_atomic<P>(path: &Path, img: &ImageBuffer<P, Vec<u8>>) -> Result<(), PlotError>
where
    P: Pixel<Subpixel = u8> + PixelWithColorType,
{
    let target = Target::resolve(path)?;
    // Encode in memory first so encoder errors never touch the filesystem.
    let mut bytes = Vec::new();
    PngEncoder::new(&mut bytes)
        .write_image(img.as_raw(), img.width(), img.height(), P::COLOR_TYPE)
        .map_err(|source| PlotError::Encode { path: path.to_path_buf(), source })?;
    target.write(&bytes)
}

/// Counter making temporary names unique between threads of one process.
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// A validated destination: the final path and its temporary sibling.
struct Target {
    path: PathBuf,
    temp: PathBuf,
}

impl Target {
    fn resolve(path: &Path) -> Result<Self, PlotError> {
        let name = path.file_name().ok_or_else(|| PlotError::InvalidPath { path: path.to_path_buf() })?;
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        if !dir.is_dir() {
            return Err(PlotError::MissingDirectory { path: path.to_path_buf(), dir: dir.to_path_buf() });
        }
        let unique = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
        let mut temp_name = std::ffi::OsString::from(".");
        temp_name.push(name);
        temp_name.push(format!(".{}.{unique}.tmp", std::process::id()));
        Ok(Target { path: path.to_path_buf(), temp: dir.join(temp_name) })
    }

    fn write(&self, bytes: &[u8]) -> Result<(), PlotError> {
        let io_error = |action| {
            let path = self.path.clone();
            move |source| PlotError::Io { path, action, source }
        };
        // create_new: never clobber (and later delete) a file we did not create.
        let file = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&self.temp)
            .map_err(io_error("creating temporary file"))?;
        let guard = TempGuard(&self.temp);
        write_all_synced(file, bytes).map_err(io_error("writing temporary file"))?;
        fs::rename(&self.temp, &self.path).map_err(io_error("renaming temporary file"))?;
        // The temporary name is gone now; defuse the cleanup.
        std::mem::forget(guard);
        Ok(())
    }
}

/// Writes and fsyncs, so the rename never publishes data still in flight.
fn write_all_synced(mut file: File, bytes: &[u8]) -> std::io::Result<()> {
    file.write_all(bytes)?;
    file.sync_all()
}

/// Removes the temporary file when dropped, i.e. on every early return.
struct TempGuard<'a>(&'a Path);

impl Drop for TempGuard<'_> {
    fn drop(&mut self) {
        // Best effort: the original error is more useful than a cleanup error.
        let _ = fs::remove_file(self.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::{Rgb, RgbImage, Rgba, RgbaImage};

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
        assert!(matches!(err, PlotError::Io { action: "renaming temporary file", .. }), "{err}");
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
        assert!(matches!(err, PlotError::MissingDirectory { .. }));
        let msg = err.to_string();
        assert!(msg.contains("x.png") && msg.contains("does not exist"), "{msg}");
        assert!(dir.entries().is_empty());
        let err = write_png_atomic(Path::new("/"), &RgbImage::new(2, 2)).expect_err("not a file");
        assert!(matches!(err, PlotError::InvalidPath { .. }));
    }
}
