//! The world at one tick, as tat-sumo sees it: the ego, every other actor as a box,
//! and the traffic lights' states. Built by `sim` from SUMO's subscription results;
//! read by the criteria, the sensors and privileged agents.
//!
//! Frame: the net's (metres, ENU). Poses are box **centres** with ENU yaws
//! (SUMO's front-bumper positions and navigation headings are converted when the
//! snapshot is built, with [`Pose2::from_sumo_front`]).

use crate::geom::{Point2, Pose2, Vector2};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// What kind of road user an actor is (leaderboard collision classes follow it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ActorKind {
    Vehicle,
    Bicycle,
    Pedestrian,
}

/// A road user other than the ego.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Actor {
    /// SUMO id.
    pub id: String,
    pub kind: ActorKind,
    /// SUMO type id.
    pub type_id: String,
    /// Box centre and heading.
    pub pose: Pose2,
    /// Speed along the heading, m/s.
    pub speed: f64,
    /// Box length (along the heading), width, height, metres.
    pub length: f64,
    pub width: f64,
    pub height: f64,
}

impl Actor {
    /// The box's corners, counter-clockwise from front-left.
    pub fn corners(&self) -> [Point2; 4] {
        box_corners(&self.pose, self.length, self.width)
    }
}

/// The ego vehicle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ego {
    pub pose: Pose2,
    /// Speed along the heading, m/s.
    pub speed: f64,
    pub length: f64,
    pub width: f64,
    pub height: f64,
}

impl Ego {
    pub fn corners(&self) -> [Point2; 4] {
        box_corners(&self.pose, self.length, self.width)
    }
}

/// One tick's snapshot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct World {
    /// Simulation time, seconds.
    pub time: f64,
    pub ego: Ego,
    /// Other actors, sorted by id.
    pub actors: Vec<Actor>,
    /// Traffic-light id → SUMO state string (one char per link index, `rygGsuoO`).
    pub lights: BTreeMap<String, String>,
}

impl World {
    /// The state character of link `index` of light `tls`, if known.
    pub fn link_state(&self, tls: &str, index: u32) -> Option<char> {
        self.lights.get(tls)?.chars().nth(index as usize)
    }
}

/// Corners of a box of `length` × `width` centred on `pose`, counter-clockwise from
/// front-left.
pub fn box_corners(pose: &Pose2, length: f64, width: f64) -> [Point2; 4] {
    let f = pose.forward() * (length / 2.0);
    let l = Vector2::new(-pose.forward().y, pose.forward().x) * (width / 2.0);
    let c = pose.position();
    [c + f + l, c - f + l, c - f - l, c + f - l]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_of_a_north_facing_box() {
        let c = box_corners(&Pose2::new(0.0, 0.0, std::f64::consts::FRAC_PI_2), 4.0, 2.0);
        let want = [(-1.0, 2.0), (-1.0, -2.0), (1.0, -2.0), (1.0, 2.0)];
        for (p, (x, y)) in c.iter().zip(want) {
            assert!((p.x - x).abs() < 1e-12 && (p.y - y).abs() < 1e-12, "{p:?}");
        }
    }
}
