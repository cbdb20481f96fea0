//! Index ranges read at a dynamic offset (`IndexRange` of `wgsl/scene_types.wgsl`): the
//! receiver passes' chunks of triangles or list entries, the cluster pass's levels. One
//! uniform buffer holds them all; dispatch `k` binds range `k`.

use bytemuck::{Pod, Zeroable};

/// Dynamic-offset stride (WebGPU's minimum uniform offset alignment).
pub const RANGE_STRIDE: u64 = 256;

/// `IndexRange` of `wgsl/scene_types.wgsl`: indices `[first, last)`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Pod, Zeroable)]
pub struct IndexRange {
    /// First index.
    pub first: u32,
    /// One past the last.
    pub last: u32,
}

/// A uniform buffer with room for `count` ranges.
pub fn range_buffer(device: &wgpu::Device, label: &str, count: u32) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: count.max(1) as u64 * RANGE_STRIDE,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Writes `ranges` into `buffer`, one per stride.
pub fn write_ranges(queue: &wgpu::Queue, buffer: &wgpu::Buffer, ranges: &[IndexRange]) {
    if ranges.is_empty() {
        return;
    }
    let mut bytes = vec![0u8; ranges.len() * RANGE_STRIDE as usize];
    for (k, range) in ranges.iter().enumerate() {
        let at = k * RANGE_STRIDE as usize;
        bytes[at..at + size_of::<IndexRange>()].copy_from_slice(bytemuck::bytes_of(range));
    }
    queue.write_buffer(buffer, 0, &bytes);
}

/// The dynamic offset of range `k`.
pub fn range_offset(k: u32) -> u32 {
    (k as u64 * RANGE_STRIDE) as u32
}
