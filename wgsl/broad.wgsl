// #import polygon
//
// Solid angle and first moment of a polygon of unit directions (src/math/broad.rs).

fn broad_solid_angle(p: ptr<function, Polygon>) -> f32 {
    var omega = 0.0;
    for (var i = 1u; i + 1u < (*p).n; i++) {
        let a = (*p).v[0];
        let b = (*p).v[i];
        let c = (*p).v[i + 1u];
        omega += 2.0 * atan2(dot(a, cross(b, c)), 1.0 + dot(a, b) + dot(b, c) + dot(c, a));
    }
    return omega;
}

// The first-moment vector ∫_P ω dω (its z is src/math/broad.rs `first_moment`): a rotation
// turns it as it turns the polygon, so one vector serves every lobe frame.
fn broad_first_moment(p: ptr<function, Polygon>) -> vec3f {
    var sum = vec3f(0.0);
    let n = (*p).n;
    for (var i = 0u; i < n; i++) {
        let a = (*p).v[i];
        let b = (*p).v[(i + 1u) % n];
        let c = cross(a, b);
        let len = length(c);
        if (len > 0.0) {
            sum += atan2(len, dot(a, b)) * c / len;
        }
    }
    return 0.5 * sum;
}
