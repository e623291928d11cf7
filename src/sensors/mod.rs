//! Sensors: what a neural agent sees, synthesised from the net and the tick's world.
//!
//! - [`scene`]: the static 3-D scene built once per net — the classified
//!   [`ground`](mod@ground) (road, markings, raised sidewalks with curbs, terrain)
//!   and upright [`cuboid`]s (buildings filling the blocks, poles, signal heads and
//!   stop signs at controlled stop lines).
//! - [`lidar`]: the leaderboard's ray-cast LiDAR (64 channels, +10° to −30°, 85 m)
//!   against the scene and the actors' boxes; [`bev`]: its 2 × 256 × 256 histogram.
//! - [`camera`]: a pinhole front camera (z-buffered triangle rasteriser, RGB, depth
//!   and semantic images from one raster).
//!
//! Every output is a pure function of (scene, world, rig, seed): the same inputs give
//! the same bytes, which is what lets a dataset store worlds and re-render sensors.
//!
//! Frames: the scene and the world are in the net's frame (metres, ENU, z up, ground
//! at z = 0). Sensor mounts and outputs are in the **ego frame** (x forward, y left,
//! z up, origin at the ego's centre on the ground) or, for LiDAR points, the sensor's
//! own frame (the ego frame shifted to the mount).

pub mod bev;
pub mod camera;
pub mod cuboid;
pub mod ground;
pub mod lidar;
pub mod scene;

pub use crate::numeric::Fnv1a;
pub use bev::{Bev, BevConfig};
pub use camera::{CameraConfig, CameraFrame};
pub use cuboid::Cuboid;
pub use ground::GroundMap;
pub use lidar::{LidarConfig, PointCloud, Sweep};
pub use scene::{Scene, SceneConfig};

use crate::world::World;
use serde::{Deserialize, Serialize};

/// What an agent needs synthesised for it each tick.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Sensors {
    /// Sees the whole [`World`] (actors, light states) and the dense route.
    pub privileged: bool,
    /// The LiDAR BEV histogram.
    pub lidar: bool,
    /// The front RGB camera.
    pub camera: bool,
}

impl Sensors {
    /// Both what `self` and `other` ask for.
    pub fn union(self, other: Sensors) -> Sensors {
        Sensors {
            privileged: self.privileged || other.privileged,
            lidar: self.lidar || other.lidar,
            camera: self.camera || other.camera,
        }
    }

    /// Whether any synthesised sensor (LiDAR or camera) is asked for.
    pub fn any_rendered(self) -> bool {
        self.lidar || self.camera
    }
}

/// An RGB colour.
pub type Rgb = [u8; 3];

/// Semantic class of a surface or solid (the semantic image's values).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[repr(u8)]
pub enum Class {
    Sky = 0,
    Terrain = 1,
    Road = 2,
    Marking = 3,
    Sidewalk = 4,
    Curb = 5,
    Building = 6,
    Pole = 7,
    SignalHead = 8,
    TrafficSign = 9,
    Vehicle = 10,
    Bicycle = 11,
    Pedestrian = 12,
}

impl Class {
    pub const ALL: [Class; 13] = [
        Class::Sky,
        Class::Terrain,
        Class::Road,
        Class::Marking,
        Class::Sidewalk,
        Class::Curb,
        Class::Building,
        Class::Pole,
        Class::SignalHead,
        Class::TrafficSign,
        Class::Vehicle,
        Class::Bicycle,
        Class::Pedestrian,
    ];

    /// The class with this value; terrain for unknown values.
    pub fn from_u8(v: u8) -> Class {
        Class::ALL
            .get(v as usize)
            .copied()
            .unwrap_or(Class::Terrain)
    }

    /// The colour a surface of this class has in the camera (actors vary theirs).
    pub fn color(self) -> Rgb {
        match self {
            Class::Sky => [135, 180, 235],
            Class::Terrain => [96, 130, 72],
            Class::Road => [72, 72, 76],
            Class::Marking => [230, 230, 220],
            Class::Sidewalk => [160, 156, 150],
            Class::Curb => [190, 188, 180],
            Class::Building => [170, 140, 120],
            Class::Pole => [90, 90, 95],
            Class::SignalHead => [30, 30, 30],
            Class::TrafficSign => [200, 30, 30],
            Class::Vehicle => [40, 80, 160],
            Class::Bicycle => [200, 160, 40],
            Class::Pedestrian => [220, 120, 60],
        }
    }
}

/// The file beside a model's weights naming the rig it was trained with.
pub const RIG_FILE: &str = "rig.json";

/// The whole sensor rig (Transfuser's `sensors()`): one config object per sensor, with
/// the paper's values as defaults.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensorRig {
    pub lidar: LidarConfig,
    pub bev: BevConfig,
    pub camera: CameraConfig,
    /// Where the scene these sensors see hangs its signal heads (the scene is built
    /// with it: [`Sensing::new`]). Rigs written before it read as `near`.
    pub signal_heads: scene::SignalHeads,
}

/// What the sensors need that does not change from tick to tick: a net's scene and
/// the rig. Built once per net and shared by every episode on it.
#[derive(Debug)]
pub struct Sensing {
    pub scene: Scene,
    pub rig: SensorRig,
}

impl Sensing {
    /// Build the scene of `net`.
    pub fn new(net: &crate::net::Net, scene: &SceneConfig, rig: SensorRig) -> Sensing {
        Sensing {
            scene: Scene::build_with(net, scene, rig.signal_heads),
            rig,
        }
    }

    /// [`observe`] with this scene and rig.
    pub fn observe(&self, world: &World, want: Sensors, seed: u64) -> Observation {
        observe(&self.scene, world, &self.rig, want, seed)
    }
}

/// One tick's synthesised sensor data.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Observation {
    pub bev: Option<Bev>,
    pub camera: Option<CameraFrame>,
}

impl Observation {
    /// A 64-bit FNV-1a digest of the tensors' bytes (BEV f32s, camera RGB), to check
    /// that a re-rendered frame is the same as the recorded one.
    pub fn digest(&self) -> u64 {
        let mut h = Fnv1a::new();
        if let Some(b) = &self.bev {
            for v in &b.data {
                h.write(&v.to_le_bytes());
            }
        }
        if let Some(c) = &self.camera {
            h.write(&c.rgb);
        }
        h.finish()
    }
}

/// Synthesise what `want` asks for. `seed` drives the LiDAR's optional noise (mix in
/// the tick so frames differ).
pub fn observe(
    scene: &Scene,
    world: &World,
    rig: &SensorRig,
    want: Sensors,
    seed: u64,
) -> Observation {
    let bev = want.lidar.then(|| {
        let cloud = lidar::cast(scene, world, &rig.lidar, rig.lidar.sweep, seed);
        Bev::from_points(&cloud, &rig.bev)
    });
    let camera = want
        .camera
        .then(|| camera::render(scene, world, &rig.camera));
    Observation { bev, camera }
}
