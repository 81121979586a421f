//! The cost objective: the exact line integral of a cost map along the route.

use super::{Labels, RouteObjective, RouteView};
use imoabc_geometry::{CostMap, ObstacleMap, INSCRIBED};
use std::sync::Arc;

/// The exact line integral of a cost map's cell cost along the driven path
/// ([`CostMap::polyline_integral`]: per segment, the length inside each cell crossed times
/// its cost; a piece along a cell edge takes the mean of the two cells). Minimised.
///
/// The map planned on must hold every cell of cost [`INSCRIBED`] or more as an obstacle,
/// on the same grid ([`ObstacleMap::from_cost_map`] builds it); [`check`](Self::check)
/// refuses any other.
#[derive(Clone, Debug)]
pub struct Cost {
    map: Arc<CostMap>,
}

impl Cost {
    /// The integral of `map`.
    pub fn new(map: Arc<CostMap>) -> Self {
        Self { map }
    }
}

impl RouteObjective for Cost {
    fn name(&self) -> &str {
        "cost"
    }

    fn evaluate(&self, route: &RouteView<'_>) -> f64 {
        self.map.polyline_integral(route.driven())
    }

    fn additive(&self) -> bool {
        true
    }

    fn cost_map(&self) -> Option<&CostMap> {
        Some(&self.map)
    }

    fn check(&self, map: &ObstacleMap) -> Result<(), String> {
        let Some(grid) = map.occupancy() else {
            return Err("the cost objective needs a raster map of the cost map's grid".into());
        };
        let cm = &self.map;
        if (grid.width(), grid.height()) != (cm.width(), cm.height()) {
            return Err(format!(
                "the cost map is {} x {} cells, the map {} x {}: they must be the same size",
                cm.width(),
                cm.height(),
                grid.width(),
                grid.height()
            ));
        }
        if grid.resolution() != cm.resolution() || grid.origin() != cm.origin() {
            return Err(format!(
                "the cost map lies at resolution {} origin {:?}, the map at {} {:?}: they must match",
                cm.resolution(),
                cm.origin(),
                grid.resolution(),
                grid.origin()
            ));
        }
        let untraversable = cm
            .cells()
            .iter()
            .zip(grid.cells())
            .position(|(&c, &o)| c >= INSCRIBED && !o);
        if let Some(i) = untraversable {
            return Err(format!(
                "cell (col {}, row {}) has cost {} (not traversable) but is free in the map: \
                 plan on the cost map's obstacles (cells of cost {INSCRIBED} or more)",
                i % cm.width(),
                i / cm.width(),
                cm.cells()[i]
            ));
        }
        Ok(())
    }

    fn labels(&self) -> Labels {
        Labels::named(self.name()).with_axis("cost: integral of cell cost along the route")
    }
}
