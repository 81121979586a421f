//! The exact grid front of a cost map (BOA*) against searches written here: every simple
//! path on tiny grids, and a label-setting search (Martins') keeping every non-dominated
//! label per cell on small ones; for the 16- and 32-connected grids too, with this file's
//! own move rule (a move touches only traversable cells, found by walking its segment) and
//! the raster reference's clipping integral for a move's cost.

use std::collections::VecDeque;

use imoabc::geometry::dev::raster_reference::cost_integral;
use imoabc::geometry::{CostMap, Neighbourhood, Point};
use imoabc::reference::{grid_front, grid_front_with};

mod common;
use common::XorShift;

/// A random cost map: about a fifth of the cells lethal, the rest graded 0-252.
fn random_costs(rng: &mut XorShift, w: usize, h: usize) -> CostMap {
    let cells = (0..w * h)
        .map(|_| {
            let r = rng.next_u64() % 100;
            if r < 20 {
                254
            } else {
                (rng.next_u64() % 253) as u8
            }
        })
        .collect();
    CostMap::new(w, h, cells, 1.0, [0.0, 0.0]).unwrap()
}

/// The moves of the test's own grid: (neighbour, length, cost) from bottom-up cell (x, y);
/// `reach` 1 is the 8-connected grid, 2 and 3 add the moves of the 16- and 32-connected
/// ones ([`long_moves`]).
fn moves(m: &CostMap, x: i64, y: i64, reach: i64) -> Vec<((i64, i64), f64, f64)> {
    let free = |x: i64, y: i64| m.cost(x, y).filter(|&c| c < 253).map(f64::from);
    let Some(c0) = free(x, y) else { return vec![] };
    let mut out = long_moves(m, x, y, reach);
    for dx in -1..=1i64 {
        for dy in -1..=1i64 {
            if dx == 0 && dy == 0 {
                continue;
            }
            let Some(c1) = free(x + dx, y + dy) else {
                continue;
            };
            let diagonal = dx != 0 && dy != 0;
            if diagonal && (free(x + dx, y).is_none() || free(x, y + dy).is_none()) {
                continue;
            }
            let len = if diagonal { 2f64.sqrt() } else { 1.0 };
            out.push(((x + dx, y + dy), len, len * (c0 + c1) / 2.0));
        }
    }
    out
}

/// The moves from (x, y) to the cells up to `reach` away along each axis, beyond the 8
/// nearest, with coprime offsets: allowed when every cell the closed segment between the
/// centres meets is traversable. The cells met are found by stepping along the segment in
/// 1/600 of its length and, where a step lands on a grid line, taking the cells on both
/// sides (every crossing of a vertex lands on one: centres are half-integers). The cost is
/// the raster reference's clipping integral.
fn long_moves(m: &CostMap, x: i64, y: i64, reach: i64) -> Vec<((i64, i64), f64, f64)> {
    let free = |x: i64, y: i64| m.cost(x, y).is_some_and(|c| c < 253);
    let gcd = |mut a: i64, mut b: i64| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let mut out = vec![];
    for dx in -reach..=reach {
        for dy in -reach..=reach {
            if (dx.abs() <= 1 && dy.abs() <= 1) || gcd(dx.abs(), dy.abs()) != 1 {
                continue;
            }
            let steps = 600;
            let clear = (0..=steps).all(|i| {
                let t = i as f64 / steps as f64;
                let (u, v) = (
                    x as f64 + 0.5 + t * dx as f64,
                    y as f64 + 0.5 + t * dy as f64,
                );
                let xs = if u == u.floor() {
                    vec![u as i64 - 1, u as i64]
                } else {
                    vec![u.floor() as i64]
                };
                let ys = if v == v.floor() {
                    vec![v as i64 - 1, v as i64]
                } else {
                    vec![v.floor() as i64]
                };
                xs.iter().all(|&cx| ys.iter().all(|&cy| free(cx, cy)))
            });
            if !clear {
                continue;
            }
            let a = Point::new(x as f64 + 0.5, y as f64 + 0.5);
            let b = Point::new(a.x + dx as f64, a.y + dy as f64);
            out.push(((x + dx, y + dy), (b - a).norm(), cost_integral(m, a, b)));
        }
    }
    out
}

/// The non-dominated (length, cost) pairs of `points`, by increasing length; lengths that
/// differ by rounding only (moves summed in another order) count as equal.
fn pareto(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    points.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut out: Vec<(f64, f64)> = vec![];
    for p in points {
        while out
            .last()
            .is_some_and(|q| (p.0 - q.0).abs() <= 1e-9 * (1.0 + q.0) && p.1 < q.1)
        {
            out.pop();
        }
        if out.last().is_none_or(|q| p.1 < q.1 - 1e-9) {
            out.push(p);
        }
    }
    out
}

fn brute_force(m: &CostMap, s: (i64, i64), g: (i64, i64), reach: i64) -> Vec<(f64, f64)> {
    #[allow(clippy::too_many_arguments)]
    fn dfs(
        m: &CostMap,
        reach: i64,
        at: (i64, i64),
        g: (i64, i64),
        seen: &mut Vec<(i64, i64)>,
        len: f64,
        cost: f64,
        out: &mut Vec<(f64, f64)>,
    ) {
        if at == g {
            out.push((len, cost));
            return;
        }
        for (n, l, c) in moves(m, at.0, at.1, reach) {
            if !seen.contains(&n) {
                seen.push(n);
                dfs(m, reach, n, g, seen, len + l, cost + c, out);
                seen.pop();
            }
        }
    }
    let mut out = vec![];
    dfs(m, reach, s, g, &mut vec![s], 0.0, 0.0, &mut out);
    pareto(out)
}

/// Martins' label-setting search: every non-dominated label per cell, labels taken in
/// lexicographic order; the goal's labels are the front.
fn label_setting(m: &CostMap, s: (i64, i64), g: (i64, i64), reach: i64) -> Vec<(f64, f64)> {
    let w = m.width() as i64;
    let id = |p: (i64, i64)| (p.1 * w + p.0) as usize;
    let mut permanent: Vec<Vec<(f64, f64)>> = vec![vec![]; m.width() * m.height()];
    let mut open: Vec<((i64, i64), f64, f64)> = vec![(s, 0.0, 0.0)];
    let dominated = |set: &[(f64, f64)], l: f64, c: f64| {
        set.iter().any(|&(a, b)| a <= l + 1e-12 && b <= c + 1e-12)
    };
    while !open.is_empty() {
        // The lexicographically smallest open label.
        let k = (0..open.len())
            .min_by(|&i, &j| {
                open[i]
                    .1
                    .total_cmp(&open[j].1)
                    .then(open[i].2.total_cmp(&open[j].2))
            })
            .unwrap();
        let (p, l, c) = open.swap_remove(k);
        if dominated(&permanent[id(p)], l, c) {
            continue;
        }
        permanent[id(p)].push((l, c));
        if p == g {
            continue;
        }
        let mut queue = VecDeque::from(moves(m, p.0, p.1, reach));
        while let Some((n, dl, dc)) = queue.pop_front() {
            let (nl, nc) = (l + dl, c + dc);
            if !dominated(&permanent[id(n)], nl, nc) {
                open.push((n, nl, nc));
            }
        }
    }
    pareto(permanent[id(g)].clone())
}

fn assert_same(got: &[(f64, f64)], want: &[(f64, f64)], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: {got:?} vs {want:?}");
    for (a, b) in got.iter().zip(want) {
        assert!(
            (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9 * (1.0 + b.1),
            "{what}: {got:?} vs {want:?}"
        );
    }
}

fn front_of(m: &CostMap, s: (i64, i64), g: (i64, i64)) -> Option<Vec<(f64, f64)>> {
    front_with(m, s, g, 1)
}

/// The front of the grid of `reach` (1, 2, 3: 8, 16, 32 neighbours).
fn front_with(m: &CostMap, s: (i64, i64), g: (i64, i64), reach: i64) -> Option<Vec<(f64, f64)>> {
    let c = |p: (i64, i64)| [p.0 as f64 + 0.5, p.1 as f64 + 0.5];
    let neighbourhood = [
        Neighbourhood::Eight,
        Neighbourhood::Sixteen,
        Neighbourhood::ThirtyTwo,
    ][reach as usize - 1];
    let front = if reach == 1 {
        grid_front(m, c(s), c(g))
    } else {
        grid_front_with(m, c(s), c(g), neighbourhood)
    };
    front
        .ok()
        .map(|f| f.iter().map(|p| (p.length, p.cost)).collect())
}

/// Asserts that the front of the grid of `reach` from `s` to `g` is every simple path's
/// Pareto set (or that neither exists); whether it has more than one point.
fn matches_brute_force(m: &CostMap, s: (i64, i64), g: (i64, i64), reach: i64, what: &str) -> bool {
    let want = if m.cost(s.0, s.1).unwrap() < 253 && m.cost(g.0, g.1).unwrap() < 253 {
        brute_force(m, s, g, reach)
    } else {
        vec![]
    };
    match front_with(m, s, g, reach) {
        Some(got) => {
            assert_same(&got, &want, what);
            got.len() > 1
        }
        None => {
            assert!(want.is_empty(), "{what}: no front, but {want:?}");
            false
        }
    }
}

#[test]
fn the_grid_front_is_every_simple_paths_pareto_set_on_tiny_grids() {
    let mut rng = XorShift(0x5EED);
    let mut fronts = 0;
    for case in 0..300 {
        let (w, h) = [(4, 3), (3, 4), (6, 2), (2, 6)][case % 4];
        let m = random_costs(&mut rng, w, h);
        let s = (
            (rng.next_u64() % w as u64) as i64,
            (rng.next_u64() % h as u64) as i64,
        );
        let g = (
            (rng.next_u64() % w as u64) as i64,
            (rng.next_u64() % h as u64) as i64,
        );
        fronts += usize::from(matches_brute_force(&m, s, g, 1, &format!("case {case}")));
    }
    assert!(fronts > 15, "{fronts} cases with more than one front point");
}

#[test]
fn the_grid_front_equals_a_label_setting_search_on_small_grids() {
    let mut rng = XorShift(0xC0FFEE);
    for case in 0..12 {
        let m = random_costs(&mut rng, 12, 10);
        let (s, g) = ((0, 0), (11, 9));
        let (ok_s, ok_g) = (m.cost(0, 0).unwrap() < 253, m.cost(11, 9).unwrap() < 253);
        let want = if ok_s && ok_g {
            label_setting(&m, s, g, 1)
        } else {
            vec![]
        };
        match front_of(&m, s, g) {
            Some(got) => assert_same(&got, &want, &format!("case {case}")),
            None => assert!(want.is_empty(), "case {case}: {want:?}"),
        }
    }
}

#[test]
fn a_front_route_walks_cell_centres_with_its_length_and_cost() {
    // Bottom row cheap but long round a lethal cell, top row expensive and straight.
    //   row 0 (top):    9 9 9
    //   row 1:          0 254 0
    //   row 2 (bottom): 0 0 0
    let m = CostMap::new(3, 3, vec![9, 9, 9, 0, 254, 0, 0, 0, 0], 1.0, [0.0, 0.0]).unwrap();
    let f = grid_front(&m, [0.5, 1.5], [2.5, 1.5]).unwrap();
    // Straight over the top: up (cost 4.5), across (9 + 9), down (4.5): length 4, cost 27;
    // or via the corners diagonally? blocked: a diagonal needs both neighbours free, and
    // the middle is lethal. Bottom: down, across, up: length 4, cost 0.
    assert_eq!(f.len(), 1, "{f:?}");
    assert_eq!((f[0].length, f[0].cost), (4.0, 0.0));
    assert_eq!(
        f[0].waypoints,
        vec![[0.5, 1.5], [0.5, 0.5], [1.5, 0.5], [2.5, 0.5], [2.5, 1.5]]
    );
}

#[test]
fn the_16_and_32_connected_fronts_are_every_simple_paths_pareto_set_on_tiny_grids() {
    let mut rng = XorShift(0x1632);
    let mut fronts = 0;
    for case in 0..96 {
        // At most 9 cells: with up to 32 moves per cell, simple paths are many.
        let (w, h) = [(3, 3), (4, 2), (2, 4), (3, 3)][case % 4];
        let reach = 2 + (case as i64 / 4) % 2;
        let m = random_costs(&mut rng, w, h);
        let pick = |rng: &mut XorShift| {
            (
                (rng.next_u64() % w as u64) as i64,
                (rng.next_u64() % h as u64) as i64,
            )
        };
        let (s, g) = (pick(&mut rng), pick(&mut rng));
        let what = format!("case {case}, reach {reach}");
        fronts += usize::from(matches_brute_force(&m, s, g, reach, &what));
    }
    assert!(fronts > 10, "{fronts} cases with more than one front point");
}

#[test]
fn the_16_and_32_connected_fronts_equal_a_label_setting_search_and_dominate_the_8_connected() {
    let mut rng = XorShift(0xB0A5);
    let mut compared = 0;
    for case in 0..8 {
        let m = random_costs(&mut rng, 10, 8);
        let (s, g) = ((0, 0), (9, 7));
        if m.cost(0, 0).unwrap() >= 253 || m.cost(9, 7).unwrap() >= 253 {
            continue;
        }
        let mut coarser: Option<Vec<(f64, f64)>> = front_with(&m, s, g, 1);
        for reach in 2..=3 {
            let got = front_with(&m, s, g, reach);
            match &got {
                Some(got) => assert_same(
                    got,
                    &label_setting(&m, s, g, reach),
                    &format!("case {case}, reach {reach}"),
                ),
                None => assert!(label_setting(&m, s, g, reach).is_empty()),
            }
            // More moves: every point of the coarser front is matched or beaten.
            if let (Some(fine), Some(coarse)) = (&got, &coarser) {
                for &(l, c) in coarse {
                    assert!(
                        fine.iter()
                            .any(|&(fl, fc)| fl <= l + 1e-9 && fc <= c + 1e-9),
                        "case {case}, reach {reach}: ({l}, {c}) not dominated"
                    );
                }
                compared += 1;
            }
            coarser = got;
        }
    }
    assert!(compared >= 6, "only {compared} fronts compared");
}

/// On a map of uniform cost the front is one point: the shortest route of the grid, which
/// on the 16-connected grid from (0, 0) to (4, 2) is two knight moves, 2√5, against
/// 2√2 + 2 on the 8-connected one; its cost is the uniform cost times its length.
#[test]
fn a_uniform_map_has_the_grids_shortest_route_as_its_front() {
    let m = CostMap::new(6, 4, vec![7; 24], 1.0, [0.0, 0.0]).unwrap();
    let eight = front_with(&m, (0, 0), (4, 2), 1).unwrap();
    let sixteen = front_with(&m, (0, 0), (4, 2), 2).unwrap();
    let (r2, r5) = (2f64.sqrt(), 5f64.sqrt());
    assert_same(&eight, &[(2.0 * r2 + 2.0, 7.0 * (2.0 * r2 + 2.0))], "8");
    assert_same(&sixteen, &[(2.0 * r5, 14.0 * r5)], "16");
}
