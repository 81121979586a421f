//! Quality indicators (being written).
