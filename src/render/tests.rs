use std::path::PathBuf;

use imoabc_core::StopReason;
use imoabc_geometry::{ObstacleMap, Point, Polygon};

use super::map::obstacle_rects;
use super::*;
use crate::planner::{PlanResult, Route};

/// 20 × 20 with a 6 × 6 block in the middle and a 1 × 3 bar at the top left.
pub(super) fn small_map() -> ObstacleMap {
    let mut mask = vec![false; 400];
    for row in 7..13 {
        for col in 7..13 {
            mask[row * 20 + col] = true;
        }
    }
    for col in 1..4 {
        mask[2 * 20 + col] = true;
    }
    ObstacleMap::from_mask(20, 20, &mask, 1.0, [0.0, 0.0]).unwrap()
}

fn route(rank: usize, waypoints: Vec<[f64; 2]>, safety: f64, membership: f64) -> Route {
    let length = waypoints
        .windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .sum();
    Route {
        rank,
        waypoints,
        length,
        safety,
        smoothness: 0.0,
        objectives: [
            ("length".to_string(), length),
            ("safety".to_string(), safety),
        ]
        .into_iter()
        .collect(),
        membership,
        fillet: None,
    }
}

fn result(routes: Vec<Route>) -> PlanResult {
    PlanResult {
        objectives: vec!["length".into(), "safety".into()],
        labels: crate::objectives::ObjectiveSet::length_safety().labels(),
        min_turn_radius: 0.0,
        routes,
        evaluations: 100,
        cycles: 10,
        stop_reason: StopReason::Cycles,
        history: Vec::new(),
    }
}

pub(super) fn three_routes() -> PlanResult {
    result(vec![
        route(1, vec![[1.0, 1.0], [6.0, 14.0], [19.0, 19.0]], 1.0, 0.4),
        route(2, vec![[1.0, 1.0], [14.0, 6.0], [19.0, 19.0]], 1.0, 0.35),
        route(
            3,
            vec![[1.0, 1.0], [4.0, 17.0], [16.0, 18.0], [19.0, 19.0]],
            2.0,
            0.25,
        ),
    ])
}

pub(super) fn figure<'a>(map: &'a ObstacleMap, result: &'a PlanResult) -> PlanFigure<'a> {
    PlanFigure {
        map,
        result,
        start: [1.0, 1.0],
        goal: [19.0, 19.0],
        title: "test plan".into(),
        reference_front: None,
        cost_map: None,
    }
}

fn count(svg: &str, needle: &str) -> usize {
    svg.matches(needle).count()
}

/// Polylines in a colour (route lines use `stroke` colours of the palette).
fn polylines(svg: &str, color: plotters::style::RGBColor) -> usize {
    polylines_w(svg, color, "")
}

/// Polylines in a colour and stroke width (`""` for any width).
fn polylines_w(svg: &str, color: plotters::style::RGBColor, width: &str) -> usize {
    let mut stroke = format!("stroke=\"#{:02X}{:02X}{:02X}\"", color.0, color.1, color.2);
    if !width.is_empty() {
        stroke.push_str(&format!(" stroke-width=\"{width}\""));
    }
    svg.lines()
        .filter(|l| l.contains("<polyline") && l.contains(&stroke))
        .count()
}

fn check_svg(svg: &str) {
    assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(200)]);
    assert!(svg.trim_end().ends_with("</svg>"));
    assert_eq!(count(svg, "<svg"), 1);
    assert!(svg.len() > 1000);
}

/// A path `name` in a fresh folder that is removed with the returned guard.
pub(super) fn tmp(name: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::Builder::new()
        .prefix("imoabc-render-")
        .tempdir()
        .unwrap();
    let path = dir.path().join(name);
    (dir, path)
}

/// Decodes a PNG and checks its size and that it is not blank.
fn check_png(path: &std::path::Path, size: (u32, u32)) {
    let img = image::open(path).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), size);
    let first = *img.get_pixel(0, 0);
    let distinct = img.pixels().filter(|p| **p != first).count();
    assert!(distinct > 1000, "only {distinct} pixels differ");
    // Some dark pixels (obstacles, text) and some coloured ones.
    assert!(img.pixels().any(|p| p.0.iter().all(|&c| c < 80)));
}

#[test]
fn plan_svg_draws_every_route_once() {
    let map = small_map();
    let res = three_routes();
    let svg = plan_svg(&figure(&map, &res)).unwrap();
    check_svg(&svg);
    // Two muted routes on the map, one best route.
    assert_eq!(polylines(&svg, style::MUTED), 2);
    assert_eq!(polylines(&svg, style::BEST), 1);
    assert!(svg.contains("test plan"));
    assert!(svg.contains("start") && svg.contains("goal"));
    assert!(svg.contains("path length") && svg.contains("safety"));
    assert!(svg.contains("best compromise"));
}

#[test]
fn plan_svg_with_reference_front() {
    let map = small_map();
    let res = three_routes();
    let reference = [[26.0, 0.5], [27.0, 1.0], [30.0, 2.5], [f64::NAN, 1.0]];
    let mut fig = figure(&map, &res);
    fig.reference_front = Some(&reference);
    let svg = plan_svg(&fig).unwrap();
    check_svg(&svg);
    // The line and its legend glyph.
    assert_eq!(polylines_w(&svg, plotters::style::BLACK, "2"), 2);
    assert!(svg.contains("reference front"));
}

#[test]
fn plan_svg_empty_result() {
    let map = small_map();
    let res = result(Vec::new());
    let svg = plan_svg(&figure(&map, &res)).unwrap();
    check_svg(&svg);
    assert!(svg.contains("no feasible route found"));
    assert_eq!(polylines(&svg, style::MUTED), 0);
    assert_eq!(polylines(&svg, style::BEST), 0);
}

#[test]
fn plan_svg_tolerates_bad_numbers() {
    let map = small_map();
    let res = result(vec![
        route(1, vec![[1.0, 1.0], [19.0, 19.0]], f64::INFINITY, 0.5),
        route(2, vec![[1.0, 1.0], [f64::NAN, 3.0], [19.0, 19.0]], 1.0, 0.5),
    ]);
    let mut fig = figure(&map, &res);
    fig.start = [f64::NAN, 0.0];
    let svg = plan_svg(&fig).unwrap();
    check_svg(&svg);
    assert!(svg.contains("unbounded"));
    assert_eq!(polylines(&svg, style::MUTED), 0);
}

/// The map panel has its own legend and axis units, the membership is
/// explained, and start and goal are drawn after every route.
#[test]
fn plan_svg_legend_units_and_endpoints_last() {
    let map = small_map();
    let res = three_routes();
    let svg = plan_svg(&figure(&map, &res)).unwrap();
    for text in [
        "best compromise",
        "other Pareto routes (2)",
        "x (world units)",
        "y (world units)",
        "path length (world units)",
        "fuzzy membership (eq. 12)",
    ] {
        assert!(svg.contains(text), "{text}");
    }
    let stroke =
        |c: plotters::style::RGBColor| format!("stroke=\"#{:02X}{:02X}{:02X}\"", c.0, c.1, c.2);
    let (best, muted) = (stroke(style::BEST), stroke(style::MUTED));
    let mut at = 0;
    let mut last_route = 0;
    for line in svg.split_inclusive('\n') {
        if line.contains("<polyline") && (line.contains(&best) || line.contains(&muted)) {
            last_route = at;
        }
        at += line.len();
    }
    assert!(last_route > 0, "no route drawn");
    for label in ["\nstart\n", "\ngoal\n"] {
        assert!(
            svg.rfind(label).unwrap() > last_route,
            "{label} under a route"
        );
    }
}

/// A logarithmic box plot says so on its axis.
#[test]
fn log_boxplot_says_log_scale() {
    let groups = vec![("a", vec![0.1, 0.2, 0.3]), ("b", vec![0.2, 0.4, 0.5])];
    assert!(boxplot_svg("t", "IGD", &groups, true)
        .unwrap()
        .contains("IGD (log scale)"));
    assert!(!boxplot_svg("t", "IGD", &groups, false)
        .unwrap()
        .contains("log scale"));
}

#[test]
fn plan_png_decodes() {
    let map = small_map();
    let res = three_routes();
    let fig = figure(&map, &res);
    let (_dir, path) = tmp("plan.png");
    plan_png(&fig, &path).unwrap();
    let size = plan::plan_size(&fig);
    check_png(&path, size);
    // The empty result too.
    let empty = result(Vec::new());
    let (_dir, path) = tmp("plan-empty.png");
    plan_png(&figure(&map, &empty), &path).unwrap();
    check_png(&path, plan::plan_size(&figure(&map, &empty)));
}

#[test]
fn png_to_a_missing_directory_is_an_error() {
    let map = small_map();
    let res = three_routes();
    let err = plan_png(
        &figure(&map, &res),
        std::path::Path::new("/nonexistent-dir/x/plan.png"),
    )
    .unwrap_err();
    assert!(matches!(err, RenderError::Png { .. }), "{err}");
}

#[test]
fn polygon_map_with_hole() {
    let sq = |x0: f64, y0: f64, s: f64| {
        vec![
            Point::new(x0, y0),
            Point::new(x0 + s, y0),
            Point::new(x0 + s, y0 + s),
            Point::new(x0, y0 + s),
        ]
    };
    let map = ObstacleMap::from_polygons(
        30.0,
        20.0,
        vec![Polygon {
            exterior: sq(5.0, 5.0, 10.0),
            holes: vec![sq(8.0, 8.0, 4.0)],
        }],
    )
    .unwrap();
    let res = result(vec![route(
        1,
        vec![[1.0, 1.0], [20.0, 3.0], [29.0, 19.0]],
        3.0,
        1.0,
    )]);
    let mut fig = figure(&map, &res);
    fig.goal = [29.0, 19.0];
    let svg = plan_svg(&fig).unwrap();
    check_svg(&svg);
    // The exterior in obstacle grey, the hole painted back white.
    assert!(count(&svg, "<polygon") >= 2);
    assert_eq!(polylines(&svg, style::BEST), 1);
}

#[test]
fn obstacle_rects_merge_runs() {
    let map = small_map();
    let rects = obstacle_rects(map.occupancy().unwrap());
    // The block merges into one rectangle, the bar is another.
    assert_eq!(rects.len(), 2);
    let area: f64 = rects
        .iter()
        .map(|(lo, hi)| (hi.0 - lo.0) * (hi.1 - lo.1))
        .sum();
    assert_eq!(area, 39.0);
    assert!(rects.contains(&((7.0, 7.0), (13.0, 13.0))));
    assert!(rects.contains(&((1.0, 17.0), (4.0, 18.0))));
}

#[test]
fn compare_svg_one_panel_per_algorithm() {
    let map = small_map();
    let a = three_routes();
    let b = result(vec![route(
        1,
        vec![[1.0, 1.0], [14.0, 5.0], [19.0, 19.0]],
        1.0,
        1.0,
    )]);
    let c = result(Vec::new());
    let panels = [("IMOABC", &a), ("MOABC", &b), ("ABC", &c)];
    let svg = compare_svg(&map, &panels, [1.0, 1.0], [19.0, 19.0], "map 1, case 1").unwrap();
    check_svg(&svg);
    assert_eq!(polylines(&svg, style::MUTED), 2);
    assert_eq!(polylines(&svg, style::series_color(0)), 1);
    assert_eq!(polylines(&svg, style::series_color(1)), 1);
    for name in ["IMOABC", "MOABC", "ABC: no feasible route found"] {
        assert!(svg.contains(name), "{name}");
    }
    let (_dir, path) = tmp("compare.png");
    compare_png(
        &map,
        &panels,
        [1.0, 1.0],
        [19.0, 19.0],
        "map 1, case 1",
        &path,
    )
    .unwrap();
    // Three maps and the front, two to a row: about as wide as high, not a strip.
    let img = image::open(&path).unwrap();
    let aspect = f64::from(img.width()) / f64::from(img.height());
    assert!(
        (0.8..1.6).contains(&aspect),
        "{} x {}",
        img.width(),
        img.height()
    );
    assert!(matches!(
        compare_svg(&map, &[], [1.0, 1.0], [19.0, 19.0], ""),
        Err(RenderError::InvalidInput(_))
    ));
}

fn uf_like_front(n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| {
            let x = i as f64 / (n - 1) as f64;
            vec![x, 1.0 - x.sqrt()]
        })
        .collect()
}

#[test]
fn fronts_svg_series_and_true_front() {
    let tf = uf_like_front(200);
    let series = vec![
        ("IMOABC", uf_like_front(30)),
        ("MOABC", vec![vec![0.1, 0.9], vec![0.5, 0.5]]),
        ("NSGA-II", vec![vec![0.2, 0.8, 7.0]]),
    ];
    let svg = fronts_svg("UF1", Some(&tf), &series).unwrap();
    check_svg(&svg);
    // One connected true front: a line plus its legend glyph.
    assert_eq!(polylines_w(&svg, plotters::style::BLACK, "2"), 2);
    for name in ["IMOABC", "MOABC", "NSGA-II", "true front", "UF1"] {
        assert!(svg.contains(name), "{name}");
    }
    // IMOABC's circles: 30 points plus the legend's.
    assert!(count(&svg, "<circle") >= 31);

    // A disconnected front breaks into pieces.
    let mut gap: Vec<Vec<f64>> = uf_like_front(200);
    gap.retain(|p| p[0] < 0.3 || p[0] > 0.6);
    let svg = fronts_svg("", Some(&gap), &[]).unwrap();
    assert_eq!(polylines_w(&svg, plotters::style::BLACK, "2"), 3);

    let (_dir, path) = tmp("fronts.png");
    fronts_png("UF1", Some(&tf), &series, &path).unwrap();
    check_png(&path, image::image_dimensions(&path).unwrap());

    assert!(matches!(
        fronts_svg("", None, &[("bad", vec![vec![1.0]])]),
        Err(RenderError::InvalidInput(_))
    ));
    assert!(matches!(
        fronts_svg("", None, &[("bad", vec![vec![1.0, f64::NAN]])]),
        Err(RenderError::InvalidInput(_))
    ));
    check_svg(&fronts_svg("nothing", None, &[]).unwrap());
}

#[test]
fn box_stats_tukey() {
    let s = BoxStats::new(&[1.0, 2.0, 3.0, 4.0, 5.0, 100.0, f64::NAN]).unwrap();
    assert_eq!(s.median, 3.5);
    assert_eq!(s.q1, 2.25);
    assert_eq!(s.q3, 4.75);
    assert_eq!(s.low, 1.0);
    assert_eq!(s.high, 5.0);
    assert_eq!(s.outliers, vec![100.0]);
    let one = BoxStats::new(&[2.0]).unwrap();
    assert_eq!(
        (one.q1, one.median, one.q3, one.low, one.high),
        (2.0, 2.0, 2.0, 2.0, 2.0)
    );
    assert!(BoxStats::new(&[f64::NAN]).is_none());
}

#[test]
fn boxplot_svg_groups() {
    let groups = vec![
        ("IMOABC", vec![0.01, 0.012, 0.011, 0.013, 0.05]),
        ("MOABC", vec![0.02, 0.025, 0.03, 0.021]),
        ("NSGA-II", vec![]),
    ];
    for log in [false, true] {
        let svg = boxplot_svg("UF1 IGD", "IGD", &groups, log).unwrap();
        check_svg(&svg);
        for name in ["IMOABC", "MOABC", "NSGA-II", "IGD"] {
            assert!(svg.contains(name), "{name}");
        }
        // Median lines: black, stroke 3, one per non-empty group.
        assert_eq!(count(&svg, "stroke=\"#000000\" stroke-width=\"3\""), 2);
        // One outlier (0.05) in the first group.
        assert_eq!(count(&svg, "<circle"), 1);
    }
    let (_dir, path) = tmp("box.png");
    boxplot_png("UF1 IGD", "IGD", &groups, true, &path).unwrap();
    check_png(&path, image::image_dimensions(&path).unwrap());
    assert!(matches!(
        boxplot_svg("", "IGD", &[("a", vec![0.0, 1.0])], true),
        Err(RenderError::InvalidInput(_))
    ));
    check_svg(&boxplot_svg("", "IGD", &[], false).unwrap());
    check_svg(&boxplot_svg("", "IGD", &[("a", vec![])], true).unwrap());
}

#[test]
fn write_svg_roundtrip_and_error() {
    let (_dir, path) = tmp("x.svg");
    write_svg(&path, "<svg></svg>").unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "<svg></svg>");
    assert!(matches!(
        write_svg("/nonexistent-dir/x/y.svg", "<svg/>"),
        Err(RenderError::Io { .. })
    ));
}

/// Renders one picture of each kind from a real plan on `maps/map1.bmp`, for looking at.
/// `cargo test -p imoabc --lib render::tests::gallery -- --ignored`; the files go to
/// `$IMOABC_GALLERY` (default: the temp dir).
#[test]
#[ignore = "writes pictures for a human to look at"]
fn gallery() {
    use crate::algorithm::AlgorithmKind;
    use crate::planner::Planner;
    let dir = std::env::var_os("IMOABC_GALLERY")
        .map(PathBuf::from)
        .unwrap_or_else(std::env::temp_dir);
    let map = ObstacleMap::load(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/map1.bmp")).unwrap();
    let (start, goal) = ([2.0, 2.0], [98.0, 98.0]);
    let plan = |kind| {
        Planner::new(&map)
            .start(start)
            .goal(goal)
            .algorithm(kind)
            .colony(40)
            .iterations(60)
            .seed(3)
            .plan()
            .unwrap()
    };
    let imoabc = plan(AlgorithmKind::Imoabc);
    let moabc = plan(AlgorithmKind::Moabc);
    let abc = plan(AlgorithmKind::Abc);
    let reference: Vec<[f64; 2]> = imoabc
        .front()
        .iter()
        .map(|p| [p[0] * 0.97, p[1] * 1.05])
        .collect();
    let fig = PlanFigure {
        map: &map,
        result: &imoabc,
        start,
        goal,
        title: "IMOABC on map 1".into(),
        reference_front: Some(&reference),
        cost_map: None,
    };
    plan_png(&fig, &dir.join("gallery-plan.png")).unwrap();
    write_svg(dir.join("gallery-plan.svg"), &plan_svg(&fig).unwrap()).unwrap();
    let empty = result(Vec::new());
    let fig = PlanFigure {
        result: &empty,
        title: "nothing found".into(),
        reference_front: None,
        cost_map: None,
        ..fig
    };
    plan_png(&fig, &dir.join("gallery-empty.png")).unwrap();
    let panels = [("IMOABC", &imoabc), ("MOABC", &moabc), ("ABC", &abc)];
    compare_png(
        &map,
        &panels,
        start,
        goal,
        "map 1, case 1",
        &dir.join("gallery-compare.png"),
    )
    .unwrap();
    let tf = uf_like_front(300);
    let series = vec![
        ("IMOABC", uf_like_front(40)),
        (
            "MOABC",
            uf_like_front(25)
                .into_iter()
                .map(|p| vec![p[0], p[1] + 0.05])
                .collect(),
        ),
        ("NSGA-II", vec![vec![0.2, 0.7], vec![0.6, 0.3]]),
    ];
    fronts_png("UF1", Some(&tf), &series, &dir.join("gallery-fronts.png")).unwrap();
    let groups = vec![
        ("IMOABC", vec![0.004, 0.005, 0.0045, 0.006, 0.02, 0.0052]),
        ("MOABC", vec![0.01, 0.012, 0.011, 0.015, 0.009]),
        ("NSGA-II", vec![0.02, 0.03, 0.025, 0.021, 0.08]),
        ("MOPSO", vec![0.05, 0.04, 0.06, 0.055]),
    ];
    boxplot_png(
        "UF1: IGD over 30 runs",
        "IGD",
        &groups,
        true,
        &dir.join("gallery-box.png"),
    )
    .unwrap();
    boxplot_png(
        "linear",
        "IGD",
        &groups,
        false,
        &dir.join("gallery-box-lin.png"),
    )
    .unwrap();

    // A polygon map and a long, narrow map, without routes.
    let poly =
        ObstacleMap::load(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/polygons.json")).unwrap();
    let b = poly.bounds();
    let fig = PlanFigure {
        map: &poly,
        result: &empty,
        start: [b.min.x, b.min.y],
        goal: [b.max.x, b.max.y],
        title: "polygon map".into(),
        reference_front: None,
        cost_map: None,
    };
    plan_png(&fig, &dir.join("gallery-polygons.png")).unwrap();
    let mut mask = vec![false; 200 * 20];
    for row in 5..15 {
        mask[row * 200 + 100] = true;
    }
    let long = ObstacleMap::from_mask(200, 20, &mask, 0.5, [-10.0, 3.0]).unwrap();
    let fig = PlanFigure {
        map: &long,
        result: &empty,
        start: [-9.0, 4.0],
        goal: [89.0, 12.0],
        title: "long map".into(),
        reference_front: None,
        cost_map: None,
    };
    plan_png(&fig, &dir.join("gallery-long.png")).unwrap();
}

#[test]
fn log_ticks_are_readable() {
    use super::charts::log_ticks;
    let (bold, light) = log_ticks(0.004, 0.08);
    assert!(bold.len() >= 4, "{bold:?}");
    assert!(bold.iter().all(|v| (0.004..=0.08).contains(v)));
    assert!(light.len() >= bold.len());
    let (bold, _) = log_ticks(1e-6, 1e3);
    assert!(bold.len() >= 4 && bold.len() <= 10, "{bold:?}");
    let (bold, _) = log_ticks(2.0, 2.5);
    assert!(!bold.is_empty() || log_ticks(2.0, 2.5).1.is_empty());
}

/// Where a route lands on the picture. The best route's polyline must be the
/// world route under one axis-aligned map with y flipped (SVG rows grow downwards): start
/// (1, 1) bottom-left, goal (19, 19) top-right, the bend (6, 14) where the same scale puts
/// it, and equal scales on both axes (square cells).
#[test]
fn plan_svg_puts_the_route_where_the_map_is() {
    let map = small_map();
    let res = result(vec![route(
        1,
        vec![[1.0, 1.0], [6.0, 14.0], [19.0, 19.0]],
        1.0,
        1.0,
    )]);
    let svg = plan_svg(&figure(&map, &res)).unwrap();
    let stroke = format!(
        "stroke=\"#{:02X}{:02X}{:02X}\"",
        style::BEST.0,
        style::BEST.1,
        style::BEST.2
    );
    let line = svg
        .lines()
        .find(|l| l.contains("<polyline") && l.contains(&stroke))
        .expect("the best route's polyline");
    let points: Vec<(f64, f64)> = line
        .split("points=\"")
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .expect("a points attribute")
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').expect("x,y");
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect();
    assert_eq!(points.len(), 3, "{line}");
    let (s, bend, g) = (points[0], points[1], points[2]);
    let sx = (g.0 - s.0) / 18.0;
    let sy = (s.1 - g.1) / 18.0;
    assert!(
        sx > 1.0 && sy > 1.0,
        "x grows right, y grows up: {points:?}"
    );
    assert!((sx - sy).abs() <= 0.02 * sx, "square cells: {sx} vs {sy}");
    let want = (s.0 + 5.0 * sx, s.1 - 13.0 * sy);
    assert!(
        (bend.0 - want.0).abs() <= 1.5 && (bend.1 - want.1).abs() <= 1.5,
        "bend at {bend:?}, expected {want:?}"
    );
}

/// A three-objective plan draws the (length, safety) front and the two other
/// projections, colours the other routes by smoothness (ramp ends in the legend) and
/// draws a filleted route along its arcs, not its corners.
#[test]
fn three_objective_plans_draw_three_projections_and_routes_by_smoothness() {
    use crate::objectives::ObjectiveSet;
    use crate::planner::{Arc, FilletedPath};
    let map = small_map();
    let mut plan = three_routes();
    plan.objectives = ObjectiveSet::length_safety_smoothness().names();
    plan.labels = ObjectiveSet::length_safety_smoothness().labels();
    for (r, s) in plan.routes.iter_mut().zip([0.5, 0.2, 1.4]) {
        r.smoothness = s;
        r.objectives.insert("smoothness".into(), s);
    }
    // Route 3 (the most turning) as a filleted path: a polyline of 7 points.
    let arc_line: Vec<[f64; 2]> = (0..=6)
        .map(|k| {
            let a = std::f64::consts::PI * (1.0 - k as f64 / 12.0);
            [10.0 + 6.0 * a.cos(), 12.0 + 6.0 * a.sin()]
        })
        .collect();
    plan.routes[2].fillet = Some(FilletedPath {
        arcs: vec![Arc {
            centre: [10.0, 12.0],
            radius: 6.0,
            start_angle: std::f64::consts::PI,
            end_angle: std::f64::consts::FRAC_PI_2,
        }],
        polyline: arc_line.clone(),
        length: 6.0 * std::f64::consts::FRAC_PI_2,
        tolerance: 0.01,
    });
    let svg = plan_svg(&figure(&map, &plan)).unwrap();
    check_svg(&svg);
    for caption in [
        "Pareto front: safety against length",
        "Pareto front: smoothness against length",
        "Pareto front: safety against smoothness",
    ] {
        assert_eq!(count(&svg, caption), 1, "{caption}");
    }
    assert!(svg.contains("smoothness: total turning (rad)"));
    assert!(svg.contains("smoothest (0.2 rad)") && svg.contains("most turning (1.4 rad)"));
    // Routes 2 and 3 are the ramp's ends (legend samples are rectangles, not lines);
    // none is drawn muted.
    assert_eq!(polylines(&svg, super::plan::SMOOTHEST_COLOR), 1);
    assert_eq!(polylines(&svg, super::plan::MOST_TURNING_COLOR), 1);
    assert_eq!(polylines(&svg, style::MUTED), 0);
    // The filleted route's line has the arc's 7 points, not its 4 waypoints.
    let line = svg
        .lines()
        .find(|l| {
            l.contains("<polyline")
                && l.contains(&format!(
                    "stroke=\"#{:02X}{:02X}{:02X}\"",
                    super::plan::MOST_TURNING_COLOR.0,
                    super::plan::MOST_TURNING_COLOR.1,
                    super::plan::MOST_TURNING_COLOR.2
                ))
                && !l.contains("stroke-width=\"2\"")
        })
        .expect("the filleted route's line");
    let points = line
        .split("points=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    assert_eq!(points.split_whitespace().count(), arc_line.len(), "{line}");
    // Two objectives keep the one front panel.
    let two = plan_svg(&figure(&map, &three_routes())).unwrap();
    assert_eq!(count(&two, "Pareto front: smoothness against length"), 0);
    assert!(!two.contains("smoothest ("));
}

/// The heat layer merges a row's neighbouring cells of one band and leaves free and
/// untraversable cells out.
#[test]
fn cost_rects_merge_runs_of_a_band_per_row() {
    use super::map::cost_rects;
    // Rows top first: [0, 10, 20, 252] / [254, 130, 130, 0].
    let costs = imoabc_geometry::CostMap::new(
        4,
        2,
        vec![0, 10, 20, 252, 254, 130, 130, 0],
        1.0,
        [0.0, 0.0],
    )
    .unwrap();
    let rects = cost_rects(&costs);
    let corners: Vec<[(f64, f64); 2]> = rects.iter().map(|r| r.0).collect();
    // 10 and 20 share the lowest band (1..=31); 252 is the top band; 130 130 one run.
    assert_eq!(
        corners,
        [
            [(1.0, 1.0), (3.0, 2.0)],
            [(3.0, 1.0), (4.0, 2.0)],
            [(1.0, 0.0), (3.0, 1.0)]
        ]
    );
    assert_ne!(rects[0].1, rects[1].1);
}

/// A (length, cost) plan: the Pareto panel's axes name the objectives, and the cost map
/// is drawn under the routes.
#[test]
fn cost_plans_draw_the_heat_layer_and_name_their_axes() {
    let map = small_map();
    let mut res = three_routes();
    res.objectives = vec!["length".into(), "cost".into()];

    for (r, c) in res.routes.iter_mut().zip([300.0, 200.0, 100.0]) {
        r.objectives.remove("safety");
        r.objectives.insert("cost".into(), c);
    }
    let grid = map.occupancy().unwrap();
    let inflation = imoabc_geometry::Inflation {
        robot_radius: 0.5,
        inflation_radius: 4.0,
        cost_scaling_factor: 0.5,
    };
    let costs = imoabc_geometry::CostMap::inflate(grid, &inflation).unwrap();
    res.labels = {
        use crate::objectives::{Cost, Length, RouteObjective};
        vec![
            Length.labels(),
            Cost::new(std::sync::Arc::new(costs.clone())).labels(),
        ]
    };
    let mut fig = figure(&map, &res);
    let plain = plan_svg(&fig).unwrap();
    fig.cost_map = Some(&costs);
    let svg = plan_svg(&fig).unwrap();
    check_svg(&svg);
    assert!(
        svg.contains("cost: integral of cell cost along the route"),
        "axis"
    );
    assert!(svg.contains("Pareto front: cost against length"));
    let shades = super::map::cost_rects(&costs).len();
    assert!(shades > 10);
    assert!(
        svg.len() > plain.len() + shades * 40,
        "{} vs {}",
        svg.len(),
        plain.len()
    );
}

/// The pictures name an objective by its labels ([`RouteObjective::labels`]): a user's
/// objective with labels of its own gets its axis and ramp ends, one without gets its name.
#[test]
fn pictures_name_objectives_by_their_labels() {
    use crate::objectives::{Labels, Length, RouteObjective, Safety};
    let map = small_map();
    let mut plan = three_routes();
    plan.objectives = vec!["length".into(), "safety".into(), "energy".into()];
    for (r, e) in plan.routes.iter_mut().zip([5.0, 7.0, 9.0]) {
        r.objectives.insert("energy".into(), e);
    }
    plan.labels = vec![
        Length.labels(),
        Safety.labels(),
        Labels {
            axis: "energy: battery drawn (Wh)".into(),
            least: "thriftiest".into(),
            most: "hungriest".into(),
            unit: "Wh".into(),
        },
    ];
    let svg = plan_svg(&figure(&map, &plan)).unwrap();
    assert!(svg.contains("energy: battery drawn (Wh)"));
    assert!(svg.contains("thriftiest (5 Wh)") && svg.contains("hungriest (9 Wh)"));
    plan.labels.clear();
    let svg = plan_svg(&figure(&map, &plan)).unwrap();
    assert!(svg.contains("least energy (5)") && svg.contains("most energy (9)"));
    assert!(
        !svg.contains("path length (world units)"),
        "no labels: names only"
    );
}
