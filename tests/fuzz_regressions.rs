//! Replays every input the planner fuzzer found (`fuzz/regressions/planner/`) and its seed
//! corpus through the body the fuzz target runs (`fuzz/src/planner_input.rs`, included by
//! path): no panic, and every returned route is free on the raw pixels.

#[path = "../fuzz/src/planner_input.rs"]
mod planner_input;

use std::path::{Path, PathBuf};

fn files(dir: &Path, keep: impl Fn(&str) -> bool) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && keep(&p.file_name().unwrap().to_string_lossy()))
        .collect();
    out.sort();
    out
}

#[test]
fn planner_regressions_and_seeds() {
    let fuzz = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    let mut inputs = files(&fuzz.join("regressions/planner"), |n| n != ".gitkeep");
    inputs.extend(files(&fuzz.join("corpus/planner"), |n| {
        n.starts_with("seed-")
    }));
    assert!(!inputs.is_empty());
    for path in inputs {
        let data = std::fs::read(&path).unwrap();
        let outcome = std::panic::catch_unwind(|| planner_input::planner(&data));
        assert!(outcome.is_ok(), "{} panics", path.display());
    }
}

/// The hand-made seeds are not vacuous: planning on them finds routes.
#[test]
fn hand_made_planner_seeds_find_routes() {
    use imoabc::geometry::ObstacleMap;
    use imoabc::planner::Planner;
    // seed-empty-8x8: an empty 8 x 8 map, (1, 1) -> (7, 7).
    let map = ObstacleMap::from_mask(8, 8, &[false; 64], 1.0, [0.0, 0.0]).unwrap();
    let result = Planner::new(&map)
        .start([1.0, 1.0])
        .goal([7.0, 7.0])
        .colony(9)
        .iterations(4)
        .threads(Some(1))
        .plan()
        .unwrap();
    assert!(!result.routes.is_empty());
}
