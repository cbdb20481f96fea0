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

// A walk through the hierarchy along the ray o + t d, t in (t_min, far), that yields the
// triangles it meets one at a time in no particular order (occlusion_walk_next). A nearest-hit
// search lowers `far` as it finds them; the reference's BRDF strategy without visibility takes
// every one (every reflector piece along a direction lights x, as in the SG chain).
struct OcclusionWalk {
    o: vec3f,
    d: vec3f,
    inv: vec3f,
    t_min: f32,
    far: f32,
    stack: array<u32, OCCLUSION_STACK>,
    top: u32,
    visits: u32,
    // The triangles of the leaf being tested: `next` up to `end`.
    next: u32,
    end: u32,
}

fn occlusion_walk(o: vec3f, d: vec3f, t_min: f32, t_max: f32) -> OcclusionWalk {
    var walk: OcclusionWalk;
    walk.o = o;
    walk.d = d;
    walk.inv = occlusion_recip(d);
    walk.t_min = t_min;
    walk.far = t_max;
    walk.stack[0] = 0u;
    walk.top = 1u;
    walk.visits = 0u;
    walk.next = 0u;
    walk.end = 0u;
    return walk;
}

// The next triangle the walk meets within (t_min, far), or t < 0 when there is none.
fn occlusion_walk_next(walk: ptr<function, OcclusionWalk>) -> OcclusionHit {
    loop {
        while ((*walk).next < (*walk).end) {
            let k = (*walk).next;
            (*walk).next = k + 1u;
            let tri = occluders[k];
            let t = occlusion_ray_triangle(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, (*walk).o, (*walk).d);
            if (t > (*walk).t_min && t < (*walk).far) {
                return OcclusionHit(t, i32(tri.v0.w));
            }
        }
        if ((*walk).top == 0u || (*walk).visits >= OCCLUSION_MAX_VISITS) {
            return OcclusionHit(-1.0, -1);
        }
        (*walk).visits += 1u;
        (*walk).top -= 1u;
        let node = occluder_nodes[(*walk).stack[(*walk).top]];
        if (!occlusion_slab(node.lo, node.hi, (*walk).o, (*walk).inv, (*walk).far)) {
            continue;
        }
        if (node.count == 0u) {
            let top = (*walk).top;
            if (top + 2u <= OCCLUSION_STACK) {
                (*walk).stack[top] = node.first;
                (*walk).stack[top + 1u] = node.first + 1u;
                (*walk).top = top + 2u;
            }
            continue;
        }
        (*walk).next = node.first;
        (*walk).end = node.first + node.count;
    }
    return OcclusionHit(-1.0, -1);
}

// The nearest occluder along o + t d for t in (t_min, t_max); with `any`, the first found
// (a shadow ray needs no more).
fn occlusion_cast(o: vec3f, d: vec3f, t_min: f32, t_max: f32, any: bool) -> OcclusionHit {
    var hit = OcclusionHit(-1.0, -1);
    var walk = occlusion_walk(o, d, t_min, t_max);
    loop {
        let next = occlusion_walk_next(&walk);
        if (next.t < 0.0) {
            return hit;
        }
        hit = next;
        walk.far = next.t;
        if (any) {
            return hit;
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
