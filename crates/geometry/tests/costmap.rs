//! Cost maps against computations written here: Nav2's inflation by brute force over every
//! cell, and the line integral by clipping the segment against every cell's square.

use imoabc_geometry::costmap::{INSCRIBED, LETHAL};
use imoabc_geometry::{CostMap, Inflation, MapError, ObstacleMap, Point};

mod common;
use common::Rng;

/// A random mask (row 0 the top row) of about `density` obstacles.
fn mask(rng: &mut Rng, w: usize, h: usize, density: f64) -> Vec<bool> {
    (0..w * h).map(|_| rng.unit() < density).collect()
}

#[test]
fn inflation_equals_the_formula_on_brute_force_distances() {
    let mut rng = Rng(7);
    for (w, h, res, infl) in [
        (
            30usize,
            20usize,
            1.0,
            Inflation {
                robot_radius: 1.0,
                inflation_radius: 8.0,
                cost_scaling_factor: 0.5,
            },
        ),
        (25, 25, 0.05, Inflation::default()),
        (
            12,
            40,
            0.25,
            Inflation {
                robot_radius: 0.0,
                inflation_radius: 2.0,
                cost_scaling_factor: 3.0,
            },
        ),
    ] {
        let m = mask(&mut rng, w, h, 0.04);
        let map = ObstacleMap::from_mask(w, h, &m, res, [1.0, -2.0]).unwrap();
        let cm = CostMap::inflate(map.occupancy().unwrap(), &infl).unwrap();
        assert_eq!((cm.width(), cm.height(), cm.resolution()), (w, h, res));
        let obstacles: Vec<(f64, f64)> = (0..w * h)
            .filter(|&k| m[k])
            .map(|k| ((k % w) as f64, (k / w) as f64))
            .collect();
        for k in 0..w * h {
            let (x, y) = ((k % w) as f64, (k / w) as f64);
            let d = obstacles
                .iter()
                .map(|&(ox, oy)| ((ox - x).powi(2) + (oy - y).powi(2)).sqrt() * res)
                .fold(f64::INFINITY, f64::min);
            let want = if d == 0.0 {
                254
            } else if d <= infl.robot_radius {
                253
            } else if d <= infl.inflation_radius {
                (252.0 * (-infl.cost_scaling_factor * (d - infl.robot_radius)).exp()).floor() as u8
            } else {
                0
            };
            assert_eq!(cm.cells()[k], want, "cell {k} at distance {d}");
        }
        // The obstacle mask holds the obstacles and the inscribed ring.
        let mask2 = cm.obstacle_mask();
        for k in 0..w * h {
            assert_eq!(mask2[k], cm.cells()[k] >= INSCRIBED);
            if m[k] {
                assert_eq!(cm.cells()[k], LETHAL);
            }
        }
    }
}

/// The integral by clipping against every cell's closed square: a piece of positive length
/// inside a square counts the cell's cost, halved when the piece runs along the square's
/// edge and a neighbour shares that edge (so the two cells beside an edge each count half).
fn clipped_integral(cm: &CostMap, a: Point, b: Point) -> f64 {
    let (w, h, res, o) = (cm.width(), cm.height(), cm.resolution(), cm.origin());
    let len = (b - a).norm();
    let mut sum = 0.0;
    for row in 0..h {
        for col in 0..w {
            let (x0, y0) = (o[0] + col as f64 * res, o[1] + (h - 1 - row) as f64 * res);
            let (x1, y1) = (x0 + res, y0 + res);
            let (mut lo, mut hi) = (0.0f64, 1.0f64);
            let mut on_edge_line = false;
            let mut inside = true;
            for (p, d, mn, mx) in [(a.x, b.x - a.x, x0, x1), (a.y, b.y - a.y, y0, y1)] {
                if d == 0.0 {
                    if p < mn || p > mx {
                        inside = false;
                    }
                    on_edge_line |= p == mn || p == mx;
                } else {
                    let (t0, t1) = ((mn - p) / d, (mx - p) / d);
                    lo = lo.max(t0.min(t1));
                    hi = hi.min(t0.max(t1));
                }
            }
            if !inside || hi <= lo {
                continue;
            }
            let cost = f64::from(cm.cells()[row * w + col]);
            // Along an edge: half, unless the map ends there (no neighbour shares it).
            let shared = if on_edge_line {
                let vertical = b.x == a.x;
                let at_min = if vertical { a.x == x0 } else { a.y == y0 };
                let (ncol, nrow) = match (vertical, at_min) {
                    (true, true) => (col as i64 - 1, row as i64),
                    (true, false) => (col as i64 + 1, row as i64),
                    (false, true) => (col as i64, row as i64 + 1),
                    (false, false) => (col as i64, row as i64 - 1),
                };
                ncol >= 0 && nrow >= 0 && ncol < w as i64 && nrow < h as i64
            } else {
                false
            };
            sum += (hi - lo) * len * cost * if shared { 0.5 } else { 1.0 };
        }
    }
    sum
}

#[test]
fn integrals_equal_the_clipping_on_random_segments() {
    let mut rng = Rng(11);
    for (w, h, res, origin) in [
        (12usize, 9usize, 1.0, [0.0, 0.0]),
        (20, 14, 0.5, [-3.0, 2.5]),
    ] {
        let cells: Vec<u8> = (0..w * h).map(|_| (rng.unit() * 256.0) as u8).collect();
        let cm = CostMap::new(w, h, cells, res, origin).unwrap();
        let (ww, hh) = (w as f64 * res, h as f64 * res);
        let mut on_lines = 0;
        for k in 0..600 {
            let pick = |rng: &mut Rng, lattice: bool| {
                let (x, y) = (rng.unit() * ww, rng.unit() * hh);
                if lattice {
                    Point::new(
                        origin[0] + (x / res).round() * res,
                        origin[1] + (y / res).round() * res,
                    )
                } else {
                    Point::new(origin[0] + x, origin[1] + y)
                }
            };
            let lattice = k % 3 == 0;
            let a = pick(&mut rng, lattice);
            let mut b = pick(&mut rng, lattice);
            if k % 5 == 0 {
                b.y = a.y; // horizontal, often along a grid line
            } else if k % 7 == 0 {
                b.x = a.x;
            }
            on_lines += usize::from(lattice && (a.x == b.x || a.y == b.y));
            let got = cm.segment_integral(a, b);
            let want = clipped_integral(&cm, a, b);
            assert!(
                (got - want).abs() <= 1e-9 * (1.0 + want.abs()),
                "{a} -> {b}: {got} vs {want}"
            );
        }
        assert!(on_lines > 20, "{on_lines} segments along grid lines");
    }
}

#[test]
fn bad_cost_maps_and_parameters_are_refused_by_name() {
    let dir = std::env::temp_dir().join(format!("imoabc-costmap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A colour PPM and a 16-bit PGM are no cost maps.
    let ppm = dir.join("c.ppm");
    std::fs::write(&ppm, b"P6\n1 1\n255\n\x01\x02\x03").unwrap();
    let e = CostMap::load(&ppm).unwrap_err();
    assert!(
        matches!(e, MapError::BadCostMap { .. }) && e.to_string().contains("8-bit grey"),
        "{e}"
    );
    let pgm16 = dir.join("w.pgm");
    std::fs::write(&pgm16, b"P5\n1 1\n65535\n\x00\x01").unwrap();
    assert!(CostMap::load(&pgm16)
        .unwrap_err()
        .to_string()
        .contains("8-bit grey"));
    // An 8-bit PGM is one, its values the costs.
    let pgm = dir.join("ok.pgm");
    std::fs::write(&pgm, b"P5\n2 1\n255\n\x07\xfe").unwrap();
    let cm = CostMap::load(&pgm).unwrap();
    assert_eq!(cm.cells(), &[7, 254]);
    assert!(CostMap::load(dir.join("none.pgm"))
        .unwrap_err()
        .to_string()
        .contains("not found"));
    let grid = ObstacleMap::from_mask(2, 2, &[true, false, false, false], 1.0, [0.0, 0.0]).unwrap();
    let e = CostMap::inflate(
        grid.occupancy().unwrap(),
        &Inflation {
            robot_radius: 2.0,
            inflation_radius: 1.0,
            cost_scaling_factor: 1.0,
        },
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("inflation_radius")
            && e.to_string().contains("at least robot_radius"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
