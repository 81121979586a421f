//! Maps written by hand for the planner's unit tests, each with a known answer.

use imoabc_geometry::{ObstacleMap, Point};

/// An S-shaped corridor 4 cells wide (half-width 2) on a 40 × 26 map at resolution 1: a
/// lower band (y ∈ [4, 8), x < 30), a riser (x ∈ [26, 30), y ∈ [4, 22)) and an upper
/// band (y ∈ [18, 22), x ≥ 26). Start (1, 6) and goal (39, 20) lie on the bands' middle
/// lines, 2 from the walls.
pub(crate) fn s_bend_map() -> ObstacleMap {
    let (w, h) = (40usize, 26usize);
    let free = |x: usize, y: usize| {
        ((4..8).contains(&y) && x < 30)
            || ((26..30).contains(&x) && (4..22).contains(&y))
            || ((18..22).contains(&y) && x >= 26)
    };
    // Row 0 is the top row: cell (x, row) covers y in [h - 1 - row, h - row].
    let mask: Vec<bool> = (0..w * h).map(|i| !free(i % w, h - 1 - i / w)).collect();
    ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]).unwrap()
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
