//! Every file path the code, the shaders and the docs mention exists in the repository, and
//! none of them points outside it: a renamed module or a moved figure fails here.

use std::path::{Path, PathBuf};

const ROOTS: [&str; 10] = ["src", "wgsl", "tests", "docs", "fit", "scripts", "web", "assets", "README.md", ".ci"];
const EXTENSIONS: [&str; 12] = ["rs", "wgsl", "md", "json", "sh", "mjs", "png", "html", "js", "obj", "mtl", "toml"];
/// Written by the build or by commands the docs show, not committed.
const GENERATED: [&str; 3] = ["web/pkg/", "target/", "docs/perf/bench.json"];

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            if !p.ends_with("node_modules") && !p.ends_with("pkg") && !p.ends_with("golden") {
                files(&p, out);
            }
        } else if p
            .extension()
            .is_some_and(|x| ["rs", "wgsl", "md", "sh", "mjs", "js", "html", "toml"].iter().any(|e| x == *e))
        {
            out.push(p);
        }
    }
}

/// Tokens like `src/gpu/bind.rs` or `wgsl/bindings/scene.wgsl` in `text`.
fn mentioned(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let bytes = text.as_bytes();
    let is_path = |c: u8| c.is_ascii_alphanumeric() || b"_./-".contains(&c);
    let mut i = 0;
    while i < bytes.len() {
        if is_path(bytes[i]) && (i == 0 || !is_path(bytes[i - 1])) {
            let start = i;
            while i < bytes.len() && is_path(bytes[i]) {
                i += 1;
            }
            let token = text[start..i].trim_end_matches('.');
            let root_ok = ROOTS.iter().any(|r| token.starts_with(&format!("{r}/")) || token == *r);
            let ext_ok = token.rsplit_once('.').is_some_and(|(_, e)| EXTENSIONS.contains(&e));
            if root_ok && ext_ok && !token.contains("..") && !token.contains('*') {
                out.push(token.to_string());
            }
        } else {
            i += 1;
        }
    }
    out
}

#[test]
fn every_mentioned_path_exists() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut all = Vec::new();
    for r in ["src", "wgsl", "tests", "docs", "fit", "scripts", "web", ".ci"] {
        files(&root.join(r), &mut all);
    }
    all.push(root.join("README.md"));
    all.push(root.join("Cargo.toml"));
    let mut missing = Vec::new();
    let mut checked = 0;
    for f in &all {
        let text = std::fs::read_to_string(f).unwrap_or_default();
        for name in ["DESIGN.md", "TOOLCHAIN.md", "STYLE.md", "../shared"] {
            // This file names them only to forbid them.
            if text.contains(name) && !f.ends_with("doc_paths.rs") {
                missing.push(format!("{}: mentions {name}, which is not part of the repository", f.display()));
            }
        }
        for p in mentioned(&text) {
            if GENERATED.iter().any(|g| p.starts_with(g)) {
                continue;
            }
            checked += 1;
            if !root.join(&p).exists() {
                missing.push(format!("{}: {p}", f.strip_prefix(root).unwrap_or(f).display()));
            }
        }
    }
    assert!(checked > 100, "only {checked} paths found: the scanner is broken");
    assert!(missing.is_empty(), "paths that do not exist:\n{}", missing.join("\n"));
}
