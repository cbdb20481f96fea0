//! sgltc: one-bounce glossy interreflection with spherical Gaussians (SGs) and linearly
//! transformed cosines (LTCs), after Okada & Iwasaki, on WebGPU.
//!
//! - [`math`]: the integrals, in f64, with no GPU dependency;
//! - [`gpu`]: the same integrals in WGSL (`wgsl/`), run through wgpu.

pub mod accuracy;
#[cfg(feature = "app")]
pub mod app;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod math;
#[cfg(feature = "plot")]
pub mod plot;
#[cfg(feature = "gpu")]
pub mod render;
#[cfg(feature = "scene")]
pub mod scene;
#[cfg(all(feature = "app", target_arch = "wasm32"))]
pub mod web;
