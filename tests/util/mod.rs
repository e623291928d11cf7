//! Shared helpers for integration tests.

use std::path::PathBuf;

/// The project's root directory.
#[allow(dead_code)]
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}
