// #import bindings/occluders
//
// Rays against the scene's triangles through their bounding-volume hierarchy
// (src/scene/bvh.rs builds it; `Bvh::closest_hit` there is the host's twin of
// occlusion_closest). Triangles are met from either side.

// Nodes one traversal may hold waiting: the hierarchy's depth is log2(triangles / 4) + 1.
const OCCLUSION_STACK: u32 = 40u;
// Nodes one traversal visits at most (a guard: a traversal ends whatever the data).
const OCCLUSION_MAX_VISITS: u32 = 4096u;

struct OcclusionHit {
    // Distance along the ray; negative for no hit.
    t: f32,
    // The reflector piece met, or -1 (no hit, or a triangle that only blocks).
    reflector: i32,
}

// 1/d with components below 1e-30 in size taken as ±1e-30 (`bvh::safe_recip`).
fn occlusion_recip(d: vec3f) -> vec3f {
    let s = select(vec3f(-1.0), vec3f(1.0), d >= vec3f(0.0));
    return 1.0 / select(d, s * 1e-30, abs(d) < vec3f(1e-30));
}

// Whether the ray (o, 1/d = inv) meets the box before `far` (`bvh::slab`).
fn occlusion_slab(lo: vec3f, hi: vec3f, o: vec3f, inv: vec3f, far: f32) -> bool {
    let a = (lo - o) * inv;
    let b = (hi - o) * inv;
    let lo_t = min(a, b);
    let hi_t = max(a, b);
    let near = max(max(max(lo_t.x, lo_t.y), lo_t.z), 0.0);
    let exit = min(min(min(hi_t.x, hi_t.y), hi_t.z), far);
    return near <= exit;
}

// The distance along (o, d) to triangle (a, b, c) from either side, negative when the ray
// misses it or meets it behind o (Möller & Trumbore; `bvh::ray_triangle`).
fn occlusion_ray_triangle(a: vec3f, b: vec3f, c: vec3f, o: vec3f, d: vec3f) -> f32 {
    let e1 = b - a;
    let e2 = c - a;
    let p = cross(d, e2);
    let det = dot(e1, p);
    if (det == 0.0) {
        return -1.0;
    }
    let s = o - a;
    let u = dot(s, p) / det;
    let q = cross(s, e1);
    let v = dot(d, q) / det;
    let t = dot(e2, q) / det;
    return select(-1.0, t, u >= 0.0 && v >= 0.0 && u + v <= 1.0);
}

// The nearest occluder along o + t d for t in (t_min, t_max); with `any`, the first found
// (a shadow ray needs no more).
fn occlusion_cast(o: vec3f, d: vec3f, t_min: f32, t_max: f32, any: bool) -> OcclusionHit {
    var hit = OcclusionHit(-1.0, -1);
    let inv = occlusion_recip(d);
    var far = t_max;
    var stack: array<u32, OCCLUSION_STACK>;
    var top = 1u;
    stack[0] = 0u;
    for (var visits = 0u; top > 0u && visits < OCCLUSION_MAX_VISITS; visits++) {
        top -= 1u;
        let node = occluder_nodes[stack[top]];
        if (!occlusion_slab(node.lo, node.hi, o, inv, far)) {
            continue;
        }
        if (node.count == 0u) {
            if (top + 2u <= OCCLUSION_STACK) {
                stack[top] = node.first;
                stack[top + 1u] = node.first + 1u;
                top += 2u;
            }
            continue;
        }
        for (var k = node.first; k < node.first + node.count; k++) {
            let tri = occluders[k];
            let t = occlusion_ray_triangle(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, o, d);
            if (t > t_min && t < far) {
                far = t;
                hit = OcclusionHit(t, i32(occluders[k].v0.w));
                if (any) {
                    return hit;
                }
            }
        }
    }
    return hit;
}

// The nearest occluder along the ray.
fn occlusion_closest(o: vec3f, d: vec3f, t_min: f32, t_max: f32) -> OcclusionHit {
    return occlusion_cast(o, d, t_min, t_max, false);
}

// Whether any occluder lies along o + t d for t in (t_min, t_max).
fn occlusion_blocked(o: vec3f, d: vec3f, t_min: f32, t_max: f32) -> bool {
    return occlusion_cast(o, d, t_min, t_max, true).t >= 0.0;
}
