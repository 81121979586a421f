//! ROS map_server / Nav2 map YAML files.
//!
//! Fields read: `image` (relative to the YAML file's folder), `resolution`, `origin`
//! (`[x, y, yaw]`; yaw must be 0), `negate`, `occupied_thresh`, `free_thresh` and `mode`
//! ([`RosMode`]: `trinary`, the default, `scale` or `raw`). In trinary and scale mode a
//! cell's occupancy follows map_server: the mean of its channels `m` (alpha included in
//! trinary mode, as map_server does), `m ← 255 − m` when `negate`, `occ = (255 − m) / 255`;
//! `occ > occupied_thresh` is occupied, `occ < free_thresh` free, anything else unknown.
//! Occupied and unknown cells are obstacles (unless [`Unknown::Free`]). The bottom-left
//! corner of the image sits at `origin`, and each pixel is `resolution` wide.
//!
//! In raw mode the pixel value is the cell value as it is, and `negate` is ignored, as in
//! map_server. For an occupancy map that value is Nav2's occupancy: the mean of the colour
//! channels `v` (alpha ignored), 0–100 the occupancy in percent, any other value (such as
//! 255) unknown; `occ = v / 100` then meets the thresholds as above (with the defaults,
//! 66–100 occupied, 0–19 free, 20–65 unknown), so a raw map of 0, 100 and 255 loads as its
//! trinary picture does. For a cost map ([`CostMap::load`](crate::CostMap::load)) raw mode
//! is the only one accepted: the value of an 8-bit grey pixel is the cell's cost.
//!
//! Checked, each with its own error: `resolution` in [1e-9, 1e6] ([`MapError::BadResolution`]);
//! `origin` a list of 2 or 3 finite numbers within ±1e15 ([`MapError::BadOrigin`]), yaw 0;
//! both thresholds in [0, 1] and `free_thresh < occupied_thresh` ([`MapError::BadThreshold`]);
//! `image` present, not empty, not the YAML file itself nor another YAML file, nor a folder
//! ([`MapError::Yaml`]), and existing ([`MapError::MissingRosImage`]).

use std::path::{Path, PathBuf};

use image::DynamicImage;
use serde_yaml_ng::Value;

use crate::error::MapError;
use crate::grid::OccupancyGrid;
use crate::load::{decode_image, read_file, Unknown};
pub use crate::ros_mode::RosMode;

/// Parsed contents of a ROS map YAML file.
#[derive(Clone, Debug, PartialEq)]
pub struct RosMapMeta {
    /// The image path, resolved against the YAML file's folder.
    pub image: PathBuf,
    /// World units (metres) per pixel.
    pub resolution: f64,
    /// Pose of the lower-left pixel corner: x, y, yaw.
    pub origin: [f64; 3],
    /// Whether white means occupied.
    pub negate: bool,
    /// Occupancy above which a cell is occupied.
    pub occupied_thresh: f64,
    /// Occupancy below which a cell is free.
    pub free_thresh: f64,
    /// How a pixel becomes a cell value (`mode`; [`RosMode::Trinary`] when absent).
    pub mode: RosMode,
}

/// The keys a map_server YAML may have (a misspelt one would silently lose a setting).
pub const ROS_YAML_KEYS: [&str; 7] = [
    "image",
    "resolution",
    "origin",
    "negate",
    "occupied_thresh",
    "free_thresh",
    "mode",
];

fn yaml_err(path: &Path, message: impl Into<String>) -> MapError {
    MapError::Yaml {
        path: path.to_path_buf(),
        message: message.into(),
    }
}

fn number(v: &Value, key: &str, path: &Path) -> Result<f64, MapError> {
    v.as_f64()
        .ok_or_else(|| yaml_err(path, format!("`{key}` must be a number")))
}

/// Parses ROS map YAML text; `path` is the YAML file (used to resolve the image and in errors).
pub fn parse_ros_yaml(text: &str, path: &Path) -> Result<RosMapMeta, MapError> {
    let doc: Value = serde_yaml_ng::from_str(text).map_err(|e| yaml_err(path, e.to_string()))?;
    if !doc.is_mapping() {
        return Err(yaml_err(path, "expected a mapping of `key: value` lines"));
    }
    if let Some(map) = doc.as_mapping() {
        for key in map.keys() {
            let known = key.as_str().is_some_and(|k| ROS_YAML_KEYS.contains(&k));
            if !known {
                let name = key
                    .as_str()
                    .map_or_else(|| format!("{key:?}"), str::to_string);
                return Err(yaml_err(
                    path,
                    format!(
                        "unknown key `{name}`; the keys of a map_server YAML are {}",
                        ROS_YAML_KEYS
                            .iter()
                            .map(|k| format!("`{k}`"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                ));
            }
        }
    }
    let get = |key: &str| doc.get(key);
    let need = |key: &str| get(key).ok_or_else(|| yaml_err(path, format!("missing `{key}`")));

    let image_name = need("image")?
        .as_str()
        .ok_or_else(|| yaml_err(path, "`image` must be a file name"))?;
    if image_name.trim().is_empty() {
        return Err(yaml_err(
            path,
            "`image` is empty; it must name the map image",
        ));
    }
    let dir = path.parent().unwrap_or_else(|| Path::new(""));
    let image = dir.join(image_name);
    if image == path {
        return Err(yaml_err(
            path,
            format!("`image: {image_name}` names this YAML file itself; it must name the map image (.pgm, .png or .bmp)"),
        ));
    }
    if crate::load::map_kind(&image).is_ok_and(|k| k == crate::load::MapKind::RosYaml) {
        return Err(yaml_err(
            path,
            format!("`image: {image_name}` names a YAML file; it must name the map image (.pgm, .png or .bmp)"),
        ));
    }

    let resolution = number(need("resolution")?, "resolution", path)?;
    crate::grid::check_resolution(resolution)?;

    let origin_v = need("origin")?
        .as_sequence()
        .ok_or_else(|| yaml_err(path, "`origin` must be a list [x, y, yaw]"))?;
    if !(2..=3).contains(&origin_v.len()) {
        return Err(yaml_err(path, "`origin` must be a list [x, y, yaw]"));
    }
    let mut origin = [0.0; 3];
    for (o, v) in origin.iter_mut().zip(origin_v) {
        *o = number(v, "origin", path)?;
    }
    crate::grid::check_origin([origin[0], origin[1]])?;
    if !origin[2].is_finite() {
        return Err(yaml_err(
            path,
            format!("`origin` yaw {} is not a finite number", origin[2]),
        ));
    }
    if origin[2] != 0.0 {
        return Err(MapError::UnsupportedRos {
            path: path.to_path_buf(),
            what: format!(
                "rotated map origin (yaw = {}); only yaw 0 is supported",
                origin[2]
            ),
        });
    }

    let negate = match get("negate") {
        None => false,
        Some(Value::Bool(b)) => *b,
        Some(v) => match v.as_i64() {
            Some(0) => false,
            Some(1) => true,
            _ => return Err(yaml_err(path, "`negate` must be 0 or 1")),
        },
    };
    let occupied_thresh = match get("occupied_thresh") {
        Some(v) => number(v, "occupied_thresh", path)?,
        None => 0.65,
    };
    let free_thresh = match get("free_thresh") {
        Some(v) => number(v, "free_thresh", path)?,
        None => 0.196,
    };
    for (name, value) in [
        ("occupied_thresh", occupied_thresh),
        ("free_thresh", free_thresh),
    ] {
        if !(0.0..=1.0).contains(&value) {
            return Err(MapError::BadThreshold {
                name,
                value,
                expected: "it must lie in [0, 1]",
            });
        }
    }
    if free_thresh >= occupied_thresh {
        return Err(MapError::BadThreshold {
            name: "free_thresh",
            value: free_thresh,
            expected: "it must be less than occupied_thresh",
        });
    }
    let mode = match get("mode").map(|m| m.as_str()) {
        None | Some(Some("trinary")) => RosMode::Trinary,
        Some(Some("scale")) => RosMode::Scale,
        Some(Some("raw")) => RosMode::Raw,
        Some(Some(other)) => {
            return Err(MapError::UnsupportedRos {
                path: path.to_path_buf(),
                what: format!("mode `{other}`; only `trinary`, `scale` and `raw` are supported"),
            })
        }
        Some(None) => return Err(yaml_err(path, "`mode` must be a word")),
    };
    Ok(RosMapMeta {
        image,
        resolution,
        origin,
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    })
}

/// map_server's obstacle mask of an image (row-major, row 0 = top).
pub(crate) fn ros_mask(img: &DynamicImage, meta: &RosMapMeta, unknown: Unknown) -> Vec<bool> {
    use image::ColorType as C;
    // map_server's trinary rule: occupied above occupied_thresh, free below free_thresh,
    // unknown between (an obstacle unless asked otherwise).
    let classify = |occ: f64| {
        if occ > meta.occupied_thresh || occ.is_nan() {
            true
        } else if occ < meta.free_thresh {
            false
        } else {
            unknown == Unknown::Obstacle
        }
    };
    if meta.mode == RosMode::Raw {
        return raw_values(img)
            .into_iter()
            .map(|v| {
                if v <= 100 {
                    classify(f64::from(v) / 100.0)
                } else {
                    unknown == Unknown::Obstacle
                }
            })
            .collect();
    }
    let trinary = meta.mode == RosMode::Trinary;
    let obstacle = |sum: u32, n: u32| {
        let mut avg = f64::from(sum) / f64::from(n);
        if meta.negate {
            avg = 255.0 - avg;
        }
        classify((255.0 - avg) / 255.0)
    };
    match img.color() {
        C::L8 | C::L16 => img
            .to_luma8()
            .pixels()
            .map(|p| obstacle(u32::from(p[0]), 1))
            .collect(),
        C::La8 | C::La16 => img
            .to_luma_alpha8()
            .pixels()
            .map(|p| {
                if trinary {
                    obstacle(u32::from(p[0]) + u32::from(p[1]), 2)
                } else {
                    obstacle(u32::from(p[0]), 1)
                }
            })
            .collect(),
        C::Rgba8 | C::Rgba16 | C::Rgba32F => img
            .to_rgba8()
            .pixels()
            .map(|p| {
                let rgb = u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]);
                if trinary {
                    obstacle(rgb + u32::from(p[3]), 4)
                } else {
                    obstacle(rgb, 3)
                }
            })
            .collect(),
        _ => img
            .to_rgb8()
            .pixels()
            .map(|p| obstacle(u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]), 3))
            .collect(),
    }
}

/// The raw-mode value of every pixel (row-major, row 0 = top), as Nav2's map_server takes
/// it: the mean of the colour channels, rounded (alpha ignored; `negate` too).
fn raw_values(img: &DynamicImage) -> Vec<u8> {
    use image::ColorType as C;
    match img.color() {
        C::L8 | C::L16 | C::La8 | C::La16 => img.to_luma_alpha8().pixels().map(|p| p[0]).collect(),
        _ => img
            .to_rgb8()
            .pixels()
            .map(|p| {
                let sum = u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]);
                // The rounded mean of three values of at most 255: at most 255.
                ((sum + 1) / 3) as u8
            })
            .collect(),
    }
}

/// Builds a grid from a ROS map's parsed YAML and its image bytes.
fn grid_from_meta(
    meta: &RosMapMeta,
    image_bytes: &[u8],
    image_path: &Path,
    unknown: Unknown,
) -> Result<OccupancyGrid, MapError> {
    if let Some(maxval) = pnm_maxval(image_bytes).filter(|&m| m != 255) {
        return Err(MapError::UnsupportedRos {
            path: image_path.to_path_buf(),
            what: format!(
                "a PGM image with maxval {maxval}; map_server images are 8-bit, maxval 255"
            ),
        });
    }
    let img = decode_image(image_bytes, image_path)?;
    use image::ColorType as C;
    if matches!(
        img.color(),
        C::L16 | C::La16 | C::Rgb16 | C::Rgba16 | C::Rgb32F | C::Rgba32F
    ) {
        return Err(MapError::UnsupportedRos {
            path: image_path.to_path_buf(),
            what: format!(
                "a {:?} image (16-bit or float); map_server images are 8-bit",
                img.color()
            ),
        });
    }
    let mask = ros_mask(&img, meta, unknown);
    OccupancyGrid::new(
        img.width() as usize,
        img.height() as usize,
        mask,
        meta.resolution,
        [meta.origin[0], meta.origin[1]],
    )
}

/// Builds a grid from ROS map YAML text and the bytes of its image, without touching the
/// file system (the YAML's `image` field must be present but is not opened).
pub(crate) fn grid_from_ros_bytes(yaml: &str, image: &[u8]) -> Result<OccupancyGrid, MapError> {
    let path = crate::error::memory_path();
    let meta = parse_ros_yaml(yaml, &path)?;
    grid_from_meta(&meta, image, &path, Unknown::Obstacle)
}

/// Reads and parses a ROS map YAML file.
pub(crate) fn read_ros_yaml(path: &Path) -> Result<RosMapMeta, MapError> {
    let bytes = read_file(path)?;
    let text =
        String::from_utf8(bytes).map_err(|_| yaml_err(path, "the file is not UTF-8 text"))?;
    parse_ros_yaml(&text, path)
}

/// Reads the image that the ROS map YAML file `path` names (`meta`, its parsed contents):
/// not the YAML file itself, not a folder, and existing ([`MapError::MissingRosImage`]).
pub(crate) fn read_ros_image(path: &Path, meta: &RosMapMeta) -> Result<Vec<u8>, MapError> {
    if let (Ok(a), Ok(b)) = (meta.image.canonicalize(), path.canonicalize()) {
        if a == b {
            return Err(yaml_err(
                path,
                format!(
                    "`image: {}` is this YAML file itself; it must name the map image (.pgm, .png or .bmp)",
                    meta.image.display()
                ),
            ));
        }
    }
    if meta.image.is_dir() {
        return Err(yaml_err(
            path,
            format!(
                "`image: {}` is a folder; it must name the map image (.pgm, .png or .bmp)",
                meta.image.display()
            ),
        ));
    }
    match read_file(&meta.image) {
        Err(MapError::NotFound { .. }) => Err(MapError::MissingRosImage {
            yaml: path.to_path_buf(),
            image: meta.image.clone(),
        }),
        other => other,
    }
}

/// Loads a ROS map YAML file and its image into a grid.
pub(crate) fn load_ros(path: &Path, unknown: Unknown) -> Result<OccupancyGrid, MapError> {
    let meta = read_ros_yaml(path)?;
    let image_bytes = read_ros_image(path, &meta)?;
    grid_from_meta(&meta, &image_bytes, &meta.image, unknown)
}

/// The maxval of a binary or plain PGM/PPM header (`P2`, `P3`, `P5`, `P6`), `None` for
/// other formats or a header that does not parse (the decoder then reports it).
pub(crate) fn pnm_maxval(bytes: &[u8]) -> Option<u32> {
    if bytes.len() < 2 || bytes[0] != b'P' || !matches!(bytes[1], b'2' | b'3' | b'5' | b'6') {
        return None;
    }
    let mut fields = Vec::with_capacity(3);
    let mut i = 2;
    while fields.len() < 3 && i < bytes.len() {
        match bytes[i] {
            b'#' => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            c if c.is_ascii_whitespace() => i += 1,
            c if c.is_ascii_digit() => {
                let start = i;
                while i < bytes.len() && bytes[i].is_ascii_digit() {
                    i += 1;
                }
                fields.push(
                    std::str::from_utf8(&bytes[start..i])
                        .ok()?
                        .parse::<u32>()
                        .ok()?,
                );
            }
            _ => return None,
        }
    }
    fields.get(2).copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The YAML of a 1-pixel-per-metre map of `m.png` at the origin, with `tail` added.
    fn yaml(tail: &str) -> String {
        format!("image: m.png\nresolution: 1\norigin: [0, 0, 0]\n{tail}")
    }

    /// The cells (row 0 = top) of a one-row map of 8-bit grey `values`, its YAML `tail`.
    fn cells(values: &[u8], tail: &str, unknown: Unknown) -> Vec<bool> {
        let mut pgm = format!("P5\n{} 1\n255\n", values.len()).into_bytes();
        pgm.extend_from_slice(values);
        let meta = parse_ros_yaml(&yaml(tail), Path::new("m.yaml")).unwrap();
        let grid = grid_from_meta(&meta, &pgm, Path::new("m.pgm"), unknown).unwrap();
        grid.cells().to_vec()
    }

    #[test]
    fn the_mode_is_parsed_and_raw_is_one() {
        let mode = |tail: &str| parse_ros_yaml(&yaml(tail), Path::new("m.yaml")).map(|m| m.mode);
        assert_eq!(mode("").unwrap(), RosMode::Trinary);
        assert_eq!(mode("mode: trinary\n").unwrap(), RosMode::Trinary);
        assert_eq!(mode("mode: scale\n").unwrap(), RosMode::Scale);
        assert_eq!(mode("mode: raw\n").unwrap(), RosMode::Raw);
        let e = mode("mode: rare\n").unwrap_err().to_string();
        assert!(
            e.contains("mode `rare`") && e.contains("`trinary`, `scale` and `raw`"),
            "{e}"
        );
        assert_eq!(RosMode::Raw.to_string(), "raw");
    }

    #[test]
    fn raw_occupancy_is_the_percentage_against_the_thresholds() {
        // The default thresholds 0.196 and 0.65: 0 and 19 free, 20 and 65 unknown, 66 and
        // 100 occupied; 101, 254 and 255 are no percentages: unknown.
        let values = [0, 19, 20, 65, 66, 100, 101, 254, 255];
        let (f, t) = (false, true);
        assert_eq!(
            cells(&values, "mode: raw\n", Unknown::Obstacle),
            [f, f, t, t, t, t, t, t, t]
        );
        let as_free = [f, f, f, f, t, t, f, f, f];
        assert_eq!(cells(&values, "mode: raw\n", Unknown::Free), as_free);
        // negate plays no part in raw mode.
        assert_eq!(
            cells(&values, "mode: raw\nnegate: 1\n", Unknown::Free),
            as_free
        );
        // The YAML's thresholds do: 0.3 and 0.5 make 20 free and 65 occupied.
        assert_eq!(
            cells(
                &values,
                "mode: raw\noccupied_thresh: 0.5\nfree_thresh: 0.3\n",
                Unknown::Obstacle
            ),
            [f, f, f, t, t, t, t, t, t]
        );
        // The same values in trinary mode are brightness: occupied below 89.25 (0 to 66),
        // unknown up to 205 (100, 101), free above (254, 255).
        assert_eq!(
            cells(&values, "", Unknown::Free),
            [t, t, t, t, t, f, f, f, f]
        );
    }

    #[test]
    fn raw_occupancy_of_colour_is_the_rounded_channel_mean_without_alpha() {
        // (66, 66, 65): mean 65.67, rounded 66, occupied; (66, 65, 65): 65.33, 65, unknown;
        // (30, 0, 0): 10, free; alpha 0 changes nothing.
        let px = [66, 66, 65, 0, 66, 65, 65, 255, 30, 0, 0, 0];
        let img = image::RgbaImage::from_raw(3, 1, px.to_vec()).unwrap();
        let mut png = Vec::new();
        DynamicImage::ImageRgba8(img)
            .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
            .unwrap();
        let grid = grid_from_ros_bytes(&yaml("mode: raw\n"), &png).unwrap();
        assert_eq!(grid.cells(), &[true, true, false]);
        let meta = parse_ros_yaml(&yaml("mode: raw\n"), Path::new("m.yaml")).unwrap();
        let grid = grid_from_meta(&meta, &png, Path::new("m.png"), Unknown::Free).unwrap();
        assert_eq!(grid.cells(), &[true, false, false]);
    }
}
