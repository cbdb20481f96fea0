//! Writing output files so that a reader (or the user, after a crash) sees the old file or
//! the complete new one, never a part, and no temporary file is left behind.
//!
//! On Linux the bytes go to an unnamed file in the target's directory (`O_TMPFILE`), which
//! the kernel removes if the process dies before it is done; only once it is complete does
//! it get a name, which is then renamed over the target. Elsewhere (or where the filesystem
//! has no unnamed files) a named temporary is used, and temporaries that a killed process
//! left for the same target are removed by the next write.

use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// A file could not be written.
#[derive(Debug, Error)]
#[error("cannot write {path}: {cause}")]
pub struct WriteError {
    /// The file.
    pub path: String,
    /// Why, in words.
    pub cause: String,
    /// Whether the path itself is the problem (no such directory, a directory), rather than
    /// the system (a full disk, no permission).
    pub bad_path: bool,
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let fail = |cause: String, bad_path: bool| WriteError { path: path.display().to_string(), cause, bad_path };
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(fail(format!("directory {} does not exist", dir.display()), true));
    }
    if path.is_dir() {
        return Err(fail("it is a directory".into(), true));
    }
    let name = path.file_name().ok_or_else(|| fail("it names no file".into(), true))?.to_string_lossy().into_owned();
    remove_stale(dir, &name);
    let temp = dir.join(format!(".{name}.sgltc-{}.tmp", std::process::id()));
    let done = write_unnamed(dir, &temp, bytes).unwrap_or_else(|_| write_named(&temp, bytes));
    done.and_then(|_| fs::rename(&temp, path)).map_err(|e| {
        let _ = fs::remove_file(&temp);
        fail(e.to_string(), false)
    })
}

/// Writes into an unnamed file of `dir`, then links it as `temp`. `Err` (before anything is
/// named) when the platform or filesystem has no unnamed files: the caller falls back.
#[cfg(target_os = "linux")]
fn write_unnamed(dir: &Path, temp: &Path, bytes: &[u8]) -> std::io::Result<std::io::Result<()>> {
    use std::os::unix::ffi::OsStrExt;
    use std::os::unix::fs::OpenOptionsExt;
    use std::os::unix::io::AsRawFd;
    let mut file = fs::OpenOptions::new().write(true).mode(0o644).custom_flags(libc::O_TMPFILE).open(dir)?;
    Ok((|| {
        file.write_all(bytes)?;
        file.sync_data()?;
        let from = std::ffi::CString::new(format!("/proc/self/fd/{}", file.as_raw_fd()))?;
        let to = std::ffi::CString::new(temp.as_os_str().as_bytes())?;
        // SAFETY: both are valid NUL-terminated paths for the duration of the call.
        let r = unsafe {
            libc::linkat(libc::AT_FDCWD, from.as_ptr(), libc::AT_FDCWD, to.as_ptr(), libc::AT_SYMLINK_FOLLOW)
        };
        if r != 0 {
            return Err(std::io::Error::last_os_error());
        }
        Ok(())
    })())
}

#[cfg(not(target_os = "linux"))]
fn write_unnamed(_dir: &Path, _temp: &Path, _bytes: &[u8]) -> std::io::Result<std::io::Result<()>> {
    Err(std::io::Error::new(std::io::ErrorKind::Unsupported, "no unnamed files here"))
}

fn write_named(temp: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = File::create(temp)?;
    f.write_all(bytes)?;
    f.sync_data()
}

/// Removes `.{name}.sgltc-{pid}.tmp` files in `dir` whose process no longer runs.
fn remove_stale(dir: &Path, name: &str) {
    let prefix = format!(".{name}.sgltc-");
    let Ok(entries) = fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let file = e.file_name().to_string_lossy().into_owned();
        let Some(pid) = file.strip_prefix(&prefix).and_then(|r| r.strip_suffix(".tmp")) else { continue };
        if pid.parse::<u32>().is_ok_and(|p| p != std::process::id() && !running(p)) {
            let _ = fs::remove_file(e.path());
        }
    }
}

/// Whether process `pid` exists (Linux: `/proc/{pid}`; elsewhere assumed, so nothing is removed).
fn running(pid: u32) -> bool {
    if cfg!(target_os = "linux") {
        PathBuf::from(format!("/proc/{pid}")).exists()
    } else {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("sgltc-files-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn writes_replace_and_leave_nothing_behind() {
        let d = scratch("write");
        let p = d.join("a.bin");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"two");
        assert_eq!(fs::read_dir(&d).unwrap().count(), 1, "only the file itself");
        let e = write_atomic(&d.join("missing/a.bin"), b"x").unwrap_err();
        assert!(e.bad_path && e.cause.contains("does not exist"), "{e}");
        assert!(write_atomic(&d, b"x").unwrap_err().bad_path);
    }

    #[test]
    fn a_killed_writer_s_temporary_is_removed() {
        let d = scratch("stale");
        // A temporary of a process that cannot exist (pid beyond Linux's maximum).
        let stale = d.join(".a.bin.sgltc-4294967294.tmp");
        fs::write(&stale, b"partial").unwrap();
        let other = d.join(".b.bin.sgltc-4294967294.tmp");
        fs::write(&other, b"another target's").unwrap();
        write_atomic(&d.join("a.bin"), b"whole").unwrap();
        assert!(!stale.exists() || !cfg!(target_os = "linux"));
        assert!(other.exists(), "temporaries of other targets are not touched");
    }
}
