//! An FMU of either version: [`LoadedFmu::load`] reads the archive's
//! `modelDescription.xml`, and loads an FMI 2.0 unit as a [`FmuSubsystem`] and an FMI 3.0
//! unit as a [`Fmu3Subsystem`]. The SSP runner holds these, so a system may mix FMI 2.0
//! and FMI 3.0 components.

use std::path::Path;

use curvebridge_cosim::{Result, Subsystem, Variable};

use crate::fmu::{FmuSubsystem, LoadOptions};
use crate::fmu3::Fmu3Subsystem;
use crate::model_description::ModelDescription;

/// A loaded FMU, FMI 2.0 or FMI 3.0.
pub enum LoadedFmu {
    Fmi2(FmuSubsystem),
    Fmi3(Fmu3Subsystem),
}

impl LoadedFmu {
    /// Unzip (or use the unpacked directory), read, load and instantiate an FMU of either
    /// FMI version.
    pub fn load(path: &Path, instance_name: &str, options: &LoadOptions) -> crate::Result<Self> {
        let md = ModelDescription::from_fmu(path)?;
        if !md.fmi_version.starts_with("3.") {
            return FmuSubsystem::load_described(path, md, instance_name, options).map(Self::Fmi2);
        }
        let (unpacked, dir) = crate::archive::unpack(path, "curvebridge-fmu3-")?;
        Fmu3Subsystem::open(path, dir, unpacked, md, instance_name, options).map(Self::Fmi3)
    }

    /// The FMU's model description (FMI 3.0 ones read into the common form).
    pub fn model_description(&self) -> &ModelDescription {
        match self {
            Self::Fmi2(f) => f.model_description(),
            Self::Fmi3(f) => f.model_description(),
        }
    }

    /// Promise that no earlier state will be restored (non-iterative runs).
    pub fn set_no_rollback(&mut self, promise: bool) {
        match self {
            Self::Fmi2(f) => f.set_no_rollback(promise),
            Self::Fmi3(f) => f.set_no_rollback(promise),
        }
    }

    fn inner(&self) -> &dyn Subsystem {
        match self {
            Self::Fmi2(f) => f,
            Self::Fmi3(f) => f,
        }
    }

    fn inner_mut(&mut self) -> &mut dyn Subsystem {
        match self {
            Self::Fmi2(f) => f,
            Self::Fmi3(f) => f,
        }
    }
}

impl Subsystem for LoadedFmu {
    fn model_name(&self) -> &str {
        self.inner().model_name()
    }
    fn variables(&self) -> &[Variable] {
        self.inner().variables()
    }
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<()> {
        self.inner_mut().set_real(vr, v)
    }
    fn get_real(&self, vr: &[u32], v: &mut [f64]) -> Result<()> {
        self.inner().get_real(vr, v)
    }
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<()> {
        self.inner_mut().set_integer(vr, v)
    }
    fn get_integer(&self, vr: &[u32], v: &mut [i32]) -> Result<()> {
        self.inner().get_integer(vr, v)
    }
    fn set_boolean(&mut self, vr: &[u32], v: &[bool]) -> Result<()> {
        self.inner_mut().set_boolean(vr, v)
    }
    fn get_boolean(&self, vr: &[u32], v: &mut [bool]) -> Result<()> {
        self.inner().get_boolean(vr, v)
    }
    fn set_string(&mut self, vr: &[u32], v: &[&str]) -> Result<()> {
        self.inner_mut().set_string(vr, v)
    }
    fn get_string(&self, vr: &[u32], v: &mut [String]) -> Result<()> {
        self.inner().get_string(vr, v)
    }
    fn can_interpolate_inputs(&self) -> bool {
        self.inner().can_interpolate_inputs()
    }
    fn max_output_derivative_order(&self) -> u32 {
        self.inner().max_output_derivative_order()
    }
    fn set_real_input_derivatives(&mut self, vr: &[u32], order: u32, v: &[f64]) -> Result<()> {
        self.inner_mut().set_real_input_derivatives(vr, order, v)
    }
    fn get_real_output_derivatives(&self, vr: &[u32], order: u32, v: &mut [f64]) -> Result<()> {
        self.inner().get_real_output_derivatives(vr, order, v)
    }
    fn setup(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        self.inner_mut().setup(start, stop)
    }
    fn initialize(&mut self) -> Result<()> {
        self.inner_mut().initialize()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        self.inner_mut().do_step(t, h)
    }
    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        self.inner().save_state(out)
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.inner_mut().restore_state(bytes)
    }
    fn reset(&mut self) -> Result<()> {
        self.inner_mut().reset()
    }
}
