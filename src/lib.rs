//! # imoabc
//!
//! Multi-objective bee-colony path planning for mobile robots, after "Improved
//! multi-objective artificial bee colony algorithm-based path planning for mobile
//! robots" (IMOABC), and beyond it.
//!
//! This facade joins the optimizers of [`imoabc_core`] (re-exported as [`core`]) with the
//! obstacle maps of [`imoabc_geometry`] (re-exported as [`geometry`]), and runs the
//! paper's experiments.

pub use imoabc_core as core;
pub use imoabc_geometry as geometry;

pub mod algorithm;
pub mod experiments;
pub mod planner;
pub mod reference;
pub mod render;
pub mod roadmap;
