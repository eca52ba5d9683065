//! Parameters of a three-piece freight bogie (cast side frames, bolster on central spring
//! nests with friction wedges, centre plate and side bearers), as under the C62 wagon
//! (Zhuan 8A, 转8A). The construction is the one of Iwnicki et al., "Dynamics of railway
//! freight vehicles", Vehicle System Dynamics 53 (2015) §3 (three-piece bogie): the
//! wheelsets sit in the side frames through adapters without a primary spring, so each
//! side frame follows its two journals vertically (its heave and pitch are those of the
//! journals: a simply supported beam, the two wheels of a side share its load equally);
//! laterally and in yaw it moves on the adapters; the bolster rides on one spring nest per
//! side, and friction wedges between bolster ends and side-frame columns damp its
//! vertical and lateral motion with a friction force proportional to the wedge-spring
//! compression, i.e. to the nest load (variable friction, "load-dependent"). The side
//! frames turn against the bolster in plan (warp, lozenging) against the wedges' warp
//! stiffness. The carbody sits on the bolster's centre plate (a pivot: stiff in
//! translation, friction in yaw) and on side bearers that limit its roll on the bolster.
//! Figures and their sources: `examples/vehicles/c62-*.toml`, docs/references.md
//! "Vehicles".

use crate::DynamicsError;
use serde::{Deserialize, Serialize};

/// Mass and inertias of a bolster (roll and yaw; its pitch is not modelled).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BolsterParams {
    pub mass_kg: f64,
    pub roll_inertia_kgm2: f64,
    pub yaw_inertia_kgm2: f64,
    /// Height of the centre of gravity above the rail head (m).
    pub cg_height_m: f64,
}

/// Mass and inertias of one side frame (pitch and yaw; it does not roll).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SideFrameParams {
    pub mass_kg: f64,
    pub pitch_inertia_kgm2: f64,
    pub yaw_inertia_kgm2: f64,
    pub cg_height_m: f64,
}

/// Bolster–side frame spring nest (one per side) with its friction wedges.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringNestParams {
    /// Half the lateral distance between the two nests (= side-frame spacing) (m).
    pub lateral_semi_spacing_m: f64,
    /// Height of the nest (spring seat) above the rail head (m).
    pub height_m: f64,
    /// Per nest (N/m): vertical (all coils) and lateral (coil shear). Longitudinally
    /// the wedges hold the side frame to the bolster end.
    pub vertical_stiffness_n_per_m: f64,
    pub lateral_stiffness_n_per_m: f64,
    /// Viscous part per nest (coil hysteresis), N·s/m.
    pub vertical_damping_ns_per_m: f64,
    pub lateral_damping_ns_per_m: f64,
    /// Wedge friction force per nest over the nest's current vertical load, for vertical
    /// and lateral sliding (relative friction coefficient, –).
    pub wedge_vertical_friction_ratio: f64,
    pub wedge_lateral_friction_ratio: f64,
    /// Smoothing velocity of the Coulomb law F = F_max tanh(v / v_ε) (m/s).
    pub wedge_smoothing_velocity_m_per_s: f64,
    /// Warp (plan-view lozenging) stiffness per side frame against the bolster (N·m/rad)
    /// and its damping (N·m·s/rad).
    pub warp_stiffness_nm_per_rad: f64,
    pub warp_damping_nms_per_rad: f64,
}

/// Adapter between an axle box and the side frame (one per axle end): no vertical
/// spring (the side frame rests on the box), lateral and longitudinal stiffness.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdapterParams {
    pub lateral_stiffness_n_per_m: f64,
    pub longitudinal_stiffness_n_per_m: f64,
    pub lateral_damping_ns_per_m: f64,
    pub longitudinal_damping_ns_per_m: f64,
}

/// Centre plate and side bearers (carbody–bolster).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CentrePlateParams {
    /// Height of the centre plate above the rail head (m).
    pub height_m: f64,
    /// Translational stiffness of the pivot, each direction (N/m), and its damping.
    pub stiffness_n_per_m: f64,
    pub damping_ns_per_m: f64,
    /// Friction moment against carbody–bolster yaw per newton of plate load
    /// (friction coefficient × effective radius, m).
    pub yaw_friction_arm_m: f64,
    /// Smoothing yaw rate of the friction law (rad/s).
    pub yaw_smoothing_rate_rad_per_s: f64,
    /// Residual elastic yaw stiffness (N·m/rad).
    pub yaw_stiffness_nm_per_rad: f64,
    /// Half the lateral distance between the two side bearers (m).
    pub side_bearer_semi_spacing_m: f64,
    /// Vertical stiffness per side bearer (N/m): the roll restraint of the carbody on
    /// the bolster.
    pub side_bearer_stiffness_n_per_m: f64,
}

/// A three-piece bogie.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThreePieceParams {
    pub bolster: BolsterParams,
    pub side_frame: SideFrameParams,
    pub spring_nest: SpringNestParams,
    pub adapter: AdapterParams,
    pub centre_plate: CentrePlateParams,
}

/// Checks used by every parameter block.
pub(crate) fn check(o: &str, field: &str, v: f64, allow_zero: bool) -> Result<(), DynamicsError> {
    let ok = v.is_finite() && (v > 0.0 || (allow_zero && v == 0.0));
    if ok {
        Ok(())
    } else {
        let what = if allow_zero {
            "a non-negative"
        } else {
            "a positive"
        };
        Err(DynamicsError::Invalid(format!(
            "{o}: field `{field}` must be {what} finite number, got {v}"
        )))
    }
}

impl ThreePieceParams {
    /// Mass of one bogie without its wheelsets (kg).
    pub fn frame_mass_kg(&self) -> f64 {
        self.bolster.mass_kg + 2.0 * self.side_frame.mass_kg
    }

    /// Check ranges; errors name the file and the field.
    pub fn validate(&self, o: &str) -> Result<(), DynamicsError> {
        let b = &self.bolster;
        let s = &self.side_frame;
        let n = &self.spring_nest;
        let a = &self.adapter;
        let c = &self.centre_plate;
        let fields: &[(&str, f64, bool)] = &[
            ("three_piece.bolster.mass_kg", b.mass_kg, false),
            (
                "three_piece.bolster.roll_inertia_kgm2",
                b.roll_inertia_kgm2,
                false,
            ),
            (
                "three_piece.bolster.yaw_inertia_kgm2",
                b.yaw_inertia_kgm2,
                false,
            ),
            ("three_piece.bolster.cg_height_m", b.cg_height_m, false),
            ("three_piece.side_frame.mass_kg", s.mass_kg, false),
            (
                "three_piece.side_frame.pitch_inertia_kgm2",
                s.pitch_inertia_kgm2,
                false,
            ),
            (
                "three_piece.side_frame.yaw_inertia_kgm2",
                s.yaw_inertia_kgm2,
                false,
            ),
            ("three_piece.side_frame.cg_height_m", s.cg_height_m, false),
            (
                "three_piece.spring_nest.lateral_semi_spacing_m",
                n.lateral_semi_spacing_m,
                false,
            ),
            ("three_piece.spring_nest.height_m", n.height_m, false),
            (
                "three_piece.spring_nest.vertical_stiffness_n_per_m",
                n.vertical_stiffness_n_per_m,
                false,
            ),
            (
                "three_piece.spring_nest.lateral_stiffness_n_per_m",
                n.lateral_stiffness_n_per_m,
                false,
            ),
            (
                "three_piece.spring_nest.vertical_damping_ns_per_m",
                n.vertical_damping_ns_per_m,
                true,
            ),
            (
                "three_piece.spring_nest.lateral_damping_ns_per_m",
                n.lateral_damping_ns_per_m,
                true,
            ),
            (
                "three_piece.spring_nest.wedge_vertical_friction_ratio",
                n.wedge_vertical_friction_ratio,
                true,
            ),
            (
                "three_piece.spring_nest.wedge_lateral_friction_ratio",
                n.wedge_lateral_friction_ratio,
                true,
            ),
            (
                "three_piece.spring_nest.wedge_smoothing_velocity_m_per_s",
                n.wedge_smoothing_velocity_m_per_s,
                false,
            ),
            (
                "three_piece.spring_nest.warp_stiffness_nm_per_rad",
                n.warp_stiffness_nm_per_rad,
                false,
            ),
            (
                "three_piece.spring_nest.warp_damping_nms_per_rad",
                n.warp_damping_nms_per_rad,
                true,
            ),
            (
                "three_piece.adapter.lateral_stiffness_n_per_m",
                a.lateral_stiffness_n_per_m,
                false,
            ),
            (
                "three_piece.adapter.longitudinal_stiffness_n_per_m",
                a.longitudinal_stiffness_n_per_m,
                false,
            ),
            (
                "three_piece.adapter.lateral_damping_ns_per_m",
                a.lateral_damping_ns_per_m,
                true,
            ),
            (
                "three_piece.adapter.longitudinal_damping_ns_per_m",
                a.longitudinal_damping_ns_per_m,
                true,
            ),
            ("three_piece.centre_plate.height_m", c.height_m, false),
            (
                "three_piece.centre_plate.stiffness_n_per_m",
                c.stiffness_n_per_m,
                false,
            ),
            (
                "three_piece.centre_plate.damping_ns_per_m",
                c.damping_ns_per_m,
                true,
            ),
            (
                "three_piece.centre_plate.yaw_friction_arm_m",
                c.yaw_friction_arm_m,
                true,
            ),
            (
                "three_piece.centre_plate.yaw_smoothing_rate_rad_per_s",
                c.yaw_smoothing_rate_rad_per_s,
                false,
            ),
            (
                "three_piece.centre_plate.yaw_stiffness_nm_per_rad",
                c.yaw_stiffness_nm_per_rad,
                false,
            ),
            (
                "three_piece.centre_plate.side_bearer_semi_spacing_m",
                c.side_bearer_semi_spacing_m,
                false,
            ),
            (
                "three_piece.centre_plate.side_bearer_stiffness_n_per_m",
                c.side_bearer_stiffness_n_per_m,
                false,
            ),
        ];
        for &(f, v, z) in fields {
            check(o, f, v, z)?;
        }
        Ok(())
    }
}
