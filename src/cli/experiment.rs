//! `tat-sumo experiment FILE`: train every model of an experiment file on its one
//! budget, evaluate each on the same routes and seeds, and write the tables. Every
//! part is a `tat-sumo train` or `tat-sumo eval` command line, parsed and run by those
//! commands' own code; what is done is skipped, what is half done resumed
//! (`--resume`), and folders made from other settings are refused. With an archive
//! ([`crate::experiment::archive`]) each finished part is also kept there, and what
//! the archive holds counts as done where its folders are gone.

use super::eval::EvalArgs;
use super::train::TrainArgs;
use super::{Cli, Command};
use crate::eval::batch::BatchConfig;
use crate::eval::provenance::Provenance;
use crate::experiment::archive::{Archive, RunRecord, RUN_FORMAT};
use crate::experiment::spec::{shell_line, EvaluationSpec, ModelSpec};
use crate::experiment::{
    agent_for, eval_state, run_state, trained_dir_state, EvalState, Experiment, Report, RunState,
};
use crate::model::ModelConfig;
use crate::train::TrainConfig;
use anyhow::Context;
use clap::{Args, Parser, ValueEnum};
use std::collections::BTreeMap;
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Debug, Args)]
pub struct ExperimentArgs {
    /// The experiment file (TOML; `experiments/paper.toml` is the paper's Tables 1–3).
    pub file: PathBuf,
    /// Only this stage (default: train, then eval, then tables).
    #[arg(long, value_enum)]
    pub stage: Option<Stage>,
    /// Only these models' training and evaluations (the tables always show every
    /// model, from what is done); repeat for more.
    #[arg(long = "model")]
    pub models: Vec<String>,
    /// Print each command and whether it is done, half done or to do; run nothing.
    #[arg(long)]
    pub dry_run: bool,
    /// SUMO instances per evaluation, instead of the file's `jobs` (results do not
    /// depend on it).
    #[arg(long, value_parser = super::at_least_one)]
    pub jobs: Option<usize>,
    /// Only these seeds of every evaluation (comma-separated): interim tables of the
    /// seeds done so far, written as `tables-seeds-0-1.md` beside the full ones
    /// (the report's copy is left alone), or those seeds' evaluations alone.
    #[arg(long, value_delimiter = ',')]
    pub seeds: Vec<u64>,
}

/// A stage of an experiment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Stage {
    /// Train (or resume) every model not done.
    Train,
    /// Evaluate every trained model not evaluated.
    Eval,
    /// Write the tables from what is done.
    Tables,
}

/// One model's training, resolved from its command line (for a row on another's
/// weights, that one's).
struct Plan<'a> {
    spec: &'a ModelSpec,
    /// The model whose run it drives: itself, or the one its `weights` names.
    trained: &'a ModelSpec,
    model: ModelConfig,
    /// `None` for a trained model from outside the experiment (`dir`).
    train: Option<TrainConfig>,
}

impl Plan<'_> {
    fn name(&self) -> &str {
        self.spec.name.get_ref()
    }

    /// The model whose training run it drives.
    fn run(&self) -> &str {
        self.trained.name.get_ref()
    }

    /// The archived training of the run it drives, checked against this file's:
    /// `None` without an archive, for a `dir` row, or when none is archived.
    fn archived_run(
        &self,
        exp: &Experiment,
        archive: Option<&Archive>,
    ) -> anyhow::Result<Option<RunRecord>> {
        let (Some(archive), Some(train)) = (archive, &self.train) else {
            return Ok(None);
        };
        let line = shell_line("tat-sumo", &exp.train_args(self.trained));
        Ok(archive.matching_run(self.run(), &line, &self.model, train)?)
    }
}

/// One model's evaluation on one seed: its `eval` line, parsed and prepared.
struct EvalCell {
    argv: Vec<OsString>,
    args: EvalArgs,
    cfg: BatchConfig,
}

impl EvalCell {
    fn new(
        exp: &Experiment,
        e: &EvaluationSpec,
        name: &str,
        agent: &str,
        seed: u64,
        jobs: Option<usize>,
    ) -> anyhow::Result<EvalCell> {
        let mut argv = exp.eval_args(e, name, agent, seed);
        if let Some(j) = jobs {
            // The command printed is the one run.
            if let Some(i) = argv.iter().position(|a| a == "--jobs") {
                argv[i + 1] = j.to_string().into();
            }
        }
        let what = format!(
            "evaluation {:?}, model {name:?}, seed {seed}",
            e.name.get_ref()
        );
        let args = parse_eval(&argv, exp, &what)?;
        let cfg = super::eval::prepare(&args).with_context(|| what.clone())?;
        Ok(EvalCell { argv, args, cfg })
    }

    /// The provenance its records must have: the one `eval` writes now, the model's
    /// digest that of the weights on disk or (`archived`: they are gone with their
    /// machine) the archived training's.
    fn provenance(&self, agent: &str, archived: Option<&RunRecord>) -> anyhow::Result<Provenance> {
        Ok(match archived {
            None => self.cfg.provenance(agent)?,
            Some(run) => self
                .cfg
                .provenance_with_model(agent, Some(run.model_sha256.clone()))?,
        })
    }

    fn total_routes(&self) -> usize {
        self.cfg.routes.routes.len()
    }
}

/// Whether every evaluation of `run`'s weights (its own and those of rows driving
/// them) is done in the archive, checked against the archived training's digest.
fn all_archived(
    exp: &Experiment,
    archive: &Archive,
    plans: &[Plan],
    agents: &BTreeMap<String, String>,
    run: &RunRecord,
    trained: &str,
) -> anyhow::Result<bool> {
    for e in &exp.spec.evaluations {
        for m in exp.evaluated_models(e) {
            let name = m.name.get_ref();
            if plans.iter().all(|p| p.name() != name || p.run() != trained) {
                continue;
            }
            let agent = &agents[name];
            for &seed in &e.seeds {
                let cell = EvalCell::new(exp, e, name, agent, seed, None)?;
                let expected = cell.provenance(agent, Some(run))?;
                let state = archive.eval_state(
                    e.name.get_ref(),
                    name,
                    seed,
                    &expected,
                    cell.total_routes(),
                )?;
                if !matches!(state, EvalState::Done { .. }) {
                    return Ok(false);
                }
            }
        }
    }
    Ok(true)
}

/// What a run of the command did.
#[derive(Debug, Default)]
struct Tally {
    trained: usize,
    resumed: usize,
    train_done: usize,
    evaluated: usize,
    eval_resumed: usize,
    eval_done: usize,
    waiting: usize,
    /// Trainings not run: every evaluation of their weights is archived.
    train_archived: usize,
    /// Evaluations found done in the archive (their folder is not here).
    eval_archived: usize,
    /// Records newly copied into the archive (evaluations and trainings).
    archived_now: usize,
}

fn parse(argv: &[OsString]) -> Result<Command, clap::Error> {
    Cli::try_parse_from(std::iter::once(OsString::from("tat-sumo")).chain(argv.iter().cloned()))
        .map(|c| c.command)
}

fn parse_train(exp: &Experiment, m: &ModelSpec) -> anyhow::Result<TrainArgs> {
    let argv = exp.train_args(m);
    let context = || {
        format!(
            "{}: model {:?}: `{}`",
            exp.path.display(),
            m.name.get_ref(),
            shell_line("tat-sumo", &argv)
        )
    };
    match parse(&argv) {
        Ok(Command::Train(a)) => Ok(a),
        Ok(_) => unreachable!("the line starts with `train`"),
        Err(e) => Err(anyhow::anyhow!("{}", e.render()).context(context())),
    }
}

fn parse_eval(argv: &[OsString], exp: &Experiment, what: &str) -> anyhow::Result<EvalArgs> {
    match parse(argv) {
        Ok(Command::Eval(a)) => Ok(a),
        Ok(_) => unreachable!("the line starts with `eval`"),
        Err(e) => Err(anyhow::anyhow!("{}", e.render()).context(format!(
            "{}: {what}: `{}`",
            exp.path.display(),
            shell_line("tat-sumo", argv)
        ))),
    }
}

pub fn run(args: ExperimentArgs) -> anyhow::Result<ExitCode> {
    let mut exp = Experiment::read(&args.file)?;
    if !args.seeds.is_empty() {
        exp.only_seeds(&args.seeds)
            .map_err(|e| anyhow::anyhow!("{}: {e}", args.file.display()))?;
    }
    // Every command runs from the file's root, so the command lines it prints (and
    // the paths in models' flags) are the ones that run. The project root (towns,
    // shipped models) is pinned first: it may have been found from the old folder.
    let project = crate::provision::project_root();
    // Edition 2021: set_var is safe; no other thread reads the environment yet.
    std::env::set_var(
        "TAT_SUMO_ROOT",
        std::path::absolute(&project).unwrap_or(project),
    );
    std::env::set_current_dir(&exp.root)
        .with_context(|| format!("{}: its root {}", args.file.display(), exp.root.display()))?;
    for m in &args.models {
        anyhow::ensure!(
            exp.model(m).is_some(),
            "--model {m}: {} has no such model (it has {})",
            args.file.display(),
            exp.spec
                .models
                .iter()
                .map(|m| m.name.get_ref().as_str())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    // Every model's command line is parsed and its config resolved before anything
    // runs: a bad flag in the last model is found now, not after hours of training.
    let mut plans = Vec::new();
    for m in &exp.spec.models {
        let trained = exp
            .model(exp.trained_as(m.name.get_ref()))
            .expect("the file's weights were checked");
        let (model, train) = if trained.dir.is_some() {
            let dir = exp.model_dir(trained.name.get_ref());
            let config =
                crate::model::weights::read_config(&dir.join(crate::model::weights::CONFIG_FILE))
                    .with_context(|| {
                    format!(
                        "{}: model {:?}: dir {}",
                        exp.path.display(),
                        trained.name.get_ref(),
                        dir.display()
                    )
                })?;
            (config, None)
        } else {
            let targs = parse_train(&exp, trained)?;
            let (model, train) = super::train::resolve(&targs).with_context(|| {
                format!(
                    "{}: model {:?}: `{}`",
                    exp.path.display(),
                    trained.name.get_ref(),
                    shell_line("tat-sumo", &exp.train_args(trained))
                )
            })?;
            (model, Some(train))
        };
        plans.push(Plan {
            spec: m,
            trained,
            model,
            train,
        });
    }
    let agents: BTreeMap<String, String> = plans
        .iter()
        .map(|p| {
            (
                p.name().to_string(),
                agent_for(p.model.decoder.kind).name().to_string(),
            )
        })
        .collect();
    let archive = exp.archive();
    let selected = |name: &str| args.models.is_empty() || args.models.iter().any(|m| m == name);
    let stage = |s: Stage| args.stage.is_none() || args.stage == Some(s);
    let mut tally = Tally::default();

    if stage(Stage::Train) {
        for p in plans.iter().filter(|p| selected(p.name())) {
            let name = p.name();
            let Some(train) = p.train.as_ref().filter(|_| p.run() == name) else {
                println!(
                    "train {name}: trains nothing (it drives {})",
                    match &p.trained.dir {
                        Some(d) => d.get_ref().display().to_string(),
                        None => format!("{}'s weights", p.run()),
                    }
                );
                continue;
            };
            let state = run_state(&exp.run_dir(name), &exp.model_dir(name), &p.model, train)?;
            let line = shell_line("tat-sumo", &exp.train_args(p.spec));
            if !matches!(state, RunState::Done { .. }) {
                if let (Some(a), Some(run)) = (&archive, p.archived_run(&exp, archive.as_ref())?) {
                    if all_archived(&exp, a, &plans, &agents, &run, name)? {
                        println!(
                            "train {name}: not needed: every evaluation of its weights is archived ({})",
                            a.dir.display()
                        );
                        tally.train_archived += 1;
                        continue;
                    }
                }
            }
            match state {
                RunState::Done { epochs } => {
                    println!("train {name}: done ({epochs} epochs)");
                    tally.train_done += 1;
                    tally.archived_now += archive_run(&exp, archive.as_ref(), p)? as usize;
                    continue;
                }
                RunState::Partial {
                    epochs_done,
                    epochs,
                } => {
                    println!(
                        "train {name}: resuming after epoch {epochs_done} of {epochs}: {line} --resume"
                    );
                    tally.resumed += 1;
                }
                RunState::Missing => {
                    println!("train {name}: {line}");
                    tally.trained += 1;
                }
            }
            if !args.dry_run {
                // --resume also for a folder with no finished epoch: it starts afresh.
                let mut targs = parse_train(&exp, p.spec)?;
                targs.resume = true;
                super::train::run(targs).with_context(|| format!("training {name}"))?;
                tally.archived_now += archive_run(&exp, archive.as_ref(), p)? as usize;
            }
        }
    }

    if stage(Stage::Eval) {
        for e in &exp.spec.evaluations {
            let ename = e.name.get_ref();
            for m in exp.evaluated_models(e) {
                let name = m.name.get_ref();
                if !selected(name) {
                    continue;
                }
                let p = plans
                    .iter()
                    .find(|p| p.name() == name)
                    .expect("a plan per model");
                let state = match &p.train {
                    Some(train) => {
                        run_state(&exp.run_dir(p.run()), &exp.model_dir(name), &p.model, train)?
                    }
                    None => trained_dir_state(&exp.model_dir(name))?,
                };
                let on_disk = matches!(state, RunState::Done { .. });
                // Weights gone with their machine: their archived records may still do.
                let archived_run = match on_disk {
                    true => None,
                    false => p.archived_run(&exp, archive.as_ref())?,
                };
                if !on_disk && archived_run.is_none() {
                    println!("eval {ename} {name}: waiting for its training ({state})");
                    tally.waiting += e.seeds.len();
                    continue;
                }
                let agent = &agents[name];
                for &seed in &e.seeds {
                    let cell = EvalCell::new(&exp, e, name, agent, seed, args.jobs)?;
                    let provenance = cell.provenance(agent, archived_run.as_ref())?;
                    let line = shell_line("tat-sumo", &cell.argv);
                    let total = cell.total_routes();
                    let mut eargs = cell.args;
                    let out_state = eval_state(&eargs.out, &provenance, total)?;
                    if !matches!(out_state, EvalState::Done { .. }) {
                        if let Some(a) = &archive {
                            let archived = a.eval_state(ename, name, seed, &provenance, total)?;
                            if let EvalState::Done { records } = archived {
                                println!("eval {ename} {name} seed {seed}: done ({records} routes, archived)");
                                tally.eval_done += 1;
                                tally.eval_archived += 1;
                                continue;
                            }
                        }
                        if !on_disk {
                            println!("eval {ename} {name} seed {seed}: waiting for its training ({state})");
                            tally.waiting += 1;
                            continue;
                        }
                    }
                    match out_state {
                        EvalState::Done { records } => {
                            println!("eval {ename} {name} seed {seed}: done ({records} routes)");
                            tally.eval_done += 1;
                        }
                        EvalState::Partial { records, total } => {
                            println!(
                                "eval {ename} {name} seed {seed}: resuming after {records} of {total} routes: {line} --resume"
                            );
                            eargs.resume = true;
                            tally.eval_resumed += 1;
                        }
                        EvalState::Missing => {
                            println!("eval {ename} {name} seed {seed}: {line}");
                            tally.evaluated += 1;
                        }
                    }
                    if args.dry_run {
                        continue;
                    }
                    let out = eargs.out.clone();
                    if !matches!(out_state, EvalState::Done { .. }) {
                        let what = format!("evaluation {ename:?}, model {name:?}, seed {seed}");
                        super::eval::eval(eargs).with_context(|| what)?;
                    }
                    if let Some(a) = &archive {
                        tally.archived_now += a.store_eval(&out, ename, name, seed)? as usize;
                    }
                }
            }
        }
    }

    let mut tables = None;
    if stage(Stage::Tables) && !args.dry_run {
        let report = Report::compute(&exp)?;
        let out = exp.out_dir();
        std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
        let md = report.to_markdown(&exp, &agents);
        let name = exp.tables_name();
        write_atomic(&out.join(format!("{name}.json")), &report.to_json())?;
        write_atomic(&out.join(format!("{name}.md")), &md)?;
        if let Some(copy) = exp
            .spec
            .report
            .markdown
            .as_ref()
            .filter(|_| exp.interim_seeds.is_none())
        {
            let copy = exp.resolve(copy);
            if let Some(dir) = copy.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("creating {}", dir.display()))?;
            }
            write_atomic(&copy, &md)?;
        }
        tables = Some(out.join(format!("{name}.md")));
    }

    let verb = if args.dry_run { "to do" } else { "done now" };
    println!(
        "experiment {}: training {verb}: {} new, {} resumed, {} already done; evaluations {verb}: {} new, {} resumed, {} already done, {} waiting for training{}{}",
        args.file.display(),
        tally.trained,
        tally.resumed,
        tally.train_done,
        tally.evaluated,
        tally.eval_resumed,
        tally.eval_done,
        tally.waiting,
        archive
            .as_ref()
            .map(|a| format!(
                "; archive {}: {} trainings not needed, {} evaluations from it, {} records kept now",
                a.dir.display(),
                tally.train_archived,
                tally.eval_archived,
                tally.archived_now
            ))
            .unwrap_or_default(),
        tables
            .map(|t| format!("; tables: {}", t.display()))
            .unwrap_or_default()
    );
    Ok(ExitCode::SUCCESS)
}

/// Keep a finished training's record in the archive (a row that trains; none for
/// one on another's weights or a `dir`). Returns whether anything was written.
fn archive_run(exp: &Experiment, archive: Option<&Archive>, p: &Plan) -> anyhow::Result<bool> {
    let (Some(archive), Some(train)) = (archive, &p.train) else {
        return Ok(false);
    };
    let name = p.run();
    let (_, epochs) = crate::train::finished_epochs(&exp.run_dir(name))?;
    let record = RunRecord {
        format: RUN_FORMAT.into(),
        command: shell_line("tat-sumo", &exp.train_args(p.trained)),
        model: p.model.clone(),
        train: train.clone(),
        model_sha256: crate::eval::provenance::model_sha256(&exp.model_dir(name))?,
        epochs,
    };
    Ok(archive.store_run(name, &record)?)
}

fn write_atomic(path: &Path, text: &str) -> anyhow::Result<()> {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".tmp");
    let tmp = path.with_file_name(name);
    std::fs::write(&tmp, text)
        .and_then(|_| std::fs::rename(&tmp, path))
        .with_context(|| format!("writing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::config::{Activation, BackboneKind, DecoderKind, MemoryPe};

    /// The paper's experiment file: every row's command gives the row's model on one
    /// budget (the shipped models').
    #[test]
    fn the_paper_file_trains_each_row_on_one_budget() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/paper.toml");
        let exp = Experiment::read(&path).unwrap();
        let base = ModelConfig::compact();
        let tat = |f: &dyn Fn(&mut ModelConfig)| {
            let mut c = base.clone();
            f(&mut c);
            c
        };
        let want: BTreeMap<&str, (ModelConfig, &str)> = [
            ("tat-ct", (base.clone(), "tat-ct")),
            (
                "tat-rt",
                (base.clone().with_decoder(DecoderKind::TatRt), "tat-rt"),
            ),
            (
                "tat-cr",
                (base.clone().with_backbone(BackboneKind::Resnet34), "tat-ct"),
            ),
            (
                "tat-rr",
                (
                    base.clone()
                        .with_decoder(DecoderKind::TatRt)
                        .with_backbone(BackboneKind::Resnet34),
                    "tat-rt",
                ),
            ),
            (
                "transfuser",
                (base.clone().with_decoder(DecoderKind::Gru), "gru"),
            ),
            (
                "aim",
                (
                    base.clone()
                        .with_decoder(DecoderKind::Gru)
                        .with_backbone(BackboneKind::Resnet34),
                    "gru",
                ),
            ),
            (
                "cilrs",
                (base.clone().with_decoder(DecoderKind::Cilrs), "cilrs"),
            ),
            ("tet", (base.clone().with_decoder(DecoderKind::Tet), "tet")),
            (
                "gelu",
                (
                    tat(&|c| c.decoder.tat.activation = Activation::Gelu),
                    "tat-ct",
                ),
            ),
            (
                "tanh",
                (
                    tat(&|c| c.decoder.tat.activation = Activation::Tanh),
                    "tat-ct",
                ),
            ),
            (
                "no-query-pe",
                (tat(&|c| c.decoder.tat.query_pe = false), "tat-ct"),
            ),
            (
                "no-memory-pe",
                (tat(&|c| c.decoder.tat.memory_pe = MemoryPe::None), "tat-ct"),
            ),
            (
                "sine-memory-pe",
                (
                    tat(&|c| c.decoder.tat.memory_pe = MemoryPe::Sine2d),
                    "tat-ct",
                ),
            ),
        ]
        .into_iter()
        .collect();
        assert_eq!(exp.spec.models.len(), want.len());
        let mut budgets = Vec::new();
        for m in &exp.spec.models {
            let name = m.name.get_ref().as_str();
            let args = parse_train(&exp, m).unwrap();
            assert_eq!(args.data, [PathBuf::from("data/train7")]);
            assert_eq!(args.out, PathBuf::from(format!("out/paper/runs/{name}")));
            let (model, mut train) = super::super::train::resolve(&args).unwrap();
            let (config, agent) = &want[name];
            assert_eq!(&model, config, "{name}");
            assert_eq!(agent_for(model.decoder.kind).name(), *agent, "{name}");
            // The budget is the same for all; the loss follows the decoder.
            assert_eq!(
                (
                    train.epochs,
                    train.batch_size,
                    train.lr,
                    train.seed,
                    train.max_train_samples,
                    train.max_val_samples,
                    train.samples.validation_share
                ),
                (8, 16, 2e-4, 0, Some(14000), Some(1500), 0.1),
                "{name}"
            );
            train.loss = crate::train::WaypointLoss::L2;
            budgets.push(train);
        }
        assert!(budgets.windows(2).all(|w| w[0] == w[1]));
    }

    #[test]
    fn a_bad_flag_names_the_file_and_the_model() {
        let text = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/paper.toml"),
        )
        .unwrap()
        .replace("\"--activation\", \"tanh\"", "\"--activaton\", \"tanh\"");
        let exp = Experiment::parse(&text, Path::new("experiments/paper.toml")).unwrap();
        let m = exp.model("tanh").unwrap();
        let e = format!("{:#}", parse_train(&exp, m).unwrap_err());
        assert!(
            e.contains("experiments/paper.toml: model \"tanh\": `tat-sumo train --decoder tat-ct --activaton tanh"),
            "{e}"
        );
        assert!(e.contains("unexpected argument '--activaton'"), "{e}");
        // A budget flag repeated in a model's flags is refused, not silently doubled.
        let text = text.replace("\"--activaton\", \"tanh\"", "\"--epochs\", \"3\"");
        let exp = Experiment::parse(&text, Path::new("experiments/paper.toml")).unwrap();
        let e = format!(
            "{:#}",
            parse_train(&exp, exp.model("tanh").unwrap()).unwrap_err()
        );
        assert!(e.contains("cannot be used multiple times"), "{e}");
    }
}
