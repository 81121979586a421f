//! Not part of the stable API: the independent oracles that the tests, the benches and the
//! experiments of the workspace share. They may change in any release.
//!
//! [`raster_reference`] answers collision, clearance and cost-integral questions by brute
//! force over the raw pixels, sharing no query code with
//! [`ObstacleMap`](crate::ObstacleMap), so that the fast queries can be checked against it.

pub mod raster_reference;
