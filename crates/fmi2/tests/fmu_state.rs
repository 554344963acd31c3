//! FMU state on the toy: get/set/free, reuse, serialise into another instance, corrupted
//! bytes; restored runs continue bitwise identically.

mod toy;

use fmi2::api;
use fmi2::instance::{Core, State};
use fmi2::model::InstantiateContext;
use fmi2::types::*;
use std::ptr::null_mut;
use toy::*;

/// `n` steps of 0.05 from `t`, with a changing input, recording the outputs' bits.
fn run(i: &Inst, t: f64, n: usize) -> Vec<Vec<u64>> {
    (0..n)
        .map(|k| {
            let tk = t + k as f64 * 0.05;
            assert_eq!(i.set_real(VR_F, (3.0 * tk).sin()), fmi2OK);
            assert_eq!(i.step(tk, 0.05), fmi2OK);
            snapshot_values(i)
        })
        .collect()
}

fn get_state(i: &Inst) -> fmi2FMUstate {
    let mut s = null_mut();
    unsafe { assert_eq!(api::fmi2GetFMUstate::<Toy>(i.c, &mut s), fmi2OK) };
    assert!(!s.is_null());
    s
}

fn serialise(i: &Inst, s: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    unsafe {
        assert_eq!(
            api::fmi2SerializedFMUstateSize::<Toy>(i.c, s, &mut size),
            fmi2OK
        )
    };
    let mut bytes = vec![0u8; size];
    unsafe {
        assert_eq!(
            api::fmi2SerializeFMUstate::<Toy>(i.c, s, bytes.as_mut_ptr().cast(), size),
            fmi2OK
        )
    };
    bytes
}

fn deserialise(i: &Inst, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s = null_mut();
    let status = unsafe {
        api::fmi2DeSerializeFMUstate::<Toy>(i.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
    };
    (status, s)
}

fn free(i: &Inst, mut s: fmi2FMUstate) {
    unsafe { assert_eq!(api::fmi2FreeFMUstate::<Toy>(i.c, &mut s), fmi2OK) };
    assert!(s.is_null());
}

#[test]
fn restored_run_continues_bitwise_identically() {
    let i = Inst::initialised();
    run(&i, 0.0, 10);
    let s = get_state(&i);
    let first = run(&i, 0.5, 20);
    unsafe { assert_eq!(api::fmi2SetFMUstate::<Toy>(i.c, s), fmi2OK) };
    assert!((i.real(VR_TIME) - 0.5).abs() < 1e-12);
    let second = run(&i, 0.5, 20);
    assert_eq!(first, second);
    free(&i, s);
}

#[test]
fn get_fmu_state_reuses_the_given_state_and_free_sets_null() {
    let i = Inst::initialised();
    let s = get_state(&i);
    run(&i, 0.0, 3);
    let mut again = s;
    unsafe { assert_eq!(api::fmi2GetFMUstate::<Toy>(i.c, &mut again), fmi2OK) };
    assert_eq!(again, s);
    let before = run(&i, 0.15, 5);
    unsafe { api::fmi2SetFMUstate::<Toy>(i.c, s) };
    assert_eq!(run(&i, 0.15, 5), before);
    free(&i, s);
    let mut none: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(api::fmi2FreeFMUstate::<Toy>(i.c, &mut none), fmi2OK);
        assert_eq!(api::fmi2FreeFMUstate::<Toy>(i.c, null_mut()), fmi2OK);
        assert_eq!(api::fmi2SetFMUstate::<Toy>(i.c, null_mut()), fmi2Error);
    }
    i.expect_log(fmi2Error, "fmi2SetFMUstate: FMUstate is NULL");
}

#[test]
fn state_restores_the_state_machine_parameters_and_inputs() {
    let i = Inst::initialised();
    i.set_real(VR_K, 20.0);
    i.set_real(VR_F, 1.5);
    let s = get_state(&i);
    assert_eq!(i.terminate(), fmi2OK);
    assert_eq!(i.step(0.0, 0.1), fmi2Error);
    // Even from Error, SetFMUstate brings back StepComplete with its parameters and inputs.
    unsafe { assert_eq!(api::fmi2SetFMUstate::<Toy>(i.c, s), fmi2OK) };
    assert_eq!((i.real(VR_K), i.real(VR_F)), (20.0, 1.5));
    assert_eq!(i.step(0.0, 0.1), fmi2OK);
    free(&i, s);
    // A state taken in Instantiated restores Instantiated (so Get is illegal again).
    let i = Inst::new();
    let s = get_state(&i);
    i.init();
    unsafe { assert_eq!(api::fmi2SetFMUstate::<Toy>(i.c, s), fmi2OK) };
    assert_eq!(i.get_real(VR_X).0, fmi2Error);
    free(&i, s);
}

#[test]
fn serialised_state_continues_bitwise_identically_in_another_instance() {
    let a = Inst::initialised();
    a.set_real(VR_K, 12.5);
    run(&a, 0.0, 7);
    let s = get_state(&a);
    let bytes = serialise(&a, s);
    assert!(bytes.starts_with(b"FMI2RSST"));
    let expected = run(&a, 0.35, 30);

    let b = Inst::new();
    let (status, t) = deserialise(&b, &bytes);
    assert_eq!(status, fmi2OK);
    unsafe { assert_eq!(api::fmi2SetFMUstate::<Toy>(b.c, t), fmi2OK) };
    assert_eq!(run(&b, 0.35, 30), expected);
    // The serialised form is stable: serialising the deserialised state gives the same bytes.
    assert_eq!(serialise(&b, t), bytes);
    free(&a, s);
    free(&b, t);
}

#[test]
fn deserialise_reuses_a_given_state() {
    let a = Inst::initialised();
    let s = get_state(&a);
    let bytes = serialise(&a, s);
    let mut reused = get_state(&a);
    let before = reused;
    unsafe {
        assert_eq!(
            api::fmi2DeSerializeFMUstate::<Toy>(
                a.c,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut reused
            ),
            fmi2OK
        )
    };
    assert_eq!(reused, before);
    free(&a, s);
    free(&a, reused);
}

#[test]
fn corrupted_or_truncated_bytes_are_errors() {
    let a = Inst::initialised();
    run(&a, 0.0, 3);
    let s = get_state(&a);
    let bytes = serialise(&a, s);
    free(&a, s);
    let guid_end = 16 + fmi2::guid::<Toy>().len();
    let mut cases: Vec<(Vec<u8>, &str)> = vec![
        (Vec::new(), "too short"),
        (
            bytes[..bytes.len() - 1].to_vec(),
            "payload bytes, its header says",
        ),
        (
            [bytes.clone(), vec![0]].concat(),
            "payload bytes, its header says",
        ),
        (bytes[..10].to_vec(), "too short"),
    ];
    let mut flip = |k: usize, text: &'static str| {
        let mut b = bytes.clone();
        b[k] ^= 0x5a;
        cases.push((b, text));
    };
    flip(0, "bad magic");
    flip(8, "format version");
    flip(17, "serialised FMU state is of GUID");
    flip(guid_end, "payload bytes, its header says");
    flip(guid_end + 8, "checksum");
    for k in [
        guid_end + 16,
        guid_end + 20,
        bytes.len() / 2,
        bytes.len() - 1,
    ] {
        flip(k, "checksum");
    }
    for (bad, text) in cases {
        let b = Inst::new();
        let (status, t) = deserialise(&b, &bad);
        assert_eq!(status, fmi2Error, "{text}");
        assert!(t.is_null());
        b.expect_log(fmi2Error, text);
    }
    let b = Inst::new();
    let mut t = null_mut();
    unsafe {
        assert_eq!(
            api::fmi2DeSerializeFMUstate::<Toy>(b.c, std::ptr::null(), 10, &mut t),
            fmi2Error
        )
    };
    b.expect_log(fmi2Error, "serializedState is NULL");
}

#[test]
fn serialise_into_a_short_buffer_is_an_error() {
    let a = Inst::initialised();
    let s = get_state(&a);
    let bytes = serialise(&a, s);
    let mut short = vec![0u8; bytes.len() - 1];
    unsafe {
        assert_eq!(
            api::fmi2SerializeFMUstate::<Toy>(a.c, s, short.as_mut_ptr().cast(), short.len()),
            fmi2Error
        )
    };
    a.expect_log(fmi2Error, "the state needs");
    let b = Inst::initialised();
    let mut size = 0usize;
    unsafe {
        assert_eq!(
            api::fmi2SerializedFMUstateSize::<Toy>(b.c, s, null_mut()),
            fmi2Error
        )
    };
    unsafe {
        assert_eq!(
            api::fmi2SerializedFMUstateSize::<Toy>(b.c, null_mut(), &mut size),
            fmi2Error
        )
    };
    free(&a, s);
}

#[test]
fn restored_state_keeps_the_stop_time_of_the_restoring_experiment() {
    // A state saved at the end of a run with stop time 1 ...
    let a = Inst::new();
    unsafe {
        assert_eq!(
            api::fmi2SetupExperiment::<Toy>(a.c, fmi2False, 0.0, 0.0, fmi2True, 1.0),
            fmi2OK
        );
        assert_eq!(api::fmi2EnterInitializationMode::<Toy>(a.c), fmi2OK);
        assert_eq!(api::fmi2ExitInitializationMode::<Toy>(a.c), fmi2OK);
    }
    run(&a, 0.0, 20);
    let saved = get_state(&a);
    let bytes = serialise(&a, saved);
    free(&a, saved);
    assert_eq!(
        a.step(1.0, 0.05),
        fmi2Error,
        "stop time 1 holds in the saving run"
    );
    // ... restored into a fresh instance without a stop time continues past 1 s.
    let fresh = Inst::new();
    let (status, s) = deserialise(&fresh, &bytes);
    assert_eq!(status, fmi2OK);
    unsafe { assert_eq!(api::fmi2SetFMUstate::<Toy>(fresh.c, s), fmi2OK) };
    assert!((fresh.real(VR_TIME) - 1.0).abs() < 1e-12);
    assert_eq!(run(&fresh, 1.0, 4).len(), 4);
    free(&fresh, s);
}

/// A state of another instance, or memory of another FMU on this layer (a snapshot of
/// another GUID), is refused by address, never read: no crash, no huge allocation.
#[test]
fn a_state_of_another_instance_or_another_fmu_is_refused() {
    let a = Inst::initialised();
    let b = Inst::initialised();
    let s = get_state(&a);
    let mut foreign = fmi2::state::Snapshots::<Toy>::new("{another model}");
    let other = foreign
        .create(Core::fresh(&InstantiateContext {
            instance_name: "x".to_owned(),
            resource_dir: None,
        }))
        .cast::<std::ffi::c_void>();
    let mut garbage = vec![0xffu8; 64];
    for p in [s, other, garbage.as_mut_ptr().cast()] {
        unsafe {
            assert_eq!(api::fmi2SetFMUstate::<Toy>(b.c, p), fmi2Error);
            b.expect_log(fmi2Error, "is not a live FMU state of this instance");
            assert_eq!(api::fmi2Reset::<Toy>(b.c), fmi2OK);
            let mut q = p;
            assert_eq!(api::fmi2FreeFMUstate::<Toy>(b.c, &mut q), fmi2Error);
            assert_eq!(q, p);
            assert_eq!(api::fmi2Reset::<Toy>(b.c), fmi2OK);
        }
    }
    free(&a, s);
    // A freed state is refused too (a second free, or a set after the free).
    unsafe { assert_eq!(api::fmi2SetFMUstate::<Toy>(a.c, s), fmi2Error) };
    a.expect_log(fmi2Error, "freed already");
}

/// A deserialised state goes through the glue's checks (and the model's, see
/// `Model::check_restored`): each edited field is refused with a message naming it, even
/// with a correct checksum.
#[test]
fn an_edited_state_with_a_recomputed_checksum_is_refused_by_name() {
    let i = Inst::initialised();
    assert_eq!(i.step(0.0, 0.1), fmi2OK);
    let s = get_state(&i);
    let guid = fmi2::guid::<Toy>();
    let good: Core<Toy> = fmi2::state::deserialize(&serialise(&i, s), &guid).unwrap();
    type Edit = fn(&mut Core<Toy>);
    let cases: [(Edit, &str); 6] = [
        (|c| c.state = State::Fatal, "its instance state is Fatal"),
        (|c| c.model.time = f64::NAN, "model time NaN is not finite"),
        (|c| c.start_time = f64::INFINITY, "start time inf"),
        (
            |c| c.last_successful_time = f64::NAN,
            "last successful time NaN",
        ),
        (
            |c| c.last_successful_time = 5.0,
            "last successful time 5 is after the model time",
        ),
        (
            |c| c.last_step_status = fmi2Pending,
            "last step status fmi2Pending",
        ),
    ];
    for (edit, text) in cases {
        let mut core = good.clone();
        edit(&mut core);
        let bytes = fmi2::state::serialize(&core, &guid).unwrap();
        let (status, t) = deserialise(&i, &bytes);
        assert_eq!(status, fmi2Error, "{text}");
        assert!(t.is_null());
        i.expect_log(
            fmi2Error,
            &format!("fmi2DeSerializeFMUstate: serialised FMU state is invalid: {text}"),
        );
        unsafe { assert_eq!(api::fmi2Reset::<Toy>(i.c), fmi2OK) };
    }
    // The unedited state still deserialises.
    let (status, t) = deserialise(&i, &fmi2::state::serialize(&good, &guid).unwrap());
    assert_eq!(status, fmi2OK);
    free(&i, t);
    free(&i, s);
}

/// After fmi2Fatal the importer can still free its states (and the instance).
#[test]
fn states_can_be_freed_after_fatal() {
    let i = Inst::new();
    let s = get_state(&i);
    assert_eq!(i.set_string(VR_LABEL, "boom"), fmi2Fatal);
    free(&i, s);
}
