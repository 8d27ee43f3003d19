//! What people are told of a system: its id, its coordinates (their names, units and
//! limits) and its time step, and the ranges a state's coordinates are kept in.

/// One coordinate of a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coordinate {
    /// Its name in JSON and on the command line (`theta_dot`).
    pub name: &'static str,
    /// Its name in a comma-separated list of values (`thd`).
    pub short: &'static str,
    /// Its symbol, for labels (`θ̇`).
    pub symbol: &'static str,
    /// Its unit (`rad/s`).
    pub unit: &'static str,
    /// |value| beyond this ends the episode, where it does.
    pub limit: Option<f64>,
}

impl Coordinate {
    /// An axis label: the symbol and the unit, `θ̇ (rad/s)`.
    pub fn label(&self) -> String {
        format!("{} ({})", self.symbol, self.unit)
    }
}

/// What people are told of a system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    /// gymnasium's id (`CartPole-v1`).
    pub id: &'static str,
    /// The coordinates of a state, in order.
    pub coordinates: &'static [Coordinate],
    /// Seconds a step stands for.
    pub tau: f64,
}

impl Spec {
    /// The number of coordinates of a state.
    pub fn dim(&self) -> usize {
        self.coordinates.len()
    }

    /// The index of the coordinate with this name.
    pub fn coordinate(&self, name: &str) -> Option<usize> {
        self.coordinates.iter().position(|c| c.name == name)
    }

    /// The coordinates' short names joined by commas, as `--state` lists them.
    pub fn shorts(&self) -> String {
        let names: Vec<&str> = self.coordinates.iter().map(|c| c.short).collect();
        names.join(",")
    }
}

/// The values a coordinate of a state may take where the environment bounds it (its clip,
/// its wrap, its track), for checking a state given by hand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub lo: f64,
    pub hi: f64,
    /// The range for people (`-8..=8`, `-π..=π`).
    pub text: &'static str,
}

impl Range {
    pub fn contains(&self, value: f64) -> bool {
        (self.lo..=self.hi).contains(&value)
    }
}
