#!/usr/bin/env python3
"""Cross-checks sgltc's one-bounce indirect image against Mitsuba 3.

Renders a scene file's one-bounce indirect light with Mitsuba 3 (variant ``scalar_rgb``) and
compares sgltc images with it. Two estimators:

- ``--integrator path``: Mitsuba's own path tracer, the difference of two renders with the same
  seed, light paths of at most three segments minus paths of at most two (``max_depth`` 3 and
  2: what arrives after exactly one bounce between the light and the visible surface); every
  surface bounces, and each pixel is its area's mean (a box filter);
- ``--integrator one_bounce`` (this script's, on Mitsuba's ray casts, BSDF sampling and
  next-event estimation): the same light in one render, at each pixel's centre as sgltc's
  G-buffer shades it, and with ``--bounce reflectors`` only the scene's reflector meshes as
  bounce points (sgltc's model, with full visibility). At 16 spp the two agree to 0.4% in total
  light on the default scene.

Mitsuba is a different program: its own camera, ray casts, sampling and light transport, with
full visibility (light and bounce alike ray-traced). What it shares with sgltc is the
material model, written a second time here as a Mitsuba BSDF plugin in Python (the coupled
diffuse term plus GGX of docs/method.md §1, with the GGX's directional albedo integrated here by
quadrature instead of read from sgltc's fitted table):

    f(l, v) cos = ρ/π (1 − E(μ_l))(1 − E(μ_v))/(1 − Ē) μ_l + D(h) G1(l) G1(v) F(v·h) / (4 μ_v)

with Schlick's Fresnel, F90 = saturate(50 mean(F0)), and the material's roughness as GGX α.
Surfaces are two-sided, as sgltc's receivers are.

    pip install mitsuba numpy
    python3 scripts/mitsuba_check.py assets/default_scene/scene.json --size 80x60 --spp 1024 \
        --seeds 0,1 --integrator one_bounce --bounce reflectors --out /tmp/mi \
        --compare best=best.pfm --compare reference=ref.pfm

writes ``mitsuba_indirect.pfm`` (the seeds' mean) in the output folder and prints one JSON line
per compared image: its RMSE and relative RMSE against Mitsuba (as ``sgltc compare`` computes
them), the ratio of its total light to Mitsuba's, and Mitsuba's own noise (relative RMSE of one
seed against the other, over √2 for one seed's estimate and over 2 for their mean). It is slow
(about a minute per 256 samples per pixel at 80×60 on two cores: the BSDF runs in Python), so
it is not part of CI. README.md (*Visibility and a cross-check with Mitsuba 3*) holds the
numbers, docs/method.md §7.3 the method.
"""

import argparse
import json
import math
import os
import sys
import tempfile
import time

try:
    import numpy as np
    import mitsuba as mi
except ImportError as e:  # pragma: no cover
    sys.exit(f"mitsuba_check: {e}; install with `pip install mitsuba numpy`")

mi.set_variant("scalar_rgb")

F90_PER_F0 = 50.0
ALBEDO_ROWS = 129  # μ grid of the GGX's directional albedo parts, uniform in [0, 1]


# ---------------------------------------------------------------------------------------------
# The material model (docs/method.md §1), written independently of src/math/brdf.rs.


def ggx_d(n_h, a2):
    d = n_h * n_h * (a2 - 1.0) + 1.0
    return a2 / (math.pi * d * d)


def smith_g1(n_v, a2):
    c = max(n_v, 1e-4)
    return 2.0 * c / (c + math.sqrt(a2 + (1.0 - a2) * c * c))


def albedo_parts(alpha):
    """(A(μ), B(μ)) on ALBEDO_ROWS cosines and their cosine-weighted means: the GGX's
    directional albedo is E(μ) = F0 A(μ) + F90 B(μ), by stratified VNDF quadrature."""
    a2 = alpha * alpha
    n = 96
    u = (np.arange(n) + 0.5) / n
    u1, u2 = np.meshgrid(u, u)
    u1, u2 = u1.ravel(), u2.ravel()
    rows_a, rows_b = [], []
    for mu in np.linspace(0.0, 1.0, ALBEDO_ROWS):
        mu = max(mu, 1e-4)
        o = np.array([math.sqrt(1.0 - mu * mu), 0.0, mu])
        h = sample_vndf_np(o, alpha, u1, u2)
        o_h = h @ o
        i = 2.0 * o_h[:, None] * h - o
        cos_i = np.maximum(i[:, 2], 1e-4)
        g1 = 2.0 * cos_i / (cos_i + np.sqrt(a2 + (1.0 - a2) * cos_i * cos_i))
        g1 = np.where(i[:, 2] > 0.0, g1, 0.0)
        w = (1.0 - np.clip(o_h, 0.0, 1.0)) ** 5
        rows_a.append(float(np.mean(g1 * (1.0 - w))))
        rows_b.append(float(np.mean(g1 * w)))
    mus = np.linspace(0.0, 1.0, ALBEDO_ROWS)
    mean = lambda r: float(2.0 * np.trapezoid(np.array(r) * mus, mus))
    return rows_a, rows_b, mean(rows_a), mean(rows_b)


def sample_vndf_np(o, alpha, u1, u2):
    """Heitz 2018 VNDF sampling for one view `o`, many (u1, u2)."""
    vh = np.array([alpha * o[0], alpha * o[1], o[2]])
    vh /= np.linalg.norm(vh)
    lensq = vh[0] ** 2 + vh[1] ** 2
    t1 = np.array([-vh[1], vh[0], 0.0]) / math.sqrt(lensq) if lensq > 0 else np.array([1.0, 0.0, 0.0])
    t2 = np.cross(vh, t1)
    r = np.sqrt(u1)
    phi = 2.0 * math.pi * u2
    p1 = r * np.cos(phi)
    p2 = r * np.sin(phi)
    s = 0.5 * (1.0 + vh[2])
    p2 = (1.0 - s) * np.sqrt(np.maximum(1.0 - p1 * p1, 0.0)) + s * p2
    p3 = np.sqrt(np.maximum(1.0 - p1 * p1 - p2 * p2, 0.0))
    nh = p1[:, None] * t1 + p2[:, None] * t2 + p3[:, None] * vh
    h = np.stack([alpha * nh[:, 0], alpha * nh[:, 1], np.maximum(nh[:, 2], 0.0)], axis=1)
    return h / np.linalg.norm(h, axis=1, keepdims=True)


def sample_vndf(ox, oy, oz, alpha, u1, u2):
    """The same for one sample (plain floats: the BSDF runs once per call)."""
    vx, vy, vz = alpha * ox, alpha * oy, oz
    inv = 1.0 / math.sqrt(vx * vx + vy * vy + vz * vz)
    vx, vy, vz = vx * inv, vy * inv, vz * inv
    lensq = vx * vx + vy * vy
    if lensq > 0.0:
        il = 1.0 / math.sqrt(lensq)
        t1 = (-vy * il, vx * il, 0.0)
    else:
        t1 = (1.0, 0.0, 0.0)
    t2 = (vy * t1[2] - vz * t1[1], vz * t1[0] - vx * t1[2], vx * t1[1] - vy * t1[0])
    r = math.sqrt(u1)
    phi = 2.0 * math.pi * u2
    p1, p2 = r * math.cos(phi), r * math.sin(phi)
    s = 0.5 * (1.0 + vz)
    p2 = (1.0 - s) * math.sqrt(max(1.0 - p1 * p1, 0.0)) + s * p2
    p3 = math.sqrt(max(1.0 - p1 * p1 - p2 * p2, 0.0))
    nx = p1 * t1[0] + p2 * t2[0] + p3 * vx
    ny = p1 * t1[1] + p2 * t2[1] + p3 * vy
    nz = p1 * t1[2] + p2 * t2[2] + p3 * vz
    hx, hy, hz = alpha * nx, alpha * ny, max(nz, 0.0)
    inv = 1.0 / math.sqrt(hx * hx + hy * hy + hz * hz)
    return hx * inv, hy * inv, hz * inv


class SgltcBsdf(mi.BSDF):
    """sgltc's material: the coupled diffuse term plus GGX (one-sided; wrapped in `twosided`)."""

    def __init__(self, props):
        mi.BSDF.__init__(self, props)
        self.albedo = [props["albedo_r"], props["albedo_g"], props["albedo_b"]]
        self.f0 = [props["f0_r"], props["f0_g"], props["f0_b"]]
        self.alpha = props["alpha"]
        self.a2 = self.alpha * self.alpha
        self.f90 = min(max(F90_PER_F0 * sum(self.f0) / 3.0, 0.0), 1.0)
        self.rows_a, self.rows_b, mean_a, mean_b = albedo_parts(self.alpha)
        self.rest = [1.0 - (f * mean_a + self.f90 * mean_b) for f in self.f0]
        spec = sum(self.f0) / 3.0 if self.f90 > 0.0 else 0.0
        diff = sum(self.albedo) / 3.0
        self.p_spec = 0.0 if spec <= 0.0 else (1.0 if diff <= 0.0 else min(max(spec / (spec + diff), 0.1), 0.9))
        flags = mi.BSDFFlags.DiffuseReflection | mi.BSDFFlags.GlossyReflection | mi.BSDFFlags.FrontSide
        self.m_flags = flags
        self.m_components = [mi.BSDFFlags.DiffuseReflection | mi.BSDFFlags.FrontSide,
                             mi.BSDFFlags.GlossyReflection | mi.BSDFFlags.FrontSide]

    def spec_albedo(self, mu):
        x = min(max(mu, 0.0), 1.0) * (ALBEDO_ROWS - 1)
        i = min(int(x), ALBEDO_ROWS - 2)
        t = x - i
        a = self.rows_a[i] + t * (self.rows_a[i + 1] - self.rows_a[i])
        b = self.rows_b[i] + t * (self.rows_b[i + 1] - self.rows_b[i])
        return [f * a + self.f90 * b for f in self.f0]

    def value(self, i, o):
        """f(i, o) cos θ_i per channel for unit i, o in the local frame (o toward the viewer)."""
        if i[2] <= 0.0 or o[2] <= 0.0:
            return (0.0, 0.0, 0.0)
        ei, eo = self.spec_albedo(i[2]), self.spec_albedo(o[2])
        out = [0.0, 0.0, 0.0]
        for c in range(3):
            if self.rest[c] > 1e-6:
                out[c] = self.albedo[c] / math.pi * (1.0 - ei[c]) * (1.0 - eo[c]) / self.rest[c] * i[2]
        if self.f90 > 0.0:
            hx, hy, hz = i[0] + o[0], i[1] + o[1], i[2] + o[2]
            inv = 1.0 / math.sqrt(hx * hx + hy * hy + hz * hz)
            hx, hy, hz = hx * inv, hy * inv, hz * inv
            spec = ggx_d(max(hz, 0.0), self.a2) * smith_g1(i[2], self.a2) * smith_g1(o[2], self.a2) / (4.0 * o[2])
            w = (1.0 - min(max(o[0] * hx + o[1] * hy + o[2] * hz, 0.0), 1.0)) ** 5
            for c in range(3):
                out[c] += (self.f0[c] + (self.f90 - self.f0[c]) * w) * spec
        return tuple(out)

    def density(self, i, o):
        if i[2] <= 0.0 or o[2] <= 0.0:
            return 0.0
        p = (1.0 - self.p_spec) * i[2] / math.pi
        if self.p_spec > 0.0:
            hx, hy, hz = i[0] + o[0], i[1] + o[1], i[2] + o[2]
            inv = 1.0 / math.sqrt(hx * hx + hy * hy + hz * hz)
            hz *= inv
            if hz > 0.0:
                p += self.p_spec * smith_g1(o[2], self.a2) * ggx_d(hz, self.a2) / (4.0 * max(o[2], 1e-4))
        return p

    def sample(self, ctx, si, sample1, sample2, active=True):
        o = (si.wi.x, si.wi.y, si.wi.z)
        bs = mi.BSDFSample3f()
        if o[2] <= 0.0:
            return bs, mi.Color3f(0.0)
        if sample1 < self.p_spec:
            h = sample_vndf(o[0], o[1], o[2], self.alpha, sample2[0], sample2[1])
            d = o[0] * h[0] + o[1] * h[1] + o[2] * h[2]
            i = (2.0 * d * h[0] - o[0], 2.0 * d * h[1] - o[1], 2.0 * d * h[2] - o[2])
            bs.sampled_type = int(mi.BSDFFlags.GlossyReflection)
            bs.sampled_component = 1
        else:
            w = mi.warp.square_to_cosine_hemisphere(sample2)
            i = (w.x, w.y, w.z)
            bs.sampled_type = int(mi.BSDFFlags.DiffuseReflection)
            bs.sampled_component = 0
        pdf = self.density(i, o)
        bs.wo = mi.Vector3f(*i)
        bs.pdf = pdf
        bs.eta = 1.0
        if pdf <= 0.0:
            return bs, mi.Color3f(0.0)
        f = self.value(i, o)
        return bs, mi.Color3f(f[0] / pdf, f[1] / pdf, f[2] / pdf)

    def eval(self, ctx, si, wo, active=True):
        return mi.Color3f(*self.value((wo.x, wo.y, wo.z), (si.wi.x, si.wi.y, si.wi.z)))

    def pdf(self, ctx, si, wo, active=True):
        return self.density((wo.x, wo.y, wo.z), (si.wi.x, si.wi.y, si.wi.z))

    def eval_pdf(self, ctx, si, wo, active=True):
        i, o = (wo.x, wo.y, wo.z), (si.wi.x, si.wi.y, si.wi.z)
        return mi.Color3f(*self.value(i, o)), self.density(i, o)

    def to_string(self):
        return f"SgltcBsdf[albedo={self.albedo}, f0={self.f0}, alpha={self.alpha}]"


mi.register_bsdf("sgltc", lambda props: SgltcBsdf(props))


class OneBounce(mi.SamplingIntegrator):
    """Exactly one bounce between the light and the visible surface x: x's BSDF samples a
    direction, the surface y it meets (one of `bounce`, the shape ids that may reflect, or any)
    takes each light's next-event estimate, shadowed. One render instead of two, no direct light
    to subtract, and the bounce points restricted to sgltc's reflectors when asked (the stock
    path tracer bounces off every surface)."""

    def __init__(self, props):
        mi.SamplingIntegrator.__init__(self, props)
        ids = props["bounce"] if "bounce" in props else ""
        self.bounce = set(ids.split("|")) if ids and ids != "all" else None
        # The camera (width, height, tan(fov_y/2), eye, forward, right, up): every camera ray
        # is moved to its pixel's centre, which is what sgltc's rasterised G-buffer shades.
        c = [float(x) for x in props["centres"].split(",")] if "centres" in props else None
        self.centres = None if c is None else (c[0], c[1], c[2], c[3:6], c[6:9], c[9:12], c[12:15])

    def centre_ray(self, ray):
        w, h, t, eye, f, r, u = self.centres
        d = (ray.d.x, ray.d.y, ray.d.z)
        dot = lambda a, b: a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
        a = dot(d, f)
        aspect = w / h
        px = min(max(math.floor((dot(d, r) / (a * t * aspect) + 1.0) * 0.5 * w), 0), int(w) - 1)
        py = min(max(math.floor((1.0 - dot(d, u) / (a * t)) * 0.5 * h), 0), int(h) - 1)
        nx, ny = (px + 0.5) / w * 2.0 - 1.0, 1.0 - (py + 0.5) / h * 2.0
        g = [f[k] + r[k] * (nx * t * aspect) + u[k] * (ny * t) for k in range(3)]
        n = math.sqrt(dot(g, g))
        return mi.Ray3f(mi.Point3f(*eye), mi.Vector3f(g[0] / n, g[1] / n, g[2] / n))

    def sample(self, scene, sampler, ray, medium=None, active=True):
        black = (mi.Color3f(0.0), True, [])
        if self.centres is not None:
            ray = self.centre_ray(ray)
        si = scene.ray_intersect(ray)
        if not si.is_valid():
            return black
        ctx = mi.BSDFContext()
        bs, weight = si.bsdf(ray).sample(ctx, si, sampler.next_1d(), sampler.next_2d())
        if bs.pdf <= 0.0 or max(weight[0], weight[1], weight[2]) <= 0.0:
            return black
        y = scene.ray_intersect(si.spawn_ray(si.to_world(bs.wo)))
        if not y.is_valid() or (self.bounce is not None and y.shape.id() not in self.bounce):
            return black
        ds, light = scene.sample_emitter_direction(y, sampler.next_2d(), True)
        if ds.pdf <= 0.0:
            return black
        f = y.bsdf().eval(ctx, y, y.to_local(ds.d))
        return mi.Color3f(weight[0] * f[0] * light[0], weight[1] * f[1] * light[1],
                          weight[2] * f[2] * light[2]), True, []

    def aov_names(self):
        return []

    def to_string(self):
        return "OneBounce[]"


mi.register_integrator("one_bounce", lambda props: OneBounce(props))


# ---------------------------------------------------------------------------------------------
# The scene: sgltc's scene file, OBJ and MTL (the subset the project's scenes use).


def fail(msg):
    sys.exit(f"mitsuba_check: {msg}")


def records(path):
    """The words of each line of an OBJ or MTL file that is neither blank nor a comment, with
    its line number."""
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = f.readlines()
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")
    for k, line in enumerate(lines, 1):
        p = line.split()
        if p and not p[0].startswith("#"):
            yield k, p


def numbers(path, k, words):
    try:
        return [float(x) for x in words]
    except ValueError:
        fail(f"{path}:{k}: {' '.join(words)!r} are not numbers")


def read_mtl(path):
    mats, cur = {}, None
    for k, p in records(path):
        if p[0] == "newmtl":
            cur = mats.setdefault(" ".join(p[1:]), {"Kd": [0.5] * 3, "Ks": [0.0] * 3, "Ke": [0.0] * 3})
        elif cur is not None and p[0] in ("Kd", "Ks", "Ke") and len(p) >= 4:
            cur[p[0]] = numbers(path, k, p[1:4])
        elif cur is not None and p[0] in ("Pr", "Ns") and len(p) >= 2:
            cur[p[0]] = numbers(path, k, p[1:2])[0]
    for m in mats.values():
        alpha = m["Pr"] if "Pr" in m else math.sqrt(2.0 / (max(m.get("Ns", 0.0), 0.0) + 2.0))
        m["alpha"] = min(max(alpha, 0.02), 1.0)
    return mats


def read_obj(path):
    """Triangles per (object, material), with per-corner normals where the OBJ gives them."""
    vs, vns, groups, mats = [], [], {}, {}
    obj, mtl = "default", None
    for k, p in records(path):
        if p[0] == "v":
            vs.append(numbers(path, k, p[1:4]))
        elif p[0] == "vn":
            vns.append(numbers(path, k, p[1:4]))
        elif p[0] in ("o", "g"):
            obj = " ".join(p[1:]) or "default"
        elif p[0] == "usemtl":
            mtl = " ".join(p[1:])
        elif p[0] == "mtllib":
            mats.update(read_mtl(os.path.join(os.path.dirname(path), " ".join(p[1:]))))
        elif p[0] == "f":
            corners = []
            for c in p[1:]:
                idx = c.split("/")
                try:
                    vi = int(idx[0])
                    ni = int(idx[2]) if len(idx) > 2 and idx[2] else None
                except ValueError:
                    fail(f"{path}:{k}: face corner {c!r}")
                vi = vi - 1 if vi > 0 else len(vs) + vi
                ni = None if ni is None else (ni - 1 if ni > 0 else len(vns) + ni)
                if not 0 <= vi < len(vs) or (ni is not None and not 0 <= ni < len(vns)):
                    fail(f"{path}:{k}: face corner {c!r} names no vertex")
                corners.append((vi, ni))
            g = groups.setdefault((obj, mtl), [])
            for j in range(1, len(corners) - 1):  # a fan: the project's faces are convex
                g.append((corners[0], corners[j], corners[j + 1]))
    return vs, vns, groups, mats


def is_reflector(desc, obj, mtl):
    """sgltc's rule (src/scene/obj.rs): a `reflector*` material, or an object or material the
    scene file's `reflectors` lists (`"*"`: every mesh)."""
    listed = desc.get("reflectors", [])
    return (mtl or "").lower().startswith("reflector") or "*" in listed or obj in listed or mtl in listed


def load_scene(scene_path, width, height, spp, integrator):
    """Mitsuba scene of the sgltc scene file; `integrator` is a Mitsuba integrator's dict, whose
    `bounce` (when given as "reflectors") becomes the ids of the scene's reflector meshes."""
    with open(scene_path, encoding="utf-8") as f:
        desc = json.load(f)
    model = desc.get("model", desc.get("obj"))
    if not model or not str(model).lower().endswith(".obj"):
        fail(f"{scene_path}: the cross-check reads OBJ models only (model {model!r})")
    cam = desc.get("camera")
    if cam is None:
        fail(f"{scene_path}: give the camera (the cross-check does not frame one)")
    vs, vns, groups, mats = read_obj(os.path.join(os.path.dirname(scene_path), model))
    if not groups:
        fail(f"{model}: no faces")
    integrator = dict(integrator)
    if integrator["type"] == "one_bounce":
        eye, target = np.array(cam["eye"], float), np.array(cam["target"], float)
        f = (target - eye) / np.linalg.norm(target - eye)
        r = np.cross(f, np.array(cam.get("up", [0.0, 1.0, 0.0]), float))
        r /= np.linalg.norm(r)
        u = np.cross(r, f)
        t = math.tan(math.radians(cam.get("fov_y", 45.0)) / 2.0)
        integrator["centres"] = ",".join(str(float(x)) for x in [width, height, t, *eye, *f, *r, *u])
    if integrator.get("bounce") == "reflectors":
        ids = [f"mesh{k}" for k, (obj, mtl) in enumerate(groups) if is_reflector(desc, obj, mtl)]
        if not ids:
            fail(f"{scene_path}: no mesh reflects")
        integrator["bounce"] = "|".join(ids)
    d = {
        "type": "scene",
        "integrator": integrator,
        "sensor": {
            "type": "perspective",
            "fov": cam.get("fov_y", 45.0),
            "fov_axis": "y",
            "to_world": mi.ScalarTransform4f().look_at(origin=cam["eye"], target=cam["target"],
                                                      up=cam.get("up", [0.0, 1.0, 0.0])),
            "film": {"type": "hdrfilm", "width": width, "height": height, "rfilter": {"type": "box"},
                     "pixel_format": "rgb"},
            "sampler": {"type": "independent", "sample_count": spp},
        },
    }
    for k, light in enumerate(desc.get("lights", [])):
        c = light.get("color", [1.0, 1.0, 1.0])
        d[f"light{k}"] = {"type": "point", "position": light["position"],
                          "intensity": {"type": "rgb", "value": [x * light["intensity"] for x in c]}}
    with tempfile.TemporaryDirectory() as tmp:  # Mitsuba reads the meshes as it loads
        for k, ((obj, mtl), tris) in enumerate(groups.items()):
            m = mats.get(mtl, {"Kd": [0.5] * 3, "Ks": [0.0] * 3, "Ke": [0.0] * 3, "alpha": 1.0})
            bsdf = {"type": "sgltc", "alpha": m["alpha"]}
            for c, ch in enumerate("rgb"):
                bsdf[f"albedo_{ch}"] = m["Kd"][c]
                bsdf[f"f0_{ch}"] = m["Ks"][c]
            ply = write_ply(os.path.join(tmp, f"mesh{k}.ply"), f"{obj}/{mtl}", vs, vns, tris)
            shape = {"type": "ply", "filename": ply, "face_normals": not ply_smooth(tris),
                     "bsdf": {"type": "twosided", "bsdf": bsdf}}
            if any(x > 0.0 for x in m["Ke"]):
                shape["emitter"] = {"type": "area", "radiance": {"type": "rgb", "value": m["Ke"]}}
            d[f"mesh{k}"] = shape
        return mi.load_dict(d)


def ply_smooth(tris):
    return all(c[1] is not None for t in tris for c in t)


def write_ply(path, label, vs, vns, tris):
    """A binary PLY of the triangles (per-corner vertices, normals where the OBJ has them)."""
    smooth = ply_smooth(tris)
    pos = np.array([vs[c[0]] for t in tris for c in t], dtype=np.float32)
    if not np.all(np.isfinite(pos)):
        fail(f"{label}: a vertex is NaN or infinite")
    cols = [pos]
    if smooth:
        nrm = np.array([vns[c[1]] for t in tris for c in t], dtype=np.float64)
        nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)
        cols.append(nrm.astype(np.float32))
    verts = np.ascontiguousarray(np.concatenate(cols, axis=1), dtype="<f4")
    n = len(tris)
    faces = np.zeros(n, dtype=[("k", "u1"), ("i", "<i4", 3)])
    faces["k"] = 3
    faces["i"] = np.arange(3 * n, dtype="<i4").reshape(n, 3)
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {3 * n}",
              "property float x", "property float y", "property float z"]
    if smooth:
        header += ["property float nx", "property float ny", "property float nz"]
    header += [f"element face {n}", "property list uchar int vertex_indices", "end_header"]
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n").encode())
        f.write(verts.tobytes())
        f.write(faces.tobytes())
    return path


# ---------------------------------------------------------------------------------------------
# Images.


def read_pfm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos].decode())
    pos += 1
    if fields[0] != "PF":
        fail(f"{path}: not a colour PFM")
    w, h, scale = int(fields[1]), int(fields[2]), float(fields[3])
    img = np.frombuffer(data[pos:pos + 12 * w * h], dtype="<f4" if scale < 0 else ">f4").reshape(h, w, 3)
    return img[::-1].astype(np.float64)


def write_pfm(path, img):
    h, w, _ = img.shape
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(f"PF\n{w} {h}\n-1.0\n".encode())
        f.write(np.ascontiguousarray(img[::-1], dtype="<f4").tobytes())
    os.replace(tmp, path)


def montage(images, exposure=2.0, gap=4):
    """The images side by side, tone-mapped as sgltc's PNGs are (exposure, ACES, sRGB), 8-bit."""
    def tone(a):
        x = np.maximum(a * exposure, 0.0)
        x = np.clip((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0)
        x = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1.0 / 2.4) - 0.055)
        return (np.clip(x, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    h, w, _ = images[0].shape
    out = np.zeros((h, len(images) * (w + gap) - gap, 3), dtype=np.uint8)
    for k, img in enumerate(images):
        out[:, k * (w + gap):k * (w + gap) + w] = tone(img)
    return out


def write_png(path, rgb):
    """An 8-bit RGB PNG (zlib and struct: no imaging library needed), written whole or not at all."""
    import struct
    import zlib
    h, w, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(h))
    chunk = lambda kind, data: (struct.pack(">I", len(data)) + kind + data
                                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(png)
    os.replace(tmp, path)


def rmse(a, b):
    """(RMSE, relative RMSE) of `a` against `b`, as `sgltc compare` computes them."""
    e = math.sqrt(float(np.mean((a - b) ** 2)))
    s = math.sqrt(float(np.mean(b ** 2)))
    return e, (e / s if s > 0.0 else float("inf"))


def render(scene_path, width, height, spp, seed, integrator):
    scene = load_scene(scene_path, width, height, spp, integrator)
    return np.array(mi.render(scene, spp=spp, seed=seed), dtype=np.float64)


def one_bounce(args, width, height, seed):
    """One seed's one-bounce image and the seconds it took."""
    t = time.time()
    if args.integrator == "path":
        # Same seed: the two renders share their first vertices, so the direct light cancels.
        stock = {"type": "path", "rr_depth": 100, "hide_emitters": True}
        parts = [render(args.scene, width, height, args.spp, seed, dict(stock, max_depth=d)) for d in (3, 2)]
        img = parts[0] - parts[1]
    else:
        img = render(args.scene, width, height, args.spp, seed, {"type": "one_bounce", "bounce": args.bounce})
    return img, time.time() - t


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene", nargs="?", default="assets/default_scene/scene.json")
    ap.add_argument("--size", default="80x60", help="WIDTHxHEIGHT (default 80x60)")
    ap.add_argument("--spp", type=int, default=1024, help="samples per pixel per render (default 1024)")
    ap.add_argument("--seeds", default="0,1", help="comma-separated seeds; two or more measure the noise")
    ap.add_argument("--integrator", default="path", choices=["path", "one_bounce"],
                    help="path: Mitsuba's path tracer, max_depth 3 minus 2 (every surface bounces); "
                         "one_bounce: this script's one-bounce estimator (default path)")
    ap.add_argument("--bounce", default="all", choices=["all", "reflectors"],
                    help="one_bounce: which surfaces may be the bounce point: all, or the scene's reflectors")
    ap.add_argument("--out", default=".", help="folder for mitsuba_indirect.pfm (default .)")
    ap.add_argument("--compare", action="append", default=[], metavar="NAME=FILE.pfm",
                    help="an sgltc `indirect` image to compare with Mitsuba's (repeatable)")
    ap.add_argument("--reuse", action="store_true",
                    help="read the seeds' renders from --out instead of rendering them again")
    ap.add_argument("--montage", metavar="FILE.png",
                    help="Mitsuba's image beside each compared one (exposure 2, ACES, sRGB), each pixel 3x3")
    args = ap.parse_args()
    try:
        width, height = (int(x) for x in args.size.lower().split("x"))
        seeds = [int(s) for s in args.seeds.split(",")]
    except ValueError:
        fail(f"--size {args.size!r} / --seeds {args.seeds!r}: expected e.g. 80x60 and 0,1")
    if not (0 < width <= 4096 and 0 < height <= 4096 and args.spp > 0 and seeds):
        fail("--size, --spp and --seeds must be positive")
    if args.integrator == "path" and args.bounce != "all":
        fail("--bounce reflectors needs --integrator one_bounce (the path tracer bounces off everything)")
    compares = []
    for c in args.compare:
        name, _, path = c.partition("=")
        if not path:
            fail(f"--compare {c!r}: expected NAME=FILE.pfm")
        img = read_pfm(path)
        if img.shape != (height, width, 3) or not np.all(np.isfinite(img)):
            fail(f"{path}: {img.shape[1]}x{img.shape[0]} (the render is {width}x{height}), or NaN/infinite")
        compares.append((name, path, img))
    os.makedirs(args.out, exist_ok=True)

    estimates = []
    for seed in seeds:
        path = os.path.join(args.out, f"mitsuba_indirect_seed{seed}.pfm")
        if args.reuse:
            img = read_pfm(path)
            if img.shape != (height, width, 3):
                fail(f"{path} is {img.shape[1]}x{img.shape[0]}, not {width}x{height}")
        else:
            img, took = one_bounce(args, width, height, seed)
            print(f"mitsuba_check: seed {seed}: {took:.0f} s", file=sys.stderr, flush=True)
            write_pfm(path, img)
        estimates.append(img)
    mean = np.mean(estimates, axis=0)
    write_pfm(os.path.join(args.out, "mitsuba_indirect.pfm"), mean)

    noise = None
    if len(estimates) >= 2:
        # One seed against another: their difference has twice one estimate's variance.
        _, rel = rmse(estimates[0], estimates[1])
        noise = rel / math.sqrt(2.0)
    mean_noise = None if noise is None else noise / math.sqrt(len(estimates))
    print(json.dumps({"mitsuba": os.path.join(args.out, "mitsuba_indirect.pfm"), "integrator": args.integrator,
                      "bounce": args.bounce, "spp": args.spp, "seeds": seeds, "noise_per_seed": noise,
                      "noise_of_mean": mean_noise, "negative_fraction": float(np.mean(mean < -1e-6))}))
    for name, path, img in compares:
        e, rel = rmse(img, mean)
        ratio = float(img.sum() / mean.sum()) if mean.sum() > 0 else None
        removed = None if mean_noise is None else math.sqrt(max(rel * rel - mean_noise * mean_noise, 0.0))
        print(json.dumps({"image": name, "file": path, "rmse": e, "relative_rmse": rel,
                          "relative_rmse_noise_removed": removed, "mean_ratio": ratio}))
    if args.montage:
        big = montage([mean] + [img for _, _, img in compares]).repeat(3, axis=0).repeat(3, axis=1)
        write_png(args.montage, big)


if __name__ == "__main__":
    main()
