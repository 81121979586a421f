//! The objectives of one plan, in order.

use super::{Cost, Direction, Labels, Length, RouteObjective, RouteView, Safety, Smoothness};
use imoabc_geometry::CostMap;
use std::sync::Arc;

/// The most objectives a plan takes (the Pareto machinery's hypervolume and pictures
/// handle 2 and 3; a single objective is the length-only ABC baseline).
pub const MAX_OBJECTIVES: usize = 3;

/// Why a list of objectives cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ObjectiveError {
    /// A name that is no built-in.
    #[error("unknown objective '{name}' (the built-ins are length, safety, smoothness and cost)")]
    Unknown {
        /// The name given.
        name: String,
    },
    /// The same name twice.
    #[error("objective '{0}' is given twice")]
    Repeated(String),
    /// No objective, or more than [`MAX_OBJECTIVES`].
    #[error("a plan takes 1 to {MAX_OBJECTIVES} objectives, got {0}")]
    Count(usize),
    /// `cost` named with no cost map to integrate.
    #[error("the cost objective needs a cost map (--costmap FILE, or the inflation of the map)")]
    NoCostMap,
}

/// What the built-in objectives are made from when named.
#[derive(Clone, Debug, Default)]
pub struct Builtins {
    /// The cost map of the `cost` objective.
    pub cost_map: Option<Arc<CostMap>>,
}

impl Builtins {
    /// Whether the built-in objective called `name` (trimmed, any case) is made from the
    /// cost map, so that [`get`](Self::get) needs [`Builtins::cost_map`].
    pub fn needs_cost_map(name: &str) -> bool {
        matches!(Self::key(name).as_str(), "cost")
    }

    /// A name as the built-ins are looked up: trimmed, lower case.
    fn key(name: &str) -> String {
        name.trim().to_ascii_lowercase()
    }

    /// The built-in objective called `name` (trimmed, any case).
    pub fn get(&self, name: &str) -> Result<Arc<dyn RouteObjective>, ObjectiveError> {
        match Self::key(name).as_str() {
            "length" => Ok(Arc::new(Length)),
            "safety" => Ok(Arc::new(Safety)),
            "smoothness" => Ok(Arc::new(Smoothness)),
            "cost" => match &self.cost_map {
                Some(map) => Ok(Arc::new(Cost::new(map.clone()))),
                None => Err(ObjectiveError::NoCostMap),
            },
            other => Err(ObjectiveError::Unknown {
                name: other.to_string(),
            }),
        }
    }
}

/// The objectives of a plan, in order: 1 to [`MAX_OBJECTIVES`] of them, named uniquely.
#[derive(Clone)]
pub struct ObjectiveSet {
    items: Vec<Arc<dyn RouteObjective>>,
}

impl std::fmt::Debug for ObjectiveSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ObjectiveSet({})", self.names().join(","))
    }
}

impl PartialEq for ObjectiveSet {
    /// Sets are equal when they name the same objectives in the same order.
    fn eq(&self, other: &Self) -> bool {
        self.names() == other.names()
    }
}

impl Default for ObjectiveSet {
    /// Length and safety (eq. 4), the planner's default.
    fn default() -> Self {
        Self::length_safety()
    }
}

impl ObjectiveSet {
    /// The objectives `items`, in order.
    pub fn new(items: Vec<Arc<dyn RouteObjective>>) -> Result<Self, ObjectiveError> {
        if items.is_empty() || items.len() > MAX_OBJECTIVES {
            return Err(ObjectiveError::Count(items.len()));
        }
        for (i, a) in items.iter().enumerate() {
            if items[..i].iter().any(|b| b.name() == a.name()) {
                return Err(ObjectiveError::Repeated(a.name().to_string()));
            }
        }
        Ok(Self { items })
    }

    /// Length and safety (eq. 4).
    pub fn length_safety() -> Self {
        Self {
            items: vec![Arc::new(Length), Arc::new(Safety)],
        }
    }

    /// Length, safety and smoothness (total turning).
    pub fn length_safety_smoothness() -> Self {
        Self {
            items: vec![Arc::new(Length), Arc::new(Safety), Arc::new(Smoothness)],
        }
    }

    /// Length alone (the single-objective ABC baseline).
    pub fn length_only() -> Self {
        Self {
            items: vec![Arc::new(Length)],
        }
    }

    /// The built-ins called `names`, in order.
    pub fn from_names<S: AsRef<str>>(
        names: &[S],
        builtins: &Builtins,
    ) -> Result<Self, ObjectiveError> {
        let items = names
            .iter()
            .map(|n| builtins.get(n.as_ref()))
            .collect::<Result<Vec<_>, _>>()?;
        Self::new(items)
    }

    /// The built-ins of a comma-separated list, such as `"length,cost"`.
    pub fn parse(list: &str, builtins: &Builtins) -> Result<Self, ObjectiveError> {
        Self::from_names(&list.split(',').collect::<Vec<_>>(), builtins)
    }

    /// How many objectives.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Always `false`: a set holds at least one objective.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The objectives, in order.
    pub fn iter(&self) -> impl Iterator<Item = &Arc<dyn RouteObjective>> {
        self.items.iter()
    }

    /// Objective `k`.
    pub fn get(&self, k: usize) -> Option<&Arc<dyn RouteObjective>> {
        self.items.get(k)
    }

    /// How pictures name each objective, in order ([`RouteObjective::labels`]).
    pub fn labels(&self) -> Vec<Labels> {
        self.items.iter().map(|o| o.labels()).collect()
    }

    /// The names, in order.
    pub fn names(&self) -> Vec<String> {
        self.items.iter().map(|o| o.name().to_string()).collect()
    }

    /// The names joined by commas, as `--objectives` takes them.
    pub fn name(&self) -> String {
        self.names().join(",")
    }

    /// The position of the objective called `name`.
    pub fn position(&self, name: &str) -> Option<usize> {
        self.items.iter().position(|o| o.name() == name)
    }

    /// The directions, in order.
    pub fn directions(&self) -> Vec<Direction> {
        self.items.iter().map(|o| o.direction()).collect()
    }

    /// The values of `route`, each in its own direction.
    pub fn evaluate(&self, route: &RouteView<'_>) -> Vec<f64> {
        self.items.iter().map(|o| o.evaluate(route)).collect()
    }

    /// The values of `route`, each in its own direction, taking `given[k]` for objective `k`
    /// where it is `Some` (a value a batch call already computed).
    pub fn evaluate_given(&self, route: &RouteView<'_>, given: &[Option<f64>]) -> Vec<f64> {
        self.items
            .iter()
            .enumerate()
            .map(|(k, o)| {
                given
                    .get(k)
                    .copied()
                    .flatten()
                    .unwrap_or_else(|| o.evaluate(route))
            })
            .collect()
    }

    /// The values of `route` as the optimizers see them (all minimised) into `out`.
    pub fn evaluate_minimised(&self, route: &RouteView<'_>, out: &mut [f64]) {
        for (o, v) in self.items.iter().zip(out.iter_mut()) {
            *v = o.direction().minimised(o.evaluate(route));
        }
    }
}

impl std::fmt::Display for ObjectiveSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_into_builtins_in_order() {
        let b = Builtins::default();
        let set = ObjectiveSet::parse(" Length , SAFETY,smoothness", &b).unwrap();
        assert_eq!(set.names(), ["length", "safety", "smoothness"]);
        assert_eq!(
            set.directions(),
            [
                Direction::Minimise,
                Direction::Maximise,
                Direction::Minimise
            ]
        );
        assert_eq!(set.position("smoothness"), Some(2));
        assert_eq!(
            ObjectiveSet::default(),
            ObjectiveSet::parse("length,safety", &b).unwrap()
        );
        assert_eq!(
            ObjectiveSet::parse("safety,length", &b).unwrap().names(),
            ["safety", "length"]
        );
    }

    #[test]
    fn only_cost_needs_the_cost_map_and_only_it_fails_without_one() {
        let b = Builtins::default();
        for name in ["length", "safety", "smoothness", "cost", " Cost ", "speed"] {
            let needs = Builtins::needs_cost_map(name);
            assert_eq!(needs, name.trim().eq_ignore_ascii_case("cost"), "{name}");
            assert_eq!(
                needs,
                matches!(b.get(name), Err(ObjectiveError::NoCostMap)),
                "{name}"
            );
        }
    }

    #[test]
    fn bad_lists_are_refused_by_name() {
        let b = Builtins::default();
        let err = |s: &str| ObjectiveSet::parse(s, &b).unwrap_err();
        assert_eq!(
            err("length,speed"),
            ObjectiveError::Unknown {
                name: "speed".into()
            }
        );
        assert_eq!(
            err("length,length"),
            ObjectiveError::Repeated("length".into())
        );
        assert_eq!(
            err("length,safety,smoothness,length"),
            ObjectiveError::Count(4)
        );
        assert_eq!(err("length,cost"), ObjectiveError::NoCostMap);
        assert_eq!(
            ObjectiveSet::new(vec![]).unwrap_err(),
            ObjectiveError::Count(0)
        );
        assert!(err("length,speed").to_string().contains("'speed'"));
    }

    #[test]
    fn sets_compare_print_and_index_by_their_objectives() {
        let (two, one) = (ObjectiveSet::length_safety(), ObjectiveSet::length_only());
        assert_ne!(two, one);
        assert_ne!(two, ObjectiveSet::length_safety_smoothness());
        assert_eq!(two, ObjectiveSet::length_safety());
        assert_eq!(one.names(), ["length"]);
        assert_eq!(format!("{two:?}"), "ObjectiveSet(length,safety)");
        assert_eq!(two.to_string(), "length,safety");
        assert!(!one.is_empty() && !two.is_empty());
        assert_eq!(
            two.get(1).map(|o| o.name().to_string()),
            Some("safety".into())
        );
        assert!(two.get(2).is_none());
        assert_eq!(
            two.iter().map(|o| o.name().to_string()).collect::<Vec<_>>(),
            ["length", "safety"]
        );
    }

    #[test]
    fn values_come_in_order_each_in_its_direction_or_minimised() {
        use imoabc_geometry::{ObstacleMap, Point};
        let mut mask = vec![false; 100];
        mask[0] = true; // the top-left cell [0, 1] x [9, 10]
        let map = ObstacleMap::from_mask(10, 10, &mask, 1.0, [0.0, 0.0]).unwrap();
        let route = [
            Point::new(5.0, 1.0),
            Point::new(5.0, 5.0),
            Point::new(9.0, 5.0),
        ];
        let view = RouteView::new(&map, &route, 100.0);
        let set = ObjectiveSet::length_safety_smoothness();
        // Length 8; clearance from (1, 9): the point (5, 5) is √32 away; a right turn, π/2.
        let values = set.evaluate(&view);
        let expected = [8.0, 32f64.sqrt(), std::f64::consts::FRAC_PI_2];
        for (v, e) in values.iter().zip(expected) {
            assert!((v - e).abs() < 1e-12, "{values:?}");
        }
        let mut minimised = [0.0; 3];
        set.evaluate_minimised(&view, &mut minimised);
        assert_eq!(minimised, [values[0], -values[1], values[2]]);
    }

    #[test]
    fn maximised_objectives_are_negated_for_the_optimizers() {
        assert_eq!(Direction::Maximise.minimised(2.5), -2.5);
        assert_eq!(Direction::Minimise.minimised(2.5), 2.5);
    }
}
