//! Scenes the user brings in: an OBJ (with its MTL files) or a scene file, from the native
//! file dialog, a path, or files dropped on the window or the page. Every failure is a
//! message for the panel.

use crate::scene::{file, obj, Scene};

/// A dropped or picked file: its name (the browser gives no directory) and contents.
pub struct InputFile {
    pub name: String,
    pub bytes: Vec<u8>,
}

fn base_name(path: &str) -> &str {
    path.rsplit(['/', '\\']).next().unwrap_or(path)
}

fn has_extension(name: &str, ext: &str) -> bool {
    name.rsplit_once('.').is_some_and(|(_, e)| e.eq_ignore_ascii_case(ext))
}

/// Builds a scene from files given together: one `.obj`, the `.mtl` files it names, and
/// optionally a `.json` scene file (its `obj` must be the dropped OBJ's name).
pub fn from_files(files: &[InputFile]) -> Result<(Scene, String), String> {
    let text = |f: &InputFile| String::from_utf8(f.bytes.clone()).map_err(|_| format!("{} is not UTF-8 text", f.name));
    let scene_file = files.iter().find(|f| has_extension(&f.name, "json"));
    let desc: file::SceneFile = match scene_file {
        Some(f) => serde_json::from_str(&text(f)?).map_err(|e| format!("malformed scene file {}: {e}", f.name))?,
        None => file::SceneFile::default(),
    };
    let obj_file = match scene_file {
        Some(_) => files.iter().find(|f| base_name(&f.name) == base_name(&desc.obj)).ok_or_else(|| {
            format!("the scene file names {:?}: drop that OBJ (and its MTL files) together with it", desc.obj)
        })?,
        None => {
            files.iter().find(|f| has_extension(&f.name, "obj")).ok_or("drop an .obj file (with its .mtl files)")?
        }
    };
    let mtl = |name: &str| -> Result<String, String> {
        files
            .iter()
            .find(|f| base_name(&f.name) == base_name(name))
            .ok_or_else(|| format!("{name} was not dropped together with the OBJ"))
            .and_then(&text)
    };
    let label = obj_file.name.clone();
    let (meshes, materials) =
        obj::load_text(&label, &text(obj_file)?, &mtl, &desc.reflectors).map_err(|e| e.to_string())?;
    let scene = file::assemble(&label, desc, meshes, materials).map_err(|e| e.to_string())?;
    Ok((scene, label))
}

/// A scene file or OBJ on disk (native).
#[cfg(not(target_arch = "wasm32"))]
pub fn from_path(path: &std::path::Path) -> Result<(Scene, String), String> {
    file::load(path).map(|s| (s, path.display().to_string())).map_err(|e| e.to_string())
}

/// The native file dialog, on its own thread so the viewer keeps drawing while it is open.
#[cfg(not(target_arch = "wasm32"))]
pub struct Picker {
    rx: Option<std::sync::mpsc::Receiver<Option<std::path::PathBuf>>>,
}

#[cfg(not(target_arch = "wasm32"))]
impl Picker {
    pub fn new() -> Picker {
        Picker { rx: None }
    }

    pub fn open(&mut self, ctx: &egui::Context) {
        if self.rx.is_some() {
            return;
        }
        let (tx, rx) = std::sync::mpsc::channel();
        let ctx = ctx.clone();
        std::thread::spawn(move || {
            let path = rfd::FileDialog::new()
                .set_title("Open an OBJ or a scene file")
                .add_filter("OBJ or scene file", &["obj", "json"])
                .pick_file();
            let _ = tx.send(path);
            ctx.request_repaint();
        });
        self.rx = Some(rx);
    }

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
        let e = from_files(&[file("m.mtl", MTL)]).err().unwrap();
        assert!(e.contains(".obj"), "{e}");
        let e = from_files(&[file("room.obj", OBJ)]).err().unwrap();
        assert!(e.contains("m.mtl"), "{e}");
        let e = from_files(&[file("x.obj", "v 0 0 0\nv 1 q 0\nf 1 2 3\n")]).err().unwrap();
        assert!(e.contains("malformed OBJ"), "{e}");
        let e = from_files(&[file("x.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")]).err().unwrap();
        assert!(e.contains("no reflectors"), "{e}");
        let scene = r#"{"obj": "room.obj", "reflector_edge": 0.1}"#;
        let (s, _) = from_files(&[file("s.json", scene), file("room.obj", OBJ), file("m.mtl", MTL)]).unwrap();
        assert_eq!(s.reflector_edge, 0.1);
    }
}
