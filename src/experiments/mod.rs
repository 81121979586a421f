//! The paper's experiments, reproduced.

pub mod uf;
