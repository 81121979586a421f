//! ROS map_server / Nav2 map YAML files.
//!
//! Fields read: `image` (relative to the YAML file's folder), `resolution`, `origin`
//! (`[x, y, yaw]`; yaw must be 0), `negate`, `occupied_thresh`, `free_thresh` and `mode`
//! (`trinary`, the default, or `scale`). A cell's occupancy follows map_server: the mean of
//! its channels `m` (alpha included in trinary mode, as map_server does), `m ← 255 − m` when
//! `negate`, `occ = (255 − m) / 255`; `occ > occupied_thresh` is occupied, `occ < free_thresh`
//! free, anything else unknown. Occupied and unknown cells are obstacles. The bottom-left
//! corner of the image sits at `origin`, and each pixel is `resolution` wide.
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
    /// Whether alpha is averaged in (trinary mode) or not (scale mode).
    pub trinary: bool,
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
    let trinary = match get("mode").map(|m| m.as_str()) {
        None | Some(Some("trinary")) => true,
        Some(Some("scale")) => false,
        Some(Some(other)) => {
            return Err(MapError::UnsupportedRos {
                path: path.to_path_buf(),
                what: format!("mode `{other}`; only `trinary` and `scale` are supported"),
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
        trinary,
    })
}

/// map_server's obstacle mask of an image (row-major, row 0 = top).
pub(crate) fn ros_mask(img: &DynamicImage, meta: &RosMapMeta, unknown: Unknown) -> Vec<bool> {
    use image::ColorType as C;
    let obstacle = |sum: u32, n: u32| {
        let mut avg = f64::from(sum) / f64::from(n);
        if meta.negate {
            avg = 255.0 - avg;
        }
        let occ = (255.0 - avg) / 255.0;
        // map_server's trinary rule: occupied above occupied_thresh, free below
        // free_thresh, unknown between (an obstacle unless asked otherwise).
        if occ > meta.occupied_thresh || occ.is_nan() {
            true
        } else if occ < meta.free_thresh {
            false
        } else {
            unknown == Unknown::Obstacle
        }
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
                if meta.trinary {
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
                if meta.trinary {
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

/// Loads a ROS map YAML file and its image into a grid.
pub(crate) fn load_ros(path: &Path, unknown: Unknown) -> Result<OccupancyGrid, MapError> {
    let bytes = read_file(path)?;
    let text =
        String::from_utf8(bytes).map_err(|_| yaml_err(path, "the file is not UTF-8 text"))?;
    let meta = parse_ros_yaml(&text, path)?;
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
    let image_bytes = match read_file(&meta.image) {
        Err(MapError::NotFound { .. }) => {
            return Err(MapError::MissingRosImage {
                yaml: path.to_path_buf(),
                image: meta.image.clone(),
            })
        }
        other => other?,
    };
    grid_from_meta(&meta, &image_bytes, &meta.image, unknown)
}

/// The maxval of a binary or plain PGM/PPM header (`P2`, `P3`, `P5`, `P6`), `None` for
/// other formats or a header that does not parse (the decoder then reports it).
fn pnm_maxval(bytes: &[u8]) -> Option<u32> {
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
