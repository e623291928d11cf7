//! One writer per output folder: a training run's or an evaluation's folder is held by
//! one tat-sumo process at a time, so that two runs (two `experiment` processes on
//! one model, a retried cluster job beside a live one) never interleave their
//! checkpoints or records. [`DirLock::acquire`] takes an exclusive advisory lock
//! (`flock`, std's `File::try_lock`) on `DIR/.tat-sumo.lock`; the OS drops it when the
//! process ends, however it ends, so a killed run leaves nothing stale behind. The
//! file itself stays (empty) and means nothing without the lock. On a filesystem that
//! cannot lock (some network mounts answer ENOLCK) the folder is used unguarded, with
//! a warning, rather than not at all.

use std::fs::{File, OpenOptions, TryLockError};
use std::path::{Path, PathBuf};

/// The lock file in a held folder.
pub const LOCK_FILE: &str = ".tat-sumo.lock";

/// A folder held by this process until dropped.
#[derive(Debug)]
pub struct DirLock {
    _file: File,
}

/// Why a folder could not be held.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    #[error(
        "{}: another tat-sumo process is writing this folder (it holds {LOCK_FILE}); wait for \
         it to end, or use another folder",
        dir.display()
    )]
    Busy { dir: PathBuf },
    #[error("{}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

impl DirLock {
    /// Hold `dir` (which must exist), or say who holds it; never waits.
    pub fn acquire(dir: &Path) -> Result<DirLock, LockError> {
        let path = dir.join(LOCK_FILE);
        let io = |source| LockError::Io {
            path: path.clone(),
            source,
        };
        let file = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(io)?;
        match file.try_lock() {
            Ok(()) => Ok(DirLock { _file: file }),
            Err(TryLockError::WouldBlock) => Err(LockError::Busy {
                dir: dir.to_path_buf(),
            }),
            Err(TryLockError::Error(e)) => {
                tracing::warn!(
                    path = %path.display(),
                    error = %e,
                    "cannot lock the folder; nothing keeps a second process out of it"
                );
                Ok(DirLock { _file: file })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_folder_is_busy_until_its_lock_is_dropped() {
        let dir = tempfile::tempdir().unwrap();
        let held = DirLock::acquire(dir.path()).unwrap();
        // flock locks belong to the open file, so a second open in this process
        // contends like another process would.
        let e = DirLock::acquire(dir.path()).unwrap_err();
        assert!(matches!(e, LockError::Busy { .. }), "{e}");
        assert!(e.to_string().contains("another tat-sumo process"), "{e}");
        drop(held);
        let again = DirLock::acquire(dir.path());
        assert!(again.is_ok(), "{again:?}");
        let e = DirLock::acquire(&dir.path().join("missing")).unwrap_err();
        assert!(matches!(e, LockError::Io { .. }), "{e}");
        assert!(e.to_string().ends_with("missing/.tat-sumo.lock"), "{e}");
    }
}
