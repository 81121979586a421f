//! What a user of the `imoabc` CLI sees on bad input: one line `imoabc: error: ...` on
//! stderr and exit status 1, never a panic or an abort. One test per CLI row of
//! `docs/bad-input.md`.

use std::path::PathBuf;
use std::process::{Command, Output};

fn imoabc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_imoabc"))
        .args(args)
        .output()
        .expect("the imoabc binary runs")
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-errors");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn write(name: &str, contents: &[u8]) -> String {
    let path = tmp(name);
    std::fs::write(&path, contents).unwrap();
    path.display().to_string()
}

/// A polygon map file of 10 × 10 with the `obstacles` (JSON objects, comma separated).
fn polygons(obstacles: &str) -> Vec<u8> {
    format!(r#"{{"width": 10, "height": 10, "obstacles": [{obstacles}]}}"#).into_bytes()
}

/// Writes `contents` to the file `name` and runs `imoabc map` on it, which must fail as
/// [`assert_fails`] says; returns the error line.
fn map_file_fails(name: &str, contents: &[u8], words: &str) -> String {
    let path = write(name, contents);
    assert_fails(&imoabc(&["map", &path]), words)
}

/// Exit status 0; returns stdout.
fn assert_succeeds(out: &Output) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// `imoabc args` exits with status 2, clap's for a usage error; returns stderr.
fn usage_error(args: &[&str]) -> String {
    let out = imoabc(args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    stderr
}

/// Exit status 1 and exactly one stderr line that starts with `imoabc: error: ` and
/// contains `words`; returns that line.
fn assert_fails(out: &Output, words: &str) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "stderr: {stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "one line expected: {stderr}");
    assert!(lines[0].starts_with("imoabc: error: "), "{stderr}");
    assert!(lines[0].contains(words), "{stderr}");
    lines[0].to_string()
}

#[test]
fn missing_map_file() {
    let out = imoabc(&["map", "no/such/map.png"]);
    assert_fails(&out, "map file not found: no/such/map.png");
}

#[test]
fn unsupported_map_format() {
    map_file_fails("map.gif", b"GIF89a", "unsupported map format");
}

#[test]
fn corrupt_image() {
    map_file_fails(
        "corrupt.png",
        b"\x89PNG\r\n\x1a\nthis is not a png",
        "cannot decode image",
    );
}

#[test]
fn image_too_large() {
    map_file_fails(
        "huge.pgm",
        b"P5\n20000 20000\n255\n",
        "(20000 x 20000) has 400000000 pixels, more than the limit of 268435456",
    );
}

#[test]
fn bow_tie_polygon() {
    map_file_fails(
        "bowtie.json",
        &polygons(r#"{"exterior": [[1,1],[5,5],[5,1],[1,5]]}"#),
        "obstacle polygon 0 is invalid: its exterior crosses or touches itself at (3, 3)",
    );
}

#[test]
fn degenerate_polygon() {
    map_file_fails(
        "degenerate.json",
        &polygons(r#"{"exterior": [[1,1],[5,5],[1,1]]}"#),
        "obstacle polygon 0 is invalid: its exterior has 2 distinct vertices",
    );
    map_file_fails(
        "collinear.json",
        &polygons(r#"{"exterior": [[1,1],[2,2],[3,3]]}"#),
        "zero area",
    );
}

#[test]
fn huge_polygon_coordinates() {
    map_file_fails(
        "huge.json",
        &polygons(r#"{"exterior": [[1e308,1e308],[-1e308,1e308],[-1e308,-1e308]]}"#),
        "beyond ±1e15",
    );
    map_file_fails(
        "far.json",
        &polygons(r#"{"exterior": [[1,1],[1e9,1],[1,3]]}"#),
        "more than 10 map sizes outside",
    );
}

#[test]
fn overlapping_polygons() {
    map_file_fails(
        "overlap.json",
        &polygons(
            r#"{"exterior": [[1,1],[3,1],[3,3],[1,3]]}, {"exterior": [[2,2],[4,2],[4,4],[2,4]]}"#,
        ),
        "obstacle polygons 0 and 1 overlap",
    );
}

#[test]
fn hole_outside_its_exterior() {
    map_file_fails(
        "hole.json",
        &polygons(r#"{"exterior": [[1,1],[3,1],[3,3],[1,3]], "holes": [[[5,5],[6,5],[6,6]]]}"#),
        "hole 0 is not inside its exterior",
    );
}

#[test]
fn ros_yaml_bad_fields() {
    write("ros.pgm", b"P5\n2 1\n255\n\x00\xff");
    let cases: [(&str, &str, &str); 6] = [
        ("neg.yaml", "image: ros.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n", "absurd map resolution -0.05"),
        ("nan.yaml", "image: ros.pgm\nresolution: .nan\norigin: [0, 0, 0]\n", "absurd map resolution NaN"),
        ("thresh.yaml", "image: ros.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n", "invalid threshold occupied_thresh = 1.5"),
        ("order.yaml", "image: ros.pgm\nresolution: 1\norigin: [0, 0, 0]\nfree_thresh: 0.7\noccupied_thresh: 0.6\n", "must be less than occupied_thresh"),
        ("self.yaml", "image: self.yaml\nresolution: 1\norigin: [0, 0, 0]\n", "names this YAML file itself"),
        ("origin.yaml", "image: ros.pgm\nresolution: 1\norigin: [.nan, 0, 0]\n", "map origin [NaN, 0] is not a finite point"),
    ];
    for (name, yaml, words) in cases {
        map_file_fails(name, yaml.as_bytes(), words);
    }
    map_file_fails(
        "gone.yaml",
        b"image: gone.pgm\nresolution: 1\norigin: [0, 0, 0]\n",
        "gone.pgm, which does not exist",
    );
}

#[test]
fn start_inside_an_obstacle_or_outside_the_map() {
    let map = format!("{}/maps/map1.bmp", env!("CARGO_MANIFEST_DIR"));
    assert_fails(
        &imoabc(&["plan", &map, "--start", "50,50"]),
        "the start (50, 50) is inside an obstacle",
    );
    assert_fails(
        &imoabc(&["plan", &map, "--goal", "500,50"]),
        "the goal (500, 50) is outside the map [0, 100] x [0, 100]",
    );
}

#[test]
fn zero_colony() {
    assert_fails(&imoabc(&["plan", "--colony", "0"]), "colony");
}

/// Issue 10: `--colony 1000000000` aborted on a failed allocation (exit 134). It must be a
/// clear error (the planner's size check, `PlanError::InvalidSetting`).
#[test]
fn huge_colony_is_an_error_not_an_abort() {
    let out = imoabc(&["plan", "--colony", "1000000000", "--iterations", "1"]);
    assert_fails(&out, "colony");
}

#[test]
fn a_walled_in_goal_is_an_error() {
    // The goal's cell (6, 1) of a 9 x 9 map is walled in on all eight sides.
    let mut pgm = b"P5\n9 9\n255\n".to_vec();
    for row in 0..9 {
        for col in 0..9 {
            let ring = (5..=7).contains(&col) && row <= 2 && (col, row) != (6, 1);
            pgm.push(if ring { 0 } else { 255 });
        }
    }
    let path = write("walled.pgm", &pgm);
    let args = |goal: &'static str| {
        [
            "plan",
            &path,
            "--start",
            "1,1",
            "--goal",
            goal,
            "--colony",
            "10",
            "--iterations",
            "3",
        ]
        .map(str::to_string)
    };
    let run = |goal| imoabc(&args(goal).iter().map(String::as_str).collect::<Vec<_>>());
    let line = assert_fails(&run("6.5,7.5"), "are not connected");
    assert!(line.contains("the goal's 1"), "{line}");
    // A wall across the whole map, from the top edge to the bottom one, is enough: the
    // map's edge is a wall beside it.
    let mut pgm = b"P5\n9 9\n255\n".to_vec();
    for _row in 0..9 {
        for col in 0..9 {
            pgm.push(if col == 4 { 0 } else { 255 });
        }
    }
    let path = write("wall-across.pgm", &pgm);
    let out = imoabc(&["plan", &path, "--start", "1,1", "--goal", "8,8"]);
    assert_fails(&out, "are not connected");
    let out = imoabc(&["reference", &path, "--start", "1,1", "--goal", "8,8"]);
    assert_fails(&out, "are not connected");
    // On the edge beside the wall: the point itself is refused, by name.
    let out = imoabc(&["plan", &path, "--start", "4.5,9", "--goal", "8,8"]);
    assert_fails(
        &out,
        "the start (4.5, 9) lies on the map's edge beside an obstacle",
    );
}

#[test]
fn no_feasible_route_is_reported() {
    // A polygon map (no cells, so no region check): a closed ring round the goal.
    let json = br#"{"width": 9, "height": 9, "obstacles": [{"exterior": [[5, 5], [8, 5], [8, 8], [5, 8]], "holes": [[[6, 6], [7, 6], [7, 7], [6, 7]]]}]}"#;
    let path = write("ring.json", json);
    let out = imoabc(&[
        "plan",
        &path,
        "--start",
        "1,1",
        "--goal",
        "6.5,6.5",
        "--colony",
        "10",
        "--iterations",
        "3",
    ]);
    let stdout = assert_succeeds(&out);
    assert!(stdout.contains("no feasible route found"), "{stdout}");
}

#[test]
fn a_misspelt_obstacle_list_is_refused_not_lost() {
    let json = br#"{"width": 100, "height": 100, "polygons": [{"exterior": [[40, 0], [60, 0], [60, 100], [40, 100]]}]}"#;
    let path = write("misspelt.json", json);
    let line = assert_fails(&imoabc(&["plan", &path]), "unknown field `polygons`");
    assert!(line.contains("`obstacles`"), "{line}");
    // No obstacle list at all: refused too; an empty one is a map without obstacles.
    map_file_fails(
        "no-list.json",
        br#"{"width": 10, "height": 10}"#,
        "missing field `obstacles`",
    );
    let path = write("empty-list.json", &polygons(""));
    let out = imoabc(&["map", &path]);
    assert_succeeds(&out);
}

#[test]
fn negative_colony_is_a_usage_error() {
    // clap's own usage errors exit with status 2.
    let stderr = usage_error(&["plan", "--colony=-1"]);
    assert!(
        stderr.contains("invalid value '-1' for '--colony <COLONY>'"),
        "{stderr}"
    );
}

#[test]
fn huge_waypoints() {
    let out = imoabc(&["plan", "--waypoints", "1000000000000", "--iterations", "1"]);
    assert_fails(&out, "waypoints must be at most 10000, got 1000000000000");
}

#[test]
fn limits_come_from_the_environment() {
    let run = |vars: &[(&str, &str)], args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_imoabc"))
            .envs(vars.iter().copied())
            .args(args)
            .output()
            .expect("the imoabc binary runs")
    };
    let map = concat!(env!("CARGO_MANIFEST_DIR"), "/maps/map1.bmp");
    // Lowered: the bundled 100 x 100 map is refused, then accepted at exactly its size.
    assert_fails(
        &run(&[("IMOABC_MAX_CELLS", "9999")], &["map", map]),
        "has 10000 pixels, more than the limit of 9999",
    );
    assert!(run(&[("IMOABC_MAX_CELLS", "10000")], &["map", map])
        .status
        .success());
    // A value that is not a positive integer names the variable.
    assert_fails(
        &run(&[("IMOABC_MAX_POPULATION_VALUES", "lots")], &["map", map]),
        "IMOABC_MAX_POPULATION_VALUES must be a positive integer, got \"lots\"",
    );
    // The colony check reads the population limit.
    assert_fails(
        &run(
            &[("IMOABC_MAX_POPULATION_VALUES", "100")],
            &["plan", "--colony", "10", "--iterations", "1"],
        ),
        "more than 100 values",
    );
    // `--help` lists the variables.
    let help = String::from_utf8_lossy(&run(&[], &["--help"]).stdout).to_string();
    assert!(help.contains("IMOABC_MAX_CELLS"), "{help}");
}

#[test]
fn a_reference_front_without_area_is_reported_as_such_not_nan() {
    // 10 x 10, one obstacle pixel covering [4, 5] x [4, 5]; the start touches its corner,
    // so every route has safety 0 and the exact front has no area.
    let mut pixels = vec![255u8; 100];
    pixels[5 * 10 + 4] = 0;
    let pgm = [b"P5\n10 10\n255\n".as_slice(), &pixels].concat();
    let path = write("corner-start.pgm", &pgm);
    let out = imoabc(&[
        "plan",
        &path,
        "--start",
        "4,4",
        "--goal",
        "9,9",
        "--iterations",
        "3",
        "--reference",
    ]);
    let stdout = assert_succeeds(&out);
    let line = stdout
        .lines()
        .find(|l| l.starts_with("reference:"))
        .unwrap();
    assert!(
        line.contains("hypervolume ratio n/a (the exact front has no area")
            && !line.contains("NaN"),
        "{line}"
    );
    assert!(
        line.contains("(ours 5.657, +0.00 %)") || line.contains("+0.00 %"),
        "{line}"
    );
}

/// A negative number reaches the option's own check (clap used to say
/// "unexpected argument '-1'").
#[test]
fn negative_safe_distance_gets_the_planners_message() {
    let line = assert_fails(
        &imoabc(&["plan", "--safe-distance", "-1"]),
        "safe distance must be positive, got -1",
    );
    assert!(!line.contains("unexpected argument"), "{line}");
}

/// Negative counts are refused as not numbers of their kind, not as unknown arguments.
#[test]
fn negative_counts_are_invalid_values() {
    for args in [
        &["plan", "--colony", "-3"][..],
        &["uf", "--runs", "-1"][..],
        &["reference", "--levels", "-2"][..],
        &["reproduce", "paths", "--runs", "-1"][..],
    ] {
        let stderr = usage_error(args);
        assert!(
            stderr.starts_with("error: invalid value '-"),
            "{args:?}: {stderr}"
        );
    }
}

/// `uf` refuses a single-objective problem instead of printing a meaningless IGD.
#[test]
fn uf_single_objective_problem() {
    let line = assert_fails(
        &imoabc(&["uf", "--problem", "sphere", "--runs", "1", "--cycles", "2"]),
        "sphere is a single-objective problem",
    );
    assert!(line.contains("uf1..uf10"), "{line}");
}

/// `uf --algorithm abc` names all six algorithms that would do.
#[test]
fn uf_single_objective_algorithm_lists_the_six() {
    let stderr = usage_error(&["uf", "--algorithm", "abc"]);
    let names =
        imoabc::algorithm::AlgorithmKind::names(&imoabc::algorithm::AlgorithmKind::MULTI_OBJECTIVE);
    assert!(
        stderr.contains(&format!("[possible values: {names}]")),
        "{stderr}"
    );
    // `reproduce uf --algorithms` uses the same parser; its error lists the six too.
    let stderr = usage_error(&["reproduce", "uf", "--algorithms", "imoabc,abc"]);
    assert!(stderr.contains(&names), "{stderr}");
}

/// Usage errors are clap's own, as the README says: `error: ...` first, at most a tip (or
/// the possible values) and a usage line between, the hint
/// `For more information, try '--help'.` last, exit status 2.
#[test]
fn usage_errors_are_claps_few_lines() {
    for args in [
        &["plan", "--colour", "red"][..],
        &["plan", "--colony", "many"][..],
    ] {
        let stderr = usage_error(args);
        let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
        assert!(lines[0].starts_with("error: "), "{stderr}");
        assert_eq!(
            lines.last(),
            Some(&"For more information, try '--help'."),
            "{stderr}"
        );
        assert!(lines.len() <= 4, "{stderr}");
    }
}

#[test]
fn the_grid_front_of_a_cost_map_and_its_bad_input() {
    // A 6 x 4 map with one obstacle pixel; its derived cost map and a given one.
    let mut pgm = b"P5\n6 4\n255\n".to_vec();
    for k in 0..24 {
        pgm.push(if k == 8 { 0 } else { 255 });
    }
    let map = write("cost-base.pgm", &pgm);
    let base = [
        "reference",
        &map,
        "--start",
        "0.5,0.5",
        "--goal",
        "5.5,3.5",
        "--objectives",
        "length,cost",
    ];
    let out = imoabc(&base);
    let stdout = assert_succeeds(&out);
    assert!(
        stdout.contains("grid front (length, cost, 8-connected)"),
        "{stdout}"
    );
    // Bad inflation, a cost map of another size, --svg with the cost front, a grid
    // neighbourhood that does not exist or with the clearance front.
    let with = |extra: &[&str]| {
        let mut args: Vec<&str> = base.to_vec();
        args.extend_from_slice(extra);
        imoabc(&args)
    };
    let sixteen = assert_succeeds(&with(&["--neighbourhood", "16"]));
    assert!(sixteen.contains("16-connected"), "{sixteen}");
    let mut twelve = base.to_vec();
    twelve.extend_from_slice(&["--neighbourhood", "12"]);
    assert!(
        usage_error(&twelve).contains("unknown grid neighbourhood \"12\": expected 8, 16 or 32")
    );
    assert_fails(
        &imoabc(&["reference", &map, "--neighbourhood", "32"]),
        "--neighbourhood is the grid of the length,cost front",
    );
    assert_fails(
        &with(&["--robot-radius", "2", "--inflation-radius", "1"]),
        "inflation_radius = 1: it must be at least robot_radius",
    );
    let small = write("cost-small.pgm", b"P5\n2 2\n255\n\x00\x00\x00\x00");
    assert_fails(&with(&["--costmap", &small]), "they must be the same size");
    let colour = write("cost-colour.ppm", b"P6\n1 1\n255\n\x01\x02\x03");
    assert_fails(&with(&["--costmap", &colour]), "8-bit grey image");
    assert_fails(
        &with(&["--svg", "x.svg"]),
        "--svg draws the length,safety front only",
    );
}

#[test]
fn a_cost_plan_reports_each_route_cost_and_its_bad_input() {
    // 12 x 8, one obstacle pixel in the middle; the cost map by inflation (world units).
    let (w, h) = (12usize, 8usize);
    let mut pgm = format!("P5\n{w} {h}\n255\n").into_bytes();
    for k in 0..w * h {
        pgm.push(if k == 3 * w + 5 { 0 } else { 255 });
    }
    let map = write("cost-plan.pgm", &pgm);
    let json = std::env::temp_dir().join(format!("imoabc-cost-plan-{}.json", std::process::id()));
    let base = [
        "plan",
        &map,
        "--start",
        "0.5,0.5",
        "--goal",
        "11.5,7.5",
        "--objectives",
        "length,cost",
        "--robot-radius",
        "1",
        "--inflation-radius",
        "4",
        "--cost-scaling-factor",
        "0.5",
        "--iterations",
        "10",
    ];
    let mut args = base.to_vec();
    let json_arg = json.to_string_lossy().into_owned();
    args.extend_from_slice(&["--reference", "--json", &json_arg]);
    let out = imoabc(&args);
    let stdout = assert_succeeds(&out);
    assert!(
        stdout.starts_with("rank       length         cost  membership"),
        "{stdout}"
    );
    assert!(
        stdout.contains("grid front (8-connected, BOA*)") && stdout.contains("hypervolume ratio"),
        "{stdout}"
    );
    let doc: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(doc["objectives"], serde_json::json!(["length", "cost"]));
    let route = &doc["routes"][0];
    assert!(
        route["objectives"]["cost"].as_f64().unwrap() > 0.0,
        "{route}"
    );
    assert_eq!(route["objectives"]["length"], route["length"]);
    // Bad input: a start in an inscribed cell (an obstacle of the planning map), a fourth
    // objective, a cost map YAML of another mode, a cost map of another size.
    // Each case replaces one option of the base command (or adds one).
    let with = |option: &str, value: &str| {
        let mut args: Vec<&str> = base.to_vec();
        match args.iter().position(|a| *a == option) {
            Some(i) => args[i + 1] = value,
            None => args.extend_from_slice(&[option, value]),
        }
        imoabc(&args)
    };
    assert_fails(&with("--start", "5.5,5.5"), "inside an obstacle");
    assert_fails(
        &with("--objectives", "length,cost,safety,smoothness"),
        "a plan takes 1 to 3 objectives, got 4",
    );
    let yaml = write(
        "cost-trinary.yaml",
        b"image: cost-plan.pgm\nresolution: 1\norigin: [0, 0, 0]\n",
    );
    assert_fails(&with("--costmap", &yaml), "needs `mode: raw`");
    let small = write("cost-plan-small.pgm", b"P5\n2 2\n255\n\x00\x00\x00\x00");
    assert_fails(&with("--costmap", &small), "they must be the same size");
    assert_fails(&with("--robot-radius", "NaN"), "robot_radius");
}
