//! The Pareto toolkit shared by every algorithm: dominance, non-dominated sorting,
//! crowding distance, the bounded external archive and fuzzy-membership ranking.

pub mod archive;
pub mod contribution;
pub mod crowding;
pub mod dominance;
pub mod fuzzy;
pub mod sorting;

pub use archive::{Archive, ArchiveConfig};
pub use crowding::crowding_distance;
pub use dominance::{constrained_dominance, pareto_dominates, Dominance};
pub use fuzzy::fuzzy_membership;
pub use sorting::{fast_non_dominated_sort, RankCrowding};
