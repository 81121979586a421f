//! # imoabc
//!
//! Multi-objective bee-colony path planning for mobile robots, after "Improved
//! multi-objective artificial bee colony algorithm-based path planning for mobile
//! robots" (IMOABC), and beyond it.
//!
//! This facade joins the optimizers of [`imoabc_core`] (re-exported as [`core`]) with the
//! obstacle maps of [`imoabc_geometry`] (re-exported as [`geometry`]). The paper's
//! experiments are in [`dev`], which is not part of the stable API.
//!
//! ## Cargo features
//! | feature  | default | what it adds |
//! |----------|---------|--------------|
//! | `cli`    | yes     | the `imoabc` command-line tool (clap, indicatif); implies `render` |
//! | `render` | yes (through `cli`) | the `render` module: pictures of maps, routes, fronts and box plots (plotters, image) |
//!
//! A library user who wants neither writes `imoabc = { version = "0.1", default-features = false }`
//! (or `cargo add imoabc --no-default-features`): the planner, the reference front and the
//! experiments ([`dev`]) stay, without clap, indicatif or plotters in the build.
//!
//! ## Example
//! ```no_run
//! use imoabc::geometry::ObstacleMap;
//! use imoabc::planner::Planner;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let map = ObstacleMap::load("maps/map2.bmp")?;
//! let result = Planner::new(&map).start([0.0, 100.0]).goal([100.0, 0.0]).seed(7).plan()?;
//! for route in &result.routes {
//!     println!("{:.2} {:.3} {:.4}", route.length, route.safety, route.membership);
//! }
//! # Ok(())
//! # }
//! ```
//! `examples/plan.rs` and `examples/custom_problem.rs` are complete programs
//! (`cargo run --release --example plan`).

#![warn(missing_docs)]
#![cfg_attr(docsrs, feature(doc_cfg))]

pub use imoabc_core as core;
pub use imoabc_geometry as geometry;

pub mod algorithm;
pub mod dev;
mod named;
pub mod objectives;
pub mod planner;
pub mod reference;
#[cfg(feature = "render")]
#[cfg_attr(docsrs, doc(cfg(feature = "render")))]
pub mod render;
pub mod roadmap;
pub mod route_set;

/// The README's Rust example, compiled as a doctest so that it stays true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
