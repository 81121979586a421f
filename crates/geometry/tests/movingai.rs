//! Moving AI `.map` / `.scen` files: the cell convention (row 0 is the top), the bundled
//! benchmark maps in `maps/movingai/`, every parse error (never a panic), and an
//! independent octile Dijkstra that must reproduce the scenarios' optimal lengths.

mod common;

use std::path::{Path, PathBuf};

use common::{maps_dir, octile_distance};
use imoabc_geometry::movingai::{load_movingai_map, scenario_path_for, MAX_MOVINGAI_CELLS};
use imoabc_geometry::{load_scenarios, parse_scenarios, MapError, ObstacleMap, Point, Scenario};

fn movingai_dir() -> PathBuf {
    maps_dir().join("movingai")
}

fn boston_text() -> String {
    std::fs::read_to_string(movingai_dir().join("Boston_0_256.map")).unwrap()
}

/// The cells of a `.map` text, parsed here independently of the crate: `grid[y][x]` is
/// true when cell (x, y) (row y from the top) is passable.
fn passable_cells(text: &str) -> Vec<Vec<bool>> {
    let lines: Vec<&str> = text.lines().collect();
    let h: usize = lines[1]
        .trim_start_matches("height ")
        .trim()
        .parse()
        .unwrap();
    let w: usize = lines[2]
        .trim_start_matches("width ")
        .trim()
        .parse()
        .unwrap();
    assert_eq!(lines[3].trim(), "map");
    let grid: Vec<Vec<bool>> = lines[4..4 + h]
        .iter()
        .map(|l| l.trim_end().bytes().map(|c| b".GS".contains(&c)).collect())
        .collect();
    assert!(grid.iter().all(|r| r.len() == w));
    grid
}

const TINY: &str = "type octile\nheight 3\nwidth 4\nmap\n@..T\n.G.O\nS.W.\n";

#[test]
fn tiny_map_known_answers_row_zero_is_the_top() {
    let map = ObstacleMap::from_movingai_str(TINY).unwrap();
    assert_eq!((map.width(), map.height()), (4.0, 3.0));
    assert_eq!(map.origin(), [0.0, 0.0]);
    assert_eq!(map.resolution(), 1.0);
    let g = map.occupancy().unwrap();
    assert_eq!((g.width(), g.height()), (4, 3));
    let blocked = [(0, 0), (3, 0), (3, 1), (2, 2)];
    for y in 0..3 {
        for x in 0..4 {
            let want = blocked.contains(&(x, y));
            assert_eq!(g.is_obstacle(x, y), want, "cell ({x}, {y})");
            // Cell (x, y) covers [x, x+1] x [H-1-y, H-y]: its centre is (x+.5, H-1-y+.5).
            let c = Point::new(x as f64 + 0.5, (3 - 1 - y) as f64 + 0.5);
            assert_eq!(
                map.point_in_obstacle(c),
                want,
                "centre of cell ({x}, {y}) = {c}"
            );
        }
    }
    // The top-left cell '@' is the box [0, 1] x [2, 3]: its corner (0.1, 2.9) is inside,
    // (0.1, 0.1) (bottom-left, cell (0, 2) = 'S') is free.
    assert!(map.point_in_obstacle(Point::new(0.1, 2.9)));
    assert!(!map.point_in_obstacle(Point::new(0.1, 0.1)));
    assert_eq!(map.stats().obstacle_cells, 4);
    // Same as the equivalent image mask.
    let mask = [
        true, false, false, true, false, false, false, true, false, false, true, false,
    ];
    let img = ObstacleMap::from_mask(4, 3, &mask, 1.0, [0.0, 0.0]).unwrap();
    assert_eq!(img.occupancy(), map.occupancy());
}

#[test]
fn crlf_trailing_blank_lines_and_header_order_are_accepted() {
    let crlf = TINY.replace('\n', "\r\n") + "\r\n\r\n  \n";
    let a = ObstacleMap::from_movingai_str(&crlf).unwrap();
    let b = ObstacleMap::from_movingai_str(TINY).unwrap();
    assert_eq!(a.occupancy(), b.occupancy());
    let swapped = "type octile\nwidth 4\nheight 3\nmap\n@..T\n.G.O\nS.W.";
    let c = ObstacleMap::from_movingai_str(swapped).unwrap();
    assert_eq!(c.occupancy(), b.occupancy());
}

#[test]
fn load_dispatches_on_the_map_extension() {
    let path = movingai_dir().join("random-32-32-20.map");
    let a = ObstacleMap::load(&path).unwrap();
    let b = ObstacleMap::from_movingai_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(a.occupancy(), b.occupancy());
    assert_eq!(load_movingai_map(&path).unwrap(), *a.occupancy().unwrap());
    let e = ObstacleMap::load(movingai_dir().join("no-such.map")).unwrap_err();
    assert!(matches!(e, MapError::NotFound { .. }), "{e}");
}

#[test]
fn boston_loads_and_every_scenario_endpoint_is_a_free_cell_centre() {
    let map = ObstacleMap::load(movingai_dir().join("Boston_0_256.map")).unwrap();
    assert_eq!((map.width(), map.height()), (256.0, 256.0));
    let cells = passable_cells(&boston_text());
    let g = map.occupancy().unwrap();
    let free = cells.iter().flatten().filter(|&&p| p).count();
    assert_eq!(g.obstacle_count(), 256 * 256 - free);
    let scen_path = scenario_path_for(movingai_dir().join("Boston_0_256.map"));
    let scens = load_scenarios(&scen_path).unwrap();
    assert!(scens.len() > 900, "{} scenarios", scens.len());
    for s in &scens {
        assert_eq!((s.width, s.height), (256, 256));
        assert_eq!(s.map, "Boston_0_256.map");
        for (cell, p) in [(s.start, s.start_point()), (s.goal, s.goal_point())] {
            assert!(cells[cell[1]][cell[0]], "{s:?}: cell {cell:?} is blocked");
            assert!(!g.is_obstacle(cell[0], cell[1]));
            assert_eq!(
                p,
                Point::new(cell[0] as f64 + 0.5, 255.0 - cell[1] as f64 + 0.5)
            );
            assert!(map.point_in_box(p), "{s:?}: {p} outside the box");
            assert!(!map.point_in_obstacle(p), "{s:?}: {p} in an obstacle");
        }
    }
}

#[test]
fn random_32_has_about_20_percent_obstacles() {
    let text = std::fs::read_to_string(movingai_dir().join("random-32-32-20.map")).unwrap();
    // Count blocked characters straight from the text.
    let blocked = text
        .lines()
        .skip(4)
        .flat_map(str::bytes)
        .filter(|c| b"@OTW".contains(c))
        .count();
    let map = ObstacleMap::from_movingai_str(&text).unwrap();
    assert_eq!((map.width(), map.height()), (32.0, 32.0));
    assert_eq!(map.stats().obstacle_cells, blocked);
    let frac = blocked as f64 / 1024.0;
    assert!((0.17..=0.23).contains(&frac), "{blocked} blocked = {frac}");
}

fn map_error(text: &str) -> (usize, String) {
    match ObstacleMap::from_movingai_str(text) {
        Err(e @ MapError::MovingAi { line, .. }) => (line, e.to_string()),
        Err(e) => panic!("wrong error kind for {text:?}: {e}"),
        Ok(_) => panic!("accepted bad map {text:?}"),
    }
}

/// A bad input: its text, the line the error must name (if checked), and words its
/// message must hold.
type ErrorCase = (&'static str, Option<usize>, &'static [&'static str]);

/// Checks each case against `error` (the line and message of the error its text gives).
fn assert_errors(cases: &[ErrorCase], error: fn(&str) -> (usize, String)) {
    for &(text, line, words) in cases {
        let (got, msg) = error(text);
        if let Some(line) = line {
            assert_eq!(got, line, "{text:?}");
        }
        for word in words {
            assert!(msg.contains(word), "{msg}");
        }
    }
}

#[test]
fn bad_maps_are_errors_naming_the_line() {
    let cases: &[ErrorCase] = &[
        ("height 3\nwidth 4\nmap\n....\n", Some(1), &["type octile"]),
        (
            "type octile\nheight 3\nwidth 4\nmap\n....\n...\n....\n",
            Some(6),
            &["3 cells", "width 4"],
        ),
        (
            "type octile\nheight 2\nwidth 4\nmap\n.....\n....\n",
            Some(5),
            &["5 cells"],
        ),
        (
            "type octile\nheight 2\nwidth 4\nmap\n....\n..x.\n",
            Some(6),
            &["column 3", "'x'"],
        ),
        (
            "type octile\nheight 3\nwidth 4\nmap\n....\n....\n",
            None,
            &["too few rows"],
        ),
        (
            "type octile\nheight 1\nwidth 2\nmap\n..\n..\n",
            Some(6),
            &["after"],
        ),
        ("type octile\nheight 0\nwidth 2\nmap\n", Some(2), &[]),
        (
            "type octile\nheight two\nwidth 2\nmap\n..\n..\n",
            Some(2),
            &[],
        ),
        ("type octile\nwidth 2\nmap\n..\n", Some(3), &["height"]),
        (
            "type octile\nheight 1\nheight 1\nwidth 1\nmap\n.\n",
            Some(3),
            &[],
        ),
        ("type hex\nheight 1\nwidth 1\nmap\n.\n", Some(1), &["hex"]),
        ("", None, &["type octile"]),
        ("type octile\nheight 2\nwidth 2\n", None, &["ends before"]),
    ];
    assert_errors(cases, map_error);
    // Non-ASCII and invalid UTF-8 cells are reported, not panicked on.
    let (line, msg) = map_error("type octile\nheight 1\nwidth 2\nmap\n.é\n");
    assert_eq!(line, 5);
    assert!(msg.contains("column 2"), "{msg}");
}

#[test]
fn oversized_headers_are_refused_without_allocating() {
    // 2^16 x 2^16 = 2^32 cells > the limit; and one that overflows usize.
    for (w, h) in [(1usize << 16, 1usize << 16), (usize::MAX, 3)] {
        let text = format!("type octile\nheight {h}\nwidth {w}\nmap\n");
        let (line, msg) = map_error(&text);
        assert_eq!(line, 4);
        assert!(msg.contains(&MAX_MOVINGAI_CELLS.to_string()), "{msg}");
    }
    assert_eq!(MAX_MOVINGAI_CELLS, 1 << 28);
}

#[test]
fn invalid_utf8_file_is_an_error() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("movingai");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.map");
    std::fs::write(&path, b"type octile\nheight 1\nwidth 2\nmap\n.\xff\n").unwrap();
    let e = ObstacleMap::load(&path).unwrap_err();
    assert!(matches!(e, MapError::MovingAi { line: 5, .. }), "{e}");
    assert!(e.to_string().contains("bad.map"), "{e}");
}

fn scen_error(text: &str) -> (usize, String) {
    match parse_scenarios(text) {
        Err(e @ MapError::MovingAiScenario { line, .. }) => (line, e.to_string()),
        Err(e) => panic!("wrong error kind for {text:?}: {e}"),
        Ok(_) => panic!("accepted bad scenarios {text:?}"),
    }
}

#[test]
fn scenario_lines_parse_and_bad_ones_are_errors_naming_the_line() {
    let ok = "version 1\n3\tm.map\t10\t8\t1\t2\t9\t7\t12.5\r\n\n0 m.map 10 8 0 0 0 1 1\n";
    let s = parse_scenarios(ok).unwrap();
    assert_eq!(
        s[0],
        Scenario {
            bucket: 3,
            map: "m.map".into(),
            width: 10,
            height: 8,
            start: [1, 2],
            goal: [9, 7],
            optimal_length: 12.5,
        }
    );
    assert_eq!(s[0].start_point(), Point::new(1.5, 5.5));
    assert_eq!(s[0].goal_point(), Point::new(9.5, 0.5));
    assert_eq!(s.len(), 2);
    assert!(parse_scenarios("version 1.0\n").unwrap().is_empty());

    let cases: &[ErrorCase] = &[
        ("0 m.map 10 8 1 2 9 7 12.5\n", Some(1), &["version 1"]),
        ("", Some(1), &[]),
        (
            "version 1\n0 m.map 10 8 1 2 9 7 1\n0 m.map 10 8 1 2 9\n",
            Some(3),
            &["9 fields"],
        ),
        ("version 1\n0 m.map 10 8 1 x 9 7 1\n", Some(2), &["start_y"]),
        (
            "version 1\n0 m.map 10 8 1 2 10 7 1\n",
            Some(2),
            &["outside"],
        ),
        ("version 1\n0 m.map 10 8 1 2 9 7 nan\n", None, &["finite"]),
        ("version 1\n0 m.map 10 8 1 2 9 7 -1\n", None, &["finite"]),
        ("version 1\n0 m.map 0 8 0 0 0 0 0\n", None, &["no cells"]),
        ("version 1\n-1 m.map 10 8 1 2 9 7 1\n", None, &["bucket"]),
        ("version 2\n", None, &[]),
    ];
    assert_errors(cases, scen_error);
    let e = load_scenarios("no/such/file.scen").unwrap_err();
    assert!(matches!(e, MapError::NotFound { .. }), "{e}");
}

/// Shortest 8-connected path between cell centres that never cuts a blocked cell's corner
/// (a diagonal step needs both orthogonal neighbours free), by the examples' Dijkstra,
/// which is independent of the crate.
fn octile_dijkstra(cells: &[Vec<bool>], start: [usize; 2], goal: [usize; 2]) -> Option<f64> {
    let (h, w) = (cells.len(), cells[0].len());
    let free = |x: usize, y: usize| cells[y][x];
    octile_distance(w, h, free, (start[0], start[1]), (goal[0], goal[1]))
}

#[test]
fn octile_dijkstra_oracle_reproduces_boston_optimal_lengths() {
    let cells = passable_cells(&boston_text());
    let scens = load_scenarios(movingai_dir().join("Boston_0_256.map.scen")).unwrap();
    let max_bucket = scens.iter().map(|s| s.bucket).max().unwrap();
    // One scenario from every third bucket (first and last included): about 30, all lengths.
    let mut picked: Vec<&Scenario> = Vec::new();
    for b in (0..=max_bucket).step_by(3).chain([max_bucket]) {
        if let Some(s) = scens
            .iter()
            .filter(|s| s.bucket == b)
            .nth((b % 10) as usize)
        {
            if !picked.contains(&s) {
                picked.push(s);
            }
        }
    }
    assert!(picked.len() >= 30, "{} scenarios picked", picked.len());
    let mut worst = 0.0f64;
    for s in picked {
        let d =
            octile_dijkstra(&cells, s.start, s.goal).unwrap_or_else(|| panic!("{s:?}: no path"));
        let rel = (d - s.optimal_length).abs() / s.optimal_length.max(1.0);
        worst = worst.max(rel);
        assert!(
            rel <= 1e-3,
            "{s:?}: Dijkstra {d} vs optimal {}",
            s.optimal_length
        );
    }
    eprintln!("largest relative difference: {worst:e}");
}

/// The shared test data's Moving AI maps: `$IMOABC_TESTDATA/movingai`, else
/// `../shared/testdata/movingai` beside the repository; `None` on a checkout without it.
fn shared_movingai() -> Option<PathBuf> {
    let testdata = std::env::var_os("IMOABC_TESTDATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/testdata"));
    Some(testdata.join("movingai")).filter(|p| p.is_dir())
}

/// FNV-1a (64 bit) of a file's bytes.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The repo copy in `maps/movingai/` is the source of truth for the tests. It is pinned to
/// the bytes copied from the shared test data (their FNV-1a hashes), so it cannot drift on
/// a clone without that data; where the shared data is present, each file must also equal
/// it byte for byte.
#[test]
fn repo_copy_matches_shared_testdata() {
    let shared = shared_movingai();
    for (name, hash) in [
        ("Boston_0_256.map", 0xeb18_304b_291d_15ce_u64),
        ("Boston_0_256.map.scen", 0xfad7_bd4e_0916_4742),
        ("random-32-32-20.map", 0xe504_63ef_2eda_10ea),
        ("README.md", 0x95e3_c0d5_2f2e_75ca),
    ] {
        let copy = std::fs::read(movingai_dir().join(name)).unwrap();
        assert_eq!(
            fnv1a(&copy),
            hash,
            "maps/movingai/{name} is not the copied file"
        );
        if let Some(shared) = &shared {
            let original = std::fs::read(shared.join(name)).unwrap();
            assert!(
                copy == original,
                "maps/movingai/{name} differs from {}",
                shared.display()
            );
        }
    }
}

/// A scenario file names its map by the benchmark's own tree (`maps/rooms/x.map`): found
/// as written when that path exists beside the scenario file, else by its file name.
#[test]
fn a_scenarios_map_is_found_as_written_then_beside() {
    use imoabc_geometry::{scenario_map_path, MapError, MapLookup};
    let dir = std::env::temp_dir().join(format!("imoabc-scen-lookup-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("maps/rooms")).unwrap();
    let scen = dir.join("x.map.scen");
    let map = "type octile\nheight 1\nwidth 2\nmap\n..\n";
    std::fs::write(dir.join("x.map"), map).unwrap();
    let (found, how) = scenario_map_path(&scen, "maps/rooms/x.map").unwrap();
    assert_eq!((found, how), (dir.join("x.map"), MapLookup::Beside));
    std::fs::write(dir.join("maps/rooms/x.map"), map).unwrap();
    let (found, how) = scenario_map_path(&scen, "maps/rooms/x.map").unwrap();
    assert_eq!(
        (found, how),
        (dir.join("maps/rooms/x.map"), MapLookup::AsWritten)
    );
    let e = scenario_map_path(&scen, "maps/dao/gone.map").unwrap_err();
    assert!(matches!(e, MapError::ScenarioMapNotFound { .. }), "{e}");
    let text = e.to_string();
    assert!(
        text.contains("maps/dao/gone.map") && text.contains("beside"),
        "{text}"
    );
    let e = scenario_map_path(&scen, "gone.map").unwrap_err();
    assert!(matches!(e, MapError::NotFound { .. }), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
