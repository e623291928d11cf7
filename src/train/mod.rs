//! Training: samples rendered on the fly from logged frames ([`samples`]), with
//! augmentation; the training loop over the `model` comes with it.

pub mod samples;

pub use samples::{Sample, SampleConfig, SampleSet, Split};
