//! The training-data log: what the expert saw and did, two frames a second, compact
//! enough to keep (a few KB a frame) and complete enough to re-create every sensor
//! tensor of a frame bit for bit — so training renders sensors on the fly and can
//! augment by moving the ego and rendering again.
//!
//! Layout of a dataset folder:
//! - `index.json`: the format, the scene config and sensor rig the frames were
//!   rendered with, and one entry per route (net, route file, route id, frames file,
//!   frame count, the route's status);
//! - `frames/<route file stem>/<route id>.jsonl.gz`: one [`Frame`] per line;
//! - `runs/<route file stem>/`: the batch runner's `results.json` (what `--resume`
//!   continues from) and `summary.md`.
//!
//! A frame's [`Frame::digest`] is the digest of the sensors rendered from the frame
//! itself when it was logged; [`render_frame`] re-creates them and must match.
//!
//! Frames: `world` is in the net's frame; `target` and `waypoints` in the ego frame
//! (x forward, y left, metres).

pub mod lights;

use crate::control::Control;
use crate::geom::Point2;
use crate::net::Net;
use crate::scenario::route_planner::RoadOption;
use crate::sensors::Sensors;
use crate::sensors::{Observation, SceneConfig, Sensing, SensorRig};
use crate::world::World;
use flate2::read::GzDecoder;
use flate2::write::GzEncoder;
use serde::{Deserialize, Serialize};
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// `index.json`'s `format`.
pub const FORMAT: &str = "tat-sumo-frames/1";
/// Ticks between logged frames: 2 frames a second at 20 Hz (TAT.md).
pub const FRAME_EVERY_TICKS: u64 = 10;

/// One logged frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Frame {
    pub route_id: String,
    /// Ticks since the ego started (20 a second).
    pub tick: u64,
    /// The world: ego pose, speed and size; actors in the ego's context (80 m); the
    /// states of the lights whose heads the camera can see.
    pub world: World,
    /// The route planner's target point (ego frame) and command.
    pub target: Point2,
    pub command: RoadOption,
    /// The expert's control and its future waypoints (ego frame, 0.5 s apart).
    pub control: Control,
    pub waypoints: Vec<Point2>,
    /// The seed the sensors were rendered with.
    pub sensor_seed: u64,
    /// [`Observation::digest`] of the sensors rendered from this frame, hex.
    pub digest: String,
    /// What the privileged expert knew and decided at this frame (the light and
    /// target-speed heads' labels); absent in datasets logged before them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub expert: Option<ExpertLabels>,
}

/// Why the expert slows down: the kind of its binding hazard.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HazardKind {
    Vehicle,
    Pedestrian,
    RedLight,
    YellowLight,
    StopSign,
    Yield,
}

/// The expert's privileged labels of one frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExpertLabels {
    /// The planned speed at the ego's position after every hazard, m/s.
    pub target_speed: f64,
    /// The hazard binding the plan within its horizon, if any.
    pub hazard: Option<HazardKind>,
    /// Metres along the route from the ego's centre to where the nearest red (or
    /// stoppable yellow) light wants it to stop, when one lies within the expert's
    /// look-ahead (whether or not it binds: a leader may bind first).
    pub light_stop_m: Option<f64>,
}

/// One route of a dataset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RouteEntry {
    /// The net: a path relative to the project root when inside it, else absolute.
    pub net: String,
    /// The town (the net file's stem).
    pub town: String,
    pub routes_file: String,
    pub route_id: String,
    /// The frames file, relative to the dataset folder.
    pub file: String,
    pub frames: usize,
    /// The route's leaderboard status (a crashed route keeps the frames before it).
    pub status: String,
}

/// `index.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DatasetIndex {
    pub format: String,
    pub scene: SceneConfig,
    pub rig: SensorRig,
    pub frame_every_ticks: u64,
    pub routes: Vec<RouteEntry>,
    /// Who drove (`expert`, or `dagger-<agent>`: a learner with the expert beside it).
    #[serde(default = "expert")]
    pub driver: String,
    /// What the training waypoints of its frames are.
    #[serde(default)]
    pub waypoint_targets: WaypointTargets,
}

fn expert() -> String {
    "expert".into()
}

/// The waypoints a model learns from a dataset's frames.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WaypointTargets {
    /// The ego's own positions at the next frames: the expert drove (Transfuser).
    #[default]
    DrivenPath,
    /// The expert's planned waypoints logged with each frame: a learner drove and
    /// its path is no target (DAgger).
    ExpertPlan,
}

/// What goes wrong reading or writing a dataset.
#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    #[error("{path}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}:{line}: not a frame")]
    Frame {
        path: String,
        line: usize,
        source: serde_json::Error,
    },
    #[error("{path}: not a tat-sumo dataset index")]
    Index {
        path: String,
        source: serde_json::Error,
    },
    #[error("{path}: format {found:?}, expected {FORMAT:?}")]
    Format { path: String, found: String },
    #[error("{path}: {found} frames, but index.json promises {promised} (collect the route again with `collect --resume`)")]
    FrameCount {
        path: String,
        found: usize,
        promised: usize,
    },
    #[error("frame {frame}: the dataset has {frames} frames (0..{frames})")]
    NoFrame { frame: usize, frames: usize },
    #[error(transparent)]
    Net(#[from] crate::net::NetError),
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> DatasetError + '_ {
    move |source| DatasetError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// The sensors a frame is rendered with (LiDAR BEV and camera).
pub const FRAME_SENSORS: Sensors = Sensors {
    privileged: false,
    lidar: true,
    camera: true,
};

/// Render a frame's sensors exactly as when it was logged.
pub fn render_frame(sensing: &Sensing, frame: &Frame) -> Observation {
    sensing.observe(&frame.world, FRAME_SENSORS, frame.sensor_seed)
}

/// Logs one route's frames (`sim` feeds it as an episode observer). Frames go to a temporary file that
/// becomes `path` when the route ends, so a killed run leaves no half-written file.
pub struct FrameLogger {
    route_id: String,
    path: PathBuf,
    tmp: PathBuf,
    sensing: Arc<Sensing>,
    out: Option<GzEncoder<BufWriter<std::fs::File>>>,
    frames: usize,
    error: Option<String>,
    sink: Arc<Mutex<Vec<String>>>,
}

impl FrameLogger {
    /// Log route `route_id`'s frames into `path`; failures are pushed to `errors`.
    pub fn new(
        route_id: &str,
        path: PathBuf,
        sensing: Arc<Sensing>,
        errors: Arc<Mutex<Vec<String>>>,
    ) -> Self {
        let tmp = path.with_extension("gz.partial");
        FrameLogger {
            route_id: route_id.to_string(),
            path,
            tmp,
            sensing,
            out: None,
            frames: 0,
            error: None,
            sink: errors,
        }
    }

    fn fail(&mut self, e: String) {
        tracing::error!("frame log stopped: {e}");
        self.sink
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .push(e.clone());
        self.error = Some(e);
        self.out = None;
    }

    /// The route whose frames this logs.
    pub fn route_id(&self) -> &str {
        &self.route_id
    }

    /// Log `frame` (its `digest` is filled in here, and only the lights whose heads
    /// the camera could see are kept: the rest is dead weight). After a failure the
    /// log stays stopped.
    pub fn push(&mut self, frame: Frame) {
        if self.error.is_some() {
            return;
        }
        if let Err(e) = self.write(frame) {
            self.fail(e);
        }
    }

    /// The route is over: the frames file takes its final name.
    pub fn finish(&mut self) {
        if let Err(e) = self.close() {
            self.fail(e);
        }
    }

    fn write(&mut self, mut frame: Frame) -> Result<(), String> {
        let here = frame.world.ego.pose.position();
        let reach = self.sensing.rig.camera.far_m + 10.0;
        let scene = &self.sensing.scene;
        frame.world.lights.retain(|tls, _| {
            scene.heads.iter().any(|h| {
                let c = scene.solids[h.solid].center;
                &h.tls == tls && (Point2::new(c[0], c[1]) - here).norm() <= reach
            })
        });
        frame.digest = format!("{:016x}", render_frame(&self.sensing, &frame).digest());
        if self.out.is_none() {
            if let Some(dir) = self.tmp.parent() {
                std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            }
            let f = std::fs::File::create(&self.tmp)
                .map_err(|e| format!("{}: {e}", self.tmp.display()))?;
            self.out = Some(GzEncoder::new(
                BufWriter::new(f),
                flate2::Compression::default(),
            ));
        }
        let line =
            serde_json::to_string(&frame).map_err(|e| format!("frame {}: {e}", frame.tick))?;
        if let Some(out) = &mut self.out {
            writeln!(out, "{line}").map_err(|e| format!("{}: {e}", self.tmp.display()))?;
        }
        self.frames += 1;
        Ok(())
    }

    fn close(&mut self) -> Result<(), String> {
        if let Some(out) = self.out.take() {
            let w = out
                .finish()
                .map_err(|e| format!("{}: {e}", self.tmp.display()))?;
            w.into_inner()
                .map_err(|e| format!("{}: {e}", self.tmp.display()))?
                .sync_all()
                .map_err(|e| format!("{}: {e}", self.tmp.display()))?;
            std::fs::rename(&self.tmp, &self.path)
                .map_err(|e| format!("{}: {e}", self.path.display()))?;
        }
        Ok(())
    }
}

/// Read one frames file.
pub fn read_frames(path: &Path) -> Result<Vec<Frame>, DatasetError> {
    let f = std::fs::File::open(path).map_err(io(path))?;
    let mut out = Vec::new();
    for (i, line) in BufReader::new(GzDecoder::new(f)).lines().enumerate() {
        let line = line.map_err(io(path))?;
        if line.trim().is_empty() {
            continue;
        }
        out.push(
            serde_json::from_str(&line).map_err(|source| DatasetError::Frame {
                path: path.display().to_string(),
                line: i + 1,
                source,
            })?,
        );
    }
    Ok(out)
}

/// An opened dataset folder.
#[derive(Clone, Debug)]
pub struct Dataset {
    pub dir: PathBuf,
    pub index: DatasetIndex,
}

impl Dataset {
    /// Read `dir/index.json`.
    pub fn open(dir: &Path) -> Result<Dataset, DatasetError> {
        let path = dir.join("index.json");
        let text = std::fs::read_to_string(&path).map_err(io(&path))?;
        let index: DatasetIndex =
            serde_json::from_str(&text).map_err(|source| DatasetError::Index {
                path: path.display().to_string(),
                source,
            })?;
        if index.format != FORMAT {
            return Err(DatasetError::Format {
                path: path.display().to_string(),
                found: index.format,
            });
        }
        Ok(Dataset {
            dir: dir.to_path_buf(),
            index,
        })
    }

    /// Frames in all routes.
    pub fn len(&self) -> usize {
        self.index.routes.iter().map(|r| r.frames).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The frames of route entry `i`: as many as the index promises, or an error
    /// naming the file (a truncated or replaced file must not train or count
    /// silently).
    pub fn route_frames(&self, i: usize) -> Result<Vec<Frame>, DatasetError> {
        let entry = &self.index.routes[i];
        let path = self.dir.join(&entry.file);
        if entry.frames == 0 && !path.exists() {
            return Ok(Vec::new());
        }
        let frames = read_frames(&path)?;
        if frames.len() != entry.frames {
            return Err(DatasetError::FrameCount {
                path: path.display().to_string(),
                found: frames.len(),
                promised: entry.frames,
            });
        }
        Ok(frames)
    }

    /// Frame `k` counting through the routes in index order, with its route entry.
    pub fn frame(&self, k: usize) -> Result<(usize, Frame), DatasetError> {
        let mut left = k;
        for (i, r) in self.index.routes.iter().enumerate() {
            if left < r.frames {
                let mut frames = self.route_frames(i)?;
                if left < frames.len() {
                    return Ok((i, frames.swap_remove(left)));
                }
                break;
            }
            left -= r.frames;
        }
        Err(DatasetError::NoFrame {
            frame: k,
            frames: self.len(),
        })
    }

    /// The net of route entry `i`, resolved against the project root.
    pub fn net_path(&self, i: usize) -> PathBuf {
        crate::provision::project_root().join(&self.index.routes[i].net)
    }

    /// Build the sensing (scene and rig) the frames of route entry `i` were rendered with.
    pub fn sensing(&self, i: usize) -> Result<Sensing, DatasetError> {
        let net = Net::from_file(self.net_path(i))?;
        Ok(Sensing::new(
            &net,
            &self.index.scene,
            self.index.rig.clone(),
        ))
    }

    /// Write `index.json` atomically.
    pub fn write_index(dir: &Path, index: &DatasetIndex) -> Result<(), DatasetError> {
        let path = dir.join("index.json");
        let tmp = dir.join(".index.json.tmp");
        let text = serde_json::to_string_pretty(index).map_err(|source| DatasetError::Index {
            path: path.display().to_string(),
            source,
        })?;
        std::fs::write(&tmp, text + "\n")
            .and_then(|_| std::fs::rename(&tmp, &path))
            .map_err(io(&path))
    }
}

/// What `tat-sumo dataset stats` prints.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Stats {
    pub frames: usize,
    pub routes: usize,
    /// Frames per town.
    pub towns: std::collections::BTreeMap<String, usize>,
    /// Frames per command.
    pub commands: std::collections::BTreeMap<String, usize>,
    /// Routes per status.
    pub statuses: std::collections::BTreeMap<String, usize>,
    /// Ego speed, m/s: mean and the 10th, 50th and 90th percentiles.
    pub speed_mean: f64,
    pub speed_p10: f64,
    pub speed_p50: f64,
    pub speed_p90: f64,
    /// Share of frames with the brake on.
    pub braking: f64,
    /// Actors per frame, mean.
    pub actors_mean: f64,
}

impl Stats {
    /// Read every frame of `ds` and count.
    pub fn of(ds: &Dataset) -> Result<Stats, DatasetError> {
        let mut s = Stats {
            routes: ds.index.routes.len(),
            ..Stats::default()
        };
        let mut speeds = Vec::new();
        let (mut brakes, mut actors) = (0usize, 0usize);
        for (i, r) in ds.index.routes.iter().enumerate() {
            *s.statuses.entry(r.status.clone()).or_default() += 1;
            let frames = ds.route_frames(i)?;
            *s.towns.entry(r.town.clone()).or_default() += frames.len();
            for f in &frames {
                let cmd = serde_json::to_value(f.command)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_default();
                *s.commands.entry(cmd).or_default() += 1;
                speeds.push(f.world.ego.speed);
                brakes += usize::from(f.control.brake);
                actors += f.world.actors.len();
            }
        }
        s.frames = speeds.len();
        if !speeds.is_empty() {
            let n = speeds.len() as f64;
            s.speed_mean = speeds.iter().sum::<f64>() / n;
            speeds.sort_by(f64::total_cmp);
            let pct = |p: f64| speeds[((p * (n - 1.0)).round() as usize).min(speeds.len() - 1)];
            (s.speed_p10, s.speed_p50, s.speed_p90) = (pct(0.1), pct(0.5), pct(0.9));
            s.braking = brakes as f64 / n;
            s.actors_mean = actors as f64 / n;
        }
        Ok(s)
    }
}
