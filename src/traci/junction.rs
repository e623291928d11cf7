//! The junction domain (get 0xa9).

use super::constants::*;
use super::request::{DomainApi, Get};
use crate::geom::Point2;

type Dom = DomainApi<CMD_GET_JUNCTION_VARIABLE, CMD_SET_JUNCTION_VARIABLE>;

/// The ids of all junctions.
pub fn id_list() -> Get<'static, Vec<String>> {
    Dom::id_list()
}
/// Centre position (m).
pub fn position(id: &str) -> Get<'_, Point2> {
    Dom::get(VAR_POSITION, id)
}
/// Outline (m).
pub fn shape(id: &str) -> Get<'_, Vec<Point2>> {
    Dom::get(VAR_SHAPE, id)
}
