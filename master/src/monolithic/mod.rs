//! Monolithic solve of the vehicle–bridge system (paper eq. 1 and 2): both models linked as
//! libraries, the same physics as the FMUs, the coupled step equations solved by Newton with
//! numerical Jacobians on the interface loads. Selected by `"solver": "monolithic"`.

pub mod coupled;
pub mod lu;
pub mod run;
pub mod setup;

pub use coupled::{Coupled, MonolithicConfig, MonolithicError};
