//! # fmi2-types: the FMI 2.0 C types, once
//!
//! What an FMU (the exporter, `fmi-export`) and a master (the importer,
//! `kitesim`) must agree on, defined in one place so they cannot drift: the
//! status codes and status kinds ([`Status`], [`StatusKind`], [`Type`]),
//! `fmi2CallbackFunctions` ([`CallbackFunctions`]), the signatures of the 34
//! Co-Simulation entry points ([`functions`]), and the modelDescription
//! vocabulary of a variable ([`Causality`], [`Variability`], [`Initial`])
//! with its XML names. Names and numbers are those of the FMI 2.0.4
//! headers `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h`.
//!
//! With the `logger` feature, [`logger`] adds the one C shim of the project:
//! the variadic `fmi2CallbackLogger` a master hands to an FMU, and a
//! [`logger::Recorder`] of what it receives.

pub mod functions;
#[cfg(feature = "logger")]
pub mod logger;
mod status;
mod vocabulary;

pub use functions::{CallbackFunctions, CallbackLogger};
pub use status::{Status, StatusKind, Type};
pub use vocabulary::{Causality, Initial, Variability};
