//! The bridge as an FMI 2.0 co-simulation FMU with the interface of DESIGN §3.
//!
//! - [`interface`]: what is fixed per packed FMU (K wheelsets, monitor points) and the variable
//!   table built from it — the one source of truth for `modelDescription/bridge.xml`;
//! - [`sim`]: the [`sim::BridgeSim`] trait the FMU drives, with the plain data it exchanges;
//! - [`fe`]: the model behind it: structure (rigid, full FE or modal) plus irregularities;
//! - [`slave`]: the `fmi2_slave::Model` glue (values ↔ sim). Swapping the physics in means
//!   changing [`sim::build`] only.
//!
//! The C symbols are exported only with the cargo feature `fmi-export` (used by `viaduct pack`),
//! so the master can link this crate as a library without duplicate `fmi2*` symbols.

pub mod fe;
pub mod interface;
pub mod sim;
pub mod slave;

pub use interface::{Interface, Vrs};
pub use slave::BridgeFmu;

/// modelDescription.xml of the bridge FMU packed for `iface`.
pub fn model_description_xml(iface: &Interface) -> String {
    fmi2_slave::model_description_xml(&interface::table(iface).0)
}

#[cfg(feature = "fmi-export")]
fmi2_slave::export_fmi2!(crate::fmu::slave::BridgeFmu);
