//! Generic FMI 2.0 co-simulation layer: the C types (defined once, here), the export of
//! any [`curvebridge_cosim::Subsystem`] as an FMU, modelDescription.xml generation and
//! FMU packaging. Knows nothing of bridges or trains.

pub mod types;
