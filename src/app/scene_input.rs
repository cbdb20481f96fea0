//! Scenes the user brings in: an OBJ (with its MTL files), a glTF or a scene file, from the native
//! file dialog, a path, or files dropped on the window or the page. Every failure is a
//! message for the panel.

use super::error::AppError;
use crate::scene::{file, gltf, obj, Model, Scene, SceneError};

/// A dropped or picked file: its name (the browser gives no directory) and contents.
pub struct InputFile {
    /// Its name (with a directory where the platform gives one).
    pub name: String,
    /// Its contents.
    pub bytes: Vec<u8>,
}

fn base_name(path: &str) -> &str {
    path.rsplit(['/', '\\']).next().unwrap_or(path)
}

fn has_extension(name: &str, ext: &str) -> bool {
    name.rsplit_once('.').is_some_and(|(_, e)| e.eq_ignore_ascii_case(ext))
}

/// Builds a scene from files given together: one model (an `.obj` with the `.mtl` files it
/// names, or a `.glb` / self-contained `.gltf`), and optionally a `.json` scene file (its
/// `model` must be the dropped model's name).
pub fn from_files(files: &[InputFile]) -> Result<(Scene, String), AppError> {
    let read = |name: &str, cause: &str| AppError::Read { name: name.to_string(), cause: cause.to_string() };
    let text = |f: &InputFile| String::from_utf8(f.bytes.clone()).map_err(|_| read(&f.name, "it is not UTF-8 text"));
    let scene_file = files.iter().find(|f| has_extension(&f.name, "json"));
    let desc: file::SceneFile = match scene_file {
        Some(f) => serde_json::from_str(&text(f)?)
            .map_err(|e| SceneError::SceneFile { path: f.name.clone(), cause: e.to_string() })?,
        None => file::SceneFile::default(),
    };
    let is_model = |f: &&InputFile| ["obj", "gltf", "glb"].iter().any(|e| has_extension(&f.name, e));
    let model_file = match scene_file {
        Some(_) => files.iter().find(|f| base_name(&f.name) == base_name(&desc.model)).ok_or_else(|| {
            read(&desc.model, "the scene file names it: drop that model (and its MTL files) together with it")
        })?,
        None => files
            .iter()
            .find(is_model)
            .ok_or_else(|| read("the dropped files", "drop an .obj (with its .mtl files), a .glb or a .gltf"))?,
    };
    let label = model_file.name.clone();
    let model = if has_extension(&label, "gltf") || has_extension(&label, "glb") {
        gltf::load_slice(&model_file.bytes, None, &label, &desc.reflectors)?
    } else {
        let mtl = |name: &str| -> std::io::Result<String> {
            let missing =
                || std::io::Error::new(std::io::ErrorKind::NotFound, "it was not dropped together with the OBJ");
            let f = files.iter().find(|f| base_name(&f.name) == base_name(name)).ok_or_else(missing)?;
            String::from_utf8(f.bytes.clone())
                .map_err(|_| std::io::Error::new(std::io::ErrorKind::InvalidData, "not UTF-8 text"))
        };
        let (meshes, materials) = obj::load_text(&label, &text(model_file)?, &mtl, &desc.reflectors)?;
        Model::new(meshes, materials)
    };
    let scene = file::assemble(&label, desc, model)?;
    Ok((scene, label))
}

/// A scene file or OBJ on disk (native).
#[cfg(not(target_arch = "wasm32"))]
pub fn from_path(path: &std::path::Path) -> Result<(Scene, String), AppError> {
    Ok(file::load(path).map(|s| (s, path.display().to_string()))?)
}

/// The native file dialog, on its own thread so the viewer keeps drawing while it is open.
#[cfg(not(target_arch = "wasm32"))]
pub struct Picker {
    rx: Option<std::sync::mpsc::Receiver<Option<std::path::PathBuf>>>,
}

#[cfg(not(target_arch = "wasm32"))]
impl Picker {
    /// A picker with no dialog open.
    pub fn new() -> Picker {
        Picker { rx: None }
    }

    /// Opens the dialog on its own thread unless one is already open; [`Picker::poll`] gets the result.
    pub fn open(&mut self, ctx: &egui::Context) {
        if self.rx.is_some() {
            return;
        }
        let (tx, rx) = std::sync::mpsc::channel();
        let ctx = ctx.clone();
        std::thread::spawn(move || {
            let path = rfd::FileDialog::new()
                .set_title("Open an OBJ, a glTF or a scene file")
                .add_filter("OBJ, glTF or scene file", &["obj", "gltf", "glb", "json"])
                .pick_file();
            let _ = tx.send(path);
            ctx.request_repaint();
        });
        self.rx = Some(rx);
    }

    /// Whether a dialog is open (its result not yet polled).
    pub fn is_open(&self) -> bool {
        self.rx.is_some()
    }

    /// `Some(result)` once the dialog has closed: the path, or `None` if nothing was picked
    /// (or no dialog could be shown: rfd needs xdg-desktop-portal or zenity).
    pub fn poll(&mut self) -> Option<Option<std::path::PathBuf>> {
        let r = self.rx.as_ref()?.try_recv();
        match r {
            Ok(p) => {
                self.rx = None;
                Some(p)
            }
            Err(std::sync::mpsc::TryRecvError::Empty) => None,
            Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                self.rx = None;
                Some(None)
            }
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Default for Picker {
    fn default() -> Self {
        Picker::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str, text: &str) -> InputFile {
        InputFile { name: name.into(), bytes: text.as_bytes().to_vec() }
    }

    const OBJ: &str = "mtllib m.mtl\no wall\nusemtl reflector_a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\
                       o floor\nusemtl white\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n";
    const MTL: &str = "newmtl reflector_a\nKd 0.5 0.1 0.1\nKs 0.3 0.3 0.3\nPr 0.3\nnewmtl white\nKd 0.8 0.8 0.8\n";

    #[test]
    fn dropped_obj_and_mtl() {
        let (scene, label) = from_files(&[file("room.obj", OBJ), file("m.mtl", MTL)]).unwrap();
        assert_eq!(label, "room.obj");
        assert!(scene.meshes[0].reflector);
        assert_eq!(scene.lights.len(), 1, "default light");
    }

    #[test]
    fn bad_drops_are_messages() {
        let e = from_files(&[file("m.mtl", MTL)]).err().unwrap().to_string();
        assert!(e.contains(".obj") && e.contains(".glb"), "{e}");
        let e = from_files(&[file("room.obj", OBJ)]).err().unwrap().to_string();
        assert!(e.contains("m.mtl"), "{e}");
        let e = from_files(&[file("x.obj", "v 0 0 0\nv 1 q 0\nf 1 2 3\n")]).err().unwrap().to_string();
        assert!(e.contains("malformed OBJ"), "{e}");
        // Nothing marked as a reflector: every mesh is one.
        let (s, _) = from_files(&[file("x.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")]).unwrap();
        assert!(s.meshes.iter().all(|m| m.reflector));
        let scene = r#"{"obj": "room.obj", "reflector_edge": 0.1}"#;
        let (s, _) = from_files(&[file("s.json", scene), file("room.obj", OBJ), file("m.mtl", MTL)]).unwrap();
        assert_eq!(s.reflector_edge, 0.1);
    }
}
