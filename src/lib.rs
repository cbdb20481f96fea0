//! sgltc: one-bounce glossy interreflection with spherical Gaussians (SGs) and linearly
//! transformed cosines (LTCs), after Okada & Iwasaki, on WebGPU.
//!
//! The method and its mathematics are in `docs/method.md`; the layers, each a cargo feature
//! on top of the ones before it:
//!
//! - [`math`] (no features): the integrals and the fitted tables, in f64, with no GPU;
//! - `scene`: OBJ/MTL and scene files, the built-in room;
//! - `plot`: offline figures as PNG;
//! - `gpu`: the same integrals in WGSL (`wgsl/`), the bind groups built from it, and the
//!   renderer (`render::Renderer`), on any wgpu device;
//! - `app`: the egui viewer, native and in the browser; `cli`: the `sgltc` command line.
//!
//! The integral the method is about: an SG over the spherical triangle a reflector triangle
//! subtends, exactly and by the paper's one-LTC fit and by sgltc's `taylor` method:
//!
//! ```
//! use glam::DVec3;
//! use sgltc::math::method::{integrate, Method};
//! use sgltc::math::polygon::Case;
//! use sgltc::math::sg_table::SgTable;
//!
//! let table = SgTable::embedded().expect("the embedded table is valid");
//! // exp(40 (μ·ω − 1)) around +z over a small triangle near the lobe's axis.
//! let vertices = vec![DVec3::new(0.1, 0.0, 1.0), DVec3::new(0.0, 0.2, 1.0), DVec3::new(-0.1, -0.1, 1.0)];
//! let case = Case::new(40.0, DVec3::Z, vertices).expect("a valid case");
//! let exact = integrate(Method::Exact, &case, &table);
//! let total = sgltc::math::sg::lobe_total(40.0);
//! for method in [Method::Ltc, Method::Taylor] {
//!     let error = (integrate(method, &case, &table) - exact).abs() / total;
//!     assert!(error < 0.05, "{method:?}: {error}");
//! }
//! assert!((integrate(Method::Taylor, &case, &table) - exact).abs() < 1e-3 * total);
//! ```
#![cfg_attr(
    feature = "gpu",
    doc = r#"
With the `gpu` feature, a host that has a wgpu device renders the built-in room like this
(the viewer does the same on eframe's device):

```no_run
# fn show(device: &wgpu::Device, queue: &wgpu::Queue) -> Result<(), sgltc::render::RenderError> {
use sgltc::render::{Mode, Output, Renderer, RendererOptions, Settings};
let scene = sgltc::scene::default_scene::load().expect("the built-in room");
let mut renderer = Renderer::new(device, queue, RendererOptions::new(scene, 320, 240))?;
renderer.render(&Settings { mode: Mode::Taylor, output: Output::Full, ..Default::default() })?;
let _texture = renderer.display_view(); // Rgba8Unorm holding sRGB-encoded values
# Ok(()) }
```
"#
)]
#![warn(missing_docs)]

pub mod accuracy;
#[cfg(feature = "app")]
pub mod app;
pub mod files;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod math;
#[cfg(feature = "plot")]
pub mod plot;
#[cfg(all(feature = "progress", not(target_arch = "wasm32")))]
pub mod progress;
#[cfg(feature = "gpu")]
pub mod render;
#[cfg(feature = "scene")]
pub mod scene;
#[cfg(all(feature = "app", target_arch = "wasm32"))]
pub mod web;
