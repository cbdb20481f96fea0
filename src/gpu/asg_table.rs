//! Packs the ASG→LTC table ([`crate::math::asg_table`]) into the uniform `asg_table` of
//! `wgsl/bindings/tables.wgsl`, which `wgsl/asg_table.wgsl` looks up.

use super::GpuError;
use crate::math::asg_table::AsgTable;

/// Cells the uniform can hold (`ASG_TABLE_MAX_CELLS` in `wgsl/bindings/tables.wgsl`).
pub const MAX_CELLS: usize = 320;

/// Two header rows then three `vec4` rows per cell, padded to the WGSL array's fixed length.
pub fn pack(table: &AsgTable) -> Result<Vec<[f32; 4]>, GpuError> {
    let n = table.cells.len();
    if n > MAX_CELLS {
        return Err(GpuError::Unsupported(format!("ASG→LTC table has {n} cells; the GPU layout holds {MAX_CELLS}")));
    }
    let mut rows = vec![[0.0f32; 4]; 2 + 3 * MAX_CELLS];
    rows[0] = [
        table.log2_lambda_min as f32,
        table.lambda_per_octave as f32,
        table.lambda_count as f32,
        table.ratio_count as f32,
    ];
    rows[1] = [table.log2_ratio_min as f32, 0.0, 0.0, 0.0];
    for (k, c) in table.cells.iter().enumerate() {
        let base = 2 + 3 * k;
        let w = c.taylor_w;
        rows[base] = [
            (c.paper_ax * c.lambda.sqrt()) as f32,
            (c.paper_ay * c.mu.sqrt()) as f32,
            c.taylor_ux as f32,
            c.taylor_uy as f32,
        ];
        rows[base + 1] = [w[0] as f32, w[1] as f32, w[2] as f32, w[3] as f32];
        rows[base + 2] = [w[4] as f32, c.cosine_w as f32, 0.0, 0.0];
    }
    Ok(rows)
}
