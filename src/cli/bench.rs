//! `sgltc bench`: frame cost per mode, on the default scene and synthetic scenes.

use super::Failure;
use std::path::Path;

pub fn run(_json: &Path, _frames: usize, _size: &str, _max_triangles: u32) -> Result<(), Failure> {
    Err(Failure::Runtime("bench: not written yet".into()))
}
