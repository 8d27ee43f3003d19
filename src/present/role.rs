//! What a series means, which themes colour by. It is a leaf of its own: the figure model's
//! series carry a role and the systems' presentations name one per quantity, so both
//! import it from here and neither needs the other for it.

use serde::Serialize;

/// What a series means; themes colour by role.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Role {
    Faber,
    Poly,
    Samples,
    ExactMin,
    PolyMin,
    Cursor,
    Position,
    Angle,
    Velocity,
    AngularVelocity,
    Limit,
    /// A reference curve (e.g. Theorem 2's rescaled window, a neighbour's function).
    Reference,
    /// The smallest of the samples (in the samples' colour).
    BestSample,
    /// Dynamic programming's optimum l_pi*(x) with S there, or V* as a line (in the
    /// reference colour).
    Optimum,
    /// The certified minimum of S: l* with S there (in the foreground colour).
    ScoreMin,
}
