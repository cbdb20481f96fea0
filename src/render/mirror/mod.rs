//! f64 mirrors of the renderer's GPU stages, formula for formula, for the tests and for
//! looking into single pixels (`sgltc debug-pixel`): each reads its inputs as its shader does.
//!
//! - [`radiance`]: `wgsl/radiance.wgsl`, the reflectors' outgoing radiance;
//! - [`chain`]: `wgsl/interreflection.wgsl` summed as `wgsl/receiver.wgsl` sums it;
//! - [`visibility`]: what stands in for the shadow maps on the CPU, a ray cast.

pub mod chain;
pub mod radiance;
pub mod visibility;
