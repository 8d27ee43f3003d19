//! CliffWalkingSlippery-v1: the slippery table of [`super::cliffwalking`], whose file builds
//! both tables.

pub use super::cliffwalking::SLIPPERY_DESCRIPTOR as DESCRIPTOR;
