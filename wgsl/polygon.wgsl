// #import frame
//
// Polygons in the lobe frame: orientation, and clipping at the lobe's equator z = 0.
// Mirrors src/math/polygon.rs.

// Vertices of an input polygon: 16 for the general batch entry (`MAX_POLY_VERTS` in
// src/gpu/batch.rs); pipelines that only see triangles specialise it to 3 (src/gpu/shader.rs
// `Specialisation`), which keeps the polygon arrays in registers.
const MAX_POLY_VERTS: u32 = 16u;
const MAX_CLIP_VERTS: u32 = 2u * MAX_POLY_VERTS;
// Whether the caller gives polygons already oriented counter-clockwise, degenerate ones
// dropped: the batch kernels, whose host decides both in f64 (src/math/polygon.rs
// `oriented_directions`); f32 cannot tell the winding of a huge polygon whose plane passes
// 1e-7 of its size from the shading point. The renderer's triangles are decided here.
const POLYGON_HOST_ORIENTED: bool = false;

struct Polygon {
    v: array<vec3f, MAX_CLIP_VERTS>,
    n: u32,
}

// Polygons are passed by pointer, never by value: it avoids copying their arrays, and
// dynamic indexing through a pointer is what every backend compiles best.

// Unit directions of `world` (points relative to the shading point) in the frame of the
// unit `axis`, counter-clockwise seen from outside the sphere; n = 0 when the polygon's
// plane holds the shading point.
fn polygon_local(world: ptr<function, Polygon>, axis: vec3f) -> Polygon {
    return polygon_in_frame(world, frame_basis(axis));
}

// The same in the orthonormal frame whose columns are `basis` (an ASG's tangent, bitangent
// and axis).
fn polygon_in_frame(world: ptr<function, Polygon>, basis: mat3x3f) -> Polygon {
    var out: Polygon;
    out.n = 0u;
    // Σ det(u0, u_i - u0, u_{i+1} - u0): differences first, for tiny polygons. Its sign is
    // the winding; relative to Σ |u_i - u0| |u_{i+1} - u0| it is the sine of the polygon's
    // flatness as seen from the origin, and below 1e-5 (f32 noise) the polygon is flat.
    let n = (*world).n;
    if (POLYGON_HOST_ORIENTED) {
        for (var i = 0u; i < n; i++) {
            out.v[i] = normalize((*world).v[i]) * basis;
        }
        out.n = n;
        return out;
    }
    let u0 = normalize((*world).v[0]);
    var volume = 0.0;
    var scale = 0.0;
    for (var i = 1u; i + 1u < n; i++) {
        let e1 = normalize((*world).v[i]) - u0;
        let e2 = normalize((*world).v[i + 1u]) - u0;
        volume += dot(u0, cross(e1, e2));
        scale += length(e1) * length(e2);
    }
    if (!(abs(volume) > 1e-5 * scale)) {
        return out;
    }
    let flip = volume < 0.0;
    for (var i = 0u; i < n; i++) {
        let j = select(i, n - 1u - i, flip);
        out.v[i] = normalize((*world).v[j]) * basis;
    }
    out.n = n;
    return out;
}

fn polygon_equator_crossing(a: vec3f, b: vec3f) -> vec3f {
    let t = a.z / (a.z - b.z);
    let p = a + (b - a) * t;
    return vec3f(p.x, p.y, 0.0);
}

// Sutherland–Hodgman against z >= 0 (upper) or z < 0 (lower). The clipped polygon's edges
// are the Upper (or Lower) and Horizon pieces of src/math/polygon.rs, in the same order.
fn polygon_clip(p: ptr<function, Polygon>, upper: bool) -> Polygon {
    var out: Polygon;
    out.n = 0u;
    let n = (*p).n;
    for (var i = 0u; i < n; i++) {
        let a = (*p).v[i];
        let b = (*p).v[(i + 1u) % n];
        let a_in = (a.z >= 0.0) == upper;
        let b_in = (b.z >= 0.0) == upper;
        if (a_in != b_in) {
            out.v[out.n] = polygon_equator_crossing(a, b);
            out.n++;
        }
        if (b_in) {
            out.v[out.n] = b;
            out.n++;
        }
    }
    return out;
}
