//! Transfuser's waypoint controller (cvpr2021 `control_pid`, TAT.md "Control"): the
//! agent's waypoints (ego frame, x forward, y left, 0.5 s apart) become a steer /
//! throttle / brake command through a turn PID on the angle to an aim point and a
//! speed PID on the (clipped) speed shortfall.
//!
//! Every constant is a field of [`ControllerConfig`], whose `Default` is the paper's.
//! Unlike Transfuser's code, no frame flip is needed: waypoints are already
//! forward/left, and `steer > 0` means turn left (see [`crate::control`]).

use super::pid::{Pid, PidGains};
use crate::geom::Point2;
use crate::units::MetersPerSecond;

/// The controller's constants. `Default` = TAT.md "Control" (Transfuser cvpr2021's
/// `GlobalConfig`, with AIM's / Transfuser 2022's `brake_speed`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerConfig {
    /// Turn PID, on the aim angle as a fraction of [`Self::angle_norm_deg`]. Transfuser
    /// `turn_KP/KI/KD` 1.25 / 0.75 / 0.3, `turn_n` 40 steps (cvpr2021).
    pub turn: PidGains,
    /// Speed PID, on the speed shortfall in m/s. Transfuser `speed_KP/KI/KD`
    /// 5.0 / 0.5 / 1.0, `speed_n` 40 steps (cvpr2021).
    pub speed: PidGains,
    /// Waypoints per second of predicted time, Hz: the waypoints are 0.5 s apart, so
    /// the distance between the first two times this rate is the desired speed in
    /// m/s. Transfuser's unnamed `2.0`.
    pub waypoint_rate_hz: f64,
    /// Brake when the desired speed is below this, m/s. 0.4 in AIM (cvpr2021) and all
    /// Transfuser 2022 models, TAT.md; Transfuser cvpr2021 used 0.1.
    pub brake_speed: f64,
    /// Brake when speed / desired speed exceeds this (dimensionless). Transfuser 1.1.
    pub brake_ratio: f64,
    /// The speed shortfall fed to the speed PID is clipped to [0, this], m/s.
    /// Transfuser `clip_delta` 0.25.
    pub clip_delta: f64,
    /// Throttle is clipped to [0, this] (fraction of full throttle). Transfuser 0.75.
    pub max_throttle: f64,
    /// Below this speed the aim angle is taken as 0 (no steering at standstill), m/s.
    /// Transfuser 0.01.
    pub min_steer_speed: f64,
    /// The aim angle, in degrees, is divided by this before the turn PID: 90° of aim
    /// angle is a unit error. Transfuser 90.
    pub angle_norm_deg: f64,
    /// Also take the aim angle as 0 while braking (Transfuser 2022 does; cvpr2021 and
    /// TAT.md do not). Default `false`.
    pub zero_angle_when_braking: bool,
}

impl Default for ControllerConfig {
    fn default() -> Self {
        Self {
            turn: PidGains {
                kp: 1.25,
                ki: 0.75,
                kd: 0.3,
                window: 40,
            },
            speed: PidGains {
                kp: 5.0,
                ki: 0.5,
                kd: 1.0,
                window: 40,
            },
            waypoint_rate_hz: 2.0,
            brake_speed: 0.4,
            brake_ratio: 1.1,
            clip_delta: 0.25,
            max_throttle: 0.75,
            min_steer_speed: 0.01,
            angle_norm_deg: 90.0,
            zero_angle_when_braking: false,
        }
    }
}

/// A driving command for one step.
///
/// Invariant kept by every constructor here: `brake` implies `throttle == 0`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Control {
    /// Normalised steering in [-1, 1]; **positive = turn left** (counter-clockwise).
    /// ±1 is the vehicle's maximum road-wheel angle. CARLA's sign is the opposite.
    pub steer: f64,
    /// Throttle in [0, 1] (fraction of full throttle).
    pub throttle: f64,
    /// Full brake (Transfuser's brake is 0 or 1).
    pub brake: bool,
}

/// Transfuser agents zero a brake output below this (fraction of full brake).
pub const BRAKE_DEADBAND: f64 = 0.05;

impl Control {
    /// Stand still: full brake, no throttle, wheels straight.
    pub const STOP: Control = Control {
        steer: 0.0,
        throttle: 0.0,
        brake: true,
    };

    /// A command from continuous outputs (e.g. CILRS's steer / throttle / brake
    /// heads), with Transfuser's agent post-processing (cvpr2021
    /// `transfuser_agent.py`): a brake below [`BRAKE_DEADBAND`] is none, and a
    /// throttle larger than the brake cancels the brake. Steer and throttle are
    /// clipped to their ranges; any non-finite input gives [`Control::STOP`].
    pub fn from_continuous(steer: f64, throttle: f64, brake: f64) -> Control {
        if !(steer.is_finite() && throttle.is_finite() && brake.is_finite()) {
            return Control::STOP;
        }
        let throttle = throttle.clamp(0.0, 1.0);
        let brake = brake >= BRAKE_DEADBAND && throttle <= brake;
        Control {
            steer: steer.clamp(-1.0, 1.0),
            throttle: if brake { 0.0 } else { throttle },
            brake,
        }
    }

    /// This command clipped to the valid ranges, with the brake invariant restored;
    /// a non-finite steer or throttle gives [`Control::STOP`].
    pub fn sanitized(self) -> Control {
        if !(self.steer.is_finite() && self.throttle.is_finite()) {
            return Control::STOP;
        }
        Control {
            steer: self.steer.clamp(-1.0, 1.0),
            throttle: if self.brake {
                0.0
            } else {
                self.throttle.clamp(0.0, 1.0)
            },
            brake: self.brake,
        }
    }
}

/// What the controller computed on its way to a [`Control`] (Transfuser's metadata),
/// for logs and plots.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlInfo {
    /// The aim point (ego frame, metres): the mean of the first two waypoints.
    pub aim: Point2,
    /// Desired speed from the waypoint spacing, m/s.
    pub desired_speed: f64,
    /// The turn PID's input: aim angle / `angle_norm_deg` (positive = left).
    pub angle: f64,
    /// The speed PID's input: clipped speed shortfall, m/s.
    pub delta: f64,
    /// Whether the waypoints were usable; `false` means the command is
    /// [`Control::STOP`] and neither PID was stepped.
    pub valid: bool,
}

/// Transfuser's waypoint controller, one per ego. Step it once per simulation step.
#[derive(Clone, Debug)]
pub struct WaypointController {
    config: ControllerConfig,
    turn: Pid,
    speed: Pid,
}

impl WaypointController {
    pub fn new(config: ControllerConfig) -> Self {
        Self {
            config,
            turn: Pid::new(config.turn),
            speed: Pid::new(config.speed),
        }
    }

    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// Forget both PIDs' history (a new episode).
    pub fn reset(&mut self) {
        self.turn.reset();
        self.speed.reset();
    }

    /// The command for `waypoints` (ego frame: x forward, y left, metres, 0.5 s
    /// apart, nearest first) at the ego's current `speed`.
    ///
    /// Fewer than two waypoints, a non-finite one among the first two, or a
    /// non-finite speed give [`Control::STOP`] without stepping the PIDs.
    pub fn step(&mut self, waypoints: &[Point2], speed: MetersPerSecond) -> Control {
        self.step_with_info(waypoints, speed).0
    }

    /// [`Self::step`], also returning the intermediate values.
    pub fn step_with_info(
        &mut self,
        waypoints: &[Point2],
        speed: MetersPerSecond,
    ) -> (Control, ControlInfo) {
        self.step_inner(waypoints, speed, None)
    }

    /// [`Self::step`] with the desired speed forced to `desired` m/s whatever the
    /// waypoints' spacing (Transfuser 2022's creep: a model that stands still
    /// predicts waypoints bunched at the ego, whose spacing asks for no speed); the
    /// aim, and so the steering, still comes from the waypoints.
    pub fn step_forced(
        &mut self,
        waypoints: &[Point2],
        speed: MetersPerSecond,
        desired: MetersPerSecond,
    ) -> Control {
        self.step_inner(waypoints, speed, Some(desired.0)).0
    }

    fn step_inner(
        &mut self,
        waypoints: &[Point2],
        speed: MetersPerSecond,
        forced_desired: Option<f64>,
    ) -> (Control, ControlInfo) {
        let c = &self.config;
        let v = speed.0;
        let usable = waypoints.len() >= 2
            && waypoints[..2]
                .iter()
                .all(|w| w.x.is_finite() && w.y.is_finite())
            && v.is_finite();
        if !usable {
            let info = ControlInfo {
                aim: Point2::origin(),
                desired_speed: 0.0,
                angle: 0.0,
                delta: 0.0,
                valid: false,
            };
            return (Control::STOP, info);
        }
        let (w0, w1) = (waypoints[0], waypoints[1]);
        let aim = nalgebra::center(&w0, &w1);

        let desired_speed = forced_desired.unwrap_or((w1 - w0).norm() * c.waypoint_rate_hz);
        // Short-circuits before the division when the desired speed is (near) zero.
        let brake = desired_speed < c.brake_speed || v / desired_speed > c.brake_ratio;
        let delta = (desired_speed - v).clamp(0.0, c.clip_delta);
        let throttle = self.speed.step(delta).clamp(0.0, c.max_throttle);

        // Ego frame is x forward, y left: atan2(left, forward) is positive to the left.
        let mut angle = aim.y.atan2(aim.x).to_degrees() / c.angle_norm_deg;
        if v < c.min_steer_speed || (brake && c.zero_angle_when_braking) {
            angle = 0.0;
        }
        let steer = self.turn.step(angle).clamp(-1.0, 1.0);

        let control = Control {
            steer,
            throttle: if brake { 0.0 } else { throttle },
            brake,
        };
        let info = ControlInfo {
            aim,
            desired_speed,
            angle,
            delta,
            valid: true,
        };
        (control, info)
    }
}

impl Default for WaypointController {
    fn default() -> Self {
        Self::new(ControllerConfig::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four waypoints `spacing` metres apart straight ahead.
    fn straight(spacing: f64) -> Vec<Point2> {
        (1..=4)
            .map(|k| Point2::new(spacing * k as f64, 0.0))
            .collect()
    }

    fn mps(v: f64) -> MetersPerSecond {
        MetersPerSecond(v)
    }

    #[test]
    fn default_is_the_papers() {
        let c = ControllerConfig::default();
        assert_eq!(
            (c.turn.kp, c.turn.ki, c.turn.kd, c.turn.window),
            (1.25, 0.75, 0.3, 40)
        );
        assert_eq!(
            (c.speed.kp, c.speed.ki, c.speed.kd, c.speed.window),
            (5.0, 0.5, 1.0, 40)
        );
        assert_eq!(c.waypoint_rate_hz, 2.0);
        assert_eq!((c.brake_speed, c.brake_ratio), (0.4, 1.1));
        assert_eq!((c.clip_delta, c.max_throttle), (0.25, 0.75));
    }

    #[test]
    fn standstill_with_waypoints_ahead_accelerates_at_max_throttle() {
        let mut ctl = WaypointController::default();
        let (c, info) = ctl.step_with_info(&straight(2.0), mps(0.0));
        assert_eq!(info.desired_speed, 4.0);
        assert_eq!(info.delta, 0.25);
        // 5·0.25 + 0.5·0.25/40 + 1.0·0.25 = 1.503 → clipped to 0.75.
        assert_eq!(c.throttle, 0.75);
        assert!(!c.brake);
        assert_eq!(c.steer, 0.0);
    }

    #[test]
    fn first_step_steer_is_the_turn_pid_of_the_aim_angle() {
        let mut ctl = WaypointController::default();
        // Aim = mean of (3, 3) and (5, 5) = (4, 4): 45° to the left, angle 0.5.
        let wps = [Point2::new(3.0, 3.0), Point2::new(5.0, 5.0)];
        let (c, info) = ctl.step_with_info(&wps, mps(3.0));
        assert!((info.angle - 0.5).abs() < 1e-12);
        let expected = 1.25 * 0.5 + 0.75 * 0.5 / 40.0 + 0.3 * 0.5;
        assert!((c.steer - expected).abs() < 1e-12, "{}", c.steer);
    }

    #[test]
    fn steer_is_positive_to_the_left_and_symmetric() {
        let left = [Point2::new(4.0, 1.0), Point2::new(8.0, 3.0)];
        let right = [Point2::new(4.0, -1.0), Point2::new(8.0, -3.0)];
        let l = WaypointController::default().step(&left, mps(4.0));
        let r = WaypointController::default().step(&right, mps(4.0));
        assert!(l.steer > 0.0 && r.steer < 0.0, "{l:?} {r:?}");
        assert_eq!(l.steer, -r.steer);
    }

    #[test]
    fn no_steering_at_standstill() {
        let left = [Point2::new(4.0, 2.0), Point2::new(8.0, 6.0)];
        let c = WaypointController::default().step(&left, mps(0.005));
        assert_eq!(c.steer, 0.0);
    }

    #[test]
    fn brakes_on_slow_desired_speed_or_overspeed() {
        // Desired 0.3 m/s < 0.4.
        let c = WaypointController::default().step(&straight(0.15), mps(0.0));
        assert!(c.brake && c.throttle == 0.0, "{c:?}");
        // Desired 4 m/s, driving 4.5: ratio 1.125 > 1.1.
        let c = WaypointController::default().step(&straight(2.0), mps(4.5));
        assert!(c.brake && c.throttle == 0.0, "{c:?}");
        // Driving 4.3: ratio 1.075, no brake, no shortfall so no throttle yet.
        let c = WaypointController::default().step(&straight(2.0), mps(4.3));
        assert!(!c.brake && c.throttle == 0.0, "{c:?}");
        // All waypoints at the origin: desired 0.
        let c = WaypointController::default().step(&[Point2::origin(); 4], mps(5.0));
        assert!(c.brake);
    }

    #[test]
    fn zero_angle_when_braking_is_an_option() {
        let stop_left = [Point2::new(0.1, 0.1), Point2::new(0.1, 0.1)];
        let c = WaypointController::default().step(&stop_left, mps(3.0));
        assert!(c.brake && c.steer > 0.0, "{c:?}");
        let cfg = ControllerConfig {
            zero_angle_when_braking: true,
            ..ControllerConfig::default()
        };
        let c = WaypointController::new(cfg).step(&stop_left, mps(3.0));
        assert!(c.brake && c.steer == 0.0, "{c:?}");
    }

    #[test]
    fn unusable_input_stops_without_touching_the_pids() {
        let mut ctl = WaypointController::default();
        let nan = [Point2::new(f64::NAN, 0.0), Point2::new(2.0, 0.0)];
        assert_eq!(ctl.step(&nan, mps(3.0)), Control::STOP);
        assert_eq!(ctl.step(&straight(2.0)[..1], mps(3.0)), Control::STOP);
        assert_eq!(ctl.step(&straight(2.0), mps(f64::NAN)), Control::STOP);
        let wps = [Point2::new(3.0, 1.0), Point2::new(6.0, 2.5)];
        let fresh = WaypointController::default().step(&wps, mps(2.0));
        assert_eq!(ctl.step(&wps, mps(2.0)), fresh);
    }

    #[test]
    fn continuous_outputs_are_post_processed_like_transfusers_agent() {
        // Brake below the dead-band is none.
        let c = Control::from_continuous(0.1, 0.0, 0.04);
        assert!(!c.brake);
        // Throttle above the brake cancels it.
        let c = Control::from_continuous(0.0, 0.6, 0.5);
        assert!(!c.brake && c.throttle == 0.6);
        // A real brake wins and zeroes the throttle.
        let c = Control::from_continuous(0.0, 0.3, 0.5);
        assert!(c.brake && c.throttle == 0.0);
        // Clipping and NaN.
        assert_eq!(Control::from_continuous(-3.0, 2.0, 0.0).steer, -1.0);
        assert_eq!(Control::from_continuous(0.0, f64::NAN, 0.0), Control::STOP);
        let s = Control {
            steer: 2.0,
            throttle: 0.5,
            brake: true,
        }
        .sanitized();
        assert_eq!((s.steer, s.throttle), (1.0, 0.0));
    }
}
