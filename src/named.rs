//! The settings named on the command line and in JSON (algorithms, encodings, presets):
//! their parsing by name.

/// The value of `all` whose `name` is `s`, ignoring ASCII case; else the error
/// `unknown {what} '{s}' (expected {expected})`.
pub(crate) fn parse<T: Copy>(
    all: &[T],
    name: impl Fn(T) -> &'static str,
    s: &str,
    what: &str,
    expected: &str,
) -> Result<T, String> {
    all.iter()
        .copied()
        .find(|&v| name(v).eq_ignore_ascii_case(s))
        .ok_or_else(|| format!("unknown {what} '{s}' (expected {expected})"))
}
