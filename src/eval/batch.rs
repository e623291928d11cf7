//! The batch runner: a route set driven with `jobs` SUMO instances in parallel,
//! `results.json` rewritten (atomically) after every route so a stopped run resumes
//! where it stopped, shards for many machines.
//!
//! Record `index` = the route's position in its file, so shards of one file and an
//! unsharded run give the same indices and merge into the same results.

use crate::agent::{Agent, AgentSpec, HeadsUse};
use crate::eval::provenance::{
    file_sha256, model_sha256, Provenance, ProvenanceError, TrafficRecord,
};
use crate::net::Net;
use crate::scenario::events::{place_events, ScenarioMap};
use crate::scenario::RouteSpec;
use crate::scenario::{plan_route, PlanError, PlanOptions, PlannedRoute, RouteFile};
use crate::score::{summary_markdown, Results, RouteRecord};
use crate::sim::{run_episode_observed, EpisodeConfig, EpisodeOutcome, NoObserver, TickObserver};
use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::{mpsc, Arc, Mutex};

/// One machine's share of a route set: routes whose position `i` has `i % count == index`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Parse `I/N` (0 ≤ I < N).
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (i, n) = s
            .split_once('/')
            .ok_or_else(|| format!("--shard {s}: expected I/N, e.g. 0/4"))?;
        let (index, count) = (
            i.trim()
                .parse::<usize>()
                .map_err(|_| format!("--shard {s}: I is not a number"))?,
            n.trim()
                .parse::<usize>()
                .map_err(|_| format!("--shard {s}: N is not a number"))?,
        );
        if count == 0 || index >= count {
            return Err(format!("--shard {s}: expected 0 <= I < N"));
        }
        Ok(Shard { index, count })
    }

    pub fn contains(&self, position: usize) -> bool {
        position % self.count == self.index
    }
}

/// A batch evaluation.
#[derive(Clone, Debug)]
pub struct BatchConfig {
    pub routes: RouteFile,
    pub net_path: PathBuf,
    /// The episode settings (its `work_dir` is the base under which each route gets one).
    pub episode: EpisodeConfig,
    pub jobs: usize,
    pub resume: bool,
    pub shard: Option<Shard>,
    pub out_dir: PathBuf,
    /// Only these route ids (all when empty).
    pub only: Vec<String>,
    /// Scripted events: pinned per route id (from the route file), else generated.
    pub events: EventsConfig,
    /// The model directory of a neural agent (its digest goes into the provenance).
    pub model: Option<PathBuf>,
    /// Whether a neural agent has the creep controller, and how it uses
    /// driving-state heads (into the provenance; see [`Self::for_agent`]).
    pub creep: bool,
    pub heads: HeadsUse,
    /// Replace results already in `out_dir` (else they are an error unless resumed).
    pub force: bool,
}

impl BatchConfig {
    /// All of `routes`, one job, no resume, no shard, no scripted events; each route's
    /// SUMO inputs under `out_dir/sumo`.
    pub fn new(routes: RouteFile, net_path: PathBuf, out_dir: PathBuf) -> Self {
        Self {
            routes,
            episode: EpisodeConfig::new(net_path.clone(), out_dir.join("sumo")),
            net_path,
            jobs: 1,
            resume: false,
            shard: None,
            out_dir,
            only: Vec::new(),
            events: EventsConfig::default(),
            model: None,
            creep: true,
            heads: HeadsUse::default(),
            force: false,
        }
    }

    /// Its agent is the one `spec` builds: model folder, creep and heads.
    pub fn for_agent(mut self, spec: &AgentSpec) -> Self {
        self.model = spec.model_dir();
        self.creep = spec.creep;
        self.heads = spec.heads;
        self
    }
}

/// Where a route's scripted events come from.
#[derive(Clone, Debug, Default)]
pub struct EventsConfig {
    /// Events given in the route file (`<scenario>` elements), by route id.
    pub pinned: ScenarioMap,
    /// Events per km placed (seeded) on routes without pinned ones; 0 = none.
    pub per_km: f64,
}

/// What stops a batch before or between routes (a crashed route is a record).
#[derive(Debug, thiserror::Error)]
pub enum BatchError {
    #[error(transparent)]
    Net(#[from] crate::net::NetError),
    #[error("{file}:{line}")]
    Plan {
        file: String,
        line: u32,
        source: PlanError,
    },
    #[error(transparent)]
    Results(#[from] crate::score::ResultsError),
    #[error("writing {path}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("route {route}")]
    Episode {
        route: String,
        source: crate::sim::EpisodeError,
    },
    #[error("no route matches {0:?}")]
    NoRoutes(Vec<String>),
    #[error(transparent)]
    Provenance(#[from] ProvenanceError),
    #[error(transparent)]
    Lock(#[from] crate::dir_lock::LockError),
    #[error("route {route} (index {index}) has a record in both {a} and {b}: shards of one run never overlap")]
    Overlap {
        index: usize,
        route: String,
        a: String,
        b: String,
    },
}

impl BatchConfig {
    /// What this batch is made from, with the agent's name.
    pub fn provenance(&self, agent: &str) -> Result<Provenance, ProvenanceError> {
        let model = self.model.as_deref().map(model_sha256).transpose()?;
        self.provenance_with_model(agent, model)
    }

    /// [`Self::provenance`] with the model's digest given (`None`: no model), for
    /// weights that are not on disk (an experiment's archived training).
    pub fn provenance_with_model(
        &self,
        agent: &str,
        model_sha256: Option<String>,
    ) -> Result<Provenance, ProvenanceError> {
        let digest_or_none = |p: Option<&Path>| match p {
            Some(p) => file_sha256(p),
            None => Ok("none".to_string()),
        };
        Ok(Provenance {
            format: crate::eval::provenance::FORMAT.to_string(),
            tat_sumo_version: env!("CARGO_PKG_VERSION").to_string(),
            routes_file: self
                .routes
                .path
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_default(),
            routes_sha256: digest_or_none(self.routes.path.as_deref())?,
            net: self.net_path.display().to_string(),
            net_sha256: file_sha256(&self.net_path)?,
            agent: agent.to_string(),
            model_sha256,
            seed: self.episode.seed,
            traffic: self.episode.traffic.as_ref().map(|t| TrafficRecord {
                vehicles: t.vehicles,
                pedestrians: t.pedestrians,
            }),
            events_per_km: self.events.per_km,
            creep: self.creep,
            heads: self.heads,
        })
    }
}

/// The seed of the scripted events placed on the route at `position` of a run with `seed`.
pub fn event_seed(seed: u64, position: usize) -> u64 {
    seed ^ ((position as u64) << 8)
}

/// Called with each finished route (for progress output and pictures).
pub type OnRoute<'a> = dyn Fn(&RouteRecord, &EpisodeOutcome, &PlannedRoute, &Net) + Sync + 'a;

/// Makes the observer of the route at a position of the file.
pub type MakeObserver<'a> = dyn Fn(usize, &RouteSpec) -> Box<dyn TickObserver> + Sync + 'a;

/// Run the batch; returns the results as written to `out_dir/results.json`.
pub fn run_batch(
    cfg: &BatchConfig,
    make_agent: &(dyn Fn() -> Box<dyn Agent> + Sync),
    on_route: &OnRoute<'_>,
) -> Result<Results, BatchError> {
    run_batch_observed(cfg, make_agent, &|_, _| Box::new(NoObserver), on_route)
}

/// [`run_batch`] with an observer per route (recordings, the training-data log).
pub fn run_batch_observed(
    cfg: &BatchConfig,
    make_agent: &(dyn Fn() -> Box<dyn Agent> + Sync),
    make_observer: &MakeObserver<'_>,
    on_route: &OnRoute<'_>,
) -> Result<Results, BatchError> {
    let net = Net::from_file(&cfg.net_path)?;
    // Agents that see sensors share one scene of the net.
    let mut episode = cfg.episode.clone();
    let probe = make_agent();
    if episode.sensing.is_none() && probe.sensors().any_rendered() {
        tracing::info!(net = %cfg.net_path.display(), "building the net's scene for the sensors");
        episode.sensing = Some(Arc::new(crate::sensors::Sensing::new(
            &net,
            &Default::default(),
            probe.rig().unwrap_or_default(),
        )));
    }
    let episode = &episode;
    let file_name = cfg
        .routes
        .path
        .as_ref()
        .map(|p| p.display().to_string())
        .unwrap_or_default();
    // Plan every route first: a route that cannot be driven is bad input, said at once.
    let mut planned = Vec::new();
    for (pos, spec) in cfg.routes.routes.iter().enumerate() {
        if !cfg.only.is_empty() && !cfg.only.contains(&spec.id) {
            continue;
        }
        if cfg.shard.is_some_and(|s| !s.contains(pos)) {
            continue;
        }
        let p =
            plan_route(&net, spec, &PlanOptions::default()).map_err(|source| BatchError::Plan {
                file: file_name.clone(),
                line: spec.line,
                source,
            })?;
        planned.push((pos, spec.clone(), p));
    }
    if planned.is_empty() && !cfg.only.is_empty() {
        return Err(BatchError::NoRoutes(cfg.only.clone()));
    }
    std::fs::create_dir_all(&cfg.out_dir).map_err(|source| BatchError::Io {
        path: cfg.out_dir.display().to_string(),
        source,
    })?;
    // Held to the end: two batches on one folder would each rewrite the other's records.
    let _lock = crate::dir_lock::DirLock::acquire(&cfg.out_dir)?;
    let results_path = cfg.out_dir.join("results.json");
    let provenance = cfg.provenance(probe.name())?;
    let mut results = if results_path.exists() && !cfg.force {
        let found = Results::read(&results_path)?;
        if !cfg.resume {
            return Err(ProvenanceError::Exists {
                dir: cfg.out_dir.display().to_string(),
                records: found.records.len(),
            }
            .into());
        }
        provenance.check_same(&cfg.out_dir, Provenance::read(&cfg.out_dir)?.as_ref())?;
        Results::read_or_new(&results_path, planned.len())?
    } else {
        Results::new(planned.len())
    };
    results.progress[1] = planned.len();
    results.sensors = vec![format!("tat-sumo:{}", make_agent().name())];
    let todo: VecDeque<usize> = (0..planned.len())
        .filter(|&k| results.record(planned[k].0).is_none())
        .collect();
    if cfg.resume {
        tracing::info!(
            done = planned.len() - todo.len(),
            left = todo.len(),
            "resuming"
        );
    }
    // Written after every route driven; before any, only when none is left to drive
    // (a batch that fails to start records nothing).
    if todo.is_empty() {
        write_outputs(&results, &provenance, &cfg.out_dir)?;
    }
    let queue = Arc::new(Mutex::new(todo));
    let (tx, rx) = mpsc::channel::<Result<(usize, EpisodeOutcome), BatchError>>();
    let jobs = cfg.jobs.max(1);
    std::thread::scope(|scope| -> Result<(), BatchError> {
        for _ in 0..jobs {
            let (queue, tx, net, planned) = (queue.clone(), tx.clone(), &net, &planned);
            scope.spawn(move || {
                let rt = match tokio::runtime::Builder::new_current_thread()
                    .enable_all()
                    .build()
                {
                    Ok(rt) => rt,
                    Err(e) => {
                        let _ = tx.send(Err(BatchError::Io {
                            path: "tokio runtime".into(),
                            source: e,
                        }));
                        return;
                    }
                };
                loop {
                    let Some(k) = queue.lock().unwrap_or_else(|e| e.into_inner()).pop_front()
                    else {
                        break;
                    };
                    let (pos, spec, plan) = &planned[k];
                    let mut agent = make_agent();
                    let mut ep = episode.clone();
                    ep.work_dir = episode.work_dir.join(format!("route_{pos}"));
                    let mut observer = make_observer(*pos, spec);
                    let events = match cfg.events.pinned.get(&spec.id) {
                        Some(pinned) => pinned.clone(),
                        None => place_events(
                            net,
                            plan,
                            event_seed(episode.seed, *pos),
                            cfg.events.per_km,
                        ),
                    };
                    let out = rt
                        .block_on(run_episode_observed(
                            net,
                            spec,
                            plan,
                            agent.as_mut(),
                            &ep,
                            *pos,
                            &events,
                            observer.as_mut(),
                        ))
                        .map(|o| (k, o))
                        .map_err(|source| BatchError::Episode {
                            route: spec.id.clone(),
                            source,
                        });
                    if tx.send(out).is_err() {
                        break;
                    }
                }
            });
        }
        drop(tx);
        for msg in rx {
            let (k, outcome) = msg?;
            let (_, _, plan) = &planned[k];
            on_route(&outcome.record, &outcome, plan, &net);
            results.upsert(outcome.record.clone());
            write_outputs(&results, &provenance, &cfg.out_dir)?;
        }
        Ok(())
    })?;
    Ok(results)
}

/// Join the results folders of shards of one run into `out` (results.json,
/// provenance.json, summary.md). Refused: parts made from different inputs, two parts
/// with a record of the same route, and an `out` that holds results already unless
/// `force`.
pub fn merge_runs(dirs: &[PathBuf], out: &Path, force: bool) -> Result<Results, BatchError> {
    let mut parts = Vec::new();
    let mut first: Option<(Provenance, &PathBuf)> = None;
    let mut seen: std::collections::BTreeMap<usize, &PathBuf> = Default::default();
    for d in dirs {
        let results = Results::read(&d.join("results.json"))?;
        let found = Provenance::read(d)?;
        match &first {
            None => {
                let p = found.ok_or_else(|| ProvenanceError::Unknown {
                    dir: d.display().to_string(),
                })?;
                first = Some((p, d));
            }
            Some((p, _)) => p.check_same(d, found.as_ref())?,
        }
        for r in &results.records {
            if let Some(other) = seen.insert(r.index, d) {
                return Err(BatchError::Overlap {
                    index: r.index,
                    route: r.route_id.clone(),
                    a: other.display().to_string(),
                    b: d.display().to_string(),
                });
            }
        }
        parts.push(results);
    }
    let Some((provenance, _)) = first else {
        return Err(BatchError::NoRoutes(Vec::new()));
    };
    if out.join("results.json").exists() && !force {
        return Err(ProvenanceError::Exists {
            dir: out.display().to_string(),
            records: Results::read(&out.join("results.json"))?.records.len(),
        }
        .into());
    }
    let merged = crate::score::merge(&parts);
    std::fs::create_dir_all(out).map_err(|source| BatchError::Io {
        path: out.display().to_string(),
        source,
    })?;
    let _lock = crate::dir_lock::DirLock::acquire(out)?;
    write_outputs(&merged, &provenance, out)?;
    Ok(merged)
}

fn write_outputs(results: &Results, provenance: &Provenance, dir: &Path) -> Result<(), BatchError> {
    provenance.write(dir)?;
    results.write(&dir.join("results.json"))?;
    let md = dir.join("summary.md");
    let tmp = dir.join(".summary.md.tmp");
    std::fs::write(&tmp, summary_markdown(results))
        .and_then(|_| std::fs::rename(&tmp, &md))
        .map_err(|source| BatchError::Io {
            path: md.display().to_string(),
            source,
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_are_disjoint_and_cover_everything() {
        let shards: Vec<Shard> = (0..3)
            .map(|i| Shard::parse(&format!("{i}/3")).unwrap())
            .collect();
        for pos in 0..100 {
            assert_eq!(shards.iter().filter(|s| s.contains(pos)).count(), 1);
        }
        assert!(Shard::parse("3/3").is_err());
        assert!(Shard::parse("a/3").is_err());
        assert!(Shard::parse("1").is_err());
        assert!(Shard::parse("0/0").is_err());
    }
}
