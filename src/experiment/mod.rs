//! Experiments: many models trained on one budget and evaluated on the same routes
//! and seeds, reported as tables with intervals beside a paper's numbers, and the
//! paper's claims tested by paired differences (`tat-sumo experiment FILE`).
//!
//! - [`spec`]: the experiment file (TOML): budget, models (each a `train` command),
//!   evaluations, tables, claims, the paper's numbers; the `train` and `eval` command
//!   lines of every part.
//! - [`state`]: what is done, half done or missing, read from the runs' and
//!   evaluations' folders; folders made from other settings are refused.
//! - [`stats`]: the seeded bootstrap over route × seed, paired differences, verdicts.
//! - [`report`]: the tables (`tables.md`, `tables.json`) from the results folders.
//! - [`archive`]: the records the tables are made from, kept in a folder for git so
//!   they outlive the machine (weights and datasets are not kept).
//! - [`compare`]: any two agents' `eval` folders, paired (`tat-sumo compare`).
//!
//! The commands themselves run in `cli::experiment`, through `train` and `eval`'s own
//! code, so an experiment's runs are exactly what its printed commands make.

pub mod archive;
pub mod compare;
pub mod report;
pub mod spec;
pub mod state;
pub mod stats;

pub use report::Report;
pub use spec::{Experiment, Metric};
pub use state::{eval_state, run_state, trained_dir_state, EvalState, RunState};

use crate::agent::AgentKind;
use crate::model::DecoderKind;
use std::path::PathBuf;

/// The agent a model of this decoder drives as (`eval --agent`).
pub fn agent_for(decoder: DecoderKind) -> AgentKind {
    match decoder {
        DecoderKind::TatCt => AgentKind::TatCt,
        DecoderKind::TatRt => AgentKind::TatRt,
        DecoderKind::Tet => AgentKind::Tet,
        DecoderKind::Gru => AgentKind::Gru,
        DecoderKind::Cilrs => AgentKind::Cilrs,
    }
}

/// What keeps an experiment from going on.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    #[error(transparent)]
    File(#[from] crate::file_error::FileError),
    #[error("{}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{}: not the JSON expected", path.display())]
    Json {
        path: PathBuf,
        source: serde_json::Error,
    },
    #[error(
        "{}: the run there was made with other settings ({}); remove its folder to train \
         it anew, or give this model another name",
        file.display(),
        differences.join("; ")
    )]
    Mismatch {
        file: PathBuf,
        differences: Vec<String>,
    },
    #[error(
        "{}: these results were made from other inputs (the model retrained, another \
         route file, ...); remove the folder to evaluate anew",
        dir.display()
    )]
    StaleEval {
        dir: PathBuf,
        source: crate::eval::provenance::ProvenanceError,
    },
    #[error(
        "evaluation {evaluation}: {} and {} drove different route files; paired \
         comparisons need the same routes",
        a.display(),
        b.display()
    )]
    MixedRoutes {
        evaluation: String,
        a: PathBuf,
        b: PathBuf,
    },
    #[error("{what}")]
    Unpaired { what: String },
    #[error("{}: {problem}", path.display())]
    Archive { path: PathBuf, problem: String },
    #[error("{}: no {file} (expected a trained model directory)", dir.display())]
    NotAModel { dir: PathBuf, file: &'static str },
    #[error(transparent)]
    Train(#[from] crate::train::TrainError),
    #[error(transparent)]
    Provenance(#[from] crate::eval::provenance::ProvenanceError),
    #[error(transparent)]
    Results(#[from] crate::score::ResultsError),
}
