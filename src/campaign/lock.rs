//! One campaign process per folder: `DIR/campaign.lock` holds the id of the process that
//! runs the campaign. A second `surfdem campaign` on the same folder is refused (it would
//! run the same scenes into the same files); a lock whose process is gone (kill -9) is
//! taken over, so resume still works. Whether a process runs is read from /proc (Linux);
//! where there is no /proc every lock counts as stale.

use super::expand::CampaignError;
use std::io::Write;
use std::path::{Path, PathBuf};

const LOCK_FILE: &str = "campaign.lock";

/// The folder's lock, released (the file removed) when dropped.
pub struct FolderLock {
    path: PathBuf,
}

fn error(path: &Path, message: impl std::fmt::Display) -> CampaignError {
    CampaignError {
        file: path.display().to_string(),
        message: message.to_string(),
    }
}

fn is_running(pid: u32) -> bool {
    Path::new(&format!("/proc/{pid}")).exists()
}

/// The process id the lock file `path` names, if it names one.
fn holder(path: &Path) -> Option<u32> {
    std::fs::read_to_string(path).ok()?.trim().parse().ok()
}

/// Whether a live campaign process holds `out`'s lock.
pub fn held(out: &Path) -> bool {
    holder(&out.join(LOCK_FILE)).is_some_and(is_running)
}

impl FolderLock {
    /// Creates `out` if needed and takes its lock.
    pub fn acquire(out: &Path) -> Result<FolderLock, CampaignError> {
        std::fs::create_dir_all(out).map_err(|e| error(out, e))?;
        let path = out.join(LOCK_FILE);
        loop {
            match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut file) => {
                    write!(file, "{}", std::process::id()).map_err(|e| error(&path, e))?;
                    return Ok(FolderLock { path });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    match holder(&path) {
                        Some(pid) if is_running(pid) => {
                            return Err(error(&path, format!(
                                "another surfdem campaign (process {pid}) is running in this folder: wait for it or stop it (two would run the same scenes into the same files)")));
                        }
                        // Its process is gone: take the lock over.
                        _ => std::fs::remove_file(&path).map_err(|e| error(&path, e))?,
                    }
                }
                Err(e) => return Err(error(&path, e)),
            }
        }
    }
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}
