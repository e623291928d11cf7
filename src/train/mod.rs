//! Training: samples rendered on the fly from logged frames ([`samples`]), with
//! augmentation; the training loop over a [`model`](crate::model) ([`trainer`]), which
//! writes the loss curve with [`draw::curve`](crate::draw::curve).

pub mod samples;
pub mod trainer;

pub use samples::{Sample, SampleConfig, SampleSet, Split};
pub use trainer::{
    finished_epochs, settings_file, train, validate_dir, EpochRow, TrainConfig, TrainError,
    Validation, WaypointLoss,
};
