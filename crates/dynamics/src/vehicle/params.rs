//! Vehicle parameter sets (TOML schema) and consists. Physical figures and their sources
//! are in `examples/vehicles/*.toml` (docs/references.md §1); those three files are embedded as
//! defaults. Every field is SI with its unit in the name.

use super::three_piece::ThreePieceParams;
use crate::DynamicsError;
use serde::{Deserialize, Serialize};

/// Mass and inertias of one rigid body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyParams {
    pub mass_kg: f64,
    /// About the longitudinal axis x (kg·m²).
    pub roll_inertia_kgm2: f64,
    /// About the lateral axis z (kg·m²).
    pub pitch_inertia_kgm2: f64,
    /// About the vertical axis y (kg·m²).
    pub yaw_inertia_kgm2: f64,
    /// Height of the centre of gravity above the rail head (m).
    pub cg_height_m: f64,
}

/// A wheelset: vertical and roll follow the rail (tight contact), lateral and yaw free.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelsetParams {
    pub mass_kg: f64,
    pub roll_inertia_kgm2: f64,
    pub yaw_inertia_kgm2: f64,
    /// Nominal rolling radius r₀ (m).
    pub wheel_radius_m: f64,
}

/// One suspension stage: identical spring–damper units at ±`lateral_semi_spacing_m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuspensionParams {
    /// Half the lateral distance between the two units (m).
    pub lateral_semi_spacing_m: f64,
    /// Height of the units above the rail head (m).
    pub height_m: f64,
    /// Per unit (N/m).
    pub longitudinal_stiffness_n_per_m: f64,
    pub lateral_stiffness_n_per_m: f64,
    pub vertical_stiffness_n_per_m: f64,
    /// Per unit (N·s/m).
    pub longitudinal_damping_ns_per_m: f64,
    pub lateral_damping_ns_per_m: f64,
    pub vertical_damping_ns_per_m: f64,
}

/// Wheel tread and flange (linearised, seed §2.1.2 tight contact).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelProfileParams {
    /// Equivalent conicity λ (–).
    pub conicity: f64,
    /// Contact angle δ₀ at the central position (rad).
    pub contact_angle_rad: f64,
    /// Contact-angle parameter ε: δ_R − δ_L = 2 ε y / b (–); gives the gravitational stiffness.
    pub contact_angle_parameter: f64,
    /// Half the lateral distance between the two contact points, b (m).
    pub contact_semi_spacing_m: f64,
    /// Transverse radius of the rail-head crown for the Hertz patch (m).
    pub rail_crown_radius_m: f64,
    /// Lateral play of the wheelset before the flange touches (m).
    pub flangeway_clearance_m: f64,
    /// Lateral stiffness of flange contact (rail + fastening + flange) (N/m).
    pub flange_stiffness_n_per_m: f64,
    /// Wheel–rail friction coefficient for creep saturation (–).
    pub friction_coefficient: f64,
}

/// A vehicle: carbody on two bogies; each bogie carries its wheelsets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleParams {
    pub name: String,
    /// Where the figures come from.
    #[serde(default)]
    pub source: String,
    /// Length over couplers (m).
    pub length_m: f64,
    /// Half the bogie centre spacing l_c (m).
    pub bogie_semi_spacing_m: f64,
    /// Axle positions within a bogie, front first, from the bogie centre (m).
    pub axle_positions_m: Vec<f64>,
    pub carbody: BodyParams,
    /// A bogie with a rigid frame and two spring stages (`bogie`, `primary`,
    /// `secondary`, as the DF4's) ...
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bogie: Option<BodyParams>,
    pub wheelset: WheelsetParams,
    /// Axle box (wheelset–bogie) units, one per axle end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub primary: Option<SuspensionParams>,
    /// Bogie–carbody units, one per bogie side.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub secondary: Option<SuspensionParams>,
    /// ... or a three-piece freight bogie (two wheelsets per bogie).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub three_piece: Option<ThreePieceParams>,
    pub wheel: WheelProfileParams,
}

/// The bogie construction of a vehicle.
#[derive(Debug, Clone, Copy)]
pub enum BogieKind<'a> {
    /// Rigid frame with primary and secondary suspension.
    Frame {
        bogie: &'a BodyParams,
        primary: &'a SuspensionParams,
        secondary: &'a SuspensionParams,
    },
    /// Three-piece bogie.
    ThreePiece(&'a ThreePieceParams),
}

/// Embedded default vehicles: (name, TOML text).
pub const EMBEDDED_VEHICLES: [(&str, &str); 3] = [
    (
        "df4",
        include_str!("../../../../examples/vehicles/df4.toml"),
    ),
    (
        "c62-loaded",
        include_str!("../../../../examples/vehicles/c62-loaded.toml"),
    ),
    (
        "c62-empty",
        include_str!("../../../../examples/vehicles/c62-empty.toml"),
    ),
];

/// Embedded default consist (`examples/trains/default.toml`).
pub const DEFAULT_CONSIST_TOML: &str = include_str!("../../../../examples/trains/default.toml");

fn positive(origin: &str, field: &str, v: f64) -> Result<(), DynamicsError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(DynamicsError::Invalid(format!(
            "{origin}: field `{field}` must be a positive finite number, got {v}"
        )))
    }
}

fn non_negative(origin: &str, field: &str, v: f64) -> Result<(), DynamicsError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(DynamicsError::Invalid(format!(
            "{origin}: field `{field}` must be a non-negative finite number, got {v}"
        )))
    }
}

fn check_suspension(o: &str, name: &str, s: &SuspensionParams) -> Result<(), DynamicsError> {
    positive(
        o,
        &format!("{name}.lateral_semi_spacing_m"),
        s.lateral_semi_spacing_m,
    )?;
    non_negative(o, &format!("{name}.height_m"), s.height_m)?;
    for (f, v) in [
        (
            "longitudinal_stiffness_n_per_m",
            s.longitudinal_stiffness_n_per_m,
        ),
        ("lateral_stiffness_n_per_m", s.lateral_stiffness_n_per_m),
        ("vertical_stiffness_n_per_m", s.vertical_stiffness_n_per_m),
    ] {
        positive(o, &format!("{name}.{f}"), v)?;
    }
    for (f, v) in [
        (
            "longitudinal_damping_ns_per_m",
            s.longitudinal_damping_ns_per_m,
        ),
        ("lateral_damping_ns_per_m", s.lateral_damping_ns_per_m),
        ("vertical_damping_ns_per_m", s.vertical_damping_ns_per_m),
    ] {
        non_negative(o, &format!("{name}.{f}"), v)?;
    }
    Ok(())
}

impl VehicleParams {
    /// Parse and check a vehicle TOML; `origin` names the file in errors.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, DynamicsError> {
        let p: VehicleParams = toml::from_str(text).map_err(|e| DynamicsError::toml(origin, e))?;
        p.validate(origin)?;
        Ok(p)
    }

    /// One of the embedded vehicles by name (`df4`, `c62-loaded`, `c62-empty`).
    pub fn embedded(name: &str) -> Result<Self, DynamicsError> {
        let (_, text) = EMBEDDED_VEHICLES
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| {
                DynamicsError::Invalid(format!(
                    "unknown vehicle `{name}` (embedded: df4, c62-loaded, c62-empty)"
                ))
            })?;
        Self::from_toml_str(text, &format!("examples/vehicles/{name}.toml"))
    }

    /// Check ranges; errors name the file and the field.
    pub fn validate(&self, o: &str) -> Result<(), DynamicsError> {
        positive(o, "length_m", self.length_m)?;
        positive(o, "bogie_semi_spacing_m", self.bogie_semi_spacing_m)?;
        if self.axle_positions_m.is_empty() || self.axle_positions_m.len() > 4 {
            return Err(DynamicsError::Invalid(format!(
                "{o}: field `axle_positions_m` must list 1 to 4 axles, got {}",
                self.axle_positions_m.len()
            )));
        }
        for (i, x) in self.axle_positions_m.iter().enumerate() {
            if !x.is_finite() {
                return Err(DynamicsError::Invalid(format!(
                    "{o}: field `axle_positions_m[{i}]` is not finite"
                )));
            }
        }
        if self.length_m < 2.0 * self.bogie_semi_spacing_m {
            return Err(DynamicsError::Invalid(format!(
                "{o}: `length_m` {} is shorter than the bogie spacing {}",
                self.length_m,
                2.0 * self.bogie_semi_spacing_m
            )));
        }
        let mut bodies = vec![("carbody", &self.carbody)];
        match self.bogie_kind(o)? {
            BogieKind::Frame {
                bogie,
                primary,
                secondary,
            } => {
                bodies.push(("bogie", bogie));
                check_suspension(o, "primary", primary)?;
                check_suspension(o, "secondary", secondary)?;
            }
            BogieKind::ThreePiece(t) => {
                t.validate(o)?;
                if self.axle_positions_m.len() != 2 {
                    return Err(DynamicsError::Invalid(format!(
                        "{o}: a `three_piece` bogie has 2 axles, `axle_positions_m` lists {}",
                        self.axle_positions_m.len()
                    )));
                }
            }
        }
        for (name, b) in bodies {
            positive(o, &format!("{name}.mass_kg"), b.mass_kg)?;
            positive(o, &format!("{name}.roll_inertia_kgm2"), b.roll_inertia_kgm2)?;
            positive(
                o,
                &format!("{name}.pitch_inertia_kgm2"),
                b.pitch_inertia_kgm2,
            )?;
            positive(o, &format!("{name}.yaw_inertia_kgm2"), b.yaw_inertia_kgm2)?;
            positive(o, &format!("{name}.cg_height_m"), b.cg_height_m)?;
        }
        let w = &self.wheelset;
        positive(o, "wheelset.mass_kg", w.mass_kg)?;
        positive(o, "wheelset.roll_inertia_kgm2", w.roll_inertia_kgm2)?;
        positive(o, "wheelset.yaw_inertia_kgm2", w.yaw_inertia_kgm2)?;
        positive(o, "wheelset.wheel_radius_m", w.wheel_radius_m)?;
        let p = &self.wheel;
        positive(o, "wheel.conicity", p.conicity)?;
        non_negative(o, "wheel.contact_angle_rad", p.contact_angle_rad)?;
        non_negative(
            o,
            "wheel.contact_angle_parameter",
            p.contact_angle_parameter,
        )?;
        positive(o, "wheel.contact_semi_spacing_m", p.contact_semi_spacing_m)?;
        positive(o, "wheel.rail_crown_radius_m", p.rail_crown_radius_m)?;
        positive(o, "wheel.flangeway_clearance_m", p.flangeway_clearance_m)?;
        non_negative(
            o,
            "wheel.flange_stiffness_n_per_m",
            p.flange_stiffness_n_per_m,
        )?;
        positive(o, "wheel.friction_coefficient", p.friction_coefficient)?;
        Ok(())
    }

    /// Number of wheelsets (2 bogies).
    pub fn n_wheelsets(&self) -> usize {
        2 * self.axle_positions_m.len()
    }

    /// The bogie construction; an error names the file if neither or both are given.
    pub fn bogie_kind(&self, o: &str) -> Result<BogieKind<'_>, DynamicsError> {
        match (
            &self.bogie,
            &self.primary,
            &self.secondary,
            &self.three_piece,
        ) {
            (Some(bogie), Some(primary), Some(secondary), None) => Ok(BogieKind::Frame {
                bogie,
                primary,
                secondary,
            }),
            (None, None, None, Some(t)) => Ok(BogieKind::ThreePiece(t)),
            _ => Err(DynamicsError::Invalid(format!(
                "{o}: give either `bogie`, `primary` and `secondary` (a bogie frame) or \
                 `three_piece` (a three-piece bogie), not a mixture"
            ))),
        }
    }

    /// The bogie construction of a validated vehicle.
    pub fn bogie_kind_checked(&self) -> BogieKind<'_> {
        self.bogie_kind(&self.name)
            .expect("validated vehicle has one bogie construction")
    }

    /// Mass of one bogie without its wheelsets (kg).
    pub fn bogie_frame_mass_kg(&self) -> f64 {
        match self.bogie_kind_checked() {
            BogieKind::Frame { bogie, .. } => bogie.mass_kg,
            BogieKind::ThreePiece(t) => t.frame_mass_kg(),
        }
    }

    /// Total mass (kg).
    pub fn total_mass_kg(&self) -> f64 {
        self.carbody.mass_kg
            + 2.0 * self.bogie_frame_mass_kg()
            + self.n_wheelsets() as f64 * self.wheelset.mass_kg
    }

    /// Wheelset positions relative to the vehicle centre, front first (m).
    pub fn wheelset_offsets_m(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.n_wheelsets());
        for bc in [self.bogie_semi_spacing_m, -self.bogie_semi_spacing_m] {
            for &x in &self.axle_positions_m {
                out.push(bc + x);
            }
        }
        out
    }
}

/// One entry of a consist file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConsistEntry {
    /// An embedded vehicle name (`df4`, `c62-loaded`, `c62-empty`) ...
    #[serde(default)]
    pub vehicle: Option<String>,
    /// ... or a vehicle TOML file, relative to the consist file.
    #[serde(default)]
    pub file: Option<String>,
    /// How many in a row (default 1).
    #[serde(default = "one")]
    pub count: usize,
}

fn one() -> usize {
    1
}

/// The consist file schema.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConsistFile {
    pub name: String,
    /// Extra gap between consecutive vehicles beyond their lengths over couplers (m).
    #[serde(default)]
    pub coupler_gap_m: f64,
    #[serde(rename = "vehicles")]
    pub entries: Vec<ConsistEntry>,
}

/// An ordered train, front first.
#[derive(Debug, Clone, PartialEq)]
pub struct Consist {
    pub name: String,
    pub vehicles: Vec<VehicleParams>,
    /// Gap between vehicles beyond their lengths over couplers (m).
    pub coupler_gap_m: f64,
}

impl Consist {
    /// The seed's train: 1 DF4 + 10 loaded C62 + 10 empty C62, front first
    /// (`examples/trains/default.toml`; 21 vehicles, 86 wheelsets).
    pub fn default_train() -> Consist {
        Self::from_toml_str(DEFAULT_CONSIST_TOML, "examples/trains/default.toml", None)
            .expect("embedded default consist is valid")
    }

    /// A consist of one vehicle.
    pub fn single(v: VehicleParams) -> Consist {
        Consist {
            name: v.name.clone(),
            vehicles: vec![v],
            coupler_gap_m: 0.0,
        }
    }

    /// Parse a consist TOML. `base_dir` resolves `file = ...` entries.
    pub fn from_toml_str(
        text: &str,
        origin: &str,
        base_dir: Option<&std::path::Path>,
    ) -> Result<Consist, DynamicsError> {
        let f: ConsistFile = toml::from_str(text).map_err(|e| DynamicsError::toml(origin, e))?;
        non_negative(origin, "coupler_gap_m", f.coupler_gap_m)?;
        let mut vehicles = Vec::new();
        for (i, e) in f.entries.iter().enumerate() {
            let v = match (&e.vehicle, &e.file) {
                (Some(name), None) => VehicleParams::embedded(name).map_err(|err| {
                    DynamicsError::Invalid(format!("{origin}: vehicles[{i}]: {err}"))
                })?,
                (None, Some(file)) => {
                    let path = base_dir.map_or_else(|| file.into(), |d| d.join(file));
                    let text = std::fs::read_to_string(&path).map_err(|err| {
                        DynamicsError::Invalid(format!(
                            "{origin}: vehicles[{i}]: cannot read {}: {err}",
                            path.display()
                        ))
                    })?;
                    VehicleParams::from_toml_str(&text, &path.display().to_string())?
                }
                _ => {
                    return Err(DynamicsError::Invalid(format!(
                        "{origin}: vehicles[{i}]: give exactly one of `vehicle` or `file`"
                    )));
                }
            };
            if e.count == 0 || e.count > 1000 {
                return Err(DynamicsError::Invalid(format!(
                    "{origin}: vehicles[{i}].count must be 1..=1000, got {}",
                    e.count
                )));
            }
            for _ in 0..e.count {
                vehicles.push(v.clone());
            }
        }
        if vehicles.is_empty() {
            return Err(DynamicsError::Invalid(format!("{origin}: no vehicles")));
        }
        Ok(Consist {
            name: f.name,
            vehicles,
            coupler_gap_m: f.coupler_gap_m,
        })
    }

    /// Read a consist file.
    pub fn from_file(path: &std::path::Path) -> Result<Consist, DynamicsError> {
        let text = std::fs::read_to_string(path).map_err(|source| DynamicsError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_toml_str(&text, &path.display().to_string(), path.parent())
    }

    /// Total number of wheelsets.
    pub fn n_wheelsets(&self) -> usize {
        self.vehicles.iter().map(|v| v.n_wheelsets()).sum()
    }

    /// Length from the front coupler to the rear coupler (m).
    pub fn length_m(&self) -> f64 {
        self.vehicles.iter().map(|v| v.length_m).sum::<f64>()
            + self.coupler_gap_m * (self.vehicles.len().saturating_sub(1)) as f64
    }

    /// Distance of each vehicle centre behind the front coupler (m).
    pub fn vehicle_centres_m(&self) -> Vec<f64> {
        let mut x = 0.0;
        let mut out = Vec::with_capacity(self.vehicles.len());
        for v in &self.vehicles {
            out.push(x + 0.5 * v.length_m);
            x += v.length_m + self.coupler_gap_m;
        }
        out
    }

    /// Distance of every wheelset behind the front coupler, front first (m).
    pub fn wheelset_distances_m(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.n_wheelsets());
        for (v, c) in self.vehicles.iter().zip(self.vehicle_centres_m()) {
            for off in v.wheelset_offsets_m() {
                out.push(c - off);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_train_is_seed_consist_21_vehicles_86_wheelsets() {
        let c = Consist::default_train();
        assert_eq!(c.vehicles.len(), 21);
        assert_eq!(c.n_wheelsets(), 86);
        assert!(c.vehicles[0].name.contains("DF4"));
        assert!(c.vehicles[1].name.contains("loaded"));
        assert!(c.vehicles[20].name.contains("empty"));
        // DF4 21.1 m + 20 × 13.438 m (docs/references.md §1.1, §1.3).
        assert!((c.length_m() - (21.1 + 20.0 * 13.438)).abs() < 1e-9);
        let d = c.wheelset_distances_m();
        assert!(d.windows(2).all(|w| w[1] > w[0]));
    }

    #[test]
    fn embedded_masses_match_physics_md_totals() {
        // docs/references.md §1.1: C62 gross ≈ 82.3 t loaded, tare 22.3 t; §1.3: DF4 138 t.
        let l = VehicleParams::embedded("c62-loaded").unwrap();
        let e = VehicleParams::embedded("c62-empty").unwrap();
        let d = VehicleParams::embedded("df4").unwrap();
        assert!((l.total_mass_kg() - 82_300.0).abs() < 500.0);
        assert!((e.total_mass_kg() - 22_300.0).abs() < 500.0);
        assert!((d.total_mass_kg() - 138_000.0).abs() < 1000.0);
    }

    #[test]
    fn bad_vehicle_field_is_named_with_file() {
        let text = VehicleParams::embedded("c62-empty")
            .map(|_| {
                EMBEDDED_VEHICLES[2]
                    .1
                    .replace("mass_kg = 13900.0", "mass_kg = -1.0")
            })
            .unwrap();
        let err = VehicleParams::from_toml_str(&text, "my.toml")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("my.toml") && err.contains("carbody.mass_kg"),
            "{err}"
        );
        let err = Consist::from_toml_str(
            "name = 'x'\n[[vehicles]]\nvehicle = 'tgv'\n",
            "t.toml",
            None,
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("t.toml") && err.contains("tgv"), "{err}");
    }
}
