//! Where the project's files and SUMO live, and the temporary work folders commands
//! run SUMO in ([`WorkDir`]).
//!
//! SUMO is looked for, in order, under `$SUMO_HOME/bin`, on `PATH`, and in the
//! project-local virtual environment `.venv` that `scripts/setup.sh` fills from PyPI
//! (`eclipse-sumo==1.28.0`). Only a SUMO of version ≥ [`MIN_VERSION`] is accepted.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The oldest SUMO release tat-sumo works with (TraCI API 22).
pub const MIN_VERSION: (u32, u32, u32) = (1, 28, 0);

/// What can go wrong while locating SUMO.
#[derive(Debug, thiserror::Error)]
pub enum ProvisionError {
    #[error(
        "no SUMO >= {}.{}.{} found (looked in {}). Run `scripts/setup.sh` to install \
         eclipse-sumo==1.28.0 from PyPI into the project's .venv, or `pip install \
         eclipse-sumo==1.28.0` and set SUMO_HOME to the installed `sumo` package directory",
        MIN_VERSION.0, MIN_VERSION.1, MIN_VERSION.2, .looked.join(", ")
    )]
    NotFound { looked: Vec<String> },
}

/// One SUMO installation: its binaries and, when known, its `SUMO_HOME` (tools, data).
#[derive(Clone, Debug)]
pub struct SumoInstall {
    /// Directory holding `sumo`, `netconvert`, `netgenerate`, ...
    pub bin_dir: PathBuf,
    /// SUMO_HOME (holds `tools/`, `data/`), where it could be determined.
    pub home: Option<PathBuf>,
    /// Version reported by `sumo --version`.
    pub version: (u32, u32, u32),
}

impl SumoInstall {
    /// Locate SUMO (see the module docs for the search order).
    pub fn find() -> Result<Self, ProvisionError> {
        let mut looked = Vec::new();
        let mut candidates: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
        if let Some(home) = std::env::var_os("SUMO_HOME").map(PathBuf::from) {
            looked.push(format!("$SUMO_HOME/bin ({})", home.display()));
            candidates.push((home.join("bin"), Some(home)));
        }
        if let Some(path) = std::env::var_os("PATH") {
            looked.push("PATH".into());
            for dir in std::env::split_paths(&path) {
                if dir.join("sumo").is_file() {
                    let home = dir
                        .parent()
                        .map(|p| p.join("share/sumo"))
                        .filter(|h| h.is_dir());
                    candidates.push((dir, home));
                }
            }
        }
        let venv = project_root().join(".venv");
        looked.push(format!("{}", venv.display()));
        if let Some(home) = venv_sumo_home(&venv) {
            candidates.push((home.join("bin"), Some(home)));
        }
        for (bin_dir, home) in candidates {
            if let Some(version) = sumo_version(&bin_dir.join("sumo")) {
                if version >= MIN_VERSION {
                    return Ok(Self {
                        bin_dir,
                        home,
                        version,
                    });
                }
                looked.push(format!(
                    "{} (version {}.{}.{}, too old)",
                    bin_dir.display(),
                    version.0,
                    version.1,
                    version.2
                ));
            }
        }
        Err(ProvisionError::NotFound { looked })
    }

    /// Path of one SUMO program (`sumo`, `sumo-gui`, `netconvert`, `netgenerate`, ...).
    pub fn binary(&self, name: &str) -> PathBuf {
        self.bin_dir.join(name)
    }

    /// A `Command` for a SUMO program with `SUMO_HOME` set when known.
    pub fn command(&self, name: &str) -> Command {
        let mut c = Command::new(self.binary(name));
        if let Some(h) = &self.home {
            c.env("SUMO_HOME", h);
        }
        c
    }
}

/// The `sumo` package directory inside a virtual environment, if it holds one.
fn venv_sumo_home(venv: &Path) -> Option<PathBuf> {
    let lib = venv.join("lib");
    let mut entries: Vec<_> = std::fs::read_dir(&lib)
        .ok()?
        .flatten()
        .map(|e| e.path())
        .collect();
    entries.sort();
    entries
        .into_iter()
        .map(|py| py.join("site-packages/sumo"))
        .find(|home| home.join("bin/sumo").is_file())
}

/// Run `sumo --version` and parse the release it names.
fn sumo_version(sumo: &Path) -> Option<(u32, u32, u32)> {
    let out = Command::new(sumo).arg("--version").output().ok()?;
    parse_version(&String::from_utf8_lossy(&out.stdout))
}

/// Parse `Eclipse SUMO sumo 1.28.0` (release) or `Eclipse SUMO sumo v1_28_0+0123-abc` (dev build).
pub fn parse_version(text: &str) -> Option<(u32, u32, u32)> {
    let first = text.lines().next()?;
    first.split_whitespace().find_map(|tok| {
        let tok = tok.trim_start_matches('v');
        let core = tok.split(['+', '-']).next()?;
        let parts: Vec<u32> = core
            .split(['.', '_'])
            .map(|p| p.parse().ok())
            .collect::<Option<_>>()?;
        match parts.as_slice() {
            [a, b, c] => Some((*a, *b, *c)),
            _ => None,
        }
    })
}

/// The project's root: `$TAT_SUMO_ROOT`, else the nearest ancestor of the current
/// directory holding `sumo-nets/` and `Cargo.toml`, else the directory this crate was
/// built from.
pub fn project_root() -> PathBuf {
    if let Some(r) = std::env::var_os("TAT_SUMO_ROOT") {
        return PathBuf::from(r);
    }
    if let Ok(cwd) = std::env::current_dir() {
        for dir in cwd.ancestors() {
            if dir.join("sumo-nets").is_dir() && dir.join("Cargo.toml").is_file() {
                return dir.to_path_buf();
            }
        }
    }
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The Python interpreter of the project's `.venv` (sumolib, traci, libsumo), if present.
pub fn venv_python() -> Option<PathBuf> {
    let p = project_root().join(".venv/bin/python");
    p.is_file().then_some(p)
}

/// A fresh folder for one command's temporary files (SUMO's configs and outputs),
/// `<temp>/tat-sumo-<what>-<pid>-<n>` under [`std::env::temp_dir`], private to the
/// user on Unix; removed with everything in it when dropped. (The run-time stand-in
/// for `tempfile::TempDir`, which is only a test dependency.)
#[derive(Debug)]
pub struct WorkDir {
    path: PathBuf,
}

impl WorkDir {
    /// Create the folder; `what` names the command in its name.
    pub fn new(what: &str) -> std::io::Result<WorkDir> {
        use std::sync::atomic::{AtomicU64, Ordering};
        static NEXT: AtomicU64 = AtomicU64::new(0);
        let base = std::env::temp_dir();
        let mut last = None;
        // Names taken (by a stale folder of a dead process with the same pid) are
        // skipped; a few hundred tries are plenty.
        for _ in 0..256 {
            let n = NEXT.fetch_add(1, Ordering::Relaxed);
            let path = base.join(format!("tat-sumo-{what}-{}-{n}", std::process::id()));
            let mut b = std::fs::DirBuilder::new();
            #[cfg(unix)]
            std::os::unix::fs::DirBuilderExt::mode(&mut b, 0o700);
            match b.create(&path) {
                Ok(()) => return Ok(WorkDir { path }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
                Err(e) => return Err(e),
            }
        }
        Err(last.unwrap_or_else(|| std::io::Error::other("no free temporary folder name")))
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for WorkDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_release_and_dev_versions() {
        assert_eq!(
            parse_version("Eclipse SUMO sumo 1.28.0\n Build features"),
            Some((1, 28, 0))
        );
        assert_eq!(
            parse_version("Eclipse SUMO sumo v1_6_0+1493-02f4414fa4"),
            Some((1, 6, 0))
        );
        assert_eq!(parse_version("nothing here"), None);
    }

    #[test]
    fn work_dirs_are_fresh_private_and_removed() {
        let a = WorkDir::new("test").unwrap();
        let b = WorkDir::new("test").unwrap();
        assert_ne!(a.path(), b.path());
        assert!(a.path().is_dir() && std::fs::read_dir(a.path()).unwrap().next().is_none());
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(a.path()).unwrap().permissions().mode();
            assert_eq!(mode & 0o077, 0, "{mode:o}");
        }
        std::fs::create_dir_all(a.path().join("x/y")).unwrap();
        std::fs::write(a.path().join("x/y/z.txt"), "z").unwrap();
        let kept = a.path().to_path_buf();
        drop(a);
        assert!(!kept.exists());
        assert!(b.path().is_dir());
    }
}
