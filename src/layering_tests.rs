//! The floors of `lib.rs`'s layout table, checked against the code: every `crate::`
//! path in a module's files must name a module on a lower floor.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Floor of each top-level module, read from the table in `lib.rs`'s docs
/// (`//! | 3 | [`scenario`], [`control`] |`).
fn floors(lib_rs: &str) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    for line in lib_rs.lines() {
        let Some(row) = line.strip_prefix("//! |") else {
            continue;
        };
        let mut cells = row.split('|');
        let (Some(floor), Some(mods)) = (cells.next(), cells.next()) else {
            continue;
        };
        let Ok(floor) = floor.trim().parse::<usize>() else {
            continue;
        };
        for m in mods.split(',') {
            let name = m.trim().trim_start_matches("[`");
            let name = name.split('`').next().unwrap_or("");
            if !name.is_empty() {
                out.insert(name.to_string(), floor);
            }
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The modules a file names as `crate::<module>`, outside comments, with their lines.
fn crate_paths(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(at) = rest.find("crate::") {
            let before = rest[..at].chars().next_back();
            rest = &rest[at + "crate::".len()..];
            // `tat_sumo_crate::` or `$crate::` are not ours.
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '$') {
                continue;
            }
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() {
                out.push((i + 1, name));
            }
        }
    }
    out
}

#[test]
fn every_module_uses_only_lower_floors() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let lib = std::fs::read_to_string(src.join("lib.rs")).unwrap();
    let floors = floors(&lib);
    assert!(floors.len() >= 10, "the floors table in lib.rs: {floors:?}");
    let mut violations = Vec::new();
    for (module, &floor) in &floors {
        let mut files = Vec::new();
        let file = src.join(format!("{module}.rs"));
        if file.is_file() {
            files.push(file);
        }
        rust_files(&src.join(module), &mut files);
        assert!(
            !files.is_empty(),
            "module {module} of the table has no files"
        );
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            for (line, used) in crate_paths(&text) {
                match floors.get(&used) {
                    Some(&g) if g < floor || used == *module => {}
                    Some(&g) => violations.push(format!(
                        "{}:{line}: {module} (floor {floor}) uses {used} (floor {g})",
                        f.strip_prefix(&src).unwrap_or(&f).display()
                    )),
                    None => violations.push(format!(
                        "{}:{line}: {used} is not in lib.rs's floors table",
                        f.strip_prefix(&src).unwrap_or(&f).display()
                    )),
                }
            }
        }
    }
    // Every top-level module is in the table.
    for e in std::fs::read_dir(&src).unwrap().flatten() {
        let name = e
            .file_name()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        if ["lib", "main", "layering_tests"].contains(&name.as_str()) {
            continue;
        }
        if !floors.contains_key(&name) {
            violations.push(format!("src/{name}: not in lib.rs's floors table"));
        }
    }
    assert!(
        violations.is_empty(),
        "layering:\n{}",
        violations.join("\n")
    );
}

#[test]
fn the_checker_sees_paths_and_skips_comments() {
    let found = crate_paths(
        "use crate::net::Net;\nlet x = crate::geom::Point2::new(0.0, 0.0); // crate::sim\n$crate::y",
    );
    assert_eq!(found, vec![(1, "net".to_string()), (2, "geom".to_string())]);
    let f = floors("//! | 0 | [`units`], [`provision`] |\n//! | 2 | [`bench`](mod@bench) |\n");
    assert_eq!(f.get("provision"), Some(&0));
    assert_eq!(f.get("bench"), Some(&2));
}

/// Scripted events are data in `scenario` and run by `sim` (DESIGN.md): nothing in
/// `scenario` talks to SUMO, though the floors would allow `traci`.
#[test]
fn scenario_does_not_use_traci() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src.join("scenario"), &mut files);
    assert!(!files.is_empty());
    let mut uses = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        for (line, used) in crate_paths(&text) {
            if used == "traci" {
                uses.push(format!(
                    "{}:{line}",
                    f.strip_prefix(&src).unwrap_or(&f).display()
                ));
            }
        }
    }
    assert!(
        uses.is_empty(),
        "scenario uses traci at {}",
        uses.join(", ")
    );
}
