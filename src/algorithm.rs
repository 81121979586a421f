//! Choosing an optimizer by name, and running any of them on any problem.

use imoabc_core::algorithms::{
    Abc, AbcConfig, GridArchiveConfig, Imoabc, ImoabcConfig, ImoabcReading, Moabc, MoabcConfig,
    Mofa, MofaConfig, Mogwo, MogwoConfig, Mopso, MopsoConfig, Nsga2, Nsga2Config,
};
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
    /// NSGA-II (Deb et al. 2002), the baseline every reader expects.
    Nsga2,
    /// MOPSO (Coello, Pulido & Lechuga 2004), a comparison algorithm of the paper.
    Mopso,
    /// MOGWO (Mirjalili et al. 2016), a comparison algorithm of the paper.
    Mogwo,
    /// MOFA (Yang 2013), a comparison algorithm of the paper.
    Mofa,
}

impl AlgorithmKind {
    /// The planner's algorithms (the paper's §4): IMOABC, MOABC, ABC.
    pub const ALL: [AlgorithmKind; 3] = [
        AlgorithmKind::Imoabc,
        AlgorithmKind::Moabc,
        AlgorithmKind::Abc,
    ];

    /// The multi-objective algorithms of the UF comparison (the paper's Table 2 plus
    /// MOABC and NSGA-II).
    pub const MULTI_OBJECTIVE: [AlgorithmKind; 6] = [
        AlgorithmKind::Imoabc,
        AlgorithmKind::Moabc,
        AlgorithmKind::Nsga2,
        AlgorithmKind::Mopso,
        AlgorithmKind::Mogwo,
        AlgorithmKind::Mofa,
    ];

    /// Every algorithm.
    pub const EVERY: [AlgorithmKind; 7] = [
        AlgorithmKind::Imoabc,
        AlgorithmKind::Moabc,
        AlgorithmKind::Abc,
        AlgorithmKind::Nsga2,
        AlgorithmKind::Mopso,
        AlgorithmKind::Mogwo,
        AlgorithmKind::Mofa,
    ];

    /// The lowercase name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            AlgorithmKind::Imoabc => "imoabc",
            AlgorithmKind::Moabc => "moabc",
            AlgorithmKind::Abc => "abc",
            AlgorithmKind::Nsga2 => "nsga2",
            AlgorithmKind::Mopso => "mopso",
            AlgorithmKind::Mogwo => "mogwo",
            AlgorithmKind::Mofa => "mofa",
        }
    }

    /// The names of `kinds`, comma separated (`"imoabc, moabc, abc"`): the one list that
    /// help texts, error messages and documentation checks print, so that they cannot drift
    /// from [`EVERY`](Self::EVERY) and [`MULTI_OBJECTIVE`](Self::MULTI_OBJECTIVE).
    pub fn names(kinds: &[AlgorithmKind]) -> String {
        kinds
            .iter()
            .map(|k| k.name())
            .collect::<Vec<_>>()
            .join(", ")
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
        let expected = format!("one of: {}", Self::names(&Self::EVERY));
        crate::named::parse(&Self::EVERY, Self::name, s, "algorithm", &expected)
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
    /// Which IMOABC reading runs (IMOABC only; its colony is `colony`).
    #[serde(default = "one_coordinate")]
    pub imoabc_reading: ImoabcReading,
}

fn one_coordinate() -> ImoabcReading {
    ImoabcReading::OneCoordinate
}

impl AlgorithmSettings {
    /// The paper's settings for `kind`: colony 100, archive 100, and for IMOABC the
    /// one-coordinate reading ([`ImoabcReading::OneCoordinate`], the planner's and the
    /// paper tables' reading, pinned by their tests). `imoabc uf` picks the anytime
    /// reading (`ImoabcConfig::default()`) with its own `--reading`.
    pub fn new(kind: AlgorithmKind) -> Self {
        Self {
            kind,
            colony: 100,
            archive_capacity: 100,
            imoabc_reading: ImoabcReading::OneCoordinate,
        }
    }

    /// Runs the chosen optimizer on `problem`. Algorithms whose schedules need the run's
    /// length (MOPSO, MOGWO) get the cycle budget of `options` as their horizon.
    pub fn run<P: Problem + ?Sized>(
        &self,
        problem: &P,
        options: &RunOptions,
        observer: Option<&mut dyn Observer>,
    ) -> Result<OptimizationResult> {
        match self.kind {
            AlgorithmKind::Imoabc => {
                let mut config = ImoabcConfig {
                    colony: self.colony,
                    ..self.imoabc_reading.config()
                };
                config.archive.capacity = self.archive_capacity;
                optimize(&Imoabc::new(config), problem, options, observer)
            }
            AlgorithmKind::Moabc => {
                let config = MoabcConfig {
                    colony: self.colony,
                    archive_capacity: self.archive_capacity,
                    ..Default::default()
                };
                optimize(&Moabc::new(config), problem, options, observer)
            }
            AlgorithmKind::Abc => {
                let config = AbcConfig {
                    colony: self.colony,
                    ..Default::default()
                };
                optimize(&Abc::new(config), problem, options, observer)
            }
            AlgorithmKind::Nsga2 => {
                let config = Nsga2Config {
                    population: self.colony,
                    ..Default::default()
                };
                optimize(&Nsga2::new(config), problem, options, observer)
            }
            AlgorithmKind::Mopso => {
                let config = MopsoConfig {
                    swarm: self.colony,
                    archive: GridArchiveConfig::paper(self.archive_capacity, 7),
                    max_cycles_hint: options.termination.max_cycles,
                    ..Default::default()
                };
                optimize(&Mopso::new(config), problem, options, observer)
            }
            AlgorithmKind::Mogwo => {
                let config = MogwoConfig {
                    pack: self.colony,
                    archive: GridArchiveConfig::paper(self.archive_capacity, 10),
                    max_cycles_hint: options.termination.max_cycles,
                };
                optimize(&Mogwo::new(config), problem, options, observer)
            }
            AlgorithmKind::Mofa => {
                let config = MofaConfig {
                    swarm: self.colony,
                    archive_capacity: self.archive_capacity,
                    ..Default::default()
                };
                optimize(&Mofa::new(config), problem, options, observer)
            }
        }
    }
}
