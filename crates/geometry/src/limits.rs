//! The size limits checked before a map is allocated, and how to raise (or lower) them.
//!
//! Every loader checks the declared size of its input against these limits before it
//! allocates anything of that size, so a hostile or mistaken file is a
//! [`MapError::TooLarge`](crate::MapError::TooLarge) instead of an aborted process. The
//! defaults ([`MAX_CELLS`], [`MAX_POLYGONS`], [`MAX_POLYGON_VERTICES`]) fit a 16384 × 16384 map in a few
//! GiB. A user with a bigger map raises them for the whole process, the way Pillow's
//! `Image.MAX_IMAGE_PIXELS` works:
//!
//! ```
//! use imoabc_geometry::{limits, Limits};
//! let before = limits();
//! limits::set(Limits { max_cells: 1 << 30, ..before });
//! assert_eq!(limits().max_cells, 1 << 30);
//! limits::set(before);
//! ```
//!
//! The limits are process-wide (atomics): set them once at start-up, before loading maps.
//! The command line reads `IMOABC_MAX_CELLS`, `IMOABC_MAX_POLYGONS` and
//! `IMOABC_MAX_POLYGON_VERTICES` from the environment; Python has `pyimoabc.set_limits`.

use std::sync::atomic::{AtomicUsize, Ordering};

/// The largest map accepted, in cells (`width × height`): 2^28 = 268,435,456, e.g.
/// 16384 × 16384 pixels. Images, ROS maps, Moving AI maps and masks over this are refused
/// with [`MapError::TooLarge`](crate::MapError::TooLarge) before any buffer of that size
/// is allocated (for images, from the header alone, before decoding). A default: [`set`]
/// changes it.
pub const MAX_CELLS: usize = 1 << 28;

/// The most obstacle polygons a polygon map may have: 2^20 = 1,048,576.
pub const MAX_POLYGONS: usize = 1 << 20;

/// The most vertices a polygon map may have, over all rings of all polygons:
/// 2^24 = 16,777,216.
pub const MAX_POLYGON_VERTICES: usize = 1 << 24;

/// The size limits of map loading (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// The most cells (`width × height`) of an image, ROS, Moving AI or mask map.
    pub max_cells: usize,
    /// The most polygons of a polygon map.
    pub max_polygons: usize,
    /// The most vertices over all rings of a polygon map.
    pub max_polygon_vertices: usize,
}

impl Default for Limits {
    /// The documented defaults: [`MAX_CELLS`], [`MAX_POLYGONS`], [`MAX_POLYGON_VERTICES`].
    fn default() -> Self {
        Self {
            max_cells: MAX_CELLS,
            max_polygons: MAX_POLYGONS,
            max_polygon_vertices: MAX_POLYGON_VERTICES,
        }
    }
}

static CELLS: AtomicUsize = AtomicUsize::new(MAX_CELLS);
static POLYGONS: AtomicUsize = AtomicUsize::new(MAX_POLYGONS);
static VERTICES: AtomicUsize = AtomicUsize::new(MAX_POLYGON_VERTICES);

/// The limits in force now.
pub fn current() -> Limits {
    Limits {
        max_cells: CELLS.load(Ordering::Relaxed),
        max_polygons: POLYGONS.load(Ordering::Relaxed),
        max_polygon_vertices: VERTICES.load(Ordering::Relaxed),
    }
}

/// Replaces the limits for the whole process.
pub fn set(limits: Limits) {
    CELLS.store(limits.max_cells, Ordering::Relaxed);
    POLYGONS.store(limits.max_polygons, Ordering::Relaxed);
    VERTICES.store(limits.max_polygon_vertices, Ordering::Relaxed);
}
