//! The tables: every evaluation's records read back from its results folders, the
//! means with their intervals, the infractions per km, the claims' paired
//! differences, and the markdown (`tables.md`) and JSON (`tables.json`) that show them
//! beside the paper's numbers.
//!
//! Infractions per km are total count / total km driven over route × seed (km =
//! RC/100 · route length/1000, routes with RC > 0), as TransFuser's
//! `result_parser.py` reports them — not the leaderboard's global record, which sums
//! per-route rates.

use super::spec::{kind_label, shell_line, Experiment, Metric, PaperNumbers, TableKind};
use super::stats::{self, Estimate, Verdict};
use super::ExperimentError;
use crate::eval::provenance::Provenance;
use crate::numeric::Fnv1a;
use crate::score::{InfractionKind, Results, RouteRecord};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;

/// One record: a route driven with one seed.
#[derive(Clone, Debug, PartialEq)]
pub struct Drive {
    pub route: String,
    pub seed: u64,
    pub ds: f64,
    pub rc: f64,
    pub is: f64,
    /// Kilometres driven (RC × route length).
    pub km: f64,
    /// Infractions by kind, in the order of [`InfractionKind::ALL`].
    pub counts: [usize; 9],
    /// Of the red lights, those a fallback controller ran (`meta.fallback_red_lights`).
    pub fallback_red_lights: usize,
}

impl Drive {
    pub fn of(r: &RouteRecord, seed: u64) -> Drive {
        Drive {
            route: r.route_id.clone(),
            seed,
            ds: r.scores.score_composed.0,
            rc: r.scores.score_route.0,
            is: r.scores.score_penalty.0,
            km: r.km_driven(),
            counts: InfractionKind::ALL.map(|k| r.count(k)),
            fallback_red_lights: r.meta.fallback_red_lights,
        }
    }

    /// Infractions of `kinds` on this drive; none where no distance was driven (those
    /// routes are left out of per-km rates).
    fn count(&self, kinds: &[InfractionKind]) -> f64 {
        if self.km <= 0.0 {
            return 0.0;
        }
        kinds.iter().map(|&k| self.raw_count(k)).sum()
    }

    /// Infractions of `kind` on this drive, driven any distance or none.
    pub(super) fn raw_count(&self, kind: InfractionKind) -> f64 {
        let i = InfractionKind::ALL
            .iter()
            .position(|a| *a == kind)
            .expect("every kind is in ALL");
        self.counts[i] as f64
    }

    fn score(&self, m: Metric) -> f64 {
        match m {
            Metric::Ds => self.ds,
            Metric::Rc => self.rc,
            _ => self.is,
        }
    }
}

/// One model on one evaluation, all its seeds.
#[derive(Clone, Debug)]
pub struct Cell {
    pub evaluation: String,
    pub model: String,
    /// The records of the seeds whose evaluation is complete, ordered by route, seed.
    pub drives: Vec<Drive>,
    /// Seeds complete, and of how many.
    pub seeds_done: usize,
    pub seeds: usize,
    /// Records found in all its folders (complete or not), and the routes × seeds
    /// they are out of, where known.
    pub records: usize,
    pub expected: Option<usize>,
    /// The route file digest every seed's folder names.
    pub routes_sha256: Option<String>,
    /// One folder that holds its results (for messages).
    pub dir: Option<PathBuf>,
}

impl Cell {
    pub fn complete(&self) -> bool {
        self.seeds_done == self.seeds
    }

    pub(super) fn metric(&self, m: Metric, resamples: usize, seed: u64) -> Option<Estimate> {
        if !self.complete() {
            return None;
        }
        let seed = seed ^ Fnv1a::of(&format!("{}/{}/{}", self.evaluation, self.model, m.name()));
        if m.higher_is_better() {
            let xs: Vec<f64> = self.drives.iter().map(|d| d.score(m)).collect();
            stats::mean(&xs, resamples, seed)
        } else {
            let kinds = m.kinds();
            let c: Vec<f64> = self.drives.iter().map(|d| d.count(&kinds)).collect();
            let km: Vec<f64> = self.drives.iter().map(|d| d.km).collect();
            stats::rate(&c, &km, resamples, seed)
        }
    }
}

impl Cell {
    /// The mean count of `kind` per record (route × seed), every record counted.
    pub(super) fn per_route(
        &self,
        kind: InfractionKind,
        resamples: usize,
        seed: u64,
    ) -> Option<Estimate> {
        if !self.complete() {
            return None;
        }
        let seed = seed
            ^ Fnv1a::of(&format!(
                "{}/{}/per-route/{}",
                self.evaluation,
                self.model,
                kind.key()
            ));
        let xs: Vec<f64> = self.drives.iter().map(|d| d.raw_count(kind)).collect();
        stats::mean(&xs, resamples, seed)
    }
}

/// Read every seed's results of one model on one evaluation.
pub fn load_cell(exp: &Experiment, evaluation: &str, model: &str) -> Result<Cell, ExperimentError> {
    let e = exp
        .evaluation(evaluation)
        .expect("checked when the file was read");
    let mut cell = Cell {
        evaluation: evaluation.to_string(),
        model: model.to_string(),
        drives: Vec::new(),
        seeds_done: 0,
        seeds: e.seeds.len(),
        records: 0,
        expected: None,
        routes_sha256: None,
        dir: None,
    };
    let archive = exp.archive();
    for &seed in &e.seeds {
        // The evaluation's own folder, else its archived records.
        let Some(dir) = std::iter::once(exp.eval_dir(evaluation, model, seed))
            .chain(archive.iter().map(|a| a.eval_dir(evaluation, model, seed)))
            .find(|d| d.join("results.json").exists())
        else {
            continue;
        };
        let path = dir.join("results.json");
        let results = Results::read(&path)?;
        let prov = Provenance::read(&dir)?.ok_or_else(|| ExperimentError::Unpaired {
            what: format!("{}: results.json without provenance.json", dir.display()),
        })?;
        if prov.seed != seed {
            return Err(ExperimentError::Unpaired {
                what: format!(
                    "{}: driven with seed {}, its folder says {seed}",
                    dir.display(),
                    prov.seed
                ),
            });
        }
        match &cell.routes_sha256 {
            None => cell.routes_sha256 = Some(prov.routes_sha256.clone()),
            Some(d) if *d != prov.routes_sha256 => {
                return Err(ExperimentError::MixedRoutes {
                    evaluation: evaluation.to_string(),
                    a: cell.dir.clone().unwrap_or_default(),
                    b: dir,
                })
            }
            Some(_) => {}
        }
        cell.records += results.records.len();
        // Every seed drives the same route file: its route count times the seeds.
        cell.expected = Some(results.progress[1] * e.seeds.len());
        if results.eligible {
            cell.seeds_done += 1;
            cell.drives
                .extend(results.records.iter().map(|r| Drive::of(r, seed)));
        }
        cell.dir.get_or_insert(dir);
    }
    cell.drives
        .sort_by(|a, b| (&a.route, a.seed).cmp(&(&b.route, b.seed)));
    Ok(cell)
}

/// The numbers of one cell, as `tables.json` holds them.
#[derive(Clone, Debug, Serialize)]
pub struct CellSummary {
    pub evaluation: String,
    pub model: String,
    pub complete: bool,
    pub records: usize,
    pub expected_records: Option<usize>,
    pub ds: Option<Estimate>,
    pub rc: Option<Estimate>,
    pub is: Option<Estimate>,
    /// Kilometres driven over all records.
    pub km: f64,
    /// Infractions per km by record key.
    pub per_km: BTreeMap<&'static str, Option<Estimate>>,
    /// Infraction counts by record key.
    pub counts: BTreeMap<&'static str, usize>,
    /// Infractions per record (route × seed) by record key.
    pub per_route: BTreeMap<&'static str, Option<Estimate>>,
    /// Red lights a fallback controller ran, and on how many records.
    pub fallback_red_lights: usize,
    pub records_pushed_by_fallback: usize,
}

/// One claim's test.
#[derive(Clone, Debug, Serialize)]
pub struct ClaimResult {
    pub claim: String,
    pub model: String,
    pub baseline: String,
    pub metric: Metric,
    pub evaluation: String,
    /// Route × seed pairs compared (0 until both are evaluated).
    pub pairs: usize,
    pub model_value: Option<f64>,
    pub baseline_value: Option<f64>,
    /// model − baseline, paired.
    pub difference: Option<Estimate>,
    pub verdict: Option<Verdict>,
    pub paper_model: Option<f64>,
    pub paper_baseline: Option<f64>,
}

/// Everything the tables show.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub title: String,
    pub experiment: String,
    pub resamples: usize,
    pub bootstrap_seed: u64,
    pub confidence: f64,
    pub cells: Vec<CellSummary>,
    pub claims: Vec<ClaimResult>,
    /// Each model's training progress: epochs finished of the budget's.
    pub runs: Vec<RunSummary>,
}

/// A model's training, as far as it got.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    pub model: String,
    pub epochs_done: usize,
    pub epochs: usize,
    /// The lowest validation ADE of the finished epochs (metres).
    pub best_val_ade: Option<f64>,
    /// Training wall time over the finished epochs, seconds.
    pub seconds: f64,
}

impl Report {
    /// Read every evaluation the tables and claims need and compute them.
    pub fn compute(exp: &Experiment) -> Result<Report, ExperimentError> {
        let b = &exp.spec.bootstrap;
        let mut cells: BTreeMap<(String, String), Cell> = BTreeMap::new();
        for e in &exp.spec.evaluations {
            let mut digest: Option<(String, PathBuf)> = None;
            for m in exp.evaluated_models(e) {
                let cell = load_cell(exp, e.name.get_ref(), m.name.get_ref())?;
                if let (Some(d), Some(dir)) = (&cell.routes_sha256, &cell.dir) {
                    match &digest {
                        None => digest = Some((d.clone(), dir.clone())),
                        Some((first, first_dir)) if first != d => {
                            return Err(ExperimentError::MixedRoutes {
                                evaluation: e.name.get_ref().clone(),
                                a: first_dir.clone(),
                                b: dir.clone(),
                            })
                        }
                        Some(_) => {}
                    }
                }
                cells.insert((e.name.get_ref().clone(), m.name.get_ref().clone()), cell);
            }
        }
        let summaries = cells
            .values()
            .map(|c| {
                let per_km = InfractionKind::ALL
                    .iter()
                    .map(|k| (k.key(), c.metric(Metric::PerKm(*k), b.resamples, b.seed)))
                    .collect();
                let counts = InfractionKind::ALL
                    .iter()
                    .enumerate()
                    .map(|(i, k)| (k.key(), c.drives.iter().map(|d| d.counts[i]).sum()))
                    .collect();
                let per_route = InfractionKind::ALL
                    .iter()
                    .map(|k| (k.key(), c.per_route(*k, b.resamples, b.seed)))
                    .collect();
                CellSummary {
                    evaluation: c.evaluation.clone(),
                    model: c.model.clone(),
                    complete: c.complete(),
                    records: c.records,
                    expected_records: c.expected,
                    ds: c.metric(Metric::Ds, b.resamples, b.seed),
                    rc: c.metric(Metric::Rc, b.resamples, b.seed),
                    is: c.metric(Metric::Is, b.resamples, b.seed),
                    km: c.drives.iter().map(|d| d.km).sum(),
                    per_km,
                    counts,
                    per_route,
                    fallback_red_lights: c.drives.iter().map(|d| d.fallback_red_lights).sum(),
                    records_pushed_by_fallback: c
                        .drives
                        .iter()
                        .filter(|d| d.fallback_red_lights > 0)
                        .count(),
                }
            })
            .collect();
        let mut claims = Vec::new();
        for c in &exp.spec.claims {
            let metric = Metric::parse(c.metric.get_ref()).expect("checked when read");
            let (ev, mn, bn) = (
                c.evaluation.get_ref(),
                c.model.get_ref(),
                c.baseline.get_ref(),
            );
            let a = &cells[&(ev.clone(), mn.clone())];
            let z = &cells[&(ev.clone(), bn.clone())];
            let paper = |m: &str| {
                exp.model(m)
                    .and_then(|s| s.paper.get(ev))
                    .and_then(|p: &PaperNumbers| p.metric(metric))
            };
            let mut result = ClaimResult {
                claim: c.claim.clone(),
                model: mn.clone(),
                baseline: bn.clone(),
                metric,
                evaluation: ev.clone(),
                pairs: 0,
                model_value: a.metric(metric, b.resamples, b.seed).map(|e| e.value),
                baseline_value: z.metric(metric, b.resamples, b.seed).map(|e| e.value),
                difference: None,
                verdict: None,
                paper_model: paper(mn),
                paper_baseline: paper(bn),
            };
            if a.complete() && z.complete() {
                let seed = b.seed ^ Fnv1a::of(&format!("claim/{ev}/{mn}/{bn}/{}", metric.name()));
                let d = paired(a, z, metric, b.resamples, seed)?;
                result.pairs = a.drives.len();
                result.verdict = d.map(|d| Verdict::of(&d, metric.higher_is_better()));
                result.difference = d;
            }
            claims.push(result);
        }
        let mut runs = Vec::new();
        let archive = exp.archive();
        for m in exp.spec.models.iter().filter(|m| m.trains()) {
            let name = m.name.get_ref();
            let (mut done, mut rows) = crate::train::finished_epochs(&exp.run_dir(name))?;
            // A run gone with its machine: its archived epochs.
            if done == 0 {
                if let Some(r) = archive.as_ref().map(|a| a.run(name)).transpose()?.flatten() {
                    done = r.epochs.len();
                    rows = r.epochs;
                }
            }
            runs.push(RunSummary {
                model: name.clone(),
                epochs_done: done,
                epochs: exp.spec.budget.epochs,
                best_val_ade: rows
                    .iter()
                    .map(|r| r.val_ade)
                    .filter(|x| x.is_finite())
                    .min_by(f64::total_cmp),
                seconds: rows.iter().fold(0.0, |s, r| s + r.seconds),
            });
        }
        Ok(Report {
            title: exp.spec.title.clone(),
            experiment: exp.path.display().to_string(),
            resamples: b.resamples,
            bootstrap_seed: b.seed,
            confidence: stats::CONFIDENCE,
            cells: summaries,
            claims,
            runs,
        })
    }

    pub fn cell(&self, evaluation: &str, model: &str) -> Option<&CellSummary> {
        self.cells
            .iter()
            .find(|c| c.evaluation == evaluation && c.model == model)
    }

    /// `tables.json`.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("plain data serialises") + "\n"
    }

    /// `tables.md`: the notes, each table with the paper's numbers beside the
    /// measured ones, the claims, how every row was made, and how far each run got.
    pub fn to_markdown(&self, exp: &Experiment, agents: &BTreeMap<String, String>) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "# {}\n", self.title);
        let _ = writeln!(
            s,
            "<!-- Written by `tat-sumo experiment {}` (from `{}`); edit that file, not this. -->\n",
            exp.file_from_root.display(),
            exp.spec.root.display()
        );
        if let Some(seeds) = &exp.interim_seeds {
            let _ = writeln!(
                s,
                "**Interim**: seeds {seeds:?} only (`--seeds`); the file's other seeds are \
                 left out of every cell and claim.\n"
            );
        }
        if !exp.spec.notes.trim().is_empty() {
            let _ = writeln!(s, "{}\n", exp.spec.notes.trim());
        }
        let _ = writeln!(
            s,
            "SUMO numbers: the mean over route × seed, and in brackets its {:.0} % interval \
             (percentile bootstrap over route × seed, {} resamples, seed {}). Infractions \
             per km: total count / total km driven (km = RC × route length, routes with \
             RC > 0). \"not run\": no results yet; \"k/N\": only k of N records so far.\n",
            self.confidence * 100.0,
            self.resamples,
            self.bootstrap_seed
        );
        for t in &exp.spec.tables {
            let _ = writeln!(s, "## {}\n", t.title);
            match t.kind {
                TableKind::Scores => self.scores_table(&mut s, exp, t),
                TableKind::Infractions => self.infractions_table(&mut s, exp, t),
                TableKind::Levers => self.levers_table(&mut s, exp, t),
            }
            s.push('\n');
        }
        if !self.claims.is_empty() {
            self.claims_table(&mut s, exp);
        }
        self.commands(&mut s, exp, agents);
        s
    }

    fn scores_table(&self, s: &mut String, exp: &Experiment, t: &super::spec::TableSpec) {
        let mut head = vec!["Method".to_string()];
        for e in &t.evaluations {
            let label = eval_label(exp, e.get_ref());
            for m in ["DS", "RC", "IS"] {
                head.push(format!("{label} {m} (paper)"));
                head.push(format!("{label} {m} (SUMO)"));
            }
        }
        row(s, &head);
        row(s, &vec!["---".to_string(); head.len()]);
        for m in &t.models {
            let spec = exp.model(m.get_ref()).expect("checked");
            let mut cells = vec![spec.row.clone()];
            for e in &t.evaluations {
                let paper = spec.paper.get(e.get_ref());
                let c = self.cell(e.get_ref(), m.get_ref());
                for (metric, digits) in [(Metric::Ds, 2), (Metric::Rc, 2), (Metric::Is, 2)] {
                    cells.push(paper_value(paper.and_then(|p| p.metric(metric)), digits));
                    cells.push(measured(c, digits, |c| match metric {
                        Metric::Ds => c.ds,
                        Metric::Rc => c.rc,
                        _ => c.is,
                    }));
                }
            }
            row(s, &cells);
        }
    }

    fn infractions_table(&self, s: &mut String, exp: &Experiment, t: &super::spec::TableSpec) {
        let e = t.evaluations[0].get_ref();
        let models: Vec<_> = t
            .models
            .iter()
            .map(|m| exp.model(m.get_ref()).expect("checked"))
            .collect();
        // The paper's Table 2 order; a paper column only where the paper has numbers.
        let kinds = InfractionKind::TABLE_ORDER;
        let has_paper = |k: InfractionKind| {
            models
                .iter()
                .any(|m| m.paper.get(e).and_then(|p| p.per_km(k)).is_some())
        };
        let label = eval_label(exp, e);
        let mut head = vec![
            "Method".to_string(),
            format!("{label} DS (paper)"),
            format!("{label} DS (SUMO)"),
        ];
        for k in kinds {
            if has_paper(k) {
                head.push(format!("{} /km (paper)", kind_label(k)));
            }
            head.push(format!("{} /km (SUMO)", kind_label(k)));
        }
        row(s, &head);
        row(s, &vec!["---".to_string(); head.len()]);
        for spec in &models {
            let paper = spec.paper.get(e);
            let c = self.cell(e, spec.name.get_ref());
            let mut cells = vec![
                spec.row.clone(),
                paper_value(paper.and_then(|p| p.ds), 2),
                measured(c, 2, |c| c.ds),
            ];
            for k in kinds {
                if has_paper(k) {
                    cells.push(paper_value(paper.and_then(|p| p.per_km(k)), 2));
                }
                cells.push(measured(c, 2, |c| c.per_km.get(k.key()).copied().flatten()));
            }
            row(s, &cells);
        }
    }

    /// One row per model: the scores, the infractions issue 15 aims at as counts per
    /// route (its goal is stated per route), and what the row cost to train.
    fn levers_table(&self, s: &mut String, exp: &Experiment, t: &super::spec::TableSpec) {
        const KINDS: [(InfractionKind, &str); 3] = [
            (InfractionKind::RedLight, "Red lights / route"),
            (
                InfractionKind::CollisionVehicle,
                "Vehicle collisions / route",
            ),
            (InfractionKind::VehicleBlocked, "Blocked / route"),
        ];
        let e = t.evaluations[0].get_ref();
        let label = eval_label(exp, e);
        let mut head: Vec<String> = vec!["Change".into()];
        head.extend(["DS", "RC", "IS"].map(|m| format!("{label} {m}")));
        head.extend(KINDS.map(|(_, l)| l.to_string()));
        head.push("Red lights by a fallback (routes)".into());
        head.push("Training (h, epochs)".into());
        row(s, &head);
        row(s, &vec!["---".to_string(); head.len()]);
        for m in &t.models {
            let spec = exp.model(m.get_ref()).expect("checked");
            let c = self.cell(e, m.get_ref());
            let mut cells = vec![
                spec.row.clone(),
                measured(c, 2, |c| c.ds),
                measured(c, 2, |c| c.rc),
                measured(c, 2, |c| c.is),
            ];
            for (k, _) in KINDS {
                cells.push(measured(c, 2, |c| {
                    c.per_route.get(k.key()).copied().flatten()
                }));
            }
            cells.push(match c {
                Some(c) if c.complete => format!(
                    "{} ({} of {})",
                    c.fallback_red_lights, c.records_pushed_by_fallback, c.records
                ),
                _ => "—".into(),
            });
            cells.push(match (&spec.weights, &spec.dir) {
                // A row on another's weights costs no training of its own.
                (Some(w), _) => format!("0 ({}'s weights)", w.get_ref()),
                (None, Some(d)) => format!("0 ({})", d.get_ref().display()),
                (None, None) => self
                    .runs
                    .iter()
                    .find(|r| r.model == *m.get_ref())
                    .map_or("—".into(), |r| {
                        format!("{:.2} ({}/{})", r.seconds / 3600.0, r.epochs_done, r.epochs)
                    }),
            });
            row(s, &cells);
        }
    }

    fn claims_table(&self, s: &mut String, exp: &Experiment) {
        let _ = writeln!(s, "## Claims\n");
        let _ = writeln!(
            s,
            "Each claim as the paired difference model − baseline over the same routes and \
             seeds, with its {:.0} % interval: it holds when the whole interval is on the \
             claimed side of zero, does not hold when it is all on the other side, and \
             can't be told when it spans zero.\n",
            self.confidence * 100.0
        );
        row(
            s,
            &[
                "Claim",
                "Evaluation",
                "Paper",
                "SUMO: difference [95 % CI] (model vs baseline)",
                "Pairs",
                "Verdict",
            ]
            .map(String::from),
        );
        row(s, &vec!["---".to_string(); 6]);
        for c in &self.claims {
            let row_of = |m: &str| {
                exp.model(m)
                    .map(|s| s.row.clone())
                    .unwrap_or_else(|| m.into())
            };
            let paper = match (c.paper_model, c.paper_baseline) {
                (Some(a), Some(b)) => format!("{a:.2} vs {b:.2} ({:+.2})", a - b),
                _ => "—".into(),
            };
            let sumo = match (&c.difference, c.model_value, c.baseline_value) {
                (Some(d), Some(a), Some(b)) => {
                    format!(
                        "{:+.2} [{:+.2}, {:+.2}] ({a:.2} vs {b:.2})",
                        d.value, d.lo, d.hi
                    )
                }
                _ => "not run".into(),
            };
            let verdict = c.verdict.map_or("—", Verdict::as_str);
            row(
                s,
                &[
                    format!(
                        "{} ({}: {} vs {})",
                        c.claim,
                        c.metric.label(),
                        row_of(&c.model),
                        row_of(&c.baseline)
                    ),
                    eval_label(exp, &c.evaluation),
                    paper,
                    sumo,
                    c.pairs.to_string(),
                    verdict.to_string(),
                ],
            );
        }
        s.push('\n');
    }

    fn commands(&self, s: &mut String, exp: &Experiment, agents: &BTreeMap<String, String>) {
        let _ = writeln!(s, "## How each row was made\n");
        let _ = writeln!(
            s,
            "All at once: `tat-sumo experiment {}` (it trains what is missing, resumes what \
             is half done, skips what is done, then evaluates and writes these tables). \
             Each step alone, as it runs from the experiment's root (`{}` from the file's \
             folder):\n",
            exp.file_from_root.display(),
            exp.spec.root.display()
        );
        s.push_str("```sh\n");
        for m in exp.spec.models.iter().filter(|m| m.trains()) {
            s.push_str(&shell_line("tat-sumo", &exp.train_args(m)));
            s.push('\n');
        }
        for e in &exp.spec.evaluations {
            let _ = writeln!(s, "# {}", eval_label(exp, e.name.get_ref()));
            for m in exp.evaluated_models(e) {
                let name = m.name.get_ref();
                let agent = agents.get(name).map_or("?", String::as_str);
                for &seed in &e.seeds {
                    s.push_str(&shell_line(
                        "tat-sumo",
                        &exp.eval_args(e, name, agent, seed),
                    ));
                    s.push('\n');
                }
            }
        }
        s.push_str("```\n\n");
        let _ = writeln!(s, "## Runs\n");
        row(
            s,
            &["Model", "Epochs", "Best val ADE (m)", "Training time (h)"].map(String::from),
        );
        row(s, &vec!["---".to_string(); 4]);
        for r in &self.runs {
            row(
                s,
                &[
                    r.model.clone(),
                    format!("{}/{}", r.epochs_done, r.epochs),
                    r.best_val_ade.map_or("—".into(), |a| format!("{a:.3}")),
                    format!("{:.2}", r.seconds / 3600.0),
                ],
            );
        }
    }
}

/// The paired difference of two complete cells; their records must be the same
/// (route, seed) pairs.
pub(super) fn paired(
    a: &Cell,
    b: &Cell,
    metric: Metric,
    resamples: usize,
    seed: u64,
) -> Result<Option<Estimate>, ExperimentError> {
    let keys = |c: &Cell| {
        c.drives
            .iter()
            .map(|d| (d.route.clone(), d.seed))
            .collect::<Vec<_>>()
    };
    let (ka, kb) = (keys(a), keys(b));
    if ka != kb {
        let missing: Vec<String> = ka
            .iter()
            .filter(|k| !kb.contains(k))
            .chain(kb.iter().filter(|k| !ka.contains(k)))
            .take(5)
            .map(|(r, s)| format!("{r} seed {s}"))
            .collect();
        return Err(ExperimentError::Unpaired {
            what: format!(
                "{} and {} on {}: not the same routes and seeds (e.g. {})",
                a.model,
                b.model,
                a.evaluation,
                missing.join(", ")
            ),
        });
    }
    if a.routes_sha256 != b.routes_sha256 {
        return Err(ExperimentError::MixedRoutes {
            evaluation: a.evaluation.clone(),
            a: a.dir.clone().unwrap_or_default(),
            b: b.dir.clone().unwrap_or_default(),
        });
    }
    Ok(if metric.higher_is_better() {
        let xa: Vec<f64> = a.drives.iter().map(|d| d.score(metric)).collect();
        let xb: Vec<f64> = b.drives.iter().map(|d| d.score(metric)).collect();
        stats::paired_mean(&xa, &xb, resamples, seed)
    } else {
        let kinds = metric.kinds();
        let col = |c: &Cell| -> (Vec<f64>, Vec<f64>) {
            (
                c.drives.iter().map(|d| d.count(&kinds)).collect(),
                c.drives.iter().map(|d| d.km).collect(),
            )
        };
        let ((ca, kma), (cb, kmb)) = (col(a), col(b));
        stats::paired_rate((&ca, &kma), (&cb, &kmb), resamples, seed)
    })
}

fn eval_label(exp: &Experiment, name: &str) -> String {
    exp.evaluation(name)
        .and_then(|e| e.label.clone())
        .unwrap_or_else(|| name.to_string())
}

fn row(s: &mut String, cells: &[String]) {
    s.push('|');
    for c in cells {
        s.push(' ');
        s.push_str(&c.replace('|', "\\|"));
        s.push_str(" |");
    }
    s.push('\n');
}

fn paper_value(v: Option<f64>, digits: usize) -> String {
    v.map_or("—".into(), |x| format!("{x:.digits$}"))
}

/// A measured cell: the estimate with its interval, or how far its evaluation got.
fn measured(
    c: Option<&CellSummary>,
    digits: usize,
    get: impl Fn(&CellSummary) -> Option<Estimate>,
) -> String {
    let Some(c) = c else {
        return "not run".into();
    };
    if !c.complete {
        return match (c.records, c.expected_records) {
            (0, _) => "not run".into(),
            (k, Some(n)) => format!("{k}/{n}"),
            (k, None) => format!("{k}/?"),
        };
    }
    match get(c) {
        Some(e) => format!(
            "{:.digits$} [{:.digits$}, {:.digits$}]",
            e.value, e.lo, e.hi
        ),
        None => "—".into(),
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::eval::provenance::{Provenance, FORMAT};
    use crate::score::{Infractions, RouteMeta, RouteStatus, Scores};
    use crate::units::{Fraction, Percent};
    use std::path::Path;

    pub(crate) fn record(
        index: usize,
        route: &str,
        ds: f64,
        rc: f64,
        vehicles: usize,
    ) -> RouteRecord {
        let infractions = Infractions::<Vec<String>> {
            collisions_vehicle: vec!["hit".into(); vehicles],
            ..Default::default()
        };
        RouteRecord {
            index,
            route_id: format!("RouteScenario_{route}"),
            status: RouteStatus::Completed,
            infractions,
            scores: Scores {
                score_composed: Percent(ds),
                score_penalty: Fraction(ds / rc),
                score_route: Percent(rc),
            },
            meta: RouteMeta {
                duration_game: 10.0,
                duration_system: 1.0,
                route_length: 500.0,
                fallback_red_lights: 0,
            },
        }
    }

    /// One seed's results folder: `records` of a file of `total` routes.
    pub(crate) fn write(
        dir: &Path,
        seed: u64,
        records: Vec<RouteRecord>,
        total: usize,
        routes: &str,
    ) {
        let mut r = Results::new(total);
        for rec in records {
            r.upsert(rec);
        }
        r.write(&dir.join("results.json")).unwrap();
        Provenance {
            format: FORMAT.into(),
            tat_sumo_version: "0".into(),
            routes_file: "r.xml".into(),
            routes_sha256: routes.repeat(32),
            net: "n".into(),
            net_sha256: "nn".into(),
            agent: "tat-ct".into(),
            model_sha256: None,
            seed,
            traffic: None,
            events_per_km: 0.0,
            creep: true,
            heads: crate::agent::HeadsUse::Drive,
        }
        .write(dir)
        .unwrap();
    }

    fn experiment(out: &Path) -> Experiment {
        Experiment::parse(&experiment_text(out), &out.join("x.toml")).unwrap()
    }

    fn experiment_text(out: &Path) -> String {
        format!(
            r#"
out = "{}"
[budget]
data = ["d"]
epochs = 1
batch_size = 1
lr = 1e-4
[bootstrap]
resamples = 500
seed = 3
[[models]]
name = "a"
row = "Model A"
paper.e = {{ ds = 50.0, rc = 90.0, collisions_vehicle = 2.0, collisions_pedestrian = 0.5, collisions_layout = 0.0 }}
[[models]]
name = "b"
row = "Model B"
paper.e = {{ ds = 40.0 }}
[[models]]
name = "c"
row = "Model C"
[[evaluations]]
name = "e"
label = "Town X"
routes = "r.xml"
seeds = [0, 1]
[[tables]]
title = "T1"
kind = "scores"
evaluations = ["e"]
models = ["a", "b", "c"]
[[tables]]
title = "T2"
kind = "infractions"
evaluations = ["e"]
models = ["a", "b"]
[[tables]]
title = "Levers"
kind = "levers"
evaluations = ["e"]
models = ["a", "c"]
[[claims]]
claim = "A beats B"
model = "a"
baseline = "b"
metric = "ds"
evaluation = "e"
[[claims]]
claim = "A collides less than B"
model = "a"
baseline = "b"
metric = "collisions_per_km"
evaluation = "e"
[[claims]]
claim = "A beats C"
model = "a"
baseline = "c"
metric = "rc"
evaluation = "e"
"#,
            out.display()
        )
    }

    #[test]
    fn tables_come_from_the_records_and_claims_from_their_pairs() {
        let tmp = tempfile::tempdir().unwrap();
        let exp = experiment(tmp.path());
        // a: DS 80/60/40 on seed 0, 70/50/30 on seed 1; b: 10 less on every pair, and
        // one vehicle collision a route more; c: only seed 0 so far.
        let ds = [[80.0, 60.0, 40.0], [70.0, 50.0, 30.0]];
        for (seed, row) in ds.iter().enumerate() {
            let recs = |shift: f64, hits: usize| -> Vec<RouteRecord> {
                row.iter()
                    .enumerate()
                    .map(|(i, d)| record(i, &i.to_string(), d - shift, 100.0, hits + i % 2))
                    .collect()
            };
            for (m, shift, hits) in [("a", 0.0, 0), ("b", 10.0, 1)] {
                let dir = exp.eval_dir("e", m, seed as u64);
                write(&dir, seed as u64, recs(shift, hits), 3, "ab");
            }
        }
        write(
            &exp.eval_dir("e", "c", 0),
            0,
            vec![record(0, "0", 1.0, 50.0, 0)],
            3,
            "ab",
        );
        let report = Report::compute(&exp).unwrap();
        let a = report.cell("e", "a").unwrap();
        assert!(a.complete && a.records == 6);
        assert_eq!(a.ds.unwrap().value, 55.0);
        assert!(a.ds.unwrap().lo < 55.0 && a.ds.unwrap().hi > 55.0);
        // 2 collisions over 6 × 0.5 km for a; 8 for b.
        assert_eq!(a.km, 3.0);
        let a_rate = a.per_km["collisions_vehicle"].unwrap().value;
        assert!((a_rate - 2.0 / 3.0).abs() < 1e-12, "{a_rate}");
        assert_eq!(a.counts["collisions_vehicle"], 2);
        let c = report.cell("e", "c").unwrap();
        assert!(!c.complete && c.ds.is_none());
        assert_eq!((c.records, c.expected_records), (1, Some(6)));

        let claim = &report.claims[0];
        assert_eq!(claim.pairs, 6);
        let d = claim.difference.unwrap();
        assert_eq!((d.value, d.lo, d.hi), (10.0, 10.0, 10.0));
        assert_eq!(claim.verdict, Some(Verdict::Holds));
        assert_eq!(
            (claim.paper_model, claim.paper_baseline),
            (Some(50.0), Some(40.0))
        );
        let hits = &report.claims[1];
        let d = hits.difference.unwrap();
        assert!((d.value - (2.0 - 8.0) / 3.0).abs() < 1e-12, "{d:?}");
        assert_eq!(hits.verdict, Some(Verdict::Holds), "fewer is better: {d:?}");
        assert_eq!(hits.paper_model, Some(2.5));
        assert_eq!(hits.paper_baseline, None);
        assert_eq!(
            (report.claims[2].pairs, report.claims[2].verdict),
            (0, None)
        );

        // Same records, same bits.
        assert_eq!(Report::compute(&exp).unwrap().to_json(), report.to_json());

        let agents: BTreeMap<String, String> = ["a", "b", "c"]
            .iter()
            .map(|m| (m.to_string(), "tat-ct".to_string()))
            .collect();
        let md = report.to_markdown(&exp, &agents);
        let e = a.ds.unwrap();
        assert!(
            md.contains(&format!(
                "| Model A | 50.00 | 55.00 [{:.2}, {:.2}] | 90.00 |",
                e.lo, e.hi
            )),
            "{md}"
        );
        assert!(md.contains("| Model C | — | 1/6 |"), "{md}");
        assert!(
            md.contains(
                "Collisions with vehicles /km (paper) | Collisions with vehicles /km (SUMO)"
            ),
            "{md}"
        );
        assert!(md.contains("| A beats B (DS: Model A vs Model B) | Town X | 50.00 vs 40.00 (+10.00) | +10.00 [+10.00, +10.00] (55.00 vs 45.00) | 6 | holds |"), "{md}");
        assert!(md.contains("| not run | 0 | — |"), "{md}");
        // Levers: per route, every record counted (a: 0,1,0 hits on each seed).
        let per_route = a.per_route["collisions_vehicle"].unwrap();
        assert!((per_route.value - 2.0 / 6.0).abs() < 1e-12, "{per_route:?}");
        assert!(
            md.contains("| Change | Town X DS | Town X RC | Town X IS | Red lights / route | Vehicle collisions / route | Blocked / route | Red lights by a fallback (routes) | Training (h, epochs) |"),
            "{md}"
        );
        assert!(
            md.contains(&format!(
                "| Model A | 55.00 [{:.2}, {:.2}] | 100.00 [100.00, 100.00] |",
                e.lo, e.hi
            )),
            "{md}"
        );
        assert!(
            md.contains(&format!(
                "| 0.00 [0.00, 0.00] | {:.2} [{:.2}, {:.2}] | 0.00 [0.00, 0.00] | 0 (0 of 6) | 0.00 (0/1) |",
                per_route.value, per_route.lo, per_route.hi
            )),
            "{md}"
        );
        assert!(
            md.contains("| Model C | 1/6 | 1/6 | 1/6 | 1/6 | 1/6 | 1/6 | — | 0.00 (0/1) |"),
            "{md}"
        );
        assert!(
            md.contains("--out evals/e/b/seed-1") || md.contains("evals/e/b/seed-1"),
            "{md}"
        );
    }

    /// Interim tables: the claims paired on the seeds asked for alone, said so at the
    /// top; a row on another's weights shows no training of its own.
    #[test]
    fn interim_seeds_and_a_row_on_anothers_weights() {
        let tmp = tempfile::tempdir().unwrap();
        let text = experiment_text(tmp.path())
            .replace(
                "[[evaluations]]",
                "[[models]]\nname = \"a2\"\nrow = \"Model A, other use\"\nweights = \"a\"\neval = [\"--no-creep\"]\n[[evaluations]]",
            )
            .replace("models = [\"a\", \"c\"]", "models = [\"a\", \"a2\", \"c\"]");
        let mut exp = Experiment::parse(&text, &tmp.path().join("x.toml")).unwrap();
        for m in ["a", "b", "a2"] {
            let shift = if m == "b" { 10.0 } else { 0.0 };
            let recs: Vec<_> = (0..3)
                .map(|i| record(i, &i.to_string(), 50.0 - shift, 100.0, 0))
                .collect();
            write(&exp.eval_dir("e", m, 0), 0, recs, 3, "ab");
        }
        // Seed 1 not driven yet: the full tables have no claim, the interim ones do.
        let full = Report::compute(&exp).unwrap();
        assert_eq!(full.claims[0].verdict, None);
        assert_eq!(exp.tables_name(), "tables");
        exp.only_seeds(&[0]).unwrap();
        assert_eq!(exp.tables_name(), "tables-seeds-0");
        let report = Report::compute(&exp).unwrap();
        assert_eq!(report.claims[0].pairs, 3);
        assert_eq!(report.claims[0].verdict, Some(Verdict::Holds));
        assert!(
            report.runs.iter().all(|r| r.model != "a2"),
            "a2 trains nothing"
        );
        let md = report.to_markdown(&exp, &BTreeMap::new());
        assert!(md.contains("**Interim**: seeds [0] only"), "{md}");
        assert!(md.contains("| Model A, other use | 50.00"), "{md}");
        assert!(md.contains("| 0 (a's weights) |"), "{md}");
        let line = format!(
            "--model {} --out {} --no-creep",
            exp.model_dir("a").display(),
            exp.eval_dir("e", "a2", 0).display()
        );
        assert!(md.contains(&line), "{line} in {md}");
        let e = exp.only_seeds(&[7]).unwrap_err();
        assert!(
            e.contains("no evaluation drives any of them") && e.contains("\"e\" [0]"),
            "{e}"
        );
    }

    #[test]
    fn mixed_route_files_and_unpaired_records_are_refused() {
        let tmp = tempfile::tempdir().unwrap();
        let exp = experiment(tmp.path());
        for seed in [0u64, 1] {
            let recs: Vec<_> = (0..3)
                .map(|i| record(i, &i.to_string(), 50.0, 100.0, 0))
                .collect();
            write(&exp.eval_dir("e", "a", seed), seed, recs.clone(), 3, "ab");
            write(
                &exp.eval_dir("e", "b", seed),
                seed,
                recs,
                3,
                if seed == 1 { "cd" } else { "ab" },
            );
        }
        let e = Report::compute(&exp).unwrap_err().to_string();
        assert!(e.contains("drove different route files"), "{e}");
        // Same file digest, other route ids: the pairs do not match.
        let recs: Vec<_> = (0..3)
            .map(|i| record(i, &format!("x{i}"), 50.0, 100.0, 0))
            .collect();
        write(&exp.eval_dir("e", "b", 1), 1, recs, 3, "ab");
        let e = Report::compute(&exp).unwrap_err().to_string();
        assert!(
            e.contains("a and b on e: not the same routes and seeds"),
            "{e}"
        );
        // A folder whose provenance names another seed.
        let recs: Vec<_> = (0..3)
            .map(|i| record(i, &i.to_string(), 50.0, 100.0, 0))
            .collect();
        write(&exp.eval_dir("e", "b", 1), 0, recs, 3, "ab");
        let e = Report::compute(&exp).unwrap_err().to_string();
        assert!(e.contains("driven with seed 0, its folder says 1"), "{e}");
    }
}
