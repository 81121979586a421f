//! The cost-map options shared by `imoabc plan` and `imoabc reference`: a cost map file, or
//! Nav2's inflation of the map.

use super::CliError;
use imoabc::geometry::{map_kind, CostMap, Inflation, MapKind, ObstacleMap};
use std::path::PathBuf;

/// Where the cost map comes from.
#[derive(clap::Args, Debug, Clone)]
pub struct CostMapArgs {
    /// The cost map: an 8-bit grey PGM/PNG whose pixel value is the cost (Nav2's: 253 and
    /// above not traversable), or a ROS map_server YAML with `mode: raw`, of the map's
    /// size; else it is derived from the map by Nav2's inflation.
    #[arg(long)]
    pub costmap: Option<PathBuf>,
    /// The robot's radius for the derived cost map (world units).
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub robot_radius: f64,
    /// How far from obstacles the derived cost map adds cost (world units).
    #[arg(long, default_value_t = 0.55, allow_hyphen_values = true)]
    pub inflation_radius: f64,
    /// How fast the derived cost falls off with distance (per world unit).
    #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
    pub cost_scaling_factor: f64,
}

impl CostMapArgs {
    /// The inflation parameters.
    pub fn inflation(&self) -> Inflation {
        Inflation {
            robot_radius: self.robot_radius,
            inflation_radius: self.inflation_radius,
            cost_scaling_factor: self.cost_scaling_factor,
        }
    }

    /// The cost map of `map`: the `--costmap` file (same size required; an image is placed
    /// on the map's grid, a raw-mode YAML keeps its own resolution and origin, which must
    /// then be the map's), or the map's inflation.
    pub fn cost_map(&self, map: &ObstacleMap) -> Result<CostMap, CliError> {
        let Some(grid) = map.occupancy() else {
            return Err("a cost map needs a raster map (image, ROS or Moving AI)".into());
        };
        match &self.costmap {
            Some(path) => {
                let loaded = CostMap::load(path)?;
                loaded.check_same_size(grid, path)?;
                if map_kind(path).is_ok_and(|k| k == MapKind::RosYaml) {
                    if (loaded.resolution(), loaded.origin()) != (grid.resolution(), grid.origin())
                    {
                        return Err(format!(
                            "the cost map {} lies at resolution {} origin {:?}, the map at {} {:?}: they must match",
                            path.display(),
                            loaded.resolution(),
                            loaded.origin(),
                            grid.resolution(),
                            grid.origin()
                        )
                        .into());
                    }
                    return Ok(loaded);
                }
                Ok(loaded.with_placement(grid.resolution(), grid.origin())?)
            }
            None => Ok(CostMap::inflate(grid, &self.inflation())?),
        }
    }

    /// The map to plan on with a cost objective: the obstacles of `map` and every cell of
    /// the cost map of cost 253 or more.
    pub fn planning_map(map: &ObstacleMap, costs: &CostMap) -> Result<ObstacleMap, CliError> {
        let grid = map
            .occupancy()
            .ok_or("a cost map needs a raster map (image, ROS or Moving AI)")?;
        ObstacleMap::with_cost_map_obstacles(grid, costs)
            .ok_or_else(|| "the cost map and the map differ in size".into())
    }
}
