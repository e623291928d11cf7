//! The seeded generator: events along a route where each kind fits
//! ([`place_events`]). Each kind says where it fits
//! ([`ScriptedEvent::candidate_along`](super::ScriptedEvent::candidate_along),
//! [`ScriptedEvent::candidate_at_junction`](super::ScriptedEvent::candidate_at_junction));
//! this file walks the route, asks them, and chooses among the candidates.
//!
//! Units: arc lengths along the dense route in metres; yaws in radians.

use super::place::{angle_diff, dense_index, junction_entries, JunctionEntry};
use super::{place, EventKind, Placement, ScenarioSpec, Side};
use crate::net::{EdgeFunction, Net};
use crate::scenario::PlannedRoute;
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

/// Distance from the trigger to the junction entry for generated junction events, m.
pub const JUNCTION_APPROACH_M: f64 = 40.0;

/// An event the generator may choose, with the stretch of route it takes up (arc
/// lengths, metres): no two chosen events' stretches overlap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Candidate {
    pub spec: ScenarioSpec,
    pub from: f64,
    pub to: f64,
}

/// The route the generator places events on, with the tests the kinds share.
#[derive(Clone, Copy)]
pub struct Site<'a> {
    pub net: &'a Net,
    pub route: &'a PlannedRoute,
}

impl Site<'_> {
    /// The route's length, metres.
    pub fn length(&self) -> f64 {
        self.route.length.0
    }

    /// Whether the route from `from` to `to` (arc lengths) stays within 10° of its
    /// heading at `from`, outside junctions, and (with `one_lane`) on one lane.
    pub fn straight(&self, from: f64, to: f64, one_lane: bool) -> bool {
        let (net, route) = (self.net, self.route);
        let (a, b) = (dense_index(route, from.max(0.0)), dense_index(route, to));
        let y0 = route.dense[a].yaw;
        let l0 = route.dense[a].lane;
        route.dense[a..=b].iter().all(|d| {
            angle_diff(d.yaw, y0).abs() < 10f64.to_radians()
                && net.lane_edge(d.lane).function == EdgeFunction::Normal
                && (!one_lane || d.lane == l0)
        })
    }

    /// Whether `spec` can be placed on the route.
    pub fn fits(&self, spec: &ScenarioSpec) -> bool {
        place(self.net, self.route, spec).is_ok()
    }

    /// A junction kind's candidate: `spec`, if it is placed at `entry`'s junction
    /// (not one further on), taking the route up to 20 m past the entry.
    pub fn at_junction(&self, spec: ScenarioSpec, entry: &JunctionEntry<'_>) -> Option<Candidate> {
        let ok = match place(self.net, self.route, &spec) {
            Ok(Placement::Approach { entry_s, .. }) => (entry_s - entry.s).abs() < 1e-9,
            _ => false,
        };
        ok.then_some(Candidate {
            spec,
            from: spec.trigger_s,
            to: entry.s + 20.0,
        })
    }

    /// A side drawn with even odds.
    pub fn draw_side(rng: &mut ChaCha8Rng) -> Side {
        if rand::Rng::gen_bool(rng, 0.5) {
            Side::Right
        } else {
            Side::Left
        }
    }
}

/// Choose events along `route` where each kind makes sense, seeded (ChaCha8): about
/// `density` events per kilometre of route (at least one when `density > 0` and any
/// fits), never two whose stretches overlap, kinds taken in turn. Each spec carries
/// its kind's default parameters, and the side of a runner or a walker is drawn.
///
/// Where each kind fits (pedestrians and leaders from 20 m on, so the ego is under
/// way): a pedestrian mid-block (≥ 12 m from the lane's ends) on a
/// straight (< 10° over ±15 m) normal edge with a sidewalk beside the ego's lane; a
/// red-light runner [`JUNCTION_APPROACH_M`] before a traffic-lit junction the route
/// crosses with a crossing approach on the drawn side; a hard-braking leader on a
/// straight stretch of ≥ 60 m on one lane; oncoming traffic before a junction where
/// the route turns left across an opposing approach.
///
/// The draws, in order: at every 5 m from 20 m, then at every junction entry, each
/// kind in [`EventKind::ALL`] order is asked (and draws what it draws); then each
/// kind's candidates are shuffled, then the order of the kinds.
pub fn place_events(net: &Net, route: &PlannedRoute, seed: u64, density: f64) -> Vec<ScenarioSpec> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let len = route.length.0;
    if density <= 0.0 || route.dense.len() < 2 {
        return Vec::new();
    }
    let want = ((len / 1000.0 * density).round() as usize).max(1);
    let site = Site { net, route };
    let mut cands: BTreeMap<EventKind, Vec<Candidate>> = BTreeMap::new();
    // Mid-block kinds: every 5 m, from 20 m on (the ego is under way).
    let mut s = 20.0;
    while s < len {
        for kind in EventKind::ALL {
            if let Some(c) = kind.script().candidate_along(&site, s, &mut rng) {
                cands.entry(kind).or_default().push(c);
            }
        }
        s += 5.0;
    }
    // Junction kinds: one candidate per junction entry.
    for e in junction_entries(net, route) {
        let t = e.s - JUNCTION_APPROACH_M;
        if t < 0.0 {
            continue;
        }
        for kind in EventKind::ALL {
            if let Some(c) = kind.script().candidate_at_junction(&site, &e, t, &mut rng) {
                cands.entry(kind).or_default().push(c);
            }
        }
    }
    for v in cands.values_mut() {
        v.shuffle(&mut rng);
    }
    let mut kinds: Vec<EventKind> = cands.keys().copied().collect();
    kinds.shuffle(&mut rng);
    let mut chosen: Vec<Candidate> = Vec::new();
    let mut progress = true;
    while chosen.len() < want && progress {
        progress = false;
        for k in &kinds {
            if chosen.len() >= want {
                break;
            }
            let list = cands.get_mut(k).expect("key from the map");
            while let Some(c) = list.pop() {
                if chosen.iter().all(|o| c.to < o.from || c.from > o.to) {
                    chosen.push(c);
                    progress = true;
                    break;
                }
            }
        }
    }
    let mut out: Vec<ScenarioSpec> = chosen.into_iter().map(|c| c.spec).collect();
    out.sort_by(|a, b| a.trigger_s.total_cmp(&b.trigger_s));
    out
}
