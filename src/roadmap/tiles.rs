//! The corners of a raster map bucketed into square tiles, visited in rings round a point.

use imoabc_geometry::Point;

use super::raster::Raster;

/// Side of the square tiles, in cells, that [`CornerTiles`] buckets corners into.
pub(super) const TILE: f64 = 16.0;

/// The corners of a raster map bucketed into square tiles of [`TILE`] cells (cell units
/// from the grid's bottom-left), each tile's list by increasing index.
pub(super) struct CornerTiles {
    pub(super) tw: usize,
    pub(super) th: usize,
    lists: Vec<Vec<usize>>,
}

impl CornerTiles {
    pub(super) fn new(raster: &Raster<'_>, points: &[Point]) -> Self {
        let tw = ((raster.width as f64 / TILE).ceil() as usize).max(1);
        let th = ((raster.height as f64 / TILE).ceil() as usize).max(1);
        let mut tiles = Self {
            tw,
            th,
            lists: vec![Vec::new(); tw * th],
        };
        for (j, &p) in points.iter().enumerate() {
            let (u, v) = raster.cell(p);
            let (tx, ty) = tiles.tile_of(u, v);
            tiles.lists[ty as usize * tw + tx as usize].push(j);
        }
        tiles
    }

    /// The tile holding cell-unit point `(u, v)`, clamped to the grid.
    pub(super) fn tile_of(&self, u: f64, v: f64) -> (i64, i64) {
        let clamp = |x: f64, n: usize| ((x / TILE).floor().max(0.0) as i64).min(n as i64 - 1);
        (clamp(u, self.tw), clamp(v, self.th))
    }

    pub(super) fn list(&self, tx: i64, ty: i64) -> Option<&[usize]> {
        if tx < 0 || ty < 0 || tx >= self.tw as i64 || ty >= self.th as i64 {
            return None;
        }
        Some(&self.lists[ty as usize * self.tw + tx as usize])
    }
}

/// The tiles at Chebyshev distance `ring` from `(cx, cy)`, each once.
pub(super) fn ring_tiles(cx: i64, cy: i64, ring: i64) -> impl Iterator<Item = (i64, i64)> {
    let side = (-ring..=ring).flat_map(move |d| {
        let edges = [(cx + d, cy - ring), (cx + d, cy + ring)];
        let n = if ring == 0 { 1 } else { 2 };
        edges.into_iter().take(n)
    });
    let rest = (-ring + 1..ring).flat_map(move |d| [(cx - ring, cy + d), (cx + ring, cy + d)]);
    side.chain(rest)
}
