//! The spatial index: an R*-tree over lane centre-line segments, for "which lane is
//! nearest to this point" (with a filter) and projecting a point onto a lane.
//! Distances in metres, in the net's frame.

use super::{Lane, LaneId, Net};
use crate::geom::Point2;
use rstar::primitives::{GeomWithData, Line};
use rstar::RTree;

type Segment = GeomWithData<Line<[f64; 2]>, LaneId>;

/// R*-tree over every lane's segments (internal lanes included).
#[derive(Debug)]
pub(super) struct LaneIndex {
    tree: RTree<Segment>,
}

impl LaneIndex {
    pub(super) fn build(lanes: &[Lane]) -> LaneIndex {
        let mut segs = Vec::new();
        for (i, lane) in lanes.iter().enumerate() {
            let id = LaneId(i as u32);
            let pts = lane.shape.points();
            if pts.len() == 1 {
                // A one-point lane is still findable: a zero-length segment.
                segs.push(Segment::new(
                    Line::new([pts[0].x, pts[0].y], [pts[0].x, pts[0].y]),
                    id,
                ));
            }
            for w in pts.windows(2) {
                segs.push(Segment::new(
                    Line::new([w[0].x, w[0].y], [w[1].x, w[1].y]),
                    id,
                ));
            }
        }
        LaneIndex {
            tree: RTree::bulk_load(segs),
        }
    }
}

/// A point seen from a lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LanePosition {
    pub lane: LaneId,
    /// Lane position of the foot point (SUMO's lane position, in the lane's `length`).
    pub s: f64,
    /// Signed offset from the centre line, metres, positive to the left.
    pub lateral: f64,
    /// Distance from the point to the centre line, metres.
    pub distance: f64,
    /// The foot point on the centre line.
    pub foot: Point2,
}

impl Net {
    /// Project `p` onto lane `lane`.
    pub fn project_onto(&self, lane: LaneId, p: Point2) -> LanePosition {
        let l = self.lane(lane);
        let pr = l.shape.project(p);
        LanePosition {
            lane,
            s: l.lane_pos(pr.s).clamp(0.0, l.length.0),
            lateral: pr.lateral,
            distance: pr.distance,
            foot: pr.foot,
        }
    }

    /// The lane whose centre line is nearest to `p`, within `max_distance` metres,
    /// among lanes passing `filter`. Equal distances go to the lower lane id, so the
    /// answer never depends on the tree's layout.
    pub fn nearest_lane(
        &self,
        p: Point2,
        max_distance: f64,
        filter: impl Fn(&Lane) -> bool,
    ) -> Option<LanePosition> {
        self.lanes_near(p, max_distance, filter).into_iter().next()
    }

    /// Every lane passing `filter` within `max_distance` of `p`, nearest first (ties
    /// by lane id), each with `p` projected onto it.
    pub fn lanes_near(
        &self,
        p: Point2,
        max_distance: f64,
        filter: impl Fn(&Lane) -> bool,
    ) -> Vec<LanePosition> {
        let mut seen = std::collections::BTreeSet::new();
        let mut out: Vec<LanePosition> = Vec::new();
        let r2 = max_distance * max_distance;
        for seg in self.index.tree.locate_within_distance([p.x, p.y], r2) {
            let id = seg.data;
            if seen.insert(id) && filter(self.lane(id)) {
                out.push(self.project_onto(id, p));
            }
        }
        out.retain(|lp| lp.distance <= max_distance);
        out.sort_by(|a, b| a.distance.total_cmp(&b.distance).then(a.lane.cmp(&b.lane)));
        out
    }
}
