//! Typed ids: dense `u32` indices into the [`Net`](super::Net)'s tables.
//!
//! An id is only meaningful for the net that issued it. Its `Display` needs the net
//! (it prints the SUMO string id), so [`Net::name`](super::Net) and the `*_named`
//! helpers do that; `Debug` prints the raw index.

use serde::{Deserialize, Serialize};

macro_rules! index_id {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        #[serde(transparent)]
        pub struct $name(pub u32);

        impl $name {
            /// The index into the net's table.
            pub fn index(self) -> usize {
                self.0 as usize
            }
        }
    };
}

index_id!(
    /// An edge (`<edge>`): normal road, internal path through a junction, crossing,
    /// walking area or macro connector.
    EdgeId
);
index_id!(
    /// A lane (`<lane>`) of any edge, internal ones included.
    LaneId
);
index_id!(
    /// A junction (`<junction>`), internal junctions (`:…`) included.
    JunctionId
);
index_id!(
    /// A connection (`<connection>`), in file order.
    ConnectionId
);
index_id!(
    /// A traffic light (the `id` of one or more `<tlLogic>` programs).
    TlsId
);

/// Something with a SUMO string id that a [`Net`](super::Net) can name.
pub trait NetObject: Copy {
    /// The SUMO id of this object in `net`.
    fn sumo_id(self, net: &super::Net) -> &str;
}

impl NetObject for EdgeId {
    fn sumo_id(self, net: &super::Net) -> &str {
        &net.edge(self).id
    }
}
impl NetObject for LaneId {
    fn sumo_id(self, net: &super::Net) -> &str {
        &net.lane(self).id
    }
}
impl NetObject for JunctionId {
    fn sumo_id(self, net: &super::Net) -> &str {
        &net.junction(self).id
    }
}
impl NetObject for TlsId {
    fn sumo_id(self, net: &super::Net) -> &str {
        &net.traffic_light(self).id
    }
}

/// `Display` for an id through its net: prints the SUMO string id.
pub struct Named<'a, T: NetObject> {
    pub(super) net: &'a super::Net,
    pub(super) id: T,
}

impl<T: NetObject> std::fmt::Display for Named<'_, T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.id.sumo_id(self.net))
    }
}
