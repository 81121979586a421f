//! Loading: an [`ObstacleMap`] from a map file (the reader chosen by its extension) or
//! from the encoded text or bytes of one (image, ROS YAML with its image, polygon JSON,
//! Moving AI `.map`).

use std::path::Path;

use super::ObstacleMap;
use crate::error::{memory_path, MapError};
use crate::load::{grid_from_image_bytes, map_kind, read_file, LoadOptions, MapKind};
use crate::movingai::{load_movingai_map, parse_movingai_map};
use crate::polygon::MapJson;
use crate::ros::{grid_from_ros_bytes, load_ros};

impl ObstacleMap {
    /// Loads a map file, choosing the reader by extension: `.bmp`, `.png`, `.pgm` (image with
    /// default [`LoadOptions`]), `.yaml`/`.yml` (ROS map_server), `.json` (polygons, see [`MapJson`]),
    /// `.map` (Moving AI octile grid, see [`movingai`](crate::movingai)).
    pub fn load(path: impl AsRef<Path>) -> Result<Self, MapError> {
        Self::load_with(path, &LoadOptions::default())
    }

    /// Like [`load`](Self::load), with options for images (ignored by YAML, JSON and Moving AI
    /// maps, which carry their own, except [`LoadOptions::unknown`] for ROS YAML maps).
    pub fn load_with(path: impl AsRef<Path>, options: &LoadOptions) -> Result<Self, MapError> {
        let path = path.as_ref();
        match map_kind(path)? {
            MapKind::Image => {
                let bytes = read_file(path)?;
                Ok(Self::from_grid(grid_from_image_bytes(
                    &bytes,
                    options,
                    Some(path),
                )?))
            }
            MapKind::RosYaml => Ok(Self::from_grid(load_ros(path, options.unknown)?)),
            MapKind::MovingAi => Ok(Self::from_grid(load_movingai_map(path)?)),
            MapKind::PolygonJson => {
                let bytes = read_file(path)?;
                let json: MapJson =
                    serde_json::from_slice(&bytes).map_err(|source| MapError::Json {
                        path: path.to_path_buf(),
                        source,
                    })?;
                Self::from_map_json(&json)
            }
        }
    }

    /// Builds a map from image bytes (BMP, PNG or PGM, detected from the content), e.g. from
    /// `include_bytes!`.
    pub fn from_image_bytes(bytes: &[u8], options: &LoadOptions) -> Result<Self, MapError> {
        Ok(Self::from_grid(grid_from_image_bytes(
            bytes, options, None,
        )?))
    }

    /// Builds a map from polygon JSON text (the format of [`MapJson`]).
    pub fn from_json_str(text: &str) -> Result<Self, MapError> {
        let json: MapJson = serde_json::from_str(text).map_err(|source| MapError::Json {
            path: memory_path(),
            source,
        })?;
        Self::from_map_json(&json)
    }

    /// Builds a map from a ROS map_server YAML text and the bytes of its image (PGM, PNG or
    /// BMP), without the file system: the YAML's `image` field must be present but is not
    /// opened. The same checks as [`load`](Self::load) of a `.yaml` file apply.
    pub fn from_ros_yaml_bytes(yaml: &str, image: &[u8]) -> Result<Self, MapError> {
        Ok(Self::from_grid(grid_from_ros_bytes(yaml, image)?))
    }

    /// Builds a map from the text of a Moving AI octile `.map` file (see the [`movingai`]
    /// module for the format and the cell convention).
    ///
    /// [`movingai`]: crate::movingai
    pub fn from_movingai_str(text: &str) -> Result<Self, MapError> {
        Ok(Self::from_grid(parse_movingai_map(text)?))
    }
}
