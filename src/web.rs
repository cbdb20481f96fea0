//! The browser entry: the same viewer ([`crate::app`]) on a canvas, through eframe's web
//! runner and the browser's WebGPU. `web/index.html` checks for WebGPU first and says so on
//! the page when it is missing; this module reports progress back to the page through
//! `document.body.dataset` (`frames`, `image`, `scene`, `message`, `adapter`, `fatal`),
//! which the browser test waits on.

use crate::app::options::ViewerOptions;
use crate::app::{wgpu_options, FrameSignal, Outcome, ViewerApp};
use std::sync::{Arc, Mutex};
use wasm_bindgen::prelude::*;

/// Starts the viewer on `canvas` with the page's options (JSON, see
/// [`ViewerOptions::from_json`]).
#[wasm_bindgen]
pub async fn start(canvas: web_sys::HtmlCanvasElement, options: String) -> Result<(), JsValue> {
    // Warnings and errors reach the console (and so fail the browser test); nothing below.
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    let options = ViewerOptions::from_json(&options).map_err(|e| JsValue::from_str(&e.to_string()))?;
    let web_options = eframe::WebOptions { wgpu_options: wgpu_options(), ..Default::default() };
    let outcome: Outcome = Arc::new(Mutex::new(None));
    eframe::WebRunner::new()
        .start(
            canvas,
            web_options,
            Box::new(move |cc| Ok(Box::new(ViewerApp::new(cc, options, outcome).with_hook(Box::new(set_page_signal))))),
        )
        .await
}

/// Mirrors the viewer's state into `data-*` attributes of the page's body.
fn set_page_signal(s: &FrameSignal) {
    let Some(body) = web_sys::window().and_then(|w| w.document()).and_then(|d| d.body()) else { return };
    let data = body.dataset();
    let _ = data.set("frames", &s.frames.to_string());
    if let Some([x, y, w, h]) = s.image_rect {
        let _ = data.set("image", &format!("{x} {y} {w} {h}"));
    }
    let _ = data.set("scene", &s.scene);
    let _ = data.set("message", &s.message);
    let _ = data.set("adapter", &s.adapter);
    if let Some(f) = &s.fatal {
        let _ = data.set("fatal", f);
    }
}
