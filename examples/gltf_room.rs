//! Writes the glTF room the glTF tests build (`tests/common/gltf_room.rs`) to a `.glb` file,
//! so that it can be rendered and looked at: `cargo run --release --example gltf_room -- room.glb`.

#[path = "../tests/common/gltf_room.rs"]
mod gltf_room;

fn main() {
    let Some(path) = std::env::args_os().nth(1) else {
        eprintln!("usage: gltf_room OUT.glb");
        std::process::exit(2);
    };
    if let Err(e) = std::fs::write(&path, gltf_room::glb()) {
        eprintln!("gltf_room: cannot write {}: {e}", std::path::Path::new(&path).display());
        std::process::exit(3);
    }
    println!("wrote {}", std::path::Path::new(&path).display());
}
