//! The optimizers: the bee colonies of the paper and the comparison algorithms.

pub mod abc;
mod checks;
pub mod colony;
pub mod grid;
pub mod imoabc;
pub mod mo_colony;
pub mod moabc;
pub mod mofa;
pub mod mogwo;
pub mod mopso;
pub mod nsga2;
pub mod operators;

pub use abc::{Abc, AbcConfig};
pub use colony::IncomparableRule;
pub use grid::{GridArchive, GridArchiveConfig};
pub use imoabc::{Imoabc, ImoabcConfig, ImoabcReading};
pub use mo_colony::{
    EmployedMove, GlobalForm, GuideSelection, OnlookerBase, RateSchedule, RunMoves,
};
pub use moabc::{Moabc, MoabcConfig};
pub use mofa::{Mofa, MofaConfig};
pub use mogwo::{Mogwo, MogwoConfig};
pub use mopso::{Mopso, MopsoConfig};
pub use nsga2::{Nsga2, Nsga2Config};
pub use operators::RunTaper;
