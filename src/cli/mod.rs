//! Subcommands of the `imoabc` binary, one module each.

pub mod map;
pub mod uf;

/// The error every subcommand returns: printed by `main` as one line.
pub type CliError = Box<dyn std::error::Error + Send + Sync>;
