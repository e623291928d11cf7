//! The vehicle domain (get 0xa4, set 0xc4): one typed request builder per variable.
//!
//! Positions are in net coordinates (m) and name the **centre of the front bumper**;
//! angles are SUMO **navigation headings** (degrees, 0 = north, clockwise). Convert with
//! `crate::geom::Pose2::from_sumo_front` before using them as centre + ENU yaw.

use super::codec::{Color, Decode, DecodeError, Reader, Writer};
use super::constants::*;
use super::request::{DomainApi, Get, Param, Set};
use crate::geom::{Point2, Point3};

type Dom = DomainApi<CMD_GET_VEHICLE_VARIABLE, CMD_SET_VEHICLE_VARIABLE>;

/// The ids of all vehicles in the network.
pub fn id_list() -> Get<'static, Vec<String>> {
    Dom::id_list()
}
/// The number of vehicles in the network.
pub fn id_count() -> Get<'static, i32> {
    Dom::id_count()
}
/// Speed (m/s).
pub fn speed(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_SPEED, id)
}
/// Lateral speed (m/s).
pub fn lateral_speed(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_SPEED_LAT, id)
}
/// Acceleration in the previous step (m/s²).
pub fn acceleration(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_ACCELERATION, id)
}
/// Position of the front bumper's centre (m, net coordinates).
pub fn position(id: &str) -> Get<'_, Point2> {
    Dom::get(VAR_POSITION, id)
}
/// 3-D position of the front bumper's centre (m).
pub fn position3d(id: &str) -> Get<'_, Point3> {
    Dom::get(VAR_POSITION3D, id)
}
/// Heading (navigation degrees: 0 = north, clockwise).
pub fn angle(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_ANGLE, id)
}
/// Slope (degrees, positive uphill).
pub fn slope(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_SLOPE, id)
}
/// Length (m).
pub fn length(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_LENGTH, id)
}
/// Width (m).
pub fn width(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_WIDTH, id)
}
/// Height (m).
pub fn height(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_HEIGHT, id)
}
/// Minimum gap to the leader (m).
pub fn min_gap(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_MINGAP, id)
}
/// Vehicle type id.
pub fn type_id(id: &str) -> Get<'_, String> {
    Dom::get(VAR_TYPE, id)
}
/// Vehicle class (`passenger`, `bus`, ...).
pub fn vehicle_class(id: &str) -> Get<'_, String> {
    Dom::get(VAR_VEHICLECLASS, id)
}
/// Colour.
pub fn color(id: &str) -> Get<'_, Color> {
    Dom::get(VAR_COLOR, id)
}
/// Id of the edge the vehicle is on (kept when pushed off-road by moveToXY).
pub fn road_id(id: &str) -> Get<'_, String> {
    Dom::get(VAR_ROAD_ID, id)
}
/// Id of the lane the vehicle is on ("" when off-road).
pub fn lane_id(id: &str) -> Get<'_, String> {
    Dom::get(VAR_LANE_ID, id)
}
/// Index of the lane (0 = rightmost).
pub fn lane_index(id: &str) -> Get<'_, i32> {
    Dom::get(VAR_LANE_INDEX, id)
}
/// Distance of the front bumper from the lane's start (m).
pub fn lane_position(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_LANEPOSITION, id)
}
/// Lateral offset from the lane's centre line (m, positive left).
pub fn lateral_lane_position(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_LANEPOSITION_LAT, id)
}
/// Signal bitset (bit 0 right blinker, 1 left, 3 brake light, ...).
pub fn signals(id: &str) -> Get<'_, i32> {
    Dom::get(VAR_SIGNALS, id)
}
/// Route id.
pub fn route_id(id: &str) -> Get<'_, String> {
    Dom::get(VAR_ROUTE_ID, id)
}
/// Edges of the current route.
pub fn route(id: &str) -> Get<'_, Vec<String>> {
    Dom::get(VAR_EDGES, id)
}
/// Time spent waiting (speed < 0.1 m/s) since the last move (s).
pub fn waiting_time(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_WAITING_TIME, id)
}
/// Speed mode bitset.
pub fn speed_mode(id: &str) -> Get<'_, i32> {
    Dom::get(VAR_SPEEDSETMODE, id)
}
/// Lane change mode bitset.
pub fn lane_change_mode(id: &str) -> Get<'_, i32> {
    Dom::get(VAR_LANECHANGE_MODE, id)
}
/// Maximum speed (m/s).
pub fn max_speed(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_MAXSPEED, id)
}
/// The leader within `distance` m: `Some((id, gap m))`, `None` when there is none.
pub fn leader(id: &str, distance: f64) -> Get<'_, Option<Leader>> {
    Dom::get_with(VAR_LEADER, id, Param::Double(distance))
}
/// A generic parameter of the vehicle.
pub fn parameter<'a>(id: &'a str, key: &'a str) -> Get<'a, String> {
    Dom::parameter(id, key)
}

/// A leader: its id and the gap from this vehicle's front (+ minGap) to its back (m).
#[derive(Clone, Debug, PartialEq)]
pub struct Leader {
    pub id: String,
    pub gap: f64,
}

impl Decode for Option<Leader> {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.compound_of(2)?;
        let id: String = r.typed()?;
        let gap: f64 = r.typed()?;
        Ok((!id.is_empty()).then_some(Leader { id, gap }))
    }
}

// --- setters and commands ---------------------------------------------------------------

/// Hold this speed (m/s); −1 hands control back to the car-following model.
pub fn set_speed(id: &str, speed: f64) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set_f64(VAR_SPEED, id, speed)
}
/// Set the maximum speed (m/s).
pub fn set_max_speed(id: &str, speed: f64) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set_f64(VAR_MAXSPEED, id, speed)
}
/// Speed mode bitset (31 default; 32 all checks off; see the reference §1.6).
pub fn set_speed_mode(id: &str, mode: i32) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set_i32(VAR_SPEEDSETMODE, id, mode)
}
/// Lane change mode bitset (1621 default; 0 no autonomous changes).
pub fn set_lane_change_mode(id: &str, mode: i32) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set_i32(VAR_LANECHANGE_MODE, id, mode)
}
/// Signal bitset for one step (a negative value resets to the computed signals).
pub fn set_signals(id: &str, signals: i32) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set_i32(VAR_SIGNALS, id, signals)
}
/// Colour.
pub fn set_color(id: &str, c: Color) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set(VAR_COLOR, id, move |w: &mut Writer| w.typed_color(c))
}
/// Change the vehicle type.
pub fn set_type<'a>(id: &'a str, type_id: &'a str) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set_str(VAR_TYPE, id, type_id)
}
/// Replace the route by these edges (the first must be the current edge).
pub fn set_route<'a, S: AsRef<str>>(
    id: &'a str,
    edges: &'a [S],
) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set_strings(VAR_ROUTE, id, edges)
}
/// Change speed linearly to `speed` (m/s) over `duration` (s).
pub fn slow_down(id: &str, speed: f64, duration: f64) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set(CMD_SLOWDOWN, id, move |w: &mut Writer| {
        w.compound(2);
        w.typed_f64(speed);
        w.typed_f64(duration);
    })
}
/// Remove the vehicle (`reason`: 0 teleport, 1 parking, 2 arrived, 3 vaporized, 4 teleport-arrived).
pub fn remove(id: &str, reason: i8) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set(REMOVE, id, move |w: &mut Writer| w.typed_i8(reason))
}

/// How moveToXY may map the given position onto the network (a bitset).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeepRoute(pub i8);

impl KeepRoute {
    /// 0: map onto any edge; off-route the route becomes that edge.
    pub const ANY_EDGE: KeepRoute = KeepRoute(0);
    /// 1: map only onto edges of the current route.
    pub const ON_ROUTE: KeepRoute = KeepRoute(1);
    /// 2: exact x/y including lateral offset; may leave the network.
    pub const EXACT: KeepRoute = KeepRoute(2);
    /// 3: exact, but within the match threshold of the route.
    pub const EXACT_NEAR_ROUTE: KeepRoute = KeepRoute(3);
    /// Bit 2: ignore lane permissions.
    pub fn ignoring_permissions(self) -> KeepRoute {
        KeepRoute(self.0 | 4)
    }
}

/// The arguments of moveToXY.
#[derive(Clone, Copy, Debug)]
pub struct MoveToXY<'a> {
    /// Edge hint ("" = none).
    pub edge: &'a str,
    /// Lane hint (−1 = none).
    pub lane: i32,
    /// Front-bumper position (m).
    pub x: f64,
    pub y: f64,
    /// Navigation heading (degrees); `INVALID_DOUBLE_VALUE` takes the lane's angle.
    pub angle: f64,
    pub keep_route: KeepRoute,
    /// Largest distance to a lane that is still matched (m).
    pub match_threshold: f64,
}

impl<'a> MoveToXY<'a> {
    /// Place at (x, y) with heading `angle` and the given mapping mode, no edge hint,
    /// match threshold 100 m.
    pub fn new(x: f64, y: f64, angle: f64, keep_route: KeepRoute) -> Self {
        MoveToXY {
            edge: "",
            lane: -1,
            x,
            y,
            angle,
            keep_route,
            match_threshold: 100.0,
        }
    }
}

/// Place the vehicle at a position (compound of 7: edge, lane, x, y, angle, typed byte
/// keepRoute, match threshold). With `KeepRoute::EXACT` it must be placed every step.
pub fn move_to_xy<'a>(id: &'a str, m: MoveToXY<'a>) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set(MOVE_TO_XY, id, move |w: &mut Writer| {
        w.compound(7);
        w.typed_string(m.edge);
        w.typed_i32(m.lane);
        w.typed_f64(m.x);
        w.typed_f64(m.y);
        w.typed_f64(m.angle);
        w.typed_i8(m.keep_route.0);
        w.typed_f64(m.match_threshold);
    })
}

/// Move the vehicle to a position on a lane (m from the lane start).
pub fn move_to<'a>(id: &'a str, lane: &'a str, pos: f64) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set(VAR_MOVE_TO, id, move |w: &mut Writer| {
        w.compound(3);
        w.typed_string(lane);
        w.typed_f64(pos);
        w.typed_i32(0); // MOVE_AUTOMATIC
    })
}

/// The 12 string and 2 integer fields of vehicle.add (addFull). Defaults follow
/// SUMO's: type DEFAULT_VEHTYPE, depart "now", lane "first", pos "base", speed "0".
#[derive(Clone, Copy, Debug)]
pub struct AddVehicle<'a> {
    /// Route id; "" inserts on a random single-edge route.
    pub route: &'a str,
    pub type_id: &'a str,
    pub depart: &'a str,
    pub depart_lane: &'a str,
    pub depart_pos: &'a str,
    pub depart_speed: &'a str,
    pub arrival_lane: &'a str,
    pub arrival_pos: &'a str,
    pub arrival_speed: &'a str,
    pub from_taz: &'a str,
    pub to_taz: &'a str,
    pub line: &'a str,
    pub person_capacity: i32,
    pub person_number: i32,
}

impl<'a> AddVehicle<'a> {
    /// A vehicle on `route` with SUMO's defaults for everything else.
    pub fn on_route(route: &'a str) -> Self {
        AddVehicle {
            route,
            type_id: "DEFAULT_VEHTYPE",
            depart: "now",
            depart_lane: "first",
            depart_pos: "base",
            depart_speed: "0",
            arrival_lane: "current",
            arrival_pos: "max",
            arrival_speed: "current",
            from_taz: "",
            to_taz: "",
            line: "",
            person_capacity: 0,
            person_number: 0,
        }
    }
}

/// Add a vehicle (ADD_FULL: compound of 14).
pub fn add<'a>(id: &'a str, v: AddVehicle<'a>) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set(ADD_FULL, id, move |w: &mut Writer| {
        w.compound(14);
        for s in [
            v.route,
            v.type_id,
            v.depart,
            v.depart_lane,
            v.depart_pos,
            v.depart_speed,
            v.arrival_lane,
            v.arrival_pos,
            v.arrival_speed,
            v.from_taz,
            v.to_taz,
            v.line,
        ] {
            w.typed_string(s);
        }
        w.typed_i32(v.person_capacity);
        w.typed_i32(v.person_number);
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::traci::request::Request;

    fn message<R: Request>(r: R) -> Vec<u8> {
        let mut w = Writer::new();
        w.begin_message();
        r.encode(&mut w);
        w.finish_message().unwrap().to_vec()
    }

    #[test]
    fn reference_vectors() {
        assert_eq!(
            message(position("ego")),
            [0, 0, 0, 0x0e, 0x0a, 0xa4, 0x42, 0, 0, 0, 3, b'e', b'g', b'o']
        );
        assert_eq!(
            message(set_speed("ego", 5.0)),
            [
                0, 0, 0, 0x17, 0x13, 0xc4, 0x40, 0, 0, 0, 3, b'e', b'g', b'o', 0x0b, 0x40, 0x14, 0,
                0, 0, 0, 0, 0
            ]
        );
    }

    #[test]
    fn compound_layouts() {
        let b = message(move_to_xy(
            "e",
            MoveToXY::new(1.0, 2.0, 90.0, KeepRoute::EXACT),
        ));
        // header 4 + cmd 2 + var 1 + id 5, then compound tag + count 7
        assert_eq!(&b[12..17], &[0x0f, 0, 0, 0, 7]);
        // typed byte keepRoute = 2 right before the last typed double
        assert_eq!(&b[b.len() - 11..b.len() - 9], &[0x08, 2]);
        let b = message(add("v", AddVehicle::on_route("r0")));
        assert_eq!(&b[12..17], &[0x0f, 0, 0, 0, 14]);
        assert_eq!(b[5], 0xc4);
        assert_eq!(b[6], ADD_FULL);
        // 14 items: 12 strings then 2 ints
        let mut r = Reader::range(&b, 17, b.len());
        for _ in 0..12 {
            r.typed::<String>().unwrap();
        }
        assert_eq!(r.typed::<i32>().unwrap(), 0);
        assert_eq!(r.typed::<i32>().unwrap(), 0);
        assert!(r.is_empty());
    }

    #[test]
    fn leader_decodes_none_and_some() {
        let mut w = Writer::new();
        w.compound(2);
        w.typed_string("");
        w.typed_f64(-1.0);
        let b = w.as_bytes().to_vec();
        assert_eq!(Reader::new(&b).typed::<Option<Leader>>(), Ok(None));
        let mut w = Writer::new();
        w.compound(2);
        w.typed_string("v1");
        w.typed_f64(7.5);
        let b = w.as_bytes().to_vec();
        assert_eq!(
            Reader::new(&b).typed::<Option<Leader>>(),
            Ok(Some(Leader {
                id: "v1".into(),
                gap: 7.5
            }))
        );
    }
}
