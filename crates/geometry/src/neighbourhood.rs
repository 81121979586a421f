//! Grid neighbourhoods of a cost map beyond the 8-connected one: moves from a cell centre
//! to the centres of the cells up to 2 or 3 cells away whose offset is not a multiple of a
//! shorter move (16 and 32 neighbours; N. R. Sturtevant and others use these on grids to
//! approach any-angle lengths: an 8-connected route is up to 8.2 % longer than the
//! straight line, a 16-connected one 2.8 %, a 32-connected one 1.4 %).
//!
//! A move is allowed when every cell its segment touches, its end cells included, is
//! traversable (cost below [`INSCRIBED`]): the closed segment may not meet the closed square
//! of a cell of cost 253 or more, not even at a corner. For the 8 nearest moves this is
//! exactly the rule of [`CostMap::grid_moves`] (a diagonal touches both orthogonal
//! neighbours at the shared corner). A move's cost is the exact line integral of the cell
//! cost along it ([`CostMap::segment_integral`]).

use std::fmt;
use std::str::FromStr;
use std::sync::OnceLock;

use crate::costmap::{CostMap, INSCRIBED};
use crate::Point;

/// Which cells a grid route may step to from a cell: the 8 around it, or also those up to 2
/// (16 moves) or 3 cells away (32 moves) in directions no shorter move has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Neighbourhood {
    /// The 8 neighbours (moves of length 1 and √2 cells).
    #[default]
    Eight,
    /// Also the 8 knight moves (±1, ±2) and (±2, ±1).
    Sixteen,
    /// Also the 16 moves (±1, ±3), (±3, ±1), (±2, ±3), (±3, ±2).
    ThirtyTwo,
}

impl Neighbourhood {
    /// The number of moves out of a cell in open space.
    pub fn moves(self) -> usize {
        match self {
            Neighbourhood::Eight => 8,
            Neighbourhood::Sixteen => 16,
            Neighbourhood::ThirtyTwo => 32,
        }
    }

    /// The largest offset of a move along either axis (1, 2 or 3 cells).
    fn reach(self) -> i64 {
        match self {
            Neighbourhood::Eight => 1,
            Neighbourhood::Sixteen => 2,
            Neighbourhood::ThirtyTwo => 3,
        }
    }

    /// The move offsets `(dx, dy)`: every offset with `max(|dx|, |dy|)` up to the reach and
    /// `gcd(|dx|, |dy|) = 1`, in a fixed order.
    pub fn offsets(self) -> Vec<(i64, i64)> {
        let r = self.reach();
        let mut out = Vec::with_capacity(self.moves());
        for dy in -r..=r {
            for dx in -r..=r {
                if gcd(dx.unsigned_abs(), dy.unsigned_abs()) == 1 {
                    out.push((dx, dy));
                }
            }
        }
        out
    }
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

impl fmt::Display for Neighbourhood {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.moves())
    }
}

impl FromStr for Neighbourhood {
    type Err = String;

    /// `8`, `16` or `32`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim() {
            "8" => Ok(Neighbourhood::Eight),
            "16" => Ok(Neighbourhood::Sixteen),
            "32" => Ok(Neighbourhood::ThirtyTwo),
            other => Err(format!(
                "unknown grid neighbourhood {other:?}: expected 8, 16 or 32"
            )),
        }
    }
}

/// One long move of a neighbourhood, with what its segment meets, relative to the cell it
/// leaves: every move from a cell centre crosses the same cells in the same proportions.
struct LongMove {
    dx: i64,
    dy: i64,
    /// The length in cells.
    length: f64,
    /// The cells whose closed square the closed segment meets.
    touched: Vec<(i64, i64)>,
    /// The pieces between consecutive grid-line crossings, in order along the move: the
    /// cell holding each and its share of the length. A move of two non-zero components
    /// never runs along a grid line.
    pieces: Vec<(i64, i64, f64)>,
    /// The index of the reverse move `(−dx, −dy)` in the table.
    reverse: usize,
}

impl LongMove {
    fn new(dx: i64, dy: i64) -> Self {
        let a = Point::new(0.5, 0.5);
        let b = Point::new(0.5 + dx as f64, 0.5 + dy as f64);
        let mut touched = Vec::new();
        for cy in dy.min(0)..=dy.max(0) {
            for cx in dx.min(0)..=dx.max(0) {
                if segment_meets_square(a, b, cx as f64, cy as f64) {
                    touched.push((cx, cy));
                }
            }
        }
        // The parameters where the segment crosses a grid line, as the cost map's
        // integral finds them.
        let mut ts = vec![0.0, 1.0];
        for (o, d) in [(a.x, dx as f64), (a.y, dy as f64)] {
            let (lo, hi) = (o.min(o + d), o.max(o + d));
            for k in lo.floor() as i64..=hi.ceil() as i64 {
                let t = (k as f64 - o) / d;
                if t > 0.0 && t < 1.0 {
                    ts.push(t);
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        ts.dedup();
        let pieces = ts
            .windows(2)
            .map(|w| {
                let t = 0.5 * (w[0] + w[1]);
                let (u, v) = (a.x + t * dx as f64, a.y + t * dy as f64);
                (u.floor() as i64, v.floor() as i64, w[1] - w[0])
            })
            .collect();
        LongMove {
            dx,
            dy,
            length: ((dx * dx + dy * dy) as f64).sqrt(),
            touched,
            pieces,
            reverse: usize::MAX,
        }
    }
}

/// The long moves (those beyond the 8 nearest) of a neighbourhood, built once.
fn long_moves(neighbourhood: Neighbourhood) -> &'static [LongMove] {
    static SIXTEEN: OnceLock<Vec<LongMove>> = OnceLock::new();
    static THIRTY_TWO: OnceLock<Vec<LongMove>> = OnceLock::new();
    let build = || {
        let mut moves: Vec<LongMove> = neighbourhood
            .offsets()
            .into_iter()
            .filter(|&(dx, dy)| dx.abs() > 1 || dy.abs() > 1)
            .map(|(dx, dy)| LongMove::new(dx, dy))
            .collect();
        for i in 0..moves.len() {
            let (dx, dy) = (moves[i].dx, moves[i].dy);
            moves[i].reverse = moves
                .iter()
                .position(|m| (m.dx, m.dy) == (-dx, -dy))
                .expect("the offsets are symmetric");
        }
        moves
    };
    match neighbourhood {
        Neighbourhood::Eight => &[],
        Neighbourhood::Sixteen => SIXTEEN.get_or_init(build),
        Neighbourhood::ThirtyTwo => THIRTY_TWO.get_or_init(build),
    }
}

impl CostMap {
    /// The moves of grid `neighbourhood` out of bottom-up cell `k` (`k = cy·width + cx`):
    /// `f(neighbour, length, cost)` for each move whose segment touches only traversable
    /// cells (see the module notes), nothing from a cell that is not traversable. The 8
    /// nearest moves are exactly [`grid_moves`](Self::grid_moves)' (same values). A longer
    /// move's cost is the exact line integral between the centres (the sum over the
    /// cells it crosses of the length inside times the cost, as
    /// [`segment_integral`](Self::segment_integral) finds it up to rounding), summed from
    /// the lower cell index so that a move and its reverse cost the same to the last bit.
    pub fn neighbourhood_moves(
        &self,
        k: usize,
        neighbourhood: Neighbourhood,
        mut f: impl FnMut(usize, f64, f64),
    ) {
        self.grid_moves(k, &mut f);
        let moves = long_moves(neighbourhood);
        if moves.is_empty() {
            return;
        }
        let w = self.width() as i64;
        let (x, y) = (k as i64 % w, k as i64 / w);
        if !self.traversable(x, y) {
            return;
        }
        let res = self.resolution();
        let h = self.height() as i64;
        // Away from the map's edge (3 cells, the longest reach) every cell a move meets is
        // in the map: read the cells straight from the row-major array (row 0 the top, so a
        // step up is a row back).
        let cells = self.cells();
        let interior = x >= 3 && y >= 3 && x + 3 < w && y + 3 < h;
        let index = |cx: i64, cy: i64| ((h - 1 - cy) * w + cx) as usize;
        let cost_of = |cx: i64, cy: i64| -> Option<u8> {
            if interior {
                Some(cells[index(cx, cy)])
            } else {
                self.cost(cx, cy)
            }
        };
        for mv in moves {
            if !mv
                .touched
                .iter()
                .all(|&(tx, ty)| cost_of(x + tx, y + ty).is_some_and(|c| c < INSCRIBED))
            {
                continue;
            }
            let (nx, ny) = (x + mv.dx, y + mv.dy);
            let m = (ny * w + nx) as usize;
            let (from, along) = if k < m {
                ((x, y), mv)
            } else {
                ((nx, ny), &moves[mv.reverse])
            };
            let sum: f64 = along
                .pieces
                .iter()
                .map(|&(px, py, share)| {
                    share * cost_of(from.0 + px, from.1 + py).map_or(0.0, f64::from)
                })
                .sum();
            let length = mv.length * res;
            f(m, length, sum * length);
        }
    }

    /// Whether cell `(x, y)` (bottom-up) is in the map with a cost below [`INSCRIBED`].
    fn traversable(&self, x: i64, y: i64) -> bool {
        self.cost(x, y).is_some_and(|c| c < INSCRIBED)
    }
}

/// Whether the closed segment `ab` meets the closed unit square with lower-left corner
/// `(sx, sy)`: their bounding boxes overlap and the square's corners do not all lie strictly
/// on one side of the segment's line.
fn segment_meets_square(a: Point, b: Point, sx: f64, sy: f64) -> bool {
    if a.x.max(b.x) < sx || a.x.min(b.x) > sx + 1.0 || a.y.max(b.y) < sy || a.y.min(b.y) > sy + 1.0
    {
        return false;
    }
    let d = b - a;
    let side = |px: f64, py: f64| d.x * (py - a.y) - d.y * (px - a.x);
    let s = [
        side(sx, sy),
        side(sx + 1.0, sy),
        side(sx, sy + 1.0),
        side(sx + 1.0, sy + 1.0),
    ];
    let lo = s.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = s.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    lo <= 0.0 && hi >= 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cost map from rows, top row first.
    fn costs(rows: &[&[u8]]) -> CostMap {
        let (w, h) = (rows[0].len(), rows.len());
        let cells: Vec<u8> = rows.iter().flat_map(|r| r.iter().copied()).collect();
        CostMap::new(w, h, cells, 1.0, [0.0, 0.0]).unwrap()
    }

    fn moves(map: &CostMap, k: usize, nb: Neighbourhood) -> Vec<(usize, f64, f64)> {
        let mut out = Vec::new();
        map.neighbourhood_moves(k, nb, |m, l, c| out.push((m, l, c)));
        out.sort_by_key(|m| m.0);
        out
    }

    #[test]
    fn the_offsets_are_the_primitive_ones() {
        for nb in [
            Neighbourhood::Eight,
            Neighbourhood::Sixteen,
            Neighbourhood::ThirtyTwo,
        ] {
            let offsets = nb.offsets();
            assert_eq!(offsets.len(), nb.moves(), "{nb}");
            assert!(offsets.contains(&(1, 1)) && !offsets.contains(&(0, 0)));
            assert_eq!(offsets.contains(&(-1, 2)), nb != Neighbourhood::Eight);
            assert_eq!(offsets.contains(&(3, -2)), nb == Neighbourhood::ThirtyTwo);
            assert!(!offsets.contains(&(2, 2)) && !offsets.contains(&(0, 2)));
        }
        assert_eq!("16".parse::<Neighbourhood>(), Ok(Neighbourhood::Sixteen));
        for nb in [
            Neighbourhood::Eight,
            Neighbourhood::Sixteen,
            Neighbourhood::ThirtyTwo,
        ] {
            assert_eq!(nb.to_string().parse::<Neighbourhood>(), Ok(nb));
        }
        assert!("12"
            .parse::<Neighbourhood>()
            .unwrap_err()
            .contains("8, 16 or 32"));
    }

    /// In open space every move is there, with its length and the exact integral by hand.
    #[test]
    fn open_space_has_every_move_with_hand_computed_costs() {
        // 7 x 7, cost 10 everywhere but the centre cell's right neighbour column (x = 4):
        // cost 50.
        let row: &[u8] = &[10, 10, 10, 10, 50, 10, 10];
        let map = costs(&[row; 7]);
        let centre = 3 * 7 + 3;
        let out = moves(&map, centre, Neighbourhood::ThirtyTwo);
        assert_eq!(out.len(), 32);
        // The knight move (+2, +1): length √5; x runs from 3.5 to 5.5, a quarter of the
        // segment's x-extent in each of cells x = 3 (cost 10) and x = 5 (10), half in
        // x = 4 (50).
        let m = 4 * 7 + 5;
        let (_, len, cost) = out.iter().copied().find(|o| o.0 == m).unwrap();
        assert!((len - 5f64.sqrt()).abs() < 1e-15);
        assert!((cost - 5f64.sqrt() * (0.25 * 10.0 + 0.5 * 50.0 + 0.25 * 10.0)).abs() < 1e-12);
        // The nearest 8 keep grid_moves' closed form.
        let mut eight = Vec::new();
        map.grid_moves(centre, |m, l, c| eight.push((m, l, c)));
        for e in eight {
            assert!(out.contains(&e));
        }
    }

    /// The bottom-up cells reached from cell (0, 0) of a 5 x 5 map of cost 0 with the
    /// bottom-up cells `lethal` at 254.
    fn reached_from_origin(lethal: &[(usize, usize)]) -> Vec<(usize, usize)> {
        let mut rows = vec![vec![0u8; 5]; 5];
        for &(x, y) in lethal {
            rows[4 - y][x] = 254;
        }
        let rows: Vec<&[u8]> = rows.iter().map(|r| r.as_slice()).collect();
        let map = costs(&rows);
        moves(&map, 0, Neighbourhood::ThirtyTwo)
            .into_iter()
            .map(|m| (m.0 % 5, m.0 / 5))
            .collect()
    }

    /// An inscribed cell (253) blocks as a lethal one does; 252 does not.
    #[test]
    fn inscribed_cells_block_and_graded_ones_do_not() {
        let mut cells = vec![0u8; 25];
        cells[3 * 5 + 1] = 253; // bottom-up (1, 1)
        let map = CostMap::new(5, 5, cells.clone(), 1.0, [0.0, 0.0]).unwrap();
        assert_eq!(moves(&map, 0, Neighbourhood::Sixteen).len(), 2);
        cells[3 * 5 + 1] = 252;
        let map = CostMap::new(5, 5, cells, 1.0, [0.0, 0.0]).unwrap();
        // (1, 0), (0, 1), (1, 1), (2, 1), (1, 2).
        assert_eq!(moves(&map, 0, Neighbourhood::Sixteen).len(), 5);
    }

    /// A move may not touch a lethal cell, not even at a corner: (0.5, 0.5) -> (3.5, 1.5)
    /// passes the grid vertex (2, 1), a corner of cells (1, 1) and (2, 0); (1, 3) passes
    /// (1, 2), a corner of (1, 1). With (1, 1) lethal every move but the two straight ones
    /// meets it.
    #[test]
    fn a_move_touching_a_lethal_corner_is_left_out() {
        assert_eq!(reached_from_origin(&[(1, 1)]), vec![(1, 0), (0, 1)]);
        let beside = reached_from_origin(&[(2, 0)]);
        assert!(
            !beside.contains(&(3, 1)),
            "touches (2, 0) at its corner (2, 1)"
        );
        // At x = 2 these are at y = 1.25 and 1.5, above the cell.
        assert!(beside.contains(&(2, 1)) && beside.contains(&(3, 2)));
        // Of the 9 moves into the map's first quadrant only (3, 1) is left out.
        assert_eq!(beside.len(), 8, "{beside:?}");
    }

    /// Every long move's cost is the cost map's own segment integral (to rounding), the
    /// same both ways, on a map of random costs with some lethal cells; its allowed moves
    /// are those whose every touched cell (found by a fine walk along the segment and the
    /// squares' corners) is traversable.
    #[test]
    fn long_moves_agree_with_the_segment_integral_and_a_fine_walk() {
        let (w, h) = (9usize, 8usize);
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let cells: Vec<u8> = (0..w * h)
            .map(|_| match next() % 10 {
                0 => 254,
                r => (r * 25) as u8,
            })
            .collect();
        let map = CostMap::new(w, h, cells, 0.5, [1.0, -2.0]).unwrap();
        let ok = |x: i64, y: i64| map.cost(x, y).is_some_and(|c| c < INSCRIBED);
        let mut long = 0;
        for k in 0..w * h {
            let (x, y) = ((k % w) as i64, (k / w) as i64);
            let found = moves(&map, k, Neighbourhood::ThirtyTwo);
            for (dx, dy) in Neighbourhood::ThirtyTwo.offsets() {
                let (nx, ny) = (x + dx, y + dy);
                let m = ny * w as i64 + nx;
                let inside = nx >= 0 && ny >= 0 && nx < w as i64 && ny < h as i64;
                // Touched cells by brute force: points every 1/240 cell along the
                // segment, and its exact passes through grid vertices (both coordinates
                // integers at once) touching all four cells there.
                let allowed = inside && ok(x, y) && {
                    let steps = 240 * (dx.abs() + dy.abs());
                    (0..=steps).all(|i| {
                        let t = i as f64 / steps as f64;
                        let (u, v) = (
                            x as f64 + 0.5 + t * dx as f64,
                            y as f64 + 0.5 + t * dy as f64,
                        );
                        let (fu, fv) = (u.floor() as i64, v.floor() as i64);
                        let xs: &[i64] = if u == u.floor() { &[fu - 1, fu] } else { &[fu] };
                        let ys: &[i64] = if v == v.floor() { &[fv - 1, fv] } else { &[fv] };
                        xs.iter().all(|&cx| ys.iter().all(|&cy| ok(cx, cy)))
                    })
                };
                let got = found.iter().find(|o| o.0 as i64 == m && inside);
                assert_eq!(got.is_some(), allowed, "move ({dx}, {dy}) from ({x}, {y})");
                let Some(&(_, len, cost)) = got else { continue };
                let (a, b) = (map.grid_centre(k), map.grid_centre(m as usize));
                assert!((len - (b - a).norm()).abs() < 1e-12);
                let exact = map.segment_integral(a, b);
                assert!(
                    (cost - exact).abs() <= 1e-12 * (1.0 + exact),
                    "({dx}, {dy}) from ({x}, {y}): {cost} vs {exact}"
                );
                let back = moves(&map, m as usize, Neighbourhood::ThirtyTwo);
                let rev = back.iter().find(|o| o.0 == k).expect("the reverse move");
                assert_eq!(rev.2.to_bits(), cost.to_bits());
                long += usize::from(dx.abs() > 1 || dy.abs() > 1);
            }
        }
        assert!(long > 300, "only {long} long moves compared");
    }

    #[test]
    fn square_test_against_hand_cases() {
        let (a, b) = (Point::new(0.5, 0.5), Point::new(2.5, 1.5));
        assert!(segment_meets_square(a, b, 1.0, 0.0)); // passes through (1.5, 1.0): edge
        assert!(segment_meets_square(a, b, 1.0, 1.0)); // the same point, from above
        assert!(!segment_meets_square(a, b, 0.0, 1.0)); // at x = 1 the segment is at y = 0.75
        assert!(!segment_meets_square(a, b, 2.0, 0.0)); // at x = 2 it is at y = 1.25
        assert!(segment_meets_square(a, b, 2.0, 1.0));
        // Squares the segment's line crosses beyond either end, on each side: the
        // segment itself stops short of them.
        assert!(!segment_meets_square(a, b, 3.0, 1.0)); // the line at x = 3: y = 1.75
        assert!(!segment_meets_square(a, b, -1.0, 0.0)); // at x = 0: y = 0.25
        let (a, b) = (Point::new(0.5, 0.5), Point::new(1.5, 2.5));
        assert!(!segment_meets_square(a, b, 1.0, 3.0)); // at y = 3: x = 1.75
        assert!(!segment_meets_square(a, b, 0.0, -1.0)); // at y = 0: x = 0.25
        assert!(segment_meets_square(a, b, 1.0, 2.0));
        // Closed sets: a segment that ends on a square's corner meets it.
        let (o, p) = (Point::new(0.0, 0.0), Point::new(1.0, 1.0));
        assert!(segment_meets_square(o, p, 1.0, 1.0));
        assert!(segment_meets_square(o, p, -1.0, -1.0));
    }
}
