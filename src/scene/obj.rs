//! OBJ + MTL loading through tobj.
//!
//! Materials: `Kd` is the diffuse albedo, `Ks` the specular F0, `Ke` the emitted radiance (a
//! mesh of an emitting material is an area light), and the GGX roughness is `Pr` when
//! present, else `α = √(2/(Ns + 2))` (the Blinn–Phong exponent's usual equivalent).
//! Anisotropic GGX: `aniso s` (the PBR extension's strength in [0, 1], as glTF's
//! `KHR_materials_anisotropy` reads it: `α` across the tangent, `mix(α, 1, s²)` along it) and
//! sgltc's `aniso_dir x y z`, the tangent in the OBJ's space (default `1 0 0`), projected onto
//! each surface. OBJ has no tangent frame, so the PBR extension's `anisor` (a rotation in it)
//! is refused rather than ignored.
//! A mesh is a **reflector** when its material's name starts with `reflector` (any case) or
//! its object or material name is listed by the caller (the scene file's `reflectors`, where
//! `"*"` lists every mesh); where nothing is, the scene makes every mesh one
//! (`file::reflects_by_default`). Every mesh is a receiver.

use super::{Anisotropy, Material, Mesh, SceneError};
use glam::Vec3;
use std::io::BufReader;
use std::path::Path;

/// Material for faces without one: mid-grey, diffuse.
fn default_material() -> Material {
    Material {
        name: "default".into(),
        albedo: Vec3::splat(0.5),
        f0: Vec3::ZERO,
        roughness: 1.0,
        emission: Vec3::ZERO,
        maps: None,
        anisotropy: None,
    }
}

/// A text file; bytes that are not UTF-8 (a Latin-1 comment, a name from an old exporter)
/// become U+FFFD instead of failing the whole file.
pub fn read_text(path: &Path) -> std::io::Result<String> {
    std::fs::read(path).map(|b| String::from_utf8_lossy(&b).into_owned())
}

/// Loads an OBJ file; its MTL files are read relative to it.
pub fn load_file(path: &Path, reflectors: &[String]) -> Result<(Vec<Mesh>, Vec<Material>), SceneError> {
    let label = path.display().to_string();
    let text = read_text(path).map_err(|e| SceneError::Read { path: label.clone(), cause: e.to_string() })?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    load_text(&label, &text, &|name| read_text(&dir.join(name)), reflectors)
}

/// Loads OBJ text whose MTL files come from `mtl(name)`; `label` names it in errors.
pub fn load_text(
    label: &str,
    obj_text: &str,
    mtl: &dyn Fn(&str) -> std::io::Result<String>,
    reflectors: &[String],
) -> Result<(Vec<Mesh>, Vec<Material>), SceneError> {
    // Faces as written: concave ones are triangulated here (tobj's fan would be wrong).
    let options = tobj::LoadOptions { triangulate: false, single_index: true, ..Default::default() };
    let mtl_error = std::cell::RefCell::new(None);
    let (models, materials) = tobj::load_obj_buf(&mut BufReader::new(obj_text.as_bytes()), &options, |p| {
        let name = p.to_string_lossy().into_owned();
        match mtl(&name) {
            Ok(text) => match mtl_problem(&text) {
                // tobj 4 panics on a colour line with fewer than three numbers.
                Some(problem) => {
                    *mtl_error.borrow_mut() = Some(format!("{name}: {problem}"));
                    Err(tobj::LoadError::MaterialParseError)
                }
                None => tobj::load_mtl_buf(&mut BufReader::new(text.as_bytes())),
            },
            Err(e) => {
                *mtl_error.borrow_mut() = Some(format!("{name}: {e}"));
                Err(tobj::LoadError::OpenFileFailed)
            }
        }
    })
    .map_err(|e| SceneError::Obj { path: label.to_string(), cause: e.to_string() })?;
    let tobj_materials = materials.map_err(|e| SceneError::Mtl {
        path: label.to_string(),
        cause: mtl_error.borrow().clone().unwrap_or_else(|| e.to_string()),
    })?;
    let mut out_materials: Vec<Material> = tobj_materials.iter().map(convert_material).collect::<Result<_, _>>()?;
    let default_index = out_materials.len();
    out_materials.push(default_material());
    let listed = |name: &str| reflectors.iter().any(|r| r == name || r == super::EVERY_MESH);
    for r in reflectors.iter().filter(|r| *r != super::EVERY_MESH) {
        if !models.iter().any(|m| &m.name == r) && !out_materials.iter().any(|m| &m.name == r) {
            let objects: Vec<&str> = models.iter().map(|m| m.name.as_str()).collect();
            let names: Vec<&str> = out_materials.iter().map(|m| m.name.as_str()).filter(|n| *n != "default").collect();
            return Err(SceneError::Invalid(format!(
                "{label}: reflector {r:?} names no object or material (objects: {}; materials: {})",
                objects.join(", "),
                names.join(", ")
            )));
        }
    }
    let mut meshes = Vec::new();
    for model in models {
        let m = &model.mesh;
        let material = m.material_id.unwrap_or(default_index);
        if material >= out_materials.len() {
            return Err(SceneError::Obj {
                path: label.to_string(),
                cause: format!("object {:?} uses an unknown material", model.name),
            });
        }
        let positions: Vec<Vec3> = m.positions.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2])).collect();
        let indices = triangles(&positions, &m.indices, &m.face_arities);
        let mat_name = out_materials[material].name.clone();
        let reflector =
            mat_name.to_ascii_lowercase().starts_with("reflector") || listed(&mat_name) || listed(&model.name);
        let mesh = if m.normals.len() == m.positions.len() && !m.normals.is_empty() {
            let normals = m.normals.chunks_exact(3).map(|n| Vec3::new(n[0], n[1], n[2]).normalize_or_zero()).collect();
            let mut mesh = Mesh {
                name: model.name.clone(),
                material,
                positions,
                normals,
                indices,
                reflector,
                uvs: Vec::new(),
                tangents: Vec::new(),
            };
            repair_normals(&mut mesh);
            mesh
        } else {
            flat_mesh(&model.name, material, &positions, &indices, reflector)
        };
        meshes.push(mesh);
    }
    Ok((meshes, out_materials))
}

/// The first colour line (`Ka`, `Kd`, `Ks`, `Ke`) without three numbers, if any.
fn mtl_problem(text: &str) -> Option<String> {
    text.lines().enumerate().find_map(|(i, line)| {
        let mut words = line.split_whitespace();
        let key = words.next()?;
        let numbers = words.take(3).filter(|w| w.parse::<f32>().is_ok()).count();
        (["Ka", "Kd", "Ks", "Ke"].contains(&key) && numbers < 3)
            .then(|| format!("line {}: {key} needs three numbers ({line:?})", i + 1))
    })
}

/// Triangle indices of faces `indices` with `arities` vertices each (all triangles when
/// `arities` is empty), polygons by ear clipping.
fn triangles(positions: &[Vec3], indices: &[u32], arities: &[u32]) -> Vec<u32> {
    if arities.is_empty() {
        return indices.to_vec();
    }
    let mut out = Vec::with_capacity(indices.len() * 2);
    let mut at = 0;
    for &k in arities {
        let face = &indices[at..(at + k as usize).min(indices.len())];
        at += k as usize;
        let points: Vec<Vec3> = face.iter().map(|&i| positions.get(i as usize).copied().unwrap_or(Vec3::NAN)).collect();
        for t in super::triangulate::ear_clip(&points) {
            out.extend(t.map(|j| face[j]));
        }
    }
    out
}

/// Vertex normals the file gave as zero (or that normalise to nothing) become the area-weighted
/// normal of the faces around the vertex, so that no pixel shades with a NaN normal.
fn repair_normals(mesh: &mut Mesh) {
    if mesh.normals.iter().all(|n| n.length_squared() > 0.0) {
        return;
    }
    let mut face_normals = vec![Vec3::ZERO; mesh.normals.len()];
    for t in mesh.indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| mesh.positions.get(t[k] as usize).copied().unwrap_or(Vec3::ZERO));
        let n = (p[1] - p[0]).cross(p[2] - p[0]);
        for &i in t {
            if let Some(f) = face_normals.get_mut(i as usize) {
                *f += n;
            }
        }
    }
    for (n, f) in mesh.normals.iter_mut().zip(face_normals) {
        if n.length_squared() == 0.0 || !n.is_finite() {
            *n = f.try_normalize().unwrap_or(Vec3::Z);
        }
    }
}

/// Without normals in the file, faces are flat: each triangle gets its own vertices.
fn flat_mesh(name: &str, material: usize, positions: &[Vec3], indices: &[u32], reflector: bool) -> Mesh {
    let mut mesh = Mesh {
        name: name.to_string(),
        material,
        positions: Vec::new(),
        normals: Vec::new(),
        indices: Vec::new(),
        reflector,
        uvs: Vec::new(),
        tangents: Vec::new(),
    };
    for tri in indices.chunks_exact(3) {
        let p: Vec<Vec3> = tri.iter().map(|&i| positions.get(i as usize).copied().unwrap_or(Vec3::NAN)).collect();
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
        for v in p {
            mesh.indices.push(mesh.positions.len() as u32);
            mesh.positions.push(v);
            mesh.normals.push(n);
        }
    }
    mesh
}

fn convert_material(m: &tobj::Material) -> Result<Material, SceneError> {
    let v = |c: Option<[f32; 3]>, d: f32| c.map(Vec3::from).unwrap_or(Vec3::splat(d));
    let roughness = match m.unknown_param.get("Pr") {
        Some(s) => s.trim().parse::<f32>().map_err(|_| SceneError::Mtl {
            path: m.name.clone(),
            cause: format!("material {:?}: Pr {s:?} is not a number", m.name),
        })?,
        None => (2.0 / (m.shininess.unwrap_or(0.0).max(0.0) + 2.0)).sqrt(),
    };
    Ok(Material {
        name: m.name.clone(),
        albedo: v(m.diffuse, 0.5),
        f0: v(m.specular, 0.0),
        roughness: roughness.clamp(0.02, 1.0),
        emission: v(m.emissive, 0.0),
        maps: None,
        anisotropy: anisotropy(m)?,
    })
}

/// `aniso` and `aniso_dir` (see the module's notes); `None` without `aniso` or for `aniso 0`.
fn anisotropy(m: &tobj::Material) -> Result<Option<Anisotropy>, SceneError> {
    let bad = |what: String| SceneError::Mtl { path: m.name.clone(), cause: format!("material {:?}: {what}", m.name) };
    if m.unknown_param.contains_key("anisor") {
        return Err(bad("anisor (a rotation in a tangent frame OBJ does not have) is not supported: give the tangent with aniso_dir x y z".into()));
    }
    let direction = match m.unknown_param.get("aniso_dir") {
        Some(s) => {
            let v: Vec<f32> = s
                .split_whitespace()
                .map(|w| w.parse::<f32>())
                .collect::<Result<_, _>>()
                .map_err(|_| bad(format!("aniso_dir {s:?} is not three numbers")))?;
            match v[..] {
                [x, y, z] if Vec3::new(x, y, z).is_finite() && Vec3::new(x, y, z) != Vec3::ZERO => Vec3::new(x, y, z),
                _ => return Err(bad(format!("aniso_dir {s:?} must be three finite numbers, not all zero"))),
            }
        }
        None => Vec3::X,
    };
    let Some(s) = m.unknown_param.get("aniso") else { return Ok(None) };
    let strength = s.trim().parse::<f32>().map_err(|_| bad(format!("aniso {s:?} is not a number")))?;
    if !(0.0..=1.0).contains(&strength) {
        return Err(bad(format!("aniso {strength} must lie in [0, 1]")));
    }
    Ok((strength > 0.0).then_some(Anisotropy { strength, direction }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_normals_concave_faces_latin1_and_unknown_reflectors() {
        // A zero `vn` becomes the face's normal.
        let obj = "mtllib a.mtl\no wall\nusemtl reflector_red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\n";
        let (meshes, _) = load_text("n.obj", obj, &|_| Ok(MTL.to_string()), &[]).unwrap();
        assert!(meshes[0].normals.iter().all(|n| (*n - Vec3::Z).length() < 1e-6), "{:?}", meshes[0].normals);
        // A concave hexagon (an L of area 3) is triangulated inside its outline.
        let l = "o l\nusemtl reflector_red\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 3 4 5 6 1 2\n";
        let (meshes, _) = load_text("l.obj", l, &|_| Ok(MTL.to_string()), &[]).unwrap();
        let m = &meshes[0];
        let covered: f32 = m
            .indices
            .chunks_exact(3)
            .map(|t| {
                let p = [0, 1, 2].map(|k| m.positions[t[k] as usize]);
                0.5 * (p[1] - p[0]).cross(p[2] - p[0]).length()
            })
            .sum();
        assert!((covered - 3.0).abs() < 1e-5, "covered {covered}");
        // Bytes that are not UTF-8 in a comment do not fail the file.
        let dir = std::env::temp_dir().join(format!("sgltc-latin1-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut bytes = b"# caf\xe9\no w\nusemtl reflector_x\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".to_vec();
        bytes.extend_from_slice(b"# \xff\n");
        std::fs::write(dir.join("a.obj"), &bytes).unwrap();
        assert!(load_file(&dir.join("a.obj"), &[]).is_ok());
        // A reflector name that matches nothing is an error listing what there is.
        let e = load_text("t.obj", obj, &|_| Ok(MTL.to_string()), &["walll".to_string()]).unwrap_err().to_string();
        assert!(e.contains("\"walll\"") && e.contains("wall") && e.contains("reflector_red"), "{e}");
    }

    const MTL: &str =
        "newmtl reflector_red\nKd 0.6 0.1 0.1\nKs 0.3 0.3 0.3\nPr 0.2\nnewmtl white\nKd 0.8 0.8 0.8\nNs 198\n";

    #[test]
    fn materials_and_reflector_rule() {
        let obj = "mtllib a.mtl\no wall\nusemtl reflector_red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no box\nusemtl white\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n";
        let (meshes, mats) = load_text("t.obj", obj, &|_| Ok(MTL.to_string()), &[]).unwrap();
        assert_eq!(meshes.len(), 2);
        assert!(meshes[0].reflector && !meshes[1].reflector);
        assert!((mats[meshes[0].material].roughness - 0.2).abs() < 1e-6);
        assert!((mats[meshes[1].material].roughness - 0.1).abs() < 1e-6, "Ns 198 gives α = 0.1");
        assert_eq!(meshes[1].normals[0], Vec3::Z);
        let (meshes, _) = load_text("t.obj", obj, &|_| Ok(MTL.to_string()), &["box".to_string()]).unwrap();
        assert!(meshes[1].reflector, "listed by object name");
        let (meshes, _) = load_text("t.obj", obj, &|_| Ok(MTL.to_string()), &["*".to_string()]).unwrap();
        assert!(meshes.iter().all(|m| m.reflector), "\"*\" lists every mesh");
    }

    #[test]
    fn anisotropy_is_read_and_bad_values_are_named() {
        let obj = "mtllib a.mtl\nusemtl brushed\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        let mtl = |extra: &str| format!("newmtl brushed\nKs 0.9 0.9 0.9\nPr 0.1\n{extra}");
        let load = |extra: &str| load_text("t.obj", obj, &|_| Ok(mtl(extra)), &[]).map(|(_, m)| m[0].anisotropy);
        let a = load("aniso 0.5\naniso_dir 0 0 2\n").unwrap().unwrap();
        assert_eq!((a.strength, a.direction), (0.5, Vec3::new(0.0, 0.0, 2.0)));
        assert!((a.alpha_t(0.1) - 0.325).abs() < 1e-6, "mix(0.1, 1, 0.25)");
        assert_eq!(load("aniso 0.3\n").unwrap().unwrap().direction, Vec3::X);
        assert_eq!(load("").unwrap(), None);
        for (extra, says) in [
            ("aniso 1.5\n", "aniso 1.5"),
            ("aniso x\n", "aniso \"x\""),
            ("aniso 0.5\naniso_dir 0 0 0\n", "aniso_dir"),
            ("aniso 0.5\naniso_dir 1 nan 0\n", "aniso_dir"),
            ("aniso 0.5\naniso_dir 1 2\n", "aniso_dir"),
            ("aniso 0.5\nanisor 0.3\n", "anisor"),
        ] {
            let e = load(extra).unwrap_err().to_string();
            assert!(e.contains(says) && e.contains("brushed"), "{extra:?}: {e}");
        }
    }

    #[test]
    fn errors_name_the_problem() {
        let e = load_text("bad.obj", "v 0 0 0\nv 1 x 0\nf 1 2 3\n", &|_| Ok(String::new()), &[]).unwrap_err();
        assert!(e.to_string().contains("malformed OBJ bad.obj"), "{e}");
        let e = load_text(
            "m.obj",
            "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
            &|_| Err(std::io::Error::new(std::io::ErrorKind::NotFound, "No such file")),
            &[],
        )
        .unwrap_err();
        assert!(e.to_string().contains("gone.mtl"), "{e}");
    }
}
