//! The `imoabc` program as a user runs it: every subcommand once, small and fast, with the
//! keys of its JSON and the files it writes; `plan --json` against the route-set schema
//! and byte for byte across runs and thread counts; and each class of bad input giving
//! its documented exit status (2 for clap's usage errors, 1 for ours), a short message
//! that names the problem, and no output file. (`tests/cli_errors.rs` has the exact
//! message of every row of `docs/bad-input.md`.)

use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

mod common;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_imoabc"))
        .args(args)
        .output()
        .expect("the imoabc binary runs")
}

/// Runs and asserts success; returns stdout.
fn ok(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "imoabc {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// A fresh, empty folder for one test.
fn dir(test: &str) -> PathBuf {
    let d = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-program-{test}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

fn repo(path: &str) -> String {
    format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))
}

fn json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn keys(v: &Value) -> BTreeSet<String> {
    v.as_object()
        .unwrap_or_else(|| panic!("not an object: {v}"))
        .keys()
        .cloned()
        .collect()
}

fn set(names: &[&str]) -> BTreeSet<String> {
    names.iter().map(|s| s.to_string()).collect()
}

/// The file exists, is not empty and starts with `magic`.
fn assert_file(path: &Path, magic: &[u8]) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        bytes.len() > magic.len() && bytes.starts_with(magic),
        "{}: {} bytes starting {:?}",
        path.display(),
        bytes.len(),
        String::from_utf8_lossy(&bytes[..bytes.len().min(16)])
    );
}

const PNG: &[u8] = b"\x89PNG\r\n\x1a\n";

fn assert_svg(path: &Path) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(
        text.contains("<svg") && text.trim_end().ends_with("</svg>"),
        "{}",
        path.display()
    );
}

// ------------------------------------------------------------------ every subcommand

/// This file covers exactly the subcommands `imoabc --help` lists: a new one must get its
/// test here.
#[test]
fn the_subcommands_are_the_ones_tested_here() {
    let help = ok(&["--help"]);
    let listed: BTreeSet<String> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect();
    assert_eq!(
        listed,
        set(&[
            "plan",
            "reference",
            "scen",
            "reproduce",
            "uf",
            "map",
            "help"
        ]),
        "{help}"
    );
    let reproduce = ok(&["reproduce", "--help"]);
    assert!(
        reproduce.contains("  paths ") && reproduce.contains("  uf "),
        "{reproduce}"
    );
}

fn plan_args<'a>(out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["plan", "--iterations", "4", "--colony", "12", "--json", out];
    args.extend_from_slice(extra);
    args
}

#[test]
fn plan_writes_schema_valid_json_and_pictures() {
    let d = dir("plan");
    let (j, svg, png) = (
        d.join("routes.json"),
        d.join("routes.svg"),
        d.join("routes.png"),
    );
    let (js, svgs, pngs) = (s(&j), s(&svg), s(&png));
    let stdout = ok(&plan_args(&js, &["--svg", &svgs, "--png", &pngs]));
    for path in [&js, &svgs, &pngs] {
        assert!(stdout.contains(&format!("wrote {path}")), "{stdout}");
    }
    assert!(
        stdout.starts_with("rank       length       safety  membership"),
        "{stdout}"
    );

    let doc = json(&j);
    let schema = common::route_set_schema();
    common::validate(&schema, &schema, &doc, "$").unwrap();
    assert_eq!(
        keys(&doc),
        set(&[
            "map",
            "width",
            "height",
            "start",
            "goal",
            "algorithm",
            "seed",
            "objectives",
            "min_turn_radius",
            "evaluations",
            "cycles",
            "stop_reason",
            "routes"
        ])
    );
    assert_eq!(doc["map"], "bundled map 1");
    assert_eq!(
        (doc["start"].clone(), doc["goal"].clone()),
        (
            serde_json::json!([0.0, 0.0]),
            serde_json::json!([100.0, 100.0])
        )
    );
    assert_eq!(
        (doc["algorithm"].as_str(), doc["seed"].as_u64()),
        (Some("imoabc"), Some(1))
    );
    let routes = doc["routes"].as_array().unwrap();
    assert!(!routes.is_empty());
    let mut total = 0.0;
    for (i, r) in routes.iter().enumerate() {
        assert_eq!(
            keys(r),
            set(&[
                "rank",
                "waypoints",
                "length",
                "safety",
                "smoothness",
                "objectives",
                "membership"
            ])
        );
        // One field per objective, equal to the measured length and safety.
        assert_eq!(keys(&r["objectives"]), set(&["length", "safety"]));
        assert_eq!(r["objectives"]["length"], r["length"]);
        let (a, b) = (
            r["objectives"]["safety"].as_f64().unwrap(),
            r["safety"].as_f64().unwrap(),
        );
        assert!((a - b).abs() <= 1e-12 * b.max(1.0), "{a} vs {b}");
        assert_eq!(r["rank"].as_u64(), Some(i as u64 + 1));
        let w = r["waypoints"].as_array().unwrap();
        assert_eq!((&w[0], w.last().unwrap()), (&doc["start"], &doc["goal"]));
        total += r["membership"].as_f64().unwrap();
    }
    assert!((total - 1.0).abs() < 1e-9, "memberships sum to {total}");
    // The summary line agrees with the file.
    let line = format!(
        "{} routes, {} evaluations",
        routes.len(),
        doc["evaluations"]
    );
    assert!(stdout.contains(&line), "{line:?} not in {stdout}");
    assert_svg(&svg);
    assert_file(&png, PNG);
}

#[test]
fn plan_json_is_byte_identical_for_a_seed_and_any_thread_count() {
    let d = dir("determinism");
    let plan = |name: &str, extra: &[&str]| {
        let path = d.join(name);
        ok(&plan_args(&s(&path), extra));
        std::fs::read(&path).unwrap()
    };
    let first = plan("a.json", &["--seed", "3"]);
    assert_eq!(
        first,
        plan("b.json", &["--seed", "3"]),
        "same seed, two runs"
    );
    let one = plan("t1.json", &["--seed", "3", "--threads", "1"]);
    let two = plan("t2.json", &["--seed", "3", "--threads", "2"]);
    assert_eq!(one, two, "--threads 1 vs --threads 2");
    assert_eq!(first, one, "default threads vs one");
    // The seed must matter for the routes themselves (not only the "seed" field).
    let routes = |bytes: &[u8]| serde_json::from_slice::<Value>(bytes).unwrap()["routes"].clone();
    assert_ne!(
        routes(&first),
        routes(&plan("c.json", &["--seed", "4"])),
        "the seed must matter"
    );
}

#[test]
fn reference_writes_its_front() {
    let d = dir("reference");
    let (j, svg) = (d.join("front.json"), d.join("front.svg"));
    let map = repo("maps/map1.bmp");
    let stdout = ok(&[
        "reference",
        &map,
        "--start",
        "0,0",
        "--goal",
        "100,100",
        "--levels",
        "4",
        "--json",
        &s(&j),
        "--svg",
        &s(&svg),
    ]);
    assert_says(&stdout, &["reference front of", "4 points from 4 levels"]);
    let doc = json(&j);
    assert_eq!(keys(&doc), set(&["start", "goal", "points"]));
    let points = doc["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    let (mut clearance, mut length) = (-1.0, 0.0);
    for p in points {
        assert_eq!(keys(p), set(&["clearance", "length", "waypoints"]));
        let (c, l) = (
            p["clearance"].as_f64().unwrap(),
            p["length"].as_f64().unwrap(),
        );
        assert!(c > clearance && l >= length, "the front rises: {c} {l}");
        (clearance, length) = (c, l);
        let w = p["waypoints"].as_array().unwrap();
        assert_eq!((&w[0], w.last().unwrap()), (&doc["start"], &doc["goal"]));
    }
    // The straight diagonal is blocked on map 1, so the shortest is longer than 100 √2.
    assert!(points[0]["length"].as_f64().unwrap() > 100.0 * 2f64.sqrt());
    assert_svg(&svg);
}

#[test]
fn scen_reports_each_scenario() {
    let j = dir("scen").join("scen.json");
    let stdout = ok(&[
        "scen",
        &repo("maps/movingai/Boston_0_256.map.scen"),
        "--buckets",
        "0..1",
        "--colony",
        "8",
        "--iterations",
        "2",
        "--reference-levels",
        "2",
        "--json",
        &s(&j),
    ]);
    assert_says(&stdout, &["| bucket | scenarios |"]);
    let doc = json(&j);
    let rows = doc.as_array().unwrap();
    assert_eq!(rows.len(), 2, "one scenario per bucket, buckets 0 and 1");
    for (bucket, r) in rows.iter().enumerate() {
        assert_eq!(
            keys(r),
            set(&[
                "bucket",
                "start",
                "goal",
                "octile",
                "exact",
                "routes",
                "shortest",
                "hypervolume_ratio",
                "plan_seconds",
                "reference_seconds"
            ])
        );
        assert_eq!(r["bucket"].as_u64(), Some(bucket as u64));
        // Start and goal are cell centres; the exact shortest is at most the octile one.
        let start = r["start"].as_array().unwrap();
        assert_eq!(start[0].as_f64().unwrap().fract(), 0.5);
        let (octile, exact) = (r["octile"].as_f64().unwrap(), r["exact"].as_f64().unwrap());
        assert!(exact <= octile + 1e-9, "{r}");
        if r["routes"].as_u64().unwrap() > 0 {
            assert!(r["shortest"].as_f64().unwrap() >= exact - 1e-6, "{r}");
        }
    }
}

#[test]
fn uf_writes_every_run_and_the_summary() {
    let j = dir("uf").join("uf.json");
    let stdout = ok(&[
        "uf",
        "--problem",
        "uf2",
        "--runs",
        "2",
        "--seed",
        "5",
        "--cycles",
        "3",
        "--colony",
        "10",
        "--json",
        &s(&j),
    ]);
    assert_says(&stdout, &["IGD (eq.14)", "seeds 5..6"]);
    let doc = json(&j);
    assert_eq!(
        keys(&doc),
        set(&["problem", "algorithm", "runs", "summary"])
    );
    assert_eq!(
        (doc["problem"].as_str(), doc["algorithm"].as_str()),
        (Some("uf2"), Some("imoabc"))
    );
    let runs = doc["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    for (k, r) in runs.iter().enumerate() {
        assert_eq!(
            keys(r),
            set(&["seed", "igd", "hypervolume", "evaluations", "front"])
        );
        assert_eq!(r["seed"].as_u64(), Some(5 + k as u64));
        assert!(r["igd"].as_f64().unwrap() > 0.0);
        assert!(r["front"]
            .as_array()
            .unwrap()
            .iter()
            .all(|p| p.as_array().unwrap().len() == 2));
    }
    assert_eq!(
        keys(&doc["summary"]),
        set(&["igd", "hypervolume", "evaluations"])
    );
    let igd = &doc["summary"]["igd"];
    assert_eq!(keys(igd), set(&["mean", "std", "min", "max"]));
    let each: Vec<f64> = runs.iter().map(|r| r["igd"].as_f64().unwrap()).collect();
    assert!((igd["mean"].as_f64().unwrap() - (each[0] + each[1]) / 2.0).abs() < 1e-12);
    assert_eq!(igd["min"].as_f64().unwrap(), each[0].min(each[1]));
}

#[test]
fn map_writes_polygons_that_load_again() {
    let d = dir("map");
    let (j, svg) = (d.join("polygons.json"), d.join("polygons.svg"));
    let map = repo("maps/polygons.json");
    let stdout = ok(&["map", &map, "--json", &s(&j), "--svg", &s(&svg)]);
    assert_says(&stdout, &["size: 100 x 100", "regions: 11 (1 holes)"]);
    let doc = json(&j);
    assert_eq!(
        keys(&doc),
        set(&["width", "height", "resolution", "origin", "obstacles"])
    );
    let obstacles = doc["obstacles"].as_array().unwrap();
    assert!(!obstacles.is_empty());
    for o in obstacles {
        assert_eq!(keys(o), set(&["exterior", "holes"]));
    }
    assert_svg(&svg);
    // What `map --json` writes is a polygon map: loading it reports the same regions.
    let again = ok(&["map", &s(&j)]);
    let summary = |out: &str| out.lines().skip(1).map(str::to_string).collect::<Vec<_>>();
    assert_eq!(
        summary(&again),
        summary(&stdout)[..summary(&again).len()].to_vec()
    );
    assert!(again.contains("regions: 11 (1 holes)"), "{again}");
}

#[test]
fn reproduce_paths_writes_its_tables_and_pictures() {
    let d = dir("reproduce-paths");
    let stdout = ok(&[
        "reproduce",
        "paths",
        "--runs",
        "1",
        "--colony",
        "5",
        "--iterations",
        "1",
        "--presets",
        "paper",
        "--reference-levels",
        "0",
        "--out",
        &s(&d),
    ]);
    assert_says(&stdout, &["wrote"]);
    let out = d.join("paper");
    let csv = std::fs::read_to_string(out.join("paths.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("map,case,algorithm,runs,successful_runs,length_max,length_min,safety_max,safety_min,routes,hypervolume,hypervolume_ratio,length_gap")
    );
    assert_eq!(lines.count(), 4 * 2 * 3, "4 maps x 2 cases x 3 algorithms");
    assert!(std::fs::read_to_string(out.join("paths.md"))
        .unwrap()
        .contains("| map 4 |"));
    let runs = json(&out.join("paths-runs.json"));
    let runs = runs.as_array().unwrap();
    assert_eq!(runs.len(), 24);
    assert!(
        runs[0].get("hypervolume").is_some() && runs[0].get("front").is_some(),
        "{}",
        runs[0]
    );
    for m in 1..=4 {
        for c in 1..=2 {
            assert_svg(&out.join(format!("map{m}-case{c}.svg")));
            assert_file(&out.join(format!("map{m}-case{c}.png")), PNG);
        }
    }
}

#[test]
fn reproduce_uf_writes_its_table_and_figures() {
    let d = dir("reproduce-uf");
    ok(&[
        "reproduce",
        "uf",
        "--runs",
        "2",
        "--evaluations",
        "200",
        "--problems",
        "uf1",
        "--algorithms",
        "imoabc,nsga2",
        "--out",
        &s(&d),
    ]);
    let csv = std::fs::read_to_string(d.join("uf.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "problem,algorithm,runs,igd_mean,igd_std,igd_min,igd_max,hv_mean,evaluations_mean"
    );
    assert_eq!(lines.len(), 3, "{csv}");
    assert!(
        lines[1].starts_with("uf1,imoabc,2,") && lines[2].starts_with("uf1,nsga2,2,"),
        "{csv}"
    );
    // The budget is equal and never exceeded.
    for l in &lines[1..] {
        let e: f64 = l.rsplit(',').next().unwrap().parse().unwrap();
        assert!(e <= 200.0, "{l}");
    }
    let md = std::fs::read_to_string(d.join("uf.md")).unwrap();
    assert!(md.contains("Wilcoxon rank-sum"), "{md}");
    let runs = json(&d.join("uf-runs.json"));
    let runs = runs.as_array().unwrap();
    assert_eq!(runs.len(), 2);
    for r in runs {
        assert_eq!(keys(r), set(&["problem", "algorithm", "runs", "summary"]));
        assert_eq!(r["runs"].as_array().unwrap().len(), 2);
    }
    for f in ["boxplot-uf1", "fronts-uf1"] {
        assert_svg(&d.join(format!("{f}.svg")));
        assert_file(&d.join(format!("{f}.png")), PNG);
    }
}

// ------------------------------------------------------------------ errors

/// The outputs a failing `plan` is asked for, in a fresh folder; none may appear.
struct Outputs {
    dir: PathBuf,
}

impl Outputs {
    fn new(test: &str) -> Self {
        Self { dir: dir(test) }
    }
    /// `plan` with `args`, asking for JSON, SVG and PNG output.
    fn plan(&self, args: &[&str]) -> Output {
        let files = ["out.json", "out.svg", "out.png"].map(|f| s(&self.dir.join(f)));
        let mut all = vec!["plan"];
        for (flag, value) in [("--iterations", "2"), ("--colony", "6")] {
            if !args.contains(&flag) {
                all.extend([flag, value]);
            }
        }
        all.extend_from_slice(args);
        all.extend(["--json", &files[0], "--svg", &files[1], "--png", &files[2]]);
        run(&all)
    }
    fn assert_empty(&self, what: &str) {
        let left: Vec<_> = std::fs::read_dir(&self.dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        assert!(left.is_empty(), "{what}: wrote {left:?}");
    }
}

/// `stdout` says every one of `words`.
fn assert_says(stdout: &str, words: &[&str]) {
    for w in words {
        assert!(stdout.contains(w), "{w:?} not in {stdout}");
    }
}

/// One of our own errors: exit 1, one stderr line `imoabc: error: ...` naming `words`,
/// nothing on stdout.
fn assert_our_error(out: &Output, words: &[&str], what: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{what}: {stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{what}: {stderr}");
    assert!(lines[0].starts_with("imoabc: error: "), "{what}: {stderr}");
    assert!(lines[0].len() < 300, "{what}: a short line: {stderr}");
    for w in words {
        assert!(lines[0].contains(w), "{what}: {w:?} not in {stderr}");
    }
    assert!(
        out.stdout.is_empty(),
        "{what}: {}",
        String::from_utf8_lossy(&out.stdout)
    );
}

/// A clap usage error: exit 2, `error: ...` first naming `words`, the help hint last.
fn assert_usage_error(out: &Output, words: &[&str], what: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{what}: {stderr}");
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    assert!(lines[0].starts_with("error: "), "{what}: {stderr}");
    assert!(lines.len() <= 4, "{what}: {stderr}");
    assert_eq!(
        lines.last(),
        Some(&"For more information, try '--help'."),
        "{what}"
    );
    for w in words {
        assert!(lines[0].contains(w), "{what}: {w:?} not in {stderr}");
    }
    assert!(out.stdout.is_empty(), "{what}");
}

#[test]
fn bad_point_syntax_is_a_usage_error() {
    let o = Outputs::new("bad-point");
    for (args, words) in [
        (
            ["--start", "1;2"],
            ["'1;2' for '--start <START>'", "expected X,Y"],
        ),
        (
            ["--goal", "1,2,3"],
            ["'1,2,3' for '--goal <GOAL>'", "expected X,Y"],
        ),
        (
            ["--start", "x,1"],
            ["'x,1' for '--start <START>'", "'x' is not a number"],
        ),
        (
            ["--goal", "1,inf"],
            ["'1,inf' for '--goal <GOAL>'", "not a finite point"],
        ),
    ] {
        let what = format!("{args:?}");
        assert_usage_error(&o.plan(&args), &words, &what);
        o.assert_empty(&what);
    }
}

#[test]
fn endpoints_inside_an_obstacle_or_outside_the_map() {
    let o = Outputs::new("endpoints");
    for (args, words) in [
        (
            ["--start", "50,50"],
            &["the start (50, 50)", "inside an obstacle"][..],
        ),
        (
            ["--goal", "50.5,49.5"],
            &["the goal (50.5, 49.5)", "inside an obstacle"][..],
        ),
        (
            ["--start", "-5,3"],
            &["the start (-5, 3)", "outside the map [0, 100] x [0, 100]"][..],
        ),
        (
            ["--goal", "100,100.01"],
            &["the goal (100, 100.01)", "outside the map"][..],
        ),
    ] {
        let what = format!("{args:?}");
        assert_our_error(&o.plan(&args), words, &what);
        o.assert_empty(&what);
    }
    // `reference` checks its endpoints too.
    let out = run(&[
        "reference",
        "--start",
        "50,50",
        "--json",
        &s(&o.dir.join("ref.json")),
    ]);
    assert_our_error(&out, &["start (50, 50)", "inside an obstacle"], "reference");
    o.assert_empty("reference");
}

#[test]
fn missing_unreadable_and_corrupt_map_files() {
    let o = Outputs::new("map-files");
    let inputs = dir("map-files-inputs");
    let missing = s(&inputs.join("no-such-map.png"));
    let folder = inputs.join("folder.png");
    std::fs::create_dir_all(&folder).unwrap();
    let corrupt = inputs.join("corrupt.png");
    std::fs::write(&corrupt, b"\x89PNG\r\n\x1a\n\x00\x00").unwrap();
    let empty = inputs.join("empty.bmp");
    std::fs::write(&empty, b"").unwrap();
    let yaml = inputs.join("corrupt.yaml");
    std::fs::write(&yaml, "this is not a ROS map\n").unwrap();
    let polygons = inputs.join("corrupt.json");
    std::fs::write(&polygons, "{\"width\": 10, \"height\": ").unwrap();
    for (path, words) in [
        (
            missing.clone(),
            vec!["map file not found", missing.as_str()],
        ),
        (s(&folder), vec!["cannot read map file", "folder.png"]),
        (s(&corrupt), vec!["cannot decode image", "corrupt.png"]),
        (s(&empty), vec!["cannot decode image", "empty.bmp"]),
        (s(&yaml), vec!["invalid ROS map YAML", "corrupt.yaml"]),
        (s(&polygons), vec!["invalid polygon JSON", "corrupt.json"]),
    ] {
        let what = format!("plan {path}");
        assert_our_error(&o.plan(&[&path]), &words, &what);
        o.assert_empty(&what);
        // `map` and `reference` read maps the same way.
        let json = s(&o.dir.join("map.json"));
        assert_our_error(
            &run(&["map", &path, "--json", &json]),
            &words,
            &format!("map {path}"),
        );
        assert_our_error(
            &run(&["reference", &path, "--json", &json]),
            &words,
            &format!("reference {path}"),
        );
        o.assert_empty(&what);
    }
    // A scenario file that is missing, or whose map is.
    let scen = s(&inputs.join("none.scen"));
    assert_our_error(
        &run(&["scen", &scen]),
        &["map file not found", "none.scen"],
        "scen",
    );
    let orphan = inputs.join("orphan.scen");
    std::fs::write(&orphan, "version 1\n0\tgone.map\t32\t32\t1\t1\t5\t5\t5.6\n").unwrap();
    assert_our_error(
        &run(&["scen", &s(&orphan)]),
        &["gone.map"],
        "scen without its map",
    );
}

#[test]
fn out_of_range_settings() {
    let o = Outputs::new("settings");
    for (args, words) in [
        (&["--waypoints", "0"][..], "waypoints must be at least 1"),
        (&["--iterations", "0"][..], "iterations must be at least 1"),
        (&["--threads", "0"][..], "threads must be at least 1"),
        (&["--colony", "0"][..], "colony"),
        (
            &["--safe-distance", "0"][..],
            "safe distance must be positive, got 0",
        ),
        (
            &["--min-turn-radius", "-1"][..],
            "minimum turn radius must be finite and at least 0, got -1",
        ),
        (
            &[
                "--algorithm",
                "abc",
                "--objectives",
                "length,safety,smoothness",
            ][..],
            "abc optimises one objective: objectives 'length,safety,smoothness' need a multi-objective algorithm",
        ),
        (
            &["--objectives", "length,speed"][..],
            "unknown objective 'speed' (the built-ins are length, safety, smoothness and cost)",
        ),
        (
            &["--objectives", "length,length"][..],
            "objective 'length' is given twice",
        ),
        (
            &["--objectives", "length,safety,smoothness,cost"][..],
            "a plan takes 1 to 3 objectives, got 4",
        ),
        (
            &["--objectives", "length,"][..],
            "unknown objective ''",
        ),
        (
            &["--objectives", "length,cost", "--robot-radius", "-1"][..],
            "robot_radius",
        ),
        (
            &["--objectives", "length,cost", "--inflation-radius", "0.05"][..],
            "at least robot_radius",
        ),
    ] {
        let what = format!("{args:?}");
        assert_our_error(&o.plan(args), &[words], &what);
        o.assert_empty(&what);
    }
    let json = s(&o.dir.join("x.json"));
    for (args, words) in [
        (
            vec!["reference", "--levels", "0", "--json", &json],
            "clearance levels must be at least 1",
        ),
        (
            vec!["uf", "--runs", "0", "--json", &json],
            "--runs must be at least 1",
        ),
        (
            vec!["uf", "--problem", "uf99", "--json", &json],
            "unknown test problem \"uf99\"",
        ),
    ] {
        assert_our_error(&run(&args), &[words], &format!("{args:?}"));
        o.assert_empty(&format!("{args:?}"));
    }
    let out = s(&o.dir.join("reproduce"));
    assert_our_error(
        &run(&["reproduce", "uf", "--problems", "uf99", "--out", &out]),
        &["uf99"],
        "reproduce uf",
    );
    o.assert_empty("reproduce uf");
}

#[test]
fn unknown_algorithm_is_a_usage_error() {
    let o = Outputs::new("algorithm");
    let out = o.plan(&["--algorithm", "ga"]);
    assert_usage_error(
        &out,
        &["invalid value 'ga' for '--algorithm <ALGORITHM>'"],
        "plan",
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("[possible values: imoabc, moabc, abc, nsga2, mopso, mogwo, mofa]"),
        "{stderr}"
    );
    o.assert_empty("plan --algorithm ga");
    let json = s(&o.dir.join("uf.json"));
    assert_usage_error(
        &run(&["uf", "--algorithm", "abc", "--json", &json]),
        &["invalid value 'abc'"],
        "uf abc",
    );
    assert_usage_error(
        &run(&["scen", "x.scen", "--algorithm", "ga"]),
        &["invalid value 'ga'"],
        "scen ga",
    );
    o.assert_empty("uf / scen");
}

/// An output that cannot be written is an error naming it; no other file appears.
#[test]
fn an_unwritable_output_is_an_error() {
    let o = Outputs::new("unwritable");
    let blocker = o.dir.join("file");
    std::fs::write(&blocker, "a file, not a folder").unwrap();
    let json = s(&blocker.join("routes.json"));
    let out = run(&[
        "plan",
        "--iterations",
        "2",
        "--colony",
        "6",
        "--json",
        &json,
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with("imoabc: error: cannot create ") && stderr.contains("file"),
        "{stderr}"
    );
    let left: Vec<_> = std::fs::read_dir(&o.dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, vec![std::ffi::OsString::from("file")]);
}
