//! `tat-sumo regress`: scenario files with expected outcomes; exit 1 on any failed
//! expectation, JUnit XML for CI.

use crate::agent::AgentKind;
use anyhow::Context;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Debug, Args)]
pub struct RegressArgs {
    /// Scenario files or folders of them (`*.toml`).
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// The agent every scenario runs with.
    #[arg(long, value_enum, default_value_t = AgentKind::Expert)]
    pub agent: AgentKind,
    /// The model directory of a neural agent (default: `models/<agent>`).
    #[arg(long)]
    pub model: Option<PathBuf>,
    #[command(flatten)]
    pub neural: super::drive::NeuralArgs,
    /// Scenarios in parallel.
    #[arg(long, default_value_t = 1, value_parser = super::at_least_one)]
    pub jobs: usize,
    /// Write JUnit XML here.
    #[arg(long)]
    pub junit: Option<PathBuf>,
}

pub fn regress(args: RegressArgs) -> anyhow::Result<ExitCode> {
    use crate::eval::regress::{collect, junit_xml, run_scenario, Scenario};
    let files = collect(&args.paths)?;
    anyhow::ensure!(
        !files.is_empty(),
        "no scenario files (*.toml) in {:?}",
        args.paths
    );
    // Every scenario is read and its net and route found before any is driven: one
    // bad file is an error at once, not after the others ran.
    let root = crate::provision::project_root();
    let scenarios = files
        .iter()
        .map(|f| Scenario::read(f))
        .collect::<Result<Vec<_>, _>>()?;
    for s in &scenarios {
        s.prepare(&root)?;
    }
    let make = crate::agent::factory(args.neural.spec(args.agent, args.model.clone()))?;
    let work =
        crate::provision::WorkDir::new("regress").context("creating a temporary directory")?;
    let queue =
        std::sync::Mutex::new((0..scenarios.len()).collect::<std::collections::VecDeque<_>>());
    let results = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..args.jobs.max(1) {
            s.spawn(|| loop {
                let Some(i) = queue.lock().unwrap_or_else(|e| e.into_inner()).pop_front() else {
                    break;
                };
                let out = run_scenario(
                    &scenarios[i],
                    &root,
                    &make,
                    &work.path().join(format!("s{i}")),
                );
                results
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .push((i, out));
            });
        }
    });
    let mut results = results.into_inner().unwrap_or_else(|e| e.into_inner());
    results.sort_by_key(|(i, _)| *i);
    // A scenario that could not run (SUMO failed) is an error, but the outcomes of
    // the others are still printed and written.
    let mut outcomes = Vec::new();
    let mut errors = Vec::new();
    for (_, r) in results {
        match r {
            Ok(o) => outcomes.push(o),
            Err(e) => errors.push(e),
        }
    }
    println!(
        "{:<6} {:<48} {:>7} {:>7} {:>8}  details",
        "result", "scenario", "DS", "RC", "time_s"
    );
    for o in &outcomes {
        let r = &o.record;
        println!(
            "{:<6} {:<48} {:>7.2} {:>7.2} {:>8.1}  {}",
            if o.failures.is_empty() {
                "pass"
            } else {
                "FAIL"
            },
            o.scenario.name,
            r.scores.score_composed.0,
            r.scores.score_route.0,
            r.meta.duration_game,
            if o.failures.is_empty() {
                r.status.as_str().to_string()
            } else {
                o.failures.join("; ")
            }
        );
    }
    let failed = outcomes.iter().filter(|o| !o.failures.is_empty()).count();
    println!("{} passed, {} failed", outcomes.len() - failed, failed);
    if let Some(j) = &args.junit {
        std::fs::write(j, junit_xml(&outcomes))
            .with_context(|| format!("writing {}", j.display()))?;
    }
    if let Some(e) = errors.into_iter().next() {
        return Err(anyhow::Error::new(e).context(format!(
            "a scenario could not run ({} others ran: results above)",
            outcomes.len()
        )));
    }
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
