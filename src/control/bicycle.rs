//! A kinematic bicycle model: how the ego moves under a [`Control`].
//!
//! State: the pose of the vehicle's **centre** (world frame, ENU yaw), its speed
//! along the heading and its road-wheel steering angle (positive = left). The
//! centre-of-mass slip-angle formulation is used (Rajamani, "Vehicle Dynamics and
//! Control", §2.2; also Transfuser 2022's `EgoModel`):
//!
//! ```text
//! β  = atan(lr / (lf + lr) · tan δ)        slip angle at the centre
//! ẋ  = v cos(ψ + β),  ẏ = v sin(ψ + β)
//! ψ̇  = v / lr · sin β
//! v̇  = throttle · a_max − c₁ v − c₂ v²     (or −a_brake − c₁ v − c₂ v² when braking)
//! ```
//!
//! Each call integrates `dt` in [`BicycleParams::substeps`] equal sub-steps. Within a
//! sub-step the steering angle first moves towards its command (rate limited), then
//! the speed follows constant acceleration (stopping exactly at zero, never
//! reversing) and the centre moves along the exact circular arc of constant β and ψ̇.
//! A constant steer thus gives an exact circle and a constant brake the exact
//! stopping distance, whatever the step.
//!
//! Units: metres, seconds, radians, m/s. Deterministic: the same state, control and
//! `dt` give the same bits.

use super::controller::Control;
use crate::geom::Pose2;
use crate::units::{Radians, Seconds};

/// The vehicle's geometry and powertrain. `Default` is a mid-size car (4.6 m long,
/// CARLA's Lincoln MKZ-like), chosen for tat-sumo, not fitted to any data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BicycleParams {
    /// Distance from the centre to the front axle, metres (`lf`).
    pub front_axle_m: f64,
    /// Distance from the centre to the rear axle, metres (`lr`).
    pub rear_axle_m: f64,
    /// Road-wheel angle at steer = ±1, radians.
    pub max_steer_angle_rad: f64,
    /// Fastest change of the road-wheel angle, rad/s.
    pub steer_rate_rad_s: f64,
    /// Acceleration at full throttle before resistance, m/s².
    pub max_accel_m_s2: f64,
    /// Deceleration at full brake before resistance, m/s².
    pub brake_decel_m_s2: f64,
    /// Resistance proportional to speed (rolling, drivetrain), 1/s: `c₁` in
    /// `c₁ v` m/s².
    pub drag_linear_per_s: f64,
    /// Aerodynamic resistance, 1/m: `c₂` in `c₂ v²` m/s².
    pub drag_quadratic_per_m: f64,
    /// Speed is capped here, m/s.
    pub max_speed_m_s: f64,
    /// Sub-steps per [`KinematicBicycle::step`] (at least 1).
    pub substeps: u32,
}

impl Default for BicycleParams {
    fn default() -> Self {
        Self {
            // 2.8 m wheelbase, axles symmetric about the centre of a 4.6 m car.
            front_axle_m: 1.4,
            rear_axle_m: 1.4,
            max_steer_angle_rad: 35f64.to_radians(),
            // Lock to lock (±35°) in about one second.
            steer_rate_rad_s: 70f64.to_radians(),
            max_accel_m_s2: 3.0,
            brake_decel_m_s2: 8.0,
            // Together 0.45 m/s² at 10 m/s, 2.85 m/s² at 30 m/s (top speed ≈ 31 m/s).
            drag_linear_per_s: 0.02,
            drag_quadratic_per_m: 0.0025,
            max_speed_m_s: 30.0,
            substeps: 5,
        }
    }
}

impl BicycleParams {
    /// Wheelbase `lf + lr`, metres.
    pub fn wheelbase_m(&self) -> f64 {
        self.front_axle_m + self.rear_axle_m
    }
}

/// The ego's motion state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EgoState {
    /// Centre of the vehicle, world frame; ENU yaw wrapped into (−π, π].
    pub pose: Pose2,
    /// Speed along the heading, m/s, never negative.
    pub speed: f64,
    /// Road-wheel steering angle, radians, **positive = left**.
    pub steer_angle: f64,
}

impl EgoState {
    /// At rest at `pose`, wheels straight.
    pub fn at_rest(pose: Pose2) -> Self {
        Self {
            pose,
            speed: 0.0,
            steer_angle: 0.0,
        }
    }
}

/// The kinematic bicycle model (stateless apart from its parameters).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct KinematicBicycle {
    pub params: BicycleParams,
}

impl KinematicBicycle {
    pub fn new(params: BicycleParams) -> Self {
        Self { params }
    }

    /// Advance `state` by `dt` under `control` (sanitised first: a non-finite command
    /// is a full stop). `steer` ±1 commands ±[`BicycleParams::max_steer_angle_rad`];
    /// braking ignores the throttle. A non-positive or non-finite `dt` does nothing.
    pub fn step(&self, state: &mut EgoState, control: &Control, dt: Seconds) {
        if !(dt.0.is_finite() && dt.0 > 0.0) {
            return;
        }
        let p = &self.params;
        let control = control.sanitized();
        let n = p.substeps.max(1);
        let h = dt.0 / n as f64;
        let target = control.steer * p.max_steer_angle_rad;
        for _ in 0..n {
            // Steering towards its command, rate limited.
            let max_change = p.steer_rate_rad_s * h;
            state.steer_angle += (target - state.steer_angle).clamp(-max_change, max_change);

            // Speed under constant acceleration over the sub-step.
            let v0 = state.speed;
            let resist = p.drag_linear_per_s * v0 + p.drag_quadratic_per_m * v0 * v0;
            let push = if control.brake {
                -p.brake_decel_m_s2
            } else {
                control.throttle * p.max_accel_m_s2
            };
            let a = push - resist;
            let (v1, ds) = if v0 + a * h >= 0.0 {
                let v1 = v0 + a * h;
                (v1, 0.5 * (v0 + v1) * h)
            } else {
                // Stops within the sub-step: v0 / |a| seconds, v0² / 2|a| metres.
                (0.0, 0.5 * v0 * v0 / -a)
            };
            state.speed = v1.min(p.max_speed_m_s);
            let ds = ds.min(p.max_speed_m_s * h);

            // Pose along the arc of constant slip angle and curvature.
            let tan_delta = state.steer_angle.tan();
            let beta = (p.rear_axle_m / p.wheelbase_m() * tan_delta).atan();
            // ψ̇ / v = sin β / lr = cos β · tan δ / (lf + lr).
            let dyaw = ds * beta.cos() * tan_delta / p.wheelbase_m();
            let half = 0.5 * dyaw;
            // Chord of the arc: length ds·sin(half)/half, direction ψ + β + half.
            let chord = if half.abs() > 1e-9 {
                ds * half.sin() / half
            } else {
                ds
            };
            let dir = state.pose.yaw + beta + half;
            state.pose.x += chord * dir.cos();
            state.pose.y += chord * dir.sin();
            state.pose.yaw = Radians(state.pose.yaw + dyaw).wrapped().0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::controller::WaypointController;
    use crate::geom::{Point2, PolyLine};
    use crate::units::MetersPerSecond;
    use std::f64::consts::FRAC_PI_2;

    const DT: Seconds = Seconds(0.05);

    fn no_drag() -> BicycleParams {
        BicycleParams {
            drag_linear_per_s: 0.0,
            drag_quadratic_per_m: 0.0,
            ..BicycleParams::default()
        }
    }

    fn cruise(steer: f64) -> Control {
        Control {
            steer,
            throttle: 0.0,
            brake: false,
        }
    }

    #[test]
    fn straight_line_at_constant_speed() {
        let car = KinematicBicycle::new(no_drag());
        let mut s = EgoState {
            speed: 10.0,
            ..EgoState::at_rest(Pose2::new(1.0, 2.0, FRAC_PI_2))
        };
        for _ in 0..40 {
            car.step(&mut s, &cruise(0.0), DT);
        }
        // 2 s at 10 m/s north.
        assert!(
            (s.pose.y - 22.0).abs() < 1e-9 && (s.pose.x - 1.0).abs() < 1e-9,
            "{s:?}"
        );
        assert_eq!(s.speed, 10.0);
    }

    #[test]
    fn constant_steer_drives_the_bicycle_circle() {
        let p = no_drag();
        let car = KinematicBicycle::new(p);
        let steer = 0.5;
        let delta = steer * p.max_steer_angle_rad;
        let mut s = EgoState {
            speed: 5.0,
            steer_angle: delta,
            ..EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0))
        };
        // Rear axle circle radius L / tan δ; the centre's is √(R² + lr²).
        let r_rear = p.wheelbase_m() / delta.tan();
        let r_centre = (r_rear * r_rear + p.rear_axle_m * p.rear_axle_m).sqrt();
        // Turning left from heading east: the circle's centre is to the left of the rear axle.
        let rear = |s: &EgoState| s.pose.position() - s.pose.forward() * p.rear_axle_m;
        let c = rear(&s) + nalgebra::Vector2::new(0.0, r_rear);
        for _ in 0..400 {
            car.step(&mut s, &cruise(steer), DT);
            assert!(((rear(&s) - c).norm() - r_rear).abs() < 1e-9);
            assert!(((s.pose.position() - c).norm() - r_centre).abs() < 1e-9);
        }
        assert!(s.pose.yaw.abs() <= std::f64::consts::PI);
    }

    #[test]
    fn braking_from_10_m_s_stops_in_v2_over_2a() {
        let p = no_drag();
        let car = KinematicBicycle::new(p);
        let mut s = EgoState {
            speed: 10.0,
            ..EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0))
        };
        let mut steps = 0;
        while s.speed > 0.0 {
            car.step(&mut s, &Control::STOP, DT);
            steps += 1;
        }
        let expected = 10.0 * 10.0 / (2.0 * p.brake_decel_m_s2);
        assert!((s.pose.x - expected).abs() < 1e-9, "{}", s.pose.x);
        // 1.25 s to stop: the 25th step is the one that stops.
        assert_eq!(steps, 25);
        // Drag only shortens it.
        let mut d = EgoState {
            speed: 10.0,
            ..EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0))
        };
        for _ in 0..40 {
            KinematicBicycle::default().step(&mut d, &Control::STOP, DT);
        }
        assert!(d.speed == 0.0 && d.pose.x < expected && d.pose.x > 0.9 * expected);
    }

    #[test]
    fn never_reverses() {
        let car = KinematicBicycle::default();
        let mut s = EgoState {
            speed: 0.3,
            ..EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0))
        };
        let mut last_x = s.pose.x;
        for _ in 0..100 {
            car.step(&mut s, &Control::STOP, DT);
            assert!(s.speed >= 0.0 && s.pose.x >= last_x);
            last_x = s.pose.x;
        }
        assert_eq!(s.speed, 0.0);
        // Coasting at rest stays at rest.
        car.step(&mut s, &cruise(0.0), DT);
        assert_eq!((s.speed, s.pose.x), (0.0, last_x));
    }

    #[test]
    fn steering_is_rate_limited() {
        let p = BicycleParams::default();
        let car = KinematicBicycle::new(p);
        let mut s = EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0));
        car.step(&mut s, &cruise(1.0), DT);
        assert!((s.steer_angle - p.steer_rate_rad_s * DT.0).abs() < 1e-12);
        for _ in 0..100 {
            car.step(&mut s, &cruise(-1.0), DT);
        }
        assert!((s.steer_angle + p.max_steer_angle_rad).abs() < 1e-12);
        // Standing still does not move the car, however it steers.
        assert_eq!(s.pose, Pose2::new(0.0, 0.0, 0.0));
    }

    #[test]
    fn full_throttle_accelerates_then_saturates() {
        let car = KinematicBicycle::default();
        let mut s = EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0));
        let full = Control {
            steer: 0.0,
            throttle: 1.0,
            brake: false,
        };
        car.step(&mut s, &full, Seconds(1.0));
        // About 3 m/s after 1 s, a little less for resistance.
        assert!(s.speed > 2.9 && s.speed < 3.0, "{}", s.speed);
        for _ in 0..2000 {
            car.step(&mut s, &full, DT);
        }
        assert!(
            s.speed <= car.params.max_speed_m_s && s.speed > 25.0,
            "{}",
            s.speed
        );
    }

    #[test]
    fn deterministic_to_the_bit() {
        let run = || {
            let car = KinematicBicycle::default();
            let mut s = EgoState::at_rest(Pose2::new(3.0, -7.0, 0.4));
            for k in 0..500 {
                let c = Control {
                    steer: (k as f64 * 0.037).sin(),
                    throttle: 0.6,
                    brake: k % 97 == 0,
                };
                car.step(&mut s, &c, DT);
            }
            s
        };
        let (a, b) = (run(), run());
        assert_eq!(a.pose.x.to_bits(), b.pose.x.to_bits());
        assert_eq!(a.pose.y.to_bits(), b.pose.y.to_bits());
        assert_eq!(a.pose.yaw.to_bits(), b.pose.yaw.to_bits());
        assert_eq!(a.speed.to_bits(), b.speed.to_bits());
    }

    #[test]
    fn nan_control_is_a_stop() {
        let car = KinematicBicycle::default();
        let mut s = EgoState {
            speed: 5.0,
            ..EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0))
        };
        let bad = Control {
            steer: f64::NAN,
            throttle: 1.0,
            brake: false,
        };
        car.step(&mut s, &bad, DT);
        assert!(s.speed < 5.0 && s.pose.x.is_finite() && s.steer_angle == 0.0);
    }

    /// A straight 30 m east, a 90° left turn of radius 15 m, 40 m north.
    fn curved_path() -> PolyLine {
        let r = 15.0;
        let mut pts: Vec<Point2> = (0..=60).map(|k| Point2::new(k as f64 * 0.5, 0.0)).collect();
        for k in 1..=90 {
            let a = (k as f64).to_radians();
            pts.push(Point2::new(30.0 + r * a.sin(), r - r * a.cos()));
        }
        for k in 1..=80 {
            pts.push(Point2::new(30.0 + r, r + k as f64 * 0.5));
        }
        PolyLine::new(pts).expect("non-empty")
    }

    /// The tiny waypoint source of the closed-loop tests: 4 points 0.5 s apart at
    /// `speed` along `path` from the ego's projection, in the ego frame.
    fn waypoints(path: &PolyLine, ego: &Pose2, speed: f64) -> Vec<Point2> {
        let s0 = path.project(ego.position()).s;
        (1..=4)
            .map(|k| ego.world_to_ego(path.point_at(s0 + k as f64 * 0.5 * speed)))
            .collect()
    }

    #[test]
    fn closed_loop_follows_a_curve_and_stops_at_its_end() {
        let path = curved_path();
        let target = 6.0;
        let car = KinematicBicycle::default();
        let mut ctl = WaypointController::default();
        let mut s = EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0));
        let (mut max_off, mut curve_speeds) = (0.0f64, Vec::new());
        for _ in 0..(30.0 / DT.0) as usize {
            let wps = waypoints(&path, &s.pose, target);
            let c = ctl.step(&wps, MetersPerSecond(s.speed));
            car.step(&mut s, &c, DT);
            let proj = path.project(s.pose.position());
            max_off = max_off.max(proj.distance);
            if proj.s > 35.0 && proj.s < 50.0 {
                curve_speeds.push(s.speed);
            }
        }
        assert!(max_off < 0.5, "max offset {max_off}");
        assert!(!curve_speeds.is_empty());
        for v in &curve_speeds {
            assert!((v - target).abs() < 0.3, "speed {v} on the curve");
        }
        // Waypoints collapse at the path's end: the car brakes and stands near it.
        assert_eq!(s.speed, 0.0);
        let end = *path.points().last().unwrap();
        // It brakes once the first two waypoints crowd together (6 m before the end at
        // 0.5 s spacing and 6 m/s) and stops short of the end, never past it.
        let to_end = (s.pose.position() - end).norm();
        assert!(to_end < 5.0 && s.pose.y < end.y, "{s:?}");
    }

    #[test]
    fn closed_loop_stop_waypoints_bring_the_car_to_rest() {
        let car = KinematicBicycle::default();
        let mut ctl = WaypointController::default();
        let mut s = EgoState {
            speed: 8.0,
            ..EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0))
        };
        let stop = [Point2::origin(); 4];
        for _ in 0..60 {
            let c = ctl.step(&stop, MetersPerSecond(s.speed));
            assert!(c.brake);
            car.step(&mut s, &c, DT);
        }
        assert_eq!(s.speed, 0.0);
        // At most v²/2a (drag only shortens it).
        let bound = 8.0 * 8.0 / (2.0 * car.params.brake_decel_m_s2);
        assert!(s.pose.x <= bound && s.pose.x > 0.9 * bound, "{}", s.pose.x);
    }
}
