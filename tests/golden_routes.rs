//! Routes pinned byte for byte: a few small plans (guided, the paper's preset, three
//! objectives, a minimum turn radius, a cost map), each route set's JSON pinned by its
//! length and FNV-1a hash in `tests/golden/routes.txt`. A restructuring that changes no
//! behaviour leaves them as they are; a change that moves routes on purpose regenerates
//! them with `IMOABC_BLESS=1 cargo test --test golden_routes` and says why in its commit.
//! On a difference the JSON is written to `target/golden/NAME.json` for a diff.

use imoabc::algorithm::AlgorithmKind;
use imoabc::geometry::{CostMap, Inflation, ObstacleMap};
use imoabc::objectives::{Builtins, ObjectiveSet};
use imoabc::planner::{Planner, Preset};
use imoabc::route_set::RouteSet;
use std::path::PathBuf;
use std::sync::Arc;

mod common;
use common::bundled;

/// FNV-1a (64 bit) of `bytes`.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The line of `tests/golden/routes.txt` for the route set of `planner` on `map`:
/// "NAME ROUTES BYTES HASH".
fn pin(name: &str, map: &ObstacleMap, planner: Planner<'_, '_>, seed: u64) -> String {
    let result = planner.seed(seed).threads(Some(2)).plan().unwrap();
    let (start, goal) = ([0.0, 0.0], [100.0, 100.0]);
    let json = RouteSet::new(
        name,
        map,
        start,
        goal,
        AlgorithmKind::Imoabc,
        seed,
        &result,
        false,
    )
    .to_json();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/golden");
    let _ = std::fs::create_dir_all(&dir)
        .and_then(|_| std::fs::write(dir.join(format!("{name}.json")), &json));
    format!(
        "{name} {} {} {:016x}",
        result.routes.len(),
        json.len(),
        fnv1a(json.as_bytes())
    )
}

#[test]
fn small_plans_give_the_pinned_routes() {
    let small = |map| {
        Planner::new(map)
            .start([0.0, 0.0])
            .goal([100.0, 100.0])
            .colony(30)
            .iterations(15)
    };
    let (m1, m2, m3, m4) = (bundled(1), bundled(2), bundled(3), bundled(4));
    let mut lines = vec![
        pin("map2-guided", &m2, small(&m2), 3),
        pin(
            "map1-paper",
            &m1,
            small(&m1).preset(Preset::Paper).iterations(15),
            2,
        ),
        pin(
            "map3-smoothness",
            &m3,
            small(&m3).objectives(ObjectiveSet::length_safety_smoothness()),
            1,
        ),
        pin("map4-turn-radius", &m4, small(&m4).min_turn_radius(1.0), 1),
    ];
    let inflation = Inflation {
        robot_radius: 1.0,
        inflation_radius: 8.0,
        cost_scaling_factor: 0.5,
    };
    let costs = Arc::new(CostMap::inflate(m1.occupancy().unwrap(), &inflation).unwrap());
    let planning = ObstacleMap::from_cost_map(&costs).unwrap();
    let builtins = Builtins {
        cost_map: Some(costs),
    };
    let objectives = ObjectiveSet::parse("length,cost", &builtins).unwrap();
    lines.push(pin(
        "map1-cost",
        &planning,
        small(&planning).objectives(objectives),
        5,
    ));
    let text = lines.join("\n") + "\n";
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/routes.txt");
    if std::env::var_os("IMOABC_BLESS").is_some() {
        std::fs::write(&path, &text).unwrap();
        return;
    }
    let pinned = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (IMOABC_BLESS=1 writes it)", path.display()));
    assert_eq!(
        text, pinned,
        "the route sets (now in target/golden/) differ from the pinned ones"
    );
}
