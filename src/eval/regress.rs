//! Scenario regression: short scenarios with expected outcomes, for guarding an agent
//! in CI (`tat-sumo regress PATH...`, JUnit XML for CI systems).
//!
//! A scenario is a TOML file:
//!
//! ```toml
//! name = "stops for a pedestrian stepping out"
//! net = "town05"                      # town name or path
//! seed = 1
//! [route]
//! file = "routes/town05_short.xml"    # relative to the project root
//! id = "0"
//! [traffic]                           # optional: background traffic
//! vehicles = 0
//! pedestrians = 0
//! [[event]]                           # optional: scripted events
//! kind = "pedestrian_crossing"
//! at_m = 20
//! [expect]                            # assertions on the route's record
//! status = "Completed"
//! ds_min = 80
//! rc_min = 95
//! max_game_time_s = 60
//! collisions_pedestrian = 0           # any infraction key: an exact count
//! ```
//!
//! Unknown keys anywhere are errors naming the file, line and key.

use super::batch::{run_batch, BatchConfig};
use crate::agent::Agent;
use crate::file_error::{self, line_col, FileError, ParseError, Problem};
use crate::net::Net;
use crate::scenario::events::place;
use crate::scenario::events::{EventKind, ScenarioSpec};
use crate::scenario::{plan_route, Coords, PlanOptions, RouteFile};
use crate::score::{InfractionKind, RouteRecord, RouteStatus};
use crate::sim::{EventState, TrafficConfig};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One scenario file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    pub net: String,
    #[serde(default)]
    pub seed: u64,
    pub route: RouteRef,
    pub traffic: Option<TrafficSpec>,
    #[serde(default, rename = "event")]
    pub events: Vec<EventSpec>,
    pub expect: Expect,
    /// The file it was read from.
    #[serde(skip)]
    pub path: PathBuf,
    /// SUMO additional files for the run (set by code, e.g. pinned light programs).
    #[serde(skip)]
    pub additional: Vec<PathBuf>,
}

/// The route a scenario drives: one route of a route file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RouteRef {
    pub file: PathBuf,
    pub id: String,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrafficSpec {
    pub vehicles: usize,
    pub pedestrians: usize,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EventSpec {
    /// With its place in the file, for the message when it names no kind.
    pub kind: toml::Spanned<String>,
    /// Metres along the route where it is set off (with its place in the file).
    pub at_m: toml::Spanned<f64>,
}

/// Assertions on the record. Absent ones are not checked. The values that can be out
/// of range keep their place in the file, for the message.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expect {
    pub status: Option<toml::Spanned<String>>,
    pub ds_min: Option<toml::Spanned<f64>>,
    pub rc_min: Option<toml::Spanned<f64>>,
    pub max_game_time_s: Option<toml::Spanned<f64>>,
    pub collisions_pedestrian: Option<usize>,
    pub collisions_vehicle: Option<usize>,
    pub collisions_layout: Option<usize>,
    pub red_light: Option<usize>,
    pub stop_infraction: Option<usize>,
    pub outside_route_lanes: Option<usize>,
    pub route_dev: Option<usize>,
    pub route_timeout: Option<usize>,
    pub vehicle_blocked: Option<usize>,
}

/// A scenario that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum RegressError {
    /// The scenario file (or the route file it names) cannot be read or is malformed.
    #[error(transparent)]
    File(#[from] FileError),
    #[error("{path}: {msg}")]
    Bad { path: String, msg: String },
    #[error("{path}")]
    Run {
        path: String,
        source: Box<super::batch::BatchError>,
    },
}

impl Scenario {
    /// Read and check a scenario file.
    pub fn read(path: &Path) -> Result<Scenario, RegressError> {
        let text = file_error::read_to_string(path)?;
        let at = |offset: usize, problem: Problem| {
            FileError::from(ParseError::new(path, line_col(&text, offset), problem))
        };
        let mut s: Scenario = toml::from_str(&text).map_err(|e| {
            let offset = e.span().map_or(0, |r| r.start);
            at(offset, Problem::Toml(e.message().to_string()))
        })?;
        s.path = path.to_path_buf();
        for e in &s.events {
            if EventKind::from_name(e.kind.get_ref()).is_none() {
                let problem = Problem::Invalid {
                    expected: format!(
                        "one of {}",
                        EventKind::ALL
                            .iter()
                            .map(|k| k.name())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                    found: e.kind.get_ref().clone(),
                };
                let err = ParseError::new(path, line_col(&text, e.kind.span().start), problem)
                    .in_element("[[event]]")
                    .at_attribute("kind");
                return Err(FileError::from(err).into());
            }
        }
        s.check_values(&text)?;
        Ok(s)
    }

    /// Values that parse but cannot be meant: found now, before anything is driven,
    /// rather than as a vacuous pass (an event that never runs) or a sure failure
    /// after the drive.
    fn check_values(&self, text: &str) -> Result<(), RegressError> {
        let out_of_range = |span: std::ops::Range<usize>,
                            table: &str,
                            key: &str,
                            expected: &str,
                            found: String| {
            let err = ParseError::new(
                &self.path,
                line_col(text, span.start),
                Problem::Invalid {
                    expected: expected.to_string(),
                    found,
                },
            )
            .in_element(table.to_string())
            .at_attribute(key);
            RegressError::from(FileError::from(err))
        };
        for e in &self.events {
            let v = *e.at_m.get_ref();
            if !(v.is_finite() && v >= 0.0) {
                return Err(out_of_range(
                    e.at_m.span(),
                    "[[event]]",
                    "at_m",
                    "a finite number of metres, at least 0",
                    v.to_string(),
                ));
            }
        }
        let x = &self.expect;
        for (key, v, lo, hi) in [
            ("ds_min", &x.ds_min, 0.0, 100.0),
            ("rc_min", &x.rc_min, 0.0, 100.0),
        ] {
            if let Some(v) = v {
                let n = *v.get_ref();
                if !(lo..=hi).contains(&n) {
                    return Err(out_of_range(
                        v.span(),
                        "[expect]",
                        key,
                        "a number from 0 to 100",
                        n.to_string(),
                    ));
                }
            }
        }
        if let Some(v) = &x.max_game_time_s {
            let n = *v.get_ref();
            if !(n.is_finite() && n > 0.0) {
                return Err(out_of_range(
                    v.span(),
                    "[expect]",
                    "max_game_time_s",
                    "a positive number of seconds",
                    n.to_string(),
                ));
            }
        }
        if let Some(v) = &x.status {
            let st = v.get_ref();
            if matches!(RouteStatus::parse(st), RouteStatus::Other(_)) {
                return Err(out_of_range(
                    v.span(),
                    "[expect]",
                    "status",
                    &format!(
                        "one of {}",
                        RouteStatus::KNOWN
                            .map(|s| format!("{:?}", s.as_str()))
                            .join(", ")
                    ),
                    format!("{st:?}"),
                ));
            }
        }
        Ok(())
    }

    /// The net and the one route this scenario drives, resolved against the project
    /// `root` and read: a missing route file or route id is an error naming the
    /// scenario, found before any scenario is driven.
    pub fn prepare(&self, root: &Path) -> Result<Prepared, RegressError> {
        let bad = |msg: String| RegressError::Bad {
            path: self.path.display().to_string(),
            msg,
        };
        let net_path = {
            let p = PathBuf::from(&self.net);
            if p.exists() || self.net.ends_with(".xml") || self.net.ends_with(".gz") {
                p
            } else {
                root.join("sumo-nets").join(format!("{}.net.xml", self.net))
            }
        };
        if !net_path.is_file() {
            return Err(bad(format!(
                "net \"{}\": no such net ({})",
                self.net,
                net_path.display()
            )));
        }
        let route_file = if self.route.file.is_absolute() {
            self.route.file.clone()
        } else {
            root.join(&self.route.file)
        };
        let mut routes = RouteFile::read(&route_file, Coords::Net)
            .map_err(|e| bad(format!("[route] file: {e}")))?;
        routes.routes.retain(|r| r.id == self.route.id);
        if routes.routes.is_empty() {
            return Err(bad(format!(
                "[route] id \"{}\": no such route in {}",
                self.route.id,
                route_file.display()
            )));
        }
        // The events must fit the route (a place past its end is an error now, not
        // after the other scenarios were driven).
        let net = Net::from_file(&net_path).map_err(|e| bad(e.to_string()))?;
        let plan = plan_route(&net, &routes.routes[0], &PlanOptions::default())
            .map_err(|e| bad(format!("[route]: {e}")))?;
        for spec in self.specs() {
            place(&net, &plan, &spec).map_err(|e| bad(format!("[[event]]: {e}")))?;
        }
        Ok(Prepared { net_path, routes })
    }

    /// The scripted events as the runner takes them.
    fn specs(&self) -> Vec<ScenarioSpec> {
        self.events
            .iter()
            .filter_map(|e| {
                EventKind::from_name(e.kind.get_ref())
                    .map(|k| ScenarioSpec::new(k, *e.at_m.get_ref()))
            })
            .collect()
    }

    /// Every failed assertion, as "what: measured, expected".
    pub fn check(&self, r: &RouteRecord) -> Vec<String> {
        let mut bad = Vec::new();
        let e = &self.expect;
        if let Some(st) = &e.status {
            let st = st.get_ref();
            if r.status.as_str() != st {
                bad.push(format!("status: {:?}, expected {st:?}", r.status.as_str()));
            }
        }
        if let Some(m) = e.ds_min.as_ref().map(|v| *v.get_ref()) {
            if r.scores.score_composed.0 < m {
                bad.push(format!(
                    "DS: {:.2}, expected >= {m}",
                    r.scores.score_composed.0
                ));
            }
        }
        if let Some(m) = e.rc_min.as_ref().map(|v| *v.get_ref()) {
            if r.scores.score_route.0 < m {
                bad.push(format!(
                    "RC: {:.2}, expected >= {m}",
                    r.scores.score_route.0
                ));
            }
        }
        if let Some(m) = e.max_game_time_s.as_ref().map(|v| *v.get_ref()) {
            if r.meta.duration_game > m {
                bad.push(format!(
                    "game time: {:.1} s, expected <= {m} s",
                    r.meta.duration_game
                ));
            }
        }
        for (kind, want) in self.expected_counts() {
            let got = r.count(kind);
            if got != want {
                bad.push(format!("{}: {got}, expected {want}", kind.key()));
            }
        }
        bad
    }

    fn expected_counts(&self) -> Vec<(InfractionKind, usize)> {
        let e = &self.expect;
        [
            (InfractionKind::CollisionPedestrian, e.collisions_pedestrian),
            (InfractionKind::CollisionVehicle, e.collisions_vehicle),
            (InfractionKind::CollisionLayout, e.collisions_layout),
            (InfractionKind::RedLight, e.red_light),
            (InfractionKind::StopSign, e.stop_infraction),
            (InfractionKind::OutsideRouteLanes, e.outside_route_lanes),
            (InfractionKind::RouteDeviation, e.route_dev),
            (InfractionKind::RouteTimeout, e.route_timeout),
            (InfractionKind::VehicleBlocked, e.vehicle_blocked),
        ]
        .into_iter()
        .filter_map(|(k, v)| v.map(|v| (k, v)))
        .collect()
    }
}

/// Every `*.toml` under the given files and folders, sorted.
pub fn collect(paths: &[PathBuf]) -> Result<Vec<PathBuf>, RegressError> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let rd = std::fs::read_dir(p).map_err(|source| FileError::io(p, source))?;
            let mut v: Vec<PathBuf> = rd
                .flatten()
                .map(|e| e.path())
                .filter(|f| f.extension().is_some_and(|x| x == "toml"))
                .collect();
            v.sort();
            out.extend(v);
        } else {
            out.push(p.clone());
        }
    }
    Ok(out)
}

/// A scenario's net and route, read ([`Scenario::prepare`]).
#[derive(Clone, Debug)]
pub struct Prepared {
    pub net_path: PathBuf,
    /// The route file with only the scenario's route.
    pub routes: RouteFile,
}

/// The outcome of one scenario.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub scenario: Scenario,
    pub record: RouteRecord,
    pub failures: Vec<String>,
    pub wall_s: f64,
}

/// Run one scenario with an agent from `make_agent`.
pub fn run_scenario(
    s: &Scenario,
    root: &Path,
    make_agent: &(dyn Fn() -> Box<dyn Agent> + Sync),
    work: &Path,
) -> Result<Outcome, RegressError> {
    let wall = std::time::Instant::now();
    let bad = |msg: String| RegressError::Bad {
        path: s.path.display().to_string(),
        msg,
    };
    let Prepared { net_path, routes } = s.prepare(root)?;
    let mut cfg = BatchConfig::new(routes, net_path, work.to_path_buf());
    cfg.episode.seed = s.seed;
    cfg.episode.additional = s.additional.clone();
    cfg.episode.traffic = s.traffic.as_ref().map(|t| TrafficConfig {
        vehicles: t.vehicles,
        pedestrians: t.pedestrians,
    });
    let specs = s.specs();
    cfg.events.pinned = BTreeMap::from([(s.route.id.clone(), specs)]);
    let events = std::sync::Mutex::new(Vec::new());
    let results = run_batch(&cfg, make_agent, &|_, outcome, _, _| {
        *events.lock().unwrap_or_else(|e| e.into_inner()) = outcome.events.clone();
    })
    .map_err(|e| RegressError::Run {
        path: s.path.display().to_string(),
        source: Box::new(e),
    })?;
    let record = results
        .records
        .into_iter()
        .next()
        .ok_or_else(|| bad("the route produced no record".into()))?;
    let mut failures = s.check(&record);
    // A scripted event that never ran makes the scenario vacuous: it fails.
    for (spec, state) in events.into_inner().unwrap_or_else(|e| e.into_inner()) {
        if matches!(state, EventState::Pending | EventState::Skipped) {
            failures.push(format!(
                "event {} at {} m: did not happen ({state:?})",
                spec.kind.name(),
                spec.trigger_s
            ));
        }
    }
    Ok(Outcome {
        scenario: s.clone(),
        record,
        failures,
        wall_s: wall.elapsed().as_secs_f64(),
    })
}

/// JUnit XML for a set of outcomes: one `<testsuite>` with a `<testcase>` per scenario
/// (classname: the scenario file, name: its `name`), a failed assertion as a
/// `<failure>` whose message lists them and whose text gives the route's scores.
pub fn junit_xml(outcomes: &[Outcome]) -> String {
    use quick_junit::{NonSuccessKind, Report, TestCase, TestCaseStatus, TestSuite};
    let secs = |s: f64| std::time::Duration::try_from_secs_f64(s).unwrap_or_default();
    let mut suite = TestSuite::new("tat-sumo regress");
    for o in outcomes {
        let r = &o.record;
        let status = if o.failures.is_empty() {
            TestCaseStatus::success()
        } else {
            let mut st = TestCaseStatus::non_success(NonSuccessKind::Failure);
            st.set_message(o.failures.join("; "));
            st.set_description(format!(
                "status {} DS {:.2} RC {:.2} IS {:.3}, game time {:.1} s",
                r.status.as_str(),
                r.scores.score_composed.0,
                r.scores.score_route.0,
                r.scores.score_penalty.0,
                r.meta.duration_game
            ));
            st
        };
        let mut case = TestCase::new(o.scenario.name.as_str(), status);
        case.set_classname(o.scenario.path.display().to_string());
        case.set_time(secs(o.wall_s));
        suite.add_test_case(case);
    }
    suite.set_time(secs(outcomes.iter().map(|o| o.wall_s).sum()));
    let mut report = Report::new("tat-sumo regress");
    report.set_time(suite.time.unwrap_or_default());
    report.add_test_suite(suite);
    // Serialising into memory fails only on I/O, which a Vec never has.
    report.to_string().unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    const GOOD: &str = "name = \"x\"\nnet = \"town05\"\n[route]\nfile = \"routes/town05_short.xml\"\nid = \"0\"\n[expect]\nstatus = \"Completed\"\nred_light = 0\n";

    #[test]
    fn reads_a_scenario_and_rejects_unknown_keys_with_their_line() {
        let d = tempfile::tempdir().unwrap();
        let s = Scenario::read(&write(d.path(), "good.toml", GOOD)).unwrap();
        assert_eq!(s.route.id, "0");
        assert_eq!(s.expect.red_light, Some(0));
        let bad = GOOD.replace("red_light = 0", "red_lights = 0");
        let e = Scenario::read(&write(d.path(), "bad.toml", &bad))
            .unwrap_err()
            .to_string();
        assert!(e.contains("bad.toml:8:") && e.contains("red_lights"), "{e}");
        let broken = write(d.path(), "broken.toml", "name = \n");
        let e = Scenario::read(&broken).unwrap_err().to_string();
        assert!(e.contains("broken.toml:1:"), "{e}");
        let ev = format!("{GOOD}[[event]]\nkind = \"meteor\"\nat_m = 3\n");
        let e = Scenario::read(&write(d.path(), "ev.toml", &ev))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("meteor") && e.contains("pedestrian_crossing"),
            "{e}"
        );
        assert!(
            e.contains("ev.toml:10:8: [[event]]: attribute \"kind\": expected one of "),
            "{e}"
        );
    }

    /// Values that parse but cannot be meant are errors when the file is read, with
    /// their line (before: a NaN or negative `at_m` passed with the event never run;
    /// `ds_min = 150`, `max_game_time_s = -1` or a misspelt status failed only after
    /// the drive).
    #[test]
    fn impossible_values_are_refused_when_read() {
        let d = tempfile::tempdir().unwrap();
        for (extra, replace, want) in [
            ("[[event]]\nkind = \"pedestrian_crossing\"\nat_m = nan\n", None, "bad.toml:11:8: [[event]]: attribute \"at_m\": expected a finite number of metres, at least 0, found \"NaN\""),
            ("[[event]]\nkind = \"pedestrian_crossing\"\nat_m = -5\n", None, "bad.toml:11:8: [[event]]: attribute \"at_m\": expected a finite number of metres, at least 0, found \"-5\""),
            ("", Some(("red_light = 0", "ds_min = 150")), "bad.toml:8:10: [expect]: attribute \"ds_min\": expected a number from 0 to 100, found \"150\""),
            ("", Some(("red_light = 0", "rc_min = -1")), "attribute \"rc_min\": expected a number from 0 to 100"),
            ("", Some(("red_light = 0", "max_game_time_s = -1")), "bad.toml:8:19: [expect]: attribute \"max_game_time_s\": expected a positive number of seconds, found \"-1\""),
            ("", Some(("\"Completed\"", "\"Complete\"")), "bad.toml:7:10: [expect]: attribute \"status\": expected one of \"Completed\", \"Failed\""),
        ] {
            let mut text = format!("{GOOD}{extra}");
            if let Some((a, b)) = replace {
                text = text.replace(a, b);
            }
            let e = Scenario::read(&write(d.path(), "bad.toml", &text))
                .unwrap_err()
                .to_string();
            assert!(e.contains(want), "{text}\n{e}");
        }
    }

    #[test]
    fn a_missing_route_file_or_route_is_found_when_prepared() {
        let d = tempfile::tempdir().unwrap();
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let s = Scenario::read(&write(d.path(), "ok.toml", GOOD)).unwrap();
        assert_eq!(s.prepare(root).unwrap().routes.routes.len(), 1);
        let gone = GOOD.replace("town05_short.xml", "town55_short.xml");
        let s = Scenario::read(&write(d.path(), "gone.toml", &gone)).unwrap();
        let e = s.prepare(root).unwrap_err().to_string();
        assert!(
            e.contains("gone.toml: [route] file: cannot read") && e.contains("town55_short.xml"),
            "{e}"
        );
        let no_id = GOOD.replace("id = \"0\"", "id = \"nope\"");
        let s = Scenario::read(&write(d.path(), "id.toml", &no_id)).unwrap();
        let e = s.prepare(root).unwrap_err().to_string();
        assert!(
            e.contains("id.toml: [route] id \"nope\": no such route"),
            "{e}"
        );
    }

    #[test]
    fn every_shipped_scenario_reads() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
        let files = collect(&[root.join("scenarios"), root.join("scenarios-tat")]).unwrap();
        assert!(files.len() >= 10, "{files:?}");
        for f in files {
            let s = Scenario::read(&f).unwrap_or_else(|e| panic!("{e}"));
            for e in &s.events {
                assert!(EventKind::from_name(e.kind.get_ref()).is_some());
            }
        }
    }

    #[test]
    fn junit_report_names_each_scenario_and_its_failures() {
        let record = RouteRecord::from_events(
            0,
            "0",
            &[],
            crate::units::Percent(100.0),
            true,
            None,
            crate::score::RouteMeta::default(),
            crate::score::LeaderboardVersion::V1_0,
        );
        let d = tempfile::tempdir().unwrap();
        let mut s = Scenario::read(&write(d.path(), "a&b.toml", GOOD)).unwrap();
        s.name = "stops <here> & \"there\"".into();
        let pass = Outcome {
            scenario: s.clone(),
            record: record.clone(),
            failures: vec![],
            wall_s: 1.25,
        };
        let fail = Outcome {
            failures: vec![
                "red_light: 1, expected 0".into(),
                "DS: 3.00, expected >= 80".into(),
            ],
            wall_s: 2.5,
            ..pass.clone()
        };
        let x = junit_xml(&[pass, fail]);
        let doc = roxmltree::Document::parse(&x).unwrap();
        let suite = doc
            .descendants()
            .find(|n| n.has_tag_name("testsuite"))
            .unwrap();
        assert_eq!(suite.attribute("tests"), Some("2"));
        assert_eq!(suite.attribute("failures"), Some("1"));
        assert_eq!(suite.attribute("errors"), Some("0"));
        assert_eq!(suite.attribute("time"), Some("3.750"));
        let cases: Vec<_> = suite
            .children()
            .filter(|n| n.has_tag_name("testcase"))
            .collect();
        assert_eq!(cases.len(), 2);
        assert_eq!(cases[0].attribute("name"), Some("stops <here> & \"there\""));
        assert!(cases[0]
            .attribute("classname")
            .unwrap()
            .ends_with("a&b.toml"));
        assert_eq!(cases[1].attribute("time"), Some("2.500"));
        let f = cases[1]
            .children()
            .find(|n| n.has_tag_name("failure"))
            .unwrap();
        assert_eq!(
            f.attribute("message"),
            Some("red_light: 1, expected 0; DS: 3.00, expected >= 80")
        );
        assert!(f.text().unwrap().starts_with("status "), "{x}");
        assert!(!cases[0].children().any(|n| n.is_element()));
    }
}
