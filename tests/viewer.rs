//! The native viewer for real: `sgltc view --frames N --screenshot` in an Xvfb window on the
//! software adapter, through eframe, egui and its wgpu painter. The screenshot is the image
//! as shown on screen (cut out of a window capture), so it checks the whole display path
//! against the headless `sgltc render` of the same view.
//!
//! Needs xvfb-run (Debian: apt-get install -y xvfb xauth) and an adapter (lavapipe); without
//! either the test fails and says how to get it.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// `xvfb-run -a` picks a free display by probing lock files: two at once can collide.
static XVFB: Mutex<()> = Mutex::new(());

const SGLTC: &str = env!("CARGO_BIN_EXE_sgltc");

/// Same adapter, same shaders, and egui's nearest sampling of the display texture at one
/// texel per pixel: the screen should show the render's bytes. Allowed: 1 step (of 255) in
/// any channel, for a painter that rounds differently.
const MAX_STEP: u8 = 1;

fn out_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("viewer").join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn xvfb_run() -> PathBuf {
    let found = std::env::var_os("PATH")
        .and_then(|p| std::env::split_paths(&p).map(|d| d.join("xvfb-run")).find(|p| p.is_file()));
    found.unwrap_or_else(|| {
        panic!("xvfb-run not found: the viewer test needs a virtual X server (apt-get install -y xvfb xauth, or bash scripts/setup.sh)")
    })
}

fn command(program: &Path) -> Command {
    let mut c = Command::new(program);
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        let dir = std::env::temp_dir().join("sgltc-xdg");
        let _ = std::fs::create_dir_all(&dir);
        c.env("XDG_RUNTIME_DIR", dir);
    }
    c
}

/// Runs to completion or fails the test after `limit`.
fn run(mut cmd: Command, limit: Duration) -> Output {
    let mut child = cmd.stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("spawn");
    let start = Instant::now();
    loop {
        if child.try_wait().expect("wait").is_some() {
            return child.wait_with_output().expect("output");
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let out = child.wait_with_output().expect("output");
            panic!("timed out after {limit:?}: {cmd:?}\n{}", String::from_utf8_lossy(&out.stderr));
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn headless(size: &str, extra: &[&str], out: &Path) {
    let mut c = command(Path::new(SGLTC));
    c.args(["render", "--size", size, "--out"]).arg(out).args(extra);
    let o = run(c, Duration::from_secs(300));
    assert!(o.status.success(), "sgltc render failed:\n{}", String::from_utf8_lossy(&o.stderr));
}

/// `sgltc view ARGS` under Xvfb; returns its stderr.
fn view(args: &[&str]) -> String {
    let _one = XVFB.lock().unwrap_or_else(|e| e.into_inner());
    let mut c = command(&xvfb_run());
    c.args(["-a", "-s", "-screen 0 1024x768x24", SGLTC, "view"]).args(args);
    let o = run(c, Duration::from_secs(400));
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "sgltc view {args:?} failed ({}):\n{stderr}", o.status);
    stderr
}

fn load(p: &Path) -> image::RgbImage {
    image::open(p).unwrap_or_else(|e| panic!("{}: {e}", p.display())).to_rgb8()
}

#[test]
fn viewer_shows_what_the_headless_renderer_writes() {
    let dir = out_dir("taylor");
    let (reference, shot, window) = (dir.join("headless.png"), dir.join("viewer.png"), dir.join("window.png"));
    headless("160x120", &["--mode", "taylor"], &reference);
    let stderr = view(&[
        "--size",
        "160x120",
        "--mode",
        "taylor",
        "--frames",
        "3",
        "--screenshot",
        shot.to_str().unwrap(),
        "--window-shot",
        window.to_str().unwrap(),
    ]);
    eprintln!("{stderr}");
    let (a, b) = (load(&shot), load(&reference));
    assert_eq!(a.dimensions(), b.dimensions(), "the screenshot is the image at its pixel size");
    let mut worst = 0u8;
    let mut differ = 0usize;
    for (p, q) in a.pixels().zip(b.pixels()) {
        let d = (0..3).map(|c| p[c].abs_diff(q[c])).max().unwrap_or(0);
        worst = worst.max(d);
        differ += usize::from(d > 0);
    }
    eprintln!("viewer vs headless: largest difference {worst}/255, {differ} of {} pixels differ", a.len() / 3);
    assert!(worst <= MAX_STEP, "the screen differs from the headless render by up to {worst}/255");
    let w = load(&window);
    assert!(w.width() > a.width() && w.height() >= a.height(), "the window capture holds panel and image");
}

#[test]
fn viewer_error_view_accumulates_the_reference() {
    let dir = out_dir("error");
    let shot = dir.join("error.png");
    let stderr = view(&[
        "--size",
        "64x48",
        "--mode",
        "taylor",
        "--output",
        "error",
        "--reference",
        "reference",
        "--frames",
        "3",
        "--screenshot",
        shot.to_str().unwrap(),
    ]);
    // A fresh error image is two renders, then one per frame while the reference converges.
    assert!(stderr.contains("(2 render(s))") && stderr.contains("(1 render(s))"), "{stderr}");
    let img = load(&shot);
    assert_eq!(img.dimensions(), (64, 48));
    let first = img.get_pixel(0, 0);
    assert!(img.pixels().any(|p| p != first), "the error image is not uniform");
}

/// Reads `name N` from the viewer's upload line.
fn uploads(stderr: &str, name: &str) -> u32 {
    let line =
        stderr.lines().find(|l| l.contains("buffer uploads:")).unwrap_or_else(|| panic!("no uploads in:\n{stderr}"));
    let rest = &line[line.find(name).unwrap_or_else(|| panic!("no {name} in {line}")) + name.len()..];
    rest.trim_start().split(|c: char| !c.is_ascii_digit()).next().and_then(|n| n.parse().ok()).expect("a count")
}

#[test]
fn moving_the_light_in_the_viewer_uploads_only_the_light_buffer() {
    let stderr = view(&["--size", "48x36", "--animate", "light", "--frames", "4"]);
    let (geometry, reflectors, lights) =
        (uploads(&stderr, "geometry"), uploads(&stderr, "reflectors"), uploads(&stderr, "lights"));
    assert_eq!((geometry, reflectors), (1, 1), "geometry buffers were uploaded again:\n{stderr}");
    assert!(lights >= 4, "the light moved each frame, so its buffer was written each frame:\n{stderr}");
}
