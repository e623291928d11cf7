//! The world at one tick, as tat-sumo sees it: the ego, every other actor as a box,
//! and the traffic lights' states. Built by `sim` from SUMO's subscription results;
//! read by the criteria, the sensors and privileged agents.
//!
//! Frame: the net's (metres, ENU). Poses are box **centres** with ENU yaws
//! (SUMO's front-bumper positions and navigation headings are converted when the
//! snapshot is built, with [`Pose2::from_sumo_front`]).

use crate::geom::{Point2, Pose2, Vector2};
use crate::units::Seconds;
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

/// The state of one link (a lane-to-lane connection through a junction), in SUMO's
/// alphabet: what a traffic light shows for it (one character per link index of the
/// light's state string) or, for an unsignalised link, the right of way the net gives
/// it (a `<connection>`'s `state`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LinkState {
    /// `G`: green, priority.
    GreenMajor,
    /// `g`: green, yielding to priority streams (e.g. a left turn across oncoming).
    GreenMinor,
    /// `r`
    Red,
    /// `u`: red-yellow (about to turn green).
    RedYellow,
    /// `Y`
    YellowMajor,
    /// `y`
    YellowMinor,
    /// `o`: off, blinking (yield).
    OffBlinking,
    /// `O`: off, no signal (priority to the right applies).
    OffNoSignal,
    /// `M`: a priority link.
    Major,
    /// `m`: a link that yields.
    Minor,
    /// `=`: all links equal (right before left).
    Equal,
    /// `s`: stop, then go (a stop sign).
    Stop,
    /// `w`: all-way stop.
    AllwayStop,
    /// `Z`: zipper merge.
    Zipper,
    /// `-`: a dead end.
    DeadEnd,
}

impl LinkState {
    /// The state SUMO writes as `c`; `None` for a character outside its alphabet.
    pub fn from_char(c: char) -> Option<LinkState> {
        Some(match c {
            'G' => LinkState::GreenMajor,
            'g' => LinkState::GreenMinor,
            'r' => LinkState::Red,
            'u' => LinkState::RedYellow,
            'Y' => LinkState::YellowMajor,
            'y' => LinkState::YellowMinor,
            'o' => LinkState::OffBlinking,
            'O' => LinkState::OffNoSignal,
            'M' => LinkState::Major,
            'm' => LinkState::Minor,
            '=' => LinkState::Equal,
            's' => LinkState::Stop,
            'w' => LinkState::AllwayStop,
            'Z' => LinkState::Zipper,
            '-' => LinkState::DeadEnd,
            _ => return None,
        })
    }

    /// The character SUMO writes for it.
    pub fn as_char(self) -> char {
        match self {
            LinkState::GreenMajor => 'G',
            LinkState::GreenMinor => 'g',
            LinkState::Red => 'r',
            LinkState::RedYellow => 'u',
            LinkState::YellowMajor => 'Y',
            LinkState::YellowMinor => 'y',
            LinkState::OffBlinking => 'o',
            LinkState::OffNoSignal => 'O',
            LinkState::Major => 'M',
            LinkState::Minor => 'm',
            LinkState::Equal => '=',
            LinkState::Stop => 's',
            LinkState::AllwayStop => 'w',
            LinkState::Zipper => 'Z',
            LinkState::DeadEnd => '-',
        }
    }

    /// Every state, in SUMO's order.
    pub const ALL: [LinkState; 15] = [
        LinkState::GreenMajor,
        LinkState::GreenMinor,
        LinkState::Red,
        LinkState::RedYellow,
        LinkState::YellowMajor,
        LinkState::YellowMinor,
        LinkState::OffBlinking,
        LinkState::OffNoSignal,
        LinkState::Major,
        LinkState::Minor,
        LinkState::Equal,
        LinkState::Stop,
        LinkState::AllwayStop,
        LinkState::Zipper,
        LinkState::DeadEnd,
    ];

    /// A stop sign: stop, or all-way stop.
    pub fn is_stop_sign(self) -> bool {
        matches!(self, LinkState::Stop | LinkState::AllwayStop)
    }
}

/// One tick's snapshot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct World {
    /// Simulation time.
    pub time: Seconds,
    pub ego: Ego,
    /// Other actors, sorted by id.
    pub actors: Vec<Actor>,
    /// Traffic-light id → SUMO state string (one char per link index, `rygGsuoO`).
    pub lights: BTreeMap<String, String>,
}

impl World {
    /// The state of link `index` of light `tls`, if known.
    pub fn link_state(&self, tls: &str, index: u32) -> Option<LinkState> {
        LinkState::from_char(self.lights.get(tls)?.chars().nth(index as usize)?)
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
    fn link_states_round_trip_through_sumo_characters() {
        for s in LinkState::ALL {
            assert_eq!(LinkState::from_char(s.as_char()), Some(s));
        }
        assert_eq!(LinkState::from_char('x'), None);
        let mut w = World {
            time: Seconds(0.0),
            ego: Ego {
                pose: Pose2::new(0.0, 0.0, 0.0),
                speed: 0.0,
                length: 4.0,
                width: 2.0,
                height: 1.5,
            },
            actors: Vec::new(),
            lights: BTreeMap::new(),
        };
        w.lights.insert("J1".into(), "GrS".into());
        assert_eq!(w.link_state("J1", 0), Some(LinkState::GreenMajor));
        assert_eq!(w.link_state("J1", 1), Some(LinkState::Red));
        assert_eq!(w.link_state("J1", 2), None, "S is not SUMO's");
        assert_eq!(w.link_state("J1", 3), None);
        assert_eq!(w.link_state("J2", 0), None);
    }

    #[test]
    fn corners_of_a_north_facing_box() {
        let c = box_corners(&Pose2::new(0.0, 0.0, std::f64::consts::FRAC_PI_2), 4.0, 2.0);
        let want = [(-1.0, 2.0), (-1.0, -2.0), (1.0, -2.0), (1.0, 2.0)];
        for (p, (x, y)) in c.iter().zip(want) {
            assert!((p.x - x).abs() < 1e-12 && (p.y - y).abs() < 1e-12, "{p:?}");
        }
    }
}
