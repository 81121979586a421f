//! `imoabc map`: load a map and report its polygonization.

use super::CliError;

/// Arguments of `imoabc map`.
#[derive(clap::Args, Debug)]
pub struct MapArgs {
    /// The map: a BMP/PNG/PGM image, a ROS map YAML or a polygon JSON file.
    pub map: std::path::PathBuf,
}

/// Runs `imoabc map`.
pub fn run(_args: &MapArgs) -> Result<(), CliError> {
    Err("not implemented yet".into())
}
