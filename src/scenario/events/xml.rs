//! `<scenario>` elements: read from a route file or a scenario file
//! ([`parse_scenarios`], roxmltree) and written back ([`scenarios_xml`], a quick-xml
//! writer). Numbers are written rounded to the millimetre (or millisecond), shortest
//! form (`20`, `7.5`).

use super::{EventKind, ScenarioSpec, Side};
use crate::file_error::{self, FileError, ParseError, Problem};
use crate::xml::XmlWriter;
use std::collections::BTreeMap;
use std::path::Path;

/// A scenario file (or a route file's `<scenario>` elements) that cannot be used:
/// the one error type of every file reader.
pub type ScenarioError = FileError;

/// The events of each route, by route id (routes without events are absent).
pub type ScenarioMap = BTreeMap<String, Vec<ScenarioSpec>>;

/// Read the `<scenario>` elements of a route file or a scenario file.
pub fn read_scenarios(path: &Path) -> Result<ScenarioMap, ScenarioError> {
    let text = file_error::read_to_string(path)?;
    parse_scenarios(&text, &path.display().to_string())
}

/// Parse the `<scenario>` children of every `<route id=..>` under the root element
/// (`<routes>` in a route file, `<scenarios>` in a scenario file; the route's other
/// children are ignored). `origin` names the text in errors, which give the line and
/// column of the offending element and the unknown kind or attribute.
///
/// ```xml
/// <scenarios>
///   <route id="0">
///     <scenario kind="red_light_runner" at_m="55" side="left" speed="12"/>
///     <scenario kind="oncoming_left_turn" at_m="180" count="3"/>
///   </route>
/// </scenarios>
/// ```
pub fn parse_scenarios(text: &str, origin: &str) -> Result<ScenarioMap, ScenarioError> {
    let doc = roxmltree::Document::parse(text).map_err(|e| ParseError::xml(origin, &e))?;
    let at_node = |n: roxmltree::Node, problem: Problem| {
        let p = doc.text_pos_at(n.range().start);
        ParseError::new(origin, (p.row, p.col), problem)
    };
    let root = doc.root_element();
    if !matches!(root.tag_name().name(), "routes" | "scenarios") {
        return Err(at_node(
            root,
            Problem::Root {
                expected: "<routes> or <scenarios>",
                found: root.tag_name().name().to_string(),
            },
        )
        .into());
    }
    let mut out = ScenarioMap::new();
    for r in root
        .children()
        .filter(|n| n.is_element() && n.has_tag_name("route"))
    {
        let id = r.attribute("id").ok_or_else(|| {
            at_node(r, Problem::MissingAttribute)
                .in_element("<route>")
                .at_attribute("id")
        })?;
        for n in r
            .children()
            .filter(|n| n.is_element() && n.has_tag_name("scenario"))
        {
            let kind_name = n.attribute("kind").ok_or_else(|| {
                at_node(n, Problem::MissingAttribute)
                    .in_element("<scenario>")
                    .at_attribute("kind")
            })?;
            let element = format!("<scenario kind=\"{kind_name}\">");
            // What is wrong with attribute `name` of this element.
            let bad = |name: &str, problem: Problem| -> FileError {
                at_node(n, problem)
                    .in_element(element.clone())
                    .at_attribute(name)
                    .into()
            };
            let invalid = |name: &str, expected: &str, found: &str| {
                bad(
                    name,
                    Problem::Invalid {
                        expected: expected.to_string(),
                        found: found.to_string(),
                    },
                )
            };
            let kind = EventKind::from_name(kind_name).ok_or_else(|| {
                invalid(
                    "kind",
                    &format!("one of {}", EventKind::ALL.map(|k| k.name()).join(", ")),
                    kind_name,
                )
            })?;
            let mut spec = ScenarioSpec::new(kind, f64::NAN);
            for a in n.attributes() {
                let (name, v) = (a.name(), a.value());
                let num = || -> Result<f64, FileError> {
                    match v.trim().parse::<f64>() {
                        Ok(x) if x.is_finite() && x >= 0.0 => Ok(x),
                        _ => Err(invalid(name, "a non-negative number", v)),
                    }
                };
                match name {
                    "kind" => {}
                    "at_m" => spec.trigger_s = num()?,
                    _ if !kind.attributes().contains(&name) => {
                        return Err(bad(
                            name,
                            Problem::Invalid {
                                expected: format!(
                                    "one of the attributes kind, at_m, {}",
                                    kind.attributes().join(", ")
                                ),
                                found: name.to_string(),
                            },
                        ))
                    }
                    "ahead_m" => spec.params.ahead_m = num()?,
                    "speed" => spec.params.speed = num()?,
                    "lead_s" => spec.params.lead_s = num()?,
                    "brake_after_s" => spec.params.brake_after_s = num()?,
                    "decel" => {
                        spec.params.decel = num()?;
                        if spec.params.decel <= 0.0 {
                            return Err(invalid(name, "a positive number", v));
                        }
                    }
                    "hold_s" => spec.params.hold_s = num()?,
                    "headway_s" => spec.params.headway_s = num()?,
                    "count" => {
                        spec.params.count = v
                            .trim()
                            .parse()
                            .map_err(|_| invalid(name, "a whole number", v))?
                    }
                    "side" => {
                        spec.params.side = match v {
                            "right" => Side::Right,
                            "left" => Side::Left,
                            _ => return Err(invalid(name, "right or left", v)),
                        }
                    }
                    _ => unreachable!("every listed attribute is handled"),
                }
            }
            if spec.trigger_s.is_nan() {
                return Err(bad("at_m", Problem::MissingAttribute));
            }
            out.entry(id.to_string()).or_default().push(spec);
        }
    }
    for v in out.values_mut() {
        v.sort_by(|a, b| a.trigger_s.total_cmp(&b.trigger_s));
    }
    Ok(out)
}

/// A scenario file for these events (readable by [`parse_scenarios`]): an XML
/// declaration, `<scenarios>`, a `<route id=..>` per route (in id order, also those
/// with no events), its events one per line; two spaces of indent per level, a newline
/// at the end.
pub fn scenarios_xml(map: &ScenarioMap) -> String {
    let mut w = XmlWriter::new();
    w.start("scenarios", &[]);
    for (id, specs) in map {
        w.start("route", &[("id", id.clone())]);
        for sp in specs {
            w.empty("scenario", &spec_attributes(sp));
        }
        w.end("route");
    }
    w.end("scenarios");
    w.finish()
}

/// The `<scenario .../>` element of one spec (only its kind's attributes, in the
/// kind's order), on its own.
pub(super) fn spec_xml(spec: &ScenarioSpec) -> String {
    crate::xml::empty_element("scenario", &spec_attributes(spec))
}

fn spec_attributes(spec: &ScenarioSpec) -> Vec<(&'static str, String)> {
    let p = &spec.params;
    let mut out = vec![
        ("kind", spec.kind.name().to_string()),
        ("at_m", fmt_num(spec.trigger_s)),
    ];
    for &a in spec.kind.attributes() {
        let v = match a {
            "ahead_m" => fmt_num(p.ahead_m),
            "speed" => fmt_num(p.speed),
            "lead_s" => fmt_num(p.lead_s),
            "side" => p.side.name().to_string(),
            "brake_after_s" => fmt_num(p.brake_after_s),
            "decel" => fmt_num(p.decel),
            "hold_s" => fmt_num(p.hold_s),
            "count" => p.count.to_string(),
            "headway_s" => fmt_num(p.headway_s),
            _ => continue,
        };
        out.push((a, v));
    }
    out
}

/// Rounded to 3 decimals, in Rust's shortest form.
fn fmt_num(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    format!("{r}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(kind: EventKind, at: f64) -> ScenarioSpec {
        ScenarioSpec::new(kind, at)
    }

    /// The bytes the writer has always written (before quick-xml, by `format!`).
    #[test]
    fn scenario_file_bytes_are_pinned() {
        let mut ped = spec(EventKind::PedestrianCrossing, 12.3456);
        ped.params.side = Side::Left;
        let mut map = ScenarioMap::new();
        map.insert(
            "0".into(),
            vec![spec(EventKind::HardBrakingLeader, 20.0), ped],
        );
        map.insert("e".into(), Vec::new());
        map.insert(
            "7".into(),
            vec![
                spec(EventKind::RedLightRunner, 0.0004),
                spec(EventKind::OncomingLeftTurn, 1e6 / 3.0),
            ],
        );
        let want = r#"<?xml version="1.0" encoding="UTF-8"?>
<scenarios>
  <route id="0">
    <scenario kind="hard_braking_leader" at_m="20" ahead_m="22" speed="0" brake_after_s="3" decel="8" hold_s="4"/>
    <scenario kind="pedestrian_crossing" at_m="12.346" ahead_m="35" speed="1.4" lead_s="0.5" side="left"/>
  </route>
  <route id="7">
    <scenario kind="red_light_runner" at_m="0" speed="12" lead_s="1" side="right"/>
    <scenario kind="oncoming_left_turn" at_m="333333.333" speed="10" lead_s="0" count="2" headway_s="2"/>
  </route>
  <route id="e">
  </route>
</scenarios>
"#;
        assert_eq!(scenarios_xml(&map), want);
        assert_eq!(
            scenarios_xml(&ScenarioMap::new()),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<scenarios>\n</scenarios>\n"
        );
        assert_eq!(
            spec(EventKind::RedLightRunner, 5.0).to_xml(),
            r#"<scenario kind="red_light_runner" at_m="5" speed="12" lead_s="1" side="right"/>"#
        );
    }

    /// Route ids are escaped as before for `& < > "`; quick-xml also escapes `'`,
    /// tabs and line breaks (the old writer left them, and a reader turned a tab or a
    /// line break in an attribute into a space), so every id reads back as written.
    #[test]
    fn route_ids_are_escaped_and_read_back() {
        let odd = ["a&b<c>\"d", "it's\tx\ny"];
        let map: ScenarioMap = odd
            .iter()
            .map(|id| {
                (
                    id.to_string(),
                    vec![spec(EventKind::PedestrianCrossing, 3.0)],
                )
            })
            .collect();
        let text = scenarios_xml(&map);
        assert!(
            text.contains(r#"<route id="a&amp;b&lt;c&gt;&quot;d">"#),
            "{text}"
        );
        assert!(
            text.contains(r#"<route id="it&apos;s&#9;x&#10;y">"#),
            "{text}"
        );
        assert_eq!(parse_scenarios(&text, "t").unwrap(), map);
    }
}
