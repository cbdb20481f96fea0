//! sgltc: one-bounce glossy interreflection with spherical Gaussians (SGs) and linearly
//! transformed cosines (LTCs), after Okada & Iwasaki, on WebGPU.
//!
//! - [`math`]: the integrals, in f64, with no GPU dependency;
//! - [`gpu`]: the same integrals in WGSL (`wgsl/`), run through wgpu.

pub mod accuracy;
pub mod app;
pub mod gpu;
pub mod math;
pub mod plot;
pub mod render;
pub mod scene;
#[cfg(target_arch = "wasm32")]
pub mod web;
