//! FMU states of an exported instance, whatever its FMI version (FMI 2.0.5 §2.1.8,
//! FMI 3.0 §2.2.6.4): `GetFMUState`, `SetFMUState`, `FreeFMUState` and the serialisation
//! functions, as operations on a [`Holder`] that answer `Ok` or the [`Refusal`] the
//! version's function logs.
//!
//! A state ([`SavedState`]) holds everything needed to continue: the calling-sequence
//! state, the experiment (start, stop, current time) and the subsystem's own state bytes
//! (time, states, inputs, parameters). An FMU state pointer is a boxed [`SavedState`];
//! each instance keeps the ones it handed out ([`StateTable`]), so a stale, foreign or
//! double-freed pointer is refused instead of being dereferenced, and the states the
//! importer forgot to free are freed with the instance. The serialised form is plain data
//! (`curvebridge_cosim::state`): the version's tag, a format version and the FMU's GUID or
//! instantiation token, so a state serialised in one process restores in another and a
//! state of another FMU, or of the other FMI version's twin, is refused.

use std::collections::HashSet;
use std::ffi::c_void;
use std::marker::PhantomData;

use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{Subsystem, SubsystemError};

use crate::sequence::{Sequence, StateSet};

const VERSION: u32 = 1;

/// The FMI-layer part of an instance that a state saves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress<M> {
    pub machine: M,
    pub setup_done: bool,
    pub initialized: bool,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub time: f64,
}

/// A saved instance state (what an FMU state pointer points to).
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState<M> {
    pub progress: Progress<M>,
    pub model: Vec<u8>,
}

/// An exported instance as far as its states go.
pub trait Holder: Sequence {
    fn subsystem(&self) -> &dyn Subsystem;
    fn subsystem_mut(&mut self) -> &mut dyn Subsystem;
    fn progress(&self) -> Progress<Self::Machine>;
    fn set_progress(&mut self, p: Progress<Self::Machine>);
    /// The FMU's GUID (FMI 2.0) or instantiation token (FMI 3.0).
    fn identity(&self) -> &str;
    fn states(&self) -> &StateTable<Self::Machine>;
    fn states_mut(&mut self) -> &mut StateTable<Self::Machine>;
}

impl<M: StateSet> SavedState<M> {
    /// Capture an instance.
    pub fn capture<H: Holder<Machine = M>>(inst: &H) -> Result<Self, SubsystemError> {
        let mut model = Vec::new();
        inst.subsystem().save_state(&mut model)?;
        Ok(SavedState {
            progress: inst.progress(),
            model,
        })
    }

    /// Capture an instance into this state, reusing its buffer (`GetFMUState` on a state
    /// handed out before: no allocation once the buffer has grown, and only the parts of
    /// the model state that changed since are copied).
    pub fn capture_into<H: Holder<Machine = M>>(&mut self, inst: &H) -> Result<(), SubsystemError> {
        // The model rewrites what changed since it wrote this state (`update_state`): the
        // result is the complete state all the same, as serialisation hands it out.
        inst.subsystem().update_state(&mut self.model)?;
        self.progress = inst.progress();
        Ok(())
    }

    /// Put this state back into an instance (the subsystem first: if it refuses, nothing
    /// of the FMI-layer fields changes).
    pub fn restore<H: Holder<Machine = M>>(&self, inst: &mut H) -> Result<(), SubsystemError> {
        inst.subsystem_mut().restore_state(&self.model)?;
        inst.set_progress(self.progress);
        Ok(())
    }

    /// Serialise, stamped with the FMU's identity (GUID or instantiation token).
    pub fn to_bytes(&self, identity: &str) -> Vec<u8> {
        let p = &self.progress;
        let mut out = Vec::with_capacity(self.model.len() + 96);
        StateWriter::new(&mut out, M::STATE_TAG, VERSION)
            .str(identity)
            .i32(p.machine.code() as i32)
            .bool(p.setup_done)
            .bool(p.initialized)
            .f64(p.start_time)
            .bool(p.stop_time.is_some())
            .f64(p.stop_time.unwrap_or(0.0))
            .f64(p.time)
            .u64(self.model.len() as u64);
        out.extend_from_slice(&self.model);
        out
    }

    /// Read a serialised state; refuses other FMUs' states and truncated data.
    pub fn from_bytes(bytes: &[u8], identity: &str) -> Result<Self, SubsystemError> {
        // The header: tag, version, identity (u64 length + bytes), i32, 2 bools, f64, bool,
        // 2 f64 and the u64 length of the model bytes that follow it.
        let header_len = 8 + 8 + identity.len() + 4 + 1 + 1 + 8 + 1 + 8 + 8 + 8;
        if bytes.len() < header_len {
            return Err(SubsystemError::State(format!(
                "serialised state of {} bytes is too short (header alone is {header_len})",
                bytes.len()
            )));
        }
        let mut r = StateReader::new(&bytes[..header_len], M::STATE_TAG, VERSION)?;
        let id = r.string()?;
        if id != identity {
            return Err(SubsystemError::State(format!(
                "state belongs to the FMU with {} {id}, not {identity}",
                M::IDENTITY
            )));
        }
        let code = r.i32()?;
        let machine = u8::try_from(code)
            .ok()
            .and_then(M::from_code)
            .filter(|m| *m != M::FATAL)
            .ok_or_else(|| SubsystemError::State(format!("bad machine state code {code}")))?;
        let (setup_done, initialized, start_time) = (r.bool()?, r.bool()?, r.f64()?);
        let (has_stop, stop, time) = (r.bool()?, r.f64()?, r.f64()?);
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
            progress: Progress {
                machine,
                setup_done,
                initialized,
                start_time,
                stop_time: has_stop.then_some(stop),
                time,
            },
            model: model.to_vec(),
        })
    }
}

/// The FMU states an instance handed out and that were not freed yet; dropping the table
/// frees them.
pub struct StateTable<M: StateSet> {
    handed: HashSet<usize>,
    _machine: PhantomData<M>,
}

impl<M: StateSet> Default for StateTable<M> {
    fn default() -> Self {
        StateTable {
            handed: HashSet::new(),
            _machine: PhantomData,
        }
    }
}

impl<M: StateSet> StateTable<M> {
    /// The saved state behind `s`, if this instance handed it out.
    fn lookup<'a>(&self, s: *mut c_void) -> Option<&'a mut SavedState<M>> {
        if s.is_null() || !self.handed.contains(&(s as usize)) {
            return None;
        }
        // SAFETY: registered pointers came from `Box::into_raw::<SavedState<M>>` and are
        // live until `remove`.
        unsafe { s.cast::<SavedState<M>>().as_mut() }
    }

    /// Hand out a new state.
    fn insert(&mut self, saved: SavedState<M>) -> *mut c_void {
        let p: *mut c_void = Box::into_raw(Box::new(saved)).cast();
        self.handed.insert(p as usize);
        p
    }

    /// Free a state this instance handed out; false if it did not.
    fn remove(&mut self, s: *mut c_void) -> bool {
        if self.lookup(s).is_none() {
            return false;
        }
        self.handed.remove(&(s as usize));
        // SAFETY: registered, so a live `Box::into_raw::<SavedState<M>>`, now unregistered.
        drop(unsafe { Box::from_raw(s.cast::<SavedState<M>>()) });
        true
    }

    /// How many states are handed out.
    pub fn len(&self) -> usize {
        self.handed.len()
    }

    pub fn is_empty(&self) -> bool {
        self.handed.is_empty()
    }
}

impl<M: StateSet> Drop for StateTable<M> {
    fn drop(&mut self) {
        for &s in &self.handed {
            // SAFETY: registered states came from `Box::into_raw::<SavedState<M>>`.
            drop(unsafe { Box::from_raw(s as *mut SavedState<M>) });
        }
    }
}

/// Why a state function refused, worded with the version's spelling of "FMU state".
#[derive(Debug)]
pub enum Refusal {
    /// The state pointer argument is NULL.
    NullPointer,
    /// `*state` is neither NULL nor one of this instance's states.
    NeitherNullNorOurs,
    /// The state is NULL or not one of this instance's.
    Unknown,
    /// `*state` (to free) is not one of this instance's states.
    NotOurs,
    /// The size argument is NULL.
    NullSize,
    /// The buffer is NULL or smaller than the serialised state.
    Buffer { size: usize, needed: usize },
    /// The serialised bytes or the state pointer are NULL.
    NullArguments,
    /// The subsystem could not save or restore, or the bytes are no state of this FMU.
    Model(SubsystemError),
}

impl Refusal {
    /// The message, with `word` the version's spelling of "FMU state".
    pub fn message(&self, word: &str) -> String {
        match self {
            Refusal::NullPointer => format!("{word} is NULL"),
            Refusal::NeitherNullNorOurs => {
                format!("*{word} is neither NULL nor a state of this instance")
            }
            Refusal::Unknown => format!("{word} is NULL or not a state of this instance"),
            Refusal::NotOurs => format!("*{word} is not a state of this instance"),
            Refusal::NullSize => "size is NULL".to_string(),
            Refusal::Buffer { size, needed } => {
                format!("buffer is NULL or too small ({size} < {needed} bytes)")
            }
            Refusal::NullArguments => format!("serializedState or {word} is NULL"),
            Refusal::Model(e) => e.to_string(),
        }
    }
}

impl From<SubsystemError> for Refusal {
    fn from(e: SubsystemError) -> Self {
        Refusal::Model(e)
    }
}

/// The version's status for an operation's result: OK, or the refusal logged as an error
/// of `func`.
pub fn answer<H: Holder>(inst: &mut H, func: &str, r: Result<(), Refusal>) -> H::Status {
    match r {
        Ok(()) => H::OK,
        Err(e) => inst.error(func, &e.message(H::Machine::FMU_STATE)),
    }
}

/// Store `saved` at `*state`: overwrite the registered state there, or hand out a new one.
///
/// # Safety
/// `state` must be non-null and writable.
unsafe fn store<H: Holder>(
    inst: &mut H,
    state: *mut *mut c_void,
    saved: SavedState<H::Machine>,
) -> Result<(), Refusal> {
    // SAFETY: per the function contract.
    let current = unsafe { *state };
    if current.is_null() {
        let p = inst.states_mut().insert(saved);
        // SAFETY: per the function contract.
        unsafe { *state = p };
        Ok(())
    } else if let Some(existing) = inst.states().lookup(current) {
        *existing = saved;
        Ok(())
    } else {
        Err(Refusal::NeitherNullNorOurs)
    }
}

/// `GetFMUState`: a new state at a NULL `*state`, else the state there overwritten.
///
/// # Safety
/// `state` must be NULL or writable.
pub unsafe fn get<H: Holder>(inst: &mut H, state: *mut *mut c_void) -> Result<(), Refusal> {
    if state.is_null() {
        return Err(Refusal::NullPointer);
    }
    // SAFETY: per the function contract.
    let current = unsafe { *state };
    if let Some(existing) = inst.states().lookup(current) {
        // Overwrite in place, reusing the buffer.
        return Ok(existing.capture_into(inst)?);
    }
    let saved = SavedState::capture(inst)?;
    // SAFETY: non-null and writable.
    unsafe { store(inst, state, saved) }
}

/// `SetFMUState`: restores time, states, inputs, parameters and the calling-sequence state;
/// the saved state stays valid.
pub fn set<H: Holder>(inst: &mut H, state: *mut c_void) -> Result<(), Refusal> {
    // Restored in place, not cloned first: the state is a separate allocation the instance
    // only points to (the copy cost as much as the restore).
    let saved = inst.states().lookup(state).ok_or(Refusal::Unknown)?;
    Ok(saved.restore(inst)?)
}

/// `FreeFMUState`: frees `*state` and sets it to NULL (a NULL `*state` is a no-op).
///
/// # Safety
/// `state` must be NULL or writable.
pub unsafe fn free<H: Holder>(inst: &mut H, state: *mut *mut c_void) -> Result<(), Refusal> {
    if state.is_null() {
        return Err(Refusal::NullPointer);
    }
    // SAFETY: per the function contract.
    let s = unsafe { *state };
    if s.is_null() {
        return Ok(());
    }
    if !inst.states_mut().remove(s) {
        return Err(Refusal::NotOurs);
    }
    // SAFETY: per the function contract.
    unsafe { *state = std::ptr::null_mut() };
    Ok(())
}

/// `SerializedFMUStateSize`.
///
/// # Safety
/// `size` must be NULL or writable.
pub unsafe fn serialized_size<H: Holder>(
    inst: &mut H,
    state: *mut c_void,
    size: *mut usize,
) -> Result<(), Refusal> {
    let saved = inst.states().lookup(state).ok_or(Refusal::Unknown)?;
    if size.is_null() {
        return Err(Refusal::NullSize);
    }
    // SAFETY: non-null and writable per the function contract.
    unsafe { *size = saved.to_bytes(inst.identity()).len() };
    Ok(())
}

/// `SerializeFMUState` into a buffer of at least the serialised size.
///
/// # Safety
/// `bytes` must be NULL or hold `size` writable bytes.
pub unsafe fn serialize<H: Holder>(
    inst: &mut H,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Result<(), Refusal> {
    let saved = inst.states().lookup(state).ok_or(Refusal::Unknown)?;
    let data = saved.to_bytes(inst.identity());
    if bytes.is_null() || size < data.len() {
        return Err(Refusal::Buffer {
            size,
            needed: data.len(),
        });
    }
    // SAFETY: `bytes` holds at least `data.len()` writable bytes (checked above).
    unsafe { std::ptr::copy_nonoverlapping(data.as_ptr(), bytes, data.len()) };
    Ok(())
}

/// `DeserializeFMUState`: refuses truncated data and states of other FMUs.
///
/// # Safety
/// `bytes` must be NULL or hold `size` bytes; `state` must be NULL or writable.
pub unsafe fn deserialize<H: Holder>(
    inst: &mut H,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Result<(), Refusal> {
    if bytes.is_null() || state.is_null() {
        return Err(Refusal::NullArguments);
    }
    // SAFETY: per the function contract.
    let data = unsafe { std::slice::from_raw_parts(bytes, size) };
    let saved = SavedState::from_bytes(data, inst.identity())?;
    // SAFETY: non-null and writable.
    unsafe { store(inst, state, saved) }
}

/// Set the experiment up (`fmi2SetupExperiment`, the experiment part of
/// `fmi3EnterInitializationMode`): a finite start time, a stop time (if any) finite and
/// not before it; the subsystem's `setup`; then the instance's experiment and time.
pub fn setup_experiment<H: Holder>(
    inst: &mut H,
    func: &str,
    start_time: f64,
    stop: Option<f64>,
) -> Result<(), H::Status> {
    if !start_time.is_finite() {
        return Err(inst.error(func, &format!("startTime = {start_time} is not finite")));
    }
    if let Some(s) = stop
        && !(s.is_finite() && s >= start_time)
    {
        let msg = format!("stopTime = {s} is not a finite time ≥ startTime = {start_time}");
        return Err(inst.error(func, &msg));
    }
    if let Err(e) = inst.subsystem_mut().setup(start_time, stop) {
        return Err(inst.error(func, &e.to_string()));
    }
    let p = inst.progress();
    inst.set_progress(Progress {
        setup_done: true,
        start_time,
        stop_time: stop,
        time: start_time,
        ..p
    });
    Ok(())
}

/// Run `Subsystem::initialize` in initialization mode when values were set since it last
/// ran (at an output read or on leaving initialization mode).
pub fn ensure_initialized<H: Holder>(inst: &mut H, func: &str) -> Result<(), H::Status> {
    let p = inst.progress();
    if p.machine == H::Machine::INITIALIZATION_MODE && !p.initialized {
        if let Err(e) = inst.subsystem_mut().initialize() {
            return Err(inst.error(func, &e.to_string()));
        }
        inst.set_progress(Progress {
            initialized: true,
            ..p
        });
    }
    Ok(())
}

/// Implement [`Sequence`] and [`Holder`] for a version's instance type, which has the
/// fields `state` (the machine state), `model` (`Box<dyn Subsystem>`), `setup_done`,
/// `initialized`, `start_time`, `stop_time`, `time`, `states` (a [`StateTable`]), `enabled`
/// (the log category bits) and the identity field named, and the methods `is_enabled(category)` and
/// `log(status, category, msg)` with categories `Events`, `Calls` and `StatusError`.
///
/// ```ignore
/// curvebridge_fmi_core::impl_instance!(Instance {
///     machine: MachineState,
///     status: fmi2Status { ok: fmi2OK, error: fmi2Error, fatal: fmi2Fatal },
///     identity: guid,
///     category: Category,
/// });
/// ```
#[macro_export]
macro_rules! impl_instance {
    ($inst:ty {
        machine: $m:ty,
        status: $s:ident { ok: $ok:ident, error: $err:ident, fatal: $fatal:ident },
        identity: $id:ident,
        category: $cat:ident $(,)?
    }) => {
        impl $crate::sequence::Sequence for $inst {
            type Status = $s;
            type Machine = $m;
            const OK: $s = $s::$ok;
            const ERROR: $s = $s::$err;
            const FATAL: $s = $s::$fatal;

            fn machine(&self) -> $m {
                self.state
            }

            fn set_machine(&mut self, m: $m) {
                self.state = m;
            }

            fn log_call(&self, func: &str) {
                if self.is_enabled($cat::Calls) {
                    self.log($s::$ok, $cat::Calls, func);
                }
            }

            fn log_failure(&self, status: $s, msg: &str) {
                self.log(status, $cat::StatusError, msg);
            }

            fn log_event(&self, msg: &str) {
                self.log($s::$ok, $cat::Events, msg);
            }

            fn log_mask(&mut self) -> &mut u32 {
                &mut self.enabled
            }
        }

        impl $crate::fmu_state::Holder for $inst {
            fn subsystem(&self) -> &dyn ::curvebridge_cosim::Subsystem {
                &*self.model
            }

            fn subsystem_mut(&mut self) -> &mut dyn ::curvebridge_cosim::Subsystem {
                &mut *self.model
            }

            fn progress(&self) -> $crate::fmu_state::Progress<$m> {
                $crate::fmu_state::Progress {
                    machine: self.state,
                    setup_done: self.setup_done,
                    initialized: self.initialized,
                    start_time: self.start_time,
                    stop_time: self.stop_time,
                    time: self.time,
                }
            }

            fn set_progress(&mut self, p: $crate::fmu_state::Progress<$m>) {
                self.state = p.machine;
                self.setup_done = p.setup_done;
                self.initialized = p.initialized;
                self.start_time = p.start_time;
                self.stop_time = p.stop_time;
                self.time = p.time;
            }

            fn identity(&self) -> &str {
                &self.$id
            }

            fn states(&self) -> &$crate::fmu_state::StateTable<$m> {
                &self.states
            }

            fn states_mut(&mut self) -> &mut $crate::fmu_state::StateTable<$m> {
                &mut self.states
            }
        }
    };
}
