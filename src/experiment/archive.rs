//! An experiment's archive: the small files its tables are made from, in a folder
//! meant for git (the file's `archive`), so that the tables grow across machines that
//! keep nothing else between sessions. Kept for each finished evaluation: its
//! `results.json` and `provenance.json` (about 50 KB for 32 routes; the route images
//! and SUMO's logs stay in `out`); for each finished training, `runs/<model>.json`:
//! the command that made it, its model and training config, the digest of the weights
//! its evaluations drove and its epochs (losses, ADE, seconds). Weights and datasets
//! are not kept: a row whose evaluations are all archived trains nothing on a new
//! machine; one that must train again (a seed added) has to come out with the same
//! weights, and the digest says whether it did.
//!
//! Layout: `ARCHIVE/evals/<evaluation>/<model>/seed-<seed>/` as under `OUT/evals`, and
//! `ARCHIVE/runs/<model>.json`.

use super::state::{eval_state, EvalState};
use super::ExperimentError;
use crate::eval::provenance::Provenance;
use crate::model::ModelConfig;
use crate::train::{EpochRow, TrainConfig};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// `format` of a `runs/<model>.json`.
pub const RUN_FORMAT: &str = "tat-sumo-archived-run/1";

/// The files of a finished evaluation the archive keeps.
const EVAL_FILES: [&str; 2] = ["results.json", crate::eval::provenance::PROVENANCE_FILE];

/// What the archive keeps of a finished training.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RunRecord {
    pub format: String,
    /// The `tat-sumo train` line that made it, as run from the experiment's root.
    pub command: String,
    pub model: ModelConfig,
    pub train: TrainConfig,
    /// The digest of the weights its evaluations loaded (as `provenance.json` has it).
    pub model_sha256: String,
    pub epochs: Vec<EpochRow>,
}

impl RunRecord {
    /// What differs from the training the experiment file asks for now.
    fn differences(&self, command: &str, model: &ModelConfig, train: &TrainConfig) -> Vec<String> {
        let mut out = Vec::new();
        if self.command != command {
            out.push(format!(
                "command: `{}` there, `{command}` here",
                self.command
            ));
        }
        if &self.model != model {
            out.push("the model's config".into());
        }
        if &self.train != train {
            out.push("the training config".into());
        }
        out
    }
}

/// An experiment's archive folder.
#[derive(Clone, Debug)]
pub struct Archive {
    pub dir: PathBuf,
}

impl Archive {
    /// Where one evaluation's records of a model and seed are kept.
    pub fn eval_dir(&self, evaluation: &str, model: &str, seed: u64) -> PathBuf {
        self.dir
            .join(super::spec::EVALS_DIR)
            .join(evaluation)
            .join(model)
            .join(format!("seed-{seed}"))
    }

    fn run_path(&self, model: &str) -> PathBuf {
        self.dir
            .join(super::spec::RUNS_DIR)
            .join(format!("{model}.json"))
    }

    /// Keep a finished evaluation's records (`from` is its `eval --out`); an identical
    /// copy is left alone. Returns whether anything was written.
    pub fn store_eval(
        &self,
        from: &Path,
        evaluation: &str,
        model: &str,
        seed: u64,
    ) -> Result<bool, ExperimentError> {
        let to = self.eval_dir(evaluation, model, seed);
        let mut wrote = false;
        for name in EVAL_FILES {
            let bytes = std::fs::read(from.join(name)).map_err(io(&from.join(name)))?;
            wrote |= write_if_changed(&to.join(name), &bytes)?;
        }
        Ok(wrote)
    }

    /// Keep a finished training's record. Returns whether anything was written.
    pub fn store_run(&self, name: &str, record: &RunRecord) -> Result<bool, ExperimentError> {
        let text = serde_json::to_string_pretty(record).expect("plain data serialises") + "\n";
        write_if_changed(&self.run_path(name), text.as_bytes())
    }

    /// The archived training of a model, if any.
    pub fn run(&self, name: &str) -> Result<Option<RunRecord>, ExperimentError> {
        let path = self.run_path(name);
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(io(&path)(e)),
        };
        let record: RunRecord =
            serde_json::from_str(&text).map_err(|source| ExperimentError::Json {
                path: path.clone(),
                source,
            })?;
        if record.format != RUN_FORMAT {
            return Err(ExperimentError::Archive {
                path,
                problem: format!("format {:?}, expected {RUN_FORMAT:?}", record.format),
            });
        }
        Ok(Some(record))
    }

    /// The archived training of a model, checked against the one the file asks for
    /// now: `None` when there is none, an error when it was made another way (its
    /// records must not be mixed with this row's).
    pub fn matching_run(
        &self,
        name: &str,
        command: &str,
        model: &ModelConfig,
        train: &TrainConfig,
    ) -> Result<Option<RunRecord>, ExperimentError> {
        let Some(record) = self.run(name)? else {
            return Ok(None);
        };
        let differences = record.differences(command, model, train);
        if differences.is_empty() {
            Ok(Some(record))
        } else {
            Err(ExperimentError::Archive {
                path: self.run_path(name),
                problem: format!(
                    "archived from another training ({}); remove it and {} to train \
                     and evaluate this model anew",
                    differences.join("; "),
                    self.dir
                        .join(super::spec::EVALS_DIR)
                        .join("*")
                        .join(name)
                        .display()
                ),
            })
        }
    }

    /// How far the archived records of one evaluation got, checked against the
    /// provenance `eval` would write now (an archive made from other inputs is an
    /// error, as an `out` folder is).
    pub fn eval_state(
        &self,
        evaluation: &str,
        model: &str,
        seed: u64,
        expected: &Provenance,
        total_routes: usize,
    ) -> Result<EvalState, ExperimentError> {
        eval_state(
            &self.eval_dir(evaluation, model, seed),
            expected,
            total_routes,
        )
    }
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> ExperimentError + '_ {
    move |source| ExperimentError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Write `bytes` to `path` through a temporary file (a reader never sees half a
/// file), unless it holds them already.
fn write_if_changed(path: &Path, bytes: &[u8]) -> Result<bool, ExperimentError> {
    if std::fs::read(path).is_ok_and(|b| b == bytes) {
        return Ok(false);
    }
    let parent = path.parent().expect("archive paths have a folder");
    std::fs::create_dir_all(parent).map_err(io(parent))?;
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".tmp");
    let tmp = path.with_file_name(name);
    std::fs::write(&tmp, bytes)
        .and_then(|_| std::fs::rename(&tmp, path))
        .map_err(io(path))?;
    Ok(true)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record() -> RunRecord {
        RunRecord {
            format: RUN_FORMAT.into(),
            command: "tat-sumo train --decoder gru".into(),
            model: ModelConfig::compact(),
            train: TrainConfig::for_model(&ModelConfig::compact()),
            model_sha256: "ab".repeat(32),
            epochs: Vec::new(),
        }
    }

    #[test]
    fn a_run_record_round_trips_and_another_training_is_refused_by_name() {
        let tmp = tempfile::tempdir().unwrap();
        let a = Archive {
            dir: tmp.path().join("records"),
        };
        let r = record();
        assert!(a.run("gru").unwrap().is_none());
        assert!(a.store_run("gru", &r).unwrap());
        assert!(
            !a.store_run("gru", &r).unwrap(),
            "an identical copy is left alone"
        );
        let got = a
            .matching_run("gru", &r.command, &r.model, &r.train)
            .unwrap()
            .unwrap();
        assert_eq!(got.model_sha256, r.model_sha256);
        let mut train = r.train.clone();
        train.epochs += 1;
        let e = a
            .matching_run("gru", "tat-sumo train --decoder tat-ct", &r.model, &train)
            .unwrap_err()
            .to_string();
        assert!(e.contains("records/runs/gru.json"), "{e}");
        assert!(
            e.contains("command: `tat-sumo train --decoder gru` there"),
            "{e}"
        );
        assert!(e.contains("the training config"), "{e}");
        assert!(!e.contains("the model's config"), "{e}");
        // A file of another format is named, not misread.
        let mut other = r.clone();
        other.format = "tat-sumo-archived-run/0".into();
        a.store_run("gru", &other).unwrap();
        let e = a.run("gru").unwrap_err().to_string();
        assert!(e.contains("format \"tat-sumo-archived-run/0\""), "{e}");
    }

    #[test]
    fn an_evaluation_is_kept_as_its_two_files() {
        let tmp = tempfile::tempdir().unwrap();
        let from = tmp.path().join("out/evals/e/m/seed-3");
        std::fs::create_dir_all(&from).unwrap();
        std::fs::write(from.join("results.json"), "{}").unwrap();
        std::fs::write(from.join("provenance.json"), "{\"seed\": 3}").unwrap();
        std::fs::write(from.join("route_0.png"), "png").unwrap();
        let a = Archive {
            dir: tmp.path().join("records"),
        };
        assert!(a.store_eval(&from, "e", "m", 3).unwrap());
        assert!(!a.store_eval(&from, "e", "m", 3).unwrap());
        let kept = a.eval_dir("e", "m", 3);
        let mut names: Vec<_> = std::fs::read_dir(&kept)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        names.sort();
        assert_eq!(names, ["provenance.json", "results.json"]);
        // A missing file of the evaluation is an error naming it.
        std::fs::remove_file(from.join("provenance.json")).unwrap();
        let e = a.store_eval(&from, "e", "m", 3).unwrap_err().to_string();
        assert!(e.contains("seed-3/provenance.json"), "{e}");
    }
}
