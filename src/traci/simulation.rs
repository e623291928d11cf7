//! The simulation domain (get 0xab): time, demand, departures and arrivals, collisions.
//! Object id is always "".

use super::codec::{Decode, DecodeError, Reader};
use super::constants::*;
use super::request::{DomainApi, Get};
use crate::geom::Point2;

type Dom = DomainApi<CMD_GET_SIM_VARIABLE, CMD_SET_SIM_VARIABLE>;

/// Current simulation time (s).
pub fn time() -> Get<'static, f64> {
    Dom::get(VAR_TIME, "")
}
/// Step length (s).
pub fn delta_t() -> Get<'static, f64> {
    Dom::get(VAR_DELTA_T, "")
}
/// Vehicles that departed in the last step.
pub fn departed_ids() -> Get<'static, Vec<String>> {
    Dom::get(VAR_DEPARTED_VEHICLES_IDS, "")
}
/// Vehicles that arrived (or were removed) in the last step.
pub fn arrived_ids() -> Get<'static, Vec<String>> {
    Dom::get(VAR_ARRIVED_VEHICLES_IDS, "")
}
/// Vehicles loaded in the last step.
pub fn loaded_ids() -> Get<'static, Vec<String>> {
    Dom::get(VAR_LOADED_VEHICLES_IDS, "")
}
/// Persons that departed in the last step.
pub fn departed_person_ids() -> Get<'static, Vec<String>> {
    Dom::get(VAR_DEPARTED_PERSONS_IDS, "")
}
/// Persons that arrived in the last step.
pub fn arrived_person_ids() -> Get<'static, Vec<String>> {
    Dom::get(VAR_ARRIVED_PERSONS_IDS, "")
}
/// Vehicles that started a teleport in the last step.
pub fn teleport_starting_ids() -> Get<'static, Vec<String>> {
    Dom::get(VAR_TELEPORT_STARTING_VEHICLES_IDS, "")
}
/// Vehicles involved in a collision in the last step.
pub fn colliding_ids() -> Get<'static, Vec<String>> {
    Dom::get(VAR_COLLIDING_VEHICLES_IDS, "")
}
/// Vehicles that braked harder than their emergency deceleration in the last step.
pub fn emergency_stopping_ids() -> Get<'static, Vec<String>> {
    Dom::get(VAR_EMERGENCYSTOPPING_VEHICLES_IDS, "")
}
/// Vehicles waiting to be inserted.
pub fn pending_ids() -> Get<'static, Vec<String>> {
    Dom::get(VAR_PENDING_VEHICLES, "")
}
/// Vehicles in the net plus those still to come; 0 ⇒ the demand is exhausted.
pub fn min_expected_number() -> Get<'static, i32> {
    Dom::get(VAR_MIN_EXPECTED_VEHICLES, "")
}
/// The network's bounding box as `[(xmin, ymin), (xmax, ymax)]` (m).
pub fn net_boundary() -> Get<'static, Vec<Point2>> {
    Dom::get(VAR_NET_BOUNDING_BOX, "")
}
/// The collisions of the last step.
pub fn collisions() -> Get<'static, Vec<Collision>> {
    Dom::get(VAR_COLLISIONS, "")
}

/// One collision SUMO detected (vehicle–vehicle or vehicle–pedestrian).
#[derive(Clone, Debug, PartialEq)]
pub struct Collision {
    pub collider: String,
    pub victim: String,
    pub collider_type: String,
    pub victim_type: String,
    /// m/s.
    pub collider_speed: f64,
    /// m/s.
    pub victim_speed: f64,
    /// "collision", "frontal", "sharedLane", ...
    pub kind: String,
    pub lane: String,
    /// Position along the lane (m).
    pub pos: f64,
}

/// Compound: typed int n, then n × 9 typed values.
impl Decode for Vec<Collision> {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.compound()?;
        let n: i32 = r.typed()?;
        // Each collision takes at least 9 × 5 bytes.
        if n < 0 || n as usize > r.remaining() / 45 {
            return Err(DecodeError::BadLength {
                what: "collisions",
                len: n as i64,
                available: r.remaining(),
            });
        }
        let mut out = Vec::with_capacity(n as usize);
        for _ in 0..n {
            out.push(Collision {
                collider: r.typed()?,
                victim: r.typed()?,
                collider_type: r.typed()?,
                victim_type: r.typed()?,
                collider_speed: r.typed()?,
                victim_speed: r.typed()?,
                kind: r.typed()?,
                lane: r.typed()?,
                pos: r.typed()?,
            });
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::traci::codec::Writer;

    #[test]
    fn collisions_decode() {
        let mut w = Writer::new();
        w.compound(1 + 9);
        w.typed_i32(1);
        for s in ["a", "b", "t1", "t2"] {
            w.typed_string(s);
        }
        w.typed_f64(5.0);
        w.typed_f64(0.0);
        w.typed_string("collision");
        w.typed_string("E0_0");
        w.typed_f64(12.0);
        let b = w.as_bytes().to_vec();
        let c = Reader::new(&b).typed::<Vec<Collision>>().unwrap();
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].victim, "b");
        assert_eq!(c[0].collider_speed, 5.0);
        assert_eq!(c[0].pos, 12.0);
        // A count beyond the bytes present is an error.
        let mut w = Writer::new();
        w.compound(1);
        w.typed_i32(1000);
        let b = w.as_bytes().to_vec();
        assert!(Reader::new(&b).typed::<Vec<Collision>>().is_err());
    }
}
