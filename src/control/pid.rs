//! Transfuser's PID controller (`PIDController` in cvpr2021 `transfuser/model.py` and
//! `leaderboard/team_code/pid_controller.py`), the one implementation used for both
//! the turn and the speed loop.
//!
//! It is a *discrete, per-step* PID: the integral is the **mean** of the last `n`
//! errors (a window pre-filled with zeros) and the derivative is the difference of the
//! last two errors, with no `dt` anywhere. The gains are therefore tied to the rate it
//! is stepped at (20 Hz, one SUMO step); run it at that rate.

use std::collections::VecDeque;

/// Gains and window length of one [`Pid`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidGains {
    /// Proportional gain (output per unit of error).
    pub kp: f64,
    /// Gain on the mean of the error window.
    pub ki: f64,
    /// Gain on the per-step error difference.
    pub kd: f64,
    /// Number of past errors averaged for the integral term, steps.
    pub window: usize,
}

/// A windowed PID: `u = kp·e[t] + ki·mean(e[t−n+1..=t]) + kd·(e[t] − e[t−1])`.
#[derive(Clone, Debug, PartialEq)]
pub struct Pid {
    gains: PidGains,
    /// The last `gains.window` errors, oldest first (zeros before the first step).
    errors: VecDeque<f64>,
}

impl Pid {
    /// A controller with its window filled with zeros, as Transfuser's starts.
    pub fn new(gains: PidGains) -> Self {
        Self {
            gains,
            errors: std::iter::repeat_n(0.0, gains.window).collect(),
        }
    }

    pub fn gains(&self) -> PidGains {
        self.gains
    }

    /// Forget all past errors (the window is zeros again).
    pub fn reset(&mut self) {
        self.errors.iter_mut().for_each(|e| *e = 0.0);
    }

    /// Push `error` and return the control output.
    ///
    /// `error` must be finite (callers guard their inputs; a NaN would stay in the
    /// window for `window` steps). As in Transfuser, with a window shorter than two
    /// the integral and derivative terms are zero.
    pub fn step(&mut self, error: f64) -> f64 {
        debug_assert!(error.is_finite(), "PID error must be finite, got {error}");
        if self.gains.window > 0 {
            if self.errors.len() == self.gains.window {
                self.errors.pop_front();
            }
            self.errors.push_back(error);
        }
        let (integral, derivative) = if self.errors.len() >= 2 {
            // Summed afresh each step (40 terms) rather than as a running sum, so the
            // result does not drift and depends only on the window's contents.
            let mean = self.errors.iter().sum::<f64>() / self.errors.len() as f64;
            let n = self.errors.len();
            (mean, self.errors[n - 1] - self.errors[n - 2])
        } else {
            (0.0, 0.0)
        };
        self.gains.kp * error + self.gains.ki * integral + self.gains.kd * derivative
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GAINS: PidGains = PidGains {
        kp: 1.25,
        ki: 0.75,
        kd: 0.3,
        window: 4,
    };

    #[test]
    fn first_step_sees_a_window_of_zeros() {
        let mut pid = Pid::new(GAINS);
        // mean = 1/4, derivative = 1 - 0.
        let u = pid.step(1.0);
        assert!((u - (1.25 + 0.75 * 0.25 + 0.3 * 1.0)).abs() < 1e-12, "{u}");
    }

    #[test]
    fn window_slides_and_derivative_is_per_step() {
        let mut pid = Pid::new(GAINS);
        for e in [1.0, 2.0, 3.0, 4.0] {
            pid.step(e);
        }
        // Window now [2, 3, 4, 5]: mean 3.5, derivative 1.
        let u = pid.step(5.0);
        assert!(
            (u - (1.25 * 5.0 + 0.75 * 3.5 + 0.3 * 1.0)).abs() < 1e-12,
            "{u}"
        );
        // A constant error: derivative 0, integral converges to the error.
        for _ in 0..4 {
            pid.step(2.0);
        }
        let u = pid.step(2.0);
        assert!((u - (1.25 + 0.75) * 2.0).abs() < 1e-12, "{u}");
    }

    #[test]
    fn reset_forgets_the_past() {
        let mut a = Pid::new(GAINS);
        for e in [3.0, -1.0, 7.0] {
            a.step(e);
        }
        a.reset();
        let mut b = Pid::new(GAINS);
        assert_eq!(a.step(0.5), b.step(0.5));
    }

    #[test]
    fn short_windows_are_proportional_only() {
        for window in [0, 1] {
            let mut pid = Pid::new(PidGains { window, ..GAINS });
            pid.step(10.0);
            assert_eq!(pid.step(2.0), 1.25 * 2.0);
        }
    }
}
