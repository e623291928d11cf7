//! `NetInfo`: the summary numbers `tat-sumo net info` prints, each defined so that
//! sumolib (`readNet(path, withInternal=True, withPrograms=True)`) reports the same:
//!
//! | number | definition | sumolib |
//! | --- | --- | --- |
//! | `edges` | edges without `function` | `len(net.getEdges(withInternal=False))` |
//! | `lanes` | lanes of those edges | `sum(e.getLaneNumber() for those)` |
//! | `junctions` | junctions whose id does not start with `:` | `len(net.getNodes())` |
//! | `tls` | `<tlLogic>` programs | `sum(len(t.getPrograms()) for t in net.getTrafficLights())` |
//! | `crossings` | edges with `function="crossing"` | `e.getFunction() == "crossing"` |
//! | `sidewalks` | lanes of normal edges open to pedestrians only | `lane.getPermissions() == {"pedestrian"}` |
//! | `drivable_km` | Σ `length` of lanes of normal edges allowing `passenger`, km | `lane.allows("passenger")` |
//! | `bbox` | `convBoundary` | `net.getBoundary()` |

use super::{EdgeFunction, Net, VClass};
use serde::{Deserialize, Serialize};

/// Summary counts of a net (see the module docs for each definition).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NetInfo {
    pub edges: usize,
    pub lanes: usize,
    pub junctions: usize,
    pub tls: usize,
    pub crossings: usize,
    pub sidewalks: usize,
    /// Kilometres of lane a passenger car may drive on (normal edges).
    pub drivable_km: f64,
    /// `[xmin, ymin, xmax, ymax]` of `convBoundary`, metres.
    pub bbox: [f64; 4],
}

impl NetInfo {
    pub fn of(net: &Net) -> NetInfo {
        let normal: Vec<_> = net
            .edges()
            .iter()
            .filter(|e| e.function == EdgeFunction::Normal)
            .collect();
        let normal_lanes = || {
            normal
                .iter()
                .flat_map(|e| e.lanes.iter().map(|l| net.lane(*l)))
        };
        NetInfo {
            edges: normal.len(),
            lanes: normal_lanes().count(),
            junctions: net.junctions().iter().filter(|j| !j.is_internal()).count(),
            tls: net.traffic_lights().iter().map(|t| t.programs.len()).sum(),
            crossings: net
                .edges()
                .iter()
                .filter(|e| e.function == EdgeFunction::Crossing)
                .count(),
            sidewalks: normal_lanes().filter(|l| l.is_pedestrian_only()).count(),
            drivable_km: normal_lanes()
                .filter(|l| l.allows(VClass::Passenger))
                // Folded from +0.0: an empty f64 sum is -0.0, which JSON would show.
                .fold(0.0, |m, l| m + l.length.0)
                / 1000.0,
            bbox: net.location.conv_boundary,
        }
    }
}
