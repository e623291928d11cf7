//! The experiment file (TOML): one training budget, the models (each a `tat-sumo
//! train` command), the evaluations (route files × seeds), the tables and the claims
//! to test, the paper's numbers beside them. Read and checked whole before anything
//! runs: an unknown key, a name used twice or a reference to a model or evaluation that
//! does not exist is an error naming the file, line and column.
//!
//! Paths are relative to `root`, which is itself relative to the file's folder (so
//! `experiments/paper.toml` says `root = ".."` and names `data/train7`); so are the
//! paths in a model's `train` flags and an evaluation's `flags`. Every command of an
//! experiment runs from `root`, and the paths [`Experiment`] gives are relative to it.

use crate::file_error::{self, line_col, FileError, ParseError, Problem};
use crate::score::InfractionKind;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};
use std::ffi::OsString;
use std::path::{Component, Path, PathBuf};
use toml::Spanned;

/// The file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentFile {
    /// The folder every other path is relative to, relative to this file's folder.
    #[serde(default = "dot")]
    pub root: PathBuf,
    /// Where runs, evaluations and tables go.
    pub out: PathBuf,
    /// A folder for git where the records the tables are made from are kept
    /// ([`super::archive`]): the tables outlive the machine that made them.
    #[serde(default)]
    pub archive: Option<PathBuf>,
    /// The heading of the tables' markdown.
    #[serde(default = "default_title")]
    pub title: String,
    /// Markdown shown above the tables (what differs from the paper's setup, ...).
    #[serde(default)]
    pub notes: String,
    pub budget: Budget,
    #[serde(default)]
    pub bootstrap: Bootstrap,
    pub models: Vec<ModelSpec>,
    pub evaluations: Vec<EvaluationSpec>,
    #[serde(default)]
    pub tables: Vec<TableSpec>,
    #[serde(default)]
    pub claims: Vec<ClaimSpec>,
    #[serde(default)]
    pub report: ReportSpec,
}

fn dot() -> PathBuf {
    PathBuf::from(".")
}

fn default_title() -> String {
    "Experiment".into()
}

/// What every model is trained with: the `train` flags they all share.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Budget {
    /// Dataset folders written by `tat-sumo collect`.
    pub data: Vec<PathBuf>,
    #[serde(default = "compact")]
    pub preset: String,
    pub epochs: usize,
    pub batch_size: usize,
    pub lr: f64,
    #[serde(default)]
    pub seed: u64,
    pub max_train_samples: Option<usize>,
    pub max_val_samples: Option<usize>,
    #[serde(default = "default_validation_share")]
    pub validation_share: f64,
    /// Which weights are evaluated: the best epoch by validation ADE (`best/`, as the
    /// shipped models) or the last.
    #[serde(default)]
    pub checkpoint: CheckpointChoice,
}

fn compact() -> String {
    "compact".into()
}

fn default_validation_share() -> f64 {
    0.1
}

/// Which weights of a run are evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CheckpointChoice {
    /// `RUN/best/`: the epoch with the lowest validation ADE.
    #[default]
    Best,
    /// `RUN/`: the last epoch.
    Last,
}

/// The bootstrap behind every interval (each key optional).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Bootstrap {
    pub resamples: usize,
    pub seed: u64,
}

impl Default for Bootstrap {
    fn default() -> Self {
        Bootstrap {
            resamples: 10_000,
            seed: 0,
        }
    }
}

/// One model: a row of the tables, trained by one `train` command — or driving the
/// weights another row trained in another way (`weights`, `eval`).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// Its folder name under `OUT/runs` and how tables and claims name it.
    pub name: Spanned<String>,
    /// The row label in the tables (`TAT-CT`, `AIM`, ...).
    pub row: String,
    /// The `train` flags that make this model what it is (`--decoder`, `--backbone`,
    /// `--activation`, `--config FILE`, ...); the budget's flags are added to them.
    #[serde(default)]
    pub train: Vec<String>,
    /// Datasets this row trains on besides the budget's (DAgger's on-policy frames):
    /// the same number of samples an epoch, drawn from more frames.
    #[serde(default)]
    pub data: Vec<PathBuf>,
    /// Another model of the file whose trained weights this row drives; it trains
    /// nothing itself (no `train` flags), its `eval` flags make the difference.
    #[serde(default)]
    pub weights: Option<Spanned<String>>,
    /// A trained model directory from outside the experiment (a shipped model,
    /// `models/tat-ct`), evaluated as it is: the row trains nothing, and rows that
    /// fine-tune from it (`train --init`) are compared with it on the same routes.
    #[serde(default)]
    pub dir: Option<Spanned<PathBuf>>,
    /// `eval` flags of this row alone (`--heads gate`, `--no-creep`), after the
    /// evaluation's.
    #[serde(default)]
    pub eval: Vec<String>,
    /// The paper's numbers, by evaluation name.
    #[serde(default)]
    pub paper: BTreeMap<String, PaperNumbers>,
}

impl ModelSpec {
    /// Whether this row trains (neither `weights` of another row nor a `dir`).
    pub fn trains(&self) -> bool {
        self.weights.is_none() && self.dir.is_none()
    }
}

/// What the paper reports for a model on one evaluation: DS, RC, IS and infractions
/// per km (the keys of a record's `infractions`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperNumbers {
    pub ds: Option<f64>,
    pub rc: Option<f64>,
    pub is: Option<f64>,
    pub collisions_pedestrian: Option<f64>,
    pub collisions_vehicle: Option<f64>,
    pub collisions_layout: Option<f64>,
    pub red_light: Option<f64>,
    pub stop_infraction: Option<f64>,
    pub outside_route_lanes: Option<f64>,
    pub route_dev: Option<f64>,
    pub route_timeout: Option<f64>,
    pub vehicle_blocked: Option<f64>,
}

impl PaperNumbers {
    /// The per-km number of an infraction kind.
    pub fn per_km(&self, kind: InfractionKind) -> Option<f64> {
        match kind {
            InfractionKind::CollisionPedestrian => self.collisions_pedestrian,
            InfractionKind::CollisionVehicle => self.collisions_vehicle,
            InfractionKind::CollisionLayout => self.collisions_layout,
            InfractionKind::RedLight => self.red_light,
            InfractionKind::StopSign => self.stop_infraction,
            InfractionKind::OutsideRouteLanes => self.outside_route_lanes,
            InfractionKind::RouteDeviation => self.route_dev,
            InfractionKind::RouteTimeout => self.route_timeout,
            InfractionKind::VehicleBlocked => self.vehicle_blocked,
        }
    }

    /// The paper's value of a metric (a sum of per-km numbers for a set of kinds,
    /// when all of them are given).
    pub fn metric(&self, metric: Metric) -> Option<f64> {
        match metric {
            Metric::Ds => self.ds,
            Metric::Rc => self.rc,
            Metric::Is => self.is,
            m => m
                .kinds()
                .iter()
                .map(|k| self.per_km(*k))
                .sum::<Option<f64>>(),
        }
    }
}

/// A route file driven by models over seeds.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvaluationSpec {
    /// Its folder name under `OUT/evals` and how tables, claims and paper numbers name it.
    pub name: Spanned<String>,
    /// The column heading in the tables (default: the name).
    pub label: Option<String>,
    pub routes: PathBuf,
    /// Traffic seeds (`eval --seed`), one evaluation each.
    pub seeds: Vec<u64>,
    /// SUMO instances in parallel (`eval --jobs`).
    #[serde(default = "one")]
    pub jobs: usize,
    /// The models driven (default: all).
    pub models: Option<Vec<Spanned<String>>>,
    /// More `eval` flags, the same for every model (`--events-per-km`, `--no-creep`, ...).
    #[serde(default)]
    pub flags: Vec<String>,
}

fn one() -> usize {
    1
}

/// What a table shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TableKind {
    /// DS, RC and IS per evaluation (the paper's Tables 1 and 3).
    Scores,
    /// DS and the infractions per km (the paper's Table 2), on one evaluation.
    Infractions,
    /// Issue 15's table of levers, on one evaluation: DS, RC, IS, red lights,
    /// vehicle collisions and blocks per route, and each row's training time.
    Levers,
}

/// One table of the report.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableSpec {
    pub title: String,
    pub kind: TableKind,
    pub evaluations: Vec<Spanned<String>>,
    /// Its rows, in order.
    pub models: Vec<Spanned<String>>,
}

/// What a claim compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(into = "String")]
pub enum Metric {
    /// Driving score, higher is better.
    Ds,
    /// Route completion, higher is better.
    Rc,
    /// Infraction score (the penalty factor), higher is better.
    Is,
    /// Collisions with pedestrians, vehicles and layout per km, lower is better.
    CollisionsPerKm,
    /// One kind of infraction per km, lower is better.
    PerKm(InfractionKind),
}

impl Metric {
    /// Its name in the file: `ds`, `rc`, `is`, `collisions_per_km`, `<key>_per_km`.
    pub fn name(self) -> String {
        match self {
            Metric::Ds => "ds".into(),
            Metric::Rc => "rc".into(),
            Metric::Is => "is".into(),
            Metric::CollisionsPerKm => "collisions_per_km".into(),
            Metric::PerKm(k) => format!("{}_per_km", k.key()),
        }
    }

    /// Every name [`Metric::parse`] knows.
    pub fn names() -> Vec<String> {
        let mut v: Vec<String> = ["ds", "rc", "is", "collisions_per_km"]
            .map(String::from)
            .to_vec();
        v.extend(InfractionKind::ALL.iter().map(|k| Metric::PerKm(*k).name()));
        v
    }

    pub fn parse(s: &str) -> Option<Metric> {
        match s {
            "ds" => Some(Metric::Ds),
            "rc" => Some(Metric::Rc),
            "is" => Some(Metric::Is),
            "collisions_per_km" => Some(Metric::CollisionsPerKm),
            _ => InfractionKind::ALL
                .into_iter()
                .find(|k| s.strip_suffix("_per_km") == Some(k.key()))
                .map(Metric::PerKm),
        }
    }

    /// Whether more is better (the scores) or less (the rates).
    pub fn higher_is_better(self) -> bool {
        matches!(self, Metric::Ds | Metric::Rc | Metric::Is)
    }

    /// The infraction kinds a per-km metric counts (none for the scores).
    pub fn kinds(self) -> Vec<InfractionKind> {
        match self {
            Metric::Ds | Metric::Rc | Metric::Is => Vec::new(),
            Metric::CollisionsPerKm => vec![
                InfractionKind::CollisionPedestrian,
                InfractionKind::CollisionVehicle,
                InfractionKind::CollisionLayout,
            ],
            Metric::PerKm(k) => vec![k],
        }
    }

    /// How tables name it.
    pub fn label(self) -> String {
        match self {
            Metric::Ds => "DS".into(),
            Metric::Rc => "RC".into(),
            Metric::Is => "IS".into(),
            Metric::CollisionsPerKm => "collisions/km".into(),
            Metric::PerKm(k) => format!("{}/km", kind_label(k)),
        }
    }
}

impl From<Metric> for String {
    fn from(m: Metric) -> String {
        m.name()
    }
}

/// How tables name an infraction kind (the leaderboard's labels, shortened).
pub fn kind_label(k: InfractionKind) -> &'static str {
    match k {
        InfractionKind::CollisionPedestrian => "Collisions with pedestrians",
        InfractionKind::CollisionVehicle => "Collisions with vehicles",
        InfractionKind::CollisionLayout => "Collisions with layout",
        InfractionKind::RedLight => "Red lights",
        InfractionKind::StopSign => "Stop signs",
        InfractionKind::OutsideRouteLanes => "Off-road",
        InfractionKind::RouteDeviation => "Route deviations",
        InfractionKind::RouteTimeout => "Route timeouts",
        InfractionKind::VehicleBlocked => "Agent blocked",
    }
}

/// A claim of the paper: `model` is better than `baseline` on `metric` in `evaluation`,
/// tested by the paired difference over route × seed.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClaimSpec {
    /// The claim in words.
    pub claim: String,
    pub model: Spanned<String>,
    pub baseline: Spanned<String>,
    /// `ds`, `rc`, `is`, `collisions_per_km` or `<infraction key>_per_km`.
    pub metric: Spanned<String>,
    pub evaluation: Spanned<String>,
}

/// Where the report goes besides `OUT/tables.md`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReportSpec {
    /// A copy of the tables' markdown (`docs/paper-tables.md`).
    pub markdown: Option<PathBuf>,
}

/// A checked experiment file, its paths resolved.
#[derive(Clone, Debug)]
pub struct Experiment {
    /// The file it was read from.
    pub path: PathBuf,
    /// The folder its paths are relative to.
    pub root: PathBuf,
    /// The file as seen from `root` (where its commands run): relative when it lies
    /// under `root`, else absolute.
    pub file_from_root: PathBuf,
    pub spec: ExperimentFile,
    /// Set by [`Self::only_seeds`]: the seeds every evaluation was cut down to, for
    /// interim tables while the rest still run.
    pub interim_seeds: Option<Vec<u64>>,
}

/// What a checked experiment's tables need to know of a model beyond its spec.
pub const RUNS_DIR: &str = "runs";
/// Evaluations go to `OUT/evals/<evaluation>/<model>/seed-<seed>`.
pub const EVALS_DIR: &str = "evals";

impl Experiment {
    /// Read and check an experiment file.
    pub fn read(path: &Path) -> Result<Experiment, FileError> {
        let text = file_error::read_to_string(path)?;
        Self::parse(&text, path)
    }

    /// Parse and check the text of an experiment file; `path` names it in errors and
    /// places its `root`.
    pub fn parse(text: &str, path: &Path) -> Result<Experiment, FileError> {
        let spec: ExperimentFile = toml::from_str(text).map_err(|e| {
            let offset = e.span().map_or(0, |r| r.start);
            FileError::from(ParseError::new(
                path,
                line_col(text, offset),
                Problem::Toml(e.message().to_string()),
            ))
        })?;
        let folder = path.parent().unwrap_or(Path::new(""));
        let root = normalize(&folder.join(&spec.root));
        let file_from_root = match (std::fs::canonicalize(path), std::fs::canonicalize(&root)) {
            (Ok(f), Ok(r)) => f.strip_prefix(&r).map(Path::to_path_buf).unwrap_or(f),
            _ => path.to_path_buf(),
        };
        let exp = Experiment {
            path: path.to_path_buf(),
            root,
            file_from_root,
            spec,
            interim_seeds: None,
        };
        exp.check(text)?;
        Ok(exp)
    }

    fn check(&self, text: &str) -> Result<(), FileError> {
        let s = &self.spec;
        let at = |span: std::ops::Range<usize>, element: &str, key: &str, problem: Problem| {
            FileError::from(
                ParseError::new(&self.path, line_col(text, span.start), problem)
                    .in_element(element.to_string())
                    .at_attribute(key),
            )
        };
        let top = |key: &str, expected: &str, found: String| {
            FileError::from(
                ParseError::new(
                    &self.path,
                    (1, 1),
                    Problem::Invalid {
                        expected: expected.into(),
                        found,
                    },
                )
                .at_attribute(key),
            )
        };
        let b = &s.budget;
        if b.data.is_empty() {
            return Err(top(
                "budget.data",
                "at least one dataset folder",
                "[]".into(),
            ));
        }
        if b.epochs == 0 || b.batch_size == 0 {
            return Err(top(
                "budget.epochs, budget.batch_size",
                "at least 1",
                format!("{} and {}", b.epochs, b.batch_size),
            ));
        }
        if !(b.lr.is_finite() && b.lr > 0.0) {
            return Err(top("budget.lr", "a positive number", b.lr.to_string()));
        }
        if s.bootstrap.resamples < 100 {
            return Err(top(
                "bootstrap.resamples",
                "at least 100",
                s.bootstrap.resamples.to_string(),
            ));
        }
        let mut models = BTreeSet::new();
        for m in &s.models {
            check_name(&m.name).map_err(|p| at(m.name.span(), "[[models]]", "name", p))?;
            if !models.insert(m.name.get_ref().as_str()) {
                return Err(at(
                    m.name.span(),
                    "[[models]]",
                    "name",
                    Problem::Duplicate {
                        kind: "model",
                        id: m.name.get_ref().clone(),
                    },
                ));
            }
        }
        if models.is_empty() {
            return Err(top("models", "at least one [[models]]", "none".into()));
        }
        let model_ref = |r: &Spanned<String>, element: &str, key: &str| {
            if models.contains(r.get_ref().as_str()) {
                Ok(())
            } else {
                Err(at(
                    r.span(),
                    element,
                    key,
                    Problem::UnknownRef {
                        kind: "model",
                        id: r.get_ref().clone(),
                    },
                ))
            }
        };
        for m in &s.models {
            let Some(d) = &m.dir else { continue };
            if !m.train.is_empty() || !m.data.is_empty() || m.weights.is_some() {
                return Err(at(
                    d.span(),
                    "[[models]]",
                    "dir",
                    Problem::Invalid {
                        expected: "a trained model alone: no `train` flags, `data` or `weights` \
                                   beside it"
                            .into(),
                        found: format!("dir = {:?} with them", d.get_ref()),
                    },
                ));
            }
        }
        for m in &s.models {
            let Some(w) = &m.weights else { continue };
            model_ref(w, "[[models]]", "weights")?;
            // A model that trains, or a trained one from outside (`dir`).
            let trains = self.model(w.get_ref()).is_some_and(|t| t.weights.is_none());
            if !trains || !m.train.is_empty() || !m.data.is_empty() {
                return Err(at(
                    w.span(),
                    "[[models]]",
                    "weights",
                    Problem::Invalid {
                        expected: "a model that trains, and no `train` flags or `data` beside it"
                            .into(),
                        found: format!(
                            "weights = {:?}{}",
                            w.get_ref(),
                            if trains {
                                " with train flags or data"
                            } else {
                                ""
                            }
                        ),
                    },
                ));
            }
        }
        let mut evaluated: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
        for e in &s.evaluations {
            let el = "[[evaluations]]";
            check_name(&e.name).map_err(|p| at(e.name.span(), el, "name", p))?;
            if evaluated.contains_key(e.name.get_ref().as_str()) {
                return Err(at(
                    e.name.span(),
                    el,
                    "name",
                    Problem::Duplicate {
                        kind: "evaluation",
                        id: e.name.get_ref().clone(),
                    },
                ));
            }
            let seeds: BTreeSet<u64> = e.seeds.iter().copied().collect();
            if e.seeds.is_empty() || seeds.len() != e.seeds.len() {
                return Err(at(
                    e.name.span(),
                    el,
                    "seeds",
                    Problem::Invalid {
                        expected: "at least one seed, none twice".into(),
                        found: format!("{:?}", e.seeds),
                    },
                ));
            }
            if e.jobs == 0 {
                return Err(at(
                    e.name.span(),
                    el,
                    "jobs",
                    Problem::Invalid {
                        expected: "at least 1".into(),
                        found: "0".into(),
                    },
                ));
            }
            let mut set = BTreeSet::new();
            match &e.models {
                Some(list) => {
                    for m in list {
                        model_ref(m, el, "models")?;
                        set.insert(m.get_ref().as_str());
                    }
                }
                None => set.extend(models.iter().copied()),
            }
            evaluated.insert(e.name.get_ref().as_str(), set);
        }
        let eval_ref = |r: &Spanned<String>, element: &str, key: &str| {
            if evaluated.contains_key(r.get_ref().as_str()) {
                Ok(())
            } else {
                Err(at(
                    r.span(),
                    element,
                    key,
                    Problem::UnknownRef {
                        kind: "evaluation",
                        id: r.get_ref().clone(),
                    },
                ))
            }
        };
        let driven = |m: &Spanned<String>, e: &Spanned<String>, element: &str, key: &str| {
            if evaluated[e.get_ref().as_str()].contains(m.get_ref().as_str()) {
                Ok(())
            } else {
                Err(at(
                    m.span(),
                    element,
                    key,
                    Problem::Invalid {
                        expected: format!("a model evaluation {:?} drives", e.get_ref()),
                        found: m.get_ref().clone(),
                    },
                ))
            }
        };
        for m in &s.models {
            for e in m.paper.keys() {
                if !evaluated.contains_key(e.as_str()) {
                    return Err(at(
                        m.name.span(),
                        "[[models]]",
                        &format!("paper.{e}"),
                        Problem::UnknownRef {
                            kind: "evaluation",
                            id: e.clone(),
                        },
                    ));
                }
            }
        }
        for t in &s.tables {
            let el = "[[tables]]";
            if t.evaluations.is_empty() || t.models.is_empty() {
                return Err(top(
                    "tables",
                    "evaluations and models in every table",
                    t.title.clone(),
                ));
            }
            if t.kind != TableKind::Scores && t.evaluations.len() != 1 {
                return Err(at(
                    t.evaluations[0].span(),
                    el,
                    "evaluations",
                    Problem::Invalid {
                        expected: "one evaluation for an infractions or levers table".into(),
                        found: t.evaluations.len().to_string(),
                    },
                ));
            }
            for e in &t.evaluations {
                eval_ref(e, el, "evaluations")?;
            }
            for m in &t.models {
                model_ref(m, el, "models")?;
                for e in &t.evaluations {
                    driven(m, e, el, "models")?;
                }
            }
        }
        for c in &s.claims {
            let el = "[[claims]]";
            model_ref(&c.model, el, "model")?;
            model_ref(&c.baseline, el, "baseline")?;
            eval_ref(&c.evaluation, el, "evaluation")?;
            driven(&c.model, &c.evaluation, el, "model")?;
            driven(&c.baseline, &c.evaluation, el, "baseline")?;
            if c.model.get_ref() == c.baseline.get_ref() {
                return Err(at(
                    c.baseline.span(),
                    el,
                    "baseline",
                    Problem::Invalid {
                        expected: "another model than `model`".into(),
                        found: c.baseline.get_ref().clone(),
                    },
                ));
            }
            if Metric::parse(c.metric.get_ref()).is_none() {
                return Err(at(
                    c.metric.span(),
                    el,
                    "metric",
                    Problem::Invalid {
                        expected: format!("one of {}", Metric::names().join(", ")),
                        found: c.metric.get_ref().clone(),
                    },
                ));
            }
        }
        Ok(())
    }

    /// Every evaluation cut down to those of its seeds that are in `seeds` (interim
    /// tables: the paired comparisons on the seeds done so far). An evaluation left
    /// with none drives nothing (seed 1 of a file whose long routes have seed 0
    /// only); none left with any is an error naming the seeds each drives.
    pub fn only_seeds(&mut self, seeds: &[u64]) -> Result<(), String> {
        let all: Vec<String> = self
            .spec
            .evaluations
            .iter()
            .map(|e| format!("{:?} {:?}", e.name.get_ref(), e.seeds))
            .collect();
        for e in &mut self.spec.evaluations {
            e.seeds.retain(|s| seeds.contains(s));
        }
        if self.spec.evaluations.iter().all(|e| e.seeds.is_empty()) {
            return Err(format!(
                "--seeds {seeds:?}: no evaluation drives any of them (evaluation seeds: {})",
                all.join(", ")
            ));
        }
        self.interim_seeds = Some(seeds.to_vec());
        Ok(())
    }

    /// The name tables are written under: `tables`, or `tables-seeds-0-1` for interim
    /// ones.
    pub fn tables_name(&self) -> String {
        match &self.interim_seeds {
            None => "tables".into(),
            Some(s) => {
                let s: Vec<String> = s.iter().map(u64::to_string).collect();
                format!("tables-seeds-{}", s.join("-"))
            }
        }
    }

    /// A path of the file, as seen from `root` (where the commands run).
    pub fn resolve(&self, p: &Path) -> PathBuf {
        normalize(p)
    }

    pub fn out_dir(&self) -> PathBuf {
        self.resolve(&self.spec.out)
    }

    /// The archive, if the file keeps one.
    pub fn archive(&self) -> Option<super::archive::Archive> {
        self.spec.archive.as_ref().map(|d| super::archive::Archive {
            dir: self.resolve(d),
        })
    }

    pub fn model(&self, name: &str) -> Option<&ModelSpec> {
        self.spec.models.iter().find(|m| m.name.get_ref() == name)
    }

    pub fn evaluation(&self, name: &str) -> Option<&EvaluationSpec> {
        self.spec
            .evaluations
            .iter()
            .find(|e| e.name.get_ref() == name)
    }

    /// The models an evaluation drives, in the file's order of models.
    pub fn evaluated_models<'a>(&'a self, e: &'a EvaluationSpec) -> Vec<&'a ModelSpec> {
        self.spec
            .models
            .iter()
            .filter(|m| match &e.models {
                None => true,
                Some(list) => list.iter().any(|n| n.get_ref() == m.name.get_ref()),
            })
            .collect()
    }

    /// A model's training folder.
    pub fn run_dir(&self, model: &str) -> PathBuf {
        self.out_dir().join(RUNS_DIR).join(model)
    }

    /// The model whose training run a model drives: the one its `weights` names, or
    /// itself.
    pub fn trained_as<'a>(&'a self, model: &'a str) -> &'a str {
        self.model(model)
            .and_then(|m| m.weights.as_ref())
            .map_or(model, |w| w.get_ref().as_str())
    }

    /// The model folder its evaluations load (that of the run it drives, or its `dir`).
    pub fn model_dir(&self, model: &str) -> PathBuf {
        let trained = self.trained_as(model);
        if let Some(d) = self.model(trained).and_then(|m| m.dir.as_ref()) {
            return self.resolve(d.get_ref());
        }
        let run = self.run_dir(trained);
        match self.spec.budget.checkpoint {
            CheckpointChoice::Best => run.join("best"),
            CheckpointChoice::Last => run,
        }
    }

    /// An evaluation's results folder for one model and seed.
    pub fn eval_dir(&self, evaluation: &str, model: &str, seed: u64) -> PathBuf {
        self.out_dir()
            .join(EVALS_DIR)
            .join(evaluation)
            .join(model)
            .join(format!("seed-{seed}"))
    }

    /// The `tat-sumo train` arguments of a model, run from `root`: its own flags,
    /// then the budget's.
    pub fn train_args(&self, m: &ModelSpec) -> Vec<OsString> {
        let p = PathBuf::into_os_string;
        let b = &self.spec.budget;
        let mut a: Vec<OsString> = vec!["train".into()];
        a.extend(m.train.iter().map(OsString::from));
        a.push("--data".into());
        a.extend(b.data.iter().chain(&m.data).map(|d| p(self.resolve(d))));
        a.push("--out".into());
        a.push(p(self.run_dir(m.name.get_ref())));
        let mut flag = |name: &str, value: String| {
            a.push(name.into());
            a.push(value.into());
        };
        flag("--preset", b.preset.clone());
        flag("--epochs", b.epochs.to_string());
        flag("--batch-size", b.batch_size.to_string());
        flag("--lr", b.lr.to_string());
        flag("--seed", b.seed.to_string());
        if let Some(n) = b.max_train_samples {
            flag("--max-train-samples", n.to_string());
        }
        if let Some(n) = b.max_val_samples {
            flag("--max-val-samples", n.to_string());
        }
        flag("--validation-share", b.validation_share.to_string());
        a
    }

    /// The `tat-sumo eval` arguments of one model and seed of an evaluation, run from
    /// `root`; `agent` is the `--agent` its decoder drives as.
    pub fn eval_args(
        &self,
        e: &EvaluationSpec,
        model: &str,
        agent: &str,
        seed: u64,
    ) -> Vec<OsString> {
        let p = PathBuf::into_os_string;
        let mut a: Vec<OsString> = vec!["eval".into(), "--routes".into()];
        a.push(p(self.resolve(&e.routes)));
        for (k, v) in [
            ("--seed", seed.to_string()),
            ("--jobs", e.jobs.to_string()),
            ("--agent", agent.to_string()),
        ] {
            a.push(k.into());
            a.push(v.into());
        }
        a.push("--model".into());
        a.push(p(self.model_dir(model)));
        a.push("--out".into());
        a.push(p(self.eval_dir(e.name.get_ref(), model, seed)));
        a.extend(e.flags.iter().map(OsString::from));
        if let Some(m) = self.model(model) {
            a.extend(m.eval.iter().map(OsString::from));
        }
        a
    }
}

fn check_name(name: &Spanned<String>) -> Result<(), Problem> {
    let n = name.get_ref();
    let ok = !n.is_empty()
        && !n.starts_with('.')
        && n.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
    if ok {
        Ok(())
    } else {
        Err(Problem::Invalid {
            expected: "a folder name: letters, digits, '-', '_', '.', not starting with '.'".into(),
            found: n.clone(),
        })
    }
}

/// `a/b/../c` as `a/c`, `./x` as `x`, lexically (the folders need not exist yet).
pub fn normalize(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                let last = out.components().next_back();
                match last {
                    Some(Component::Normal(_)) => {
                        out.pop();
                    }
                    Some(Component::RootDir) => {}
                    _ => out.push(".."),
                }
            }
            other => out.push(other.as_os_str()),
        }
    }
    if out.as_os_str().is_empty() {
        PathBuf::from(".")
    } else {
        out
    }
}

/// A command line for people: arguments with spaces or shell characters quoted.
pub fn shell_line(program: &str, args: &[OsString]) -> String {
    let mut s = program.to_string();
    for a in args {
        let a = a.to_string_lossy();
        let plain = !a.is_empty()
            && a.chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c));
        s.push(' ');
        if plain {
            s.push_str(&a);
        } else {
            s.push('\'');
            s.push_str(&a.replace('\'', "'\\''"));
            s.push('\'');
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = r#"
root = ".."
out = "out/x"
[budget]
data = ["data/a"]
epochs = 2
batch_size = 4
lr = 1e-4
[[models]]
name = "a"
row = "A"
train = ["--decoder", "tat-ct"]
paper.short = { ds = 40.0, collisions_vehicle = 1.5, collisions_pedestrian = 0.5, collisions_layout = 0.0 }
[[models]]
name = "b"
row = "B"
[[evaluations]]
name = "short"
routes = "routes/r.xml"
seeds = [0, 1]
[[claims]]
claim = "a beats b"
model = "a"
baseline = "b"
metric = "ds"
evaluation = "short"
"#;

    fn read(text: &str) -> Result<Experiment, String> {
        Experiment::parse(text, Path::new("exp/e.toml")).map_err(|e| e.to_string())
    }

    #[test]
    fn the_paper_experiment_reads() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/paper.toml");
        let exp = Experiment::read(&path).unwrap();
        assert_eq!(exp.spec.models.len(), 13);
        assert_eq!(exp.spec.tables.len(), 3);
        let rows: usize = exp.spec.tables.iter().map(|t| t.models.len()).sum();
        assert_eq!(rows, 7 + 3 + 7);
        let short = exp.evaluation("short").unwrap();
        assert_eq!(short.seeds, [0, 1, 2]);
        assert_eq!(exp.evaluated_models(short).len(), 13);
        assert_eq!(
            exp.evaluated_models(exp.evaluation("long").unwrap()).len(),
            7
        );
        assert!(exp.spec.claims.len() >= 10);
        // The paper's numbers, as TAT.md gives them.
        let ct = &exp.model("tat-ct").unwrap().paper["short"];
        assert_eq!(
            (ct.ds, ct.rc, ct.is),
            (Some(48.21), Some(92.53), Some(0.53))
        );
        assert_eq!(ct.metric(Metric::CollisionsPerKm), Some(0.48 + 3.82 + 0.0));
        assert_eq!(
            exp.model("sine-memory-pe").unwrap().paper["short"].ds,
            Some(37.89)
        );
        // Its root is the repository; paths are seen from there.
        assert!(exp.root.join("routes/town05_short.xml").is_file());
        assert_eq!(exp.file_from_root, PathBuf::from("experiments/paper.toml"));
        assert_eq!(exp.out_dir(), PathBuf::from("out/paper"));
    }

    #[test]
    fn paths_and_command_lines() {
        let exp = read(SMALL).unwrap();
        assert_eq!(exp.root, PathBuf::from("."));
        assert_eq!(exp.run_dir("a"), PathBuf::from("out/x/runs/a"));
        assert_eq!(exp.model_dir("a"), PathBuf::from("out/x/runs/a/best"));
        assert_eq!(
            exp.eval_dir("short", "a", 1),
            PathBuf::from("out/x/evals/short/a/seed-1")
        );
        let m = exp.model("a").unwrap();
        assert_eq!(
            shell_line("tat-sumo", &exp.train_args(m)),
            "tat-sumo train --decoder tat-ct --data data/a --out out/x/runs/a --preset compact \
             --epochs 2 --batch-size 4 --lr 0.0001 --seed 0 --validation-share 0.1"
        );
        let e = exp.evaluation("short").unwrap();
        assert_eq!(
            shell_line("tat-sumo", &exp.eval_args(e, "a", "tat-ct", 1)),
            "tat-sumo eval --routes routes/r.xml --seed 1 --jobs 1 --agent tat-ct --model \
             out/x/runs/a/best --out out/x/evals/short/a/seed-1"
        );
        // Elsewhere: the root is found from the file's folder, paths stay relative to it.
        let exp = Experiment::parse(SMALL, Path::new("/srv/x/exp/e.toml")).unwrap();
        assert_eq!(exp.root, PathBuf::from("/srv/x"));
        assert_eq!(exp.out_dir(), PathBuf::from("out/x"));
        assert_eq!(
            normalize(Path::new("a/./b/../../../c")),
            PathBuf::from("../c")
        );
        assert_eq!(
            shell_line("t", &["a b".into(), "it's".into(), "x=1".into()]),
            "t 'a b' 'it'\\''s' x=1"
        );
    }

    /// The repository's other experiment files read, and their `dir` rows name shipped
    /// models.
    #[test]
    fn the_levers_experiments_read() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        for name in ["agent.toml", "finetune.toml"] {
            let exp = Experiment::read(&root.join("experiments").join(name)).unwrap();
            assert!(exp.spec.models.len() >= 3, "{name}");
            for m in &exp.spec.models {
                if let Some(d) = &m.dir {
                    assert!(
                        root.join(d.get_ref()).join("config.json").is_file(),
                        "{name}: {d:?}"
                    );
                }
            }
        }
    }

    /// A trained model from outside (a shipped one): no training, its folder as it is,
    /// and rows on its weights drive it too; train flags beside it are refused.
    #[test]
    fn a_row_on_a_trained_model_from_outside() {
        let text = SMALL.replace(
            "[[evaluations]]",
            "[[models]]\nname = \"shipped\"\nrow = \"Shipped\"\ndir = \"models/./tat-ct\"\n\
             [[models]]\nname = \"shipped-no-creep\"\nrow = \"Shipped, no creep\"\nweights = \"shipped\"\neval = [\"--no-creep\"]\n[[evaluations]]",
        );
        let exp = read(&text).unwrap();
        let m = exp.model("shipped").unwrap();
        assert!(!m.trains() && exp.model("a").unwrap().trains());
        assert_eq!(exp.model_dir("shipped"), PathBuf::from("models/tat-ct"));
        assert_eq!(
            exp.model_dir("shipped-no-creep"),
            PathBuf::from("models/tat-ct")
        );
        let e = exp.evaluation("short").unwrap();
        assert_eq!(
            shell_line(
                "tat-sumo",
                &exp.eval_args(e, "shipped-no-creep", "tat-ct", 0)
            ),
            "tat-sumo eval --routes routes/r.xml --seed 0 --jobs 1 --agent tat-ct --model \
             models/tat-ct --out out/x/evals/short/shipped-no-creep/seed-0 --no-creep"
        );
        let e = read(&text.replace(
            "dir = \"models/./tat-ct\"",
            "dir = \"models/tat-ct\"\ntrain = [\"--heads\"]",
        ))
        .unwrap_err();
        assert!(
            e.contains("attribute \"dir\"") && e.contains("no `train` flags"),
            "{e}"
        );
    }

    /// A row that drives another row's weights another way: no training of its own,
    /// that run's model folder, its own eval flags and results folder.
    #[test]
    fn a_row_on_another_rows_weights() {
        let text = SMALL.replace(
            "[[evaluations]]",
            "[[models]]\nname = \"a-gate\"\nrow = \"A, gated\"\nweights = \"a\"\neval = [\"--heads\", \"gate\"]\n[[evaluations]]",
        );
        let exp = read(&text).unwrap();
        assert_eq!(exp.trained_as("a-gate"), "a");
        assert_eq!(exp.trained_as("b"), "b");
        assert_eq!(exp.model_dir("a-gate"), exp.model_dir("a"));
        let e = exp.evaluation("short").unwrap();
        assert_eq!(
            shell_line("tat-sumo", &exp.eval_args(e, "a-gate", "tat-ct", 0)),
            "tat-sumo eval --routes routes/r.xml --seed 0 --jobs 1 --agent tat-ct --model \
             out/x/runs/a/best --out out/x/evals/short/a-gate/seed-0 --heads gate"
        );
        // A row with more data: the budget's, then its own.
        let more = read(&SMALL.replace(
            "train = [\"--decoder\", \"tat-ct\"]",
            "train = [\"--decoder\", \"tat-ct\"]\ndata = [\"data/dagger\"]",
        ))
        .unwrap();
        let line = shell_line("tat-sumo", &more.train_args(more.model("a").unwrap()));
        assert!(line.contains("--data data/a data/dagger --out"), "{line}");
        let e = read(&text.replace("weights = \"a\"", "weights = \"c\"")).unwrap_err();
        assert!(
            e.contains("attribute \"weights\": names unknown model \"c\""),
            "{e}"
        );
        let e = read(&text.replace("weights = \"a\"", "weights = \"a\"\ntrain = [\"--heads\"]"))
            .unwrap_err();
        assert!(e.contains("no `train` flags or `data` beside it"), "{e}");
        let chained = text.replace(
            "[[evaluations]]",
            "[[models]]\nname = \"g2\"\nrow = \"G2\"\nweights = \"a-gate\"\n[[evaluations]]",
        );
        let e = read(&chained).unwrap_err();
        assert!(e.contains("expected a model that trains"), "{e}");
    }

    #[test]
    fn mistakes_are_named_with_their_place() {
        let e = read(&SMALL.replace("lr = 1e-4", "lr = 1e-4\nlearning_rate = 3")).unwrap_err();
        assert!(
            e.starts_with("exp/e.toml:9:1: unknown field `learning_rate`"),
            "{e}"
        );
        let e = read(&SMALL.replace("baseline = \"b\"", "baseline = \"c\"")).unwrap_err();
        assert!(
            e.contains(
                "exp/e.toml:24:12: [[claims]]: attribute \"baseline\": names unknown model \"c\""
            ),
            "{e}"
        );
        let e = read(&SMALL.replace("name = \"b\"", "name = \"a\"")).unwrap_err();
        assert!(e.contains("duplicate model id \"a\""), "{e}");
        let e = read(&SMALL.replace("metric = \"ds\"", "metric = \"score\"")).unwrap_err();
        assert!(
            e.contains("attribute \"metric\": expected one of ds, rc, is"),
            "{e}"
        );
        assert!(e.contains("red_light_per_km"), "{e}");
        let e = read(&SMALL.replace("seeds = [0, 1]", "seeds = [0, 0]")).unwrap_err();
        assert!(
            e.contains("attribute \"seeds\": expected at least one seed, none twice"),
            "{e}"
        );
        let e =
            read(&SMALL.replace("seeds = [0, 1]", "seeds = [0]\nmodels = [\"a\"]")).unwrap_err();
        assert!(
            e.contains(
                "attribute \"baseline\": expected a model evaluation \"short\" drives, found \"b\""
            ),
            "{e}"
        );
        let e = read(&SMALL.replace("name = \"b\"", "name = \"../b\"")).unwrap_err();
        assert!(e.contains("expected a folder name"), "{e}");
        let e = read(&SMALL.replace("paper.short", "paper.shrot")).unwrap_err();
        assert!(
            e.contains("attribute \"paper.shrot\": names unknown evaluation"),
            "{e}"
        );
        let e = read(&SMALL.replace("collisions_vehicle", "collisions_vehicles")).unwrap_err();
        assert!(e.contains("unknown field `collisions_vehicles`"), "{e}");
        let e = read(&SMALL.replace("epochs = 2", "epochs = 0")).unwrap_err();
        assert!(e.contains("budget.epochs"), "{e}");
    }

    #[test]
    fn metrics_round_trip_their_names() {
        for n in Metric::names() {
            assert_eq!(Metric::parse(&n).unwrap().name(), n);
        }
        assert_eq!(
            Metric::parse("red_light_per_km"),
            Some(Metric::PerKm(InfractionKind::RedLight))
        );
        assert!(Metric::parse("ds_per_km").is_none());
        assert!(!Metric::CollisionsPerKm.higher_is_better());
    }
}
