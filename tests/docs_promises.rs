//! What the docs and `--help` promise is what a user gets: the book's command-line
//! summary (`docs/book/src/guide/cli.md`) against every subcommand's `--help`, the algorithm lists, the
//! route-set JSON of `imoabc plan --json` against `docs/route-set.schema.json`, and the
//! Rust and Python version claims against the manifests.

use imoabc::algorithm::AlgorithmKind;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

mod common;
use common::validate;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &str) -> String {
    std::fs::read_to_string(root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Runs the binary; returns stdout, asserting success.
fn imoabc(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_imoabc"))
        .args(args)
        .output()
        .expect("the imoabc binary runs");
    assert!(
        out.status.success(),
        "imoabc {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

// ------------------------------------------------------------------ --help, parsed

/// One option of a `--help` page.
#[derive(Debug, Default)]
struct HelpFlag {
    takes_value: bool,
    default: Option<String>,
    possible: Option<Vec<String>>,
}

/// A subcommand's `--help`: its options, its positionals (name, required) and the
/// options its usage line marks as required.
#[derive(Debug, Default)]
struct Help {
    flags: BTreeMap<String, HelpFlag>,
    positionals: Vec<(String, bool)>,
    required: Vec<String>,
    subcommands: Vec<String>,
}

fn bracketed(text: &str, key: &str) -> Option<String> {
    let i = text.find(key)?;
    let rest = &text[i + key.len()..];
    Some(rest[..rest.find(']')?].trim().to_string())
}

fn parse_help(text: &str) -> Help {
    let mut help = Help::default();
    let usage = text
        .lines()
        .find(|l| l.starts_with("Usage:"))
        .expect("a usage line");
    for token in usage.split_whitespace().skip(2) {
        if let Some(name) = token.strip_prefix('<').and_then(|t| t.strip_suffix('>')) {
            if name != "COMMAND" {
                help.positionals.push((name.to_string(), true));
            }
        } else if let Some(name) = token.strip_prefix('[').and_then(|t| t.strip_suffix(']')) {
            if name != "OPTIONS" && name != "COMMAND" {
                help.positionals.push((name.to_string(), false));
            }
        } else if token.starts_with("--") {
            help.required.push(token.to_string());
        }
    }
    let mut section = "";
    let mut current: Option<(String, String)> = None;
    let finish = |current: &mut Option<(String, String)>, help: &mut Help| {
        if let Some((name, desc)) = current.take() {
            let flag = help.flags.entry(name).or_default();
            flag.default = bracketed(&desc, "[default: ");
            flag.possible = bracketed(&desc, "[possible values: ")
                .map(|v| v.split(", ").map(str::to_string).collect());
        }
    };
    for line in text.lines() {
        if !line.starts_with(' ') && line.ends_with(':') {
            finish(&mut current, &mut help);
            section = line;
            continue;
        }
        let trimmed = line.trim_start();
        match section {
            "Commands:" => {
                if let Some(name) = trimmed.split_whitespace().next() {
                    if name != "help" && line.starts_with("  ") && !line.starts_with("     ") {
                        help.subcommands.push(name.to_string());
                    }
                }
            }
            "Options:" if trimmed.starts_with('-') && line.len() - trimmed.len() <= 6 => {
                finish(&mut current, &mut help);
                let mut words = trimmed.split_whitespace();
                let mut name = words.next().unwrap_or_default().trim_end_matches(',');
                if !name.starts_with("--") {
                    name = words.next().unwrap_or_default();
                }
                let rest: Vec<&str> = words.collect();
                let takes_value = rest.first().is_some_and(|w| w.starts_with('<'));
                help.flags.insert(
                    name.to_string(),
                    HelpFlag {
                        takes_value,
                        ..HelpFlag::default()
                    },
                );
                current = Some((name.to_string(), rest.join(" ")));
            }
            "Options:" => {
                if let Some((_, desc)) = current.as_mut() {
                    desc.push(' ');
                    desc.push_str(trimmed);
                }
            }
            _ => {}
        }
    }
    finish(&mut current, &mut help);
    help.flags.remove("--help");
    help.flags.remove("--version");
    help
}

/// Every (sub)command path that does work: `["plan"]`, `["reproduce", "paths"]`, ...
fn commands() -> Vec<Vec<String>> {
    fn walk(path: Vec<String>, out: &mut Vec<Vec<String>>) {
        let mut args: Vec<&str> = path.iter().map(String::as_str).collect();
        args.push("--help");
        let help = parse_help(&imoabc(&args));
        if help.subcommands.is_empty() {
            out.push(path);
        } else {
            for sub in help.subcommands {
                let mut p = path.clone();
                p.push(sub);
                walk(p, out);
            }
        }
    }
    let mut out = Vec::new();
    walk(Vec::new(), &mut out);
    out
}

fn help_of(path: &[String]) -> Help {
    let mut args: Vec<&str> = path.iter().map(String::as_str).collect();
    args.push("--help");
    parse_help(&imoabc(&args))
}

// ------------------------------------------------------------------ the book's summary

/// One option in the book's summary.
#[derive(Debug)]
struct ReadmeFlag {
    optional: bool,
    value: Option<String>,
}

#[derive(Debug, Default)]
struct SummaryEntry {
    flags: BTreeMap<String, ReadmeFlag>,
    positionals: Vec<(String, bool)>,
}

/// The book's command-line page (its first code block is the summary of every command).
const CLI_PAGE: &str = "docs/book/src/guide/cli.md";

/// The summary block of the book's command-line page, one entry per `imoabc ...` line
/// (with its continuation lines), keyed by the subcommand path.
fn book_summary() -> BTreeMap<Vec<String>, SummaryEntry> {
    let section = read(CLI_PAGE);
    let start = section.find("```sh\n").expect("a code block") + 6;
    let block = &section[start..start + section[start..].find("```").unwrap()];
    let mut texts: Vec<String> = Vec::new();
    for line in block.lines() {
        let line = line.split(" # ").next().unwrap_or_default();
        if line.starts_with("imoabc ") {
            texts.push(line.to_string());
        } else if let Some(last) = texts.last_mut() {
            last.push(' ');
            last.push_str(line);
        }
    }
    let mut entries = BTreeMap::new();
    for text in texts {
        let tokens: Vec<&str> = text.split_whitespace().skip(1).collect();
        let words = if tokens[0] == "reproduce" { 2 } else { 1 };
        let path: Vec<String> = tokens[..words].iter().map(|s| s.to_string()).collect();
        let mut entry = SummaryEntry::default();
        let mut depth = 0i32;
        let mut i = words;
        while i < tokens.len() {
            let raw = tokens[i];
            let optional = depth > 0 || raw.starts_with('[');
            depth += raw.matches('[').count() as i32 - raw.matches(']').count() as i32;
            let content = raw.trim_matches(|c| c == '[' || c == ']');
            if content.starts_with("--") {
                let next = tokens.get(i + 1);
                let value = if raw.ends_with(']')
                    || next.is_none_or(|n| n.starts_with('[') || n.starts_with("--"))
                {
                    None
                } else {
                    i += 1;
                    let v = tokens[i];
                    depth -= v.matches(']').count() as i32;
                    Some(v.trim_end_matches(']').to_string())
                };
                let dup = entry
                    .flags
                    .insert(content.to_string(), ReadmeFlag { optional, value });
                assert!(dup.is_none(), "{path:?}: {content} twice in the summary");
            } else {
                entry.positionals.push((content.to_string(), !optional));
            }
            i += 1;
        }
        assert!(
            entries.insert(path.clone(), entry).is_none(),
            "{path:?} twice in the book's summary"
        );
    }
    entries
}

/// A placeholder such as `N`, `FILE`, `X,Y` or `A..B` (capitals, no lower-case letter).
fn is_placeholder(v: &str) -> bool {
    v.chars().any(|c| c.is_ascii_uppercase()) && !v.chars().any(|c| c.is_ascii_lowercase())
}

#[test]
fn the_books_command_line_matches_help() {
    let readme = book_summary();
    let commands = commands();
    assert!(commands.len() >= 7, "{commands:?}");
    let mut problems = Vec::new();
    for path in &commands {
        let Some(entry) = readme.get(path) else {
            problems.push(format!(
                "imoabc {}: missing from the summary",
                path.join(" ")
            ));
            continue;
        };
        let help = help_of(path);
        let cmd = format!("imoabc {}", path.join(" "));
        let mut say = |m: String| problems.push(format!("{cmd}: {m}"));
        for name in help.flags.keys() {
            if !entry.flags.contains_key(name) {
                say(format!("{name} is in --help but not in the summary"));
            }
        }
        if entry.positionals != help.positionals {
            say(format!(
                "positionals {:?} in the summary, {:?} in --help",
                entry.positionals, help.positionals
            ));
        }
        for (name, flag) in &entry.flags {
            let Some(h) = help.flags.get(name) else {
                say(format!("{name} is in the summary but not in --help"));
                continue;
            };
            let required = help.required.contains(name);
            if flag.optional == required {
                say(format!(
                    "{name} is {} in the summary but {} in --help",
                    if flag.optional {
                        "optional"
                    } else {
                        "required"
                    },
                    if required { "required" } else { "optional" }
                ));
            }
            if flag.value.is_some() != h.takes_value {
                say(format!("{name}: a value in one and not the other"));
            }
            let Some(value) = &flag.value else { continue };
            let listed: Vec<&str> = value.split(['|', ',']).collect();
            if let Some(possible) = &h.possible {
                if !is_placeholder(value) {
                    if let Some(bad) = listed.iter().find(|v| !possible.iter().any(|p| p == *v)) {
                        say(format!(
                            "{name}: {bad} is not a possible value {possible:?}"
                        ));
                    }
                    if value.contains('|') && listed != *possible {
                        say(format!(
                            "{name}: the summary lists {value}, --help {possible:?}"
                        ));
                    }
                }
            }
            match &h.default {
                Some(d) if value != d && !(value.contains('|') && listed.contains(&d.as_str())) => {
                    say(format!(
                        "{name}: the summary shows {value}, the default is {d}"
                    ))
                }
                None if !is_placeholder(value) && !value.contains('|') => say(format!(
                    "{name}: the summary shows {value}, but there is no default"
                )),
                _ => {}
            }
        }
    }
    for path in readme.keys() {
        if !commands.contains(path) {
            problems.push(format!(
                "the summary lists imoabc {}, which does not exist",
                path.join(" ")
            ));
        }
    }
    assert!(problems.is_empty(), "\n{}", problems.join("\n"));
}

#[test]
fn help_lists_every_algorithm() {
    let every = AlgorithmKind::names(&AlgorithmKind::EVERY);
    let multi = AlgorithmKind::names(&AlgorithmKind::MULTI_OBJECTIVE);
    for (args, list) in [
        (&["plan", "--help"][..], &every),
        (&["scen", "--help"][..], &every),
        (&["uf", "--help"][..], &multi),
        (&["reproduce", "uf", "--help"][..], &multi),
    ] {
        let help = imoabc(args);
        assert!(
            help.contains(&format!("[possible values: {list}]")),
            "{args:?} --help does not list {list}:\n{help}"
        );
    }
    // Every multi-objective algorithm is accepted where the list says so.
    for kind in AlgorithmKind::MULTI_OBJECTIVE {
        let out = imoabc(&[
            "uf",
            "--problem",
            "zdt1",
            "--algorithm",
            kind.name(),
            "--runs",
            "1",
            "--cycles",
            "1",
        ]);
        assert!(out.contains("IGD"), "{out}");
    }
}

// ------------------------------------------------------------------ the route-set schema

/// The schema, through the checker's module (`tests/common/mod.rs`).
fn schema() -> Value {
    common::route_set_schema()
}

fn plan_json(extra: &[&str]) -> Value {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("docs-promises");
    std::fs::create_dir_all(&dir).unwrap();
    let path: PathBuf = dir.join(format!("plan-{}.json", extra.join("-")));
    let mut args = vec!["plan", "--iterations", "5", "--colony", "20", "--json"];
    let p = path.display().to_string();
    args.push(&p);
    args.extend_from_slice(extra);
    imoabc(&args);
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

#[test]
fn plan_json_matches_the_route_set_schema() {
    let schema = schema();
    for extra in [
        &[][..],
        &["--algorithm", "abc", "--safe-distance", "3"][..],
        &[
            "--objectives",
            "length,safety,smoothness",
            "--min-turn-radius",
            "2",
        ][..],
    ] {
        let doc = plan_json(extra);
        validate(&schema, &schema, &doc, "$").unwrap_or_else(|e| panic!("{extra:?}: {e}"));
        let routes = doc["routes"].as_array().unwrap();
        assert!(!routes.is_empty());
        let filleted = extra.contains(&"--min-turn-radius");
        assert!(routes.iter().all(|r| r.get("fillet").is_some() == filleted));
    }
}

#[test]
fn the_schema_check_rejects_what_the_schema_forbids() {
    let schema = schema();
    let good = plan_json(&[]);
    type Spoil = fn(&mut Value);
    let broken: [(&str, Spoil); 9] = [
        ("four objectives", |d| {
            d["objectives"] = serde_json::json!(["length", "safety", "smoothness", "cost"])
        }),
        ("an objective value that is not a number", |d| {
            d["routes"][0]["objectives"]["length"] = "long".into()
        }),
        ("a route without smoothness", |d| {
            d["routes"][0].as_object_mut().unwrap().remove("smoothness");
        }),
        ("no routes", |d| {
            d.as_object_mut().unwrap().remove("routes");
        }),
        ("rank 0", |d| d["routes"][0]["rank"] = 0.into()),
        ("an unknown key", |d| d["colour"] = "red".into()),
        ("an unknown algorithm", |d| d["algorithm"] = "ga".into()),
        ("a 3-D start", |d| d["start"] = serde_json::json!([0, 0, 0])),
        ("a string length", |d| {
            d["routes"][0]["length"] = "long".into()
        }),
    ];
    for (what, spoil) in broken {
        let mut doc = good.clone();
        spoil(&mut doc);
        assert!(
            validate(&schema, &schema, &doc, "$").is_err(),
            "{what} passed"
        );
    }
}

#[test]
fn the_schema_names_every_algorithm() {
    let names: Vec<Value> = AlgorithmKind::EVERY
        .iter()
        .map(|k| k.name().into())
        .collect();
    assert_eq!(
        schema()["properties"]["algorithm"]["enum"],
        Value::Array(names)
    );
}

// ------------------------------------------------------------------ version claims

/// Every version written as `X.Y+` or `≥ X.Y` within 40 bytes after `word`.
fn claims(text: &str, word: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (i, _) in text.match_indices(word) {
        let window: String = text[i..].chars().take(40).collect();
        let bytes: Vec<char> = window.chars().collect();
        for j in 0..bytes.len() {
            if !bytes[j].is_ascii_digit()
                || (j > 0 && (bytes[j - 1].is_ascii_digit() || bytes[j - 1] == '.'))
            {
                continue;
            }
            let v: String = bytes[j..]
                .iter()
                .take_while(|c| c.is_ascii_digit() || **c == '.')
                .collect();
            let v = v.trim_end_matches('.').to_string();
            let after = bytes.get(j + v.chars().count()) == Some(&'+');
            let before: String = bytes[..j].iter().collect();
            // Only the first version after the word belongs to it.
            if v.contains('.') && (after || before.trim_end().ends_with('≥')) {
                out.push(v);
            }
            break;
        }
    }
    out
}

#[test]
fn version_claims_match_the_manifests() {
    let manifest = read("Cargo.toml");
    let rust = manifest
        .lines()
        .find_map(|l| l.strip_prefix("rust-version = "))
        .unwrap()
        .trim_matches('"')
        .to_string();
    let py_manifest = read("crates/pyimoabc/Cargo.toml");
    let abi3 = &py_manifest[py_manifest.find("abi3-py3").expect("an abi3 feature") + 8..];
    let minor: String = abi3.chars().take_while(char::is_ascii_digit).collect();
    let python = format!("3.{minor}");
    let pyproject = read("crates/pyimoabc/pyproject.toml");
    assert!(
        pyproject.contains(&format!("requires-python = \">={python}\"")),
        "pyproject.toml's requires-python is not >={python} (the abi3 minimum)"
    );
    let mut seen = (0, 0);
    for file in ["README.md", "crates/pyimoabc/README.md"] {
        let text = read(file);
        for v in claims(&text, "Rust") {
            assert_eq!(v, rust, "{file} claims Rust {v}+, rust-version is {rust}");
            seen.0 += 1;
        }
        for v in claims(&text, "Python") {
            assert_eq!(
                v, python,
                "{file} claims Python {v}+, the wheel is abi3-py3{minor}"
            );
            seen.1 += 1;
        }
    }
    assert!(seen.0 >= 2 && seen.1 >= 2, "too few claims found: {seen:?}");
}

/// The stagnation default that `plan --help` and the book's command-line page state is the library's.
#[test]
fn help_states_the_planners_patience() {
    let stated = format!(
        "{} for guided, none for paper",
        imoabc::planner::DEFAULT_PATIENCE
    );
    let help = imoabc(&["plan", "--help"]);
    assert!(
        help.contains(&stated),
        "plan --help does not say {stated}:\n{help}"
    );
    let page = read(CLI_PAGE);
    assert!(page.contains(&stated), "{CLI_PAGE} does not say {stated}");
}

// ------------------------------------------------------------------ links

/// The Markdown files a reader follows links in: the READMEs, ARCHITECTURE.md,
/// CHANGELOG.md and every page of the book.
fn markdown_files() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "md") {
                out.push(path);
            }
        }
    }
    let mut files: Vec<PathBuf> = ["README.md", "ARCHITECTURE.md", "CHANGELOG.md"]
        .iter()
        .chain(&["crates/pyimoabc/README.md"])
        .map(|f| root().join(f))
        .collect();
    walk(&root().join("docs/book/src"), &mut files);
    files
}

/// The targets of a page's inline links `[text](target)`, outside code blocks and spans.
fn link_targets(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut fenced = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            continue;
        }
        let unquoted: String = line.split('`').step_by(2).collect::<Vec<_>>().join("");
        let mut rest = unquoted.as_str();
        while let Some(i) = rest.find("](") {
            rest = &rest[i + 2..];
            let Some(end) = rest.find(')') else { break };
            out.push(rest[..end].to_string());
            rest = &rest[end..];
        }
    }
    out
}

#[test]
fn every_relative_link_in_the_docs_names_a_file_that_exists() {
    let mut broken = Vec::new();
    let mut seen = 0;
    for file in markdown_files() {
        for target in link_targets(&read(file.strip_prefix(root()).unwrap().to_str().unwrap())) {
            let path = target.split('#').next().unwrap_or_default();
            if path.is_empty() || path.contains("://") || path.starts_with("mailto:") {
                continue;
            }
            seen += 1;
            if !file.parent().unwrap().join(path).exists() {
                broken.push(format!(
                    "{}: {target}",
                    file.strip_prefix(root()).unwrap().display()
                ));
            }
        }
    }
    assert!(seen >= 20, "only {seen} relative links found");
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

#[test]
fn the_link_reader_finds_links_but_not_in_code() {
    let text = "see [a](x.md) and [b](y.md#part)\n`[c](no.md)`\n```\n[d](no.md)\n```\n";
    assert_eq!(link_targets(text), ["x.md", "y.md#part"]);
}
