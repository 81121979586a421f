//! The paper's experiments, reproduced.

pub mod costmap;
pub mod costmap_fine;
pub mod paths;
pub mod smooth;
pub mod stats;
pub mod uf;
