//! `summary.md`: the results for people. One row per route (id, status, DS, RC, IP,
//! infraction counts, keypoint length in metres, game time in seconds), the global
//! row (means ± sample standard deviations), and the per-km rates of the global
//! record (leaderboard 1.0 formula, see [`record`](super::record)).

use super::penalty::InfractionKind;
use super::record::{Results, LABELS};
use std::fmt::Write;

/// Short column names of the infraction counts, in the leaderboard's label order.
const COLUMNS: [(InfractionKind, &str); 9] = [
    (InfractionKind::CollisionPedestrian, "ped"),
    (InfractionKind::CollisionVehicle, "veh"),
    (InfractionKind::CollisionLayout, "layout"),
    (InfractionKind::RedLight, "red"),
    (InfractionKind::StopSign, "stop"),
    (InfractionKind::OutsideRouteLanes, "off-lane"),
    (InfractionKind::RouteDeviation, "dev"),
    (InfractionKind::RouteTimeout, "timeout"),
    (InfractionKind::VehicleBlocked, "blocked"),
];

fn pm(mean: f64, std: Option<f64>, digits: usize) -> String {
    match std {
        Some(s) => format!("{mean:.digits$} ± {s:.digits$}"),
        None => format!("{mean:.digits$}"),
    }
}

/// The summary of `results` as Markdown.
pub fn summary_markdown(results: &Results) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Results\n");
    let _ = writeln!(
        s,
        "{} of {} routes; entry status: {}.\n",
        results.records.len(),
        results.progress[1],
        if results.entry_status.is_empty() {
            "-"
        } else {
            &results.entry_status
        }
    );
    let _ = write!(s, "| index | route | status | DS | RC | IP |");
    for (_, c) in COLUMNS {
        let _ = write!(s, " {c} |");
    }
    let _ = writeln!(s, " length (m) | game time (s) |");
    let _ = write!(s, "|---:|---|---|---:|---:|---:|");
    for _ in COLUMNS {
        let _ = write!(s, "---:|");
    }
    let _ = writeln!(s, "---:|---:|");
    for r in &results.records {
        let _ = write!(
            s,
            "| {} | {} | {} | {:.2} | {:.2} | {:.3} |",
            r.index,
            r.route_id,
            r.status,
            r.scores.score_composed.0,
            r.scores.score_route.0,
            r.scores.score_penalty.0
        );
        for (k, _) in COLUMNS {
            let _ = write!(s, " {} |", r.count(k));
        }
        let _ = writeln!(
            s,
            " {:.1} | {:.1} |",
            r.meta.route_length, r.meta.duration_game
        );
    }
    if let Some(g) = &results.global_record {
        let sd = &g.scores_std_dev;
        let _ = write!(
            s,
            "| all | mean ± std | {} | {} | {} | {} |",
            g.status,
            pm(g.scores.score_composed.0, sd.score_composed, 2),
            pm(g.scores.score_route.0, sd.score_route, 2),
            pm(g.scores.score_penalty.0, sd.score_penalty, 3)
        );
        for (k, _) in COLUMNS {
            let n: usize = results.records.iter().map(|r| r.count(k)).sum();
            let _ = write!(s, " {n} |");
        }
        let _ = writeln!(
            s,
            " {:.1} | {:.1} |",
            g.meta.total_length, g.meta.duration_game
        );

        let _ = writeln!(
            s,
            "\n## Infractions per km\n\nSum over routes with RC > 0 of count / (RC/100 · length/1000), as leaderboard 1.0.\n"
        );
        let _ = writeln!(s, "| infraction | per km |\n|---|---:|");
        for (label, value) in LABELS.iter().zip(g.values()).skip(3) {
            let _ = writeln!(s, "| {label} | {value} |");
        }
        let pushed: Vec<String> = results
            .records
            .iter()
            .filter(|r| r.meta.fallback_red_lights > 0)
            .map(|r| format!("{} ({})", r.route_id, r.meta.fallback_red_lights))
            .collect();
        if !pushed.is_empty() {
            let _ = writeln!(
                s,
                "\nRed lights run while a fallback controller (the creep) drove or just after: {}.",
                pushed.join(", ")
            );
        }
        if let Some(ex) = &g.meta.exceptions {
            let _ = writeln!(s, "\n## Routes not completed\n");
            for (id, index, status) in ex {
                let _ = writeln!(s, "- {index} {id}: {status}");
            }
        }
    }
    s
}
