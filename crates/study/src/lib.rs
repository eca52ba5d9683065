//! The study of seed §4: the 80-bridge inventory on the S-curve, the code limits of seed
//! §3.1 (`assess`), the 400-case sweep, figures and report.
//!
//! (Skeleton: the implementation lands with the study work.)
