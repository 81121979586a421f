//! Size limits from the environment: a user with a map or colony larger than the defaults
//! raises the limits for one run without a code change.

use super::CliError;

/// The `--help` text that names the variables.
pub const ENV_HELP: &str = "\
Environment (size limits checked before anything is allocated; raise them for bigger maps or runs):
  IMOABC_MAX_CELLS              cells of an image, ROS or Moving AI map [default: 268435456]
  IMOABC_MAX_POLYGONS           polygons of a polygon map [default: 1048576]
  IMOABC_MAX_POLYGON_VERTICES   vertices of a polygon map [default: 16777216]
  IMOABC_MAX_POPULATION_VALUES  colony x decision variables of a run [default: 134217728]";

/// Applies the `IMOABC_MAX_*` variables that are set; a value that is not a positive
/// integer is an error naming the variable.
pub fn from_env() -> Result<(), CliError> {
    apply(|name| std::env::var(name).ok())
}

/// [`from_env`] over any lookup (testable without touching the process environment).
fn apply(lookup: impl Fn(&str) -> Option<String>) -> Result<(), CliError> {
    let read = |name: &str, default: usize| -> Result<usize, CliError> {
        match lookup(name) {
            None => Ok(default),
            Some(text) => match text.trim().parse::<usize>() {
                Ok(n) if n > 0 => Ok(n),
                _ => Err(format!("{name} must be a positive integer, got {text:?}").into()),
            },
        }
    };
    let current = imoabc_geometry::limits();
    let limits = imoabc_geometry::Limits {
        max_cells: read("IMOABC_MAX_CELLS", current.max_cells)?,
        max_polygons: read("IMOABC_MAX_POLYGONS", current.max_polygons)?,
        max_polygon_vertices: read("IMOABC_MAX_POLYGON_VERTICES", current.max_polygon_vertices)?,
    };
    let population = read(
        "IMOABC_MAX_POPULATION_VALUES",
        imoabc_core::max_population_values(),
    )?;
    imoabc_geometry::limits::set(limits);
    imoabc_core::set_max_population_values(population);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_value_names_the_variable_and_changes_nothing() {
        let before = imoabc_geometry::limits();
        let err = apply(|n| (n == "IMOABC_MAX_POLYGONS").then(|| "-3".to_string())).unwrap_err();
        assert_eq!(
            err.to_string(),
            "IMOABC_MAX_POLYGONS must be a positive integer, got \"-3\""
        );
        assert_eq!(imoabc_geometry::limits(), before);
    }

    #[test]
    fn the_help_states_the_library_defaults() {
        for (name, value) in [
            ("IMOABC_MAX_CELLS", imoabc_geometry::MAX_CELLS),
            ("IMOABC_MAX_POLYGONS", imoabc_geometry::MAX_POLYGONS),
            (
                "IMOABC_MAX_POLYGON_VERTICES",
                imoabc_geometry::MAX_POLYGON_VERTICES,
            ),
            (
                "IMOABC_MAX_POPULATION_VALUES",
                imoabc_core::MAX_POPULATION_VALUES,
            ),
        ] {
            let line = ENV_HELP.lines().find(|l| l.trim_start().starts_with(name));
            let line = line.unwrap_or_else(|| panic!("{name} missing from the help"));
            assert!(line.ends_with(&format!("[default: {value}]")), "{line}");
        }
    }
}
