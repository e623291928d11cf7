//! The route domain (get 0xa6, set 0xc6).

use super::codec::Writer;
use super::constants::*;
use super::request::{DomainApi, Get, Set};

type Dom = DomainApi<CMD_GET_ROUTE_VARIABLE, CMD_SET_ROUTE_VARIABLE>;

/// The ids of all routes.
pub fn id_list() -> Get<'static, Vec<String>> {
    Dom::id_list()
}
/// The edges of a route.
pub fn edges(id: &str) -> Get<'_, Vec<String>> {
    Dom::get(VAR_EDGES, id)
}
/// Add a route `id` over `edges`.
pub fn add<'a, S: AsRef<str>>(
    id: &'a str,
    edges: &'a [S],
) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set_strings(ADD, id, edges)
}
