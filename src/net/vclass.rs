//! SUMO vehicle classes and lane permissions (`allow` / `disallow`).
//!
//! The class list is SUMO 1.28's (`SUMOVehicleClass.cpp`, the one sumolib mirrors).
//! Deprecated names (`public_transport`, `cityrail`, …) are read as the class SUMO
//! maps them to. Semantics follow SUMO and sumolib: neither attribute → every class;
//! `disallow="all"` → none; `disallow` alone → every class but those; `allow` alone
//! → exactly those (`allow="all"` → every class). When both are given sumolib lets
//! `disallow` win, and so do we (netconvert never writes both).

use serde::{Deserialize, Serialize};

macro_rules! vclasses {
    ($($variant:ident = $name:literal),* $(,)?) => {
        /// One SUMO vehicle class (`vClass`).
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        #[serde(rename_all = "snake_case")]
        pub enum VClass { $($variant),* }

        impl VClass {
            /// Every class, in SUMO's order.
            pub const ALL: &'static [VClass] = &[$(VClass::$variant),*];

            /// SUMO's name of the class (`"passenger"`).
            pub fn name(self) -> &'static str {
                match self { $(VClass::$variant => $name),* }
            }
        }
    };
}

vclasses! {
    Private = "private",
    Emergency = "emergency",
    Authority = "authority",
    Army = "army",
    Vip = "vip",
    Pedestrian = "pedestrian",
    Passenger = "passenger",
    Hov = "hov",
    Taxi = "taxi",
    Bus = "bus",
    Coach = "coach",
    Delivery = "delivery",
    Truck = "truck",
    Trailer = "trailer",
    Tram = "tram",
    RailUrban = "rail_urban",
    Rail = "rail",
    RailElectric = "rail_electric",
    RailFast = "rail_fast",
    Motorcycle = "motorcycle",
    Moped = "moped",
    Bicycle = "bicycle",
    Evehicle = "evehicle",
    Ship = "ship",
    Container = "container",
    CableCar = "cable_car",
    Subway = "subway",
    Aircraft = "aircraft",
    Wheelchair = "wheelchair",
    Scooter = "scooter",
    Drone = "drone",
    Custom1 = "custom1",
    Custom2 = "custom2",
}

impl VClass {
    /// The class SUMO reads for `name`, deprecated aliases included.
    pub fn from_name(name: &str) -> Option<VClass> {
        let alias = match name {
            "public_emergency" => Some(VClass::Emergency),
            "public_authority" => Some(VClass::Authority),
            "public_army" => Some(VClass::Army),
            "public_transport" => Some(VClass::Bus),
            "transport" => Some(VClass::Truck),
            "lightrail" => Some(VClass::Tram),
            "cityrail" => Some(VClass::RailUrban),
            "rail_slow" => Some(VClass::Rail),
            _ => None,
        };
        alias.or_else(|| VClass::ALL.iter().copied().find(|c| c.name() == name))
    }

    fn bit(self) -> u64 {
        1 << (self as u32)
    }
}

impl std::fmt::Display for VClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A set of vehicle classes (a lane's or connection's permissions).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct VClassSet(u64);

impl VClassSet {
    /// No class.
    pub const NONE: VClassSet = VClassSet(0);

    /// Every class.
    pub fn all() -> VClassSet {
        VClassSet(VClass::ALL.iter().fold(0, |acc, c| acc | c.bit()))
    }

    /// Exactly `classes`.
    pub fn of(classes: &[VClass]) -> VClassSet {
        VClassSet(classes.iter().fold(0, |acc, c| acc | c.bit()))
    }

    pub fn contains(self, c: VClass) -> bool {
        self.0 & c.bit() != 0
    }

    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The classes in the set, in SUMO's order.
    pub fn iter(self) -> impl Iterator<Item = VClass> {
        VClass::ALL
            .iter()
            .copied()
            .filter(move |c| self.contains(*c))
    }

    /// Parse a space-separated class list (`"all"` is every class). On an unknown
    /// name, returns it as the error.
    pub fn parse_list(list: &str) -> Result<VClassSet, String> {
        let mut set = VClassSet::NONE;
        for name in list.split_whitespace() {
            if name == "all" {
                set = VClassSet::all();
            } else {
                let c = VClass::from_name(name).ok_or_else(|| name.to_string())?;
                set.0 |= c.bit();
            }
        }
        Ok(set)
    }

    /// Permissions from the `allow` / `disallow` attributes (see the module docs).
    /// On an unknown class name, returns it as the error.
    pub fn from_attributes(
        allow: Option<&str>,
        disallow: Option<&str>,
    ) -> Result<VClassSet, String> {
        match (allow, disallow) {
            (None, None) => Ok(VClassSet::all()),
            (_, Some(d)) => {
                let d = VClassSet::parse_list(d)?;
                Ok(VClassSet(VClassSet::all().0 & !d.0))
            }
            (Some(a), None) => VClassSet::parse_list(a),
        }
    }
}

/// Whether permissions admit a class; `None` stands for SUMO's `ignoring`, which
/// every lane admits.
pub fn admits(set: VClassSet, class: Option<VClass>) -> bool {
    class.is_none_or(|c| set.contains(c))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attribute_semantics_follow_sumo() {
        let all = VClassSet::from_attributes(None, None).unwrap();
        assert!(all.contains(VClass::Passenger) && all.contains(VClass::Pedestrian));
        assert_eq!(all.iter().count(), VClass::ALL.len());
        assert!(VClassSet::from_attributes(None, Some("all"))
            .unwrap()
            .is_empty());
        let walk = VClassSet::from_attributes(Some("pedestrian"), None).unwrap();
        assert_eq!(walk, VClassSet::of(&[VClass::Pedestrian]));
        let no_ped = VClassSet::from_attributes(None, Some("pedestrian bicycle")).unwrap();
        assert!(!no_ped.contains(VClass::Pedestrian) && no_ped.contains(VClass::Bus));
        let bus = VClassSet::from_attributes(Some("public_transport"), None).unwrap();
        assert_eq!(bus, VClassSet::of(&[VClass::Bus]));
        assert_eq!(
            VClassSet::from_attributes(Some("hovercraft"), None),
            Err("hovercraft".into())
        );
    }

    #[test]
    fn ignoring_admits_everything() {
        assert!(admits(VClassSet::NONE, None));
        assert!(!admits(VClassSet::NONE, Some(VClass::Passenger)));
    }

    #[test]
    fn names_round_trip() {
        for c in VClass::ALL {
            assert_eq!(VClass::from_name(c.name()), Some(*c));
        }
    }
}
