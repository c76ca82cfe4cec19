//! Results of a run: the monitored time series and the per-step coupling statistics streamed to
//! CSV as they are computed (flushed regularly, so an interrupted run keeps what it computed),
//! `summary.json` (DESIGN §6), and PNG figures drawn from the finished time series.

mod csv;
pub mod figures;
pub mod loglog;
mod png;
pub use png::Plot;
pub mod summary;

pub use csv::{StatsWriter, TimeSeriesWriter};
pub use summary::{Summary, SummaryBuilder};
