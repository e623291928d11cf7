//! Unit newtypes used across tat-sumo.
//!
//! Plain `f64` is fine inside a function; a value that crosses a module boundary and
//! whose unit could be misread (metres vs kilometres, a fraction vs a percent, SUMO's
//! navigation heading vs an ENU yaw) travels in one of these types. Each is a thin
//! `Copy` wrapper with the raw value public as `.0`, so arithmetic stays readable.

use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

macro_rules! scalar_unit {
    ($(#[$doc:meta])* $name:ident, $suffix:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd, Serialize, Deserialize)]
        #[serde(transparent)]
        pub struct $name(pub f64);

        impl std::ops::Add for $name {
            type Output = Self;
            fn add(self, o: Self) -> Self { Self(self.0 + o.0) }
        }
        impl std::ops::Sub for $name {
            type Output = Self;
            fn sub(self, o: Self) -> Self { Self(self.0 - o.0) }
        }
        impl std::ops::AddAssign for $name {
            fn add_assign(&mut self, o: Self) { self.0 += o.0; }
        }
        impl std::ops::Mul<f64> for $name {
            type Output = Self;
            fn mul(self, k: f64) -> Self { Self(self.0 * k) }
        }
        impl std::iter::Sum for $name {
            fn sum<I: Iterator<Item = Self>>(it: I) -> Self { Self(it.map(|v| v.0).sum()) }
        }
        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                match f.precision() {
                    Some(p) => write!(f, "{:.*} {}", p, self.0, $suffix),
                    None => write!(f, "{} {}", self.0, $suffix),
                }
            }
        }
    };
}

scalar_unit!(
    /// A length or distance in metres.
    Meters,
    "m"
);
scalar_unit!(
    /// A duration or simulation time in seconds.
    Seconds,
    "s"
);
scalar_unit!(
    /// A speed in metres per second.
    MetersPerSecond,
    "m/s"
);

impl Meters {
    /// This length in kilometres.
    pub fn km(self) -> f64 {
        self.0 / 1000.0
    }
}

/// An angle in radians, in the ENU convention when used as a yaw: 0 = east (+x),
/// counter-clockwise positive.
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Radians(pub f64);

impl Radians {
    /// The same angle wrapped into (-π, π].
    pub fn wrapped(self) -> Self {
        let mut a = self.0.rem_euclid(TAU);
        if a > PI {
            a -= TAU;
        }
        Radians(a)
    }

    /// Degrees, same convention.
    pub fn degrees(self) -> f64 {
        self.0.to_degrees()
    }

    /// SUMO's navigation heading for this ENU yaw.
    pub fn to_nav_heading(self) -> NavHeadingDeg {
        NavHeadingDeg((90.0 - self.0.to_degrees()).rem_euclid(360.0))
    }
}

/// SUMO's vehicle/person angle: a **navigation heading in degrees**, 0 = north (+y),
/// clockwise positive (90 = east). Never mix it with an ENU yaw; convert with
/// [`NavHeadingDeg::to_yaw`].
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd, Serialize, Deserialize)]
#[serde(transparent)]
pub struct NavHeadingDeg(pub f64);

impl NavHeadingDeg {
    /// The ENU yaw (0 = east, counter-clockwise) of this heading, wrapped into (-π, π].
    pub fn to_yaw(self) -> Radians {
        Radians((90.0 - self.0).to_radians()).wrapped()
    }
}

/// A ratio in [0, 1] (the leaderboard's infraction penalty, route completion as a
/// fraction). Distinct from [`Percent`]: the leaderboard once computed per-km rates
/// with a percentage where a fraction was meant (carla-simulator/leaderboard PR #76).
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Fraction(pub f64);

/// A ratio in [0, 100] (the leaderboard's `score_route`, `score_composed`).
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Percent(pub f64);

impl From<Fraction> for Percent {
    fn from(f: Fraction) -> Self {
        Percent(f.0 * 100.0)
    }
}

impl From<Percent> for Fraction {
    fn from(p: Percent) -> Self {
        Fraction(p.0 / 100.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nav_heading_and_yaw_round_trip() {
        // north, east, south, west
        for (nav, yaw_deg) in [(0.0, 90.0), (90.0, 0.0), (180.0, -90.0), (270.0, 180.0)] {
            let yaw = NavHeadingDeg(nav).to_yaw();
            assert!(
                (yaw.degrees() - yaw_deg).abs() < 1e-9,
                "{nav} -> {}",
                yaw.degrees()
            );
            assert!((yaw.to_nav_heading().0 - nav).abs() < 1e-9);
        }
    }

    #[test]
    fn fraction_percent_conversion() {
        assert_eq!(Percent::from(Fraction(0.25)), Percent(25.0));
        assert_eq!(Fraction::from(Percent(50.0)), Fraction(0.5));
    }

    #[test]
    fn wrapping() {
        assert!((Radians(3.0 * PI).wrapped().0 - PI).abs() < 1e-12);
        assert!((Radians(-0.5 * PI - TAU).wrapped().0 + 0.5 * PI).abs() < 1e-12);
    }
}
