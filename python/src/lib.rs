//! `tat_sumo._native`: the Rust side of the Python package. A thin binding over the
//! `tat-sumo` library — every number comes from the library's own loop, criteria,
//! sensors and models; this crate only moves bytes, floats and errors across.
//!
//! - [`env`]: an episode stepped from Python ([`tat_sumo::sim::SteppedEpisode`]),
//!   which the package's Gymnasium environment wraps.
//! - [`eval`]: `tat-sumo eval` with a Python agent (or a built-in one).
//! - [`data`]: training samples of a collected dataset, and trained models.
//!
//! Errors: bad input raises `ValueError` (or `FileNotFoundError` for a missing
//! file) with the library's message, which names the file, element or argument; a
//! failure of the environment (no SUMO, SUMO refusing a net or dying) raises
//! `SimulationError`. Nothing here panics on input; Ctrl-C is checked while Rust
//! waits, and ends the episodes (and their SUMO processes) before it is raised.

mod data;
mod env;
mod eval;

use pyo3::exceptions::{PyFileNotFoundError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    _native,
    SimulationError,
    PyRuntimeError,
    "SUMO could not run the episode (not found, refused the net, or died): a failure of the environment, not of the agent."
);

/// An error's whole chain, outermost first (`a: b: c`).
fn chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut s = e.to_string();
    let mut src = e.source();
    while let Some(c) = src {
        let t = c.to_string();
        if !s.contains(&t) {
            s.push_str(": ");
            s.push_str(&t);
        }
        src = c.source();
    }
    s
}

/// Whether an error's chain holds a missing file.
fn is_not_found(e: &(dyn std::error::Error + 'static)) -> bool {
    let mut cur = Some(e);
    while let Some(c) = cur {
        if let Some(io) = c.downcast_ref::<std::io::Error>() {
            if io.kind() == std::io::ErrorKind::NotFound {
                return true;
            }
        }
        cur = c.source();
    }
    false
}

/// Bad input as a Python exception: `FileNotFoundError` when a file is missing,
/// else `ValueError`, with the whole chain of messages.
fn input_error(e: &(dyn std::error::Error + 'static)) -> PyErr {
    if is_not_found(e) {
        PyFileNotFoundError::new_err(chain(e))
    } else {
        PyValueError::new_err(chain(e))
    }
}

/// An `anyhow` error (the command line's) as a Python exception.
fn anyhow_error(e: &anyhow::Error) -> PyErr {
    let msg = format!("{e:#}");
    let env_failure = e.chain().any(|c| {
        matches!(
            c.downcast_ref::<tat_sumo::sim::EpisodeError>(),
            Some(tat_sumo::sim::EpisodeError::Sumo { .. })
        )
    });
    if env_failure {
        SimulationError::new_err(msg)
    } else if e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::NotFound)
    }) {
        PyFileNotFoundError::new_err(msg)
    } else {
        PyValueError::new_err(msg)
    }
}

/// The project's root folder (routes/, sumo-nets/, models/).
#[pyfunction]
fn project_root() -> String {
    tat_sumo::provision::project_root().display().to_string()
}

/// The default sensor rig as JSON (the schema of a model's rig.json).
#[pyfunction]
fn default_rig_json() -> String {
    serde_json::to_string(&tat_sumo::sensors::SensorRig::default()).unwrap_or_default()
}

/// The tat-sumo version this module was built from.
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("SimulationError", m.py().get_type::<SimulationError>())?;
    m.add_function(wrap_pyfunction!(project_root, m)?)?;
    m.add_function(wrap_pyfunction!(default_rig_json, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add_class::<env::Env>()?;
    m.add_function(wrap_pyfunction!(eval::evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(eval::check_agent, m)?)?;
    m.add_class::<data::SampleSet>()?;
    m.add_class::<data::Model>()?;
    Ok(())
}
