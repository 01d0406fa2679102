mod atmosphere;
mod bodies;
mod eom;
mod f16;
mod files;
mod frames;
mod graph;
mod linearize;
mod modes;
mod mutation;
mod response;
#[cfg(feature = "serde")]
mod serialize;
mod simulation;
mod sweep;
mod trim;
mod vehicle;
mod wind;
