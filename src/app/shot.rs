//! Screenshots of the image as it is on screen: egui captures the whole window (what the
//! user sees, after egui's own colour handling), and the image's rectangle is cut out of it.
//! So a screenshot checks the display path too, not only the render target.

use super::error::AppError;
use std::sync::{Arc, Mutex};

/// The rectangle of the image in physical pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    /// Left edge, in pixels from the window's left.
    pub x: u32,
    /// Top edge, in pixels from the window's top.
    pub y: u32,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// A requested capture, filled in by egui's callback after the next frame.
#[derive(Default)]
pub struct Capture {
    slot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
    pending: bool,
}

impl Capture {
    /// Asks egui for a capture of the whole window after the next frame; [`Capture::take`] collects it.
    pub fn request(&mut self, ctx: &egui::Context) {
        let slot = self.slot.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            repaint.request_repaint();
        });
        self.pending = true;
    }

    /// Whether a capture was requested and has not been taken yet.
    pub fn pending(&self) -> bool {
        self.pending
    }

    /// The window image, once it has arrived.
    pub fn take(&mut self) -> Option<Arc<egui::ColorImage>> {
        let image = self.slot.lock().ok()?.take()?;
        self.pending = false;
        Some(image)
    }
}

/// The window image as RGB.
pub fn window_rgb(image: &egui::ColorImage) -> image::RgbImage {
    let [w, h] = image.size;
    image::RgbImage::from_fn(w as u32, h as u32, |x, y| {
        let c = image.pixels[y as usize * w + x as usize];
        image::Rgb([c.r(), c.g(), c.b()])
    })
}

/// `rect` cut out of the window image; `Err` if it does not lie inside.
pub fn crop(image: &egui::ColorImage, rect: PixelRect) -> Result<image::RgbImage, AppError> {
    let [w, h] = image.size;
    if rect.x as usize + rect.width as usize > w || rect.y as usize + rect.height as usize > h {
        return Err(AppError::Screenshot(format!(
            "the image ({}x{} at {},{}) is not inside the {w}x{h} window; make the window larger",
            rect.width, rect.height, rect.x, rect.y
        )));
    }
    Ok(image::imageops::crop_imm(&window_rgb(image), rect.x, rect.y, rect.width, rect.height).to_image())
}

/// PNG bytes of an image.
pub fn png_bytes(img: &image::RgbImage) -> Result<Vec<u8>, AppError> {
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png).map_err(|e| AppError::Screenshot(e.to_string()))?;
    Ok(out.into_inner())
}

/// Saves natively (through a temporary file), downloads in the browser.
#[cfg(not(target_arch = "wasm32"))]
pub fn save(img: &image::RgbImage, path: &std::path::Path) -> Result<String, AppError> {
    crate::plot::write_png_atomic(path, img).map_err(|e| AppError::Screenshot(e.to_string()))?;
    Ok(format!("saved {}", path.display()))
}

/// Saves natively (through a temporary file), downloads in the browser.
#[cfg(target_arch = "wasm32")]
pub fn save(img: &image::RgbImage, path: &std::path::Path) -> Result<String, AppError> {
    use wasm_bindgen::JsCast;
    let bytes = png_bytes(img)?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "sgltc.png".into());
    let fail = |e: wasm_bindgen::JsValue| AppError::Screenshot(format!("download failed: {e:?}"));
    let array = js_sys::Uint8Array::from(bytes.as_slice());
    let parts = js_sys::Array::of1(&array);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("image/png");
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let document =
        web_sys::window().and_then(|w| w.document()).ok_or_else(|| AppError::Screenshot("no document".into()))?;
    let a: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(fail)?
        .dyn_into()
        .map_err(|_| AppError::Screenshot("no anchor element".into()))?;
    a.set_href(&url);
    a.set_download(&name);
    a.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(format!("downloaded {name}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crops_inside_only() {
        let mut img = egui::ColorImage::filled([4, 3], egui::Color32::BLACK);
        img.pixels[4 + 2] = egui::Color32::from_rgb(10, 20, 30);
        let c = crop(&img, PixelRect { x: 2, y: 1, width: 2, height: 2 }).unwrap();
        assert_eq!(c.get_pixel(0, 0).0, [10, 20, 30]);
        assert!(crop(&img, PixelRect { x: 3, y: 0, width: 2, height: 1 }).is_err());
    }
}
