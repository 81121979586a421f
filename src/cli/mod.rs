//! Subcommands of the `imoabc` binary, one module each, and the helpers they share.

pub mod limits;
pub mod map;
pub mod plan;
pub mod reference;
pub mod reproduce;
pub mod scen;
pub mod uf;

use indicatif::{ProgressBar, ProgressStyle};
use std::path::Path;

/// The error every subcommand returns: printed by `main` as one line.
pub type CliError = Box<dyn std::error::Error + Send + Sync>;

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
