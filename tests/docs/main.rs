//! The documentation against the repository: every path the README and the doc comments of
//! `src/`, `tests/` and `benches/` name exists (paths are read from the repository root, or from
//! `src/` where a module doc names a sibling module, e.g. `report/svg.rs`).

use std::path::{Path, PathBuf};

/// The top-level folders a named path starts with.
const TOP_LEVEL: [&str; 10] = [
    "src/",
    "tests/",
    "reference/",
    "docs/",
    "examples/",
    "report/",
    "golden/",
    "benches/",
    ".ci/",
    ".cargo/",
];

/// The endings that make a token a file name (a folder is named with a trailing `/`).
const FILE_ENDINGS: [&str; 10] = [
    ".rs", ".csv", ".toml", ".md", ".svg", ".snap", ".txt", ".json", ".sh", ".py",
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The `.rs` files under `dir`, recursively.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// `a/{b,c}/d` → `a/b/d`, `a/c/d` (one level of braces).
fn expand_braces(token: &str) -> Vec<String> {
    match (token.find('{'), token.find('}')) {
        (Some(open), Some(close)) if open < close => token[open + 1..close]
            .split(',')
            .map(|alt| format!("{}{alt}{}", &token[..open], &token[close + 1..]))
            .collect(),
        _ => vec![token.to_string()],
    }
}

/// The repository paths named in `text`: tokens that start with a top-level folder (not in the
/// middle of another path) and end with a file ending or `/`.
fn named_paths(text: &str) -> Vec<String> {
    let allowed = |c: char| c.is_ascii_alphanumeric() || "_.-/{},".contains(c);
    let mut found = Vec::new();
    for start in TOP_LEVEL {
        for (at, _) in text.match_indices(start) {
            let before = text[..at].chars().next_back();
            if before.is_some_and(|c| c.is_ascii_alphanumeric() || "_.-/".contains(c)) {
                continue;
            }
            let token: String = text[at..].chars().take_while(|&c| allowed(c)).collect();
            // Sentence punctuation after the path, and a brace list's trailing comma.
            let token = token.trim_end_matches([',', '.']);
            for path in expand_braces(token) {
                let is_file = FILE_ENDINGS.iter().any(|e| path.ends_with(e));
                if is_file || path.ends_with('/') {
                    found.push(path);
                }
            }
        }
    }
    found
}

fn exists(path: &str) -> bool {
    root().join(path).exists() || root().join("src").join(path).exists()
}

#[test]
fn every_path_the_readme_and_the_doc_comments_name_exists() {
    let mut missing = Vec::new();
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    for path in named_paths(&readme) {
        if !exists(&path) {
            missing.push(format!("README.md names `{path}`"));
        }
    }
    let mut files = Vec::new();
    for dir in ["src", "tests", "benches"] {
        rust_files(&root().join(dir), &mut files);
    }
    let mut checked = 0;
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let docs: String = text
            .lines()
            .map(str::trim_start)
            .filter(|l| l.starts_with("//!") || l.starts_with("///"))
            .collect::<Vec<_>>()
            .join("\n");
        for path in named_paths(&docs) {
            checked += 1;
            if !exists(&path) {
                let name = file.strip_prefix(root()).unwrap_or(&file).display();
                missing.push(format!("{name} names `{path}`"));
            }
        }
    }
    // The scanner finds them (42 when this was written).
    assert!(
        checked > 30,
        "only {checked} paths found in the doc comments"
    );
    assert!(
        missing.is_empty(),
        "paths named that do not exist:\n{}",
        missing.join("\n")
    );
}

#[test]
fn named_paths_are_found_and_expanded() {
    let text =
        "see `src/report/svg.rs`, reference/paper/table{1,2}.csv and tests/cli/. Not a/src/x.rs";
    assert_eq!(
        named_paths(text),
        [
            "src/report/svg.rs",
            "tests/cli/",
            "reference/paper/table1.csv",
            "reference/paper/table2.csv"
        ]
    );
}

/// The layers below the harness (README, Layout) name nothing of the harness, the report or the
/// command line: `paper.rs` once reached the harness for its reference store, and through it the
/// model's and the schemes' unit tests did too.
#[test]
fn the_lower_layers_import_nothing_of_the_harness_the_report_or_the_cli() {
    let lower = [
        "src/model",
        "src/schemes",
        "src/simulate",
        "src/scenario",
        "src/files",
        "src/paper.rs",
        "src/reference.rs",
        "src/numfmt.rs",
        "src/parallel.rs",
        "src/export.rs",
    ];
    let mut files = Vec::new();
    for part in lower {
        let path = root().join(part);
        if path.is_dir() {
            rust_files(&path, &mut files);
        } else {
            files.push(path);
        }
    }
    assert!(files.len() > 30, "{} files", files.len());
    let mut found = Vec::new();
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for upper in [
                "crate::harness",
                "crate::report",
                "crate::cli",
                "crate::bench",
            ] {
                if code.contains(upper) {
                    let name = file.strip_prefix(root()).unwrap_or(&file).display();
                    found.push(format!("{name}:{}: {}", n + 1, line.trim()));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "lower layers reach up:\n{}",
        found.join("\n")
    );
}

/// The model, the schemes and the runs are cancelled through their run control, never by
/// reading the process's signal flag (`files::interrupt`) themselves.
#[test]
fn the_runs_are_cancelled_through_their_run_control_only() {
    let mut files = Vec::new();
    for part in ["src/model", "src/schemes", "src/simulate"] {
        rust_files(&root().join(part), &mut files);
    }
    let readers: Vec<String> = files
        .iter()
        .filter(|f| {
            std::fs::read_to_string(f).unwrap().lines().any(|l| {
                l.split("//")
                    .next()
                    .unwrap_or("")
                    .contains("interrupt::requested")
            })
        })
        .map(|f| f.strip_prefix(root()).unwrap_or(f).display().to_string())
        .collect();
    assert!(readers.is_empty(), "read the signal flag: {readers:?}");
}

/// What the README shows from the report (between `<!-- from report/VALIDATION.md -->` and
/// its end marker) is in the report, line for line: a model change that moves the report
/// cannot leave the README quoting old numbers.
#[test]
fn what_the_readme_quotes_from_the_report_is_in_the_report() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let report = std::fs::read_to_string(root().join("report/VALIDATION.md")).unwrap();
    let report_lines: std::collections::HashSet<&str> = report.lines().collect();
    let mut quoted = 0;
    let mut inside = false;
    let mut missing = Vec::new();
    for line in readme.lines() {
        if line.starts_with("<!-- from report/VALIDATION.md -->") {
            inside = true;
        } else if line.starts_with("<!-- end: from report/VALIDATION.md -->") {
            inside = false;
        } else if inside && !line.trim().is_empty() {
            quoted += 1;
            if !report_lines.contains(line) {
                missing.push(line);
            }
        }
    }
    assert!(
        !inside,
        "README: a quote from the report without its end marker"
    );
    assert!(quoted > 0, "README quotes nothing from the report");
    assert!(
        missing.is_empty(),
        "README lines quoted from report/VALIDATION.md that the report no longer has (regenerate the report, then copy them again):\n{}",
        missing.join("\n")
    );
}
