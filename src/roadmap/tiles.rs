//! The corners of a raster map bucketed into square tiles, visited in rings round a point.

use super::inflate::{enters, Corner, Vec2};
use super::raster::Raster;
use imoabc_geometry::Point;

/// Side of the square tiles, in cells, that [`CornerTiles`] buckets corners into.
pub(super) const TILE: f64 = 16.0;

/// What a scan needs of one corner, stored with its tile so that a tile's corners lie
/// side by side in memory.
#[derive(Clone, Copy, Debug)]
pub(super) struct TileCorner {
    /// The corner's point, world coordinates.
    pub(super) p: Point,
    /// The point in cell units ([`Raster::cell`]).
    pub(super) cell: (f64, f64),
    /// The outward unit normals of the corner's two edges (see [`Corner::normals`]).
    n0: Vec2,
    n1: Vec2,
    /// The grid vertex that is the corner, if it is one ([`Raster::lattice`]).
    pub(super) lattice: Option<(i64, i64)>,
    /// The corner's index.
    pub(super) j: u32,
}

impl TileCorner {
    /// Corner `j`, at cell-unit point `cell` and grid vertex `lattice`.
    pub(super) fn new(
        j: u32,
        corner: &Corner,
        cell: (f64, f64),
        lattice: Option<(i64, i64)>,
    ) -> Self {
        let (n0, n1) = corner.normals();
        TileCorner {
            p: corner.p,
            cell,
            lattice,
            n0,
            n1,
            j,
        }
    }

    /// [`Corner::enters`] of this corner.
    #[inline]
    pub(super) fn enters(&self, d: Vec2) -> bool {
        enters(self.n0, self.n1, d)
    }
}

/// The corners of a raster map bucketed into square tiles of [`TILE`] cells (cell units
/// from the grid's bottom-left), each tile's corners by increasing index, all tiles in one
/// array.
pub(super) struct CornerTiles {
    pub(super) tw: usize,
    pub(super) th: usize,
    /// Per tile (row-major, then one more): where its corners start in `corners`.
    starts: Vec<u32>,
    corners: Vec<TileCorner>,
}

impl CornerTiles {
    /// The tiles of `corners` (at most `u32::MAX` of them; `None` beyond).
    pub(super) fn new(raster: &Raster<'_>, corners: &[Corner]) -> Option<Self> {
        let tw = ((raster.width as f64 / TILE).ceil() as usize).max(1);
        let th = ((raster.height as f64 / TILE).ceil() as usize).max(1);
        let n = u32::try_from(corners.len()).ok()?;
        let mut tiles = Self {
            tw,
            th,
            starts: vec![0; tw * th + 1],
            corners: Vec::with_capacity(n as usize),
        };
        let tile: Vec<usize> = corners
            .iter()
            .map(|c| {
                let (u, v) = raster.cell(c.p);
                let (tx, ty) = tiles.tile_of(u, v);
                ty as usize * tw + tx as usize
            })
            .collect();
        for &t in &tile {
            tiles.starts[t + 1] += 1;
        }
        for t in 0..tw * th {
            tiles.starts[t + 1] += tiles.starts[t];
        }
        let mut next: Vec<u32> = tiles.starts[..tw * th].to_vec();
        let mut slots: Vec<Option<TileCorner>> = vec![None; n as usize];
        for (j, (c, &t)) in corners.iter().zip(&tile).enumerate() {
            slots[next[t] as usize] = {
                let (cell, lattice) = (raster.cell(c.p), raster.lattice(c.p));
                Some(TileCorner::new(j as u32, c, cell, lattice))
            };
            next[t] += 1;
        }
        tiles.corners = slots.into_iter().flatten().collect();
        Some(tiles)
    }

    /// The tile holding cell-unit point `(u, v)`, clamped to the grid.
    pub(super) fn tile_of(&self, u: f64, v: f64) -> (i64, i64) {
        let clamp = |x: f64, n: usize| ((x / TILE).floor().max(0.0) as i64).min(n as i64 - 1);
        (clamp(u, self.tw), clamp(v, self.th))
    }

    /// The corners of tile `(tx, ty)`, by increasing index; `None` outside the grid.
    pub(super) fn list(&self, tx: i64, ty: i64) -> Option<&[TileCorner]> {
        if tx < 0 || ty < 0 || tx >= self.tw as i64 || ty >= self.th as i64 {
            return None;
        }
        let t = ty as usize * self.tw + tx as usize;
        Some(&self.corners[self.starts[t] as usize..self.starts[t + 1] as usize])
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
