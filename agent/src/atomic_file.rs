//! Files that are either the old version or the new one, never half of either: written beside
//! the target and renamed into place, so a run stopped mid-write keeps what it had.

use std::path::Path;

/// Writes `bytes` to `path` through `<path>.partial` and a rename.
pub fn write(path: &Path, bytes: impl AsRef<[u8]>) -> std::io::Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".partial");
    std::fs::write(&tmp, bytes)?;
    std::fs::rename(&tmp, path)
}
