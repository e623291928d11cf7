//! Route and global records and the results file (`results.json`), in the CARLA
//! leaderboard 1.0 checkpoint layout: `_checkpoint.{progress, records, global_record}`,
//! `sensors`, `values`, `labels`, `entry_status`, `eligible`, written as Python's
//! `json.dump(indent=4, sort_keys=True)` writes it, so tools written for the
//! leaderboard read it.
//!
//! Per-km rates follow the fixed leaderboard 1.0 formula: for each route with
//! `score_route > 0`, `km = score_route/100 · route_length/1000` and every
//! `infractions[key]` of the global record sums `count/km` over those routes (a sum of
//! per-route rates, as upstream). `route_length` is the route file's keypoint
//! polyline length (`RouteSpec::keypoint_length`), metres.
//!
//! Global means and sample standard deviations (n − 1; the string `"NaN"` for a single
//! route) are taken over the records present (when a run is complete these are all
//! `progress[1]` routes, as the leaderboard divides by).
//!
//! The file is written whole, to a temporary file in the same folder that is then
//! renamed over it, so a crash never leaves half a file. Same records, same bytes,
//! except `duration_system` (wall-clock).

use super::penalty::{driving_score, Infraction, InfractionKind, LeaderboardVersion};
use crate::units::{Fraction, Percent};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// A route's outcome, as the record's `status` string.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum RouteStatus {
    /// `"Completed"`: the destination was reached.
    Completed,
    /// `"Failed"`: the route ended without reaching it and without a named failure.
    Failed,
    /// `"Failed - Agent deviated from the route"`
    Deviated,
    /// `"Failed - Agent got blocked"`
    Blocked,
    /// `"Failed - Agent timed out"`
    TimedOut,
    /// `"Failed - Simulation crashed"`
    SimulationCrashed,
    /// `"Failed - Agent crashed"`
    AgentCrashed,
    /// `"Failed - Agent's sensors were invalid"`
    SensorsInvalid,
    /// `"Failed - Agent couldn't be set up"`
    AgentSetupFailed,
    /// Any other status string read from a file.
    Other(String),
}

impl RouteStatus {
    /// The status string.
    pub fn as_str(&self) -> &str {
        match self {
            RouteStatus::Completed => "Completed",
            RouteStatus::Failed => "Failed",
            RouteStatus::Deviated => "Failed - Agent deviated from the route",
            RouteStatus::Blocked => "Failed - Agent got blocked",
            RouteStatus::TimedOut => "Failed - Agent timed out",
            RouteStatus::SimulationCrashed => "Failed - Simulation crashed",
            RouteStatus::AgentCrashed => "Failed - Agent crashed",
            RouteStatus::SensorsInvalid => "Failed - Agent's sensors were invalid",
            RouteStatus::AgentSetupFailed => "Failed - Agent couldn't be set up",
            RouteStatus::Other(s) => s,
        }
    }

    /// Every status the leaderboard writes.
    pub const KNOWN: [RouteStatus; 9] = [
        RouteStatus::Completed,
        RouteStatus::Failed,
        RouteStatus::Deviated,
        RouteStatus::Blocked,
        RouteStatus::TimedOut,
        RouteStatus::SimulationCrashed,
        RouteStatus::AgentCrashed,
        RouteStatus::SensorsInvalid,
        RouteStatus::AgentSetupFailed,
    ];

    /// The status a string names.
    pub fn parse(s: &str) -> RouteStatus {
        Self::KNOWN
            .into_iter()
            .find(|st| st.as_str() == s)
            .unwrap_or_else(|| RouteStatus::Other(s.to_string()))
    }

    pub fn is_completed(&self) -> bool {
        *self == RouteStatus::Completed
    }
}

impl std::fmt::Display for RouteStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Serialize for RouteStatus {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

impl<'de> Deserialize<'de> for RouteStatus {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(RouteStatus::parse(&String::deserialize(d)?))
    }
}

/// The nine infraction keys: lists of messages in a route record, per-km numbers in
/// the global record.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Infractions<T> {
    pub collisions_layout: T,
    pub collisions_pedestrian: T,
    pub collisions_vehicle: T,
    pub outside_route_lanes: T,
    pub red_light: T,
    pub route_dev: T,
    pub route_timeout: T,
    pub stop_infraction: T,
    pub vehicle_blocked: T,
}

impl<T> Infractions<T> {
    pub fn get(&self, kind: InfractionKind) -> &T {
        match kind {
            InfractionKind::CollisionLayout => &self.collisions_layout,
            InfractionKind::CollisionPedestrian => &self.collisions_pedestrian,
            InfractionKind::CollisionVehicle => &self.collisions_vehicle,
            InfractionKind::OutsideRouteLanes => &self.outside_route_lanes,
            InfractionKind::RedLight => &self.red_light,
            InfractionKind::RouteDeviation => &self.route_dev,
            InfractionKind::RouteTimeout => &self.route_timeout,
            InfractionKind::StopSign => &self.stop_infraction,
            InfractionKind::VehicleBlocked => &self.vehicle_blocked,
        }
    }

    pub fn get_mut(&mut self, kind: InfractionKind) -> &mut T {
        match kind {
            InfractionKind::CollisionLayout => &mut self.collisions_layout,
            InfractionKind::CollisionPedestrian => &mut self.collisions_pedestrian,
            InfractionKind::CollisionVehicle => &mut self.collisions_vehicle,
            InfractionKind::OutsideRouteLanes => &mut self.outside_route_lanes,
            InfractionKind::RedLight => &mut self.red_light,
            InfractionKind::RouteDeviation => &mut self.route_dev,
            InfractionKind::RouteTimeout => &mut self.route_timeout,
            InfractionKind::StopSign => &mut self.stop_infraction,
            InfractionKind::VehicleBlocked => &mut self.vehicle_blocked,
        }
    }
}

/// A route's (or the mean) scores.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Scores {
    /// Driving score DS.
    pub score_composed: Percent,
    /// Infraction penalty IP.
    pub score_penalty: Fraction,
    /// Route completion RC.
    pub score_route: Percent,
}

/// A route record's `meta`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RouteMeta {
    /// Game (simulation) time the route took, seconds.
    pub duration_game: f64,
    /// Wall-clock time the route took, seconds.
    pub duration_system: f64,
    /// Keypoint polyline length, metres.
    pub route_length: f64,
    /// Of the route's red lights, those run while a fallback controller drove the
    /// agent's ego or just after (`sim::episode::FALLBACK_BLAME_S`): tat-sumo's, not
    /// the leaderboard's; written only when there are any, so leaderboard tools read
    /// every record as before.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub fallback_red_lights: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// One route's record.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RouteRecord {
    pub index: usize,
    /// `RouteScenario_<id>`.
    pub route_id: String,
    pub status: RouteStatus,
    pub infractions: Infractions<Vec<String>>,
    pub scores: Scores,
    pub meta: RouteMeta,
}

impl RouteRecord {
    /// The record the leaderboard's `compute_route_statistics` makes of a route's
    /// events: every event's message under its key and its factor in the penalty;
    /// RC 100 when the destination was reached, else the completion reached; the
    /// status `Completed`, or `Failed` with the last failure named (a crash given by
    /// the runner, then a timeout, then deviation/blocked events in order).
    #[allow(clippy::too_many_arguments)]
    pub fn from_events(
        index: usize,
        route_id: &str,
        events: &[Infraction],
        route_completion: Percent,
        target_reached: bool,
        crash: Option<RouteStatus>,
        meta: RouteMeta,
        version: LeaderboardVersion,
    ) -> RouteRecord {
        let table = version.penalties();
        let mut infractions: Infractions<Vec<String>> = Infractions::default();
        let mut failure = crash;
        if events
            .iter()
            .any(|e| e.kind == InfractionKind::RouteTimeout)
        {
            infractions.route_timeout.push("Route timeout.".into());
            failure = Some(RouteStatus::TimedOut);
        }
        for e in events
            .iter()
            .filter(|e| e.kind != InfractionKind::RouteTimeout)
        {
            infractions.get_mut(e.kind).push(e.message.clone());
            match e.kind {
                InfractionKind::RouteDeviation => failure = Some(RouteStatus::Deviated),
                InfractionKind::VehicleBlocked => failure = Some(RouteStatus::Blocked),
                _ => {}
            }
        }
        let score_penalty = table.infraction_penalty(events);
        let score_route = if target_reached {
            Percent(100.0)
        } else {
            route_completion
        };
        let status = if target_reached {
            RouteStatus::Completed
        } else {
            failure.unwrap_or(RouteStatus::Failed)
        };
        RouteRecord {
            index,
            route_id: format!("RouteScenario_{route_id}"),
            status,
            infractions,
            scores: Scores {
                score_composed: driving_score(score_route, score_penalty),
                score_penalty,
                score_route,
            },
            meta,
        }
    }

    /// How many infractions of `kind` the route has.
    pub fn count(&self, kind: InfractionKind) -> usize {
        self.infractions.get(kind).len()
    }

    /// Kilometres that count for per-km rates: `score_route/100 · route_length/1000`.
    pub fn km_driven(&self) -> f64 {
        Fraction::from(self.scores.score_route).0 * self.meta.route_length / 1000.0
    }
}

/// Sample standard deviations of the scores; `None` is written as `"NaN"` (one route).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StdDev {
    #[serde(with = "nan_string")]
    pub score_composed: Option<f64>,
    #[serde(with = "nan_string")]
    pub score_penalty: Option<f64>,
    #[serde(with = "nan_string")]
    pub score_route: Option<f64>,
}

mod nan_string {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(x) => s.serialize_f64(*x),
            None => s.serialize_str("NaN"),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
        Ok(match serde_json::Value::deserialize(d)? {
            serde_json::Value::Number(n) => n.as_f64(),
            _ => None,
        })
    }
}

/// The global record's `meta`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GlobalMeta {
    /// `[route_id, index, status]` of every route not completed; absent when none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub exceptions: Option<Vec<(String, usize, String)>>,
    /// Sum of the routes' keypoint lengths, metres.
    pub total_length: f64,
    /// Sum of the routes' game durations, seconds.
    pub duration_game: f64,
    /// Sum of the routes' wall-clock durations, seconds.
    pub duration_system: f64,
}

/// The global record (`index` and `route_id` are −1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GlobalRecord {
    pub index: i64,
    pub route_id: i64,
    /// `Completed` when every route was, else `Failed`.
    pub status: RouteStatus,
    /// Infractions per km.
    pub infractions: Infractions<f64>,
    /// Means over routes.
    pub scores: Scores,
    pub scores_std_dev: StdDev,
    pub meta: GlobalMeta,
}

/// The leaderboard's label for each entry of `values`, in order.
pub const LABELS: [&str; 12] = [
    "Avg. driving score",
    "Avg. route completion",
    "Avg. infraction penalty",
    "Collisions with pedestrians",
    "Collisions with vehicles",
    "Collisions with layout",
    "Red lights infractions",
    "Stop sign infractions",
    "Off-road infractions",
    "Route deviations",
    "Route timeouts",
    "Agent blocked",
];

/// Infraction keys in the order of [`LABELS`] (after the three scores).
const LABEL_KINDS: [InfractionKind; 9] = InfractionKind::TABLE_ORDER;

impl GlobalRecord {
    /// The global record of `records` (leaderboard 1.0 `compute_global_statistics`).
    pub fn compute(records: &[RouteRecord]) -> GlobalRecord {
        let n = records.len();
        let mut infractions: Infractions<f64> = Infractions::default();
        let mut sum = [0.0f64; 3];
        let mut meta = GlobalMeta::default();
        let mut status = RouteStatus::Completed;
        for r in records {
            sum[0] += r.scores.score_composed.0;
            sum[1] += r.scores.score_penalty.0;
            sum[2] += r.scores.score_route.0;
            if r.scores.score_route.0 > 0.0 {
                let km = r.km_driven();
                for kind in InfractionKind::ALL {
                    *infractions.get_mut(kind) += r.count(kind) as f64 / km;
                }
            }
            if !r.status.is_completed() {
                status = RouteStatus::Failed;
                meta.exceptions.get_or_insert_with(Vec::new).push((
                    r.route_id.clone(),
                    r.index,
                    r.status.as_str().to_string(),
                ));
            }
            meta.total_length += r.meta.route_length;
            meta.duration_game += r.meta.duration_game;
            meta.duration_system += r.meta.duration_system;
        }
        let mean = sum.map(|s| if n > 0 { s / n as f64 } else { 0.0 });
        let std = |f: fn(&RouteRecord) -> f64, m: f64| -> Option<f64> {
            match n {
                0 => Some(0.0),
                1 => None,
                _ => Some(
                    (records.iter().map(|r| (f(r) - m).powi(2)).sum::<f64>() / (n - 1) as f64)
                        .sqrt(),
                ),
            }
        };
        GlobalRecord {
            index: -1,
            route_id: -1,
            status,
            infractions,
            scores: Scores {
                score_composed: Percent(mean[0]),
                score_penalty: Fraction(mean[1]),
                score_route: Percent(mean[2]),
            },
            scores_std_dev: StdDev {
                score_composed: std(|r| r.scores.score_composed.0, mean[0]),
                score_penalty: std(|r| r.scores.score_penalty.0, mean[1]),
                score_route: std(|r| r.scores.score_route.0, mean[2]),
            },
            meta,
        }
    }

    /// The twelve `values` strings (`"%.3f"`), in the order of [`LABELS`].
    pub fn values(&self) -> Vec<String> {
        let mut v = vec![
            format!("{:.3}", self.scores.score_composed.0),
            format!("{:.3}", self.scores.score_route.0),
            format!("{:.3}", self.scores.score_penalty.0),
        ];
        v.extend(
            LABEL_KINDS
                .iter()
                .map(|k| format!("{:.3}", self.infractions.get(*k))),
        );
        v
    }
}

/// Reading or writing a results file failed.
#[derive(Debug, thiserror::Error)]
pub enum ResultsError {
    #[error("{path}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: not JSON")]
    Json {
        path: PathBuf,
        source: serde_json::Error,
    },
    #[error("{path}: {what}")]
    Layout { path: PathBuf, what: String },
}

/// A results file: the leaderboard's checkpoint.
#[derive(Clone, Debug, PartialEq)]
pub struct Results {
    /// `[routes done, total routes]` (the leaderboard writes the next route index
    /// first; with parallel runs tat-sumo writes how many records there are).
    pub progress: [usize; 2],
    /// Route records, ordered by index, one per index.
    pub records: Vec<RouteRecord>,
    /// The global record (absent before any route finished).
    pub global_record: Option<GlobalRecord>,
    /// The agent's sensor names.
    pub sensors: Vec<String>,
    pub entry_status: String,
    pub eligible: bool,
}

impl Results {
    /// An empty file for a run of `total_routes` routes.
    pub fn new(total_routes: usize) -> Results {
        let mut r = Results {
            progress: [0, total_routes],
            records: Vec::new(),
            global_record: None,
            sensors: Vec::new(),
            entry_status: String::new(),
            eligible: false,
        };
        r.refresh();
        r
    }

    /// Add a record, replacing the one with the same index; recompute the global
    /// record, progress and entry status.
    pub fn upsert(&mut self, record: RouteRecord) {
        match self
            .records
            .binary_search_by_key(&record.index, |r| r.index)
        {
            Ok(i) => self.records[i] = record,
            Err(i) => self.records.insert(i, record),
        }
        self.refresh();
    }

    /// The record with `index`, if any (for `--resume`).
    pub fn record(&self, index: usize) -> Option<&RouteRecord> {
        self.records
            .binary_search_by_key(&index, |r| r.index)
            .ok()
            .map(|i| &self.records[i])
    }

    /// Recompute what follows from the records: progress, the global record, the
    /// entry status and eligibility (leaderboard `save_global_record`).
    pub fn refresh(&mut self) {
        self.progress[0] = self.records.len();
        self.progress[1] = self.progress[1].max(self.records.len());
        self.global_record = if self.records.is_empty() {
            None
        } else {
            Some(GlobalRecord::compute(&self.records))
        };
        let complete = self.records.len() == self.progress[1];
        self.eligible = complete && !self.records.is_empty();
        self.entry_status = if !self.eligible {
            "Finished with missing data".into()
        } else if self
            .records
            .iter()
            .any(|r| r.status.as_str().contains("Agent"))
        {
            "Finished with agent errors".into()
        } else {
            "Finished".into()
        };
    }

    /// The file's JSON value.
    pub fn to_value(&self) -> Value {
        let (values, labels): (Vec<String>, Vec<String>) = match &self.global_record {
            Some(g) => (g.values(), LABELS.iter().map(|s| s.to_string()).collect()),
            None => (Vec::new(), Vec::new()),
        };
        let global = match &self.global_record {
            Some(g) => serde_json::to_value(g).expect("records serialise"),
            None => Value::Object(Default::default()),
        };
        serde_json::json!({
            "_checkpoint": {
                "progress": self.progress,
                "records": serde_json::to_value(&self.records).expect("records serialise"),
                "global_record": global,
            },
            "sensors": self.sensors,
            "values": values,
            "labels": labels,
            "entry_status": self.entry_status,
            "eligible": self.eligible,
        })
    }

    /// The file's text: sorted keys, 4-space indent, Python's float and string
    /// spellings (`json.dump(indent=4, sort_keys=True)`).
    pub fn to_json(&self) -> String {
        super::py_json::to_string(&self.to_value())
    }

    /// Read a results file.
    pub fn read(path: &Path) -> Result<Results, ResultsError> {
        let text = std::fs::read_to_string(path).map_err(|source| ResultsError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path)
    }

    /// Read `path` if it exists, else a new file for `total_routes` routes.
    pub fn read_or_new(path: &Path, total_routes: usize) -> Result<Results, ResultsError> {
        if path.exists() {
            let mut r = Self::read(path)?;
            r.progress[1] = r.progress[1].max(total_routes);
            r.refresh();
            Ok(r)
        } else {
            Ok(Self::new(total_routes))
        }
    }

    /// Parse a results file's text; `path` names it in errors.
    pub fn parse(text: &str, path: &Path) -> Result<Results, ResultsError> {
        let json = |source| ResultsError::Json {
            path: path.to_path_buf(),
            source,
        };
        let layout = |what: &str| ResultsError::Layout {
            path: path.to_path_buf(),
            what: what.to_string(),
        };
        let v: Value = serde_json::from_str(text).map_err(json)?;
        let cp = v
            .get("_checkpoint")
            .ok_or_else(|| layout("no `_checkpoint` object"))?;
        let progress = cp
            .get("progress")
            .and_then(Value::as_array)
            .map(|a| a.iter().filter_map(Value::as_u64).collect::<Vec<_>>())
            .unwrap_or_default();
        let records: Vec<RouteRecord> = match cp.get("records") {
            Some(r) => serde_json::from_value(r.clone()).map_err(|e| ResultsError::Layout {
                path: path.to_path_buf(),
                what: format!("`_checkpoint.records`: {e}"),
            })?,
            None => Vec::new(),
        };
        let sensors = v
            .get("sensors")
            .and_then(Value::as_array)
            .map(|a| {
                a.iter()
                    .filter_map(|s| s.as_str().map(String::from))
                    .collect()
            })
            .unwrap_or_default();
        let mut r = Results {
            progress: [0, progress.get(1).copied().unwrap_or(0) as usize],
            records: Vec::new(),
            global_record: None,
            sensors,
            entry_status: String::new(),
            eligible: false,
        };
        for rec in records {
            r.upsert(rec);
        }
        r.refresh();
        Ok(r)
    }

    /// Write the file atomically: a temporary file beside it, then a rename.
    pub fn write(&self, path: &Path) -> Result<(), ResultsError> {
        let io = |source| ResultsError::Io {
            path: path.to_path_buf(),
            source,
        };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
        let mut tmp = path.as_os_str().to_owned();
        tmp.push(format!(".tmp{}", std::process::id()));
        let tmp = PathBuf::from(tmp);
        {
            use std::io::Write;
            let mut f = std::fs::File::create(&tmp).map_err(io)?;
            f.write_all(self.to_json().as_bytes()).map_err(io)?;
            f.sync_all().map_err(io)?;
        }
        std::fs::rename(&tmp, path).map_err(io)
    }
}

/// Merge results (shards, resumed runs): records ordered by index, a later file's
/// record replacing an earlier one's with the same index; the total is the largest
/// `progress[1]`; the global record recomputed.
pub fn merge(parts: &[Results]) -> Results {
    let total = parts.iter().map(|p| p.progress[1]).max().unwrap_or(0);
    let mut out = Results::new(total);
    out.sensors = parts
        .iter()
        .map(|p| &p.sensors)
        .find(|s| !s.is_empty())
        .cloned()
        .unwrap_or_default();
    for p in parts {
        for r in &p.records {
            out.upsert(r.clone());
        }
    }
    out.refresh();
    out
}
