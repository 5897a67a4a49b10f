//! Atomic file replacement, the writing of encoded bytes to a stream, and the guard that
//! keeps outputs off inputs.

use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use super::{ExportError, STREAM_LABEL};

/// Writes a file atomically: `write` fills a temporary file in the destination's folder,
/// which is flushed, synced to disk and then renamed over `path`.
///
/// Readers of `path` see the old file or the complete new one, never a part. On any error
/// (from `write`, or while flushing, syncing or renaming) the temporary file is removed and
/// the destination is left untouched. The new file keeps the permissions of the file it
/// replaces; a new file gets the usual `0o666` less the process umask (on Unix). After the
/// rename the folder is synced too, on a best-effort basis (a failure there is not reported:
/// the file is already in place).
///
/// # Errors
/// [`ExportError::Io`] naming `path`, carrying the error from `write` or from the OS;
/// [`ExportError::InvalidInput`] if `path` has no file name.
pub fn write_atomic(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), ExportError> {
    let file_name = path
        .file_name()
        .ok_or_else(|| ExportError::invalid(path, "the output path names no file"))?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut prefix = std::ffi::OsString::from(".");
    prefix.push(file_name);
    prefix.push(".");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = fs::metadata(path)
            .map(|m| m.permissions().mode() & 0o7777)
            .unwrap_or(0o666);
        builder.permissions(fs::Permissions::from_mode(mode));
    }
    let err = |e| ExportError::io(path, e);
    // Dropping `tmp` on any early return below deletes the temporary file.
    let mut tmp = builder.tempfile_in(dir).map_err(err)?;
    {
        let mut w = BufWriter::new(tmp.as_file_mut());
        write(&mut w).map_err(err)?;
        w.flush().map_err(err)?;
    }
    tmp.as_file().sync_all().map_err(err)?;
    tmp.persist(path).map_err(|e| err(e.error))?;
    #[cfg(unix)]
    if let Ok(d) = fs::File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(())
}

/// Refuses an output path that is one of the inputs, so that no command overwrites what it
/// reads.
///
/// Paths are compared after resolving symbolic links, `.` and `..` (an output that does not
/// exist yet is resolved through its folder); on Unix two paths are also the same file when
/// they share device and inode (hard links).
///
/// # Errors
/// [`ExportError::WouldOverwriteInput`] naming the output and the input it matches.
pub fn ensure_not_input(output: &Path, inputs: &[&Path]) -> Result<(), ExportError> {
    let out = resolve(output);
    for &input in inputs {
        if resolve(input) == out || same_inode(output, input) {
            return Err(ExportError::WouldOverwriteInput {
                output: output.to_path_buf(),
                input: input.to_path_buf(),
            });
        }
    }
    Ok(())
}

/// The canonical path of `p`; for a file that does not exist, its canonical folder joined with
/// its name; failing that, the absolute path as written.
fn resolve(p: &Path) -> PathBuf {
    if let Ok(c) = fs::canonicalize(p) {
        return c;
    }
    if let (Some(parent), Some(name)) = (p.parent(), p.file_name()) {
        let parent = if parent.as_os_str().is_empty() {
            Path::new(".")
        } else {
            parent
        };
        if let Ok(c) = fs::canonicalize(parent) {
            return c.join(name);
        }
    }
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}

/// Whether both paths exist and are the same file (same device and inode).
#[cfg(unix)]
fn same_inode(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (fs::metadata(a), fs::metadata(b)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_inode(_: &Path, _: &Path) -> bool {
    false
}

/// Writes the bytes `encode` makes to a stream `w` and flushes it: the body of the writers'
/// `write_x_to` functions, whose errors name the file [`STREAM_LABEL`] (`encode` is given
/// that label to name in its own).
pub(crate) fn write_encoded_to(
    mut w: impl Write,
    encode: impl FnOnce(&Path) -> Result<Vec<u8>, ExportError>,
) -> Result<(), ExportError> {
    let label = Path::new(STREAM_LABEL);
    let bytes = encode(label)?;
    w.write_all(&bytes)
        .and_then(|()| w.flush())
        .map_err(|e| ExportError::io(label, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entries(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn writes_whole_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.bin");
        write_atomic(&p, |w| w.write_all(b"hello")).unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"hello");
        assert_eq!(entries(dir.path()), ["out.bin"]);
    }

    #[test]
    fn failure_midway_leaves_old_file_and_no_temp() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.bin");
        fs::write(&p, b"old").unwrap();
        let e = write_atomic(&p, |w| {
            w.write_all(&[7u8; 100_000])?;
            Err(io::Error::other("disk on fire"))
        })
        .unwrap_err();
        assert!(matches!(e, ExportError::Io { .. }));
        assert!(e.to_string().contains("out.bin") && e.to_string().contains("disk on fire"));
        assert_eq!(fs::read(&p).unwrap(), b"old");
        assert_eq!(entries(dir.path()), ["out.bin"]);
    }

    #[test]
    fn failure_on_new_file_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("new.bin");
        assert!(write_atomic(&p, |_| Err(io::Error::other("no"))).is_err());
        assert!(entries(dir.path()).is_empty());
    }

    #[cfg(unix)]
    #[test]
    fn keeps_permissions_of_replaced_file() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.txt");
        fs::write(&p, b"old").unwrap();
        fs::set_permissions(&p, fs::Permissions::from_mode(0o640)).unwrap();
        write_atomic(&p, |w| w.write_all(b"new")).unwrap();
        assert_eq!(
            fs::metadata(&p).unwrap().permissions().mode() & 0o777,
            0o640
        );
        // A fresh file is not left at tempfile's private 0o600.
        let q = dir.path().join("fresh.txt");
        write_atomic(&q, |w| w.write_all(b"x")).unwrap();
        assert_ne!(fs::metadata(&q).unwrap().permissions().mode() & 0o077, 0);
    }

    #[test]
    fn refuses_input_by_other_spelling() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("in.stl");
        fs::write(&input, b"x").unwrap();
        let other = dir.path().join("sub/../in.stl");
        fs::create_dir(dir.path().join("sub")).unwrap();
        let e = ensure_not_input(&other, &[Path::new("/nonexistent/a.bvh"), &input]).unwrap_err();
        assert!(matches!(e, ExportError::WouldOverwriteInput { .. }));
        assert!(ensure_not_input(&dir.path().join("out.stl"), &[&input]).is_ok());
    }

    #[cfg(unix)]
    #[test]
    fn refuses_symlink_and_hard_link_to_input() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("in.stl");
        fs::write(&input, b"x").unwrap();
        let sym = dir.path().join("sym.stl");
        std::os::unix::fs::symlink(&input, &sym).unwrap();
        let hard = dir.path().join("hard.stl");
        fs::hard_link(&input, &hard).unwrap();
        assert!(ensure_not_input(&sym, &[&input]).is_err());
        assert!(ensure_not_input(&hard, &[&input]).is_err());
    }
}
