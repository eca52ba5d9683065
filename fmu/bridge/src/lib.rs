//! The bridge FMU: exports one subsystem through the generic FMI 2.0 layer.
//!
//! (Skeleton: the implementation lands with the FMU work.)
