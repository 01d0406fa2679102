//! One module per command.

pub mod aircraft;
pub mod analyze;
pub mod earth;
pub mod linearize;
pub mod modes;
pub mod montecarlo;
pub mod response;
pub mod simulate;
pub mod survey;
pub mod sweep;
pub mod tf;
pub mod trim;
