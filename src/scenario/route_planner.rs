//! The agent's view of its route: the sparse plan with CARLA road options, and
//! Transfuser's `RoutePlanner` that turns it into the target point each tick.
//!
//! - [`road_options`] labels every point of a [`PlannedRoute`]'s dense route with a
//!   [`RoadOption`], as CARLA's `GlobalRoutePlanner` labels its dense route.
//! - [`sparse_plan`] is the leaderboard's `downsample_route(route, 50)`: the plan an
//!   agent receives (TAT.md: "the route downsampled to ≤ 50 m gaps").
//! - [`RoutePlanner`] is Transfuser's `RoutePlanner(4.0, 50.0)`: it pops plan points
//!   as the ego reaches them and gives the next one as the target point.
//!
//! Frames and units: world (net) frame, metres, except [`RoutePlanner::run_step_ego`],
//! whose target is in the ego frame (x forward, y left). Transfuser runs its planner on
//! GPS converted to metres; tat-sumo has the net's coordinates and uses them directly.
//!
//! ```
//! use tat_sumo::scenario::route_planner::{PlanPoint, RoadOption, RoutePlanner};
//! use tat_sumo::geom::{Point2, Pose2};
//!
//! // Usually `sparse_plan(&planned_route, &net)`.
//! let plan = [0.0, 50.0, 100.0]
//!     .map(|x| PlanPoint { p: Point2::new(x, 0.0), command: RoadOption::LaneFollow })
//!     .to_vec();
//! let mut planner = RoutePlanner::transfuser(plan).expect("a non-empty plan");
//! // Each tick: the target point in the ego frame and the command.
//! let (target, command) = planner.run_step_ego(&Pose2::new(47.0, 0.0, 0.0));
//! assert_eq!(target, Point2::new(53.0, 0.0)); // 50 m was reached: 100 m is next
//! assert_eq!(command, RoadOption::LaneFollow);
//! ```

use crate::geom::{Point2, Pose2};
use crate::net::{Direction, EdgeFunction, LaneId, Net, VClass};
use crate::scenario::PlannedRoute;
use std::collections::VecDeque;

/// CARLA's `agents.navigation.local_planner.RoadOption`, with CARLA's numbering
/// (CILRS picks its command branch as `value − 1`).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
#[repr(i8)]
pub enum RoadOption {
    Void = -1,
    Left = 1,
    Right = 2,
    Straight = 3,
    LaneFollow = 4,
    ChangeLaneLeft = 5,
    ChangeLaneRight = 6,
}

impl RoadOption {
    /// CARLA's integer value.
    pub fn value(self) -> i8 {
        self as i8
    }

    /// The option with CARLA's integer value `v`.
    pub fn from_value(v: i8) -> Option<RoadOption> {
        Some(match v {
            -1 => RoadOption::Void,
            1 => RoadOption::Left,
            2 => RoadOption::Right,
            3 => RoadOption::Straight,
            4 => RoadOption::LaneFollow,
            5 => RoadOption::ChangeLaneLeft,
            6 => RoadOption::ChangeLaneRight,
            _ => return None,
        })
    }

    pub fn is_lane_change(self) -> bool {
        matches!(
            self,
            RoadOption::ChangeLaneLeft | RoadOption::ChangeLaneRight
        )
    }

    /// The option for driving through a junction along a connection of direction
    /// `dir`: SUMO's `l`/`L` are Left, `r`/`R` Right, `s` Straight; a turnaround is
    /// Left (`t`, right-hand traffic) or Right (`T`, left-hand traffic), the side it
    /// turns to; `invalid` (pedestrian links only) is LaneFollow.
    pub fn from_direction(dir: Direction) -> RoadOption {
        match dir {
            Direction::Straight => RoadOption::Straight,
            Direction::Left | Direction::PartLeft | Direction::Turn => RoadOption::Left,
            Direction::Right | Direction::PartRight | Direction::TurnLefthand => RoadOption::Right,
            Direction::Invalid => RoadOption::LaneFollow,
        }
    }
}

/// The largest gap the leaderboard leaves between plan points, metres
/// (`downsample_route(route, 50)` in `route_manipulation.py`; TAT.md).
pub const SPARSE_PLAN_GAP_M: f64 = 50.0;

/// One point of the sparse plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanPoint {
    /// World frame, metres.
    pub p: Point2,
    /// The road option of the dense point it was taken from.
    pub command: RoadOption,
}

/// The road option of every point of `route.dense` (same length):
/// - on a normal lane, LaneFollow, except the first point on a lane beside the
///   previous point's lane of the same edge, which is ChangeLaneLeft (higher lane
///   index: SUMO numbers lanes from the right) or ChangeLaneRight;
/// - on an internal lane, the option of its connection's `dir`
///   ([`RoadOption::from_direction`]) when the junction offers a choice there: the
///   approach edge leads to at least two different roads (turnarounds not counted),
///   or the connection is a turnaround. Otherwise the internal lane only continues
///   the road (a geometry node, a plain merge) and is LaneFollow, as a road joined
///   without an OpenDRIVE junction is in CARLA.
pub fn road_options(route: &PlannedRoute, net: &Net) -> Vec<RoadOption> {
    let turns = JunctionTurns::new(net);
    route
        .dense
        .iter()
        .enumerate()
        .map(|(i, d)| {
            let lane = net.lane(d.lane);
            if net.edge(lane.edge).function == EdgeFunction::Internal {
                return turns.option(d.lane);
            }
            match i.checked_sub(1).map(|j| net.lane(route.dense[j].lane)) {
                Some(prev) if prev.edge == lane.edge && prev.index != lane.index => {
                    if lane.index > prev.index {
                        RoadOption::ChangeLaneLeft
                    } else {
                        RoadOption::ChangeLaneRight
                    }
                }
                _ => RoadOption::LaneFollow,
            }
        })
        .collect()
}

/// The indices the leaderboard's `downsample_route(route, max_gap_m)` keeps, given
/// the dense points and their options (same length), exactly as it computes them:
/// the first point; every lane change; every change of option, except the return
/// to another option right after a lane change; a point once the distance summed
/// since the last kept point exceeds `max_gap_m`; and the last point.
///
/// As in the leaderboard, the step onto a kept point is not summed, so at 1 m
/// spacing consecutive kept points are up to `max_gap_m + 2` m apart (52 m).
pub fn downsample(points: &[Point2], options: &[RoadOption], max_gap_m: f64) -> Vec<usize> {
    debug_assert_eq!(points.len(), options.len());
    let n = points.len().min(options.len());
    let mut keep = Vec::new();
    let mut prev: Option<RoadOption> = None;
    let mut dist = 0.0;
    for i in 0..n {
        let cur = options[i];
        if cur.is_lane_change()
            || (prev != Some(cur) && !prev.is_some_and(RoadOption::is_lane_change))
            || dist > max_gap_m
            || i == n - 1
        {
            keep.push(i);
            dist = 0.0;
        } else {
            dist += (points[i] - points[i - 1]).norm();
        }
        prev = Some(cur);
    }
    keep
}

/// The sparse plan an agent receives for `route`: [`road_options`] downsampled with
/// [`downsample`] at [`SPARSE_PLAN_GAP_M`].
pub fn sparse_plan(route: &PlannedRoute, net: &Net) -> Vec<PlanPoint> {
    let options = road_options(route, net);
    let points: Vec<Point2> = route.dense.iter().map(|d| d.p).collect();
    downsample(&points, &options, SPARSE_PLAN_GAP_M)
        .into_iter()
        .map(|i| PlanPoint {
            p: points[i],
            command: options[i],
        })
        .collect()
}

/// Per internal lane: the road option of driving through it (see [`road_options`]).
struct JunctionTurns {
    /// Indexed by lane index; `None` for lanes no connection runs via.
    options: Vec<Option<RoadOption>>,
}

impl JunctionTurns {
    fn new(net: &Net) -> Self {
        let n = net.lanes().len();
        // The connection each internal lane is the `via` of.
        let mut via_of: Vec<Option<usize>> = vec![None; n];
        for (k, c) in net.connections().iter().enumerate() {
            if let Some(v) = c.via {
                via_of[v.index()].get_or_insert(k);
            }
        }
        let is_turnaround = |d: Direction| matches!(d, Direction::Turn | Direction::TurnLefthand);
        let drivable = |l: LaneId| net.lane(l).allows(VClass::Passenger);
        // The normal lane a chain of internal lanes is entered from.
        let approach = |mut lane: LaneId| -> Option<LaneId> {
            for _ in 0..n {
                let c = &net.connections()[via_of[lane.index()]?];
                if net.lane_edge(c.from_lane).function != EdgeFunction::Internal {
                    return Some(c.from_lane);
                }
                lane = c.from_lane;
            }
            None
        };
        let offers_choice = |from: LaneId| {
            let edge = net.lane_edge(from);
            let mut roads: Vec<_> = edge
                .lanes
                .iter()
                .flat_map(|&l| net.outgoing(l))
                .filter(|c| !is_turnaround(c.dir) && c.dir != Direction::Invalid)
                .filter(|c| drivable(c.from_lane) && drivable(c.to_lane))
                .filter(|c| net.lane_edge(c.to_lane).function == EdgeFunction::Normal)
                .map(|c| net.lane(c.to_lane).edge)
                .collect();
            roads.sort();
            roads.dedup();
            roads.len() >= 2
        };
        let mut options = vec![None; n];
        for lane in net.lane_ids() {
            let Some(k) = via_of[lane.index()] else {
                continue;
            };
            let dir = net.connections()[k].dir;
            let choice = is_turnaround(dir) || approach(lane).is_some_and(offers_choice);
            options[lane.index()] = Some(if choice {
                RoadOption::from_direction(dir)
            } else {
                RoadOption::LaneFollow
            });
        }
        Self { options }
    }

    fn option(&self, lane: LaneId) -> RoadOption {
        self.options[lane.index()].unwrap_or(RoadOption::LaneFollow)
    }
}

/// Transfuser's `RoutePlanner(min_distance, max_distance)` on a sparse plan.
///
/// Each [`run_step`](Self::run_step) scans the plan from its second point while the
/// arc length summed so far (from the first point) is at most `max_distance_m`; of
/// the points within `min_distance_m` of the ego, the one **farthest from the ego**
/// (not the farthest along the plan) says how many points to drop from the front;
/// they are dropped, keeping at least two; the target is then the second point.
/// The plan only ever shrinks from the front, so the target never goes back.
#[derive(Clone, Debug)]
pub struct RoutePlanner {
    /// A plan point this close to the ego counts as reached, metres.
    pub min_distance_m: f64,
    /// How far along the plan reached points are looked for, metres.
    pub max_distance_m: f64,
    route: VecDeque<PlanPoint>,
}

/// Transfuser (cvpr2021) / AIM / CILRS agents' `min_distance`, metres; TAT.md.
pub const TRANSFUSER_MIN_DISTANCE_M: f64 = 4.0;
/// Transfuser's `max_distance`, metres; TAT.md.
pub const TRANSFUSER_MAX_DISTANCE_M: f64 = 50.0;

impl RoutePlanner {
    /// A planner over `plan`; `None` when the plan is empty.
    pub fn new(plan: Vec<PlanPoint>, min_distance_m: f64, max_distance_m: f64) -> Option<Self> {
        if plan.is_empty() {
            return None;
        }
        Some(Self {
            min_distance_m,
            max_distance_m,
            route: plan.into(),
        })
    }

    /// `RoutePlanner(4.0, 50.0)`, the planner of TAT and Transfuser cvpr2021.
    pub fn transfuser(plan: Vec<PlanPoint>) -> Option<Self> {
        Self::new(plan, TRANSFUSER_MIN_DISTANCE_M, TRANSFUSER_MAX_DISTANCE_M)
    }

    /// The plan points not yet dropped, the current target second.
    pub fn remaining(&self) -> impl ExactSizeIterator<Item = &PlanPoint> {
        self.route.iter()
    }

    /// Advance along the plan for an ego at `ego` (world frame) and return the target
    /// point (world frame) with its command. A plan of one point returns it. A
    /// non-finite position reaches nothing and returns the current target.
    pub fn run_step(&mut self, ego: Point2) -> PlanPoint {
        if self.route.len() == 1 {
            return self.route[0];
        }
        let mut to_pop = 0;
        let mut farthest_in_range = f64::NEG_INFINITY;
        let mut cumulative = 0.0;
        for i in 1..self.route.len() {
            if cumulative > self.max_distance_m {
                break;
            }
            cumulative += (self.route[i].p - self.route[i - 1].p).norm();
            let distance = (self.route[i].p - ego).norm();
            if distance <= self.min_distance_m && distance > farthest_in_range {
                farthest_in_range = distance;
                to_pop = i;
            }
        }
        for _ in 0..to_pop {
            if self.route.len() > 2 {
                self.route.pop_front();
            }
        }
        self.route[1]
    }

    /// [`Self::run_step`] for an ego at `ego`, with the target as the agent receives
    /// it: in the ego frame (x forward, y left, metres).
    pub fn run_step_ego(&mut self, ego: &Pose2) -> (Point2, RoadOption) {
        let t = self.run_step(ego.position());
        (ego.world_to_ego(t.p), t.command)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{plan_route, Keypoint, PlanOptions, RouteSpec};
    use std::collections::BTreeMap;

    const TINY: &str = include_str!("../../tests/fixtures/net/tiny.net.xml");

    /// One 300 m straight one-lane road, west to east along y = 0.
    const STRAIGHT: &str = r#"<net version="1.20">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,0.00" origBoundary="0.00,0.00,300.00,0.00" projParameter="!"/>
    <edge id="AB" from="A" to="B" priority="1">
        <lane id="AB_0" index="0" speed="13.89" length="300.00" shape="0.00,0.00 300.00,0.00"/>
    </edge>
    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes=""/>
    <junction id="B" type="dead_end" x="300.00" y="0.00" incLanes="AB_0" intLanes=""/>
</net>"#;

    fn plan(net: &Net, pts: &[(f64, f64)]) -> PlannedRoute {
        let spec = RouteSpec {
            id: "t".into(),
            town: "test".into(),
            keypoints: pts
                .iter()
                .map(|&(x, y)| Keypoint {
                    x,
                    y,
                    z: 0.0,
                    yaw_deg: None,
                })
                .collect(),
            weather: BTreeMap::new(),
            line: 1,
        };
        plan_route(net, &spec, &PlanOptions::default()).expect("route plans")
    }

    fn line(n: usize) -> Vec<Point2> {
        (0..n).map(|i| Point2::new(i as f64, 0.0)).collect()
    }

    fn pp(x: f64) -> PlanPoint {
        PlanPoint {
            p: Point2::new(x, 0.0),
            command: RoadOption::LaneFollow,
        }
    }

    #[test]
    fn road_option_values_are_carlas() {
        use RoadOption::*;
        let all = [
            Void,
            Left,
            Right,
            Straight,
            LaneFollow,
            ChangeLaneLeft,
            ChangeLaneRight,
        ];
        let values: Vec<i8> = all.iter().map(|o| o.value()).collect();
        assert_eq!(values, [-1, 1, 2, 3, 4, 5, 6]);
        for o in all {
            assert_eq!(RoadOption::from_value(o.value()), Some(o));
        }
        assert_eq!(RoadOption::from_value(0), None);
        assert_eq!(RoadOption::from_direction(Direction::Turn), Left);
        assert_eq!(RoadOption::from_direction(Direction::PartRight), Right);
        assert_eq!(RoadOption::from_direction(Direction::Straight), Straight);
    }

    #[test]
    fn downsample_keeps_a_point_past_every_50_m() {
        let opts = vec![RoadOption::LaneFollow; 200];
        assert_eq!(downsample(&line(200), &opts, 50.0), [0, 52, 104, 156, 199]);
    }

    #[test]
    fn downsample_keeps_option_changes_and_lane_changes() {
        use RoadOption::*;
        let mut opts = vec![LaneFollow; 10];
        opts.extend([Left; 5]);
        opts.extend([LaneFollow; 10]);
        assert_eq!(downsample(&line(25), &opts, 50.0), [0, 10, 15, 24]);
        // The return to LaneFollow right after a lane change is not kept.
        let mut opts = vec![LaneFollow; 5];
        opts.push(ChangeLaneRight);
        opts.extend([LaneFollow; 5]);
        assert_eq!(downsample(&line(11), &opts, 50.0), [0, 5, 10]);
    }

    #[test]
    fn straight_route_plan_points_are_at_most_52_m_apart() {
        let net = Net::from_str(STRAIGHT, "straight.net.xml").unwrap();
        let route = plan(&net, &[(10.0, 0.0), (210.0, 0.0)]);
        let sparse = sparse_plan(&route, &net);
        assert!(sparse.iter().all(|p| p.command == RoadOption::LaneFollow));
        assert!((sparse[0].p - Point2::new(10.0, 0.0)).norm() < 1e-6);
        assert!((sparse.last().unwrap().p - Point2::new(210.0, 0.0)).norm() < 1e-6);
        let gaps: Vec<f64> = sparse
            .windows(2)
            .map(|w| (w[1].p - w[0].p).norm())
            .collect();
        assert_eq!(gaps.len(), 4, "{gaps:?}");
        assert!(
            gaps.iter().all(|&g| g <= SPARSE_PLAN_GAP_M + 2.0 + 1e-6),
            "{gaps:?}"
        );
        assert!(gaps[..3].iter().all(|&g| g > SPARSE_PLAN_GAP_M), "{gaps:?}");
    }

    #[test]
    fn left_turn_route_changes_lane_then_turns_left() {
        let net = Net::from_str(TINY, "tiny.net.xml").unwrap();
        // From the right lane of WJ to JN: only WJ_1 turns left, so a lane change first.
        let route = plan(&net, &[(10.0, -4.8), (101.6, 120.0)]);
        let opts = road_options(&route, &net);
        use RoadOption::*;
        assert_eq!(opts.iter().filter(|&&o| o == ChangeLaneLeft).count(), 1);
        assert!(!opts.contains(&Right) && !opts.contains(&Straight));
        let first_left = opts.iter().position(|&o| o == Left).expect("a left turn");
        let change = opts.iter().position(|&o| o == ChangeLaneLeft).unwrap();
        assert!(change < first_left);
        assert!(route.dense[first_left].lane == net.lane_by_id(":J_1_0").unwrap());

        let sparse = sparse_plan(&route, &net);
        let cmds: Vec<RoadOption> = sparse.iter().map(|p| p.command).collect();
        // Start, the lane change, the junction entry, the exit, then every ~50 m.
        assert_eq!(&cmds[..4], &[LaneFollow, ChangeLaneLeft, Left, LaneFollow]);
        assert!((sparse[2].p - route.dense[first_left].p).norm() < 1e-9);
        assert!((sparse.last().unwrap().p - route.dense.last().unwrap().p).norm() < 1e-9);
    }

    #[test]
    fn straight_through_a_junction_is_straight() {
        let net = Net::from_str(TINY, "tiny.net.xml").unwrap();
        let route = plan(&net, &[(10.0, -4.8), (190.0, -1.6)]);
        let sparse = sparse_plan(&route, &net);
        let cmds: Vec<RoadOption> = sparse.iter().map(|p| p.command).collect();
        assert!(cmds.contains(&RoadOption::Straight), "{cmds:?}");
        assert!(!cmds.contains(&RoadOption::Left));
    }

    #[test]
    fn a_junction_without_a_choice_is_lane_follow() {
        // Tiny without its left turn: WJ leads only to JE, so :J_0 merely continues the road.
        let start = TINY.find("<edge id=\":J_1\"").unwrap();
        let end = start + TINY[start..].find("</edge>").unwrap() + "</edge>".len();
        let no_left: String = format!("{}{}", &TINY[..start], &TINY[end..])
            .replace(" :J_1_0\"", "\"")
            .lines()
            .filter(|l| !l.contains("to=\"JN\""))
            .collect::<Vec<_>>()
            .join("\n");
        let net = Net::from_str(&no_left, "tiny-no-left.net.xml").unwrap();
        let route = plan(&net, &[(10.0, -4.8), (190.0, -1.6)]);
        let opts = road_options(&route, &net);
        assert!(route
            .dense
            .iter()
            .any(|d| net.lane_edge(d.lane).function == EdgeFunction::Internal));
        assert!(
            opts.iter().all(|&o| o == RoadOption::LaneFollow),
            "{opts:?}"
        );
    }

    #[test]
    fn target_advances_and_never_goes_back() {
        let plan: Vec<PlanPoint> = [0.0, 50.0, 100.0, 150.0, 200.0].map(pp).to_vec();
        let mut rp = RoutePlanner::transfuser(plan).unwrap();
        let mut last = f64::NEG_INFINITY;
        let mut seen = Vec::new();
        for step in 0..=406 {
            let x = step as f64 * 0.5;
            let t = rp.run_step(Point2::new(x, 0.3));
            assert!(t.p.x >= last, "target went back at x = {x}");
            last = t.p.x;
            if seen.last() != Some(&t.p.x) {
                seen.push(t.p.x);
            }
            // The target is never a point already within reach behind the ego.
            assert!(t.p.x > x - TRANSFUSER_MIN_DISTANCE_M);
        }
        assert_eq!(seen, [50.0, 100.0, 150.0, 200.0]);
        // At the end two points are kept and the target is the last.
        assert_eq!(rp.remaining().len(), 2);
        assert_eq!(rp.run_step(Point2::new(500.0, 0.0)).p.x, 200.0);
    }

    #[test]
    fn target_switches_when_the_ego_comes_within_min_distance() {
        let mut rp = RoutePlanner::transfuser([0.0, 50.0, 100.0].map(pp).to_vec()).unwrap();
        assert_eq!(rp.run_step(Point2::new(45.9, 0.0)).p.x, 50.0);
        assert_eq!(rp.run_step(Point2::new(46.0, 0.0)).p.x, 100.0);
    }

    #[test]
    fn the_reached_point_is_the_one_farthest_from_the_ego() {
        // Both x = 4.5 (3.5 m away) and x = 2 (1 m away) are in reach; Transfuser pops to
        // the farther one from the ego, so x = 2 (beyond it in plan order) is the target.
        let plan = [-10.0, 4.5, 2.0, 50.0].map(pp).to_vec();
        let mut rp = RoutePlanner::transfuser(plan).unwrap();
        assert_eq!(rp.run_step(Point2::new(1.0, 0.0)).p.x, 2.0);
    }

    #[test]
    fn reached_points_are_looked_for_within_max_distance() {
        // Arc length reaches 60 m at the first point, so the scan stops there.
        let mut rp = RoutePlanner::transfuser([0.0, 60.0, 61.0, 62.0].map(pp).to_vec()).unwrap();
        assert_eq!(rp.run_step(Point2::new(62.0, 0.0)).p.x, 61.0);
        assert_eq!(rp.run_step(Point2::new(62.0, 0.0)).p.x, 62.0);
    }

    #[test]
    fn single_and_empty_plans() {
        assert!(RoutePlanner::transfuser(Vec::new()).is_none());
        let mut rp = RoutePlanner::transfuser(vec![pp(7.0)]).unwrap();
        assert_eq!(rp.run_step(Point2::new(7.0, 0.0)).p.x, 7.0);
        // NaN reaches nothing.
        let mut rp = RoutePlanner::transfuser([0.0, 3.0, 50.0].map(pp).to_vec()).unwrap();
        assert_eq!(rp.run_step(Point2::new(f64::NAN, 0.0)).p.x, 3.0);
        assert_eq!(rp.remaining().len(), 3);
    }

    #[test]
    fn ego_frame_target_is_forward_left() {
        let plan = [0.0, 50.0, 100.0].map(pp).to_vec();
        let mut rp = RoutePlanner::transfuser(plan).unwrap();
        // Facing north at (40, -5): the target (50, 0) is 5 m ahead and 10 m to the right.
        let (t, cmd) = rp.run_step_ego(&Pose2::new(40.0, -5.0, std::f64::consts::FRAC_PI_2));
        assert!((t - Point2::new(5.0, -10.0)).norm() < 1e-12, "{t}");
        assert_eq!(cmd, RoadOption::LaneFollow);
    }
}
