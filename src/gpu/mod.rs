//! The GPU side: wgpu device set-up, WGSL module composition, and the pipelines that run
//! the WGSL integrators. No mathematics lives here that is not in `wgsl/`.

pub mod batch;
pub mod context;
pub mod dispatch;
pub mod ggx_table;
pub mod shader;
pub mod sg_table;

pub use context::{Gpu, GpuError};
