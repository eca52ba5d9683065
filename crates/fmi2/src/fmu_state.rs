//! FMU states for `fmi2GetFMUstate` / `fmi2SetFMUstate` and their serialisation
//! (FMI 2.0.5 §2.1.8).
//!
//! A state holds everything needed to continue: the calling-sequence state, the experiment
//! (start, stop, current time), and the subsystem's own state bytes (time, states, inputs,
//! parameters). It is plain data, with a tag, a format version and the FMU's GUID in its
//! serialised form, so a state serialised in one process restores in another and a state
//! of another FMU is refused.

use curvebridge_cosim::SubsystemError;
use curvebridge_cosim::state::{StateReader, StateWriter};

use crate::state_machine::{Instance, MachineState};

const TAG: [u8; 4] = *b"CBF2";
const VERSION: u32 = 1;

/// A saved instance state (what an `fmi2FMUstate` points to).
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState {
    pub machine: MachineState,
    pub setup_done: bool,
    pub initialized: bool,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub time: f64,
    pub model: Vec<u8>,
}

impl SavedState {
    /// Capture an instance.
    pub fn capture(inst: &Instance) -> Result<Self, SubsystemError> {
        let mut model = Vec::new();
        inst.model.save_state(&mut model)?;
        Ok(SavedState {
            machine: inst.state,
            setup_done: inst.setup_done,
            initialized: inst.initialized,
            start_time: inst.start_time,
            stop_time: inst.stop_time,
            time: inst.time,
            model,
        })
    }

    /// Capture an instance into this state, reusing its buffer (`fmi2GetFMUstate` on a
    /// state handed out before: no allocation once the buffer has grown).
    pub fn capture_into(&mut self, inst: &Instance) -> Result<(), SubsystemError> {
        self.model.clear();
        inst.model.save_state(&mut self.model)?;
        self.machine = inst.state;
        self.setup_done = inst.setup_done;
        self.initialized = inst.initialized;
        self.start_time = inst.start_time;
        self.stop_time = inst.stop_time;
        self.time = inst.time;
        Ok(())
    }

    /// Put this state back into an instance (the subsystem first: if it refuses, nothing
    /// of the FMI-layer fields changes).
    pub fn restore(&self, inst: &mut Instance) -> Result<(), SubsystemError> {
        inst.model.restore_state(&self.model)?;
        inst.state = self.machine;
        inst.setup_done = self.setup_done;
        inst.initialized = self.initialized;
        inst.start_time = self.start_time;
        inst.stop_time = self.stop_time;
        inst.time = self.time;
        Ok(())
    }

    /// Serialise, stamped with the FMU's GUID.
    pub fn to_bytes(&self, guid: &str) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.model.len() + 96);
        let mut w = StateWriter::new(&mut out, TAG, VERSION);
        w.str(guid)
            .i32(self.machine as i32)
            .bool(self.setup_done)
            .bool(self.initialized)
            .f64(self.start_time)
            .bool(self.stop_time.is_some())
            .f64(self.stop_time.unwrap_or(0.0))
            .f64(self.time)
            .u64(self.model.len() as u64);
        out.extend_from_slice(&self.model);
        out
    }

    /// Read a serialised state; refuses other FMUs' states and truncated data.
    pub fn from_bytes(bytes: &[u8], guid: &str) -> Result<Self, SubsystemError> {
        // Fixed layout: tag, version, guid (u64 length + bytes), i32, 2 bools, f64, bool,
        // 3 f64... see `to_bytes`; then a u64 model length and the model bytes.
        let header_len = 8 + 8 + guid.len() + 4 + 1 + 1 + 8 + 1 + 8 + 8 + 8;
        if bytes.len() < header_len {
            return Err(SubsystemError::State(format!(
                "serialised state of {} bytes is too short (header alone is {header_len})",
                bytes.len()
            )));
        }
        let mut r = StateReader::new(&bytes[..header_len], TAG, VERSION)?;
        let g = r.string()?;
        if g != guid {
            return Err(SubsystemError::State(format!(
                "state belongs to the FMU with GUID {g}, not {guid}"
            )));
        }
        let code = r.i32()?;
        let machine = u8::try_from(code)
            .ok()
            .and_then(MachineState::from_code)
            .filter(|m| *m != MachineState::Fatal)
            .ok_or_else(|| SubsystemError::State(format!("bad machine state code {code}")))?;
        let setup_done = r.bool()?;
        let initialized = r.bool()?;
        let start_time = r.f64()?;
        let has_stop = r.bool()?;
        let stop = r.f64()?;
        let time = r.f64()?;
        let n = r.u64()?;
        r.finish()?;
        let model = &bytes[header_len..];
        if n != model.len() as u64 {
            return Err(SubsystemError::State(format!(
                "state announces {n} model bytes but holds {}",
                model.len()
            )));
        }
        Ok(SavedState {
            machine,
            setup_done,
            initialized,
            start_time,
            stop_time: has_stop.then_some(stop),
            time,
            model: model.to_vec(),
        })
    }
}
