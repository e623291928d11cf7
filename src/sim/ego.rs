//! The ego in a running SUMO: the TraCI steps that put it there and keep it there —
//! insert it on a one-edge route, subscribe to what it must see (the traffic lights,
//! the vehicles and persons around it), place it every tick with moveToXY and step.
//! An episode and `bench traci` take the same steps through this one type.
//!
//! Positions sent to SUMO are the ego's **front-bumper centre** and a **navigation
//! heading** (degrees, 0 = north, clockwise), converted from the vehicle model's pose
//! (box centre, ENU yaw) by [`Pose2::to_sumo_front`]. Distances in metres.

use crate::geom::{Point2, Pose2};
use crate::traci::constants::{TL_RED_YELLOW_GREEN_STATE, VAR_POSITION};
use crate::traci::subscription::{subscribe, subscribe_context, Domain};
use crate::traci::vehicle::{self, AddVehicle, KeepRoute, MoveToXY};
use crate::traci::{route, trafficlight, Batch, Client, TraciError};
use crate::units::Meters;

/// `vehicle.remove` reason: vaporized.
const REMOVE_VAPORIZED: i8 = 3;

/// The ego as SUMO knows it.
#[derive(Clone, Debug)]
pub struct EgoLink {
    /// The ego's SUMO id.
    pub id: String,
    /// Body length (moveToXY takes the front bumper, the vehicle model the centre).
    pub length: Meters,
    /// moveToXY's match threshold, metres: SUMO searches lanes within this radius at
    /// every placement, so it is kept small (the ego is on or near a lane).
    pub match_threshold_m: f64,
}

impl EgoLink {
    /// Insert the ego at the start of `edge` (a one-edge route of its own, SUMO's
    /// driving models off: it goes where it is placed), of vehicle type `type_id`
    /// (`None`: SUMO's default type).
    pub async fn insert(
        &self,
        c: &mut Client,
        edge: &str,
        type_id: Option<&str>,
    ) -> Result<(), TraciError> {
        let route_id = format!("{}_route", self.id);
        c.call(route::add(&route_id, &[edge])).await?;
        let mut add = AddVehicle::on_route(&route_id);
        if let Some(t) = type_id {
            add.type_id = t;
        }
        add.depart_pos = "0";
        c.call(vehicle::add(&self.id, add)).await?;
        c.call(vehicle::set_speed_mode(&self.id, 0)).await?;
        c.call(vehicle::set_lane_change_mode(&self.id, 0)).await?;
        Ok(())
    }

    /// Subscribe to every traffic light's state; returns their ids.
    pub async fn subscribe_lights(c: &mut Client) -> Result<Vec<String>, TraciError> {
        let tls = c.call(trafficlight::id_list()).await?;
        for t in &tls {
            c.call(subscribe(
                Domain::TRAFFIC_LIGHT,
                t,
                &[TL_RED_YELLOW_GREEN_STATE],
            ))
            .await?;
        }
        Ok(tls)
    }

    /// Subscribe to the vehicles and the persons within `range_m` of the ego (it must
    /// be in the net, i.e. placed and stepped once). Results come back keyed by
    /// (ego, domain).
    pub async fn subscribe_context(
        &self,
        c: &mut Client,
        range_m: f64,
        vehicle_vars: &[u8],
        person_vars: &[u8],
    ) -> Result<(), TraciError> {
        for (domain, vars) in [
            (Domain::VEHICLE, vehicle_vars),
            (Domain::PERSON, person_vars),
        ] {
            c.call(subscribe_context(
                Domain::VEHICLE,
                &self.id,
                domain,
                range_m,
                vars,
            ))
            .await?;
        }
        Ok(())
    }

    /// The moveToXY of the ego's front bumper at `front`, heading `nav_deg`.
    pub fn move_to(&self, front: Point2, nav_deg: f64) -> MoveToXY<'static> {
        MoveToXY {
            match_threshold: self.match_threshold_m,
            ..MoveToXY::new(front.x, front.y, nav_deg, KeepRoute::EXACT)
        }
    }

    /// Queue the ego's placement at `pose` (box centre, ENU yaw).
    pub fn place(&self, b: &mut Batch<'_>, pose: &Pose2) {
        let (front, nav) = pose.to_sumo_front(self.length);
        b.push(vehicle::move_to_xy(&self.id, self.move_to(front, nav.0)));
    }

    /// Place the ego at `pose` and step, in one message.
    pub async fn place_and_step(&self, c: &mut Client, pose: &Pose2) -> Result<(), TraciError> {
        let mut b = c.batch();
        self.place(&mut b, pose);
        b.step();
        b.send().await.map(drop)
    }

    /// The ego appears in running traffic: remove the vehicles of its context closer
    /// than `radius_m` to `pose` (as the leaderboard spawns the ego on a free spot, so
    /// nobody starts inside it or rams it before it can move), placing the ego and
    /// stepping in the same message. Returns the ids removed (none: no message).
    pub async fn clear_spawn(
        &self,
        c: &mut Client,
        pose: &Pose2,
        radius_m: f64,
    ) -> Result<Vec<String>, TraciError> {
        let too_close: Vec<String> = c
            .subscriptions()
            .context(Domain::VEHICLE, &self.id, Domain::VEHICLE)
            .map(|ctx| {
                ctx.objects
                    .iter()
                    .filter(|(id, v)| {
                        id.as_str() != self.id
                            && v.point2(VAR_POSITION)
                                .is_some_and(|p| (p - pose.position()).norm() < radius_m)
                    })
                    .map(|(id, _)| id.clone())
                    .collect()
            })
            .unwrap_or_default();
        if !too_close.is_empty() {
            let mut b = c.batch();
            for id in &too_close {
                b.push(vehicle::remove(id, REMOVE_VAPORIZED));
            }
            self.place(&mut b, pose);
            b.step();
            b.send().await?;
        }
        Ok(too_close)
    }
}
