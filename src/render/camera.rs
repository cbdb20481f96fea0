//! Camera matrices (WebGPU clip space: z in [0, 1]).

use crate::scene::Camera;
use glam::{Mat4, Vec3};

/// The view-projection for an image of aspect `width / height`; near and far planes bracket a
/// scene of size `extent`.
pub fn view_proj(camera: &Camera, aspect: f32, extent: f32) -> Mat4 {
    let view = glam::camera::rh::view::look_at_mat4(camera.eye, camera.target, camera.up);
    let near = (extent * 0.002).max(1e-4);
    let proj = glam::camera::rh::proj::directx::perspective(camera.fov_y.to_radians(), aspect, near, extent * 20.0);
    proj * view
}

/// The six cube-face view-projections of a point light at `p` (+x, −x, +y, −y, +z, −z, as
/// `shadow_face` in `wgsl/shadow.wgsl` picks them).
pub fn cube_faces(p: Vec3, extent: f32) -> [Mat4; 6] {
    let proj =
        glam::camera::rh::proj::directx::perspective(std::f32::consts::FRAC_PI_2, 1.0, extent * 0.002, extent * 4.0);
    let face = |dir: Vec3, up: Vec3| proj * glam::camera::rh::view::look_at_mat4(p, p + dir, up);
    [
        face(Vec3::X, -Vec3::Y),
        face(-Vec3::X, -Vec3::Y),
        face(Vec3::Y, Vec3::Z),
        face(-Vec3::Y, -Vec3::Z),
        face(Vec3::Z, -Vec3::Y),
        face(-Vec3::Z, -Vec3::Y),
    ]
}
