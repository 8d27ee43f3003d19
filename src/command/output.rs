//! Writing results: atomically to a file (a temporary sibling, then rename), or to stdout.

use std::io::Write;
use std::path::{Path, PathBuf};

/// Where a headless result goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    Stdout,
    File(PathBuf),
}

impl Target {
    /// `-` is stdout; anything else a file, checked now so a bad path fails before any work.
    pub fn parse(flag: &str, text: &str, extension: Option<&str>) -> Result<Self, String> {
        if text == "-" {
            return Ok(Self::Stdout);
        }
        let path = PathBuf::from(text);
        check_file(flag, &path, extension)?;
        Ok(Self::File(path))
    }

    pub fn write(&self, flag: &str, bytes: &[u8]) -> Result<(), String> {
        match self {
            Target::Stdout => {
                let mut out = std::io::stdout().lock();
                out.write_all(bytes)
                    .and_then(|()| out.flush())
                    .map_err(|e| format!("--{flag} -: {e}"))
            }
            Target::File(path) => write_atomic(flag, path, bytes),
        }
    }
}

/// A path a file can be written to: not a directory, in an existing folder, right extension.
pub fn check_file(flag: &str, path: &Path, extension: Option<&str>) -> Result<(), String> {
    let shown = path.display();
    if let Some(ext) = extension
        && path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
            != Some(ext)
    {
        return Err(format!(
            "--{flag} {shown}: expected a file name ending in .{ext}"
        ));
    }
    if path.is_dir() {
        return Err(format!(
            "--{flag} {shown}: is a directory, expected a file path"
        ));
    }
    let folder = folder_of(path);
    if folder.exists() && !folder.is_dir() {
        return Err(format!(
            "--{flag} {shown}: {} is not a folder",
            folder.display()
        ));
    }
    if !folder.is_dir() {
        return Err(format!(
            "--{flag} {shown}: folder {} does not exist",
            folder.display()
        ));
    }
    Ok(())
}

/// Whether a file can be created in the path's folder, tried with a temporary file that
/// is removed at once (so an unwritable place fails before any work).
pub fn check_writable(flag: &str, path: &Path) -> Result<(), String> {
    let folder = folder_of(path);
    tempfile::Builder::new()
        .prefix(".scorelife-")
        .suffix(".tmp")
        .tempfile_in(&folder)
        .map(drop)
        .map_err(|e| {
            format!(
                "--{flag} {}: cannot write in folder {}: {e}",
                path.display(),
                folder.display()
            )
        })
}

fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Writes through a temporary file in the same folder and renames it into place, so a
/// failure leaves neither a partial file nor a clobbered old one.
pub fn write_atomic(flag: &str, path: &Path, bytes: &[u8]) -> Result<(), String> {
    let shown = path.display();
    let fail = |e: std::io::Error| format!("--{flag} {shown}: cannot write: {e}");
    let mut temp = tempfile::Builder::new()
        .prefix(".scorelife-")
        .suffix(".tmp")
        .tempfile_in(folder_of(path))
        .map_err(fail)?;
    temp.write_all(bytes)
        .and_then(|()| temp.as_file().sync_all())
        .map_err(fail)?;
    temp.persist(path).map_err(|e| fail(e.error))?;
    Ok(())
}
