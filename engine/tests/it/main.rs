//! The engine's tests, in one binary (`cargo test -p scorelife-engine`): the mathematics,
//! the cart-pole against gymnasium's own data, the fast paths against the plain ones, M-ary
//! action sets, the paper's theorems, the results tables of docs/systems.md and a toy system
//! through every generic path. They use the engine alone; the tests that need the app are in the
//! workspace root's `tests/`.

mod common;

mod bound;
mod classic_control;
mod dp;
mod finite;
mod golden;
mod lanes;
mod mary;
mod math;
mod registry;
mod results;
mod stochastic;
mod theorems;
mod toy_system;
