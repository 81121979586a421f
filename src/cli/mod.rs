//! Subcommands of the `imoabc` binary, one module each, and the helpers they share.

pub mod bundled;
pub mod costmap;
pub mod costmap_experiment;
pub mod limits;
pub mod map;
pub mod plan;
pub mod reference;
pub mod reproduce;
pub mod scen;
pub mod uf;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use imoabc::algorithm::AlgorithmKind;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::Path;

/// The error every subcommand returns: printed by `main` as one line.
pub type CliError = Box<dyn std::error::Error + Send + Sync>;

/// The value parser of every `--algorithm` option: exactly the names of `kinds` (from
/// [`AlgorithmKind::EVERY`] or [`AlgorithmKind::MULTI_OBJECTIVE`]), which clap prints as
/// `[possible values: ...]` in `--help` and in the error for any other name. Help text,
/// validation and the README check (`tests/docs_promises.rs`) thus share one list.
pub fn algorithm_parser(
    kinds: &'static [AlgorithmKind],
) -> impl TypedValueParser<Value = AlgorithmKind> {
    PossibleValuesParser::new(kinds.iter().map(|k| k.name()))
        .try_map(|name| name.parse::<AlgorithmKind>())
}

/// Lets every option that takes a value accept a leading `-` followed by a number, in
/// every subcommand, so that `--safe-distance -1` reaches the option's own validation (one
/// line, exit 1) instead of clap's "unexpected argument '-1'".
pub fn allow_negative_numbers(command: clap::Command) -> clap::Command {
    command
        .mut_args(|arg| {
            if arg.get_action().takes_values() {
                arg.allow_negative_numbers(true)
            } else {
                arg
            }
        })
        .mut_subcommands(allow_negative_numbers)
}

/// `imoabc` followed by `args`, each quoted for a POSIX shell where it needs it: the
/// command line that the PNGs of this run carry (`imoabc::render::set_png_command`).
pub fn command_line(args: impl IntoIterator<Item = std::ffi::OsString>) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || "-_./,:=+@%".contains(c);
    let mut line = String::from("imoabc");
    for arg in args {
        let arg = arg.to_string_lossy();
        line.push(' ');
        if !arg.is_empty() && arg.chars().all(plain) {
            line.push_str(&arg);
        } else {
            line.push('\'');
            line.push_str(&arg.replace('\'', "'\\''"));
            line.push('\'');
        }
    }
    line
}

/// A progress bar on stderr (drawn only when stderr is a terminal).
pub fn progress_bar(total: u64, unit: &str) -> ProgressBar {
    let bar = ProgressBar::new(total);
    let template = format!("{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {unit} (eta {{eta}})");
    if let Ok(style) = ProgressStyle::with_template(&template) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// Writes `value` as pretty JSON to `path`, with the path in any error.
pub fn write_json<T: serde::Serialize>(path: &Path, value: &T) -> Result<(), CliError> {
    write_text(path, &serde_json::to_string_pretty(value)?)
}

/// Writes `text` to `path`, creating its parent folders, with the path in any error.
pub fn write_text(path: &Path, text: &str) -> Result<(), CliError> {
    create_parent(path)?;
    std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(())
}

/// Creates the parent folders of `path`.
pub fn create_parent(path: &Path) -> Result<(), CliError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::command_line;

    #[test]
    fn command_lines_quote_what_a_shell_would_split_or_expand() {
        let args = [
            "plan",
            "--png",
            "docs/plan-map1.png",
            "--start",
            "1.5,2",
            "a b",
            "it's",
            "",
        ];
        assert_eq!(
            command_line(args.map(std::ffi::OsString::from)),
            "imoabc plan --png docs/plan-map1.png --start 1.5,2 'a b' 'it'\\''s' ''"
        );
    }
}
