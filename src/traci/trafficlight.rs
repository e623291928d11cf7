//! The traffic light domain (get 0xa2, set 0xc2).
//!
//! A state string has one character per link index: `r` red, `y` amber, `g` green
//! without priority, `G` green with priority, `s` right-turn-on-red, `u` red+amber,
//! `o` off (blinking), `O` off. Pedestrian crossings get their own link indices; read
//! them from [`controlled_links`] rather than assuming.

use super::codec::{Decode, DecodeError, Reader, Writer};
use super::constants::*;
use super::request::{DomainApi, Get, Set};

type Dom = DomainApi<CMD_GET_TL_VARIABLE, CMD_SET_TL_VARIABLE>;

/// The ids of all traffic lights.
pub fn id_list() -> Get<'static, Vec<String>> {
    Dom::id_list()
}
/// The current red-yellow-green state (one char per link index).
pub fn state(id: &str) -> Get<'_, String> {
    Dom::get(TL_RED_YELLOW_GREEN_STATE, id)
}
/// The current phase index.
pub fn phase(id: &str) -> Get<'_, i32> {
    Dom::get(TL_CURRENT_PHASE, id)
}
/// The current program id.
pub fn program(id: &str) -> Get<'_, String> {
    Dom::get(TL_CURRENT_PROGRAM, id)
}
/// The lane controlled by each link index.
pub fn controlled_lanes(id: &str) -> Get<'_, Vec<String>> {
    Dom::get(TL_CONTROLLED_LANES, id)
}
/// The links of each signal (link index): (from lane, to lane, via internal lane).
pub fn controlled_links(id: &str) -> Get<'_, Vec<Vec<Link>>> {
    Dom::get(TL_CONTROLLED_LINKS, id)
}
/// Absolute simulation time of the next switch (s).
pub fn next_switch(id: &str) -> Get<'_, f64> {
    Dom::get(TL_NEXT_SWITCH, id)
}
/// Time spent in the current phase (s).
pub fn spent_duration(id: &str) -> Get<'_, f64> {
    Dom::get(TL_SPENT_DURATION, id)
}
/// Set the state string (holds until the next phase change by program or TraCI).
pub fn set_state<'a>(id: &'a str, state: &'a str) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set_str(TL_RED_YELLOW_GREEN_STATE, id, state)
}
/// Switch to phase `index` of the current program.
pub fn set_phase(id: &str, index: i32) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set_i32(TL_PHASE_INDEX, id, index)
}
/// Switch program (`"off"` turns the light off).
pub fn set_program<'a>(id: &'a str, program: &'a str) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
    Dom::set_str(TL_PROGRAM, id, program)
}
/// Set the remaining duration of the current phase (s).
pub fn set_phase_duration(id: &str, seconds: f64) -> Set<'_, impl FnOnce(&mut Writer)> {
    Dom::set_f64(TL_PHASE_DURATION, id, seconds)
}

/// One controlled connection.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Link {
    pub from_lane: String,
    pub to_lane: String,
    pub via_lane: String,
}

/// Compound: typed int nSignals, then per signal typed int nLinks and nLinks × typed
/// string list `[from, to, via]`.
impl Decode for Vec<Vec<Link>> {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.compound()?;
        let n: i32 = r.typed()?;
        if n < 0 || n as usize > r.remaining() / 5 {
            return Err(DecodeError::BadLength {
                what: "signals",
                len: n as i64,
                available: r.remaining(),
            });
        }
        let mut out = Vec::with_capacity(n as usize);
        for _ in 0..n {
            let m: i32 = r.typed()?;
            if m < 0 || m as usize > r.remaining() / 5 {
                return Err(DecodeError::BadLength {
                    what: "links",
                    len: m as i64,
                    available: r.remaining(),
                });
            }
            let mut links = Vec::with_capacity(m as usize);
            for _ in 0..m {
                let l: Vec<String> = r.typed()?;
                let [from_lane, to_lane, via_lane]: [String; 3] =
                    l.try_into().map_err(|l: Vec<String>| {
                        DecodeError::Invalid(format!("link of {} lanes", l.len()))
                    })?;
                links.push(Link {
                    from_lane,
                    to_lane,
                    via_lane,
                });
            }
            out.push(links);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controlled_links_decode() {
        let mut w = Writer::new();
        w.compound(5);
        w.typed_i32(2);
        w.typed_i32(1);
        w.typed_string_list(&["A1A0_1", "A0B0_1", ":A0_0_0"]);
        w.typed_i32(0);
        let b = w.as_bytes().to_vec();
        let links = Reader::new(&b).typed::<Vec<Vec<Link>>>().unwrap();
        assert_eq!(links.len(), 2);
        assert_eq!(links[0][0].via_lane, ":A0_0_0");
        assert!(links[1].is_empty());
        let mut w = Writer::new();
        w.compound(3);
        w.typed_i32(1);
        w.typed_i32(1);
        w.typed_string_list(&["a", "b"]);
        let b = w.as_bytes().to_vec();
        assert!(Reader::new(&b).typed::<Vec<Vec<Link>>>().is_err());
    }
}
