//! The infraction kinds, the leaderboard's penalty table pinned to a named version,
//! and the route scores built from them.
//!
//! Scores follow CARLA leaderboard 1.0 (`leaderboard/utils/statistics_manager.py`,
//! final `leaderboard-1.0` branch): the infraction penalty IP is a [`Fraction`] that
//! starts at 1 and is multiplied by one factor per event; route completion RC is a
//! [`Percent`]; the driving score is `DS = max(RC · IP, 0)`, a [`Percent`]. The two
//! ratio types stay distinct so a percentage cannot be used where a fraction is meant
//! (the per-km bug fixed upstream in carla-simulator/leaderboard PR #76).
//!
//! The factors changed between leaderboard releases (an early upstream copy used
//! 0.50/0.70/0.80/0.90/0.95); [`LeaderboardVersion`] names the table in use, so a
//! result can always say which constants scored it.

use crate::units::{Fraction, Percent};
use serde::{Deserialize, Serialize};

/// The leaderboard release whose penalty table applies.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum LeaderboardVersion {
    /// CARLA leaderboard 1.0 (final `leaderboard-1.0` branch).
    #[default]
    V1_0,
}

impl LeaderboardVersion {
    /// The penalty table of this release.
    pub const fn penalties(self) -> &'static PenaltyTable {
        match self {
            LeaderboardVersion::V1_0 => &LEADERBOARD_1_0,
        }
    }
}

/// Multiplicative penalty factors (each in (0, 1]) of one leaderboard release.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PenaltyTable {
    /// `PENALTY_COLLISION_PEDESTRIAN`
    pub collision_pedestrian: f64,
    /// `PENALTY_COLLISION_VEHICLE`
    pub collision_vehicle: f64,
    /// `PENALTY_COLLISION_STATIC` (layout: curbs, buildings, props)
    pub collision_static: f64,
    /// `PENALTY_TRAFFIC_LIGHT` (red light)
    pub traffic_light: f64,
    /// `PENALTY_STOP` (stop sign)
    pub stop: f64,
}

/// Leaderboard 1.0's factors. Outside-route-lanes scales by `1 − pct/100`; route
/// deviation, agent blocked and route timeout end the route with no factor.
pub const LEADERBOARD_1_0: PenaltyTable = PenaltyTable {
    collision_pedestrian: 0.50,
    collision_vehicle: 0.60,
    collision_static: 0.65,
    traffic_light: 0.70,
    stop: 0.80,
};

/// What happened: the leaderboard's `TrafficEventType`s that reach a route record.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum InfractionKind {
    CollisionPedestrian,
    CollisionVehicle,
    /// `COLLISION_STATIC`: the ego left the paved area (see `criteria`).
    CollisionLayout,
    RedLight,
    StopSign,
    /// Emitted once, when the route ends, with the share of the route driven outside.
    OutsideRouteLanes,
    RouteDeviation,
    VehicleBlocked,
    RouteTimeout,
}

impl InfractionKind {
    /// Every kind, in the (sorted) order of the record's `infractions` keys.
    pub const ALL: [InfractionKind; 9] = [
        InfractionKind::CollisionLayout,
        InfractionKind::CollisionPedestrian,
        InfractionKind::CollisionVehicle,
        InfractionKind::OutsideRouteLanes,
        InfractionKind::RedLight,
        InfractionKind::RouteDeviation,
        InfractionKind::RouteTimeout,
        InfractionKind::StopSign,
        InfractionKind::VehicleBlocked,
    ];

    /// Every kind in the leaderboard's table order (`global_record`'s labels, the
    /// paper's Table 2): collisions, red lights, stop signs, off-road, deviations,
    /// timeouts, blocked.
    pub const TABLE_ORDER: [InfractionKind; 9] = [
        InfractionKind::CollisionPedestrian,
        InfractionKind::CollisionVehicle,
        InfractionKind::CollisionLayout,
        InfractionKind::RedLight,
        InfractionKind::StopSign,
        InfractionKind::OutsideRouteLanes,
        InfractionKind::RouteDeviation,
        InfractionKind::RouteTimeout,
        InfractionKind::VehicleBlocked,
    ];

    /// The key of this kind in a record's `infractions`.
    pub const fn key(self) -> &'static str {
        match self {
            InfractionKind::CollisionPedestrian => "collisions_pedestrian",
            InfractionKind::CollisionVehicle => "collisions_vehicle",
            InfractionKind::CollisionLayout => "collisions_layout",
            InfractionKind::RedLight => "red_light",
            InfractionKind::StopSign => "stop_infraction",
            InfractionKind::OutsideRouteLanes => "outside_route_lanes",
            InfractionKind::RouteDeviation => "route_dev",
            InfractionKind::VehicleBlocked => "vehicle_blocked",
            InfractionKind::RouteTimeout => "route_timeout",
        }
    }
}

/// One infraction event.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Infraction {
    pub kind: InfractionKind,
    /// The leaderboard's message for it (what the record lists).
    pub message: String,
    /// Where the ego (or, for lights and stops, the stop line) was: net frame, metres;
    /// z is 0 (SUMO nets here are flat).
    pub location: [f64; 3],
    /// Simulation time, seconds.
    pub time: f64,
    /// For [`InfractionKind::OutsideRouteLanes`]: the share of the completed route
    /// driven outside, which sets its factor.
    pub percentage: Option<Percent>,
}

impl PenaltyTable {
    /// The factor one infraction multiplies the penalty by (1 for those that only
    /// end the route).
    pub fn factor(&self, infraction: &Infraction) -> Fraction {
        Fraction(match infraction.kind {
            InfractionKind::CollisionPedestrian => self.collision_pedestrian,
            InfractionKind::CollisionVehicle => self.collision_vehicle,
            InfractionKind::CollisionLayout => self.collision_static,
            InfractionKind::RedLight => self.traffic_light,
            InfractionKind::StopSign => self.stop,
            InfractionKind::OutsideRouteLanes => {
                1.0 - infraction.percentage.map(|p| p.0).unwrap_or(0.0) / 100.0
            }
            InfractionKind::RouteDeviation
            | InfractionKind::VehicleBlocked
            | InfractionKind::RouteTimeout => 1.0,
        })
    }

    /// The infraction penalty IP of a route: the product of every event's factor,
    /// in event order (as the leaderboard multiplies them).
    pub fn infraction_penalty<'a>(
        &self,
        infractions: impl IntoIterator<Item = &'a Infraction>,
    ) -> Fraction {
        Fraction(
            infractions
                .into_iter()
                .fold(1.0, |ip, i| ip * self.factor(i).0),
        )
    }
}

/// The driving score `DS = max(RC · IP, 0)`.
pub fn driving_score(route_completion: Percent, penalty: Fraction) -> Percent {
    Percent((route_completion.0 * penalty.0).max(0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn event(kind: InfractionKind) -> Infraction {
        Infraction {
            kind,
            message: String::new(),
            location: [0.0; 3],
            time: 0.0,
            percentage: None,
        }
    }

    #[test]
    fn leaderboard_1_0_table() {
        let t = LeaderboardVersion::V1_0.penalties();
        let f = |k| t.factor(&event(k)).0;
        assert_eq!(f(InfractionKind::CollisionPedestrian), 0.50);
        assert_eq!(f(InfractionKind::CollisionVehicle), 0.60);
        assert_eq!(f(InfractionKind::CollisionLayout), 0.65);
        assert_eq!(f(InfractionKind::RedLight), 0.70);
        assert_eq!(f(InfractionKind::StopSign), 0.80);
        for k in [
            InfractionKind::RouteDeviation,
            InfractionKind::VehicleBlocked,
            InfractionKind::RouteTimeout,
        ] {
            assert_eq!(f(k), 1.0, "{k:?} ends the route without a factor");
        }
    }

    #[test]
    fn vehicle_and_red_light_at_rc_80() {
        let t = &LEADERBOARD_1_0;
        let evs = [
            event(InfractionKind::CollisionVehicle),
            event(InfractionKind::RedLight),
        ];
        let ip = t.infraction_penalty(&evs);
        assert!((ip.0 - 0.42).abs() < 1e-12, "{ip:?}");
        let ds = driving_score(Percent(80.0), ip);
        assert!((ds.0 - 33.6).abs() < 1e-9, "{ds:?}");
    }

    #[test]
    fn outside_lanes_scales_by_share() {
        let mut e = event(InfractionKind::OutsideRouteLanes);
        e.percentage = Some(Percent(10.0));
        let ip = LEADERBOARD_1_0.infraction_penalty([&e, &event(InfractionKind::StopSign)]);
        assert!((ip.0 - 0.9 * 0.8).abs() < 1e-12, "{ip:?}");
    }

    #[test]
    fn keys_are_sorted_like_the_json() {
        let keys: Vec<&str> = InfractionKind::ALL.iter().map(|k| k.key()).collect();
        let mut sorted = keys.clone();
        sorted.sort();
        assert_eq!(keys, sorted);
        assert_eq!(keys.len(), 9);
    }
}
