// Depth of every mesh from one cube face of one light (matrix at a dynamic offset).

struct FaceMatrix {
    view_proj: mat4x4f,
}

// At a dynamic offset per face (src/render/passes/shadow.rs).
@group(3) @binding(0) var<uniform> face: FaceMatrix;

@vertex
fn vs(@location(0) position: vec3f) -> @builtin(position) vec4f {
    return face.view_proj * vec4f(position, 1.0);
}
