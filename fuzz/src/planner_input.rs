//! Fuzz body for the planner: bytes → a small random mask map (at most 16 × 16), a start,
//! a goal and a few options → [`Planner`] with a tiny budget (colony ≤ 10, iterations ≤ 5).
//! Errors are fine; a panic is not, and every returned route must be collision-free on the
//! raw pixels ([`PixelReference`]), inside the map box, with a finite length and safety.
//! Only the `imoabc` facade is used, so the root tests can include this file by path.

use imoabc::algorithm::AlgorithmKind;
use imoabc::geometry::dev::raster_reference::PixelReference;
use imoabc::geometry::{ObstacleMap, Point};
use imoabc::planner::{Encoding, Planner};

/// Reads bytes from the front of the input, zeros once it runs out.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }
    fn u16(&mut self) -> u16 {
        u16::from(self.u8()) | u16::from(self.u8()) << 8
    }
    /// A coordinate on `[-1, size + 1]`, snapped to the half grid when `snap` (corners,
    /// edges and pinch points are where geometry goes wrong).
    fn coordinate(&mut self, size: f64, snap: bool) -> f64 {
        let v = f64::from(self.u16()) / f64::from(u16::MAX) * (size + 2.0) - 1.0;
        if snap {
            (v * 2.0).round() / 2.0
        } else {
            v
        }
    }
}

/// The planner fuzz body (see the module docs).
pub fn planner(data: &[u8]) {
    let mut b = Bytes(data);
    let w = 1 + usize::from(b.u8() % 16);
    let h = 1 + usize::from(b.u8() % 16);
    let mut mask = Vec::with_capacity(w * h);
    let mut bits = 0u8;
    for i in 0..w * h {
        if i % 8 == 0 {
            bits = b.u8();
        }
        mask.push(bits >> (i % 8) & 1 == 1);
    }
    let Ok(map) = ObstacleMap::from_mask(w, h, &mask, 1.0, [0.0, 0.0]) else {
        return;
    };
    let flags = b.u8();
    let start = [
        b.coordinate(w as f64, flags & 1 != 0),
        b.coordinate(h as f64, flags & 1 != 0),
    ];
    let goal = [
        b.coordinate(w as f64, flags & 2 != 0),
        b.coordinate(h as f64, flags & 2 != 0),
    ];
    let algorithm = AlgorithmKind::EVERY[usize::from(b.u8()) % AlgorithmKind::EVERY.len()];
    let encoding = [Encoding::Line, Encoding::Free, Encoding::Guided][usize::from(b.u8() % 3)];
    let colony = usize::from(b.u8() % 11);
    let iterations = usize::from(b.u8() % 6);
    let waypoints = usize::from(b.u8() % 9);
    let safe = b.u8();
    let safe_distance = (safe & 0x80 != 0).then(|| f64::from(safe & 0x7f) / 16.0);
    let seed = u64::from(b.u16());
    let planner = Planner::new(&map)
        .start(start)
        .goal(goal)
        .algorithm(algorithm)
        .encoding(encoding)
        .colony(colony)
        .iterations(iterations)
        .waypoints(waypoints)
        .safe_distance(safe_distance)
        .seed(seed)
        .threads(Some(1));
    let Ok(result) = planner.plan() else {
        return;
    };
    let reference = PixelReference::new(map.occupancy().expect("a mask map has its grid"));
    let bounds = map.bounds();
    for route in &result.routes {
        assert!(
            route.length.is_finite() && route.safety.is_finite(),
            "{route:?}"
        );
        let pts: Vec<Point> = route
            .waypoints
            .iter()
            .map(|p| Point::new(p[0], p[1]))
            .collect();
        for p in &pts {
            assert!(
                p.x >= bounds.min.x
                    && p.x <= bounds.max.x
                    && p.y >= bounds.min.y
                    && p.y <= bounds.max.y,
                "route leaves the map box at {p}: {route:?}"
            );
        }
        assert!(
            !reference.polyline_meets_interior(&pts),
            "a segment of a returned route meets an obstacle: {route:?}"
        );
    }
}
