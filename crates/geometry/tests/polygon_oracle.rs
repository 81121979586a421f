//! Polygon-JSON maps against an independent oracle written here: random star-shaped
//! obstacles (some with a hole) are written as polygon JSON and loaded; then
//! point-in-obstacle by even-odd ray casting, segment collision and inside length by
//! splitting the segment at every ring crossing and ray-casting each piece's midpoint, and
//! clearance as the least segment-to-edge distance. The oracle never sees the library's
//! polygons, convex pieces or BVH: only the rings it wrote into the JSON.

mod common;

use common::{pt, Rng};
use imoabc_geometry::ObstacleMap;

type Ring = Vec<[f64; 2]>;

/// One obstacle: an exterior ring and its holes (even-odd rule).
struct Region {
    exterior: Ring,
    holes: Vec<Ring>,
}

const SIZE: f64 = 100.0;

/// Up to nine star-shaped polygons, each in its own cell of a 3 x 3 grid (so they are
/// disjoint), about half of them with a small square hole around their centre.
fn random_regions(rng: &mut Rng) -> Vec<Region> {
    grid_of_regions(rng, 3, 0.2, 2.0, |rng, c| {
        // 4..=9 vertices at sorted angles (gaps below 180 degrees: the centre is in the
        // kernel) and radii in [3, 14] (inside the cell).
        let n = 4 + (rng.next_u64() % 6) as usize;
        let phase = rng.range(0.0, std::f64::consts::TAU);
        let exterior: Ring = (0..n)
            .map(|k| {
                let a = phase + (k as f64 + rng.range(0.0, 0.8)) * std::f64::consts::TAU / n as f64;
                let r = rng.range(3.0, 14.0);
                [c[0] + r * a.cos(), c[1] + r * a.sin()]
            })
            .collect();
        let mut holes = Vec::new();
        if rng.unit() < 0.5 {
            // Every edge is at least `d` from the centre, so the disc of radius d is
            // inside; a square of half-diagonal d / 2 fits.
            let d = edges(&exterior)
                .map(|(p, q)| point_segment_distance(c, p, q))
                .fold(f64::INFINITY, f64::min);
            let h = 0.5 * d;
            let t = rng.range(0.0, 1.0);
            holes.push(square(c, h, t));
        }
        Region { exterior, holes }
    })
}

/// One region per cell of an `n × n` grid over the map, each cell skipped with
/// probability `skip`: `region` makes it from the rng and the cell's centre, moved by up to
/// `jitter` along each axis.
fn grid_of_regions(
    rng: &mut Rng,
    n: usize,
    skip: f64,
    jitter: f64,
    mut region: impl FnMut(&mut Rng, [f64; 2]) -> Region,
) -> Vec<Region> {
    let cell = SIZE / n as f64;
    let mut regions = Vec::new();
    for gx in 0..n {
        for gy in 0..n {
            if rng.unit() < skip {
                continue;
            }
            let c = [
                (gx as f64 + 0.5) * cell + rng.range(-jitter, jitter),
                (gy as f64 + 0.5) * cell + rng.range(-jitter, jitter),
            ];
            regions.push(region(rng, c));
        }
    }
    regions
}

/// The square of half-diagonal `h` centred on `c`, its first vertex at angle `t`
/// (counter-clockwise).
fn square(c: [f64; 2], h: f64, t: f64) -> Ring {
    (0..4)
        .map(|k| {
            let a = t + k as f64 * std::f64::consts::FRAC_PI_2;
            [c[0] + h * a.cos(), c[1] + h * a.sin()]
        })
        .collect()
}

fn to_json(regions: &[Region]) -> String {
    let ring = |r: &Ring| {
        let pts: Vec<String> = r
            .iter()
            .map(|p| format!("[{:?}, {:?}]", p[0], p[1]))
            .collect();
        format!("[{}]", pts.join(", "))
    };
    let obstacles: Vec<String> = regions
        .iter()
        .map(|g| {
            let holes: Vec<String> = g.holes.iter().map(ring).collect();
            format!(
                r#"{{"exterior": {}, "holes": [{}]}}"#,
                ring(&g.exterior),
                holes.join(", ")
            )
        })
        .collect();
    format!(
        r#"{{"width": {SIZE:?}, "height": {SIZE:?}, "obstacles": [{}]}}"#,
        obstacles.join(", ")
    )
}

// ------------------------------------------------------------------ the oracle

fn edges(ring: &Ring) -> impl Iterator<Item = ([f64; 2], [f64; 2])> + '_ {
    (0..ring.len()).map(move |i| (ring[i], ring[(i + 1) % ring.len()]))
}

fn all_edges(regions: &[Region]) -> Vec<([f64; 2], [f64; 2])> {
    regions
        .iter()
        .flat_map(|g| std::iter::once(&g.exterior).chain(&g.holes))
        .flat_map(edges)
        .collect()
}

/// Even-odd ray casting (a horizontal ray to +x) over every ring of every region.
fn oracle_inside(regions: &[Region], p: [f64; 2]) -> bool {
    let mut inside = false;
    for (a, b) in regions
        .iter()
        .flat_map(|g| std::iter::once(&g.exterior).chain(&g.holes))
        .flat_map(edges)
    {
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if x > p[0] {
                inside = !inside;
            }
        }
    }
    inside
}

fn cross(u: [f64; 2], v: [f64; 2]) -> f64 {
    u[0] * v[1] - u[1] * v[0]
}

fn sub(u: [f64; 2], v: [f64; 2]) -> [f64; 2] {
    [u[0] - v[0], u[1] - v[1]]
}

fn point_segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let d = sub(b, a);
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = if len2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0)
    };
    let q = [a[0] + t * d[0], a[1] + t * d[1]];
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt()
}

/// The parameter `t` on `a + t (b - a)` where it crosses `pq`, if it does.
fn crossing(a: [f64; 2], b: [f64; 2], p: [f64; 2], q: [f64; 2]) -> Option<f64> {
    let (d, e) = (sub(b, a), sub(q, p));
    let den = cross(d, e);
    if den == 0.0 {
        return None;
    }
    let w = sub(p, a);
    let t = cross(w, e) / den;
    let s = cross(w, d) / den;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&s)).then_some(t)
}

/// Whether `p` lies in the closed map box `[0, SIZE]²` (outside counts as obstacle for
/// collision; the random polygons never touch the box's edge, so it has no walls).
fn in_box(p: [f64; 2]) -> bool {
    (0.0..=SIZE).contains(&p[0]) && (0.0..=SIZE).contains(&p[1])
}

/// (collides, inside length, clearance) of segment `ab` by the oracle.
fn oracle_segment(regions: &[Region], a: [f64; 2], b: [f64; 2]) -> (bool, f64, f64) {
    let edges = all_edges(regions);
    let mut ts = vec![0.0, 1.0];
    ts.extend(edges.iter().filter_map(|&(p, q)| crossing(a, b, p, q)));
    ts.sort_by(f64::total_cmp);
    let d = sub(b, a);
    let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
    let mut inside = 0.0;
    for w in ts.windows(2) {
        let mid = 0.5 * (w[0] + w[1]);
        if w[1] > w[0] && oracle_inside(regions, [a[0] + mid * d[0], a[1] + mid * d[1]]) {
            inside += (w[1] - w[0]) * len;
        }
    }
    let touches = ts.len() > 2;
    let clearance = if touches || inside > 0.0 {
        0.0
    } else {
        edges
            .iter()
            .map(|&(p, q)| {
                point_segment_distance(a, p, q)
                    .min(point_segment_distance(b, p, q))
                    .min(point_segment_distance(p, a, b))
                    .min(point_segment_distance(q, a, b))
            })
            .fold(f64::INFINITY, f64::min)
    };
    (inside > 0.0 || !(in_box(a) && in_box(b)), inside, clearance)
}

// ------------------------------------------------------------------ the checks

/// A point near the obstacles: a vertex, or a point of an edge, pushed a little off it.
fn near_edge(rng: &mut Rng, regions: &[Region]) -> [f64; 2] {
    let edges = all_edges(regions);
    let (p, q) = edges[(rng.next_u64() % edges.len() as u64) as usize];
    let t = if rng.unit() < 0.3 { 0.0 } else { rng.unit() };
    let e = sub(q, p);
    let n = (e[0] * e[0] + e[1] * e[1]).sqrt();
    // Off an edge along its normal; off a vertex in a random direction (along the normal
    // it could land on the next edge: a square hole's edges are perpendicular).
    let off = if t == 0.0 {
        let a = rng.range(0.0, std::f64::consts::TAU);
        [a.cos(), a.sin()]
    } else {
        [-e[1] / n, e[0] / n]
    };
    let s = [1e-6, -1e-6, 0.05, -0.05, 1.0, -1.0][(rng.next_u64() % 6) as usize];
    [p[0] + t * e[0] + s * off[0], p[1] + t * e[1] + s * off[1]]
}

fn check_map(seed: u64) -> usize {
    let mut rng = Rng(seed);
    let regions = random_regions(&mut rng);
    if regions.is_empty() {
        return 0;
    }
    let json = to_json(&regions);
    let map =
        ObstacleMap::from_json_str(&json).unwrap_or_else(|e| panic!("seed {seed}: {e}\n{json}"));
    assert_eq!((map.width(), map.height()), (SIZE, SIZE));
    assert!(map.occupancy().is_none(), "a polygon map has no pixels");
    // Points: uniform in the box and just off edges and vertices.
    for _ in 0..400 {
        let p = if rng.unit() < 0.5 {
            [rng.range(0.0, SIZE), rng.range(0.0, SIZE)]
        } else {
            near_edge(&mut rng, &regions)
        };
        assert_eq!(
            map.point_in_obstacle(pt(p)),
            oracle_inside(&regions, p) || !in_box(p),
            "seed {seed}: point {p:?}"
        );
        // Polygon maps have no distance transform: no finite bound.
        assert_eq!(map.clearance_upper_bound(pt(p)), f64::INFINITY);
    }
    // Segments: long ones across the map, short ones near the edges.
    let mut hits = 0;
    for k in 0..300 {
        let (a, b) = if k % 2 == 0 {
            (
                [rng.range(0.0, SIZE), rng.range(0.0, SIZE)],
                [rng.range(0.0, SIZE), rng.range(0.0, SIZE)],
            )
        } else {
            let a = near_edge(&mut rng, &regions);
            (
                a,
                [a[0] + rng.range(-3.0, 3.0), a[1] + rng.range(-3.0, 3.0)],
            )
        };
        let (collides, inside, clearance) = oracle_segment(&regions, a, b);
        hits += usize::from(collides);
        let what = format!("seed {seed}: segment {a:?} -> {b:?}");
        common::assert_segment_matches(&map, a, b, (collides, inside, clearance), &what);
    }
    hits
}

#[test]
fn random_polygon_maps_match_the_ray_casting_oracle() {
    let mut hits = 0;
    for seed in 1..=25 {
        hits += check_map(seed);
    }
    // The segments do meet obstacles (and miss them): the comparison is not vacuous.
    assert!(
        hits > 500 && hits < 25 * 300 - 500,
        "{hits} colliding segments"
    );
}

/// The same map read from a file gives the same answers (the `.json` loader path).
#[test]
fn a_polygon_json_file_loads_like_the_string() {
    let mut rng = Rng(99);
    let regions = random_regions(&mut rng);
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("polygon-oracle");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("random.json");
    std::fs::write(&path, to_json(&regions)).unwrap();
    let map = ObstacleMap::load(&path).unwrap();
    for _ in 0..200 {
        let p = near_edge(&mut rng, &regions);
        assert_eq!(
            map.point_in_obstacle(pt(p)),
            oracle_inside(&regions, p) || !in_box(p),
            "{p:?}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// About 400 small squares, rotated at random, one per cell of a 25 x 25 grid (the maps
/// above have at most nine obstacles): a segment passes near dozens of them, so the
/// nearest-piece search has deep BVH nodes to prune, at distances below one unit.
fn crowd_of_squares(rng: &mut Rng) -> Vec<Region> {
    grid_of_regions(rng, 25, 0.35, 1.0, |rng, c| {
        let (h, t) = (rng.range(0.1, 0.7), rng.range(0.0, std::f64::consts::TAU));
        Region {
            exterior: square(c, h, t),
            holes: Vec::new(),
        }
    })
}

#[test]
fn a_crowd_of_small_obstacles_matches_the_oracle() {
    let mut close = 0;
    for seed in 1..=4 {
        let mut rng = Rng(1000 + seed);
        let regions = crowd_of_squares(&mut rng);
        let map = ObstacleMap::from_json_str(&to_json(&regions)).unwrap();
        for _ in 0..150 {
            let a = [rng.range(0.0, SIZE), rng.range(0.0, SIZE)];
            let (len, dir) = (rng.range(0.5, 30.0), rng.range(0.0, std::f64::consts::TAU));
            let b = [a[0] + len * dir.cos(), a[1] + len * dir.sin()];
            let want = oracle_segment(&regions, a, b);
            close += usize::from(!want.0 && want.2 > 0.0 && want.2 < 1.0);
            let what = format!("seed {seed}: segment {a:?} -> {b:?}");
            common::assert_segment_matches(&map, a, b, want, &what);
        }
    }
    // Many free segments pass within one unit of a square: the comparison is not vacuous.
    assert!(close > 100, "{close} free segments within one unit");
}

/// Chords between two vertices of one ring: the segments that can run exactly along a seam
/// (an edge shared by two convex pieces of the decomposition, in the obstacle's interior,
/// which neither piece's open interior contains). A chord through the interior collides
/// with its whole length inside, whichever pieces the decomposition made.
#[test]
fn chords_between_vertices_match_the_oracle() {
    let (mut inside_chords, mut checked) = (0, 0);
    for seed in 1..=25 {
        let mut rng = Rng(seed);
        let regions = random_regions(&mut rng);
        if regions.is_empty() {
            continue;
        }
        let map = ObstacleMap::from_json_str(&to_json(&regions)).unwrap();
        for ring in regions
            .iter()
            .flat_map(|g| std::iter::once(&g.exterior).chain(&g.holes))
        {
            let n = ring.len();
            for i in 0..n {
                for j in i + 2..n {
                    if i == 0 && j == n - 1 {
                        continue; // an edge, not a chord
                    }
                    let (a, b) = (ring[i], ring[j]);
                    // Skip chords that pass within rounding of a third vertex: whether such
                    // a chord dips into a sliver of the interior is not decidable in f64.
                    let grazes = regions
                        .iter()
                        .flat_map(|g| std::iter::once(&g.exterior).chain(&g.holes))
                        .flatten()
                        .any(|&v| v != a && v != b && point_segment_distance(v, a, b) < 1e-6);
                    // Only chords through the interior: one that leaves its end vertices
                    // outwards may be clipped to a sliver of 1e-14 by the piece at a vertex.
                    let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
                    if grazes || !oracle_inside(&regions, mid) {
                        continue;
                    }
                    let want = oracle_segment(&regions, a, b);
                    checked += 1;
                    inside_chords += usize::from(want.0);
                    let what = format!("seed {seed}: chord {a:?} -> {b:?}");
                    common::assert_segment_matches(&map, a, b, want, &what);
                }
            }
        }
    }
    assert!(
        inside_chords > 100,
        "{inside_chords} chords through an interior"
    );
    assert_eq!(inside_chords, checked, "every interior chord collides");
}

/// Every vertex written into the JSON (Rust's shortest round-trip form) is read back as the
/// same f64, bit for bit: serde_json's default float parser may land one unit in the last
/// place away, which put a vertex off the chord a caller draws to it (the chord test above).
#[test]
fn json_vertices_are_read_back_bit_for_bit() {
    for seed in 1..=25 {
        let regions = random_regions(&mut Rng(seed));
        let map = ObstacleMap::from_json_str(&to_json(&regions)).unwrap();
        let bits = |rings: &mut dyn Iterator<Item = [f64; 2]>| {
            let mut v: Vec<[u64; 2]> = rings.map(|p| [p[0].to_bits(), p[1].to_bits()]).collect();
            v.sort_unstable();
            v
        };
        let written = bits(
            &mut regions
                .iter()
                .flat_map(|g| std::iter::once(&g.exterior).chain(&g.holes))
                .flatten()
                .copied(),
        );
        let read = bits(
            &mut map
                .polygons()
                .iter()
                .flat_map(|g| std::iter::once(&g.exterior).chain(&g.holes))
                .flatten()
                .map(|p| [p.x, p.y]),
        );
        assert_eq!(written, read, "seed {seed}");
    }
}
