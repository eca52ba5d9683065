//! `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate` and the serialisation
//! functions (FMI 2.0.5 §2.1.8). An `fmi2FMUstate` is a boxed [`SavedState`]; each instance
//! keeps the set of states it handed out, so a stale, foreign or double-freed pointer is
//! refused with fmi2Error instead of being dereferenced, and states the importer forgot to
//! free are freed with the instance.

use crate::export::guarded;
use crate::fmu_state::SavedState;
use crate::state_machine::{Instance, mask};
use crate::types::*;

/// The saved state behind `s`, if this instance handed it out.
fn lookup<'a>(inst: &Instance, s: fmi2FMUstate) -> Option<&'a mut SavedState> {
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
    state: *mut fmi2FMUstate,
    saved: SavedState,
) -> fmi2Status {
    // SAFETY: per the function contract.
    let current = unsafe { *state };
    if current.is_null() {
        let p: fmi2FMUstate = Box::into_raw(Box::new(saved)).cast();
        inst.register_state(p);
        // SAFETY: per the function contract.
        unsafe { *state = p };
        fmi2Status::fmi2OK
    } else if let Some(existing) = lookup(inst, current) {
        *existing = saved;
        fmi2Status::fmi2OK
    } else {
        inst.error(f, "*FMUstate is neither NULL nor a state of this instance")
    }
}

/// `fmi2GetFMUstate`.
///
/// # Safety
/// `state` must be NULL or writable.
pub unsafe fn get_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let f = "fmi2GetFMUstate";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::GET_FMU_STATE, |inst| {
            if state.is_null() {
                return inst.error(f, "FMUstate is NULL");
            }
            if let Some(existing) = lookup(inst, *state) {
                // Overwrite in place, reusing the buffer.
                return match existing.capture_into(inst) {
                    Ok(()) => fmi2Status::fmi2OK,
                    Err(e) => inst.error(f, &e.to_string()),
                };
            }
            match SavedState::capture(inst) {
                Ok(saved) => store(inst, f, state, saved),
                Err(e) => inst.error(f, &e.to_string()),
            }
        })
    }
}

/// `fmi2SetFMUstate`: restores time, states, inputs, parameters and the calling-sequence
/// state; the saved state stays valid.
///
/// # Safety
/// `c` as for [`guarded`].
pub unsafe fn set_fmu_state(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    let f = "fmi2SetFMUstate";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::SET_FMU_STATE, |inst| {
            // Restored in place, not cloned first: the state is a separate allocation
            // the instance only points to (the copy cost as much as the restore).
            let Some(saved) = lookup(inst, state) else {
                return inst.error(f, "FMUstate is NULL or not a state of this instance");
            };
            match saved.restore(inst) {
                Ok(()) => fmi2Status::fmi2OK,
                Err(e) => inst.error(f, &e.to_string()),
            }
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL (a NULL `*state` is a no-op).
///
/// # Safety
/// `state` must be NULL or writable.
pub unsafe fn free_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let f = "fmi2FreeFMUstate";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::FREE_FMU_STATE, |inst| {
            if state.is_null() {
                return inst.error(f, "FMUstate is NULL");
            }
            let s = *state;
            if s.is_null() {
                return fmi2Status::fmi2OK;
            }
            if lookup(inst, s).is_none() {
                return inst.error(f, "*FMUstate is not a state of this instance");
            }
            inst.states.remove(&(s as usize));
            drop(Box::from_raw(s.cast::<SavedState>()));
            *state = std::ptr::null_mut();
            fmi2Status::fmi2OK
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `size` must be NULL or writable.
pub unsafe fn serialized_fmu_state_size(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let f = "fmi2SerializedFMUstateSize";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::SERIALIZE, |inst| {
            let Some(saved) = lookup(inst, state) else {
                return inst.error(f, "FMUstate is NULL or not a state of this instance");
            };
            if size.is_null() {
                return inst.error(f, "size is NULL");
            }
            *size = saved.to_bytes(&inst.guid).len();
            fmi2Status::fmi2OK
        })
    }
}

/// `fmi2SerializeFMUstate` into a buffer of at least the serialised size.
///
/// # Safety
/// `bytes` must be NULL or hold `size` writable bytes.
pub unsafe fn serialize_fmu_state(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let f = "fmi2SerializeFMUstate";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::SERIALIZE, |inst| {
            let Some(saved) = lookup(inst, state) else {
                return inst.error(f, "FMUstate is NULL or not a state of this instance");
            };
            let data = saved.to_bytes(&inst.guid);
            if bytes.is_null() || size < data.len() {
                let msg = format!(
                    "buffer is NULL or too small ({size} < {} bytes)",
                    data.len()
                );
                return inst.error(f, &msg);
            }
            std::ptr::copy_nonoverlapping(data.as_ptr(), bytes.cast::<u8>(), data.len());
            fmi2Status::fmi2OK
        })
    }
}

/// `fmi2DeSerializeFMUstate`: refuses truncated data and states of other FMUs.
///
/// # Safety
/// `bytes` must be NULL or hold `size` bytes; `state` must be NULL or writable.
pub unsafe fn deserialize_fmu_state(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = "fmi2DeSerializeFMUstate";
    // SAFETY: per the function contract.
    unsafe {
        guarded(c, f, mask::SERIALIZE, |inst| {
            if bytes.is_null() || state.is_null() {
                return inst.error(f, "serializedState or FMUstate is NULL");
            }
            let data = std::slice::from_raw_parts(bytes.cast::<u8>(), size);
            match SavedState::from_bytes(data, &inst.guid) {
                Ok(saved) => store(inst, f, state, saved),
                Err(e) => inst.error(f, &e.to_string()),
            }
        })
    }
}
