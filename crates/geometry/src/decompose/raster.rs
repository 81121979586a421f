//! Rasters: maximal horizontal runs of obstacle cells, merged vertically while identical,
//! give axis-aligned rectangles; the seams are the horizontal lines between two stacked
//! rectangles where both sides are obstacle.

use crate::grid::OccupancyGrid;

/// An axis-aligned rectangle of grid cells `[x0, x1) × [y0, y1)`, bottom-up cell units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct CellRect {
    pub x0: i64,
    pub x1: i64,
    pub y0: i64,
    pub y1: i64,
}

/// Decomposes a grid's obstacles into maximal-run rectangles; also returns the seams as
/// open horizontal segments `(y, x0, x1)` in grid units.
pub(crate) fn raster_rects(g: &OccupancyGrid) -> (Vec<CellRect>, Vec<(i64, i64, i64)>) {
    let (w, h) = (g.width() as i64, g.height() as i64);
    let mut rects = Vec::new();
    let mut seams = Vec::new();
    // Active rectangles: (x0, x1, y0), sorted by x0.
    let mut active: Vec<(i64, i64, i64)> = Vec::new();
    let mut next: Vec<(i64, i64, i64)> = Vec::new();
    let mut runs: Vec<(i64, i64)> = Vec::new();
    let mut close = |x0: i64, x1: i64, y0: i64, y1: i64, rects: &mut Vec<CellRect>| {
        rects.push(CellRect { x0, x1, y0, y1 });
        if y1 < h {
            // Seams on the top line: columns where the row above is obstacle too.
            obstacle_runs(g, y1, x0, x1, |s, e| seams.push((y1, s, e)));
        }
    };
    for cy in 0..=h {
        runs.clear();
        if cy < h {
            obstacle_runs(g, cy, 0, w, |s, e| runs.push((s, e)));
        }
        next.clear();
        let (mut i, mut j) = (0, 0);
        while i < active.len() || j < runs.len() {
            if i < active.len() && j < runs.len() {
                let (a0, a1, ay) = active[i];
                let (r0, r1) = runs[j];
                if (a0, a1) == (r0, r1) {
                    next.push((a0, a1, ay));
                    i += 1;
                    j += 1;
                } else if a0 < r0 || (a0 == r0 && a1 < r1) {
                    close(a0, a1, ay, cy, &mut rects);
                    i += 1;
                } else {
                    next.push((r0, r1, cy));
                    j += 1;
                }
            } else if i < active.len() {
                let (a0, a1, ay) = active[i];
                close(a0, a1, ay, cy, &mut rects);
                i += 1;
            } else {
                let (r0, r1) = runs[j];
                next.push((r0, r1, cy));
                j += 1;
            }
        }
        std::mem::swap(&mut active, &mut next);
    }
    (rects, seams)
}

/// Hands `run` the maximal runs `[s, e)` of obstacle cells of row `y` within the columns
/// `x0..x1`, left to right.
fn obstacle_runs(g: &OccupancyGrid, y: i64, x0: i64, x1: i64, mut run: impl FnMut(i64, i64)) {
    let mut c = x0;
    while c < x1 {
        if g.occ(c, y) {
            let s = c;
            while c < x1 && g.occ(c, y) {
                c += 1;
            }
            run(s, c);
        } else {
            c += 1;
        }
    }
}
