//! Scoring routes with the CARLA leaderboard 1.0's metrics: pure library code (no
//! TraCI, no SUMO process). A runner (`sim`) builds a [`World`](crate::world::World)
//! each tick and feeds it to [`RouteCriteria`]; when the route ends it turns the
//! criteria into a [`RouteRecord`], adds it to [`Results`] (the leaderboard's
//! checkpoint file, `results.json`) and writes [`summary_markdown`] beside it.
//!
//! - [`penalty`]: infraction kinds, the penalty table pinned to
//!   [`LeaderboardVersion::V1_0`], IP and DS.
//! - [`criteria`]: the per-tick criteria (route completion, collisions, red lights,
//!   stop signs, outside route lanes, route deviation, blocked, timeout).
//! - [`record`]: route and global records, per-km rates, results.json read/write/merge.
//! - [`summary`]: summary.md for people.
//! - [`py_json`]: JSON as Python's `json.dump(indent=4, sort_keys=True)` writes it (a
//!   serde_json formatter), for results.json.
//!
//! Units: metres, seconds (simulation time unless named `duration_system`), m/s.
//! Frame: the net's (ENU, metres); yaws are ENU radians.
//!
//! ```no_run
//! # fn demo(net: &tat_sumo::net::Net, route: &tat_sumo::scenario::PlannedRoute,
//! #         spec: &tat_sumo::scenario::RouteSpec, ticks: Vec<tat_sumo::world::World>) -> Result<(), tat_sumo::score::ResultsError> {
//! use tat_sumo::score::{FinishInfo, Results, RouteCriteria};
//! use tat_sumo::units::{Meters, Seconds};
//! let mut criteria = RouteCriteria::new(net, route);
//! for world in &ticks {
//!     let out = criteria.tick(world);
//!     if out.terminate.is_some() {
//!         break;
//!     }
//! }
//! let record = criteria.finish(FinishInfo {
//!     index: 0,
//!     route_length: Meters(spec.keypoint_length()),
//!     duration_system: Seconds(12.5),
//!     failure: None,
//! });
//! let path = std::path::Path::new("out/results.json");
//! let mut results = Results::read_or_new(path, 32)?;
//! results.upsert(record);
//! results.write(path)?;
//! # Ok(()) }
//! ```

pub mod criteria;
pub mod penalty;
pub mod py_json;
pub mod record;
pub mod summary;

pub use criteria::{FinishInfo, RouteCriteria, TickOutcome};
pub use penalty::{
    driving_score, Infraction, InfractionKind, LeaderboardVersion, PenaltyTable, LEADERBOARD_1_0,
};
pub use record::{
    merge, GlobalMeta, GlobalRecord, Infractions, Results, ResultsError, RouteMeta, RouteRecord,
    RouteStatus, Scores, StdDev,
};
pub use summary::summary_markdown;

/// `str(x)` of a Python float: the shortest representation that round-trips, always
/// with a decimal point or an exponent (`0.0`, `12.5`, `1e-05`, `1e+16`).
pub(crate) fn py_float(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 {
        return if x.is_sign_negative() {
            "-0.0".into()
        } else {
            "0.0".into()
        };
    }
    let exp = x.abs().log10().floor() as i32;
    // Python switches to exponent notation below 1e-4 and from 1e16 on.
    let sci = format!("{x:e}"); // shortest digits, e.g. "1.5e-5"
    let e: i32 = sci
        .split_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(exp);
    if (-4..16).contains(&e) {
        let s = format!("{x}");
        if s.contains('.') {
            s
        } else {
            format!("{s}.0")
        }
    } else {
        let (m, _) = sci.split_once('e').unwrap_or((&sci, ""));
        let sign = if e < 0 { '-' } else { '+' };
        format!("{m}e{sign}{:02}", e.abs())
    }
}

/// `round(x, digits)` of Python for a float (correctly rounded from the exact binary
/// value, as Python does).
pub(crate) fn py_round(x: f64, digits: usize) -> f64 {
    format!("{x:.digits$}").parse().unwrap_or(x)
}

/// `(x=…, y=…, z=…)` with each coordinate as Python's `round(v, 3)` prints.
pub(crate) fn py_location(p: [f64; 3]) -> String {
    format!(
        "(x={}, y={}, z={})",
        py_float(py_round(p[0], 3)),
        py_float(py_round(p[1], 3)),
        py_float(py_round(p[2], 3))
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn python_float_strings() {
        for (x, want) in [
            (0.0, "0.0"),
            (-0.0, "-0.0"),
            (12.5, "12.5"),
            (100.0, "100.0"),
            (0.1 + 0.2, "0.30000000000000004"),
            (1e-5, "1e-05"),
            (0.0001, "0.0001"),
            (1e16, "1e+16"),
            (123456789012345.0, "123456789012345.0"),
        ] {
            assert_eq!(py_float(x), want, "{x}");
        }
        assert_eq!(py_float(py_round(2.0004, 3)), "2.0");
        assert_eq!(py_float(py_round(-1.23456, 3)), "-1.235");
        assert_eq!(py_location([1.0, -2.5, 0.0]), "(x=1.0, y=-2.5, z=0.0)");
    }
}

#[cfg(test)]
mod criteria_tests;
#[cfg(test)]
mod record_tests;
