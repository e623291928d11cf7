//! The lane domain (get 0xa3, set 0xc3). Lane ids are `<edge>_<index>`.

use super::codec::Writer;
use super::constants::*;
use super::request::{DomainApi, Get, Set};
use crate::geom::Point2;

type Dom = DomainApi<CMD_GET_LANE_VARIABLE, CMD_SET_LANE_VARIABLE>;

/// The ids of all lanes.
pub fn id_list() -> Get<'static, Vec<String>> {
    Dom::id_list()
}
/// Length (m).
pub fn length(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_LENGTH, id)
}
/// Width (m).
pub fn width(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_WIDTH, id)
}
/// Speed limit (m/s).
pub fn max_speed(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_MAXSPEED, id)
}
/// Centre-line shape (m).
pub fn shape(id: &str) -> Get<'_, Vec<Point2>> {
    Dom::get(VAR_SHAPE, id)
}
/// The edge of this lane.
pub fn edge_id(id: &str) -> Get<'_, String> {
    Dom::get(LANE_EDGE_ID, id)
}
/// Number of outgoing links.
pub fn link_number(id: &str) -> Get<'_, u8> {
    Dom::get(LANE_LINK_NUMBER, id)
}
/// Vehicles on the lane in the last step.
pub fn last_step_vehicle_ids(id: &str) -> Get<'_, Vec<String>> {
    Dom::get(LAST_STEP_VEHICLE_ID_LIST, id)
}
/// Set the speed limit (m/s).
pub fn set_max_speed(id: &str, v: f64) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set_f64(VAR_MAXSPEED, id, v)
}
