//! `imoabc uf`: a bee colony on a CEC 2009 UF problem.

use super::CliError;

/// Arguments of `imoabc uf`.
#[derive(clap::Args, Debug)]
pub struct UfArgs {
    /// The problem, uf1 ... uf10.
    #[arg(long, default_value = "uf1")]
    pub problem: String,
}

/// Runs `imoabc uf`.
pub fn run(_args: &UfArgs) -> Result<(), CliError> {
    Err("not implemented yet".into())
}
