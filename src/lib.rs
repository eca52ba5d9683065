//! curvebridge: railway train–bridge dynamics on curved track, shipped as FMI 2.0 and FMI
//! 3.0 co-simulation units (Linux and Windows binaries).
//!
//! This crate is the front door: it re-exports the workspace crates under short names and
//! holds the command-line layer (`cli`). Each re-exported crate does one thing:
//!
//! | module | crate | what it models |
//! |---|---|---|
//! | [`track`] | `curvebridge-track` | route alignment, cant, moving frames (seed eq. 1–3), FRA irregularity |
//! | [`bridge`] | `curvebridge-bridge` | beam FE bridge, modal analysis, the 22 design features |
//! | [`cosim`] | `curvebridge-cosim` | the `Subsystem` seam and the master algorithms |
//! | [`dynamics`] | `curvebridge-dynamics` | vehicles, wheel–rail contact, the two subsystems, `simulate`, `verify` |
//! | [`fmi2`] | `curvebridge-fmi2` | generic FMI 2.0 co-simulation export layer and packaging |
//! | [`fmi3`] | `curvebridge-fmi3` | generic FMI 3.0 co-simulation export layer and packaging |
//! | [`master`] | `curvebridge-master` | FMI 2.0 and FMI 3.0 import and the SSP-driven co-simulation master |
//! | [`study`] | `curvebridge-study` | inventory, code limits, the 400-case sweep, figures, report |
//! | [`learn`] | `curvebridge-learn` | Fisher score, RBF SVM one-vs-rest, the six tasks, predictor |
//! | [`plot`] | `curvebridge-plot` | figures (SVG and PNG) with an embedded font |

pub use curvebridge_bridge as bridge;
pub use curvebridge_cosim as cosim;
pub use curvebridge_dynamics as dynamics;
pub use curvebridge_fmi2 as fmi2;
pub use curvebridge_fmi3 as fmi3;
pub use curvebridge_learn as learn;
pub use curvebridge_master as master;
pub use curvebridge_plot as plot;
pub use curvebridge_study as study;
pub use curvebridge_track as track;

pub mod cli;
