//! Output files. Files written whole or not at all: to a temporary file beside the
//! target, then renamed over it (a rename within one folder is atomic on POSIX file
//! systems), so that a reader, or a run killed mid-write, never sees half a file under the
//! final name; and the VTK frames of `surfdem run --vtk` ([`vtk`]).

pub mod columns;
pub mod paths;
pub mod table_text;
pub mod vtk;

use std::path::{Path, PathBuf};

/// The temporary file `write_atomic` uses for `path`: `NAME.tmp` in the same folder.
pub fn temporary(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".tmp");
    path.with_file_name(name)
}

/// Writes `bytes` to `path` through [`temporary`] and a rename.
pub fn write_atomic(path: &Path, bytes: impl AsRef<[u8]>) -> std::io::Result<()> {
    let tmp = temporary(path);
    std::fs::write(&tmp, bytes)?;
    std::fs::rename(&tmp, path)
}
