//! flexarm: a flexible one-link robot arm struck at its tip, after Chapnik, Heppler and
//! Aplevich (1991). See `../shared/spec/model.md` for the model; `README.md` for use.
//!
//! The physics core (`params`, `band`, `beam`, `modes`, `impact`, `friction`, `newmark`,
//! `simulator`) knows nothing of FMI.

pub mod band;
pub mod beam;
pub mod fmi2;
pub mod friction;
pub mod impact;
pub mod modal;
pub mod model_description;
pub mod modes;
pub mod newmark;
pub mod package;
pub mod params;
pub mod plot;
pub mod simulator;
pub mod sweep;
pub mod variables;

pub use params::Params;
pub use simulator::{Outputs, SimError, Simulator, State};
