//! Route files in the CARLA leaderboard's XML.
//!
//! ```xml
//! <routes>
//!   <route id="0" town="town05">
//!     <waypoint x="-26.67" y="-154.40" z="0.0" pitch="0.0" roll="0.0" yaw="85.0"/>
//!     <waypoint x="23.33" y="-104.40" z="0.0" pitch="0.0" roll="0.0" yaw="85.0"/>
//!   </route>
//! </routes>
//! ```
//!
//! Like the leaderboard's parser, only `x`, `y`, `z` of a waypoint are used; `yaw` is
//! kept for information. Coordinates are the net's own frame (metres, ENU) unless the
//! file is read with [`Coords::Carla`], which applies the net's `netOffset` and CARLA's
//! flipped y (see [`crate::geom::carla_to_net`]). Files written here are in the net's
//! frame with `yaw` as an ENU heading in degrees. Elements other than `route`,
//! `waypoint` and `weather` are ignored, as the leaderboard ignores them.

use crate::file_error::{FileError, ParseError, Problem};
use crate::geom::{carla_to_net, Point2, Vector2};
use crate::xml::XmlWriter;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// How a route file's coordinates are to be read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Coords {
    /// The net's own frame.
    Net,
    /// CARLA world coordinates of a net exported from CARLA: `netOffset` of that net.
    Carla { net_offset: Vector2 },
}

/// One keypoint of a route, in the net's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Keypoint {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    /// Heading in degrees as written in the file (not used for planning).
    pub yaw_deg: Option<f64>,
}

impl Keypoint {
    pub fn xy(&self) -> Point2 {
        Point2::new(self.x, self.y)
    }
}

/// One `<route>`.
#[derive(Clone, Debug, PartialEq)]
pub struct RouteSpec {
    pub id: String,
    pub town: String,
    pub keypoints: Vec<Keypoint>,
    /// `<weather>` attributes, kept verbatim (sorted by name).
    pub weather: BTreeMap<String, String>,
    /// Line of the `<route>` element in its file, for messages.
    pub line: u32,
}

impl RouteSpec {
    /// Sum of straight-line 3-D distances between consecutive keypoints, metres:
    /// the leaderboard's `meta.route_length` (`compute_route_length` over the
    /// keypoints, not the dense route).
    pub fn keypoint_length(&self) -> f64 {
        self.keypoints
            .windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                ((b.x - a.x).powi(2) + (b.y - a.y).powi(2) + (b.z - a.z).powi(2)).sqrt()
            })
            .sum()
    }
}

/// A parsed route file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RouteFile {
    /// Where it was read from, if from a file.
    pub path: Option<PathBuf>,
    pub routes: Vec<RouteSpec>,
}

impl RouteFile {
    /// Read a route file.
    pub fn read(path: &Path, coords: Coords) -> Result<Self, FileError> {
        let text = crate::file_error::read_to_string(path)?;
        let mut file = Self::parse(&text, &path.display().to_string(), coords)?;
        file.path = Some(path.to_path_buf());
        Ok(file)
    }

    /// Parse route-file text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str, coords: Coords) -> Result<Self, FileError> {
        let doc = roxmltree::Document::parse(text).map_err(|e| ParseError::xml(origin, &e))?;
        let root = doc.root_element();
        // Errors are placed at the start of the element at fault.
        let invalid = |n: roxmltree::Node, element: String, problem: Problem| {
            let pos = doc.text_pos_at(n.range().start);
            ParseError::new(origin, (pos.row, pos.col), problem).in_element(element)
        };
        if root.tag_name().name() != "routes" {
            let pos = doc.text_pos_at(root.range().start);
            let found = root.tag_name().name().to_string();
            let problem = Problem::Root {
                expected: "<routes>",
                found,
            };
            return Err(ParseError::new(origin, (pos.row, pos.col), problem).into());
        }
        let mut routes = Vec::new();
        let mut seen = std::collections::BTreeSet::new();
        for r in root
            .children()
            .filter(|n| n.is_element() && n.has_tag_name("route"))
        {
            let id = r.attribute("id").ok_or_else(|| {
                invalid(r, "<route>".into(), Problem::MissingAttribute).at_attribute("id")
            })?;
            let element = format!("<route id=\"{id}\">");
            if !seen.insert(id.to_string()) {
                let problem = Problem::Duplicate {
                    kind: "route",
                    id: id.to_string(),
                };
                return Err(invalid(r, element, problem).into());
            }
            let town = r.attribute("town").unwrap_or("").to_string();
            let mut keypoints = Vec::new();
            let mut weather = BTreeMap::new();
            for c in r.children().filter(|n| n.is_element()) {
                match c.tag_name().name() {
                    "waypoint" => {
                        let num = |name: &str, required: bool| -> Result<Option<f64>, FileError> {
                            let at = || {
                                invalid(
                                    c,
                                    format!("{element} <waypoint>"),
                                    Problem::MissingAttribute,
                                )
                                .at_attribute(name)
                            };
                            match c.attribute(name) {
                                None if required => Err(at().into()),
                                None => Ok(None),
                                Some(v) => match v.trim().parse::<f64>() {
                                    Ok(x) if x.is_finite() => Ok(Some(x)),
                                    _ => Err(ParseError {
                                        problem: Problem::Invalid {
                                            expected: "a finite number".into(),
                                            found: v.to_string(),
                                        },
                                        ..at()
                                    }
                                    .into()),
                                },
                            }
                        };
                        let (x, y) = (
                            num("x", true)?.unwrap_or(0.0),
                            num("y", true)?.unwrap_or(0.0),
                        );
                        let z = num("z", false)?.unwrap_or(0.0);
                        let yaw = num("yaw", false)?;
                        let (p, yaw_deg) = match coords {
                            Coords::Net => (Point2::new(x, y), yaw),
                            // CARLA's yaw is clockwise in its left-handed frame.
                            Coords::Carla { net_offset } => {
                                (carla_to_net(x, y, net_offset), yaw.map(|a| -a))
                            }
                        };
                        keypoints.push(Keypoint {
                            x: p.x,
                            y: p.y,
                            z,
                            yaw_deg,
                        });
                    }
                    "weather" => {
                        for a in c.attributes() {
                            weather.insert(a.name().to_string(), a.value().to_string());
                        }
                    }
                    _ => {}
                }
            }
            if keypoints.len() < 2 {
                let problem = Problem::TooFew {
                    min: 2,
                    what: "<waypoint>s",
                    found: keypoints.len(),
                };
                return Err(invalid(r, element, problem).into());
            }
            routes.push(RouteSpec {
                id: id.to_string(),
                town,
                keypoints,
                weather,
                line: doc.text_pos_at(r.range().start).row,
            });
        }
        if routes.is_empty() {
            let problem = Problem::MissingElement("route");
            return Err(invalid(root, "<routes>".into(), problem).into());
        }
        Ok(Self { path: None, routes })
    }

    /// The route with this id.
    pub fn get(&self, id: &str) -> Option<&RouteSpec> {
        self.routes.iter().find(|r| r.id == id)
    }

    /// The file as leaderboard XML, in the net's frame. Numbers are written with 3
    /// decimals (millimetres), so a written file reads back to the same keypoints.
    pub fn to_xml(&self) -> String {
        let mut w = XmlWriter::new();
        w.start("routes", &[]);
        for r in &self.routes {
            w.start("route", &[("id", r.id.clone()), ("town", r.town.clone())]);
            if !r.weather.is_empty() {
                let attributes: Vec<(&str, String)> = r
                    .weather
                    .iter()
                    .map(|(k, v)| (k.as_str(), v.clone()))
                    .collect();
                w.empty("weather", &attributes);
            }
            for k in &r.keypoints {
                let mm = |v: f64| format!("{v:.3}");
                w.empty(
                    "waypoint",
                    &[
                        ("x", mm(k.x)),
                        ("y", mm(k.y)),
                        ("z", mm(k.z)),
                        ("pitch", "0.0".into()),
                        ("roll", "0.0".into()),
                        ("yaw", mm(k.yaw_deg.unwrap_or(0.0))),
                    ],
                );
            }
            w.end("route");
        }
        w.end("routes");
        w.finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = r#"<?xml version="1.0"?>
<routes>
  <route id="0" town="Town05">
    <weather cloudiness="30" sun_altitude_angle="70"/>
    <waypoint x="-26.672777" y="-154.399994" z="0.0" pitch="0.0" roll="0.0" yaw="85.000031"/>
    <waypoint x="23.327223" y="-104.399994" z="0.0" pitch="0.0" roll="0.0" yaw="85.000031"/>
  </route>
  <route id="1" town="Town05">
    <waypoint x="0" y="0"/>
    <waypoint x="3" y="4"/>
  </route>
</routes>"#;

    #[test]
    fn reads_leaderboard_routes() {
        let f = RouteFile::parse(SAMPLE, "sample.xml", Coords::Net).unwrap();
        assert_eq!(f.routes.len(), 2);
        assert_eq!(f.routes[0].id, "0");
        assert_eq!(f.routes[0].keypoints[1].x, 23.327223);
        assert_eq!(f.routes[0].weather["cloudiness"], "30");
        assert!((f.routes[0].keypoint_length() - 70.710678).abs() < 1e-5);
        assert_eq!(f.get("1").unwrap().keypoint_length(), 5.0);
    }

    #[test]
    fn carla_coordinates_flip_y_and_shift() {
        let f = RouteFile::parse(
            SAMPLE,
            "s",
            Coords::Carla {
                net_offset: Vector2::new(100.0, 200.0),
            },
        )
        .unwrap();
        let k = f.routes[1].keypoints[1];
        assert_eq!((k.x, k.y), (103.0, 196.0));
    }

    #[test]
    fn round_trips_through_xml() {
        let f = RouteFile::parse(SAMPLE, "s", Coords::Net).unwrap();
        let g = RouteFile::parse(&f.to_xml(), "t", Coords::Net).unwrap();
        assert_eq!(f.routes.len(), g.routes.len());
        for (a, b) in f.routes.iter().zip(&g.routes) {
            for (p, q) in a.keypoints.iter().zip(&b.keypoints) {
                assert!((p.x - q.x).abs() < 5e-4 && (p.y - q.y).abs() < 5e-4);
            }
            assert_eq!(a.weather, b.weather);
        }
    }

    #[test]
    fn errors_name_file_line_and_element() {
        let bad = "<routes>\n  <route id=\"7\">\n    <waypoint x=\"1\" y=\"abc\"/>\n    <waypoint x=\"1\" y=\"2\"/>\n  </route>\n</routes>";
        let e = RouteFile::parse(bad, "bad.xml", Coords::Net)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("bad.xml:3:"), "{e}");
        assert!(e.contains("\"y\"") && e.contains("abc"), "{e}");
        let one = "<routes><route id=\"a\"><waypoint x=\"1\" y=\"2\"/></route></routes>";
        let e = RouteFile::parse(one, "one.xml", Coords::Net)
            .unwrap_err()
            .to_string();
        assert!(e.contains("at least 2"), "{e}");
        let e = RouteFile::parse("<routes><route", "trunc.xml", Coords::Net)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("trunc.xml:1:"), "{e}");
        let e = RouteFile::parse("<trips/>", "t.xml", Coords::Net)
            .unwrap_err()
            .to_string();
        assert!(e.contains("<routes>"), "{e}");
        let cases = [
            (bad, "bad.xml:3:5: <route id=\"7\"> <waypoint>: attribute \"y\": expected a finite number, found \"abc\""),
            (one, "one.xml:1:9: <route id=\"a\">: expected at least 2 <waypoint>s, found 1"),
            ("<trips/>", "t.xml:1:1: expected a <routes> root element, found <trips>"),
            ("<routes/>", "t.xml:1:1: <routes>: missing required element <route>"),
            ("<routes><route/></routes>", "t.xml:1:9: <route>: attribute \"id\": missing required attribute"),
            ("<routes><route id=\"a\"><waypoint y=\"1\"/></route></routes>", "t.xml:1:23: <route id=\"a\"> <waypoint>: attribute \"x\": missing required attribute"),
            ("<routes><route id=\"a\"><waypoint x=\"0\" y=\"1\"/><waypoint x=\"0\" y=\"1\"/></route><route id=\"a\"/></routes>", "t.xml:1:77: <route id=\"a\">: duplicate route id \"a\""),
        ];
        for (text, want) in cases {
            let origin = want.split(':').next().unwrap();
            let e = RouteFile::parse(text, origin, Coords::Net).unwrap_err();
            assert_eq!(e.to_string(), want);
        }
    }
}
