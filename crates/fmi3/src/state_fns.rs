//! `fmi3GetFMUState`, `fmi3SetFMUState`, `fmi3FreeFMUState` and the serialisation
//! functions (FMI 3.0 §2.2.6.4). An `fmi3FMUState` is a boxed [`SavedState`]: the
//! calling-sequence state, the experiment and the subsystem's own state bytes. Each
//! instance keeps the states it handed out, so a stale, foreign or double-freed pointer
//! is refused with fmi3Error instead of being dereferenced, and the states the importer
//! forgot are freed with the instance. The serialised form is the FMI 2.0 layer's
//! encoding (`curvebridge_cosim::state`) with its own tag and the instantiation token, so
//! a state of another FMU, or of the FMI 2.0 twin, is refused.

use curvebridge_cosim::SubsystemError;
use curvebridge_cosim::state::{StateReader, StateWriter};

use crate::export::guarded;
use crate::instance::{Instance, MachineState, mask};
use crate::types::*;

const TAG: [u8; 4] = *b"CBF3";
const VERSION: u32 = 1;

/// What an `fmi3FMUState` points to.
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

    /// Put the state back (the subsystem first: if it refuses, nothing changes).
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

    /// Serialise, stamped with the instantiation token.
    pub fn to_bytes(&self, token: &str) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.model.len() + 96);
        StateWriter::new(&mut out, TAG, VERSION)
            .str(token)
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
    pub fn from_bytes(bytes: &[u8], token: &str) -> Result<Self, SubsystemError> {
        // The header: tag, version, token (u64 length + bytes), i32, 2 bools, f64, bool,
        // 2 f64 and the u64 length of the model bytes that follow it.
        let header_len = 8 + 8 + token.len() + 4 + 1 + 1 + 8 + 1 + 8 + 8 + 8;
        if bytes.len() < header_len {
            return Err(SubsystemError::State(format!(
                "serialised state of {} bytes is too short (header alone is {header_len})",
                bytes.len()
            )));
        }
        let mut r = StateReader::new(&bytes[..header_len], TAG, VERSION)?;
        let t = r.string()?;
        if t != token {
            return Err(SubsystemError::State(format!(
                "state belongs to the FMU with instantiation token {t}, not {token}"
            )));
        }
        let code = r.i32()?;
        let machine = u8::try_from(code)
            .ok()
            .and_then(MachineState::from_code)
            .filter(|m| *m != MachineState::Fatal)
            .ok_or_else(|| SubsystemError::State(format!("bad machine state code {code}")))?;
        let (setup_done, initialized, start_time) = (r.bool()?, r.bool()?, r.f64()?);
        let (has_stop, stop, time) = (r.bool()?, r.f64()?, r.f64()?);
        let n = r.u64()?;
        r.finish()?;
        let model = bytes[header_len..].to_vec();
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
            model,
        })
    }
}

/// The saved state behind `s`, if this instance handed it out.
fn lookup<'a>(inst: &Instance, s: fmi3FMUState) -> Option<&'a mut SavedState> {
    if s.is_null() || !inst.states.contains(&(s as usize)) {
        return None;
    }
    // SAFETY: registered pointers came from `Box::into_raw::<SavedState>` and are live.
    unsafe { s.cast::<SavedState>().as_mut() }
}

/// Store `saved` at `*state`: overwrite the registered state there, or hand out a new one.
///
/// # Safety
/// `state` must be non-null and writable.
unsafe fn store(
    inst: &mut Instance,
    f: &str,
    state: *mut fmi3FMUState,
    saved: SavedState,
) -> fmi3Status {
    // SAFETY: per the function contract.
    let current = unsafe { *state };
    if current.is_null() {
        let p: fmi3FMUState = Box::into_raw(Box::new(saved)).cast();
        inst.states.insert(p as usize);
        // SAFETY: per the function contract.
        unsafe { *state = p };
        fmi3Status::fmi3OK
    } else if let Some(existing) = lookup(inst, current) {
        *existing = saved;
        fmi3Status::fmi3OK
    } else {
        inst.error(f, "*FMUState is neither NULL nor a state of this instance")
    }
}

/// `fmi3GetFMUState`.
///
/// # Safety
/// `state` must be NULL or writable.
pub unsafe fn get_fmu_state(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    let f = "fmi3GetFMUState";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::GET_FMU_STATE, |inst| {
            if state.is_null() {
                return inst.error(f, "FMUState is NULL");
            }
            match SavedState::capture(inst) {
                Ok(saved) => store(inst, f, state, saved),
                Err(e) => inst.error(f, &e.to_string()),
            }
        })
    }
}

/// `fmi3SetFMUState`: the saved state stays valid.
///
/// # Safety
/// `c` as for [`guarded`].
pub unsafe fn set_fmu_state(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    let f = "fmi3SetFMUState";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::ALL_BUT_FATAL, |inst| {
            let Some(saved) = lookup(inst, state).map(|s| s.clone()) else {
                return inst.error(f, "FMUState is NULL or not a state of this instance");
            };
            match saved.restore(inst) {
                Ok(()) => fmi3Status::fmi3OK,
                Err(e) => inst.error(f, &e.to_string()),
            }
        })
    }
}

/// `fmi3FreeFMUState`: frees `*state` and sets it to NULL (NULL `*state`: a no-op).
///
/// # Safety
/// `state` must be NULL or writable.
pub unsafe fn free_fmu_state(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    let f = "fmi3FreeFMUState";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::ALL_BUT_FATAL, |inst| {
            if state.is_null() {
                return inst.error(f, "FMUState is NULL");
            }
            let s = *state;
            if s.is_null() {
                return fmi3Status::fmi3OK;
            }
            if lookup(inst, s).is_none() {
                return inst.error(f, "*FMUState is not a state of this instance");
            }
            inst.states.remove(&(s as usize));
            drop(Box::from_raw(s.cast::<SavedState>()));
            *state = std::ptr::null_mut();
            fmi3Status::fmi3OK
        })
    }
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `size` must be NULL or writable.
pub unsafe fn serialized_fmu_state_size(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    let f = "fmi3SerializedFMUStateSize";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::ALL_BUT_FATAL, |inst| {
            let Some(saved) = lookup(inst, state) else {
                return inst.error(f, "FMUState is NULL or not a state of this instance");
            };
            if size.is_null() {
                return inst.error(f, "size is NULL");
            }
            *size = saved.to_bytes(&inst.token).len();
            fmi3Status::fmi3OK
        })
    }
}

/// `fmi3SerializeFMUState` into a buffer of at least the serialised size.
///
/// # Safety
/// `bytes` must be NULL or hold `size` writable bytes.
pub unsafe fn serialize_fmu_state(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    let f = "fmi3SerializeFMUState";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::ALL_BUT_FATAL, |inst| {
            let Some(saved) = lookup(inst, state) else {
                return inst.error(f, "FMUState is NULL or not a state of this instance");
            };
            let data = saved.to_bytes(&inst.token);
            if bytes.is_null() || size < data.len() {
                let msg = format!(
                    "buffer is NULL or too small ({size} < {} bytes)",
                    data.len()
                );
                return inst.error(f, &msg);
            }
            std::ptr::copy_nonoverlapping(data.as_ptr(), bytes, data.len());
            fmi3Status::fmi3OK
        })
    }
}

/// `fmi3DeserializeFMUState`.
///
/// # Safety
/// `bytes` must be NULL or hold `size` bytes; `state` must be NULL or writable.
pub unsafe fn deserialize_fmu_state(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    let f = "fmi3DeserializeFMUState";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::ALL_BUT_FATAL, |inst| {
            if bytes.is_null() || state.is_null() {
                return inst.error(f, "serializedState or FMUState is NULL");
            }
            let data = std::slice::from_raw_parts(bytes, size);
            match SavedState::from_bytes(data, &inst.token) {
                Ok(saved) => store(inst, f, state, saved),
                Err(e) => inst.error(f, &e.to_string()),
            }
        })
    }
}
