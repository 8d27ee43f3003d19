//! The controlled systems: each one file implementing [`crate::system::System`].

pub mod cartpole;
