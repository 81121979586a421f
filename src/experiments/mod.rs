//! The paper's experiments, reproduced.

pub mod paths;
pub mod stats;
pub mod uf;
