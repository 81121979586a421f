//! Corridors beside the widest one: the lattice's widest route once the narrowest place of
//! the widest corridor is closed.
//!
//! The lattice's cells lie up to half a cell off a corridor's middle, and a diagonal step
//! is gated by both orthogonal cells, so two corridors whose true widths differ by less
//! than about a cell can look equally wide on the lattice; the widest route then takes the
//! shorter, and the wider but longer corridor, the front's top, gets no guide. Closing the
//! widest route's pinch (its narrowest cell) and searching again finds the next corridor.

use imoabc_geometry::{ObstacleMap, Point};

use super::candidates::lattice_candidates;
use super::guide::Guide;
use super::lattice::ClearanceLattice;

/// How many corridors beside the widest are looked for, each after closing the pinch of
/// the one before.
const CORRIDORS_BESIDE: usize = 2;

/// Cells closed round a pinch: those within its clearance plus this many cells of it
/// (the far wall of a pinch a lattice cell off the corridor's middle is that much farther).
const CLOSE_MARGIN_CELLS: f64 = 2.0;

/// Guides through up to [`CORRIDORS_BESIDE`] corridors beside the widest lattice route
/// from `start` to `goal`, each found with the pinches of the ones before closed, and kept
/// only while its lattice bottleneck plus a cell exceeds `top` (the largest clearance a
/// guide already has): narrower corridors cannot raise the front's top. One guide per
/// corridor, at its lattice bottleneck (see [`lattice_candidates`]).
pub(super) fn corridors_beside_widest(
    map: &ObstacleMap,
    lattice: &ClearanceLattice,
    start: Point,
    goal: Point,
    top: f64,
) -> Vec<Guide> {
    let (s, g) = (lattice.cell_of(start), lattice.cell_of(goal));
    let mut closed = lattice.clone();
    let mut out = Vec::new();
    let Some((_, mut cells)) = closed.widest_route(s, g) else {
        return out;
    };
    for _ in 0..CORRIDORS_BESIDE {
        if !closed.close_pinch(&cells, s, g) {
            break;
        }
        let Some((b, next)) = closed.widest_route(s, g) else {
            break;
        };
        if b + lattice.cell <= top {
            break;
        }
        out.extend(lattice_candidates(map, &closed, b, start, goal, 1));
        cells = next;
    }
    out
}

impl ClearanceLattice {
    /// The narrowest cell of a route (its first, on ties): the least clearance of its
    /// cells and of the orthogonal cells its diagonal steps pass.
    fn pinch(&self, cells: &[usize]) -> usize {
        let mut least = (f64::INFINITY, cells[0]);
        let mut see = |k: usize| {
            if self.clear[k] < least.0 {
                least = (self.clear[k], k);
            }
        };
        see(cells[0]);
        for w in cells.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (ax, ay, bx, by) = (a % self.w, a / self.w, b % self.w, b / self.w);
            if ax != bx && ay != by {
                see(ay * self.w + bx);
                see(by * self.w + ax);
            }
            see(b);
        }
        least.1
    }

    /// Closes (clearance 0) the cells round the pinch of `cells` (see
    /// [`CLOSE_MARGIN_CELLS`]); `false`, closing nothing, when that would close the start
    /// cell `s` or the goal cell `g` (the pinch is at an end: every route passes it).
    fn close_pinch(&mut self, cells: &[usize], s: usize, g: usize) -> bool {
        let pinch = self.pinch(cells);
        let radius = self.clear[pinch] / self.cell + CLOSE_MARGIN_CELLS;
        let (px, py) = ((pinch % self.w) as f64, (pinch / self.w) as f64);
        let within = |k: usize| {
            let (dx, dy) = ((k % self.w) as f64 - px, (k / self.w) as f64 - py);
            dx * dx + dy * dy <= radius * radius
        };
        if within(s) || within(g) {
            return false;
        }
        let r = radius.ceil() as i64;
        for y in (py as i64 - r).max(0)..=(py as i64 + r).min(self.h as i64 - 1) {
            for x in (px as i64 - r).max(0)..=(px as i64 + r).min(self.w as i64 - 1) {
                let k = y as usize * self.w + x as usize;
                if within(k) {
                    self.clear[k] = 0.0;
                }
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::test_maps::map_where;

    /// A 60 × 40 wall at x 28..32 with a 6-cell gap on the start–goal line (y 17..23) and
    /// a 5-cell gap near the top (y 33..38): the widest route takes the middle gap; with
    /// its pinch closed, the next corridor is the top gap. (An even gap has its lattice
    /// pinch a half cell off its middle: closing only the pinch's clearance round it would
    /// leave the far row open.)
    fn two_gaps() -> ObstacleMap {
        map_where(60, 40, 1.0, [0.0, 0.0], |x, y| {
            (28..32).contains(&x) && !(17..23).contains(&y) && !(33..38).contains(&y)
        })
    }

    fn through_top_gap(g: &Guide) -> bool {
        g.points
            .windows(2)
            .any(|s| s[0].x <= 30.0 && s[1].x >= 30.0 && s[0].y.min(s[1].y) >= 30.0)
    }

    #[test]
    fn the_corridor_beside_the_widest_is_the_next_gap() {
        let map = two_gaps();
        let (start, goal) = (Point::new(5.0, 20.5), Point::new(55.0, 20.5));
        let lattice = ClearanceLattice::new(&map);
        let (s, g) = (lattice.cell_of(start), lattice.cell_of(goal));
        let (widest, cells) = lattice.widest_route(s, g).unwrap();
        assert_eq!(Some(widest), lattice.bottleneck(s, g));
        // The pinch is in the middle gap (x 28..32), where the widest route is narrowest.
        let pinch = lattice.centre(lattice.pinch(&cells));
        assert!((28.0..32.0).contains(&pinch.x) && (17.0..23.0).contains(&pinch.y));
        let beside = corridors_beside_widest(&map, &lattice, start, goal, 0.0);
        assert!(!beside.is_empty());
        assert!(through_top_gap(&beside[0]), "{:?}", beside[0].points);
        for guide in &beside {
            assert!(map.polyline_clearance(&guide.points).distance >= guide.clearance);
            assert!(guide.clearance > 0.0);
        }
        // Guides a cell safer than the top gap's bottleneck: nothing beside is worth a
        // guide; half a cell safer: the top gap may still be wider in truth.
        let top_gap = lattice_bottleneck_through_top(&lattice, s, g);
        let cell = lattice.cell;
        assert!(corridors_beside_widest(&map, &lattice, start, goal, top_gap + cell).is_empty());
        let beside = corridors_beside_widest(&map, &lattice, start, goal, top_gap + 0.5 * cell);
        assert!(through_top_gap(&beside[0]));
    }

    /// The bottleneck with the middle gap closed, computed without `close_pinch`.
    fn lattice_bottleneck_through_top(lattice: &ClearanceLattice, s: usize, g: usize) -> f64 {
        let mut only_top = lattice.clone();
        for k in 0..only_top.clear.len() {
            let (x, y) = (k % only_top.w, k / only_top.w);
            if (26..34).contains(&x) && y < 30 {
                only_top.clear[k] = 0.0;
            }
        }
        only_top.bottleneck(s, g).unwrap()
    }

    #[test]
    fn closing_a_pinch_closes_its_whole_corridor() {
        // The middle gap of `two_gaps` alone: its lattice pinch lies half a cell off its
        // middle, and closing the cells within the pinch's clearance alone would leave the
        // row by the far wall open; with the margin nothing is left beside it.
        let map = map_where(60, 40, 1.0, [0.0, 0.0], |x, y| {
            (28..32).contains(&x) && !(17..23).contains(&y)
        });
        let (start, goal) = (Point::new(5.0, 20.5), Point::new(55.0, 20.5));
        let lattice = ClearanceLattice::new(&map);
        assert!(corridors_beside_widest(&map, &lattice, start, goal, 0.0).is_empty());
    }

    #[test]
    fn the_pinch_counts_the_cells_a_diagonal_step_passes() {
        // 3 × 3 cells of clearance 5, one of them lower; the route (0, 0) → (1, 1) → (2, 2).
        let lattice_with = |low: usize| {
            let mut clear = vec![5.0; 9];
            clear[low] = 1.0;
            ClearanceLattice {
                w: 3,
                h: 3,
                cell: 1.0,
                origin: Point::new(0.0, 0.0),
                clear,
            }
        };
        let route = [0, 4, 8];
        // The orthogonal cells of the steps, (1, 0), (0, 1), (2, 1), (1, 2), and the cells.
        for low in [1, 3, 5, 7, 0, 4, 8] {
            assert_eq!(lattice_with(low).pinch(&route), low, "low cell {low}");
        }
        // Off the route and its steps: the first cell (ties go to the first).
        assert_eq!(lattice_with(2).pinch(&route), 0);
    }

    #[test]
    fn a_pinch_at_an_end_closes_nothing() {
        // The start sits in a 3-cell pocket: the pinch is beside it.
        let map = map_where(40, 20, 1.0, [0.0, 0.0], |x, y| {
            x < 6 && !(9..12).contains(&y) || (x == 6 && !(9..12).contains(&y))
        });
        let (start, goal) = (Point::new(3.5, 10.5), Point::new(35.5, 10.5));
        let lattice = ClearanceLattice::new(&map);
        let (s, g) = (lattice.cell_of(start), lattice.cell_of(goal));
        let (_, cells) = lattice.widest_route(s, g).unwrap();
        let mut closed = lattice.clone();
        assert!(!closed.close_pinch(&cells, s, g));
        assert_eq!(closed.clear, lattice.clear);
        assert!(corridors_beside_widest(&map, &lattice, start, goal, 0.0).is_empty());
    }
}
