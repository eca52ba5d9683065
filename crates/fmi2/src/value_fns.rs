//! `fmi2Get*` / `fmi2Set*` for Real, Integer, Boolean and String: pointer and value
//! reference checks, the per-variable "may it be set now" rule of FMI 2.0.5 §4.2.4, and
//! the refusal of non-finite Real values (fmi2Error, logged: a NaN or infinite input would
//! otherwise poison the whole coupled run silently).

use std::ffi::CString;

use curvebridge_cosim::VarType;

use curvebridge_fmi_core::sequence::Sequence;

use crate::export::{c_str, ensure_initialized, guarded, type_name};
use crate::state_machine::{Category, Instance, mask};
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
) -> Result<Refs<'a>, fmi2Status> {
    if n == 0 {
        return Ok(Refs {
            vrs: &[],
            block: None,
        });
    }
    if vr.is_null() || values_null {
        return Err(inst.error(f, &format!("vr or value is NULL with nvr = {n}")));
    }
    // SAFETY: per the function contract.
    let vrs = unsafe { std::slice::from_raw_parts(vr, n) };
    if t == VarType::Real
        && let Some(first) = curvebridge_cosim::consecutive_run(vrs)
        && let Some(mask) = inst.real_runs.block(first, n)
    {
        return Ok(Refs {
            vrs,
            block: Some(mask),
        });
    }
    if let Some(&bad) = vrs.iter().find(|&&r| inst.variable(t, r).is_none()) {
        let msg = format!("unknown {} value reference {bad}", type_name(t));
        return Err(inst.error(f, &msg));
    }
    Ok(Refs { vrs, block: None })
}

/// Checked value references, and when they are one consecutive run inside a block of
/// equally settable Real variables, that block's mask of the states it may be set in
/// (found once per call: the per-step path checks the whole block at once).
struct Refs<'a> {
    vrs: &'a [u32],
    block: Option<u8>,
}

/// Whether the references lie in one block that may be set in the current state.
fn settable_block(inst: &Instance, block: Option<u8>) -> bool {
    block.is_some_and(|m| m & inst.state as u8 != 0)
}

/// Check that every referenced variable may be set in the current state.
fn settable(
    inst: &mut Instance,
    f: &str,
    t: VarType,
    vrs: &[u32],
    block: Option<u8>,
) -> Result<(), fmi2Status> {
    if settable_block(inst, block) {
        return Ok(());
    }
    let state = inst.state as u8;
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

/// The positions `k` at which a parameter is set to the value it already holds. Such a
/// set changes nothing, so it is accepted in every state as a logged no-op (a master
/// such as libcosim re-applies a system file's parameter values after initialisation;
/// FMI 2.0.5 §4.2.4 forbids changing a fixed parameter then, not naming its value again).
/// A real change goes on to [`settable`], which refuses it outside the allowed states.
fn unchanged_parameters<T>(
    inst: &Instance,
    t: VarType,
    (vrs, block): (&[u32], Option<u8>),
    vals: &[T],
    holds: &impl Fn(&Instance, u32, &T) -> bool,
) -> Vec<usize> {
    if settable_block(inst, block) {
        return Vec::new();
    }
    let vars = inst.model.variables();
    (0..vrs.len())
        .filter(|&k| {
            inst.index.get(t, vrs[k]).is_some_and(|i| {
                vars[i].causality == curvebridge_cosim::Causality::Parameter
                    && holds(inst, vrs[k], &vals[k])
            })
        })
        .collect()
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
                Ok(v) => v.vrs,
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

/// Shared body of the four setters: state, references, unchanged parameters (a logged
/// no-op, [`unchanged_parameters`]), settability of the rest, then `write`. `holds` tells
/// whether a variable holds a value already.
#[allow(clippy::too_many_arguments)]
unsafe fn set<T: Copy>(
    c: fmi2Component,
    f: &str,
    t: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    holds: impl Fn(&Instance, u32, &T) -> bool,
    write: impl FnOnce(&mut Instance, &[u32], &[T]) -> curvebridge_cosim::Result<()>,
) -> fmi2Status {
    // SAFETY: per the callers' contracts.
    unsafe {
        guarded(c, f, mask::SET, |inst| {
            let Refs { vrs, block } = match refs(inst, f, t, vr, n, value.is_null()) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if n == 0 {
                return fmi2Status::fmi2OK;
            }
            let vals = std::slice::from_raw_parts(value, n);
            let unchanged = unchanged_parameters(inst, t, (vrs, block), vals, &holds);
            let (kept_vrs, kept_vals): (Vec<u32>, Vec<T>);
            let (vrs, vals) = if unchanged.is_empty() {
                (vrs, vals)
            } else {
                let names: Vec<&str> = unchanged
                    .iter()
                    .filter_map(|&k| inst.variable(t, vrs[k]).map(|v| v.name.as_str()))
                    .collect();
                let msg = format!(
                    "{f}: {} already hold(s) the value set; nothing changes (state {:?})",
                    names.join(", "),
                    inst.state
                );
                inst.log(fmi2Status::fmi2OK, Category::Events, &msg);
                (kept_vrs, kept_vals) = (0..n)
                    .filter(|k| !unchanged.contains(k))
                    .map(|k| (vrs[k], vals[k]))
                    .unzip();
                if kept_vrs.is_empty() {
                    return fmi2Status::fmi2OK;
                }
                (&kept_vrs[..], &kept_vals[..])
            };
            // (A subset left after dropping unchanged parameters is checked value by value.)
            let block = block.filter(|_| unchanged.is_empty());
            if let Err(s) = settable(inst, f, t, vrs, block) {
                return s;
            }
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
        let holds = |i: &Instance, r: u32, x: &f64| {
            let mut y = [0.0];
            i.model.get_real(&[r], &mut y).is_ok() && (y[0] == *x || y[0].to_bits() == x.to_bits())
        };
        set(
            c,
            "fmi2SetReal",
            VarType::Real,
            vr,
            n,
            value,
            holds,
            |i, r, v| {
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
            },
        )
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
            |i, r, x| {
                let mut y = [0];
                i.model.get_integer(&[r], &mut y).is_ok() && y[0] == *x
            },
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
            |i, r, x| {
                let mut y = [false];
                i.model.get_boolean(&[r], &mut y).is_ok() && y[0] == (*x != 0)
            },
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
            |i, r, &p| {
                let mut y = [String::new()];
                // SAFETY (of the enclosing block): each string is NULL or NUL-terminated.
                let x = c_str(p);
                x.is_some_and(|x| i.model.get_string(&[r], &mut y).is_ok() && y[0] == x)
            },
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
