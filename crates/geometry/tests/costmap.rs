//! Cost maps against computations written here: Nav2's inflation by brute force over every
//! cell, and the line integral by clipping the segment against every cell's square.

use imoabc_geometry::costmap::{INSCRIBED, LETHAL};
use std::path::{Path, PathBuf};

use imoabc_geometry::{CostMap, Inflation, MapError, ObstacleMap, OccupancyGrid, Point, RosMode};

mod common;
use common::Rng;
use imoabc_geometry::dev::raster_reference::cost_integral;

/// A random mask (row 0 the top row) of about `density` obstacles.
fn mask(rng: &mut Rng, w: usize, h: usize, density: f64) -> Vec<bool> {
    (0..w * h).map(|_| rng.unit() < density).collect()
}

#[test]
fn inflation_equals_the_formula_on_brute_force_distances() {
    let mut rng = Rng(7);
    for (w, h, res, infl) in [
        (
            30usize,
            20usize,
            1.0,
            Inflation {
                robot_radius: 1.0,
                inflation_radius: 8.0,
                cost_scaling_factor: 0.5,
            },
        ),
        (25, 25, 0.05, Inflation::default()),
        (
            12,
            40,
            0.25,
            Inflation {
                robot_radius: 0.0,
                inflation_radius: 2.0,
                cost_scaling_factor: 3.0,
            },
        ),
    ] {
        let m = mask(&mut rng, w, h, 0.04);
        let map = ObstacleMap::from_mask(w, h, &m, res, [1.0, -2.0]).unwrap();
        let cm = CostMap::inflate(map.occupancy().unwrap(), &infl).unwrap();
        assert_eq!((cm.width(), cm.height(), cm.resolution()), (w, h, res));
        let obstacles: Vec<(f64, f64)> = (0..w * h)
            .filter(|&k| m[k])
            .map(|k| ((k % w) as f64, (k / w) as f64))
            .collect();
        for k in 0..w * h {
            let (x, y) = ((k % w) as f64, (k / w) as f64);
            let d = obstacles
                .iter()
                .map(|&(ox, oy)| ((ox - x).powi(2) + (oy - y).powi(2)).sqrt() * res)
                .fold(f64::INFINITY, f64::min);
            let want = if d == 0.0 {
                254
            } else if d <= infl.robot_radius {
                253
            } else if d <= infl.inflation_radius {
                (252.0 * (-infl.cost_scaling_factor * (d - infl.robot_radius)).exp()).floor() as u8
            } else {
                0
            };
            assert_eq!(cm.cells()[k], want, "cell {k} at distance {d}");
        }
        // The obstacle mask holds the obstacles and the inscribed ring.
        let mask2 = cm.obstacle_mask();
        for k in 0..w * h {
            assert_eq!(mask2[k], cm.cells()[k] >= INSCRIBED);
            if m[k] {
                assert_eq!(cm.cells()[k], LETHAL);
            }
        }
    }
}

#[test]
fn integrals_equal_the_clipping_on_random_segments() {
    let mut rng = Rng(11);
    for (w, h, res, origin) in [
        (12usize, 9usize, 1.0, [0.0, 0.0]),
        (20, 14, 0.5, [-3.0, 2.5]),
    ] {
        let cells: Vec<u8> = (0..w * h).map(|_| (rng.unit() * 256.0) as u8).collect();
        let cm = CostMap::new(w, h, cells, res, origin).unwrap();
        let (ww, hh) = (w as f64 * res, h as f64 * res);
        let mut on_lines = 0;
        for k in 0..600 {
            let pick = |rng: &mut Rng, lattice: bool| {
                let (x, y) = (rng.unit() * ww, rng.unit() * hh);
                if lattice {
                    Point::new(
                        origin[0] + (x / res).round() * res,
                        origin[1] + (y / res).round() * res,
                    )
                } else {
                    Point::new(origin[0] + x, origin[1] + y)
                }
            };
            let lattice = k % 3 == 0;
            let a = pick(&mut rng, lattice);
            let mut b = pick(&mut rng, lattice);
            if k % 5 == 0 {
                b.y = a.y; // horizontal, often along a grid line
            } else if k % 7 == 0 {
                b.x = a.x;
            }
            on_lines += usize::from(lattice && (a.x == b.x || a.y == b.y));
            let got = cm.segment_integral(a, b);
            let want = cost_integral(&cm, a, b);
            assert!(
                (got - want).abs() <= 1e-9 * (1.0 + want.abs()),
                "{a} -> {b}: {got} vs {want}"
            );
        }
        assert!(on_lines > 20, "{on_lines} segments along grid lines");
        // Segments that leave the map, or lie wholly beside it (nothing counts outside).
        let mut outside = 0;
        for k in 0..600 {
            let mut pick = || {
                let (x, y) = (rng.unit() * 3.0 - 1.0, rng.unit() * 3.0 - 1.0);
                let (x, y) = if k % 2 == 0 {
                    (
                        (x * w as f64).round() / w as f64,
                        (y * h as f64).round() / h as f64,
                    )
                } else {
                    (x, y)
                };
                Point::new(origin[0] + x * ww, origin[1] + y * hh)
            };
            let (a, b) = (pick(), pick());
            let got = cm.segment_integral(a, b);
            let want = cost_integral(&cm, a, b);
            outside += usize::from(want == 0.0);
            assert!(
                (got - want).abs() <= 1e-9 * (1.0 + want.abs()),
                "{a} -> {b}: {got} vs {want}"
            );
        }
        assert!(outside > 50, "{outside} segments wholly outside");
    }
}

#[test]
fn bad_cost_maps_and_parameters_are_refused_by_name() {
    let dir = std::env::temp_dir().join(format!("imoabc-costmap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A colour PPM and a 16-bit PGM are no cost maps.
    let ppm = dir.join("c.ppm");
    std::fs::write(&ppm, b"P6\n1 1\n255\n\x01\x02\x03").unwrap();
    let e = CostMap::load(&ppm).unwrap_err();
    assert!(
        matches!(e, MapError::BadCostMap { .. }) && e.to_string().contains("8-bit grey"),
        "{e}"
    );
    let pgm16 = dir.join("w.pgm");
    std::fs::write(&pgm16, b"P5\n1 1\n65535\n\x00\x01").unwrap();
    assert!(CostMap::load(&pgm16)
        .unwrap_err()
        .to_string()
        .contains("8-bit grey"));
    // An 8-bit PGM is one, its values the costs.
    let pgm = dir.join("ok.pgm");
    std::fs::write(&pgm, b"P5\n2 1\n255\n\x07\xfe").unwrap();
    let cm = CostMap::load(&pgm).unwrap();
    assert_eq!(cm.cells(), &[7, 254]);
    assert!(CostMap::load(dir.join("none.pgm"))
        .unwrap_err()
        .to_string()
        .contains("not found"));
    let grid = ObstacleMap::from_mask(2, 2, &[true, false, false, false], 1.0, [0.0, 0.0]).unwrap();
    let e = CostMap::inflate(
        grid.occupancy().unwrap(),
        &Inflation {
            robot_radius: 2.0,
            inflation_radius: 1.0,
            cost_scaling_factor: 1.0,
        },
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("inflation_radius")
            && e.to_string().contains("at least robot_radius"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A fresh, empty folder of this process for the test `name`.
fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("imoabc-costmap-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes `img` as a PNG at `path`.
fn write_png(img: image::DynamicImage, path: &Path) {
    img.save_with_format(path, image::ImageFormat::Png).unwrap();
}

/// The cells of the 3 x 2 cost map of the YAML tests, rows top first.
const CELLS: [u8; 6] = [0, 100, 252, 253, 254, 255];

/// A folder with the 8-bit grey `img/c.png` of [`CELLS`] and `c.yaml` naming it: the
/// YAML text is `image: img/c.png` and then `rest`.
fn yaml_dir(name: &str, rest: &str) -> (PathBuf, PathBuf) {
    let dir = tmp(name);
    std::fs::create_dir_all(dir.join("img")).unwrap();
    let grey = image::GrayImage::from_raw(3, 2, CELLS.to_vec()).unwrap();
    write_png(
        image::DynamicImage::ImageLuma8(grey),
        &dir.join("img/c.png"),
    );
    let yaml = dir.join("c.yaml");
    std::fs::write(&yaml, format!("image: img/c.png\n{rest}")).unwrap();
    (dir, yaml)
}

const PLACED: &str = "resolution: 0.05\norigin: [-1, 2, 0]\n";

#[test]
fn a_raw_yaml_places_its_image_and_keeps_the_values_as_costs() {
    let (dir, yaml) = yaml_dir("raw", &format!("{PLACED}mode: raw\nnegate: 1\n"));
    let cm = CostMap::load(&yaml).unwrap();
    assert_eq!((cm.width(), cm.height()), (3, 2));
    assert_eq!(cm.resolution(), 0.05);
    assert_eq!(cm.origin(), [-1.0, 2.0]);
    // The values as they are (negate plays no part in raw mode).
    assert_eq!(cm.cells(), &CELLS);
    // The bottom row (253, 254, 255) starts at y = 2, the top row (0, 100, 252) at 2.05;
    // the columns at x = -1, -0.95, -0.9, and the map ends at x = -0.85, y = 2.1.
    let at = |x: f64, y: f64| cm.cost_at(Point::new(x, y));
    assert_eq!(at(-0.975, 2.025), Some(253));
    assert_eq!(at(-0.925, 2.025), Some(254));
    assert_eq!(at(-0.875, 2.025), Some(255));
    assert_eq!(at(-0.975, 2.075), Some(0));
    assert_eq!(at(-0.925, 2.075), Some(100));
    assert_eq!(at(-0.86, 2.09), Some(252));
    assert_eq!(at(-1.01, 2.025), None);
    assert_eq!(at(-0.975, 1.99), None);
    assert_eq!(at(-0.84, 2.075), None);
    assert_eq!(at(-0.975, 2.11), None);
    // Across the top row, 0.15 long: 0.05 · (0 + 100 + 252).
    let s = cm.segment_integral(Point::new(-1.0, 2.075), Point::new(-0.85, 2.075));
    assert!((s - 0.05 * 352.0).abs() < 1e-9, "{s}");
    // The obstacle grid: 253 and above, at the same placement.
    let grid = cm.obstacle_grid();
    assert_eq!((grid.width(), grid.height()), (3, 2));
    assert_eq!((grid.resolution(), grid.origin()), (0.05, [-1.0, 2.0]));
    assert_eq!(grid.cells(), &[false, false, false, true, true, true]);
    // A `.yml` file too, and the image found beside the YAML whatever the working folder.
    let yml = dir.join("c.yml");
    std::fs::copy(&yaml, &yml).unwrap();
    assert_eq!(CostMap::load(&yml).unwrap(), cm);
    // As an occupancy map the same YAML is Nav2's raw occupancy: 0 free, 100 occupied,
    // 252-255 unknown (an obstacle by default).
    let map = ObstacleMap::load(&yaml).unwrap();
    let occ = map.occupancy().unwrap();
    assert_eq!((occ.resolution(), occ.origin()), (0.05, [-1.0, 2.0]));
    assert_eq!(occ.cells(), &[false, true, true, true, true, true]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_cost_map_yaml_of_another_mode_is_refused_naming_the_mode() {
    for (name, mode_line, mode, default_note) in [
        ("trinary", "mode: trinary\n", RosMode::Trinary, true),
        ("scale", "mode: scale\n", RosMode::Scale, false),
        ("none", "", RosMode::Trinary, true),
    ] {
        let (dir, yaml) = yaml_dir(&format!("mode-{name}"), &format!("{PLACED}{mode_line}"));
        let e = CostMap::load(&yaml).unwrap_err();
        assert!(
            matches!(&e, MapError::CostMapMode { path, mode: m } if *path == yaml && *m == mode),
            "{e:?}"
        );
        let text = e.to_string();
        assert!(
            text.contains(&format!("the cost map YAML {}", yaml.display()))
                && text.contains(&format!("has mode `{mode}`"))
                && text.contains("a cost map YAML needs `mode: raw`"),
            "{text}"
        );
        assert_eq!(
            text.contains("default when there is no `mode`"),
            default_note,
            "{text}"
        );
        // The same YAML is an occupancy map.
        assert!(ObstacleMap::load(&yaml).is_ok());
        std::fs::remove_dir_all(&dir).unwrap();
    }
    // A mode map_server does not have is the parser's error, which lists the modes.
    let (dir, yaml) = yaml_dir("mode-bogus", &format!("{PLACED}mode: cost\n"));
    let e = CostMap::load(&yaml).unwrap_err();
    assert!(matches!(e, MapError::UnsupportedRos { .. }), "{e:?}");
    assert!(
        e.to_string().contains("mode `cost`") && e.to_string().contains("`raw`"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sixteen_bit_and_colour_pngs_are_no_cost_maps() {
    let dir = tmp("png-kinds");
    let l16 = image::ImageBuffer::<image::Luma<u16>, _>::from_raw(2, 1, vec![7u16, 254]).unwrap();
    write_png(image::DynamicImage::ImageLuma16(l16), &dir.join("l16.png"));
    let rgb = image::RgbImage::from_raw(2, 1, vec![7, 7, 7, 254, 254, 254]).unwrap();
    write_png(image::DynamicImage::ImageRgb8(rgb), &dir.join("rgb.png"));
    let la = image::GrayAlphaImage::from_raw(2, 1, vec![7, 255, 254, 255]).unwrap();
    write_png(image::DynamicImage::ImageLumaA8(la), &dir.join("la.png"));
    let grey = image::GrayImage::from_raw(2, 1, vec![7, 254]).unwrap();
    write_png(image::DynamicImage::ImageLuma8(grey), &dir.join("grey.png"));
    assert_eq!(
        CostMap::load(dir.join("grey.png")).unwrap().cells(),
        &[7, 254]
    );
    for (file, words) in [
        ("l16.png", "16-bit grey (L16)"),
        ("rgb.png", "8-bit colour (Rgb8)"),
        ("la.png", "8-bit grey with alpha (La8)"),
    ] {
        let image = dir.join(file);
        // Loaded directly and through a raw YAML, which the message then names too.
        let yaml = dir.join(format!("{file}.yaml"));
        std::fs::write(&yaml, format!("image: {file}\n{PLACED}mode: raw\n")).unwrap();
        for (source, via_yaml) in [(&image, false), (&yaml, true)] {
            let e = CostMap::load(source).unwrap_err();
            assert!(
                matches!(&e, MapError::BadCostMap { path, .. } if *path == image),
                "{e:?}"
            );
            let text = e.to_string();
            assert!(
                text.contains(&image.display().to_string())
                    && text.contains("a cost map is an 8-bit grey image")
                    && text.contains(&format!("this one is {words}")),
                "{text}"
            );
            assert_eq!(
                text.contains(&format!("cost map YAML {}", yaml.display())),
                via_yaml,
                "{text}"
            );
        }
    }
    // A PGM of another maxval than 255 would be rescaled: refused.
    std::fs::write(dir.join("m100.pgm"), b"P5\n2 1\n100\n\x07\x64").unwrap();
    let e = CostMap::load(dir.join("m100.pgm")).unwrap_err().to_string();
    assert!(e.contains("maxval 100") && e.contains("8-bit grey"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_cost_map_yaml_is_checked_like_a_map_yaml() {
    let check = |name: &str, rest: &str, want: &dyn Fn(&MapError) -> bool, words: &[&str]| {
        let (dir, yaml) = yaml_dir(name, rest);
        let e = CostMap::load(&yaml).unwrap_err();
        let text = e.to_string();
        assert!(want(&e), "{name}: {e:?}");
        for w in words {
            assert!(text.contains(w), "{name}: {text}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    };
    // An unknown key, by name, with the keys allowed.
    check(
        "unknown-key",
        &format!("{PLACED}mode: raw\ncost_scale: 2\n"),
        &|e| matches!(e, MapError::Yaml { .. }),
        &["unknown key `cost_scale`", "`mode`", "`resolution`"],
    );
    check(
        "bad-resolution",
        "resolution: 0\norigin: [-1, 2, 0]\nmode: raw\n",
        &|e| matches!(e, MapError::BadResolution { value } if *value == 0.0),
        &["resolution 0"],
    );
    check(
        "bad-origin",
        "resolution: 0.05\norigin: [-1, .nan, 0]\nmode: raw\n",
        &|e| matches!(e, MapError::BadOrigin { .. }),
        &["map origin"],
    );
    check(
        "yaw",
        "resolution: 0.05\norigin: [-1, 2, 0.5]\nmode: raw\n",
        &|e| matches!(e, MapError::UnsupportedRos { .. }),
        &["yaw = 0.5"],
    );
    check(
        "no-resolution",
        "origin: [-1, 2, 0]\nmode: raw\n",
        &|e| matches!(e, MapError::Yaml { .. }),
        &["missing `resolution`"],
    );
    // A missing image: the YAML and the image it names (relative to the YAML's folder).
    let dir = tmp("missing-image");
    let yaml = dir.join("c.yaml");
    std::fs::write(&yaml, format!("image: gone.png\n{PLACED}mode: raw\n")).unwrap();
    let e = CostMap::load(&yaml).unwrap_err();
    assert!(
        matches!(&e, MapError::MissingRosImage { yaml: y, image } if *y == yaml && *image == dir.join("gone.png")),
        "{e:?}"
    );
    assert!(CostMap::load(dir.join("none.yaml"))
        .unwrap_err()
        .to_string()
        .contains("not found"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_cost_map_of_another_size_than_the_map_is_refused() {
    let cm = CostMap::new(3, 2, CELLS.to_vec(), 1.0, [0.0, 0.0]).unwrap();
    let same = OccupancyGrid::new(3, 2, vec![false; 6], 0.5, [4.0, 4.0]).unwrap();
    assert!(cm.check_same_size(&same, "c.yaml").is_ok());
    for (w, h) in [(2, 3), (3, 3), (4, 2)] {
        let grid = OccupancyGrid::new(w, h, vec![false; w * h], 1.0, [0.0, 0.0]).unwrap();
        let e = cm
            .check_same_size(&grid, Path::new("maps/c.yaml"))
            .unwrap_err();
        assert!(
            matches!(
                e,
                MapError::CostMapSize { width: 3, height: 2, map_width, map_height, .. }
                    if (map_width, map_height) == (w, h)
            ),
            "{e:?}"
        );
        assert_eq!(
            e.to_string(),
            format!(
                "the cost map maps/c.yaml is 3 x 2 cells, the map {w} x {h}: they must be the same size"
            )
        );
    }
}
