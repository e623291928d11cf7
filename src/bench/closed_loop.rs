//! `tat-sumo bench loop`: the whole closed loop as a user runs it — real episodes of a
//! route file in leaderboard traffic, driven by the batch runner `eval` uses — for
//! each agent and job count: the real-time factor (game seconds per wall second of
//! one job), the time per tick split by stage ([`StageTimes`]: SUMO's step and the
//! TraCI exchange, the world snapshot, the criteria, the sensors, the model, the rest
//! of the agent, the observer, the vehicle model, and what is left), and the batch's
//! throughput in routes per hour.
//!
//! One core: `--one-core` pins the process to one CPU before any thread or SUMO is
//! started (SUMO, the job threads and candle's thread pool inherit it), as
//! `taskset -c 0 tat-sumo bench loop --jobs 1` would; the rows then say which core.
//! Without it the jobs share the machine's cores, which is what `eval --jobs N` gets.

use crate::agent::AgentSpec;
use crate::eval::batch::{run_batch, BatchConfig, BatchError};
use crate::sim::StageTimes;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Mutex;
use std::time::Instant;

/// What to measure.
#[derive(Clone, Debug)]
pub struct LoopBenchConfig {
    /// The batch as `eval` would run it (routes, net, traffic, seed, events); its
    /// `jobs`, `out_dir` and `force` are set per row.
    pub batch: BatchConfig,
    /// The agents, in row order.
    pub agents: Vec<AgentSpec>,
    /// Job counts, in row order.
    pub jobs: Vec<usize>,
    /// The CPU the process was pinned to (`--one-core`), for the rows.
    pub pinned_cpu: Option<usize>,
}

/// One measured row: an agent with a job count, over every route of the batch.
#[derive(Clone, Debug, Serialize)]
pub struct LoopRow {
    /// The agent's name (`expert`, `tat`, ...).
    pub agent: String,
    pub jobs: usize,
    pub routes: usize,
    pub ticks: u64,
    /// Game time driven, seconds (all routes).
    pub game_s: f64,
    /// Wall time of the batch, seconds.
    pub wall_s: f64,
    /// Game seconds per wall second of one job: game time over the episodes' own
    /// wall time (start-up included).
    pub real_time_factor: f64,
    /// Routes the batch finishes per hour of wall time.
    pub routes_per_hour: f64,
    /// Stage name → milliseconds per tick; the stages add up to `tick_ms`.
    pub stages_ms: BTreeMap<String, f64>,
    /// Milliseconds of a whole tick.
    pub tick_ms: f64,
    /// The CPU everything ran on, if pinned.
    pub pinned_cpu: Option<usize>,
}

/// What keeps the bench from running.
#[derive(Debug, thiserror::Error)]
pub enum LoopBenchError {
    #[error(transparent)]
    Batch(#[from] BatchError),
    #[error(transparent)]
    Agent(#[from] crate::agent::BuildError),
}

/// Run every (agent, jobs) row in order; `progress` is told what runs.
pub fn run(
    cfg: &LoopBenchConfig,
    work: &Path,
    progress: &dyn Fn(&str),
) -> Result<Vec<LoopRow>, LoopBenchError> {
    let mut rows = Vec::new();
    for (a, spec) in cfg.agents.iter().enumerate() {
        let make = crate::agent::factory(spec.clone())?;
        for &jobs in &cfg.jobs {
            progress(&format!(
                "{} with {jobs} job(s): {} routes",
                spec.kind,
                cfg.batch.routes.routes.len()
            ));
            let mut batch = cfg.batch.clone();
            batch.jobs = jobs.max(1);
            batch.out_dir = work.join(format!("agent{a}-jobs{jobs}"));
            batch.episode.work_dir = batch.out_dir.join("sumo");
            batch.force = true;
            let stages = Mutex::new((StageTimes::default(), 0.0f64, 0.0f64));
            let t0 = Instant::now();
            let results = run_batch(&batch, &make, &|rec, outcome, _, _| {
                let mut s = stages.lock().unwrap_or_else(|e| e.into_inner());
                s.0.add(&outcome.stages);
                s.1 += rec.meta.duration_game;
                s.2 += rec.meta.duration_system;
            })?;
            let wall_s = t0.elapsed().as_secs_f64();
            let (st, game_s, episode_wall_s) =
                stages.into_inner().unwrap_or_else(|e| e.into_inner());
            let per_tick = |d: std::time::Duration| d.as_secs_f64() * 1e3 / st.ticks.max(1) as f64;
            rows.push(LoopRow {
                agent: results
                    .sensors
                    .first()
                    .and_then(|s| s.strip_prefix("tat-sumo:"))
                    .unwrap_or(spec.kind.name())
                    .to_string(),
                jobs,
                routes: results.records.len(),
                ticks: st.ticks,
                game_s,
                wall_s,
                real_time_factor: game_s / episode_wall_s.max(1e-9),
                routes_per_hour: results.records.len() as f64 * 3600.0 / wall_s.max(1e-9),
                stages_ms: st
                    .stages()
                    .iter()
                    .map(|(k, d)| (k.to_string(), per_tick(*d)))
                    .collect(),
                tick_ms: per_tick(st.total),
                pinned_cpu: cfg.pinned_cpu,
            });
        }
    }
    Ok(rows)
}

/// Pin this process to the first CPU it may run on (Linux); the CPU, or `None` where
/// pinning is not available. Call it before any thread or child process starts: they
/// inherit the mask.
pub fn pin_to_one_cpu() -> Option<usize> {
    #[cfg(target_os = "linux")]
    {
        // SAFETY: cpu_set_t is plain data; the calls get a valid pointer and its size.
        unsafe {
            let mut set: libc::cpu_set_t = std::mem::zeroed();
            if libc::sched_getaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &mut set) != 0 {
                return None;
            }
            let cpu = (0..libc::CPU_SETSIZE as usize).find(|&c| libc::CPU_ISSET(c, &set))?;
            let mut one: libc::cpu_set_t = std::mem::zeroed();
            libc::CPU_SET(cpu, &mut one);
            if libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &one) != 0 {
                return None;
            }
            Some(cpu)
        }
    }
    #[cfg(not(target_os = "linux"))]
    {
        None
    }
}
