//! The checks of configuration values shared by the optimizers' `validate`.

use crate::error::{Error, Result};

/// `Ok` when `p` is in `[0, 1]` (NaN is not), an `InvalidConfig` naming `name` otherwise.
pub(crate) fn check_probability(name: &str, p: f64) -> Result<()> {
    if (0.0..=1.0).contains(&p) {
        Ok(())
    } else {
        Err(Error::InvalidConfig(format!(
            "{name} must be in [0, 1], got {p}"
        )))
    }
}

/// `Ok` when `v` is finite and `>= 0`, an `InvalidConfig` naming `name` otherwise.
pub(crate) fn check_non_negative(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidConfig(format!(
            "{name} must be finite and >= 0, got {v}"
        )))
    }
}
