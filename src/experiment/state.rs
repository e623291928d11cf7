//! How far each part of an experiment got, read from what is on disk: a training run
//! is missing, half done (its `checkpoint.json` has fewer epochs than the budget) or
//! done; an evaluation has no results, some of its routes, or all of them. A folder
//! made with other settings (another model config, another budget, another model's
//! weights) is an error, never resumed into.

use super::ExperimentError;
use crate::eval::provenance::Provenance;
use crate::model::ModelConfig;
use crate::score::Results;
use crate::train::TrainConfig;
use serde_json::Value;
use std::path::Path;

/// A training run's state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunState {
    /// Nothing trained yet (no finished epoch).
    Missing,
    /// Some epochs finished: `train --resume` continues.
    Partial { epochs_done: usize, epochs: usize },
    /// Every epoch of the budget finished and the evaluated weights are there.
    Done { epochs: usize },
}

impl std::fmt::Display for RunState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunState::Missing => f.write_str("not started"),
            RunState::Partial {
                epochs_done,
                epochs,
            } => write!(f, "{epochs_done} of {epochs} epochs"),
            RunState::Done { epochs } => write!(f, "done, {epochs} epochs"),
        }
    }
}

/// What the run in `dir` has done, given the settings it must have been made with.
/// `model_dir` is the folder evaluations load (`dir/best` or `dir`).
pub fn run_state(
    dir: &Path,
    model_dir: &Path,
    model: &ModelConfig,
    train: &TrainConfig,
) -> Result<RunState, ExperimentError> {
    if !dir.exists() {
        return Ok(RunState::Missing);
    }
    let train_json = dir.join("train.json");
    if let Some(found) = read_json::<TrainConfig>(&train_json)? {
        if &found != train {
            return Err(mismatch(&train_json, &found, train));
        }
    }
    let config_json = dir.join(crate::model::weights::CONFIG_FILE);
    if let Some(found) = read_json::<ModelConfig>(&config_json)? {
        if &found != model {
            return Err(mismatch(&config_json, &found, model));
        }
    }
    let (epochs_done, _) = crate::train::finished_epochs(dir)?;
    Ok(if epochs_done == 0 {
        RunState::Missing
    } else if epochs_done >= train.epochs && missing_model_file(model_dir).is_none() {
        RunState::Done {
            epochs: epochs_done,
        }
    } else {
        RunState::Partial {
            epochs_done,
            epochs: train.epochs,
        }
    })
}

/// The files an evaluation loads from a model folder.
const MODEL_FILES: [&str; 3] = [
    crate::model::weights::CONFIG_FILE,
    crate::model::weights::WEIGHTS_FILE,
    crate::sensors::RIG_FILE,
];

fn missing_model_file(dir: &Path) -> Option<&'static str> {
    MODEL_FILES.into_iter().find(|f| !dir.join(f).is_file())
}

/// A trained model from outside the experiment (a row's `dir`) is done when its files
/// are there; a missing one is an error, not a training to wait for.
pub fn trained_dir_state(dir: &Path) -> Result<RunState, ExperimentError> {
    match missing_model_file(dir) {
        Some(file) => Err(ExperimentError::NotAModel {
            dir: dir.to_path_buf(),
            file,
        }),
        None => Ok(RunState::Done { epochs: 0 }),
    }
}

fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<Option<T>, ExperimentError> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(source) => {
            return Err(ExperimentError::Io {
                path: path.to_path_buf(),
                source,
            })
        }
    };
    serde_json::from_str(&text)
        .map(Some)
        .map_err(|source| ExperimentError::Json {
            path: path.to_path_buf(),
            source,
        })
}

fn mismatch<T: serde::Serialize>(file: &Path, found: &T, wanted: &T) -> ExperimentError {
    let (a, b) = (
        serde_json::to_value(found).unwrap_or(Value::Null),
        serde_json::to_value(wanted).unwrap_or(Value::Null),
    );
    let mut differences = Vec::new();
    diff(&a, &b, &mut String::new(), &mut differences);
    ExperimentError::Mismatch {
        file: file.to_path_buf(),
        differences,
    }
}

/// The dotted keys where `there` and `here` differ, as `key: X there, Y here`.
fn diff(there: &Value, here: &Value, path: &mut String, out: &mut Vec<String>) {
    match (there, here) {
        (Value::Object(a), Value::Object(b)) => {
            let keys: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
            for k in keys {
                let len = path.len();
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(k);
                diff(
                    a.get(k).unwrap_or(&Value::Null),
                    b.get(k).unwrap_or(&Value::Null),
                    path,
                    out,
                );
                path.truncate(len);
            }
        }
        (a, b) if a != b => out.push(format!("{path}: {a} there, {b} here")),
        _ => {}
    }
}

/// An evaluation's state (one model, one seed, one route file).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EvalState {
    /// No results yet.
    Missing,
    /// Some routes driven: `eval --resume` drives the rest.
    Partial { records: usize, total: usize },
    /// Every route has its record.
    Done { records: usize },
}

/// What the evaluation in `dir` has done, given the provenance it must have (the one
/// `eval` would write now) and the number of routes of its file.
pub fn eval_state(
    dir: &Path,
    expected: &Provenance,
    total_routes: usize,
) -> Result<EvalState, ExperimentError> {
    let results = dir.join("results.json");
    if !results.exists() {
        return Ok(EvalState::Missing);
    }
    expected
        .check_same(dir, Provenance::read(dir)?.as_ref())
        .map_err(|source| ExperimentError::StaleEval {
            dir: dir.to_path_buf(),
            source,
        })?;
    let records = Results::read(&results)?.records.len();
    Ok(if records >= total_routes {
        EvalState::Done { records }
    } else {
        EvalState::Partial {
            records,
            total: total_routes,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_is_missing_half_done_or_done_and_never_mixed() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("run");
        let model = ModelConfig::compact();
        let mut train = TrainConfig::for_model(&model);
        train.epochs = 2;
        let best = dir.join("best");
        let state = || run_state(&dir, &best, &model, &train);
        assert_eq!(state().unwrap(), RunState::Missing);
        std::fs::create_dir_all(&best).unwrap();
        std::fs::write(
            dir.join("train.json"),
            serde_json::to_string(&train).unwrap(),
        )
        .unwrap();
        assert_eq!(state().unwrap(), RunState::Missing, "no epoch finished");
        let row = |epoch: usize| {
            serde_json::json!({"epoch": epoch, "lr": 1e-4, "train_loss": 1.0, "val_loss": null,
                "val_ade": null, "val_fde": null, "train_samples_per_s": 1.0, "seconds": 1.0})
        };
        let ckpt = |done: usize| {
            let rows: Vec<_> = (1..=done).map(row).collect();
            serde_json::json!({"epochs_done": done, "rows": rows, "best_val_ade": 1.0}).to_string()
        };
        std::fs::write(dir.join("checkpoint.json"), ckpt(1)).unwrap();
        assert_eq!(
            state().unwrap(),
            RunState::Partial {
                epochs_done: 1,
                epochs: 2
            }
        );
        std::fs::write(dir.join("checkpoint.json"), ckpt(2)).unwrap();
        assert!(
            matches!(state().unwrap(), RunState::Partial { .. }),
            "no weights in best/ yet"
        );
        for f in ["config.json", "model.safetensors", "rig.json"] {
            std::fs::write(best.join(f), "x").unwrap();
        }
        assert_eq!(state().unwrap(), RunState::Done { epochs: 2 });

        // Another budget or another model config: refused, the differing keys named.
        let mut other = train.clone();
        other.lr = 2e-4;
        let e = run_state(&dir, &best, &model, &other)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("train.json") && e.contains("lr: 0.0001 there, 0.0002 here"),
            "{e}"
        );
        crate::model::weights::write_config(&dir.join("config.json"), &model).unwrap();
        let mut gelu = model.clone();
        gelu.decoder.tat.activation = crate::model::Activation::Gelu;
        let e = run_state(&dir, &best, &gelu, &train)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("config.json")
                && e.contains("decoder.tat.activation: \"leaky_relu\" there, \"gelu\" here"),
            "{e}"
        );
        assert_eq!(
            run_state(&dir, &best, &model, &train).unwrap(),
            RunState::Done { epochs: 2 }
        );
    }

    #[test]
    fn an_evaluation_is_missing_partial_or_done_and_never_mixed() {
        use crate::eval::provenance::FORMAT;
        use crate::score::{RouteMeta, RouteRecord, RouteStatus, Scores};
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        let prov = Provenance {
            format: FORMAT.into(),
            tat_sumo_version: "0".into(),
            routes_file: "r.xml".into(),
            routes_sha256: "ab".repeat(32),
            net: "n".into(),
            net_sha256: "cd".repeat(32),
            agent: "tat-ct".into(),
            model_sha256: Some("ef".repeat(32)),
            seed: 1,
            traffic: None,
            events_per_km: 0.0,
            creep: true,
            heads: crate::agent::HeadsUse::Drive,
        };
        assert_eq!(eval_state(dir, &prov, 2).unwrap(), EvalState::Missing);
        let mut results = Results::new(2);
        let record = |index| RouteRecord {
            index,
            route_id: format!("RouteScenario_{index}"),
            status: RouteStatus::Completed,
            infractions: Default::default(),
            scores: Scores::default(),
            meta: RouteMeta::default(),
        };
        results.upsert(record(0));
        results.write(&dir.join("results.json")).unwrap();
        prov.write(dir).unwrap();
        assert_eq!(
            eval_state(dir, &prov, 2).unwrap(),
            EvalState::Partial {
                records: 1,
                total: 2
            }
        );
        results.upsert(record(1));
        results.write(&dir.join("results.json")).unwrap();
        assert_eq!(
            eval_state(dir, &prov, 2).unwrap(),
            EvalState::Done { records: 2 }
        );
        // The model retrained since: its digest differs, the folder is refused.
        let mut newer = prov.clone();
        newer.model_sha256 = Some("00".repeat(32));
        let e = eval_state(dir, &newer, 2).unwrap_err().to_string();
        assert!(e.contains("made from other inputs"), "{e}");
    }
}
