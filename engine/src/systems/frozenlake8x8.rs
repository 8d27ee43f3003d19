//! FrozenLake8x8-v1: the 8 × 8 map of [`super::frozenlake`], whose file builds both tables.

pub use super::frozenlake::DESCRIPTOR_8X8 as DESCRIPTOR;
