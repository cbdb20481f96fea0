// Orthonormal frame around a unit axis (Duff et al., JCGT 2017).
// Mirrors src/math/frame.rs.

// Columns: the tangent, the bitangent and n.
fn frame_basis(n: vec3f) -> mat3x3f {
    let s = select(-1.0, 1.0, n.z >= 0.0);
    let a = -1.0 / (s + n.z);
    let b = n.x * n.y * a;
    let t = vec3f(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
    let bt = vec3f(b, s + n.y * n.y * a, -n.y);
    return mat3x3f(t, bt, n);
}

fn frame_to_local(v: vec3f, n: vec3f) -> vec3f {
    return v * frame_basis(n);
}

// The inverse of frame_to_local.
fn frame_to_world(v: vec3f, n: vec3f) -> vec3f {
    return frame_basis(n) * v;
}
