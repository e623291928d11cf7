//! The edge domain (get 0xaa, set 0xca).

use super::constants::*;
use super::request::{DomainApi, Get};

type Dom = DomainApi<CMD_GET_EDGE_VARIABLE, CMD_SET_EDGE_VARIABLE>;

/// The ids of all edges (internal ones included).
pub fn id_list() -> Get<'static, Vec<String>> {
    Dom::id_list()
}
/// Vehicles on the edge in the last step.
pub fn last_step_vehicle_ids(id: &str) -> Get<'_, Vec<String>> {
    Dom::get(LAST_STEP_VEHICLE_ID_LIST, id)
}
/// Persons on the edge in the last step.
pub fn last_step_person_ids(id: &str) -> Get<'_, Vec<String>> {
    Dom::get(LAST_STEP_PERSON_ID_LIST, id)
}
/// Mean speed in the last step (m/s).
pub fn last_step_mean_speed(id: &str) -> Get<'_, f64> {
    Dom::get(LAST_STEP_MEAN_SPEED, id)
}
