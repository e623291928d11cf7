//! The vehicle type domain (get 0xa5, set 0xc5): sizes live here (also for person types).

use super::constants::*;
use super::request::{DomainApi, Get};

type Dom = DomainApi<CMD_GET_VEHICLETYPE_VARIABLE, CMD_SET_VEHICLETYPE_VARIABLE>;

/// The ids of all types.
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
/// Height (m).
pub fn height(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_HEIGHT, id)
}
/// Minimum gap (m).
pub fn min_gap(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_MINGAP, id)
}
/// Maximum speed (m/s).
pub fn max_speed(id: &str) -> Get<'_, f64> {
    Dom::get(VAR_MAXSPEED, id)
}
/// Vehicle class.
pub fn vehicle_class(id: &str) -> Get<'_, String> {
    Dom::get(VAR_VEHICLECLASS, id)
}
