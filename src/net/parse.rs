//! The `.net.xml` reader: the whole file through roxmltree, then the cross
//! references (edge ends, connections, junction lanes, roundabouts) resolved in a
//! second pass so element order does not matter.
//!
//! Every error carries the file, the line and column of the element (or of the
//! attribute at fault) and the element's start tag; nothing here panics on any input.

use super::error::{ParseError, Problem};
use super::*;
use roxmltree::{Document, Node};

type Result<T> = std::result::Result<T, Box<ParseError>>;

/// How a shape attribute must look, for error messages.
const SHAPE_EXPECTED: &str = "\"x,y[,z] x,y[,z] ...\"";
/// How a lane's shape must look.
const LANE_SHAPE_EXPECTED: &str = "at least two points \"x,y[,z] x,y[,z] ...\"";
/// The largest coordinate a net may hold, metres: SUMO's nets are in a local
/// projection (UTM northings stay under 1e7); anything beyond is not a road network,
/// and would make whatever covers the net's extent (routes, scenes, maps) huge.
pub const MAX_COORDINATE_M: f64 = 1e8;

struct Ctx<'a, 'input> {
    doc: &'a Document<'input>,
    path: &'a Path,
}

impl<'a, 'input> Ctx<'a, 'input> {
    fn error(&self, node: Node, attribute: Option<&str>, problem: Problem) -> Box<ParseError> {
        let at = attribute
            .and_then(|a| node.attribute_node(a))
            .map(|a| a.range().start)
            .unwrap_or(node.range().start);
        let pos = self.doc.text_pos_at(at);
        Box::new(ParseError {
            path: self.path.to_path_buf(),
            line: pos.row,
            column: pos.col,
            element: Some(describe(node)),
            attribute: attribute.map(str::to_string),
            problem,
        })
    }

    fn invalid(&self, node: Node, attr: &str, expected: &str, found: &str) -> Box<ParseError> {
        self.error(
            node,
            Some(attr),
            Problem::Invalid {
                expected: expected.to_string(),
                found: clip(found),
            },
        )
    }

    fn req<'n>(&self, node: Node<'n, 'input>, attr: &str) -> Result<&'n str>
    where
        'input: 'n,
    {
        node.attribute(attr)
            .ok_or_else(|| self.error(node, Some(attr), Problem::MissingAttribute))
    }

    fn f64_of(&self, node: Node, attr: &str, v: &str) -> Result<f64> {
        v.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| self.invalid(node, attr, "a finite number", v))
    }

    fn req_f64(&self, node: Node, attr: &str) -> Result<f64> {
        let v = self.req(node, attr)?;
        self.f64_of(node, attr, v)
    }

    /// A required number that must hold `ok` (described by `expected`).
    fn req_f64_where(
        &self,
        node: Node,
        attr: &str,
        expected: &str,
        ok: impl Fn(f64) -> bool,
    ) -> Result<f64> {
        let v = self.req(node, attr)?;
        self.f64_of(node, attr, v)
            .ok()
            .filter(|x| ok(*x))
            .ok_or_else(|| self.invalid(node, attr, expected, v))
    }

    fn opt_f64(&self, node: Node, attr: &str) -> Result<Option<f64>> {
        node.attribute(attr)
            .map(|v| self.f64_of(node, attr, v))
            .transpose()
    }

    fn int_of<T: std::str::FromStr>(
        &self,
        node: Node,
        attr: &str,
        v: &str,
        expected: &str,
    ) -> Result<T> {
        v.trim()
            .parse::<T>()
            .map_err(|_| self.invalid(node, attr, expected, v))
    }

    fn opt_u32(&self, node: Node, attr: &str) -> Result<Option<u32>> {
        match node.attribute(attr) {
            None => Ok(None),
            // SUMO writes -1 for "none" in a few places (linkIndex2).
            Some(v) if v.trim() == "-1" => Ok(None),
            Some(v) => self
                .int_of(node, attr, v, "a non-negative integer")
                .map(Some),
        }
    }

    fn points(&self, node: Node, attr: &str, v: &str) -> Result<Vec<Point2>> {
        let mut pts = Vec::new();
        for tok in v.split_whitespace() {
            let mut it = tok.split(',');
            let mut coord = || {
                it.next()
                    .and_then(|c| c.parse::<f64>().ok())
                    .filter(|c| c.abs() <= MAX_COORDINATE_M)
            };
            let (x, y) = match (coord(), coord()) {
                (Some(x), Some(y)) => (x, y),
                _ => return Err(self.invalid(node, attr, SHAPE_EXPECTED, v)),
            };
            // An optional z, then nothing.
            let z_ok = match it.next() {
                None => true,
                Some(z) => z.parse::<f64>().is_ok_and(f64::is_finite) && it.next().is_none(),
            };
            if !z_ok {
                return Err(self.invalid(node, attr, SHAPE_EXPECTED, v));
            }
            pts.push(Point2::new(x, y));
        }
        Ok(pts)
    }

    fn boundary(&self, node: Node, attr: &str) -> Result<[f64; 4]> {
        let v = self.req(node, attr)?;
        let nums: Option<Vec<f64>> = v
            .split(',')
            .map(|c| c.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect();
        match nums.as_deref() {
            Some(&[a, b, c, d]) => Ok([a, b, c, d]),
            _ => Err(self.invalid(node, attr, "\"xmin,ymin,xmax,ymax\"", v)),
        }
    }

    fn permissions(&self, node: Node) -> Result<VClassSet> {
        VClassSet::from_attributes(node.attribute("allow"), node.attribute("disallow")).map_err(
            |name| {
                let attr = if node.attribute("disallow").is_some() {
                    "disallow"
                } else {
                    "allow"
                };
                self.invalid(node, attr, "SUMO vehicle classes", &name)
            },
        )
    }
}

/// `<lane id="x_0">`: the start tag with the attributes that identify it.
fn describe(node: Node) -> String {
    let name = node.tag_name().name();
    let keys: &[&str] = match name {
        "connection" => &["from", "to", "fromLane", "toLane"],
        "tlLogic" => &["id", "programID"],
        _ => &["id"],
    };
    let mut s = format!("<{name}");
    for k in keys {
        if let Some(v) = node.attribute(*k) {
            s.push_str(&format!(" {k}=\"{}\"", clip(v)));
        }
    }
    s.push('>');
    s
}

/// At most 80 characters of a value, for messages.
fn clip(v: &str) -> String {
    match v.char_indices().nth(80) {
        Some((i, _)) => format!("{}...", &v[..i]),
        None => v.to_string(),
    }
}

fn xml_error(path: &Path, e: roxmltree::Error) -> Box<ParseError> {
    Box::new(ParseError::xml(path, &e))
}

/// The junction an internal, crossing or walking-area edge lies in: its id without
/// the leading `:` and the trailing `_<n>` (sumolib's rule).
fn junction_of_internal(edge_id: &str) -> &str {
    let s = edge_id.strip_prefix(':').unwrap_or(edge_id);
    s.rfind('_').map_or(s, |i| &s[..i])
}

pub(super) fn parse(text: &str, path: &Path) -> Result<Net> {
    let opts = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    let doc = Document::parse_with_options(text, opts).map_err(|e| xml_error(path, e))?;
    let cx = Ctx { doc: &doc, path };
    let root = doc.root_element();
    if root.tag_name().name() != "net" {
        return Err(cx.invalid(root, "tag", "a <net> root element", root.tag_name().name()));
    }

    let mut location = None;
    let mut edges: Vec<Edge> = Vec::new();
    let mut lanes: Vec<Lane> = Vec::new();
    let mut junctions: Vec<Junction> = Vec::new();
    let mut traffic_lights: Vec<TrafficLight> = Vec::new();
    let mut edge_ids = BTreeMap::new();
    let mut lane_ids = BTreeMap::new();
    let mut junction_ids = BTreeMap::new();
    let mut tls_ids = BTreeMap::new();
    // Elements whose references are resolved once every id is known.
    let mut edge_nodes = Vec::new();
    let mut junction_nodes = Vec::new();
    let mut connection_nodes = Vec::new();
    let mut roundabout_nodes = Vec::new();

    for node in root.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "location" => {
                let off = cx.req(node, "netOffset")?;
                let net_offset = match cx.points(node, "netOffset", off)?.as_slice() {
                    [p] => [p.x, p.y],
                    _ => return Err(cx.invalid(node, "netOffset", "\"x,y\"", off)),
                };
                location = Some(Location {
                    net_offset,
                    conv_boundary: cx.boundary(node, "convBoundary")?,
                    orig_boundary: cx.boundary(node, "origBoundary")?,
                    proj_parameter: cx.req(node, "projParameter")?.to_string(),
                });
            }
            "edge" => {
                let id = cx.req(node, "id")?;
                let function = match node.attribute("function").unwrap_or("") {
                    "" | "normal" => EdgeFunction::Normal,
                    "internal" => EdgeFunction::Internal,
                    "crossing" => EdgeFunction::Crossing,
                    "walkingarea" => EdgeFunction::WalkingArea,
                    "connector" => EdgeFunction::Connector,
                    other => {
                        return Err(cx.invalid(
                            node,
                            "function",
                            "normal, internal, crossing, walkingarea or connector",
                            other,
                        ))
                    }
                };
                let eid = EdgeId(edges.len() as u32);
                if edge_ids.insert(id.to_string(), eid).is_some() {
                    return Err(cx.error(
                        node,
                        Some("id"),
                        Problem::Duplicate {
                            kind: "edge",
                            id: id.into(),
                        },
                    ));
                }
                let priority = node
                    .attribute("priority")
                    .map(|v| cx.int_of::<i32>(node, "priority", v, "an integer"))
                    .transpose()?;
                let shape = match node.attribute("shape") {
                    Some(v) => PolyLine::new(cx.points(node, "shape", v)?),
                    None => None,
                };
                let mut edge_lanes = Vec::new();
                for ln in node.children().filter(|n| n.has_tag_name("lane")) {
                    let lid = cx.req(ln, "id")?;
                    let lane_id = LaneId(lanes.len() as u32);
                    if lane_ids.insert(lid.to_string(), lane_id).is_some() {
                        return Err(cx.error(
                            ln,
                            Some("id"),
                            Problem::Duplicate {
                                kind: "lane",
                                id: lid.into(),
                            },
                        ));
                    }
                    let shape_text = cx.req(ln, "shape")?;
                    let points = cx.points(ln, "shape", shape_text)?;
                    let shape = Some(points)
                        .filter(|p| p.len() >= 2)
                        .and_then(PolyLine::new)
                        .ok_or_else(|| cx.invalid(ln, "shape", LANE_SHAPE_EXPECTED, shape_text))?;
                    lanes.push(Lane {
                        id: lid.to_string(),
                        edge: eid,
                        // The position among the edge's lanes, as sumolib and the
                        // connections' fromLane/toLane count.
                        index: edge_lanes.len() as u32,
                        speed: MetersPerSecond(cx.req_f64_where(
                            ln,
                            "speed",
                            "a positive number (m/s)",
                            |v| v > 0.0,
                        )?),
                        length: Meters(cx.req_f64_where(
                            ln,
                            "length",
                            "a non-negative number (m)",
                            |v| v >= 0.0,
                        )?),
                        width: Meters(match ln.attribute("width") {
                            None => DEFAULT_LANE_WIDTH,
                            Some(_) => {
                                cx.req_f64_where(ln, "width", "a positive number (m)", |v| v > 0.0)?
                            }
                        }),
                        shape,
                        permissions: cx.permissions(ln)?,
                        outgoing: Vec::new(),
                        incoming: Vec::new(),
                    });
                    edge_lanes.push(lane_id);
                }
                edges.push(Edge {
                    id: id.to_string(),
                    function,
                    from: None,
                    to: None,
                    priority,
                    name: node.attribute("name").unwrap_or("").to_string(),
                    edge_type: node.attribute("type").unwrap_or("").to_string(),
                    lanes: edge_lanes,
                    crossing_edges: Vec::new(),
                    shape,
                    bidi: None,
                });
                edge_nodes.push(node);
            }
            "junction" => {
                let id = cx.req(node, "id")?;
                let jid = JunctionId(junctions.len() as u32);
                if junction_ids.insert(id.to_string(), jid).is_some() {
                    return Err(cx.error(
                        node,
                        Some("id"),
                        Problem::Duplicate {
                            kind: "junction",
                            id: id.into(),
                        },
                    ));
                }
                let shape = match node.attribute("shape") {
                    Some(v) => cx.points(node, "shape", v)?,
                    None => Vec::new(),
                };
                junctions.push(Junction {
                    id: id.to_string(),
                    junction_type: cx.req(node, "type")?.to_string(),
                    position: Point2::new(cx.req_f64(node, "x")?, cx.req_f64(node, "y")?),
                    shape,
                    inc_lanes: Vec::new(),
                    int_lanes: Vec::new(),
                });
                junction_nodes.push(node);
            }
            "tlLogic" => {
                let id = cx.req(node, "id")?;
                let mut phases = Vec::new();
                for ph in node.children().filter(|n| n.has_tag_name("phase")) {
                    let next = match ph.attribute("next") {
                        Some(v) => v
                            .split_whitespace()
                            .map(|t| cx.int_of::<u32>(ph, "next", t, "phase indices"))
                            .collect::<Result<Vec<_>>>()?,
                        None => Vec::new(),
                    };
                    phases.push(Phase {
                        duration: Seconds(cx.req_f64(ph, "duration")?),
                        state: cx.req(ph, "state")?.to_string(),
                        min_dur: cx.opt_f64(ph, "minDur")?.map(Seconds),
                        max_dur: cx.opt_f64(ph, "maxDur")?.map(Seconds),
                        name: ph.attribute("name").unwrap_or("").to_string(),
                        next,
                    });
                }
                let program = TlProgram {
                    program_type: node.attribute("type").unwrap_or("static").to_string(),
                    program_id: cx.req(node, "programID")?.to_string(),
                    offset: Seconds(cx.opt_f64(node, "offset")?.unwrap_or(0.0)),
                    phases,
                };
                let tid = *tls_ids.entry(id.to_string()).or_insert_with(|| {
                    traffic_lights.push(TrafficLight {
                        id: id.to_string(),
                        programs: Vec::new(),
                    });
                    TlsId(traffic_lights.len() as u32 - 1)
                });
                traffic_lights[tid.index()].programs.push(program);
            }
            "connection" => connection_nodes.push(node),
            "roundabout" => roundabout_nodes.push(node),
            _ => {}
        }
    }

    let location =
        location.ok_or_else(|| cx.error(root, None, Problem::MissingElement("location")))?;

    let find_junction = |node: Node, attr: &str, id: &str| -> Result<JunctionId> {
        junction_ids.get(id).copied().ok_or_else(|| {
            cx.error(
                node,
                Some(attr),
                Problem::UnknownRef {
                    kind: "junction",
                    id: id.into(),
                },
            )
        })
    };
    let find_edge = |node: Node, attr: &str, id: &str| -> Result<EdgeId> {
        edge_ids.get(id).copied().ok_or_else(|| {
            cx.error(
                node,
                Some(attr),
                Problem::UnknownRef {
                    kind: "edge",
                    id: id.into(),
                },
            )
        })
    };
    let find_lane = |node: Node, attr: &str, id: &str| -> Result<LaneId> {
        lane_ids.get(id).copied().ok_or_else(|| {
            cx.error(
                node,
                Some(attr),
                Problem::UnknownRef {
                    kind: "lane",
                    id: id.into(),
                },
            )
        })
    };

    for (edge, node) in edges.iter_mut().zip(&edge_nodes) {
        let node = *node;
        if edge.function == EdgeFunction::Normal || edge.function == EdgeFunction::Connector {
            edge.from = Some(find_junction(node, "from", cx.req(node, "from")?)?);
            edge.to = Some(find_junction(node, "to", cx.req(node, "to")?)?);
        } else {
            // Junction-internal edges name no ends; they lie in one junction.
            let j = junction_ids.get(junction_of_internal(&edge.id)).copied();
            edge.from = j;
            edge.to = j;
        }
        if let Some(list) = node.attribute("crossingEdges") {
            edge.crossing_edges = list
                .split_whitespace()
                .map(|e| find_edge(node, "crossingEdges", e))
                .collect::<Result<_>>()?;
        }
        if let Some(b) = node.attribute("bidi").filter(|b| !b.is_empty()) {
            edge.bidi = Some(find_edge(node, "bidi", b)?);
        }
    }

    for (junction, node) in junctions.iter_mut().zip(&junction_nodes) {
        for (attr, out) in [
            ("incLanes", &mut junction.inc_lanes),
            ("intLanes", &mut junction.int_lanes),
        ] {
            if let Some(list) = node.attribute(attr) {
                *out = list
                    .split_whitespace()
                    .map(|l| find_lane(*node, attr, l))
                    .collect::<Result<_>>()?;
            }
        }
    }

    let mut connections = Vec::with_capacity(connection_nodes.len());
    for node in connection_nodes {
        let lane_of = |edge_attr: &str, lane_attr: &str| -> Result<LaneId> {
            let e = find_edge(node, edge_attr, cx.req(node, edge_attr)?)?;
            let v = cx.req(node, lane_attr)?;
            let i: usize = cx.int_of(node, lane_attr, v, "a lane index")?;
            edges[e.index()].lanes.get(i).copied().ok_or_else(|| {
                cx.error(
                    node,
                    Some(lane_attr),
                    Problem::UnknownRef {
                        kind: "lane",
                        id: format!("{}_{i}", edges[e.index()].id),
                    },
                )
            })
        };
        let from_lane = lane_of("from", "fromLane")?;
        let to_lane = lane_of("to", "toLane")?;
        let via = match node.attribute("via").filter(|v| !v.is_empty()) {
            Some(v) => Some(find_lane(node, "via", v)?),
            None => None,
        };
        let tls = node.attribute("tl").filter(|v| !v.is_empty()).map(|t| {
            *tls_ids.entry(t.to_string()).or_insert_with(|| {
                // A light with no program in the file (SUMO would load one from an
                // additional file); keep the reference.
                traffic_lights.push(TrafficLight {
                    id: t.to_string(),
                    programs: Vec::new(),
                });
                TlsId(traffic_lights.len() as u32 - 1)
            })
        });
        let dir_text = cx.req(node, "dir")?;
        let dir = Direction::from_code(dir_text)
            .ok_or_else(|| cx.invalid(node, "dir", "one of s t T l r L R invalid", dir_text))?;
        let state_text = cx.req(node, "state")?;
        let mut chars = state_text.chars();
        let state = match (chars.next(), chars.next()) {
            (Some(c), None) => LinkState::from_char(c),
            _ => None,
        }
        .ok_or_else(|| {
            cx.invalid(
                node,
                "state",
                "one link-state character of G g r u Y y o O M m = s w Z -",
                state_text,
            )
        })?;
        let permissions =
            if node.attribute("allow").is_some() || node.attribute("disallow").is_some() {
                cx.permissions(node)?
            } else {
                VClassSet::all()
            };
        let cid = ConnectionId(connections.len() as u32);
        lanes[from_lane.index()].outgoing.push(cid);
        lanes[to_lane.index()].incoming.push(cid);
        connections.push(Connection {
            from_lane,
            to_lane,
            via,
            tls,
            link_index: cx.opt_u32(node, "linkIndex")?,
            link_index2: cx.opt_u32(node, "linkIndex2")?,
            dir,
            state,
            permissions,
        });
    }

    let mut roundabouts = Vec::new();
    for node in roundabout_nodes {
        let junctions = cx
            .req(node, "nodes")?
            .split_whitespace()
            .map(|j| find_junction(node, "nodes", j))
            .collect::<Result<_>>()?;
        let edges = match node.attribute("edges") {
            Some(list) => list
                .split_whitespace()
                .map(|e| find_edge(node, "edges", e))
                .collect::<Result<_>>()?,
            None => Vec::new(),
        };
        roundabouts.push(Roundabout { junctions, edges });
    }

    let index = spatial::LaneIndex::build(&lanes);
    Ok(Net {
        path: path.to_path_buf(),
        location,
        edges,
        lanes,
        junctions,
        connections,
        traffic_lights,
        roundabouts,
        edge_ids,
        lane_ids,
        junction_ids,
        tls_ids,
        index,
    })
}
