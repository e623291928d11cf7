//! Two agents' evaluations side by side, paired (`tat-sumo compare`): each side is one
//! or more `eval` folders (one per traffic seed), their records matched by route and
//! seed, every score and rate with its bootstrap interval and the paired difference
//! with a verdict — what an experiment's tables say of two rows, for any two
//! evaluations a user ran by hand (a shipped model against a fine-tuned one).
//!
//! Records are paired only where both sides drove the same route file on the same net
//! with the same traffic and scripted events; anything else is refused, never mixed.

use super::report::{paired, Cell, Drive};
use super::stats::{self, Estimate, Verdict};
use super::{ExperimentError, Metric};
use crate::eval::provenance::Provenance;
use crate::score::{InfractionKind, Results};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The metrics compared, in the order they are shown.
const METRICS: [Metric; 7] = [
    Metric::Ds,
    Metric::Rc,
    Metric::Is,
    Metric::CollisionsPerKm,
    Metric::PerKm(InfractionKind::RedLight),
    Metric::PerKm(InfractionKind::RouteTimeout),
    Metric::PerKm(InfractionKind::VehicleBlocked),
];

/// Infractions shown per record (route × seed), as the levers table counts them.
const PER_ROUTE: [InfractionKind; 4] = [
    InfractionKind::RedLight,
    InfractionKind::CollisionVehicle,
    InfractionKind::CollisionPedestrian,
    InfractionKind::VehicleBlocked,
];

/// One side: its name (the agent and model digest) and its folders' records.
#[derive(Clone, Debug)]
pub struct Side {
    pub name: String,
    pub cell: Cell,
    provenance: Provenance,
}

impl Side {
    /// Reads `dirs` (each an `eval --out` folder holding `results.json` and
    /// `provenance.json`), one traffic seed each, every one finished.
    pub fn read(dirs: &[PathBuf]) -> Result<Side, ExperimentError> {
        let unpaired = |what: String| ExperimentError::Unpaired { what };
        let mut first: Option<Provenance> = None;
        let mut drives = Vec::new();
        let mut seeds = Vec::new();
        for dir in dirs {
            let prov = Provenance::read(dir)?.ok_or_else(|| {
                unpaired(format!(
                    "{}: no provenance.json (expected an `eval --out` folder)",
                    dir.display()
                ))
            })?;
            let results = Results::read(&dir.join("results.json"))?;
            if !results.eligible {
                return Err(unpaired(format!(
                    "{}: {} of {} routes driven; finish it (`eval --resume`) first",
                    dir.display(),
                    results.progress[0],
                    results.progress[1]
                )));
            }
            if seeds.contains(&prov.seed) {
                return Err(unpaired(format!(
                    "{}: a second folder of seed {}",
                    dir.display(),
                    prov.seed
                )));
            }
            if let Some(f) = &first {
                let differences = setting_differences(f, &prov);
                if f.agent != prov.agent || f.model_sha256 != prov.model_sha256 {
                    return Err(unpaired(format!(
                        "{}: another agent or model than {}",
                        dir.display(),
                        dirs[0].display()
                    )));
                }
                if !differences.is_empty() {
                    return Err(unpaired(format!(
                        "{} and {}: other {}",
                        dirs[0].display(),
                        dir.display(),
                        differences.join(", ")
                    )));
                }
            }
            seeds.push(prov.seed);
            drives.extend(results.records.iter().map(|r| Drive::of(r, prov.seed)));
            first.get_or_insert(prov);
        }
        let provenance = first.ok_or_else(|| unpaired("no evaluation folders given".into()))?;
        drives.sort_by(|a, b| (&a.route, a.seed).cmp(&(&b.route, b.seed)));
        let name = match &provenance.model_sha256 {
            Some(d) => format!("{} ({})", provenance.agent, &d[..d.len().min(12)]),
            None => provenance.agent.clone(),
        };
        let cell = Cell {
            evaluation: provenance.routes_file.clone(),
            model: name.clone(),
            records: drives.len(),
            expected: Some(drives.len()),
            drives,
            seeds_done: seeds.len(),
            seeds: seeds.len(),
            routes_sha256: Some(provenance.routes_sha256.clone()),
            dir: dirs.first().cloned(),
        };
        Ok(Side {
            name,
            cell,
            provenance,
        })
    }
}

/// The settings two evaluations must share for their records to pair (seeds aside).
fn setting_differences(a: &Provenance, b: &Provenance) -> Vec<&'static str> {
    let mut d = Vec::new();
    if a.routes_sha256 != b.routes_sha256 {
        d.push("route file");
    }
    if a.net_sha256 != b.net_sha256 {
        d.push("net");
    }
    if a.traffic != b.traffic {
        d.push("traffic");
    }
    if a.events_per_km != b.events_per_km {
        d.push("scripted events per km");
    }
    d
}

/// One line of the comparison.
#[derive(Clone, Debug, Serialize)]
pub struct Line {
    /// `ds`, `red_light_per_km`, `red_light_per_route`, ...
    pub metric: String,
    pub model: Option<Estimate>,
    pub baseline: Option<Estimate>,
    /// model − baseline, paired by route and seed.
    pub difference: Option<Estimate>,
    /// Whether the model is better (`holds`: the interval on the better side of zero),
    /// worse, or the interval spans zero.
    pub verdict: Option<Verdict>,
}

/// Two sides compared (see the module docs).
#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    pub model: String,
    pub baseline: String,
    pub routes_file: String,
    pub seeds: Vec<u64>,
    pub pairs: usize,
    pub resamples: usize,
    pub bootstrap_seed: u64,
    pub confidence: f64,
    pub lines: Vec<Line>,
    /// Red lights a fallback controller ran (model, baseline).
    pub fallback_red_lights: (usize, usize),
}

impl Comparison {
    pub fn compute(
        model: &Side,
        baseline: &Side,
        resamples: usize,
        seed: u64,
    ) -> Result<Comparison, ExperimentError> {
        let differences = setting_differences(&model.provenance, &baseline.provenance);
        if !differences.is_empty() {
            return Err(ExperimentError::Unpaired {
                what: format!(
                    "{} and {}: other {}; paired comparisons need the same",
                    dir_of(&model.cell),
                    dir_of(&baseline.cell),
                    differences.join(", ")
                ),
            });
        }
        let (a, b) = (&model.cell, &baseline.cell);
        let mut lines = Vec::new();
        for m in METRICS {
            let s = seed ^ crate::numeric::Fnv1a::of(&m.name());
            let difference = paired(a, b, m, resamples, s)?;
            lines.push(Line {
                metric: m.name(),
                model: a.metric(m, resamples, s),
                baseline: b.metric(m, resamples, s),
                verdict: difference.map(|d| Verdict::of(&d, m.higher_is_better())),
                difference,
            });
        }
        for k in PER_ROUTE {
            let s = seed ^ crate::numeric::Fnv1a::of(&format!("{}_per_route", k.key()));
            let col = |c: &Cell| -> Vec<f64> { c.drives.iter().map(|d| d.raw_count(k)).collect() };
            let difference = stats::paired_mean(&col(a), &col(b), resamples, s);
            lines.push(Line {
                metric: format!("{}_per_route", k.key()),
                model: a.per_route(k, resamples, s),
                baseline: b.per_route(k, resamples, s),
                verdict: difference.map(|d| Verdict::of(&d, false)),
                difference,
            });
        }
        let mut seeds: Vec<u64> = a.drives.iter().map(|d| d.seed).collect();
        seeds.sort_unstable();
        seeds.dedup();
        let fallback = |c: &Cell| c.drives.iter().map(|d| d.fallback_red_lights).sum();
        Ok(Comparison {
            model: model.name.clone(),
            baseline: baseline.name.clone(),
            routes_file: model.provenance.routes_file.clone(),
            seeds,
            pairs: a.drives.len(),
            resamples,
            bootstrap_seed: seed,
            confidence: stats::CONFIDENCE,
            lines,
            fallback_red_lights: (fallback(a), fallback(b)),
        })
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a comparison serialises") + "\n"
    }

    /// A markdown table: metric | model | baseline | difference | verdict.
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{} against {} on {}, seeds {:?}: {} route × seed pairs; {:.0} % intervals \
             (bootstrap over pairs, {} resamples, seed {})\n",
            self.model,
            self.baseline,
            self.routes_file,
            self.seeds,
            self.pairs,
            self.confidence * 100.0,
            self.resamples,
            self.bootstrap_seed
        );
        let _ = writeln!(
            s,
            "| metric | model | baseline | model − baseline | verdict |"
        );
        let _ = writeln!(s, "| --- | ---: | ---: | ---: | --- |");
        let fmt = |e: &Option<Estimate>| {
            e.map_or("—".into(), |e| {
                format!("{:.2} [{:.2}, {:.2}]", e.value, e.lo, e.hi)
            })
        };
        for l in &self.lines {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                l.metric,
                fmt(&l.model),
                fmt(&l.baseline),
                fmt(&l.difference),
                l.verdict.map_or("—", |v| match v {
                    Verdict::Holds => "model better",
                    Verdict::DoesNotHold => "model worse",
                    Verdict::CantTell => "can't tell",
                })
            );
        }
        let _ = writeln!(
            s,
            "\nRed lights run by a fallback controller: model {}, baseline {}.",
            self.fallback_red_lights.0, self.fallback_red_lights.1
        );
        s
    }
}

fn dir_of(c: &Cell) -> String {
    c.dir
        .as_deref()
        .map_or_else(String::new, |d: &Path| d.display().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::report::tests::{record, write};

    /// Seeds 0 and 1 of three routes in `root/name-seed-S`; every route scores `ds`
    /// with `vehicles` collisions.
    fn side(root: &Path, name: &str, ds: f64, vehicles: usize) -> Vec<PathBuf> {
        [0u64, 1]
            .map(|seed| {
                let dir = root.join(format!("{name}-seed-{seed}"));
                let recs = (0..3)
                    .map(|i| record(i, &i.to_string(), ds + i as f64, 100.0, vehicles))
                    .collect();
                write(&dir, seed, recs, 3, "ab");
                dir
            })
            .to_vec()
    }

    #[test]
    fn pairs_by_route_and_seed_and_says_which_is_better() {
        let tmp = tempfile::tempdir().unwrap();
        let model = Side::read(&side(tmp.path(), "m", 60.0, 0)).unwrap();
        let baseline = Side::read(&side(tmp.path(), "b", 50.0, 1)).unwrap();
        let c = Comparison::compute(&model, &baseline, 500, 0).unwrap();
        assert_eq!((c.pairs, c.seeds.clone()), (6, vec![0, 1]));
        let line = |m: &str| c.lines.iter().find(|l| l.metric == m).unwrap();
        let ds = line("ds");
        assert_eq!(ds.model.unwrap().value, 61.0);
        assert_eq!(ds.baseline.unwrap().value, 51.0);
        // Every pair differs by exactly 10: the interval is the point.
        let d = ds.difference.unwrap();
        assert_eq!((d.value, d.lo, d.hi), (10.0, 10.0, 10.0));
        assert_eq!(ds.verdict, Some(Verdict::Holds));
        let v = line("collisions_vehicle_per_route");
        assert_eq!(v.difference.unwrap().value, -1.0);
        assert_eq!(
            v.verdict,
            Some(Verdict::Holds),
            "fewer collisions is better"
        );
        assert_eq!(line("red_light_per_route").verdict, Some(Verdict::CantTell));
        let md = c.to_markdown();
        let ds_row = md.lines().find(|l| l.starts_with("| ds |")).unwrap();
        assert!(
            ds_row.ends_with("| 10.00 [10.00, 10.00] | model better |"),
            "{md}"
        );
        assert!(
            md.contains("| collisions_vehicle_per_route | 0.00 [0.00, 0.00] | 1.00 [1.00, 1.00] |"),
            "{md}"
        );
        // Same inputs, same bits.
        let again = Comparison::compute(&model, &baseline, 500, 0).unwrap();
        assert_eq!(again.to_json(), c.to_json());
    }

    #[test]
    fn refuses_what_does_not_pair() {
        let tmp = tempfile::tempdir().unwrap();
        let model = Side::read(&side(tmp.path(), "m", 60.0, 0)).unwrap();
        // Another route file.
        let other = tmp.path().join("other");
        let recs = (0..3)
            .map(|i| record(i, &i.to_string(), 50.0, 100.0, 0))
            .collect();
        write(&other, 0, recs, 3, "cd");
        let b = Side::read(std::slice::from_ref(&other)).unwrap();
        let e = Comparison::compute(&model, &b, 100, 0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("other route file"), "{e}");
        // One seed against two: the pairs do not match.
        let one = side(tmp.path(), "one", 50.0, 0);
        let b = Side::read(&one[..1]).unwrap();
        let e = Comparison::compute(&model, &b, 100, 0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("not the same routes and seeds"), "{e}");
        // The same seed twice on one side.
        let e = Side::read(&[one[0].clone(), one[0].clone()])
            .unwrap_err()
            .to_string();
        assert!(e.contains("a second folder of seed 0"), "{e}");
        // An evaluation not finished.
        let half = tmp.path().join("half");
        write(&half, 0, vec![record(0, "0", 50.0, 100.0, 0)], 3, "ab");
        let e = Side::read(&[half]).unwrap_err().to_string();
        assert!(e.contains("1 of 3 routes driven"), "{e}");
        // Not an eval folder.
        let e = Side::read(&[tmp.path().join("nothing")])
            .unwrap_err()
            .to_string();
        assert!(e.contains("no provenance.json"), "{e}");
    }
}
