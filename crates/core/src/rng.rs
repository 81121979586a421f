//! The random number generator type of every run, shared by the driver (which seeds and
//! owns it) and the variation operators (which draw from it).

use rand_pcg::Pcg64;

/// The random number generator of every run: PCG-64, seeded from the run's seed.
pub type Rng = Pcg64;
