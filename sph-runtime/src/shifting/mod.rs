//! Particle shifting: small position corrections that keep the particle distribution regular.

pub mod sun2017_delta_plus;

pub use sun2017_delta_plus::{ShiftExchange, Shifting};
