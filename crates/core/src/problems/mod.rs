//! CEC 2009 UF, ZDT and single-objective test problems (being written).
