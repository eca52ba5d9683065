//! The serialised FMU state (FMI 2.0.5 §2.1.8 `fmi2SerializeFMUstate` /
//! `fmi2DeSerializeFMUstate`; FMI 3.0 §2.2.6.4): what one process writes, another reads
//! back unchanged, and data that is not a state of this FMU is refused with a reason,
//! never misread.

use curvebridge_fmi_core::fmu_state::{Progress, SavedState};

curvebridge_fmi_core::state_set! {
    /// A calling sequence for the test, spelled like FMI 2.0's.
    pub enum Machine {
        Instantiated = 1, InitializationMode = 2, StepComplete = 4, StepFailed = 8,
        Terminated = 16, Error = 32, Fatal = 64,
    }
    spelled "FMUstate", tagged *b"CBFT", identified by "GUID"
}

const GUID: &str = "{8c4e810f-3df3-4a00-8276-176fa3c9f000}";

fn state() -> SavedState<Machine> {
    SavedState {
        progress: Progress {
            machine: Machine::StepComplete,
            setup_done: true,
            initialized: true,
            start_time: 0.5,
            stop_time: Some(25.356),
            time: 3.000_000_000_000_001_8,
        },
        // Model bytes with every byte value, so no framing byte can hide in them.
        model: (0..=255u8).chain(0..=255u8).collect(),
    }
}

fn refusal(bytes: &[u8], identity: &str) -> String {
    match SavedState::<Machine>::from_bytes(bytes, identity) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_state_round_trips_bit_for_bit_with_and_without_a_stop_time() {
    let s = state();
    let bytes = s.to_bytes(GUID);
    assert_eq!(SavedState::from_bytes(&bytes, GUID).unwrap(), s);
    let mut open = state();
    open.progress.stop_time = None;
    open.progress.machine = Machine::InitializationMode;
    open.model.clear();
    let back = SavedState::from_bytes(&open.to_bytes(GUID), GUID).unwrap();
    assert_eq!(back, open);
    assert_eq!(back.progress.stop_time, None);
}

#[test]
fn a_state_of_another_fmu_is_refused_naming_both_identities() {
    let bytes = state().to_bytes(GUID);
    let other = "{00000000-0000-0000-0000-000000000001}";
    let e = refusal(&bytes, other);
    assert!(e.contains(GUID) && e.contains(other), "{e}");
}

#[test]
fn truncated_or_padded_data_is_refused_with_its_length() {
    let bytes = state().to_bytes(GUID);
    let e = refusal(&bytes[..10], GUID);
    assert!(e.contains("10 bytes is too short"), "{e}");
    let e = refusal(&bytes[..bytes.len() - 1], GUID);
    assert!(e.contains("announces 512 model bytes but holds 511"), "{e}");
    let mut longer = bytes.clone();
    longer.push(0);
    let e = refusal(&longer, GUID);
    assert!(e.contains("holds 513"), "{e}");
}

#[test]
fn a_state_in_no_or_the_fatal_machine_state_is_refused() {
    // The machine code sits right after the tag, format version and identity.
    let at = 8 + 8 + GUID.len();
    for code in [3i32, 0, 128, Machine::Fatal as i32] {
        let mut bytes = state().to_bytes(GUID);
        bytes[at..at + 4].copy_from_slice(&code.to_le_bytes());
        let e = refusal(&bytes, GUID);
        assert!(e.contains(&format!("bad machine state code {code}")), "{e}");
    }
}

#[test]
fn another_versions_twin_or_a_newer_format_is_refused() {
    let mut bytes = state().to_bytes(GUID);
    bytes[..4].copy_from_slice(b"CBF2");
    let e = refusal(&bytes, GUID);
    assert!(
        e.contains("not a state of this model (expected tag \"CBFT\")"),
        "{e}"
    );
    let zeros = vec![0u8; bytes.len()];
    assert!(refusal(&zeros, GUID).contains("expected tag"));
    let mut newer = state().to_bytes(GUID);
    newer[4..8].copy_from_slice(&2u32.to_le_bytes());
    let e = refusal(&newer, GUID);
    assert!(
        e.contains("state format version 2, this model reads version 1"),
        "{e}"
    );
}
