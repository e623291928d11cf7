//! The person domain (get 0xae, set 0xce). Positions are the person's centre-front
//! point (m); angles are navigation headings (degrees, 0 = north, clockwise). Read a
//! person's size from its type (libsumo 1.28 mislabels it, see DESIGN pitfalls).

use super::codec::Writer;
use super::constants::*;
use super::request::{DomainApi, Get, Set};
use crate::geom::{Point2, Point3};

type Dom = DomainApi<CMD_GET_PERSON_VARIABLE, CMD_SET_PERSON_VARIABLE>;

/// The ids of all persons in the network.
pub fn id_list() -> Get<'static, Vec<String>> {
    Dom::id_list()
}
/// The number of persons.
pub fn id_count() -> Get<'static, i32> {
    Dom::id_count()
}
/// Position (m).
pub fn position(id: &str) -> Get<'_, Point2> {
    Dom::get(VAR_POSITION, id)
}
/// 3-D position (m).
pub fn position3d(id: &str) -> Get<'_, Point3> {
    Dom::get(VAR_POSITION3D, id)
}
/// Heading (navigation degrees).
pub fn angle(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_ANGLE, id)
}
/// Speed (m/s).
pub fn speed(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_SPEED, id)
}
/// Length (m).
pub fn length(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_LENGTH, id)
}
/// Width (m).
pub fn width(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_WIDTH, id)
}
/// Type id.
pub fn type_id(id: &str) -> Get<'_, String> {
    Dom::get(VAR_TYPE, id)
}
/// Edge id (sidewalk, crossing or walking area edges included).
pub fn road_id(id: &str) -> Get<'_, String> {
    Dom::get(VAR_ROAD_ID, id)
}
/// Lane id.
pub fn lane_id(id: &str) -> Get<'_, String> {
    Dom::get(VAR_LANE_ID, id)
}
/// Distance along the lane (m).
pub fn lane_position(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_LANEPOSITION, id)
}
/// Waiting time (s).
pub fn waiting_time(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_WAITING_TIME, id)
}
/// The next edge of the walk ("" when none).
pub fn next_edge(id: &str) -> Get<'_, String> {
    Dom::get(VAR_NEXT_EDGE, id)
}
/// The vehicle the person rides in ("" when walking).
pub fn vehicle(id: &str) -> Get<'_, String> {
    Dom::get(VAR_VEHICLE, id)
}

/// Add a person at `pos` m along `edge`, departing `depart` s (DEPARTFLAG_NOW = now).
/// Append a stage afterwards, or the person vanishes on departure.
pub fn add<'a>(
    id: &'a str,
    edge: &'a str,
    pos: f64,
    depart: f64,
    type_id: &'a str,
) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set(ADD, id, move |w: &mut Writer| {
        w.compound(4);
        w.typed_string(type_id);
        w.typed_string(edge);
        w.typed_f64(depart);
        w.typed_f64(pos);
    })
}

/// Append a walk over `edges` ending `arrival_pos` m along the last one
/// (duration / speed −1 = computed).
pub fn append_walking_stage<'a, S: AsRef<str>>(
    id: &'a str,
    edges: &'a [S],
    arrival_pos: f64,
) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set(APPEND_STAGE, id, move |w: &mut Writer| {
        w.compound(6);
        w.typed_i32(STAGE_WALKING);
        w.typed_string_list(edges);
        w.typed_f64(arrival_pos);
        w.typed_f64(-1.0);
        w.typed_f64(-1.0);
        w.typed_string("");
    })
}

/// Remove the person (reason as for vehicles; 3 = vaporized).
pub fn remove(id: &str, reason: i8) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set(REMOVE, id, move |w: &mut Writer| w.typed_i8(reason))
}

/// Place the person at (x, y) (compound of 6: edge hint, x, y, angle, typed byte
/// keepRoute, match threshold 100 m).
pub fn move_to_xy(
    id: &str,
    x: f64,
    y: f64,
    angle: f64,
    keep_route: super::vehicle::KeepRoute,
) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set(MOVE_TO_XY, id, move |w: &mut Writer| {
        w.compound(6);
        w.typed_string("");
        w.typed_f64(x);
        w.typed_f64(y);
        w.typed_f64(angle);
        w.typed_i8(keep_route.0);
        w.typed_f64(100.0);
    })
}

/// Set the walking speed (m/s).
pub fn set_speed(id: &str, speed: f64) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set_f64(VAR_SPEED, id, speed)
}
