//! The visible lists against the documented test by brute force over every pair, on random
//! raster maps with walls running in from the map's edge.

use imoabc_geometry::{ObstacleMap, Point};

use super::inflate::{cross, Vec2};
use super::{inside_tolerance, VisibilityGraph};

/// A small xorshift generator, so the maps are the same on every run.
pub(super) struct Rng(pub(super) u64);

impl Rng {
    /// The next 64-bit number.
    pub(super) fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A `w × h` mask (row 0 the top row) with about `density` of its pixels blocked at random,
/// plus a few straight walls that start at the map's edge and run inwards.
fn random_mask(rng: &mut Rng, w: usize, h: usize, density: f64) -> Vec<bool> {
    let mut mask: Vec<bool> = (0..w * h).map(|_| rng.unit() < density).collect();
    for _ in 0..4 {
        let len = 1 + rng.below(w.min(h) / 2);
        let (row, col) = (rng.below(h), rng.below(w));
        for k in 0..len {
            let (r, c) = match rng.below(4) {
                0 => (row, k),
                1 => (row, w - 1 - k),
                2 => (k, col),
                _ => (h - 1 - k, col),
            };
            mask[r * w + c] = true;
        }
    }
    mask
}

/// Whether the segment from `a` to `b` has zero inside length by the documented test.
fn clear(map: &ObstacleMap, a: Point, b: Point) -> bool {
    !map.segment_collides(a, b) || map.segment_inside_length(a, b) <= inside_tolerance(a, b)
}

/// Every corner's list (computed in a scrambled order, so that some are answered from
/// their partners' lists) equals the documented test over all pairs; the lists from a few
/// points equal it over all corners.
fn check_map(map: &ObstacleMap, rng: &mut Rng, what: &str) {
    let graph = VisibilityGraph::new(map);
    let corners = graph.corners();
    let n = corners.len();
    let mut order: Vec<usize> = (0..n).collect();
    for k in (1..n).rev() {
        order.swap(k, rng.below(k + 1));
    }
    for &i in &order {
        graph.visible_from(i);
    }
    for i in 0..n {
        let brute: Vec<u32> = (0..n as u32)
            .filter(|&j| {
                let j = j as usize;
                let (a, b) = if i < j {
                    (corners[i], corners[j])
                } else {
                    (corners[j], corners[i])
                };
                j != i && a != b && clear(map, a, b)
            })
            .collect();
        assert_eq!(graph.visible_from(i), &brute[..], "{what}: corner {i}");
    }
    let b = map.bounds();
    for _ in 0..6 {
        let p = Point::new(
            b.min.x + rng.unit() * (b.max.x - b.min.x),
            b.min.y + rng.unit() * (b.max.y - b.min.y),
        );
        if map.point_in_obstacle(p) {
            continue;
        }
        let brute: Vec<u32> = (0..n as u32)
            .filter(|&j| corners[j as usize] != p && clear(map, p, corners[j as usize]))
            .collect();
        assert_eq!(graph.visible_from_point(p), brute, "{what}: from {p}");
    }
}

#[test]
fn visible_lists_equal_brute_force_on_random_raster_maps() {
    let cases = [
        (20, 20, 0.20),
        (64, 23, 0.25),
        (37, 64, 0.30),
        (64, 64, 0.20),
        (50, 41, 0.35),
        (64, 64, 0.40),
    ];
    for (seed, &(w, h, density)) in cases.iter().enumerate() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15 ^ ((seed as u64 + 1) * 0x1234_5678_9ABC));
        let mask = random_mask(&mut rng, w, h, density);
        for (res, origin) in [(1.0, [0.0, 0.0]), (0.05, [-1.3, 2.7])] {
            let map = ObstacleMap::from_mask(w, h, &mask, res, origin).unwrap();
            let what = format!("{w}x{h} at {density}, resolution {res}");
            check_map(&map, &mut rng, &what);
        }
    }
}

/// The lists of a scan limited to a wedge hold every corner of the whole list whose
/// direction lies in the wedge by a margin, and only corners of the whole list: on random
/// raster maps, for random corners and wedges of up to a half turn. Two of the maps are
/// large and sparse, so that corners see corners many tiles away, in tiles that straddle
/// a wedge's edge.
#[test]
fn wedge_scans_hold_the_whole_lists_corners_in_the_wedge() {
    let mut checked = 0;
    for seed in 1..=6u64 {
        let mut rng = Rng(0xD6E8_FEB8_6659_FD93 ^ seed);
        let (w, h, density) = if seed <= 4 {
            (48 + 8 * seed as usize, 40, 0.2)
        } else {
            (120, 100, 0.004)
        };
        let mask = random_mask(&mut rng, w, h, density);
        for (res, origin) in [(1.0, [0.0, 0.0]), (0.05, [-1.3, 2.7])] {
            let map = ObstacleMap::from_mask(w, h, &mask, res, origin).unwrap();
            // A fresh graph per scan, so that no cached list answers it.
            let whole = VisibilityGraph::new(&map);
            let n = whole.corners().len();
            for _ in 0..40 {
                let i = rng.below(n);
                let a = std::f64::consts::TAU * rng.unit();
                let b = a + std::f64::consts::PI * (0.02 + 0.97 * rng.unit());
                let (from, to) = (Vec2::new(a.cos(), a.sin()), Vec2::new(b.cos(), b.sin()));
                let fresh = VisibilityGraph::new(&map);
                let list = fresh.visible_within(i, from, to);
                let all = whole.visible_from(i);
                assert!(list.iter().all(|j| all.contains(j)), "corner {i}");
                let pi = whole.corners()[i];
                for &j in all {
                    let d = whole.corners()[j as usize] - pi;
                    let d = d / d.norm();
                    let inside = cross(from, d) > 1e-4 && cross(d, to) > 1e-4;
                    assert!(
                        !inside || list.contains(&j),
                        "corner {i} sees {j} in its wedge"
                    );
                    checked += usize::from(inside);
                }
            }
        }
    }
    assert!(checked > 1000, "only {checked} corners in wedges");
}
