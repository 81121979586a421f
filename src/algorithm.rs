//! Choosing an optimizer by name, and running any of them on any problem.

use imoabc_core::algorithms::{Abc, AbcConfig, Imoabc, ImoabcConfig, Moabc, MoabcConfig};
use imoabc_core::{optimize, Observer, OptimizationResult, Problem, Result, RunOptions};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The optimizers that can be chosen by name (CLI, Python, experiment tables).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AlgorithmKind {
    /// The paper's improved MOABC (§3.1).
    Imoabc,
    /// MOABC (§2.1).
    Moabc,
    /// Single-objective ABC (Karaboga 2005).
    Abc,
}

impl AlgorithmKind {
    /// Every algorithm, in table order.
    pub const ALL: [AlgorithmKind; 3] = [AlgorithmKind::Imoabc, AlgorithmKind::Moabc, AlgorithmKind::Abc];

    /// The lowercase name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            AlgorithmKind::Imoabc => "imoabc",
            AlgorithmKind::Moabc => "moabc",
            AlgorithmKind::Abc => "abc",
        }
    }

    /// `true` for algorithms that optimise several objectives at once.
    pub fn is_multi_objective(self) -> bool {
        !matches!(self, AlgorithmKind::Abc)
    }
}

impl fmt::Display for AlgorithmKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for AlgorithmKind {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| {
                let names: Vec<_> = Self::ALL.iter().map(|k| k.name()).collect();
                format!("unknown algorithm '{s}' (expected one of: {})", names.join(", "))
            })
    }
}

/// The common knobs of every algorithm: colony (population) size; everything else keeps
/// the paper's defaults.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AlgorithmSettings {
    /// Which optimizer.
    pub kind: AlgorithmKind,
    /// Colony / population size (the paper's SN = 100).
    pub colony: usize,
    /// Capacity of the external archive (multi-objective algorithms).
    pub archive_capacity: usize,
}

impl AlgorithmSettings {
    /// The paper's settings for `kind`: colony 100, archive 100.
    pub fn new(kind: AlgorithmKind) -> Self {
        Self { kind, colony: 100, archive_capacity: 100 }
    }

    /// Runs the chosen optimizer on `problem`.
    pub fn run<P: Problem + ?Sized>(
        &self,
        problem: &P,
        options: &RunOptions,
        observer: Option<&mut dyn Observer>,
    ) -> Result<OptimizationResult> {
        match self.kind {
            AlgorithmKind::Imoabc => {
                let mut config = ImoabcConfig { colony: self.colony, ..Default::default() };
                config.archive.capacity = self.archive_capacity;
                optimize(&Imoabc::new(config), problem, options, observer)
            }
            AlgorithmKind::Moabc => {
                let config = MoabcConfig { colony: self.colony, archive_capacity: self.archive_capacity, ..Default::default() };
                optimize(&Moabc::new(config), problem, options, observer)
            }
            AlgorithmKind::Abc => {
                let config = AbcConfig { colony: self.colony, ..Default::default() };
                optimize(&Abc::new(config), problem, options, observer)
            }
        }
    }
}
