//! Building the tick's [`World`] from SUMO's subscription results.

use crate::geom::{Point2, Pose2};
use crate::traci::constants::*;
use crate::traci::subscription::{Domain, SubscriptionResults, Vars};
use crate::units::{Meters, NavHeadingDeg, Seconds};
use crate::world::{Actor, ActorKind, Ego, World};
use std::collections::BTreeMap;

/// Variables of the ego's vehicle context subscription.
pub const CONTEXT_VARS_VEHICLE: [u8; 8] = [
    VAR_POSITION,
    VAR_ANGLE,
    VAR_SPEED,
    VAR_LENGTH,
    VAR_WIDTH,
    VAR_HEIGHT,
    VAR_TYPE,
    VAR_VEHICLECLASS,
];
/// Variables of the ego's person context subscription.
pub const CONTEXT_VARS_PERSON: [u8; 6] = [
    VAR_POSITION,
    VAR_ANGLE,
    VAR_SPEED,
    VAR_LENGTH,
    VAR_WIDTH,
    VAR_TYPE,
];

/// Default height of a pedestrian when SUMO gives none, metres.
const PEDESTRIAN_HEIGHT_M: f64 = 1.75;

fn actor(id: &str, v: &Vars, kind: ActorKind) -> Option<Actor> {
    let front: Point2 = v.point2(VAR_POSITION)?;
    let length = v
        .f64(VAR_LENGTH)
        .unwrap_or(if kind == ActorKind::Pedestrian {
            0.3
        } else {
            4.5
        });
    let heading = v.f64(VAR_ANGLE).unwrap_or(0.0);
    let kind = match (kind, v.str(VAR_VEHICLECLASS)) {
        (ActorKind::Vehicle, Some("bicycle")) => ActorKind::Bicycle,
        (k, _) => k,
    };
    Some(Actor {
        id: id.to_string(),
        kind,
        type_id: v.str(VAR_TYPE).unwrap_or("").to_string(),
        pose: Pose2::from_sumo_front(front, NavHeadingDeg(heading), Meters(length)),
        speed: v.f64(VAR_SPEED).unwrap_or(0.0),
        length,
        width: v
            .f64(VAR_WIDTH)
            .unwrap_or(if kind == ActorKind::Pedestrian {
                0.5
            } else {
                1.8
            }),
        height: v.f64(VAR_HEIGHT).unwrap_or(PEDESTRIAN_HEIGHT_M),
    })
}

/// The world at `time`: the ego as tat-sumo's vehicle model has it, the actors of the
/// ego's two context subscriptions (vehicles, persons; the ego itself left out), the
/// states of the subscribed traffic lights.
pub fn world_from_subscriptions(
    time: Seconds,
    ego_id: &str,
    ego: Ego,
    subs: &SubscriptionResults,
) -> World {
    let mut actors = Vec::new();
    for (domain, kind) in [
        (Domain::VEHICLE, ActorKind::Vehicle),
        (Domain::PERSON, ActorKind::Pedestrian),
    ] {
        if let Some(ctx) = subs.context(Domain::VEHICLE, ego_id, domain) {
            for (id, v) in &ctx.objects {
                if id != ego_id {
                    actors.extend(actor(id, v, kind));
                }
            }
        }
    }
    actors.sort_by(|a, b| a.id.cmp(&b.id));
    let mut lights = BTreeMap::new();
    for (id, v) in subs.objects(Domain::TRAFFIC_LIGHT) {
        if let Some(s) = v.str(TL_RED_YELLOW_GREEN_STATE) {
            lights.insert(id.to_string(), s.to_string());
        }
    }
    World {
        time,
        ego,
        actors,
        lights,
    }
}
