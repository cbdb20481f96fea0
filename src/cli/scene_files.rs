//! `sgltc make-default-scene DIR`: writes the built-in scene's OBJ, MTL and scene file.

use super::Failure;
use sgltc::render::output::write_atomic;
use sgltc::scene::default_scene;
use std::path::Path;

pub fn run(dir: &Path) -> Result<(), Failure> {
    std::fs::create_dir_all(dir).map_err(|e| Failure::Input(format!("cannot create {}: {e}", dir.display())))?;
    for (name, text) in default_scene::generate() {
        let path = dir.join(name);
        write_atomic(&path, text.as_bytes()).map_err(Failure::from)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
