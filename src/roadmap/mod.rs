//! Roadmaps over a map's obstacles, shared by the exact reference front
//! ([`crate::reference`]) and the planner.
//!
//! [`VisibilityGraph`] holds the convex corners of the obstacle polygons and, computed on
//! first use per corner and then cached, the corners each one sees: the classic reduced
//! visibility graph (Lozano-Pérez & Wesley 1979) of the zero-clearance problem, which also
//! bounds the tangent graphs of every clearance `c > 0` (see [`VisibilityGraph::visible_from`]).
//!
//! The parts: the obstacles' convex corners and the geometry of circles round them
//! (`inflate`); on raster maps, the pixels in cell units (`raster`), the corners in tiles
//! (`tiles`) and the obstacle blocks seen from a point (`blockers`), which let a scan skip
//! corners certainly hidden; and the shortest route at a clearance `c` over the tangent
//! graph (`tangent_graph`), which [`VisibilityGraph::shortest_path`] runs at `c = 0` and
//! the reference front at every level. Nothing here depends on the reference front.
//!
//! ```
//! use imoabc::geometry::{ObstacleMap, Point};
//! use imoabc::roadmap::VisibilityGraph;
//! // 20 x 20 map, one 4 x 4 block in the middle.
//! let mask: Vec<bool> = (0..400).map(|i| (8..12).contains(&(i % 20)) && (8..12).contains(&(i / 20))).collect();
//! let map = ObstacleMap::from_mask(20, 20, &mask, 1.0, [0.0, 0.0]).unwrap();
//! let graph = VisibilityGraph::new(&map);
//! assert_eq!(graph.corners().len(), 4);
//! let route = graph.shortest_path(Point::new(0.0, 0.0), Point::new(20.0, 20.0)).unwrap();
//! assert_eq!(route.len(), 3); // round one corner of the block
//! ```

mod blockers;
mod grid_bound;
pub(crate) mod hint;
pub(crate) mod inflate;
mod lattice;
mod raster;
pub(crate) mod tangent_graph;
mod tiles;
mod witness;

use std::borrow::Cow;
use std::sync::OnceLock;

use imoabc_geometry::{ObstacleMap, Point};

use blockers::{box_outside_wedge, Blockers};
use inflate::{Corner, Obstacles, Vec2};
use raster::Raster;
pub(crate) use raster::{segment_box_dist2, NearPixels};
use tiles::{ring_tiles, CornerTiles, TileCorner, TILE};

/// The relative tolerance of [`inside_tolerance`].
const INSIDE_TOLERANCE: f64 = 1e-12;

/// The reduced visibility graph of a map's obstacles: convex corners, and for each corner
/// the corners it sees (c = 0).
///
/// Building it is cheap (the corners only); each corner's visible list is computed on first
/// use (`O(n)` segment tests, most rejected by cheap arithmetic and, on raster maps, a walk
/// over the pixels) and cached in a [`OnceLock`], so one graph serves every clearance level
/// and every start–goal query on the map, from any number of threads. The lists are a pure
/// function of the map: which thread computed what first never changes them.
pub struct VisibilityGraph<'m> {
    map: &'m ObstacleMap,
    obstacles: Obstacles,
    points: Vec<Point>,
    raster: Option<Raster<'m>>,
    /// The corners bucketed by tile, on raster maps (see [`CornerTiles`]).
    tiles: Option<CornerTiles>,
    visible: Vec<OnceLock<Box<[u32]>>>,
    near: Vec<OnceLock<NearPixels>>,
}

impl<'m> VisibilityGraph<'m> {
    /// The graph of `map`'s obstacles: the convex corners of all polygon rings (exteriors
    /// and holes; a pinch point, where an outline touches itself, gives a corner per pass).
    /// No visibility is computed yet.
    pub fn new(map: &'m ObstacleMap) -> Self {
        let obstacles = Obstacles::new(map);
        let points: Vec<Point> = obstacles.corners.iter().map(|c| c.p).collect();
        let visible = (0..points.len()).map(|_| OnceLock::new()).collect();
        let near = (0..points.len()).map(|_| OnceLock::new()).collect();
        let raster = map
            .occupancy()
            .map(Raster::new)
            .filter(|r| r.trusted(map, INSIDE_TOLERANCE));
        let tiles = raster
            .as_ref()
            .and_then(|r| CornerTiles::new(r, &obstacles.corners));
        VisibilityGraph {
            map,
            obstacles,
            points,
            raster,
            tiles,
            visible,
            near,
        }
    }

    /// The map the graph was built on.
    pub fn map(&self) -> &'m ObstacleMap {
        self.map
    }

    /// The convex corners, world coordinates; a corner's index is its position here.
    pub fn corners(&self) -> &[Point] {
        &self.points
    }

    /// The corners with their normal cones and rings (for the tangent searches).
    pub(crate) fn obstacles(&self) -> &Obstacles {
        &self.obstacles
    }

    /// The corners `j` that corner `corner` sees, by increasing index: every `j` whose
    /// point differs from `corner`'s and whose segment to it does not enter the obstacles'
    /// interior, i.e. has zero inside length by the geometry crate. Exactly: `j` is listed
    /// when, for the segment `ab` from the lower index to the higher,
    /// `!map.segment_collides(a, b)` or `map.segment_inside_length(a, b) <= 10⁻¹²·(|ab| +
    /// |a|∞ + |b|∞)` (the crate's inside length of a segment that merely touches a corner
    /// can come out a few ulps above zero when coordinates are not exact binary fractions,
    /// e.g. on a 0.05 m grid). So every pair with zero inside length is listed, and every
    /// pair listed has zero inside length up to rounding. Running along an edge and
    /// touching corners is allowed; so is passing a pinch point (such a segment collides at
    /// `c = 0`, where the searches reject it; a tangent beside it may be feasible for
    /// `c > 0`). No bitangent filter is applied. The relation is symmetric. An index out of
    /// range gets an empty list.
    ///
    /// # Why these are the only targets at every clearance level
    /// Let the common tangent `T` of the circles of radius `c > 0` round corners `P_i` and
    /// `P_j` have clearance at least `c`. Write the points of `P_iP_j` as
    /// `P(λ) = P_i + λ(P_j − P_i)`, `λ ∈ [0, 1]`, and those of `T` as `T(λ)`, from the
    /// tangent point on `P_i`'s circle to the one on `P_j`'s. For an outer tangent
    /// `T(λ) = P(λ) + c·u` (one unit normal `u`), for an inner tangent
    /// `T(λ) = P(λ) + c·(1 − 2λ)·u`, and for a tangent from a point (start or goal) to a
    /// circle `T(λ) = P(λ) + λc·u`: in every case each point of `P_iP_j` is within `c` of
    /// `T`. A point `q` of an obstacle's open interior, on the other hand, is more than `c`
    /// from `T`: some disc `B(q, ε)` lies in the obstacle, and if `q` were within `c` of a
    /// point `t` of `T`, the obstacle point `q + (ε/2)·(t − q)/|t − q|` would be closer
    /// than `c` to `T`. So `P_iP_j` meets no interior point and has zero inside length.
    ///
    /// The searches use circles a hair bigger than the clearance they test
    /// (`r = c·(1 + 10⁻⁹) + 10⁻⁹`): the same argument then shows that `P_iP_j` can only
    /// enter the obstacles at points less than `r − c` deep (every point `ρ` deep gives an
    /// obstacle point `ρ` closer to `T`). On a raster map a segment between grid vertices
    /// that enters the obstacles has points at least `res / (2·max(W, H))` deep (`W × H`
    /// cells of size `res`), far more than that hair.
    ///
    /// The indices are `u32`, which halves the lists' memory on 64-bit machines (the
    /// lists of a cluttered 1,024² map take hundreds of megabytes); a map has fewer than
    /// 2³² convex corners.
    pub fn visible_from(&self, corner: usize) -> &[u32] {
        match self.visible.get(corner) {
            Some(cell) => cell.get_or_init(|| self.compute_visible(corner)),
            None => &[],
        }
    }

    /// The corners that the point `p` sees, by increasing index: every corner `j` with
    /// `P_j ≠ p` whose segment from `p` does not enter the obstacles' interior (the test of
    /// [`visible_from`](Self::visible_from), on the segment from `p` to `P_j`). Computed
    /// afresh, `O(n)`; a non-finite `p` sees nothing.
    pub fn visible_from_point(&self, p: Point) -> Vec<u32> {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return Vec::new();
        }
        self.scan(p, None, None, |c, blockers| {
            let q = c.p;
            if q == p || c.enters(p - q) {
                return false;
            }
            if let (Some(r), Some(b)) = (self.raster.as_ref(), blockers) {
                if b.blocked_by_known(c.cell) || b.walk_blocked(r, c.cell) {
                    return false;
                }
            }
            self.exact_clear(p, q)
        })
    }

    /// The corners `c` for which `keep(c, blockers)` holds, by increasing index. On raster
    /// maps the corners are visited tile by tile in rings round `p`, and a tile that the
    /// blocks found so far hide from `p` ([`Blockers::hides_box`]) is skipped: each of its
    /// corners' segments from `p` certainly crosses an obstacle, so `keep` (which must
    /// reject such corners) would reject it. When `p` is the corner `wedge`, the
    /// directions that start into its obstacle ([`Corner::enters`]) are hidden from the
    /// start (`keep` must reject those corners too), and so are those certainly outside
    /// the wedge `within` ([`Blockers::hide_outside`]) when one is given, whose corners
    /// `keep` may list or not: a tile beyond one of its edges (ring 2 on), by the same
    /// margin, is skipped too. Elsewhere every corner is visited.
    fn scan(
        &self,
        p: Point,
        wedge: Option<&Corner>,
        within: Option<(Vec2, Vec2)>,
        mut keep: impl FnMut(&TileCorner, Option<&mut Blockers>) -> bool,
    ) -> Vec<u32> {
        let (Some(r), Some(tiles)) = (self.raster.as_ref(), self.tiles.as_ref()) else {
            let nan = (f64::NAN, f64::NAN);
            let corners = self.obstacles.corners.iter().enumerate();
            return corners
                .filter(|&(j, c)| keep(&TileCorner::new(j as u32, c, nan, None), None))
                .map(|(j, _)| j as u32)
                .collect();
        };
        let mut blockers = Blockers::new(r, p);
        if let Some(corner) = wedge {
            let (n0, n1) = corner.normals();
            blockers.hide_wedge(n0, n1);
        }
        if let Some((from, to)) = within {
            blockers.hide_outside(from, to);
        }
        let mut out = Vec::new();
        let (ou, ov) = blockers.o;
        let (cx, cy) = tiles.tile_of(ou, ov);
        let rings = tiles.tw.max(tiles.th) as i64;
        for ring in 0..=rings {
            // Every tile of this ring and beyond is at least (ring − 1) tiles away.
            let near = ((ring - 1).max(0) as f64) * TILE;
            if ring > 1 && blockers.hidden_everywhere_beyond() < near * near {
                break;
            }
            for (tx, ty) in ring_tiles(cx, cy, ring) {
                let Some(list) = tiles.list(tx, ty) else {
                    continue;
                };
                if list.is_empty() {
                    continue;
                }
                let (u0, v0) = (tx as f64 * TILE, ty as f64 * TILE);
                // A tile wholly outside the wedge (its four corners beyond one edge; the
                // cheaper test first), or hidden by the blocks found so far.
                let (du0, dv0, du1, dv1) = (u0 - ou, v0 - ov, u0 + TILE - ou, v0 + TILE - ov);
                let offsets =
                    [(du0, dv0), (du1, dv0), (du0, dv1), (du1, dv1)].map(|(x, y)| Vec2::new(x, y));
                if ring > 1
                    && (within.is_some_and(|w| box_outside_wedge(w, &offsets))
                        || blockers.hides_box((u0, v0), (u0 + TILE, v0 + TILE)))
                {
                    continue;
                }
                for c in list {
                    if !blockers.hides(c.cell) && keep(c, Some(&mut blockers)) {
                        out.push(c.j);
                    }
                }
            }
        }
        out.sort_unstable();
        out
    }

    /// Whether the segment `ab` has zero length inside the obstacles' interior (on raster
    /// maps, a pixel walk first rejects segments that certainly cross an obstacle pixel).
    pub(crate) fn segment_clear(&self, a: Point, b: Point) -> bool {
        if let Some(r) = &self.raster {
            if r.first_blocker(r.cell(a), r.cell(b)).is_some() {
                return false;
            }
        }
        self.exact_clear(a, b)
    }

    /// On raster maps, the first obstacle pixel (row-major index, rows from the bottom)
    /// whose open interior the segment `ab` certainly crosses (see
    /// [`Raster::first_blocker`]); `None` proves nothing.
    pub(crate) fn crossed_pixel(&self, a: Point, b: Point) -> Option<u32> {
        let r = self.raster.as_ref()?;
        let (x, y) = r.first_blocker(r.cell(a), r.cell(b))?;
        u32::try_from(y * r.width + x).ok()
    }

    /// Whether the segment `ab` certainly passes obstacle pixel `pixel` (an index of
    /// [`crossed_pixel`](Self::crossed_pixel)) closer than `c`: its squared distance to
    /// the pixel's closed box is below `c²·(1 − 10⁻⁹)`, so the geometry crate (whose pieces
    /// cover every obstacle pixel) finds the segment's clearance below `c` too.
    pub(crate) fn passes_pixel_within(&self, pixel: u32, a: Point, b: Point, c: f64) -> bool {
        let Some(r) = self.raster.as_ref() else {
            return false;
        };
        let (x, y) = (i64::from(pixel) % r.width, i64::from(pixel) / r.width);
        let (lo, hi) = r.grid.cell_box(x, y);
        segment_box_dist2(a, b, lo, hi) < c * c * (1.0 - 1e-9)
    }

    /// Whether the segment `ab` has zero length inside the obstacles' interior by the
    /// geometry crate, up to rounding: it does not collide, or its inside length is at most
    /// [`inside_tolerance`]. (The crate's inside length of a segment that only touches an
    /// obstacle can come out a few ulps above zero when the coordinates are not exact
    /// binary fractions, e.g. a 0.05 m resolution.)
    fn exact_clear(&self, a: Point, b: Point) -> bool {
        let map = self.map;
        !map.segment_collides(a, b) || map.segment_inside_length(a, b) <= inside_tolerance(a, b)
    }

    /// The corners that corner `i` sees in the directions of the wedge from `from`
    /// counter-clockwise to `to` (less than a half turn), by increasing index: every `j`
    /// of [`visible_from`](Self::visible_from)`(i)` whose direction from the corner lies
    /// in the wedge, and possibly other members of that list. The cached list when it was
    /// made; otherwise a scan of the wedge alone (which is not cached), far cheaper than
    /// the whole list where a search needs only the corners ahead of it.
    pub(crate) fn visible_within(&self, i: usize, from: Vec2, to: Vec2) -> Cow<'_, [u32]> {
        match self.visible.get(i) {
            Some(cell) => match cell.get() {
                Some(list) => Cow::Borrowed(list),
                None => Cow::Owned(self.scan_visible(i, Some((from, to)))),
            },
            None => Cow::Borrowed(&[]),
        }
    }

    /// The list of [`visible_from`](Self::visible_from)`(i)`.
    fn compute_visible(&self, i: usize) -> Box<[u32]> {
        self.scan_visible(i, None).into_boxed_slice()
    }

    /// The corners that corner `i` sees (see [`visible_from`](Self::visible_from)), of
    /// those visited by a scan limited to the wedge `within` when one is given (see
    /// [`scan`](Self::scan)). The tests before the geometry crate's only reject pairs
    /// whose segment certainly enters the obstacles, except two that decide exactly as it
    /// does: the partner's list, and between grid vertices of a raster map the integer walk
    /// ([`Raster::lattice_blocker`]: zero inside length is within the tolerance, a
    /// positive one far above it). So their order changes the cost, never the list: the
    /// cheap arithmetic on data at hand comes first.
    fn scan_visible(&self, i: usize, within: Option<(Vec2, Vec2)>) -> Vec<u32> {
        let pi = self.points[i];
        let ci = &self.obstacles.corners[i];
        let lattice = self.raster.as_ref().and_then(|r| r.lattice(pi));
        self.scan(pi, Some(ci), within, |c, blockers| {
            let (j, pj) = (c.j as usize, c.p);
            if j == i || pj == pi {
                return false;
            }
            // A segment that starts into the obstacle at either end.
            let d = pj - pi;
            if ci.enters(d) || c.enters(-d) {
                return false;
            }
            if let (Some(r), Some(b)) = (self.raster.as_ref(), blockers) {
                if b.blocked_by_known(c.cell) {
                    return false;
                }
                // Between grid vertices the exact integer walk decides.
                if let (Some(a), Some(q)) = (lattice, c.lattice) {
                    return match r.lattice_blocker(a, q) {
                        Some((x, y)) => {
                            b.remember(r.block(x, y));
                            false
                        }
                        None => true,
                    };
                }
                // A pixel walk settles most blocked pairs more cheaply than the partner's
                // list.
                if b.walk_blocked(r, c.cell) {
                    return false;
                }
            }
            // A list already made answers for the pair (the test is a function of the
            // unordered pair).
            if let Some(list) = self.visible[j].get() {
                return list.binary_search(&(i as u32)).is_ok();
            }
            let (a, b) = if i < j { (pi, pj) } else { (pj, pi) };
            self.exact_clear(a, b)
        })
    }

    /// The obstacle pixels near corner `i` (see [`NearPixels`]), computed on first use.
    pub(crate) fn near_pixels(&self, i: usize) -> Option<&NearPixels> {
        let raster = self.raster.as_ref()?;
        let corner = self.obstacles.corners.get(i)?;
        Some(self.near[i].get_or_init(|| raster.near_pixels(corner)))
    }
}

/// The inside length up to which a segment counts as not entering the obstacles:
/// `10⁻¹²·(|ab| + |a|∞ + |b|∞)`, thousands of times the rounding of the geometry crate's
/// clipping and far below any real crossing of a pixel or polygon.
pub(crate) fn inside_tolerance(a: Point, b: Point) -> f64 {
    INSIDE_TOLERANCE * ((b - a).norm() + a.coords.amax() + b.coords.amax())
}

#[cfg(test)]
mod tests;
