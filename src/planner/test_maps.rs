//! Maps written by hand for the planner's unit tests, each with a known answer.

use imoabc_geometry::{ObstacleMap, Point};

/// A `w × h` map at `resolution` from `origin` whose cell `(x, y)` is an obstacle where
/// `blocked(x, y)`, with `y` counted up from the bottom row (the mask's row 0 is the top
/// row: cell (x, row) covers y in [h − 1 − row, h − row]).
pub(crate) fn map_where(
    w: usize,
    h: usize,
    resolution: f64,
    origin: [f64; 2],
    blocked: impl Fn(usize, usize) -> bool,
) -> ObstacleMap {
    let mask: Vec<bool> = (0..w * h).map(|i| blocked(i % w, h - 1 - i / w)).collect();
    ObstacleMap::from_mask(w, h, &mask, resolution, origin).unwrap()
}

/// A 20 × 20 map with a bar of obstacle across x ∈ [0, 10), y ∈ [8, 12): a route from
/// below it to above it must pass its right end.
pub(crate) fn bar_map() -> ObstacleMap {
    map_where(20, 20, 1.0, [0.0, 0.0], |x, y| {
        (8..12).contains(&y) && x < 10
    })
}

/// A 30 × 20 map with a wall at column 10 and a door in rows 8..13 (5 cells, bottom-up),
/// at resolution 0.5 from (1, −2).
pub(crate) fn door_map(door: bool) -> ObstacleMap {
    map_where(30, 20, 0.5, [1.0, -2.0], |x, y| {
        x == 10 && !(door && (8..13).contains(&y))
    })
}

/// The planner tests' fixed random numbers: a 64-bit linear congruential generator
/// (Knuth's MMIX constants), its high bits reduced modulo the range.
pub(crate) struct Lcg(pub u64);

impl Lcg {
    /// The next number in `0..n`.
    pub(crate) fn below(&mut self, n: u64) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 33) % n
    }
}

/// A 30 × 20 map at resolution 0.5 from (1, −2) with a quarter of its cells blocked at
/// random (a fixed generator).
pub(crate) fn random_map() -> ObstacleMap {
    random_map_of(0x2545_f491_4f6c_dd1d, 4, 1)
}

/// A 30 × 20 map at resolution 0.5 from (1, −2) with about `blocked / out_of` of its
/// cells blocked, drawn from `seed`.
pub(crate) fn random_map_of(seed: u64, out_of: u64, blocked: u64) -> ObstacleMap {
    let mut rng = Lcg(seed);
    let mask: Vec<bool> = (0..600).map(|_| rng.below(out_of) < blocked).collect();
    ObstacleMap::from_mask(30, 20, &mask, 0.5, [1.0, -2.0]).unwrap()
}

/// An S-shaped corridor 4 cells wide (half-width 2) on a 40 × 26 map at resolution 1: a
/// lower band (y ∈ [4, 8), x < 30), a riser (x ∈ [26, 30), y ∈ [4, 22)) and an upper
/// band (y ∈ [18, 22), x ≥ 26). Start (1, 6) and goal (39, 20) lie on the bands' middle
/// lines, 2 from the walls.
pub(crate) fn s_bend_map() -> ObstacleMap {
    map_where(40, 26, 1.0, [0.0, 0.0], |x, y| {
        !(((4..8).contains(&y) && x < 30)
            || ((26..30).contains(&x) && (4..22).contains(&y))
            || ((18..22).contains(&y) && x >= 26))
    })
}

/// The start and goal of [`s_bend_map`].
pub(crate) fn s_bend_ends() -> (Point, Point) {
    (Point::new(1.0, 6.0), Point::new(39.0, 20.0))
}

/// The S-bend's route through its two inner corners, (26, 8) and (30, 18): the shortest
/// route, of clearance 0.
pub(crate) fn s_bend_touching() -> [Point; 4] {
    let (start, goal) = s_bend_ends();
    [start, Point::new(26.0, 8.0), Point::new(30.0, 18.0), goal]
}

/// A perfect maze (one route between any two cells, no loops) of `cells_w × cells_h`
/// cells with corridors 1 wide and walls 1 thick, on a `(2 cells_w + 1) × (2 cells_h + 1)`
/// map at resolution 1, carved by a depth-first search whose choices come from `seed`.
/// Cell `(i, j)` is the free square `[2i + 1, 2i + 2] × [2j + 1, 2j + 2]`; the corridors'
/// half-width, 0.5, is the largest clearance of any route.
pub(crate) fn perfect_maze(cells_w: usize, cells_h: usize, seed: u64) -> ObstacleMap {
    let (w, h) = (2 * cells_w + 1, 2 * cells_h + 1);
    // free[y * w + x], y upwards.
    let mut free = vec![false; w * h];
    let mut rng = Lcg(seed);
    let mut next = |n: usize| rng.below(n as u64) as usize;
    let mut seen = vec![false; cells_w * cells_h];
    let mut stack = vec![(0usize, 0usize)];
    seen[0] = true;
    free[w + 1] = true;
    while let Some(&(i, j)) = stack.last() {
        let options: Vec<(usize, usize)> = [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)]
            .iter()
            .map(|&(di, dj)| (i as i64 + di, j as i64 + dj))
            .filter(|&(a, b)| a >= 0 && b >= 0 && a < cells_w as i64 && b < cells_h as i64)
            .map(|(a, b)| (a as usize, b as usize))
            .filter(|&(a, b)| !seen[b * cells_w + a])
            .collect();
        if options.is_empty() {
            stack.pop();
            continue;
        }
        let (a, b) = options[next(options.len())];
        seen[b * cells_w + a] = true;
        free[(2 * b + 1) * w + 2 * a + 1] = true;
        // The wall cell between the two cells.
        free[(j + b + 1) * w + i + a + 1] = true;
        stack.push((a, b));
    }
    // Row 0 is the top row.
    let mask: Vec<bool> = (0..w * h)
        .map(|k| !free[(h - 1 - k / w) * w + k % w])
        .collect();
    ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
}
