//! The viewer's camera: orbit around a target, pan the target, zoom the distance.
//!
//! Kept as (target, yaw, pitch, distance) rather than as eye/target so that dragging can
//! never roll the camera or flip it over the pole.

use crate::scene::Camera;
use glam::Vec3;

/// Pitch stays this far from the poles, where `look_at` with up = +y degenerates.
const MAX_PITCH: f32 = 1.5;

/// The viewer's camera as target, yaw, pitch and distance; up is always +y.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// The point orbited and looked at (scene units).
    pub target: Vec3,
    /// Rotation about +y, radians; 0 looks along −z.
    pub yaw: f32,
    /// Elevation of the eye above the target, radians.
    pub pitch: f32,
    /// Distance from the target to the eye (scene units).
    pub distance: f32,
    /// Vertical field of view in degrees.
    pub fov_y: f32,
}

impl Orbit {
    /// The orbit that reproduces `camera` exactly (up is taken as +y, as in every scene file
    /// default).
    pub fn from_camera(camera: &Camera) -> Orbit {
        let offset = camera.eye - camera.target;
        let distance = offset.length().max(1e-6);
        let pitch = (offset.y / distance).clamp(-1.0, 1.0).asin();
        let yaw = offset.x.atan2(offset.z);
        Orbit { target: camera.target, yaw, pitch, distance, fov_y: camera.fov_y }
    }

    /// The scene camera at this orbit: the eye `distance` from the target, up +y.
    pub fn camera(&self) -> Camera {
        let dir = Vec3::new(self.pitch.cos() * self.yaw.sin(), self.pitch.sin(), self.pitch.cos() * self.yaw.cos());
        Camera { eye: self.target + dir * self.distance, target: self.target, up: Vec3::Y, fov_y: self.fov_y }
    }

    /// Rotates by a drag of `(dx, dy)` in units of the image height.
    pub fn rotate(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * std::f32::consts::PI;
        self.pitch = (self.pitch + dy * std::f32::consts::PI).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// Moves the target in the image plane by a drag of `(dx, dy)` image heights, so that the
    /// point under the cursor at the target's depth follows the cursor.
    pub fn pan(&mut self, dx: f32, dy: f32) {
        let cam = self.camera();
        let forward = (cam.target - cam.eye).normalize_or_zero();
        let right = forward.cross(Vec3::Y).normalize_or_zero();
        let up = right.cross(forward);
        let height = 2.0 * self.distance * (0.5 * self.fov_y.to_radians()).tan();
        self.target += (-dx * right + dy * up) * height;
    }

    /// Scales the distance by `factor` (> 1 moves away), within sane bounds of `extent`.
    pub fn zoom(&mut self, factor: f32, extent: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance * factor).clamp(extent * 1e-3, extent * 50.0);
        }
    }

    /// Turns by `angle` radians about the target (the `--animate orbit` benchmark).
    pub fn spin(&mut self, angle: f32) {
        self.yaw += angle;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_a_camera() {
        let cam =
            Camera { eye: Vec3::new(0.0, 1.55, 6.4), target: Vec3::new(0.0, 1.15, 0.0), up: Vec3::Y, fov_y: 45.0 };
        let back = Orbit::from_camera(&cam).camera();
        assert!((back.eye - cam.eye).length() < 1e-5, "{:?}", back.eye);
        assert_eq!(back.target, cam.target);
    }

    #[test]
    fn drags_keep_distance_and_pitch_bounds() {
        let mut o = Orbit { target: Vec3::ZERO, yaw: 0.0, pitch: 0.0, distance: 3.0, fov_y: 45.0 };
        o.rotate(0.3, 10.0);
        assert!(o.pitch <= MAX_PITCH);
        assert!(((o.camera().eye - o.target).length() - 3.0).abs() < 1e-5);
        let before = o.target;
        o.pan(0.1, 0.0);
        assert!((o.target - before).length() > 0.0);
        o.zoom(0.0, 1.0);
        assert_eq!(o.distance, 3.0, "a zero factor is ignored");
    }
}
