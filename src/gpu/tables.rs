//! The fitted tables on the GPU: bind group 0 ([`super::bind::TABLES`]) of the renderer and
//! of the batch integrators.
//!
//! The SG table's one path from disk to shader: `assets/sg_table.json` → parsed and checked
//! by [`crate::math::sg_table::SgTable`] (embedded in the binary) → packed into rows by
//! [`super::sg_table::pack`] → a uniform buffer here, bound by name as `sg_table` of
//! `wgsl/bindings/tables.wgsl` → looked up by `wgsl/sg_table.wgsl`.

use super::bind::SetLayouts;
use super::{asg_table, ggx_table, sg_table, GpuError};
use crate::math::asg_table::AsgTable;
use crate::math::ggx_table::GgxTable;
use crate::math::sg_table::SgTable;
use wgpu::util::DeviceExt;

/// The tables' uniform buffers and their bind group.
#[derive(Debug)]
pub struct Tables {
    /// The SG→LTC table.
    pub sg: wgpu::Buffer,
    /// The GGX LTC table.
    pub ggx: wgpu::Buffer,
    /// The ASG→LTC table (always the embedded one).
    pub asg: wgpu::Buffer,
    /// Group 0.
    pub group: wgpu::BindGroup,
}

impl Tables {
    /// Uploads `sg`, `ggx` and the embedded ASG table, and binds them.
    pub fn new(device: &wgpu::Device, sets: &SetLayouts, sg: &SgTable, ggx: &GgxTable) -> Result<Tables, GpuError> {
        let uniform = |label, rows: Vec<[f32; 4]>| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytemuck::cast_slice(&rows),
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            })
        };
        let sg = uniform("sg_table", sg_table::pack(sg)?);
        let ggx = uniform("ggx_table", ggx_table::pack(ggx)?);
        let asg_table = AsgTable::embedded().map_err(|e| GpuError::Unsupported(e.to_string()))?;
        let asg = uniform("asg_table", asg_table::pack(&asg_table)?);
        let group = sets.sets[0].bind(
            device,
            &[
                ("sg_table", sg.as_entire_binding()),
                ("ggx_table", ggx.as_entire_binding()),
                ("asg_table", asg.as_entire_binding()),
            ],
        )?;
        Ok(Tables { sg, ggx, asg, group })
    }

    /// The embedded tables.
    pub fn embedded(device: &wgpu::Device, sets: &SetLayouts) -> Result<Tables, GpuError> {
        let sg = SgTable::embedded().map_err(|e| GpuError::Unsupported(e.to_string()))?;
        Tables::new(device, sets, &sg, crate::math::ggx_table::embedded_table())
    }
}
