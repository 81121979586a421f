//! `imoabc map`: load a map, polygonize its obstacles and report, save or draw them.

use super::{write_text, CliError};
use imoabc::geometry::{LoadOptions, ObstacleMap, Unknown};
use std::path::PathBuf;

/// Arguments of `imoabc map`.
#[derive(clap::Args, Debug)]
pub struct MapArgs {
    /// The map: a BMP/PNG/PGM image, a ROS map YAML or a polygon JSON file.
    pub map: PathBuf,
    /// Write the obstacle polygons (world coordinates) as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Draw the map with the polygons over the pixels as SVG.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// What a ROS map's unknown cells are: obstacle or free.
    #[arg(long, default_value = "obstacle")]
    pub unknown: Unknown,
}

/// Runs `imoabc map`.
pub fn run(args: &MapArgs) -> Result<(), CliError> {
    let options = LoadOptions {
        unknown: args.unknown,
        ..LoadOptions::default()
    };
    let map = ObstacleMap::load_with(&args.map, &options)?;
    println!("{}: {}", args.map.display(), map.summary());
    let write = |path: &PathBuf, text: String| -> Result<(), CliError> {
        write_text(path, &text)?;
        println!("wrote {}", path.display());
        Ok(())
    };
    if let Some(path) = &args.json {
        write(path, map.to_json_string())?;
    }
    if let Some(path) = &args.svg {
        write(path, map.render_svg())?;
    }
    Ok(())
}
