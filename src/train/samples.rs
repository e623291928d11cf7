//! Training samples from logged frames: the sensors rendered on the fly at the
//! model's input size, the target point, and the ground-truth waypoints — the ego's
//! own positions 0.5, 1.0, 1.5 and 2.0 s later (the next four logged frames), in the
//! frame's ego frame, as Transfuser trains.
//!
//! Augmentation moves the ego before rendering (a seeded turn about its centre and a
//! sideways shift); the target and the waypoints are re-expressed in the moved ego's
//! frame, so the sample stays true to what the expert did.
//!
//! The rig is the dataset's, scaled to the model's input: the camera keeps its field
//! of view (focal length scaled with the image), the BEV keeps its 32 m × 32 m
//! (pixels per metre scaled). Frames: ego frame x forward, y left, metres.

use crate::dataset::{Dataset, DatasetError, Frame, WaypointTargets, FRAME_SENSORS};
use crate::geom::{Point2, Pose2};
use crate::scenario::route_planner::RoadOption;
use crate::sensors::{Sensing, SensorRig};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;

/// Waypoints predicted (Z).
pub const WAYPOINTS: usize = 4;

/// How samples are made.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SampleConfig {
    /// Camera image side, pixels.
    pub image_px: u32,
    /// BEV side, pixels (covering the rig's 32 m × 32 m).
    pub bev_px: u32,
    /// Share of training samples that are moved before rendering.
    pub augment_prob: f64,
    /// Largest turn and sideways shift of a moved sample, degrees and metres.
    pub augment_max_rotation_deg: f64,
    pub augment_max_shift_m: f64,
    /// Routes whose hash falls in this share go to validation.
    pub validation_share: f64,
    /// Of each run of consecutive standstill frames (the ego standing and the
    /// expert's plan standing too: waiting at a light, in a queue, at the route's
    /// end), keep every this-many-th (1: all). Such runs are the same picture over and
    /// over and outweigh the moments that matter, the stops and the starts.
    #[serde(default = "every_one")]
    pub standstill_every: usize,
    /// Render the samples with the signal heads hung this way instead of as the
    /// datasets' rig had them (the frames keep every light's state within the
    /// camera's reach, so any placement can be rendered); the model's rig says so.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub signal_heads: Option<crate::sensors::scene::SignalHeads>,
}

fn every_one() -> usize {
    1
}

/// Whether the expert's plan logged with a frame stands: the speed its first two
/// waypoints ask of the waypoint controller is one it brakes on.
fn plan_stands(f: &Frame) -> bool {
    let c = crate::control::ControllerConfig::default();
    let planned = match f.waypoints.as_slice() {
        [a, b, ..] => (b - a).norm() * c.waypoint_rate_hz,
        _ => 0.0,
    };
    planned < c.brake_speed
}

/// Whether a frame is a standstill: the ego stands and the expert's plan too.
fn is_standstill(f: &Frame) -> bool {
    f.world.ego.speed < 0.1 && plan_stands(f)
}

/// Which of a route's frames to keep: of each run of consecutive standstills the
/// first and then every `every`-th; every other frame.
fn standstill_kept(frames: &[Frame], every: usize) -> Vec<bool> {
    let mut run = 0usize;
    frames
        .iter()
        .map(|f| {
            run = if is_standstill(f) { run + 1 } else { 0 };
            run == 0 || (run - 1).is_multiple_of(every.max(1))
        })
        .collect()
}

impl Default for SampleConfig {
    fn default() -> Self {
        SampleConfig {
            image_px: 256,
            bev_px: 256,
            augment_prob: 0.5,
            augment_max_rotation_deg: 10.0,
            augment_max_shift_m: 1.0,
            validation_share: 0.1,
            standstill_every: 1,
            signal_heads: None,
        }
    }
}

/// One sample, in the model's layouts.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// 3 × H × W RGB in [0, 1] (the model normalises with ImageNet's statistics).
    pub image: Vec<f32>,
    /// 2 × H × W histogram.
    pub bev: Vec<f32>,
    /// Ego frame, metres.
    pub target: [f32; 2],
    pub waypoints: [[f32; 2]; WAYPOINTS],
    pub command: RoadOption,
    /// m/s (CILRS's input; TAT has none).
    pub speed: f32,
    /// The expert's control as CILRS predicts it: CARLA's steer (positive right),
    /// throttle, brake (0 or 1).
    pub control: [f32; 3],
    /// The driving-state heads' labels; `None` for frames logged before the expert's
    /// labels were.
    pub state: Option<StateLabels>,
}

/// A light this close ahead (metres to its stop point along the route) that tells
/// the expert to stop is the light head's "stop": near enough that the camera shows
/// its head as more than a pixel or two at 128 px, and past the ~5 m the expert
/// needs to stop from its cruise speed.
pub const LIGHT_LABEL_RANGE_M: f64 = 25.0;

/// The driving-state labels of a sample, from the expert's privileged ones.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateLabels {
    /// The speed the expert aims at, m/s: its target speed, or 0 when its own plan
    /// stops (the waypoint controller brakes on it).
    pub speed: f32,
    /// A red or yellow light within [`LIGHT_LABEL_RANGE_M`] tells it to stop.
    pub light_stop: bool,
}

impl StateLabels {
    /// The labels of a logged frame, if it has the expert's.
    pub fn of(frame: &Frame) -> Option<StateLabels> {
        let e = frame.expert.as_ref()?;
        let speed = if plan_stands(frame) {
            0.0
        } else {
            e.target_speed
        };
        Some(StateLabels {
            speed: speed as f32,
            light_stop: e.light_stop_m.is_some_and(|d| d <= LIGHT_LABEL_RANGE_M),
        })
    }

    /// The index of the class (of ascending `classes`, m/s) nearest to the speed.
    pub fn speed_class(&self, classes: &[f64]) -> usize {
        let v = f64::from(self.speed);
        (0..classes.len())
            .min_by(|&a, &b| (classes[a] - v).abs().total_cmp(&(classes[b] - v).abs()))
            .unwrap_or(0)
    }
}

/// Which part of the data.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split {
    Train,
    Validation,
}

/// A usable frame: one with four later frames of the same route 0.5 s apart (the
/// driven path), or with the expert's four planned waypoints (DAgger data); `future`
/// holds those positions in the net's frame.
#[derive(Clone, Debug)]
struct Item {
    frame: Frame,
    future: [Point2; WAYPOINTS],
    net: String,
}

/// Frames of one or more datasets, split by route, rendered on demand.
pub struct SampleSet {
    items: Vec<Item>,
    sensing: BTreeMap<String, Arc<Sensing>>,
    rig: SensorRig,
    cfg: SampleConfig,
}

/// The dataset rig scaled to the model's input sizes.
pub fn scaled_rig(rig: &SensorRig, cfg: &SampleConfig) -> SensorRig {
    let mut r = rig.clone();
    r.camera = rig.camera.at_width(cfg.image_px);
    if let Some(h) = cfg.signal_heads {
        r.signal_heads = h;
    }
    let (rows, _) = rig.bev.shape();
    r.bev.pixels_per_meter = rig.bev.pixels_per_meter * cfg.bev_px as f64 / rows.max(1) as f64;
    r
}

/// Whether a route goes to validation: a stable hash of its file's name (not its
/// folder, so the split is the same wherever the data lies) and its id.
fn is_validation(routes_file: &str, route_id: &str, share: f64) -> bool {
    let name = std::path::Path::new(routes_file)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let h = crate::numeric::Fnv1a::of(&format!("{name}#{route_id}"));
    ((h % 10_000) as f64) < share * 10_000.0
}

impl SampleSet {
    /// The `split` of the frames in `dirs` (all datasets must share one rig).
    pub fn open(
        dirs: &[PathBuf],
        split: Split,
        cfg: &SampleConfig,
    ) -> Result<SampleSet, DatasetError> {
        let mut items = Vec::new();
        let mut sensing = BTreeMap::new();
        let mut rig = None;
        for dir in dirs {
            let ds = Dataset::open(dir)?;
            let this_rig = scaled_rig(&ds.index.rig, cfg);
            if rig.is_none() {
                rig = Some(this_rig.clone());
            }
            for (i, r) in ds.index.routes.iter().enumerate() {
                let val = is_validation(&r.routes_file, &r.route_id, cfg.validation_share);
                if val != (split == Split::Validation) {
                    continue;
                }
                let key = format!("{}#{}", dir.display(), r.net);
                if !sensing.contains_key(&key) {
                    let net = crate::net::Net::from_file(ds.net_path(i))?;
                    sensing.insert(
                        key.clone(),
                        Arc::new(Sensing::new(&net, &ds.index.scene, this_rig.clone())),
                    );
                }
                let frames = ds.route_frames(i)?;
                let step = ds.index.frame_every_ticks;
                if ds.index.waypoint_targets == WaypointTargets::ExpertPlan {
                    for f in frames.iter().filter(|f| f.waypoints.len() == WAYPOINTS) {
                        let pose = f.world.ego.pose;
                        let mut future = [Point2::origin(); WAYPOINTS];
                        for (w, p) in future.iter_mut().zip(&f.waypoints) {
                            *w = pose.ego_to_world(*p);
                        }
                        items.push(Item {
                            frame: f.clone(),
                            future,
                            net: key.clone(),
                        });
                    }
                    continue;
                }
                let keep = standstill_kept(&frames, cfg.standstill_every);
                for (k, f) in frames.iter().enumerate() {
                    if !keep[k] {
                        continue;
                    }
                    let later = &frames[k + 1..frames.len().min(k + 1 + WAYPOINTS)];
                    if later.len() < WAYPOINTS
                        || later
                            .iter()
                            .enumerate()
                            .any(|(j, g)| g.tick != f.tick + step * (j as u64 + 1))
                    {
                        continue;
                    }
                    let mut future = [Point2::origin(); WAYPOINTS];
                    for (j, g) in later.iter().enumerate() {
                        future[j] = g.world.ego.pose.position();
                    }
                    items.push(Item {
                        frame: f.clone(),
                        future,
                        net: key.clone(),
                    });
                }
            }
        }
        Ok(SampleSet {
            items,
            sensing,
            rig: rig.unwrap_or_default(),
            cfg: cfg.clone(),
        })
    }

    pub fn len(&self) -> usize {
        self.items.len()
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The rig samples are rendered with.
    pub fn rig(&self) -> &SensorRig {
        &self.rig
    }

    /// Sample `i`; `augment_seed` moves the ego (seeded) when `Some`.
    pub fn sample(&self, i: usize, augment_seed: Option<u64>) -> Sample {
        let item = &self.items[i % self.items.len().max(1)];
        let f = &item.frame;
        let original = f.world.ego.pose;
        let mut pose = original;
        if let Some(seed) = augment_seed {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            if rng.gen_bool(self.cfg.augment_prob.clamp(0.0, 1.0)) {
                let rot = self.cfg.augment_max_rotation_deg.to_radians();
                let shift = self.cfg.augment_max_shift_m;
                let dyaw = if rot > 0.0 {
                    rng.gen_range(-rot..=rot)
                } else {
                    0.0
                };
                let dy = if shift > 0.0 {
                    rng.gen_range(-shift..=shift)
                } else {
                    0.0
                };
                let p = original.ego_to_world(Point2::new(0.0, dy));
                pose = Pose2::new(p.x, p.y, original.yaw + dyaw);
            }
        }
        let mut world = f.world.clone();
        world.ego.pose = pose;
        let sensing = &self.sensing[&item.net];
        let obs = sensing.observe(&world, FRAME_SENSORS, f.sensor_seed);
        let cam = obs.camera.expect("camera asked for");
        let n = (cam.width * cam.height) as usize;
        let mut image = vec![0f32; 3 * n];
        for (p, px) in cam.rgb.chunks_exact(3).enumerate() {
            for c in 0..3 {
                image[c * n + p] = px[c] as f32 / 255.0;
            }
        }
        let bev = obs.bev.expect("lidar asked for").data;
        let target_world = original.ego_to_world(f.target);
        let t = pose.world_to_ego(target_world);
        let mut waypoints = [[0f32; 2]; WAYPOINTS];
        for (w, p) in waypoints.iter_mut().zip(&item.future) {
            let e = pose.world_to_ego(*p);
            *w = [e.x as f32, e.y as f32];
        }
        Sample {
            image,
            bev,
            target: [t.x as f32, t.y as f32],
            waypoints,
            command: f.command,
            speed: f.world.ego.speed as f32,
            control: [
                -f.control.steer as f32,
                f.control.throttle as f32,
                f32::from(u8::from(f.control.brake)),
            ],
            state: StateLabels::of(f),
        }
    }

    /// How many samples lack the expert's labels (frames logged before them).
    pub fn unlabelled(&self) -> usize {
        self.items
            .iter()
            .filter(|i| i.frame.expert.is_none())
            .count()
    }

    /// Route id and tick of sample `i` (for reports).
    pub fn describe(&self, i: usize) -> (String, u64) {
        let f = &self.items[i].frame;
        (f.route_id.clone(), f.tick)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::{ExpertLabels, HazardKind};

    /// The model's rig: the camera at the model's size, the same view; the signal
    /// heads the datasets' unless the samples ask for others. A rig.json from before
    /// the field reads as near-side heads.
    #[test]
    fn the_models_rig_scales_the_camera_and_keeps_or_sets_the_signal_heads() {
        use crate::sensors::scene::SignalHeads;
        let data = SensorRig::default();
        let cfg = SampleConfig {
            image_px: 128,
            ..SampleConfig::default()
        };
        let r = scaled_rig(&data, &cfg);
        assert_eq!((r.camera.width, r.camera.height), (128, 128));
        assert!((r.camera.focal_px / data.camera.focal_px - 0.5).abs() < 1e-12);
        assert_eq!(r.signal_heads, SignalHeads::Near);
        let far = SampleConfig {
            signal_heads: Some(SignalHeads::NearAndFar),
            ..cfg
        };
        assert_eq!(
            scaled_rig(&data, &far).signal_heads,
            SignalHeads::NearAndFar
        );
        let mut v = serde_json::to_value(&data).unwrap();
        v.as_object_mut().unwrap().remove("signal_heads");
        let old: SensorRig = serde_json::from_value(v).unwrap();
        assert_eq!(old, data);
        let json = serde_json::to_value(scaled_rig(&data, &far)).unwrap();
        assert_eq!(json["signal_heads"], "near_and_far");
    }

    fn frame(spacing: f64, target_speed: f64, light_stop_m: Option<f64>) -> Frame {
        use crate::world::{Ego, World};
        let mut f = Frame {
            route_id: "0".into(),
            tick: 0,
            world: World {
                time: crate::units::Seconds(0.0),
                ego: Ego {
                    pose: Pose2::new(0.0, 0.0, 0.0),
                    speed: 0.0,
                    length: 4.5,
                    width: 2.0,
                    height: 1.5,
                },
                actors: Vec::new(),
                lights: BTreeMap::new(),
            },
            target: Point2::new(10.0, 0.0),
            command: RoadOption::LaneFollow,
            control: crate::control::Control::STOP,
            waypoints: Vec::new(),
            sensor_seed: 0,
            digest: String::new(),
            expert: None,
        };
        f.waypoints = (1..=4)
            .map(|k| Point2::new(spacing * k as f64, 0.0))
            .collect();
        f.expert = Some(ExpertLabels {
            target_speed,
            hazard: light_stop_m.map(|_| HazardKind::RedLight),
            light_stop_m,
        });
        f
    }

    #[test]
    fn labels_are_the_target_speed_unless_the_plan_stops_and_near_lights() {
        // 2 m apart at 2 Hz: the plan drives 4 m/s; the label is the target, 6.
        let l = StateLabels::of(&frame(2.0, 6.0, None)).unwrap();
        assert_eq!((l.speed, l.light_stop), (6.0, false));
        assert_eq!(l.speed_class(&[0.0, 2.0, 4.0, 6.0]), 3);
        // Waypoints bunched (0.1 m: 0.2 m/s, the controller brakes): 0.
        let l = StateLabels::of(&frame(0.1, 2.5, Some(3.0))).unwrap();
        assert_eq!((l.speed, l.light_stop), (0.0, true));
        assert_eq!(l.speed_class(&[0.0, 2.0, 4.0, 6.0]), 0);
        // A red light farther than the range is not the head's "stop".
        let far = StateLabels::of(&frame(2.0, 5.0, Some(LIGHT_LABEL_RANGE_M + 1.0))).unwrap();
        assert!(!far.light_stop);
        assert_eq!(
            far.speed_class(&[0.0, 2.0, 4.0, 6.0]),
            2,
            "5 m/s is as near 4 as 6: the tie goes to the slower class"
        );
        // Standstill runs thinned to every 3rd frame, moving frames all kept.
        let stand = frame(0.05, 0.0, Some(2.0));
        let go = frame(2.0, 6.0, None);
        let mut moving = go.clone();
        moving.world.ego.speed = 4.0;
        let mut waiting = stand.clone();
        waiting.world.ego.speed = 0.0;
        let frames = [
            vec![moving.clone(); 2],
            vec![waiting.clone(); 7],
            vec![moving.clone()],
            vec![waiting; 2],
        ]
        .concat();
        let kept = standstill_kept(&frames, 3);
        let want = [1, 1, 1, 0, 0, 1, 0, 0, 1, 1, 1, 0];
        assert_eq!(kept, want.map(|k| k == 1).to_vec());
        assert!(standstill_kept(&frames, 1).iter().all(|&k| k));
        // No labels logged: none.
        let mut old = frame(2.0, 6.0, None);
        old.expert = None;
        assert_eq!(StateLabels::of(&old), None);
    }
}
