//! Output files, the same for every command: a missing parent directory of `--out`,
//! `--csv` or `--plot` is created, and a failure names the path and the system's reason
//! once.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use anyhow::{Context, Result};

/// Creates the directories above `path` that do not exist yet.
pub fn create_parent(path: &Path) -> Result<()> {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => create_dir(parent),
        _ => Ok(()),
    }
}

/// Creates the directory `dir` and any missing above it.
pub fn create_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the directory '{}'", dir.display()))
}

/// Writes `contents` to `path`, creating its parent directories.
pub fn write(path: impl AsRef<Path>, contents: impl AsRef<[u8]>) -> Result<()> {
    let path = path.as_ref();
    create_parent(path)?;
    std::fs::write(path, contents).with_context(|| format!("cannot write '{}'", path.display()))
}

/// Creates (or truncates) `path` for writing, buffered, creating its parent directories.
pub fn create(path: impl AsRef<Path>) -> Result<BufWriter<File>> {
    let path = path.as_ref();
    create_parent(path)?;
    File::create(path)
        .map(BufWriter::new)
        .with_context(|| format!("cannot write '{}'", path.display()))
}
