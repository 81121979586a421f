//! Reading maps from files and bytes: images (BMP, PNG, PGM) into occupancy grids, and the
//! choice of reader by file extension.

use std::path::{Path, PathBuf};

use image::{DynamicImage, GenericImageView};

use crate::error::{memory_path, MapError};
use crate::grid::OccupancyGrid;
#[cfg(doc)]
use crate::limits::MAX_CELLS;

/// What the *unknown* cells of a ROS map_server map are: those whose occupancy lies
/// between `free_thresh` and `occupied_thresh` (the grey of unexplored space).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Unknown {
    /// Obstacles (map_server's and Nav2's default for planning): no route enters them.
    #[default]
    Obstacle,
    /// Free space.
    Free,
}

impl std::str::FromStr for Unknown {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.to_ascii_lowercase().as_str() {
            "obstacle" => Ok(Self::Obstacle),
            "free" => Ok(Self::Free),
            _ => Err(format!(
                "unknown cells are \"obstacle\" or \"free\", got '{s}'"
            )),
        }
    }
}

/// How an image is turned into an occupancy grid.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadOptions {
    /// A pixel is an obstacle when its luminance (0–255) is strictly below this. Default 128.
    pub threshold: u8,
    /// World units per pixel. Default 1.
    pub resolution: f64,
    /// World position of the image's bottom-left corner. Default `[0, 0]`.
    pub origin: [f64; 2],
    /// What a ROS map's unknown cells are (the one option a ROS YAML map takes; the
    /// others come from the YAML). Default [`Unknown::Obstacle`].
    pub unknown: Unknown,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            threshold: 128,
            resolution: 1.0,
            origin: [0.0, 0.0],
            unknown: Unknown::Obstacle,
        }
    }
}

/// The kind of map file, from its extension ([`map_kind`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapKind {
    /// A raster image.
    Image,
    /// A ROS map_server YAML file.
    RosYaml,
    /// A polygon JSON file.
    PolygonJson,
    /// A Moving AI octile `.map` file.
    MovingAi,
}

/// Classifies a path by its (case-insensitive) extension, as
/// [`ObstacleMap::load`](crate::ObstacleMap::load) does; only [`MapKind::Image`] takes
/// [`LoadOptions`].
pub fn map_kind(path: &Path) -> Result<MapKind, MapError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    match ext.as_deref() {
        Some("bmp" | "png" | "pgm" | "pbm" | "ppm" | "pnm") => Ok(MapKind::Image),
        Some("yaml" | "yml") => Ok(MapKind::RosYaml),
        Some("json") => Ok(MapKind::PolygonJson),
        Some("map") => Ok(MapKind::MovingAi),
        _ => Err(MapError::UnsupportedFormat {
            path: path.to_path_buf(),
        }),
    }
}

/// Reads a whole file, mapping "not found" to its own error.
pub(crate) fn read_file(path: &Path) -> Result<Vec<u8>, MapError> {
    std::fs::read(path).map_err(|source| {
        if source.kind() == std::io::ErrorKind::NotFound {
            MapError::NotFound {
                path: path.to_path_buf(),
            }
        } else {
            MapError::Io {
                path: path.to_path_buf(),
                source,
            }
        }
    })
}

/// Decodes image bytes (format guessed from the content).
///
/// The dimensions are read from the header first: an empty image is
/// [`MapError::EmptyImage`] and one over the cell limit ([`MAX_CELLS`] by default) pixels
/// is [`MapError::TooLarge`], both before the pixel buffer is allocated. Decoding then runs
/// under a memory limit (the `image` crate's 512 MiB, grown with a raised cell limit), so a
/// huge 16-bit colour image is an error, not an abort.
pub(crate) fn decode_image(bytes: &[u8], path: &Path) -> Result<DynamicImage, MapError> {
    let err = |source| MapError::Image {
        path: path.to_path_buf(),
        source,
    };
    // The decoder's own allocation limit: the image crate's default of 512 MiB, which is
    // 2 bytes a cell of the default cell limit, grown in proportion to a raised limit.
    let mut decoder_limits = image::Limits::default();
    let by_cells = (crate::limits::current().max_cells as u64).saturating_mul(2);
    decoder_limits.max_alloc = Some(decoder_limits.max_alloc.unwrap_or(0).max(by_cells));
    let reader = || {
        let mut r = image::ImageReader::new(std::io::Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|e| err(image::ImageError::IoError(e)))?;
        r.limits(decoder_limits.clone());
        Ok(r)
    };
    let (w, h) = reader()?.into_dimensions().map_err(err)?;
    check_dimensions(w, h, path)?;
    let img = reader()?.decode().map_err(err)?;
    let (w, h) = img.dimensions();
    check_dimensions(w, h, path)?;
    Ok(img)
}

/// An image of `w × h` pixels is neither empty nor over the cell limit ([`MAX_CELLS`] by
/// default).
fn check_dimensions(w: u32, h: u32, path: &Path) -> Result<(), MapError> {
    if w == 0 || h == 0 {
        return Err(MapError::EmptyImage {
            path: path.to_path_buf(),
            width: w,
            height: h,
        });
    }
    let pixels = u64::from(w) * u64::from(h);
    let limit = crate::limits::current().max_cells as u64;
    if pixels > limit {
        return Err(MapError::TooLarge {
            subject: format!("image {} ({w} x {h})", path.display()),
            got: pixels,
            unit: "pixels",
            limit,
        });
    }
    Ok(())
}

/// Turns a decoded image into an obstacle mask (row-major, row 0 = top): a pixel is an
/// obstacle when its luminance is below `threshold`; fully transparent pixels are free.
pub(crate) fn image_mask(img: &DynamicImage, threshold: u8) -> Vec<bool> {
    let la = img.to_luma_alpha8();
    la.pixels().map(|p| p[1] != 0 && p[0] < threshold).collect()
}

/// Reads an image file or bytes into a grid with the given options.
pub(crate) fn grid_from_image_bytes(
    bytes: &[u8],
    options: &LoadOptions,
    path: Option<&Path>,
) -> Result<OccupancyGrid, MapError> {
    let path: PathBuf = path.map_or_else(memory_path, Path::to_path_buf);
    let img = decode_image(bytes, &path)?;
    let mask = image_mask(&img, options.threshold);
    OccupancyGrid::new(
        img.width() as usize,
        img.height() as usize,
        mask,
        options.resolution,
        options.origin,
    )
}
