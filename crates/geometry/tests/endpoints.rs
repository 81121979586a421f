//! Where a route may start and end on a raster map: its free regions (joined over shared
//! edges, not at pinches), the checks of a start or goal, and the default endpoints.

mod common;

use common::mask_map;
use imoabc_geometry::{EndpointError, Point};

#[test]
fn regions_join_over_shared_edges_only() {
    // A diagonal contact between free cells (the others obstacles) is a pinch.
    let m = mask_map(&[".#..", "#.##", "....", "##.#"]);
    let r = m.free_regions().unwrap();
    // Bottom-up: row 3 "##.#" is y = 0.
    assert_eq!(r.count(), 3, "{r:?}");
    assert_ne!(
        r.label(0, 3),
        r.label(1, 2),
        "top-left cell is cut off by a pinch"
    );
    assert_eq!(r.label(2, 0), r.label(1, 2));
    assert_eq!(r.label(2, 3), r.label(3, 3));
    assert_ne!(r.label(2, 3), r.label(2, 1));
    assert_eq!(r.size(r.largest().unwrap()), 6);
    assert_eq!(r.label(0, 0), None);
}

#[test]
fn endpoints_are_checked_in_order_and_for_connection() {
    let m = mask_map(&["..#.", "..#.", "..#.", "..#."]);
    assert!(matches!(
        m.check_endpoint("start", [f64::NAN, 1.0]),
        Err(EndpointError::OutsideMap { which: "start", .. })
    ));
    assert!(matches!(
        m.check_endpoint("goal", [2.5, 4.0]),
        Err(EndpointError::OnWall { which: "goal", .. })
    ));
    assert!(matches!(
        m.check_endpoint("goal", [2.5, 2.0]),
        Err(EndpointError::InsideObstacle { which: "goal", .. })
    ));
    assert_eq!(
        m.check_endpoint("start", [2.0, 4.0]),
        Ok(Point::new(2.0, 4.0))
    );
    let e = m.check_endpoints([0.5, 0.5], [3.5, 3.5]).unwrap_err();
    assert_eq!(
        e,
        EndpointError::NotConnected {
            start: [0.5, 0.5],
            goal: [3.5, 3.5],
            start_cells: 8,
            goal_cells: 4
        }
    );
    assert!(e.to_string().contains("not connected"), "{e}");
    assert!(
        m.check_endpoints([0.5, 0.5], [2.0, 1.0]).is_ok(),
        "on the wall's side"
    );
}

#[test]
fn default_endpoints_keep_free_corners_and_avoid_walled_borders() {
    let open = mask_map(&["....", "....", "...."]);
    assert_eq!(open.default_endpoints(), ([0.0, 0.0], [4.0, 3.0]));
    // An obstacle border all round (as a ROS map's unknown frame): cell centres inside.
    let framed = mask_map(&["#####", "#...#", "#...#", "#####"]);
    assert_eq!(framed.default_endpoints(), ([1.5, 1.5], [3.5, 2.5]));
    // A small free pocket at the corner is not the largest region.
    let pocket = mask_map(&["....#", "....#", "#####", ".#..."]);
    assert_eq!(pocket.default_endpoints(), ([0.5, 2.5], [3.5, 3.5]));
}
