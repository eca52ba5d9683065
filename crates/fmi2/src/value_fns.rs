//! `fmi2Get*` / `fmi2Set*` for Real, Integer, Boolean and String: pointer and value
//! reference checks, the per-variable "may it be set now" rule of FMI 2.0.5 §4.2.4, and
//! the refusal of non-finite Real values (fmi2Error, logged: a NaN or infinite input would
//! otherwise poison the whole coupled run silently).

use std::ffi::CString;

use curvebridge_cosim::VarType;

use crate::export::{c_str, ensure_initialized, guarded, type_name};
use crate::state_machine::{Instance, mask};
use crate::types::*;

/// Check the value-reference array and that every reference names a variable of type `t`.
///
/// # Safety
/// `vr` must be NULL or hold `n` value references.
unsafe fn refs<'a>(
    inst: &mut Instance,
    f: &str,
    t: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    values_null: bool,
) -> Result<&'a [u32], fmi2Status> {
    if n == 0 {
        return Ok(&[]);
    }
    if vr.is_null() || values_null {
        return Err(inst.error(f, &format!("vr or value is NULL with nvr = {n}")));
    }
    // SAFETY: per the function contract.
    let vrs = unsafe { std::slice::from_raw_parts(vr, n) };
    if t == VarType::Real
        && let Some(first) = curvebridge_cosim::consecutive_run(vrs)
        && inst.real_runs.block(first, n).is_some()
    {
        return Ok(vrs);
    }
    if let Some(&bad) = vrs.iter().find(|&&r| inst.variable(t, r).is_none()) {
        let msg = format!("unknown {} value reference {bad}", type_name(t));
        return Err(inst.error(f, &msg));
    }
    Ok(vrs)
}

/// Check that every referenced variable may be set in the current state.
fn settable(inst: &mut Instance, f: &str, t: VarType, vrs: &[u32]) -> Result<(), fmi2Status> {
    let state = inst.state as u8;
    if t == VarType::Real
        && let Some(first) = curvebridge_cosim::consecutive_run(vrs)
        && let Some(m) = inst.real_runs.block(first, vrs.len())
        && m & state != 0
    {
        return Ok(());
    }
    for &r in vrs {
        // `refs` checked that the reference exists.
        let Some(i) = inst.index.get(t, r) else {
            continue;
        };
        if inst.settable[i] & state == 0 {
            let why = inst
                .set_refusal(&inst.model.variables()[i])
                .unwrap_or_default();
            return Err(inst.error(f, &why));
        }
    }
    Ok(())
}

/// Shared body of the four getters: state, initialisation, references, then `read`.
unsafe fn get<T>(
    c: fmi2Component,
    f: &str,
    t: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
    read: impl FnOnce(&mut Instance, &[u32], &mut [T]) -> curvebridge_cosim::Result<()>,
) -> fmi2Status {
    // SAFETY: per the callers' contracts.
    unsafe {
        guarded(c, f, mask::GET, |inst| {
            if let Err(s) = ensure_initialized(inst, f) {
                return s;
            }
            let vrs = match refs(inst, f, t, vr, n, value.is_null()) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if n == 0 {
                return fmi2Status::fmi2OK;
            }
            let out = std::slice::from_raw_parts_mut(value, n);
            match read(inst, vrs, out) {
                Ok(()) => fmi2Status::fmi2OK,
                Err(e) => inst.error(f, &e.to_string()),
            }
        })
    }
}

/// Shared body of the four setters: state, references, settability, then `write`.
unsafe fn set<T>(
    c: fmi2Component,
    f: &str,
    t: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    write: impl FnOnce(&mut Instance, &[u32], &[T]) -> curvebridge_cosim::Result<()>,
) -> fmi2Status {
    // SAFETY: per the callers' contracts.
    unsafe {
        guarded(c, f, mask::SET, |inst| {
            let vrs = match refs(inst, f, t, vr, n, value.is_null()) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(s) = settable(inst, f, t, vrs) {
                return s;
            }
            if n == 0 {
                return fmi2Status::fmi2OK;
            }
            let vals = std::slice::from_raw_parts(value, n);
            match write(inst, vrs, vals) {
                Ok(()) => {
                    if inst.state == crate::state_machine::MachineState::InitializationMode {
                        // Outputs read next reflect these values (initialisation reruns).
                        inst.initialized = false;
                    }
                    fmi2Status::fmi2OK
                }
                Err(e) => inst.error(f, &e.to_string()),
            }
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// `vr` and `value` must be NULL or hold `n` elements.
pub unsafe fn get_real(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        get(c, "fmi2GetReal", VarType::Real, vr, n, value, |i, r, o| {
            i.model.get_real(r, o)
        })
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// As for [`get_real`].
pub unsafe fn get_integer(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        get(
            c,
            "fmi2GetInteger",
            VarType::Integer,
            vr,
            n,
            value,
            |i, r, o| i.model.get_integer(r, o),
        )
    }
}

/// `fmi2GetBoolean` (true → 1, false → 0).
///
/// # Safety
/// As for [`get_real`].
pub unsafe fn get_boolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        get(
            c,
            "fmi2GetBoolean",
            VarType::Boolean,
            vr,
            n,
            value,
            |i, r, o| {
                let mut b = vec![false; r.len()];
                i.model.get_boolean(r, &mut b)?;
                for (o, b) in o.iter_mut().zip(b) {
                    *o = if b { fmi2True } else { fmi2False };
                }
                Ok(())
            },
        )
    }
}

/// `fmi2GetString`: the returned pointers stay valid until the next call on this instance.
///
/// # Safety
/// As for [`get_real`].
pub unsafe fn get_string(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        get(
            c,
            "fmi2GetString",
            VarType::String,
            vr,
            n,
            value,
            |i, r, o| {
                let mut s = vec![String::new(); r.len()];
                i.model.get_string(r, &mut s)?;
                i.strings = s
                    .into_iter()
                    .map(|s| CString::new(s.replace('\0', " ")).unwrap_or_default())
                    .collect();
                for (o, s) in o.iter_mut().zip(&i.strings) {
                    *o = s.as_ptr();
                }
                Ok(())
            },
        )
    }
}

/// `fmi2SetReal`: non-finite values are refused with fmi2Error (logged).
///
/// # Safety
/// As for [`get_real`].
pub unsafe fn set_real(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        set(c, "fmi2SetReal", VarType::Real, vr, n, value, |i, r, v| {
            // One branch-free pass on the usual, all-finite path.
            if !curvebridge_cosim::all_finite(v)
                && let Some(k) = v.iter().position(|x| !x.is_finite())
            {
                let name = i
                    .variable(VarType::Real, r[k])
                    .map(|v| v.name.clone())
                    .unwrap_or_default();
                return Err(curvebridge_cosim::SubsystemError::InvalidValue {
                    name,
                    reason: format!("{} (vr {}) is not finite", v[k], r[k]),
                });
            }
            i.model.set_real(r, v)
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// As for [`get_real`].
pub unsafe fn set_integer(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        set(
            c,
            "fmi2SetInteger",
            VarType::Integer,
            vr,
            n,
            value,
            |i, r, v| i.model.set_integer(r, v),
        )
    }
}

/// `fmi2SetBoolean` (any non-zero value is true).
///
/// # Safety
/// As for [`get_real`].
pub unsafe fn set_boolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        set(
            c,
            "fmi2SetBoolean",
            VarType::Boolean,
            vr,
            n,
            value,
            |i, r, v| {
                let b: Vec<bool> = v.iter().map(|&x| x != 0).collect();
                i.model.set_boolean(r, &b)
            },
        )
    }
}

/// `fmi2SetString`: NULL or non-UTF-8 strings are refused.
///
/// # Safety
/// As for [`get_real`]; each string must be NULL or NUL-terminated.
pub unsafe fn set_string(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        set(
            c,
            "fmi2SetString",
            VarType::String,
            vr,
            n,
            value,
            |i, r, v| {
                let mut s = Vec::with_capacity(v.len());
                for (k, &p) in v.iter().enumerate() {
                    s.push(c_str(p).ok_or_else(|| {
                        curvebridge_cosim::SubsystemError::InvalidValue {
                            name: format!("vr {}", r[k]),
                            reason: "the string is NULL or not UTF-8".into(),
                        }
                    })?);
                }
                i.model.set_string(r, &s)
            },
        )
    }
}
