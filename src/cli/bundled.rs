//! The paper's four bundled maps, embedded in the binary.

use super::CliError;
use imoabc::geometry::{LoadOptions, ObstacleMap};

/// The bundled maps 1–4, embedded in the binary.
pub const BUNDLED_MAPS: [&[u8]; 4] = [
    include_bytes!("../../maps/map1.bmp"),
    include_bytes!("../../maps/map2.bmp"),
    include_bytes!("../../maps/map3.bmp"),
    include_bytes!("../../maps/map4.bmp"),
];

/// The four bundled maps of the paper, decoded.
pub fn bundled_maps() -> Result<Vec<ObstacleMap>, CliError> {
    BUNDLED_MAPS
        .iter()
        .map(|bytes| {
            Ok(ObstacleMap::from_image_bytes(
                bytes,
                &LoadOptions::default(),
            )?)
        })
        .collect()
}
