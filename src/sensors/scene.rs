//! The static scene of a net, built once: the classified ground (junctions and lanes
//! as road, sidewalks and walking areas raised, zebra crossings, lane markings and
//! stop lines) and the upright solids (buildings filling the blocks, poles with
//! signal heads and stop signs at controlled stop lines).
//!
//! Works for any net: lanes and junction outlines are all it needs; sidewalks,
//! crossings, lights and stop signs appear where the net has them. Buildings fill
//! whatever is not paved, set back from it, so a net with no sidewalks still gets a
//! skyline. Everything seeded is seeded by [`SceneConfig::seed`].
//!
//! Frame: the net's (metres, ENU, z up).

use super::cuboid::Cuboid;
use super::ground::{GroundMap, SIDEWALK_HEIGHT_M};
use super::{Class, Rgb};
use crate::geom::{Point2, Vector2};
use crate::net::{Direction, EdgeFunction, Lane, LaneId, Net, VClass};
use crate::world::LinkState;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{RTree, AABB};
use serde::{Deserialize, Serialize};

/// How the scene is built. Defaults give town-like streets.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SceneConfig {
    /// Seed of building lots, heights and colours.
    pub seed: u64,
    /// Ground map cell, metres.
    pub ground_resolution_m: f64,
    /// Scene built this far around the net's boundary, metres.
    pub margin_m: f64,
    /// Lane marking width, metres.
    pub marking_width_m: f64,
    /// Dashed lane lines: painted length, then gap, metres.
    pub dash_m: f64,
    pub dash_gap_m: f64,
    /// Stop line width (along the lane), metres.
    pub stop_line_width_m: f64,
    /// Zebra stripe width (along the crossing), metres; stripes and gaps alternate.
    pub zebra_stripe_m: f64,
    /// Building placement grid, metres.
    pub building_cell_m: f64,
    /// Least distance from a building to anything paved, metres.
    pub building_setback_m: f64,
    /// Lot side lengths drawn from this range, metres.
    pub lot_min_m: f64,
    pub lot_max_m: f64,
    /// Building heights drawn from this range, metres.
    pub building_height_min_m: f64,
    pub building_height_max_m: f64,
    /// Share of lots left empty (yards, parks).
    pub empty_lot_fraction: f64,
    /// Traffic-light pole height (the mast arm runs at its top), metres.
    pub signal_pole_height_m: f64,
}

/// Where a light's signal heads hang. A choice of the sensor rig
/// ([`super::SensorRig::signal_heads`]), not of the scene's config: a model trained
/// seeing far-side heads needs them when it drives, so its `rig.json` carries it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum SignalHeads {
    /// Over each lane at its stop line, on a mast arm from the near kerb (European
    /// practice). A car standing at the line has its head overhead, above the
    /// camera's view: on the expert's frames standing within 5 m of a red light's
    /// line, the 256² camera shows the lamp in 11 % of them.
    #[default]
    Near,
    /// Those, and a second head per lane beyond the junction, over the lane it
    /// leads to, facing back at the stop line (US practice: the MUTCD asks for a
    /// signal face beyond the stop line). CARLA keeps its heads in view another way:
    /// its trigger boxes stop cars metres before the head.
    NearAndFar,
    /// Those near heads, and a second head per lane straight across the junction,
    /// in line with the lane it serves — turn lanes too — facing it (the MUTCD's
    /// far-side faces, and CARLA Town05's). Over the lane it leads to
    /// ([`NearAndFar`](Self::NearAndFar)) a turn lane's head stands off to the side,
    /// out of the camera's view at the line; here every lane's head is straight
    /// ahead of a car standing at its line.
    NearAndOpposite,
}

impl Default for SceneConfig {
    fn default() -> Self {
        SceneConfig {
            seed: 0,
            ground_resolution_m: 0.1,
            margin_m: 40.0,
            marking_width_m: 0.15,
            dash_m: 3.0,
            dash_gap_m: 6.0,
            stop_line_width_m: 0.4,
            zebra_stripe_m: 0.5,
            building_cell_m: 2.0,
            building_setback_m: 3.0,
            lot_min_m: 10.0,
            lot_max_m: 30.0,
            building_height_min_m: 6.0,
            building_height_max_m: 30.0,
            empty_lot_fraction: 0.15,
            signal_pole_height_m: 5.6,
        }
    }
}

/// A signal head: its housing (one of [`Scene::solids`]) and the link whose state it
/// shows. The housing's local +x faces the traffic it controls.
#[derive(Clone, Debug, PartialEq)]
pub struct SignalHead {
    /// Index into [`Scene::solids`].
    pub solid: usize,
    /// Traffic-light id and link index (the state string's position).
    pub tls: String,
    pub link_index: u32,
}

/// What a signal head shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lamp {
    Red,
    Yellow,
    Green,
    /// Off, or a state without a lamp (`o`, `O`, unknown).
    Off,
}

impl Lamp {
    /// The lamp a link state lights: red-yellow and stop (used as red) show red.
    pub fn from_state(state: Option<LinkState>) -> Lamp {
        match state {
            Some(LinkState::Red | LinkState::RedYellow | LinkState::Stop) => Lamp::Red,
            Some(LinkState::YellowMinor | LinkState::YellowMajor) => Lamp::Yellow,
            Some(LinkState::GreenMinor | LinkState::GreenMajor) => Lamp::Green,
            _ => Lamp::Off,
        }
    }

    /// Lit colour.
    pub fn color(self) -> Rgb {
        match self {
            Lamp::Red => [255, 40, 30],
            Lamp::Yellow => [255, 200, 40],
            Lamp::Green => [40, 255, 90],
            Lamp::Off => [35, 35, 35],
        }
    }
}

/// Where the three lamps sit on a head's front face, as offsets of their centres
/// from the housing's centre along its height (red on top), metres.
pub const LAMP_Z_OFFSETS: [(Lamp, f64); 3] =
    [(Lamp::Red, 0.3), (Lamp::Yellow, 0.0), (Lamp::Green, -0.3)];
/// A lamp's side, metres.
pub const LAMP_SIZE_M: f64 = 0.24;

type Indexed = GeomWithData<Rectangle<[f64; 2]>, u32>;

/// The static scene (see the module docs).
#[derive(Debug)]
pub struct Scene {
    pub config: SceneConfig,
    pub ground: GroundMap,
    /// Buildings, poles, mast arms, signal housings, signs.
    pub solids: Vec<Cuboid>,
    pub heads: Vec<SignalHead>,
    index: RTree<Indexed>,
}

impl Scene {
    /// Build the scene of `net`.
    pub fn build(net: &Net, config: &SceneConfig) -> Scene {
        Scene::build_with(net, config, SignalHeads::Near)
    }

    /// [`Scene::build`] with the signal heads hung as `heads` says.
    pub fn build_with(net: &Net, config: &SceneConfig, signal_heads: SignalHeads) -> Scene {
        let [xmin, ymin, xmax, ymax] = net.location.conv_boundary;
        let m = config.margin_m.max(0.0);
        let bbox = [xmin - m, ymin - m, xmax + m, ymax + m];
        let mut ground = GroundMap::new(bbox, config.ground_resolution_m);
        paint_ground(net, config, &mut ground);
        let mut solids = Vec::new();
        let mut heads = Vec::new();
        place_signals(net, config, signal_heads, &ground, &mut solids, &mut heads);
        place_buildings(&ground, bbox, config, &mut solids);
        let index = RTree::bulk_load(
            solids
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let [x0, y0, x1, y1] = s.aabb2();
                    GeomWithData::new(Rectangle::from_corners([x0, y0], [x1, y1]), i as u32)
                })
                .collect(),
        );
        Scene {
            config: config.clone(),
            ground,
            solids,
            heads,
            index,
        }
    }

    /// Indices of the solids whose footprints' bounding boxes come within `r` of `p`,
    /// ascending.
    pub fn solids_near(&self, p: Point2, r: f64) -> Vec<u32> {
        let env = AABB::from_corners([p.x - r, p.y - r], [p.x + r, p.y + r]);
        let mut out: Vec<u32> = self
            .index
            .locate_in_envelope_intersecting(&env)
            .map(|g| g.data)
            .collect();
        out.sort_unstable();
        out
    }

    /// The buildings (solids of class building).
    pub fn buildings(&self) -> impl Iterator<Item = &Cuboid> {
        self.solids.iter().filter(|s| s.class == Class::Building)
    }
}

fn is_car_lane(lane: &Lane) -> bool {
    lane.allows(VClass::Passenger)
}

/// A polyline shifted sideways by `d` (left positive), with mitred joins.
fn offset_line(pts: &[Point2], d: f64) -> Vec<Point2> {
    let normal = |a: Point2, b: Point2| {
        let v = b - a;
        let n = v.norm();
        if n < 1e-9 {
            Vector2::zeros()
        } else {
            Vector2::new(-v.y, v.x) / n
        }
    };
    let n = pts.len();
    (0..n)
        .map(|i| {
            let before = if i > 0 {
                normal(pts[i - 1], pts[i])
            } else {
                Vector2::zeros()
            };
            let after = if i + 1 < n {
                normal(pts[i], pts[i + 1])
            } else {
                Vector2::zeros()
            };
            let sum = before + after;
            let len = sum.norm();
            if len < 1e-9 {
                return pts[i];
            }
            let dir = sum / len;
            // Mitre: keep the offset lines parallel to both segments, capped at 2×.
            let cos = dir.dot(if before.norm() > 0.0 { &before } else { &after });
            pts[i] + dir * (d / cos.max(0.5))
        })
        .collect()
}

/// Paint a polyline `width` wide, in dashes of `on` metres with `off` gaps (solid when
/// `off` is 0).
fn paint_line(g: &mut GroundMap, pts: &[Point2], width: f64, on: f64, off: f64, class: Class) {
    let period = on + off;
    let mut s0 = 0.0;
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = (b - a).norm();
        if len < 1e-9 {
            continue;
        }
        if off <= 0.0 {
            g.fill_band(a, b, width, class);
        } else {
            // Dash k covers [k·period, k·period + on) of arc length.
            let mut k = (s0 / period).floor();
            loop {
                let (d0, d1) = (k * period, k * period + on);
                if d0 >= s0 + len {
                    break;
                }
                let (u0, u1) = (d0.max(s0), d1.min(s0 + len));
                if u1 > u0 {
                    let p = |s: f64| a + (b - a) * ((s - s0) / len);
                    g.fill_band(p(u0), p(u1), width, class);
                }
                k += 1.0;
            }
        }
        s0 += len;
    }
}

/// A lane's surface: a band per segment and a disc at every bend.
fn paint_lane(g: &mut GroundMap, lane: &Lane, class: Class) {
    let pts = lane.shape.points();
    let w = lane.width.0;
    for s in pts.windows(2) {
        g.fill_band(s[0], s[1], w, class);
    }
    if pts.len() > 2 {
        for p in &pts[1..pts.len() - 1] {
            g.fill_disc(*p, w / 2.0, class);
        }
    }
}

fn paint_ground(net: &Net, cfg: &SceneConfig, g: &mut GroundMap) {
    for j in net.junctions().iter().filter(|j| !j.is_internal()) {
        g.fill_polygon(&j.shape, Class::Road);
    }
    let lanes_of = |f: EdgeFunction| {
        net.edges()
            .iter()
            .filter(move |e| e.function == f)
            .flat_map(|e| e.lanes.iter().map(|&l| net.lane(l)))
    };
    for lane in lanes_of(EdgeFunction::Internal).filter(|l| is_car_lane(l)) {
        paint_lane(g, lane, Class::Road);
    }
    for lane in lanes_of(EdgeFunction::WalkingArea) {
        g.fill_polygon(lane.shape.points(), Class::Sidewalk);
    }
    for lane in lanes_of(EdgeFunction::Normal).filter(|l| !l.is_pedestrian_only()) {
        paint_lane(g, lane, Class::Road);
    }
    for lane in lanes_of(EdgeFunction::Normal).filter(|l| l.is_pedestrian_only()) {
        paint_lane(g, lane, Class::Sidewalk);
    }
    for lane in lanes_of(EdgeFunction::Crossing) {
        paint_lane(g, lane, Class::Road);
        let w = lane.width.0;
        let stripe = cfg.zebra_stripe_m.max(0.05);
        for seg in lane.shape.points().windows(2) {
            // Zebra bars run with the traffic: across the crossing's own direction
            // they are `w` long, along it `stripe` wide.
            paint_line(g, seg, w * 0.8, stripe, stripe, Class::Marking);
        }
    }
    // Lane lines: dashed between lanes of one direction, solid at the road's edge and
    // between directions.
    let mw = cfg.marking_width_m;
    for e in net.edges().iter().filter(|e| e.is_normal()) {
        let cars: Vec<&Lane> = e
            .lanes
            .iter()
            .map(|&l| net.lane(l))
            .filter(|l| is_car_lane(l))
            .collect();
        let (Some(first), Some(last)) = (cars.first(), cars.last()) else {
            continue;
        };
        let right = offset_line(first.shape.points(), -first.width.0 / 2.0);
        paint_line(g, &right, mw, 1.0, 0.0, Class::Marking);
        let left = offset_line(last.shape.points(), last.width.0 / 2.0);
        paint_line(g, &left, mw, 1.0, 0.0, Class::Marking);
        for l in &cars[..cars.len() - 1] {
            let between = offset_line(l.shape.points(), l.width.0 / 2.0);
            paint_line(g, &between, mw, cfg.dash_m, cfg.dash_gap_m, Class::Marking);
        }
    }
    // Stop lines where a light or a stop sign controls the lane.
    for lane in net.lanes() {
        if !is_car_lane(lane)
            || !net.edge(lane.edge).is_normal()
            || stop_control(net, lane).is_none()
        {
            continue;
        }
        let pts = lane.shape.points();
        let (a, b) = (pts[pts.len() - 2], pts[pts.len() - 1]);
        let dir = (b - a).try_normalize(1e-9).unwrap_or(Vector2::x());
        let c = b - dir * (cfg.stop_line_width_m / 2.0 + 0.2);
        let half = Vector2::new(-dir.y, dir.x) * (lane.width.0 / 2.0);
        g.fill_band(c - half, c + half, cfg.stop_line_width_m, Class::Marking);
    }
}

/// How a lane's end is controlled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum StopControl {
    TrafficLight,
    StopSign,
}

fn stop_control(net: &Net, lane: &Lane) -> Option<StopControl> {
    let mut out = None;
    for &c in &lane.outgoing {
        let c = net.connection(c);
        if c.tls.is_some() {
            return Some(StopControl::TrafficLight);
        }
        if c.state.is_stop_sign() {
            out = Some(StopControl::StopSign);
        }
    }
    out
}

/// The end of a lane and its direction there.
fn lane_end(lane: &Lane) -> (Point2, Vector2) {
    let pts = lane.shape.points();
    let (a, b) = (pts[pts.len() - 2], pts[pts.len() - 1]);
    (b, (b - a).try_normalize(1e-9).unwrap_or(Vector2::x()))
}

/// The first point from `p` outward along the unit `out` (0.25 m steps, up to 10 m)
/// where a pole leaves the carriageway clear: neither its centre nor 0.2 m inside it is
/// road or marking. Beside an edge's right lane there may be another edge's lanes (one-
/// way edges side by side, ramps at an interchange) or a bike lane; `p` itself when
/// nothing clear is near.
fn off_carriageway(g: &GroundMap, p: Point2, out: Vector2) -> Point2 {
    clear_of_carriageway(g, p, out).unwrap_or(p)
}

/// [`off_carriageway`]'s point, `None` when nothing within 10 m is clear.
fn clear_of_carriageway(g: &GroundMap, p: Point2, out: Vector2) -> Option<Point2> {
    let paved = |q: Point2| matches!(g.class_at(q.x, q.y), Class::Road | Class::Marking);
    (0..=40)
        .map(|k| p + out * (k as f64 * 0.25))
        .find(|&q| !paved(q) && !paved(q - out * 0.2))
}

fn place_signals(
    net: &Net,
    cfg: &SceneConfig,
    signal_heads: SignalHeads,
    ground: &GroundMap,
    solids: &mut Vec<Cuboid>,
    heads: &mut Vec<SignalHead>,
) {
    let grey = Class::Pole.color();
    for e in net.edges().iter().filter(|e| e.is_normal()) {
        let cars: Vec<(LaneId, &Lane)> = e
            .lanes
            .iter()
            .map(|&l| (l, net.lane(l)))
            .filter(|(_, l)| is_car_lane(l) && l.shape.points().len() >= 2)
            .collect();
        let Some(&(_, right)) = cars.first() else {
            continue;
        };
        let controls: Vec<Option<StopControl>> =
            cars.iter().map(|(_, l)| stop_control(net, l)).collect();
        let (end, dir) = lane_end(right);
        let to_right = Vector2::new(dir.y, -dir.x);
        let facing = (-dir.y).atan2(-dir.x);
        let kerb = off_carriageway(
            ground,
            end + to_right * (right.width.0 / 2.0 + 0.7) - dir * 0.3,
            to_right,
        );
        if controls.contains(&Some(StopControl::TrafficLight)) {
            let h = cfg.signal_pole_height_m;
            // The mast arm reaches over every car lane of the edge.
            let (far_end, _) = lane_end(cars[cars.len() - 1].1);
            let far = far_end - dir * 0.3 - to_right * (cars[cars.len() - 1].1.width.0 / 2.0);
            mast(solids, kerb, far, h);
            // Beyond the junction (SignalHeads::NearAndFar / NearAndOpposite): a
            // second head per lane, and a mast from the kerb there.
            let mut far_heads: Vec<(Point2, f64, String, u32)> = Vec::new();
            let mut far_kerb = None;
            let across = junction_depth(net, &cars, dir);
            for ((lane_id, lane), ctl) in cars.iter().zip(&controls) {
                if *ctl != Some(StopControl::TrafficLight) {
                    continue;
                }
                let Some((c, tls, link_index)) = head_link(net, *lane_id) else {
                    continue;
                };
                let (lend, ldir) = lane_end(lane);
                hang_head(
                    solids,
                    heads,
                    (lend - ldir * 0.3, facing),
                    h,
                    tls.clone(),
                    link_index,
                );
                match signal_heads {
                    SignalHeads::Near => continue,
                    SignalHeads::NearAndFar => {
                        // Where the head's connection enters the lane it leads to.
                        let to = net.lane(c.to_lane);
                        let pts = to.shape.points();
                        let (Some(&a), Some(&b)) = (pts.first(), pts.get(1)) else {
                            continue;
                        };
                        let out = (b - a).try_normalize(1e-9).unwrap_or(ldir);
                        let at = a + out * 0.5;
                        let back = lend - at;
                        if back.norm() < 1.0 {
                            continue;
                        }
                        let out_right = Vector2::new(out.y, -out.x);
                        far_kerb.get_or_insert_with(|| {
                            off_carriageway(
                                ground,
                                at + out_right * (to.width.0 / 2.0 + 0.7),
                                out_right,
                            )
                        });
                        // It faces the stop line it serves.
                        far_heads.push((at, back.y.atan2(back.x), tls, link_index));
                    }
                    SignalHeads::NearAndOpposite => {
                        let Some(d) = across else { continue };
                        let at = lend + ldir * (d + 0.5);
                        // Beside the head; where that is a crossing road (the stem
                        // of a T), beyond it.
                        far_kerb.get_or_insert_with(|| {
                            let side = at + to_right * (lane.width.0 / 2.0 + 0.7);
                            clear_of_carriageway(ground, side, to_right)
                                .or_else(|| clear_of_carriageway(ground, side, ldir))
                                .unwrap_or(side)
                        });
                        far_heads.push((at, facing, tls, link_index));
                    }
                }
            }
            if let Some(kerb) = far_kerb {
                let reach = far_heads
                    .iter()
                    .map(|(p, ..)| *p)
                    .max_by(|p, q| (*p - kerb).norm().total_cmp(&(*q - kerb).norm()));
                mast(solids, kerb, reach.unwrap_or(kerb), h);
            }
            for (at, yaw, tls, link_index) in far_heads {
                hang_head(solids, heads, (at, yaw), h, tls, link_index);
            }
        } else if controls.contains(&Some(StopControl::StopSign)) {
            solids.push(Cuboid::standing(
                kerb,
                0.0,
                [0.1, 0.1, 2.1],
                0.0,
                Class::Pole,
                grey,
            ));
            solids.push(Cuboid::standing(
                kerb + dir * 0.08,
                facing,
                [0.05, 0.75, 0.75],
                2.05,
                Class::TrafficSign,
                Class::TrafficSign.color(),
            ));
        }
    }
}

/// How far beyond the edge's stop line, along its direction `dir`, the junction's far
/// side lies: the farthest start of a lane the edge's car lanes lead to, metres;
/// `None` when none lies ahead (a U-turn only) or the net's shapes say more than a
/// junction could span.
fn junction_depth(net: &Net, cars: &[(LaneId, &Lane)], dir: Vector2) -> Option<f64> {
    let d = cars
        .iter()
        .flat_map(|&(id, lane)| {
            let (lend, _) = lane_end(lane);
            net.outgoing(id).filter_map(move |c| {
                let a = *net.lane(c.to_lane).shape.points().first()?;
                Some((a - lend).dot(&dir))
            })
        })
        .fold(f64::NEG_INFINITY, f64::max);
    (3.0..=80.0).contains(&d).then_some(d)
}

/// The connection whose light a lane's head shows — its straight-on one, else its
/// first controlled one — with that light and link index.
fn head_link(net: &Net, lane: LaneId) -> Option<(&crate::net::Connection, String, u32)> {
    let controlled: Vec<_> = net
        .outgoing(lane)
        .filter(|c| c.tls.is_some() && c.link_index.is_some())
        .collect();
    let c = *controlled
        .iter()
        .find(|c| c.dir == Direction::Straight)
        .or(controlled.first())?;
    Some((c, net.traffic_light(c.tls?).id.clone(), c.link_index?))
}

/// A signal head's housing at `(position, yaw)` (its +x facing the traffic it
/// controls) under a mast arm `h` metres up, showing `link_index` of light `tls`.
fn hang_head(
    solids: &mut Vec<Cuboid>,
    heads: &mut Vec<SignalHead>,
    (at, yaw): (Point2, f64),
    h: f64,
    tls: String,
    link_index: u32,
) {
    solids.push(Cuboid::standing(
        at,
        yaw,
        [0.35, 0.4, 1.0],
        h - 1.35,
        Class::SignalHead,
        Class::SignalHead.color(),
    ));
    heads.push(SignalHead {
        solid: solids.len() - 1,
        tls,
        link_index,
    });
}

/// A signal pole `h` metres tall at `kerb`, its arm reaching out to `to`.
fn mast(solids: &mut Vec<Cuboid>, kerb: Point2, to: Point2, h: f64) {
    let grey = Class::Pole.color();
    solids.push(Cuboid::standing(
        kerb,
        0.0,
        [0.25, 0.25, h],
        0.0,
        Class::Pole,
        grey,
    ));
    let span = to - kerb;
    let arm_len = span.norm();
    if arm_len > 0.1 {
        solids.push(Cuboid::standing(
            kerb + span / 2.0,
            span.y.atan2(span.x),
            [arm_len, 0.15, 0.15],
            h - 0.3,
            Class::Pole,
            grey,
        ));
    }
}

/// Most cells of the building grid (16 M: a 8 km square net at 2 m).
const MAX_BUILDING_CELLS: usize = 1 << 24;

/// Facade colours buildings are drawn from.
const FACADES: [Rgb; 6] = [
    [170, 140, 120],
    [150, 150, 160],
    [190, 175, 150],
    [120, 110, 105],
    [200, 190, 180],
    [140, 100, 85],
];

/// Fill the unpaved blocks with buildings: a coarse grid marks cells within the
/// setback of anything paved; the rest is cut into seeded rectangular lots.
fn place_buildings(g: &GroundMap, bbox: [f64; 4], cfg: &SceneConfig, solids: &mut Vec<Cuboid>) {
    let mut cell = cfg.building_cell_m.max(0.5);
    let cells = |cell: f64| {
        let n = |a: f64, b: f64| ((b - a) / cell).floor().clamp(0.0, 1e9) as usize;
        (n(bbox[0], bbox[2]), n(bbox[1], bbox[3]))
    };
    // A net of absurd extent gets a coarser grid, not an allocation that fails.
    while cells(cell).0.saturating_mul(cells(cell).1) > MAX_BUILDING_CELLS {
        cell *= 2.0;
    }
    let (nx, ny) = cells(cell);
    if nx == 0 || ny == 0 {
        return;
    }
    // Paved: any of 4 × 4 samples in the cell is not terrain (finer than any lane or
    // sidewalk is narrow).
    let mut paved = vec![false; nx * ny];
    for iy in 0..ny {
        for ix in 0..nx {
            let (x0, y0) = (bbox[0] + ix as f64 * cell, bbox[1] + iy as f64 * cell);
            paved[iy * nx + ix] = (0..16).any(|k| {
                let (sx, sy) = ((k % 4) as f64 + 0.5, (k / 4) as f64 + 0.5);
                g.class_at(x0 + sx * cell / 4.0, y0 + sy * cell / 4.0) != Class::Terrain
            });
        }
    }
    let r = (cfg.building_setback_m / cell).ceil() as i64;
    let mut blocked = vec![false; nx * ny];
    for iy in 0..ny as i64 {
        for ix in 0..nx as i64 {
            if !paved[iy as usize * nx + ix as usize] {
                continue;
            }
            for dy in -r..=r {
                for dx in -r..=r {
                    let (x, y) = (ix + dx, iy + dy);
                    if x >= 0 && y >= 0 && (x as usize) < nx && (y as usize) < ny {
                        blocked[y as usize * nx + x as usize] = true;
                    }
                }
            }
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed ^ 0x6275_696c_6469_6e67);
    let lot = |rng: &mut ChaCha8Rng| {
        let (a, b) = (
            cfg.lot_min_m.min(cfg.lot_max_m),
            cfg.lot_max_m.max(cfg.lot_min_m),
        );
        ((rng.gen_range(a..=b) / cell).round() as usize).max(1)
    };
    let min_side = (4.0 / cell).ceil() as usize;
    let mut taken = blocked;
    for iy in 0..ny {
        for ix in 0..nx {
            if taken[iy * nx + ix] {
                continue;
            }
            let (want_w, want_h) = (lot(&mut rng), lot(&mut rng));
            let mut w = 0;
            while w < want_w && ix + w < nx && !taken[iy * nx + ix + w] {
                w += 1;
            }
            let mut h = 1;
            while h < want_h && iy + h < ny && (ix..ix + w).all(|x| !taken[(iy + h) * nx + x]) {
                h += 1;
            }
            for y in iy..iy + h {
                for x in ix..ix + w {
                    taken[y * nx + x] = true;
                }
            }
            let empty = rng.gen_bool(cfg.empty_lot_fraction.clamp(0.0, 1.0));
            let height = rng.gen_range(
                cfg.building_height_min_m.min(cfg.building_height_max_m)
                    ..=cfg.building_height_max_m.max(cfg.building_height_min_m),
            );
            let color = FACADES[rng.gen_range(0..FACADES.len())];
            if empty || w < min_side || h < min_side {
                continue;
            }
            // Half a metre of yard between neighbouring buildings.
            let (sx, sy) = (w as f64 * cell - 1.0, h as f64 * cell - 1.0);
            let c = Point2::new(
                bbox[0] + (ix as f64 + w as f64 / 2.0) * cell,
                bbox[1] + (iy as f64 + h as f64 / 2.0) * cell,
            );
            solids.push(Cuboid::standing(
                c,
                0.0,
                [sx, sy, height],
                0.0,
                Class::Building,
                color,
            ));
        }
    }
}

/// Ground height of a class of surface, metres.
pub fn surface_height(class: Class) -> f64 {
    if class == Class::Sidewalk {
        SIDEWALK_HEIGHT_M
    } else {
        0.0
    }
}
