//! The GPU side: device set-up, WGSL module composition and reflection, bind groups built
//! from the WGSL, the fitted tables on the GPU, and the batch integrators. No mathematics
//! lives here that is not in `wgsl/`.
//!
//! - [`shader`]: the WGSL modules and their composition into specialised entry shaders;
//! - [`reflect`]: what naga reads of a composed shader (bindings, entry points, constants);
//! - [`bind`]: bind-group layouts from that reading, resources bound by name and checked;
//! - [`tables`] with [`sg_table`], [`ggx_table`] and [`asg_table`]: the fitted tables as uniforms;
//! - [`context`]: adapter and device, blocking readback, timestamp queries;
//! - [`errors`]: [`GpuError`], and wgpu's validation errors caught in error scopes;
//! - [`batch`] with [`dispatch`]: the WGSL integrators over batches of polygons.

pub mod asg_table;
#[cfg(not(target_arch = "wasm32"))]
pub mod batch;
pub mod bind;
pub mod context;
#[cfg(not(target_arch = "wasm32"))]
pub mod dispatch;
pub mod errors;
pub mod ggx_table;
pub mod reflect;
pub mod sg_table;
pub mod shader;
pub mod tables;

pub use context::Gpu;
pub use errors::GpuError;
