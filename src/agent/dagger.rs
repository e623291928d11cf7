//! DAgger's data collection (Ross et al. 2011; LBC's and TransFuser's "on-policy
//! data"): a learned agent drives, and the privileged expert, run beside it on the
//! same ticks, labels every state the learner visits — its waypoints from there and
//! its reasons ([`crate::dataset::ExpertLabels`]). A model trained on expert drives
//! alone never sees the states its own mistakes lead to (standing at a green light,
//! off the lane centre); these frames show them, with what the expert would do.
//!
//! Where the learner would stay stuck or drift away, the expert takes the wheel for
//! a moment, so that a route goes on and its frames are not one standstill repeated:
//! after [`Takeover::stuck_s`] at a standstill while the expert would drive, or when
//! the ego is more than [`Takeover::lateral_m`] off the route's centre line, the
//! expert drives for [`Takeover::for_s`].
//!
//! The logged frames' waypoints are the expert's plan, not the driven path (the
//! learner's path is no target): the dataset says so
//! ([`crate::dataset::WaypointTargets::ExpertPlan`]).

use super::expert::ExpertAgent;
use super::{Agent, AgentError, AgentInput, AgentOutput, RouteContext};
use crate::sensors::Sensors;
use crate::world::World;

/// When the expert takes over from the learner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Takeover {
    /// Seconds at a standstill (below `standstill_below` m/s) while the expert would
    /// drive.
    pub stuck_s: f64,
    /// Metres off the route's centre line.
    pub lateral_m: f64,
    /// Seconds the expert then drives.
    pub for_s: f64,
    pub standstill_below: f64,
}

impl Default for Takeover {
    fn default() -> Self {
        Takeover {
            stuck_s: 8.0,
            lateral_m: 1.5,
            for_s: 4.0,
            standstill_below: 0.1,
        }
    }
}

/// A learner driving with the expert beside it (see the module docs).
pub struct DaggerAgent {
    name: String,
    learner: Box<dyn Agent>,
    expert: ExpertAgent,
    takeover: Takeover,
    /// Since when the ego stands while the expert would drive (simulation seconds).
    stuck_since: Option<f64>,
    /// The expert drives until then.
    expert_until: Option<f64>,
    takeovers: usize,
}

impl DaggerAgent {
    pub fn new(learner: Box<dyn Agent>, expert: ExpertAgent, takeover: Takeover) -> Self {
        DaggerAgent {
            name: format!("dagger-{}", learner.name()),
            learner,
            expert,
            takeover,
            stuck_since: None,
            expert_until: None,
            takeovers: 0,
        }
    }

    /// Times the expert took over since the route began.
    pub fn takeovers(&self) -> usize {
        self.takeovers
    }

    /// Whether the expert drives this tick: it is taking over, or takes over now
    /// (the ego stuck while `expert_would_drive`, or `lateral` metres off the route).
    fn expert_drives(
        &mut self,
        time: f64,
        speed: f64,
        expert_would_drive: bool,
        lateral: f64,
    ) -> bool {
        let c = self.takeover;
        if self.expert_until.is_some_and(|until| time < until) {
            return true;
        }
        self.expert_until = None;
        let stuck = if speed < c.standstill_below && expert_would_drive {
            let since = *self.stuck_since.get_or_insert(time);
            time - since >= c.stuck_s
        } else {
            self.stuck_since = None;
            false
        };
        if stuck || lateral > c.lateral_m {
            self.stuck_since = None;
            self.expert_until = Some(time + c.for_s);
            self.takeovers += 1;
            return true;
        }
        false
    }
}

impl Agent for DaggerAgent {
    fn name(&self) -> &str {
        &self.name
    }

    fn sensors(&self) -> Sensors {
        Sensors {
            privileged: true,
            ..self.learner.sensors()
        }
    }

    fn sensors_for(&self, world: &World) -> Sensors {
        Sensors {
            privileged: true,
            ..self.learner.sensors_for(world)
        }
    }

    fn rig(&self) -> Option<crate::sensors::SensorRig> {
        self.learner.rig()
    }

    fn reset(&mut self, route: &RouteContext<'_>) {
        self.learner.reset(route);
        self.expert.reset(route);
        self.stuck_since = None;
        self.expert_until = None;
        self.takeovers = 0;
    }

    fn run_step(&mut self, input: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        let expert = self.expert.run_step(input)?;
        // The learner runs every tick, whoever drives, so its state (PIDs, creep,
        // model cadence) follows the drive.
        let learner = self.learner.run_step(input)?;
        let lateral = self.expert.last_decision().map_or(0.0, |d| d.lateral.abs());
        let drives =
            self.expert_drives(input.time.0, input.speed.0, !expert.control.brake, lateral);
        Ok(AgentOutput {
            control: if drives {
                expert.control
            } else {
                learner.control
            },
            waypoints: expert.waypoints,
            labels: expert.labels,
            fallback: !drives && learner.fallback,
            heads: learner.heads.filter(|_| !drives),
        })
    }

    fn inference_time(&self) -> std::time::Duration {
        self.learner.inference_time()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn agent() -> DaggerAgent {
        DaggerAgent::new(
            Box::new(ExpertAgent::default()),
            ExpertAgent::default(),
            Takeover::default(),
        )
    }

    #[test]
    fn the_expert_takes_over_a_stuck_or_drifting_learner_for_a_while() {
        let c = Takeover::default();
        let mut a = agent();
        assert_eq!(a.name(), "dagger-expert");
        let dt = 0.05;
        let mut t = 0.0;
        // Standing while the expert would stand too (a red light): never.
        while t < 30.0 {
            assert!(!a.expert_drives(t, 0.0, false, 0.0));
            t += dt;
        }
        // Standing while the expert would drive: the learner has stuck_s, then the
        // expert drives for for_s.
        let start = t;
        while t < start + c.stuck_s - dt {
            assert!(!a.expert_drives(t, 0.0, true, 0.0), "at {t}");
            t += dt;
        }
        t = start + c.stuck_s;
        assert!(a.expert_drives(t, 0.0, true, 0.0));
        assert!(a.expert_drives(t + c.for_s - dt, 3.0, true, 0.0));
        assert!(!a.expert_drives(t + c.for_s + dt, 3.0, true, 0.0));
        assert_eq!(a.takeovers(), 1);
        // Moving, but off the route's centre: at once.
        assert!(a.expert_drives(100.0, 5.0, true, c.lateral_m + 0.1));
        assert_eq!(a.takeovers(), 2);
        // The stuck count restarts after any motion.
        let mut a = agent();
        assert!(!a.expert_drives(0.0, 0.0, true, 0.0));
        assert!(!a.expert_drives(c.stuck_s - 1.0, 1.0, true, 0.0));
        assert!(!a.expert_drives(c.stuck_s + 1.0, 0.0, true, 0.0));
    }
}
