//! One module per command.

pub mod aircraft;
pub mod analyze;
pub mod linearize;
pub mod modes;
pub mod montecarlo;
pub mod response;
pub mod simulate;
pub mod sweep;
pub mod tf;
pub mod trim;
