//! The documentation against the repository: every path every Markdown file of the repository
//! (the README, the guide in `docs/`, the READMEs of `reference/` and `fuzz/`, the report) and
//! the doc comments of `src/`, `tests/` and `benches/` name exists (paths are read from the
//! repository root, or from `src/` where a module doc names a sibling module, e.g.
//! `report/svg.rs`); the numbers the guide quotes from the report and the maps are theirs.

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

/// Every Markdown file of the repository outside `target/` and hidden folders.
fn markdown_files() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let e = e.unwrap();
            let name = e.file_name().to_string_lossy().to_string();
            let path = e.path();
            if name.starts_with('.') || name == "target" {
                continue;
            }
            if path.is_dir() {
                walk(&path, out);
            } else if name.ends_with(".md") {
                out.push(path);
            }
        }
    }
    let mut out = Vec::new();
    walk(root(), &mut out);
    out.sort();
    out
}

/// `first` and every `.md` page of `folder` (sorted), one text.
fn pages(first: &str, folder: &str) -> String {
    let mut text = std::fs::read_to_string(root().join(first)).unwrap();
    let mut pages: Vec<PathBuf> = std::fs::read_dir(root().join(folder))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    pages.sort();
    for p in pages {
        text.push('\n');
        text.push_str(&std::fs::read_to_string(p).unwrap());
    }
    text
}

/// The user's guide: the README and every page of `docs/`, one text.
fn guide() -> String {
    pages("README.md", "docs")
}

/// The validation report: its top page and every case's page, one text.
fn report() -> String {
    pages("report/VALIDATION.md", "report/cases")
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
    let pages = markdown_files();
    assert!(pages.len() > 20, "{} Markdown files", pages.len());
    for page in pages {
        let text = std::fs::read_to_string(&page).unwrap();
        let name = page
            .strip_prefix(root())
            .unwrap_or(&page)
            .display()
            .to_string();
        for path in named_paths(&text) {
            // The report names the digitization slots a user fills ("awaiting digitization").
            let slot = name.starts_with("report/") && path.starts_with("reference/digitized/");
            if !exists(&path) && !slot {
                missing.push(format!("{name} names `{path}`"));
            }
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
        "src/verification",
        "src/schemes",
        "src/simulate",
        "src/scenario",
        "src/files",
        "src/paper.rs",
        "src/reference",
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

/// What the guide shows from a report page (between `<!-- from report/… -->` and its end
/// marker) is in that page, line for line: a model change that moves the report cannot leave the
/// guide quoting old numbers.
#[test]
fn what_the_readme_quotes_from_the_report_is_in_the_report() {
    let readme = guide();
    let mut quoted = 0;
    let mut inside: Option<String> = None;
    let mut missing = Vec::new();
    for line in readme.lines() {
        if let Some(file) = line
            .strip_prefix("<!-- from ")
            .and_then(|r| r.strip_suffix(" -->"))
        {
            inside = Some(std::fs::read_to_string(root().join(file)).unwrap());
        } else if line.starts_with("<!-- end: from ") {
            inside = None;
        } else if let Some(page) = &inside
            && !line.trim().is_empty()
        {
            quoted += 1;
            if !page.lines().any(|l| l == line) {
                missing.push(line.to_string());
            }
        }
    }
    let inside = inside.is_some();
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

/// A number the README quotes from a generated file: `readme` and `source` are patterns of
/// the two texts (whitespace-insensitive) in which `{}` is a quoted number and `{_}` any number;
/// the quoted numbers must be the source's, in order, rounded to the README's digits.
struct Quote {
    readme: &'static str,
    /// The heading (a line of the source) below which `source` is sought, up to the next heading
    /// of the same level; "" for the whole file.
    under: &'static str,
    source: &'static str,
}

/// Collapse whitespace runs to one space.
fn squeezed(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The numbers of the first place `pattern` matches in `text` (the `{}` ones), or None.
fn match_numbers(text: &str, pattern: &str) -> Option<Vec<String>> {
    let mut pieces: Vec<(&str, Option<bool>)> = Vec::new();
    let mut rest = pattern;
    while let Some(i) = rest.find('{') {
        let (lit, tail) = rest.split_at(i);
        let (capture, len) = if tail.starts_with("{}") {
            (true, 2)
        } else if tail.starts_with("{_}") {
            (false, 3)
        } else {
            panic!("pattern `{pattern}`: a `{{` that is not `{{}}` or `{{_}}`")
        };
        pieces.push((lit, Some(capture)));
        rest = &tail[len..];
    }
    pieces.push((rest, None));
    let number_len = |s: &str| {
        let b = s.as_bytes();
        let mut i = 0;
        while i < b.len()
            && (b[i].is_ascii_digit()
                || b[i] == b'.'
                || ((b[i] == b'e' || b[i] == b'-' || b[i] == b'+') && i > 0))
        {
            i += 1;
        }
        while i > 0 && !b[i - 1].is_ascii_digit() {
            i -= 1;
        }
        i
    };
    let first = pieces[0].0;
    let mut start = 0;
    while let Some(found) = text[start..].find(first) {
        let mut at = start + found + first.len();
        let mut numbers = Vec::new();
        let mut matched = true;
        for (k, (_, capture)) in pieces.iter().enumerate() {
            let Some(capture) = capture else { break };
            let len = number_len(&text[at..]);
            if len == 0 {
                matched = false;
                break;
            }
            if *capture {
                numbers.push(text[at..at + len].to_string());
            }
            at += len;
            let next = pieces[k + 1].0;
            if !text[at..].starts_with(next) {
                matched = false;
                break;
            }
            at += next.len();
        }
        if matched {
            return Some(numbers);
        }
        start += found + first.len().max(1);
    }
    None
}

#[test]
fn quoted_numbers_are_matched_in_order() {
    let text = "| a | 1.25 | -3.50 % | x";
    assert_eq!(
        match_numbers(text, "| a | {_} | -{} % |"),
        Some(vec!["3.50".to_string()])
    );
    assert_eq!(match_numbers(text, "| b | {} |"), None);
    assert_eq!(
        match_numbers("0.1045 m, 2e-6.", "{} m, {}."),
        Some(vec!["0.1045".into(), "2e-6".into()])
    );
}

/// The source text below `heading` up to the next heading of its level.
fn under<'a>(text: &'a str, heading: &str) -> &'a str {
    if heading.is_empty() {
        return text;
    }
    let start = text
        .find(&format!("\n{heading}\n"))
        .unwrap_or_else(|| panic!("the report has no heading `{heading}`"));
    let level = heading.split(' ').next().unwrap();
    let body = &text[start + heading.len() + 2..];
    let end = body.find(&format!("\n{level} ")).unwrap_or(body.len());
    &body[..end]
}

/// The numbers the README quotes from `report/VALIDATION.md` outside the marked excerpt (the
/// CI drift check keeps the committed report the one `validate` writes): each is the report's,
/// rounded to the README's digits. After a model change that moves one, this test names it.
#[test]
fn the_numbers_the_readme_quotes_from_the_report_are_the_reports() {
    const RIGID: &str = "## The Sec. 3.1 rigid plate, baffled";
    const STEEL: &str = "## The steel plate under the step load (Sec. 3.2), baffled";
    const CFRP: &str = "## The CFRP plate under the exponential wave (Sec. 3.3), baffled";
    const LARGE: &str = "## Fig. 8(a) with the membrane";
    const QUOTES: &[Quote] = &[
        Quote {
            readme: "the immovable membrane lowers the peak by {} %, inside the paper's ±15 % band",
            under: LARGE,
            source: "the membrane lowers the thin plate's peak by {} % (immovable edges)",
        },
        Quote {
            readme: "(−{} % rigid,",
            under: RIGID,
            source: "| DAA1 baffled, exact added mass | {_} | -{} % |",
        },
        Quote {
            readme: "−{} % steel,",
            under: STEEL,
            source: "| DAA1 baffled, exact added-mass matrix (coupled) | {_} | -{} % |",
        },
        Quote {
            readme: "−{} % CFRP)",
            under: CFRP,
            source: "| DAA1 baffled, exact added-mass matrix (coupled) | {_} | -{} % |",
        },
        Quote {
            readme: "added mass is {} % low at the peak deflection on that plate",
            under: RIGID,
            source: "| DAA1 baffled, exact added mass | {_} | -{} % |",
        },
        Quote {
            readme: "on that plate ({} mm against {_} mm",
            under: RIGID,
            source: "| DAA1 baffled, exact added mass | {} |",
        },
        Quote {
            readme: "on that plate ({_} mm against {} mm",
            under: RIGID,
            source: "| exact acoustics, baffled | {} |",
        },
        Quote {
            readme: "first cavitates at {} ms under exact acoustics",
            under: RIGID,
            source: "| exact acoustics, baffled | {} | — | — |",
        },
        Quote {
            readme: "and at {} ms under DAA1 with the exact added mass",
            under: RIGID,
            source: "| DAA1 baffled, exact added mass | {} | -{_} % | {_} | | DAA1 baffled, paper's Mf/ms = 6.25 |",
        },
        Quote {
            readme: "is {} % (steel, step load)",
            under: STEEL,
            source: "| DAA1 baffled, exact added-mass matrix (coupled) | {_} | -{} % |",
        },
        Quote {
            readme: "and {} % (CFRP) below exact acoustics",
            under: CFRP,
            source: "| DAA1 baffled, exact added-mass matrix (coupled) | {_} | -{} % |",
        },
        Quote {
            readme: "nearer the peak (+{} %,",
            under: STEEL,
            source: "| DAA1 baffled, Greenspon | {_} | {} % |",
        },
        Quote {
            readme: "+{} %) with a larger",
            under: CFRP,
            source: "| DAA1 baffled, Greenspon | {_} | {} % |",
        },
        Quote {
            readme: "the peak moves {} % from M = 3 to M = 4 on the steel plate",
            under: STEEL,
            source: "| 4 × 4 | {_} | -{} % |",
        },
        Quote {
            readme: "(largest gap {} % with Mindlin's k = π²/12, against {_}–{_} % without)",
            under: "## NAFEMS FV52: thick simply-supported square plate (a/h = 10)",
            source: "the largest gap is {} %",
        },
        Quote {
            readme: "against {}–{_} % without)",
            under: "## NAFEMS FV52: thick simply-supported square plate (a/h = 10)",
            source: "is {} % to {_} % from the 3-D reference",
        },
        Quote {
            readme: "against {_}–{} % without)",
            under: "## NAFEMS FV52: thick simply-supported square plate (a/h = 10)",
            source: "is {_} % to {} % from the 3-D reference",
        },
        Quote {
            readme: "frequencies by {}–{_} % (the `table3` case",
            under: "## Rotary inertia (beyond the paper)",
            source: "| cfrp | 17 | [1,1] | {_} | {_} | -{} % |",
        },
        Quote {
            readme: "frequencies by {_}–{} % (the `table3` case",
            under: "## Rotary inertia (beyond the paper)",
            source: "| steel | 17 | [3,3] | {_} | {_} | -{} % |",
        },
        Quote {
            readme: "(a declared {}–{_} % gap:",
            under: "## Reddy & Chao (1981): symmetric cross-ply [0/90/0] square plate, E1/E2 = 40",
            source: "| 5 | {_} | {_} | -{} % |",
        },
        Quote {
            readme: "(a declared {_}–{} % gap:",
            under: "## Reddy & Chao (1981): symmetric cross-ply [0/90/0] square plate, E1/E2 = 40",
            source: "| 50 | {_} | {_} | -{} % |",
        },
    ];
    let readme = squeezed(&guide());
    let report = report();
    let mut faults = Vec::new();
    for q in QUOTES {
        let Some(quoted) = match_numbers(&readme, &squeezed(q.readme)) else {
            faults.push(format!("README no longer says `{}`", q.readme));
            continue;
        };
        let Some(source) = match_numbers(&squeezed(under(&report, q.under)), &squeezed(q.source))
        else {
            faults.push(format!(
                "report/VALIDATION.md ({}) no longer has `{}` (quoted by the README as `{}`)",
                q.under, q.source, q.readme
            ));
            continue;
        };
        assert_eq!(
            quoted.len(),
            source.len(),
            "quote `{}`: one number each",
            q.readme
        );
        for (ours, theirs) in quoted.iter().zip(&source) {
            let decimals = ours.split('.').nth(1).map_or(0, str::len);
            let rounded = format!("{:.*}", decimals, theirs.parse::<f64>().unwrap());
            if &rounded != ours {
                faults.push(format!(
                    "README `{}` quotes {ours}; the report says {theirs} ({rounded} to the README's digits) in `{}`",
                    q.readme, q.source
                ));
            }
        }
    }
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}

/// The README's counts of the threat map are those of the committed map (`docs/sweep/`, which
/// the CI drift check keeps the one `sweep` writes).
#[test]
fn the_readme_counts_of_the_threat_map_are_the_maps() {
    let csv = std::fs::read_to_string(root().join("docs/sweep/sweep.csv")).unwrap();
    let mut header = csv.lines().next().unwrap().split(',');
    let valid = header.position(|h| h == "valid").unwrap();
    let reason = valid + 1;
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let count = |f: &dyn Fn(&Vec<&str>) -> bool| rows.iter().filter(|r| f(r)).count();
    let inside = count(&|r| r[valid] == "true");
    let fails = |r: &Vec<&str>, bound: &str| r[reason].split('+').any(|b| b == bound);
    let large = count(&|r| fails(r, "large_deflection"));
    let short = count(&|r| fails(r, "cavitation"));
    let both = count(&|r| fails(r, "large_deflection") && fails(r, "cavitation"));
    let sentence = format!(
        "{inside} of the {} points are inside the model's validity; {large} exceed w_max/h = 0.5 (near, large charges) and {short} have τ/T0 < 2.1",
        rows.len()
    );
    let readme = squeezed(&guide());
    assert!(readme.contains(&sentence), "README should say: {sentence}");
    let both_sentence = format!("{both} points fail both");
    assert!(
        readme.contains(&both_sentence),
        "README should say: {both_sentence}"
    );
    // The large-deflection map (`docs/sweep_large_deflection/`), and how many of the linear
    // map's w_max/h > 0.5 points it brings inside its own bound.
    let ld = std::fs::read_to_string(root().join("docs/sweep_large_deflection/sweep.csv")).unwrap();
    let mut ld_header = ld.lines().next().unwrap().split(',');
    let ld_valid = ld_header.position(|h| h == "valid").unwrap();
    let ld_rows: Vec<Vec<&str>> = ld.lines().skip(1).map(|l| l.split(',').collect()).collect();
    let ld_count = |f: &dyn Fn(&Vec<&str>) -> bool| ld_rows.iter().filter(|r| f(r)).count();
    let ld_reason = ld_valid + 1;
    let ld_inside = ld_count(&|r| r[ld_valid] == "true");
    let ld_fails = |r: &Vec<&str>, bound: &str| r[ld_reason].split('+').any(|b| b == bound);
    let rotation = ld_count(&|r| ld_fails(r, "large_rotation"));
    let ld_short = ld_count(&|r| ld_fails(r, "cavitation"));
    let ld_both = ld_count(&|r| ld_fails(r, "large_rotation") && ld_fails(r, "cavitation"));
    let brought_back = rows
        .iter()
        .zip(&ld_rows)
        .filter(|(l, n)| {
            assert_eq!((l[0], l[1]), (n[0], n[1]), "the two maps share their grid");
            fails(l, "large_deflection") && !ld_fails(n, "large_rotation")
        })
        .count();
    let sentence = format!(
        "In large deflection {ld_inside} of the {} points are inside the model's validity; {rotation} exceed the slope bound |∇w| = 0.25 rad and {ld_short} have τ/T0 < 2.1 ({ld_both} points fail both). Of the {large} points beyond the linear model's w_max/h = 0.5, {brought_back} are inside the membrane model's own bound.",
        ld_rows.len()
    );
    assert!(readme.contains(&sentence), "README should say: {sentence}");
    // The failure map (`docs/sweep_failure/`): the linear map's columns, then the verdict.
    let failure = std::fs::read_to_string(root().join("docs/sweep_failure/sweep.csv")).unwrap();
    let f_header: Vec<&str> = failure.lines().next().unwrap().split(',').collect();
    let (f_valid, f_ratio, f_fails) = (
        f_header.iter().position(|h| *h == "valid").unwrap(),
        f_header.iter().position(|h| *h == "w_max_over_h").unwrap(),
        f_header.iter().position(|h| *h == "fails").unwrap(),
    );
    let f_rows: Vec<Vec<&str>> = failure
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    for (l, f) in rows.iter().zip(&f_rows) {
        assert_eq!(
            l[..],
            f[..l.len()],
            "the failure map's first columns are docs/sweep's"
        );
    }
    let failing: Vec<&Vec<&str>> = f_rows.iter().filter(|r| r[f_fails] == "true").collect();
    let failing_valid = failing.iter().filter(|r| r[f_valid] == "true").count();
    let smallest: f64 = failing
        .iter()
        .map(|r| r[f_ratio].parse::<f64>().unwrap())
        .fold(f64::INFINITY, f64::min);
    let sentence = format!(
        "With these strengths {} of the {} points fail somewhere on the plate, {failing_valid} of them inside the linear model's validity; the smallest w_max/h of a failing point is {}",
        failing.len(),
        f_rows.len(),
        undex_daa::numfmt::sig(smallest, 3)
    );
    assert!(readme.contains(&sentence), "README should say: {sentence}");
}

/// The guide's counts of the by-region maps (`docs/sweep_by_region/`, `docs/sweep_panel_by_region/`,
/// kept the ones `sweep` writes by the CI drift check) are those of their CSVs, against the
/// linear and large-deflection maps of the same grid.
#[test]
fn the_by_region_counts_are_the_maps() {
    let rows = |map: &str| -> (Vec<String>, Vec<Vec<String>>) {
        let csv = std::fs::read_to_string(root().join(format!("docs/{map}/sweep.csv"))).unwrap();
        let mut lines = csv.lines();
        let header = lines
            .next()
            .unwrap()
            .split(',')
            .map(str::to_string)
            .collect();
        let rows = lines
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect();
        (header, rows)
    };
    let column = |header: &[String], name: &str| header.iter().position(|h| h == name).unwrap();
    let valid_count = |map: &str| {
        let (h, r) = rows(map);
        let v = column(&h, "valid");
        r.iter().filter(|row| row[v] == "true").count()
    };
    let (header, by_region) = rows("sweep_by_region");
    let (valid, approach, spread) = (
        column(&header, "valid"),
        column(&header, "approach"),
        column(&header, "model_spread"),
    );
    let answered = |model: &str| by_region.iter().filter(|r| r[approach] == model).count();
    let answered_valid = |model: &str| {
        by_region
            .iter()
            .filter(|r| r[approach] == model && r[valid] == "true")
            .count()
    };
    let largest_spread = by_region
        .iter()
        .filter(|r| !r[spread].is_empty())
        .map(|r| r[spread].parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    let valid_by_region = by_region.iter().filter(|r| r[valid] == "true").count();
    let (linear, large) = (valid_count("sweep"), valid_count("sweep_large_deflection"));
    let largest_spread = format!("{} %", undex_daa::numfmt::sig(100.0 * largest_spread, 3));
    let sentence = format!(
        "By region {valid_by_region} of the {} points are answered validly: {} by DAA1 ({} of them valid) and {} in the band ({} valid), against {linear} by DAA1 alone and {large} in large deflection; the largest model spread in the band is {largest_spread}.",
        by_region.len(),
        answered("daa1"),
        answered_valid("daa1"),
        answered("band"),
        answered_valid("band"),
    );
    let guide = squeezed(&guide());
    assert!(
        guide.contains(&squeezed(&sentence)),
        "docs/sweep.md should say: {sentence}"
    );
    assert_eq!(
        answered("two_step"),
        0,
        "the CFRP map has no point below τ/T0 = 0.57"
    );
    let readme = format!(
        "Answered by the model of each point's region (`approach = \"by_region\"`, Sec. 5.2.2), {valid_by_region} of the {} points are answered validly, against {linear} by DAA1 alone and {large} in large deflection",
        by_region.len()
    );
    assert!(guide.contains(&readme), "README should say: {readme}");
    // No point below τ/T0 = 0.57 is invalid for τ/T0 (the done-when of the by-region map).
    let (ph, panel) = rows("sweep_panel_by_region");
    let (tau, pv, pa) = (
        column(&ph, "tau_over_t0"),
        column(&ph, "valid"),
        column(&ph, "approach"),
    );
    for (h, r) in [(&header, &by_region), (&ph, &panel)] {
        let (tau, reason) = (column(h, "tau_over_t0"), column(h, "invalid_reason"));
        for row in r.iter() {
            if row[tau].parse::<f64>().unwrap() < 0.57 {
                assert!(!row[reason].contains("cavitation"), "{row:?}");
            }
        }
    }
    let panel_valid = panel.iter().filter(|r| r[pv] == "true").count();
    // Every panel point is below τ/T0 = 0.57, so DAA1 alone would mark each invalid (τ/T0 < 2.1).
    assert!(
        panel
            .iter()
            .all(|r| r[pa] == "two_step" && r[tau].parse::<f64>().unwrap() < 0.57)
    );
    let sentence = format!(
        "On the panel {panel_valid} of the {} points are answered validly, every one by the two-step approach (DAA1 alone: 0 of {}).",
        panel.len(),
        panel.len()
    );
    assert!(
        guide.contains(&sentence),
        "docs/sweep.md should say: {sentence}"
    );
}

/// The ranges `docs/scenario.md` gives for the scenario keys are those the reader enforces
/// (`src/scenario/ranges.rs`): each "lo to hi (`NAME`)" of its table against the constant.
#[test]
fn the_scenario_guide_states_the_readers_ranges() {
    use undex_daa::scenario::*;
    let ranges: &[(&str, Range)] = &[
        ("FLUID_DENSITY_KG_PER_M3", FLUID_DENSITY_KG_PER_M3),
        ("SOUND_SPEED_M_PER_S", SOUND_SPEED_M_PER_S),
        ("PRESSURE_PA", PRESSURE_PA),
        ("DECAY_TIME_S", DECAY_TIME_S),
        ("CHARGE_MASS_KG", CHARGE_MASS_KG),
        ("STANDOFF_M", STANDOFF_M),
        ("AREAL_MASS_KG_PER_M2", AREAL_MASS_KG_PER_M2),
        ("AREAL_STIFFNESS_N_PER_M3", AREAL_STIFFNESS_N_PER_M3),
        ("ADDED_MASS_KG_PER_M2", ADDED_MASS_KG_PER_M2),
        ("LENGTH_M", LENGTH_M),
        ("SOLID_DENSITY_KG_PER_M3", SOLID_DENSITY_KG_PER_M3),
        ("DAMPING_RATIO", DAMPING_RATIO),
        ("MODULUS_PA", MODULUS_PA),
        ("THICKNESS_M", THICKNESS_M),
        ("YIELD_STRESS_PA", YIELD_STRESS_PA),
        ("TIME_STEP_S", TIME_STEP_S),
        ("DURATION_S", DURATION_S),
        ("TOLERANCE", TOLERANCE),
    ];
    let scalars: &[(&str, f64)] = &[
        ("MAX_MODES_PER_DIRECTION", MAX_MODES_PER_DIRECTION as f64),
        ("MIN_ASPECT_RATIO", MIN_ASPECT_RATIO),
        ("PLAUSIBLE_SIDE_M", PLAUSIBLE_SIDE_M),
        ("PLAUSIBLE_THICKNESS_M", PLAUSIBLE_THICKNESS_M),
        ("PLAUSIBLE_SLENDERNESS", PLAUSIBLE_SLENDERNESS),
        ("MAX_PLIES", MAX_PLIES as f64),
        ("MAX_OUTPUT_ROWS", MAX_OUTPUT_ROWS),
        (
            "MAX_SWEEP_POINTS_PER_AXIS",
            MAX_SWEEP_POINTS_PER_AXIS as f64,
        ),
    ];
    let text = std::fs::read_to_string(root().join("docs/scenario.md")).unwrap();
    let number = |t: &str| -> Option<f64> { t.trim().parse().ok() };
    let mut faults = Vec::new();
    let mut seen = 0;
    for (at, _) in text.match_indices(" (`") {
        let rest = &text[at + 3..];
        let Some(name) = rest.split('`').next() else {
            continue;
        };
        // The words before the constant, back to the cell's start or the last ';' or ','.
        let before = &text[..at];
        let start = before.rfind(['|', ';', ',']).map_or(0, |i| i + 1);
        let words = before[start..].trim();
        if let Some((_, range)) = ranges.iter().find(|(n, _)| *n == name) {
            seen += 1;
            let bounds: Vec<&str> = words.rsplit(' ').take(3).collect();
            // "lo to hi": [hi, "to", lo] read backwards.
            let ok = bounds.len() == 3
                && bounds[1] == "to"
                && number(bounds[2]) == Some(range.lo)
                && number(bounds[0]) == Some(range.hi);
            if !ok {
                faults.push(format!(
                    "`{name}`: the guide says `{words}`, the reader {} to {}",
                    range.lo, range.hi
                ));
            }
        } else if let Some((_, value)) = scalars.iter().find(|(n, _)| *n == name) {
            seen += 1;
            let numbers: Vec<f64> = words
                .split([' ', '≥'])
                .filter_map(|w| number(w.trim_end_matches(" m")))
                .collect();
            if !numbers.contains(value) {
                faults.push(format!(
                    "`{name}`: the guide says `{words}`, the reader {value}"
                ));
            }
        }
    }
    assert!(
        seen >= 25,
        "only {seen} constants found in docs/scenario.md"
    );
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}
