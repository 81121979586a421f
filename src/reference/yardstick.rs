//! Which exact front a plan is measured against: the one place that knows which pairs of
//! objectives have one.

/// An exact Pareto front that a plan's routes can be compared with, chosen by the plan's
/// objectives ([`Yardstick::of`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Yardstick {
    /// Length × safety: [`reference_front`](super::reference_front), the shortest route at
    /// each clearance level over the tangent graph.
    LengthSafety,
    /// Length × cost on a cost map: [`grid_front`](super::grid_front), the exact front of
    /// the 8-connected grid (BOA*).
    LengthCost,
}

impl Yardstick {
    /// Every yardstick, in the order messages list them.
    pub const ALL: [Yardstick; 2] = [Yardstick::LengthSafety, Yardstick::LengthCost];

    /// The objectives it measures, in the plan's order.
    pub fn objectives(self) -> [&'static str; 2] {
        match self {
            Yardstick::LengthSafety => ["length", "safety"],
            Yardstick::LengthCost => ["length", "cost"],
        }
    }

    /// The yardstick of a plan over `objectives` (names, in order), or `None` when no exact
    /// front is known for them.
    pub fn of<S: AsRef<str>>(objectives: &[S]) -> Option<Self> {
        Self::ALL.into_iter().find(|y| {
            let names = y.objectives();
            objectives.len() == names.len()
                && objectives.iter().zip(names).all(|(a, b)| a.as_ref() == b)
        })
    }

    /// The pairs that have a yardstick, for messages: "length,safety or length,cost".
    pub fn listed() -> String {
        Self::ALL
            .iter()
            .map(|y| y.objectives().join(","))
            .collect::<Vec<_>>()
            .join(" or ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_pair_of_objectives_has_its_yardstick_in_its_order_only() {
        assert_eq!(
            Yardstick::of(&["length", "safety"]),
            Some(Yardstick::LengthSafety)
        );
        assert_eq!(
            Yardstick::of(&["length", "cost"]),
            Some(Yardstick::LengthCost)
        );
        assert_eq!(Yardstick::of(&["safety", "length"]), None);
        assert_eq!(Yardstick::of(&["length", "safety", "smoothness"]), None);
        assert_eq!(Yardstick::of(&["length"]), None);
        assert_eq!(Yardstick::of::<&str>(&[]), None);
        assert_eq!(Yardstick::listed(), "length,safety or length,cost");
    }
}
