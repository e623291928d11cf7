//! The expert's constants: speeds, gaps, decelerations, look-aheads, waits. Units in
//! each field's name (m, s, m/s, m/s², degrees).

use crate::control::ControllerConfig;

/// The expert's constants. `Default` is tuned for the tat-sumo towns (urban, 20 Hz).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExpertConfig {
    /// Cruise speed cap, m/s; lane speed limits apply below it.
    pub cruise_speed_m_s: f64,
    /// Largest lateral acceleration in curves, m/s²: `v ≤ √(a · R)`.
    pub max_lateral_accel_m_s2: f64,
    /// Half-window of the route used to estimate curvature, metres.
    pub curvature_window_m: f64,
    /// Speed cap on junction-internal lanes that turn (left, right, U-turn), m/s.
    pub turn_speed_m_s: f64,
    /// Comfortable deceleration of every stopping profile, m/s².
    pub comfort_decel_m_s2: f64,
    /// The hardest deceleration the expert counts on when deciding whether it can
    /// still stop for a red light or a yield before the line, m/s². Beyond it, it
    /// goes on (stopping would leave it in the junction).
    pub hard_decel_m_s2: f64,
    /// Acceleration the planned waypoints assume, m/s² (the vehicle model reaches
    /// about 2.2 m/s² at the controller's 0.75 throttle cap).
    pub plan_accel_m_s2: f64,
    /// Deceleration limit of the planned waypoints, m/s² (the vehicle's full brake).
    pub plan_decel_m_s2: f64,
    /// Time between waypoints, seconds (the controller assumes 0.5 s).
    pub waypoint_dt_s: f64,
    /// How many waypoints to emit.
    pub num_waypoints: usize,
    /// Integration step of the planned trajectory, seconds.
    pub plan_step_s: f64,
    /// The corridor's half width is the ego's half width plus this, metres.
    pub corridor_margin_m: f64,
    /// The corridor reaches at least this far ahead of the ego's centre, metres...
    pub lookahead_min_m: f64,
    /// ... and at least this many seconds at the current speed plus the stopping
    /// distance, seconds.
    pub lookahead_time_s: f64,
    /// Actors farther than this from the ego are ignored, metres.
    pub detection_radius_m: f64,
    /// Standstill gap kept behind a vehicle (ego front to its rear), metres.
    pub vehicle_gap_m: f64,
    /// Time gap added to the standstill gap, seconds × ego speed.
    pub time_gap_s: f64,
    /// Gap kept to a pedestrian or bicycle in the corridor, metres.
    pub pedestrian_gap_m: f64,
    /// How far ahead pedestrians' and bicycles' paths are predicted, seconds.
    pub pedestrian_predict_s: f64,
    /// How far ahead crossing vehicles' paths are predicted, seconds.
    pub vehicle_predict_s: f64,
    /// Step of those predictions, seconds.
    pub predict_step_s: f64,
    /// A vehicle whose heading differs from the route's by more than this is
    /// crossing (its path is predicted); less, it is a leader, degrees.
    pub crossing_heading_deg: f64,
    /// Actors slower than this are taken as standing (no prediction), m/s.
    pub moving_speed_m_s: f64,
    /// The ego's front bumper stops this far before a stop line, metres.
    pub stop_line_margin_m: f64,
    /// Below this speed the ego has stopped (the leaderboard's stop-sign test), m/s.
    pub stopped_speed_m_s: f64,
    /// Wait this long at a stop sign after stopping, seconds.
    pub stop_sign_wait_s: f64,
    /// The stop at a stop sign counts when the ego's centre is within this of its
    /// stop point, metres.
    pub stop_sign_zone_m: f64,
    /// Yield to a vehicle that reaches the junction within this time, seconds.
    pub yield_time_gap_s: f64,
    /// Vehicles farther than this from the junction are not yielded to, metres.
    pub yield_radius_m: f64,
    /// Vehicles slower than this are not yielded to (they wait themselves), m/s.
    pub yield_min_speed_m_s: f64,
    /// A left turn yields to vehicles whose heading is within this of the
    /// opposite of the ego's approach (oncoming), degrees.
    pub oncoming_heading_deg: f64,
    /// After waiting this long at one yield line, only vehicles inside the
    /// junction still hold the ego (so it is never blocked for good), seconds.
    pub yield_max_wait_s: f64,
    /// The projection onto the route searches this many dense points ahead of the
    /// last one.
    pub projection_window: usize,
    /// The waypoint controller (Transfuser's PID).
    pub controller: ControllerConfig,
}

impl Default for ExpertConfig {
    fn default() -> Self {
        Self {
            cruise_speed_m_s: 6.0,
            max_lateral_accel_m_s2: 2.0,
            curvature_window_m: 3.0,
            turn_speed_m_s: 4.0,
            comfort_decel_m_s2: 3.5,
            hard_decel_m_s2: 6.0,
            plan_accel_m_s2: 2.0,
            plan_decel_m_s2: 8.0,
            waypoint_dt_s: 0.5,
            num_waypoints: 4,
            plan_step_s: 0.05,
            corridor_margin_m: 0.5,
            lookahead_min_m: 40.0,
            lookahead_time_s: 3.0,
            detection_radius_m: 60.0,
            vehicle_gap_m: 4.0,
            time_gap_s: 1.0,
            pedestrian_gap_m: 3.0,
            pedestrian_predict_s: 3.0,
            vehicle_predict_s: 2.0,
            predict_step_s: 0.25,
            crossing_heading_deg: 30.0,
            moving_speed_m_s: 0.2,
            stop_line_margin_m: 1.0,
            stopped_speed_m_s: 0.1,
            stop_sign_wait_s: 1.0,
            stop_sign_zone_m: 3.0,
            yield_time_gap_s: 4.0,
            yield_radius_m: 50.0,
            yield_min_speed_m_s: 1.0,
            oncoming_heading_deg: 45.0,
            yield_max_wait_s: 20.0,
            projection_window: 20,
            controller: ControllerConfig::default(),
        }
    }
}
