//! `fmi2::export!` for the toy model, called through its exported functions: proves the
//! macro forwards every function to the generic layer, whatever model it is given.

mod toy;

use toy::Toy;

fmi2::export!(Toy);

use fmi2::types::*;
use fmi2_exports as x;
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};
use toy::{VR_F, VR_LABEL, VR_X};

#[test]
fn a_whole_run_through_the_exported_symbols() {
    let guid = CString::new(fmi2::guid::<Toy>()).unwrap();
    // No logger: refused.
    let none = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    unsafe {
        assert!(x::fmi2Instantiate(
            c"a".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &none,
            0,
            0
        )
        .is_null());
        assert_eq!(CStr::from_ptr(x::fmi2GetVersion()).to_str(), Ok("2.0"));
        assert_eq!(
            CStr::from_ptr(x::fmi2GetTypesPlatform()).to_str(),
            Ok("default")
        );
    }
    let log = fmi2::log::MemorySink::default();
    let c = fmi2::api::instantiate_with_sink::<Toy>(
        Some("x"),
        fmi2Type::fmi2CoSimulation,
        Some(guid.to_str().unwrap()),
        Some("file:///tmp"),
        Box::new(log.clone()),
        true,
    );
    unsafe {
        assert_eq!(
            x::fmi2SetDebugLogging(c, fmi2True, 0, null()),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            x::fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(x::fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(x::fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        let (vr, f) = (VR_F, 2.0);
        assert_eq!(x::fmi2SetReal(c, &vr, 1, &f), fmi2Status::fmi2OK);
        let mut st = null_mut();
        assert_eq!(x::fmi2GetFMUstate(c, &mut st), fmi2Status::fmi2OK);
        let mut size = 0;
        assert_eq!(
            x::fmi2SerializedFMUstateSize(c, st, &mut size),
            fmi2Status::fmi2OK
        );
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(
            x::fmi2SerializeFMUstate(c, st, bytes.as_mut_ptr(), size),
            fmi2Status::fmi2OK
        );
        let mut st2 = null_mut();
        assert_eq!(
            x::fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut st2),
            fmi2Status::fmi2OK
        );
        assert_eq!(x::fmi2DoStep(c, 0.0, 0.5, fmi2True), fmi2Status::fmi2OK);
        let vr = VR_X;
        let mut a = 0.0;
        assert_eq!(x::fmi2GetReal(c, &vr, 1, &mut a), fmi2Status::fmi2OK);
        assert_eq!(x::fmi2SetFMUstate(c, st2), fmi2Status::fmi2OK);
        assert_eq!(x::fmi2DoStep(c, 0.0, 0.5, fmi2True), fmi2Status::fmi2OK);
        let mut b = 0.0;
        assert_eq!(x::fmi2GetReal(c, &vr, 1, &mut b), fmi2Status::fmi2OK);
        assert_eq!(a.to_bits(), b.to_bits());
        let mut t = 0.0;
        assert_eq!(
            x::fmi2GetRealStatus(c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut t),
            fmi2Status::fmi2OK
        );
        assert_eq!(t, 0.5);
        let mut n = 0;
        assert_eq!(
            x::fmi2GetIntegerStatus(c, fmi2StatusKind::fmi2DoStepStatus, &mut n),
            fmi2Status::fmi2Discard
        );
        let mut s = fmi2Status::fmi2Fatal;
        assert_eq!(
            x::fmi2GetStatus(c, fmi2StatusKind::fmi2DoStepStatus, &mut s),
            fmi2Status::fmi2OK
        );
        let mut flag = 5;
        assert_eq!(
            x::fmi2GetBooleanStatus(c, fmi2StatusKind::fmi2Terminated, &mut flag),
            fmi2Status::fmi2OK
        );
        let mut p = null();
        assert_eq!(
            x::fmi2GetStringStatus(c, fmi2StatusKind::fmi2PendingStatus, &mut p),
            fmi2Status::fmi2Discard
        );
        let vr = VR_LABEL;
        assert_eq!(x::fmi2GetString(c, &vr, 1, &mut p), fmi2Status::fmi2OK);
        assert_eq!(CStr::from_ptr(p).to_str(), Ok("toy"));
        let (vr, mut i, mut bo) = (13, 0, 0);
        assert_eq!(x::fmi2GetInteger(c, &vr, 1, &mut i), fmi2Status::fmi2OK);
        assert_eq!(x::fmi2SetInteger(c, &vr, 1, &i), fmi2Status::fmi2Error); // fixed after init
        assert_eq!(x::fmi2Reset(c), fmi2Status::fmi2OK);
        let vr = 12;
        assert_eq!(x::fmi2SetBoolean(c, &vr, 1, &fmi2True), fmi2Status::fmi2OK);
        let vr = VR_LABEL;
        assert_eq!(
            x::fmi2SetString(c, &vr, 1, &c"y".as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(x::fmi2GetBoolean(c, &vr, 1, &mut bo), fmi2Status::fmi2Error); // Instantiated
        assert_eq!(x::fmi2Reset(c), fmi2Status::fmi2OK);
        assert_eq!(x::fmi2CancelStep(c), fmi2Status::fmi2Error);
        assert_eq!(x::fmi2Reset(c), fmi2Status::fmi2OK);
        assert_eq!(
            x::fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            fmi2Status::fmi2Error
        );
        assert_eq!(x::fmi2Reset(c), fmi2Status::fmi2OK);
        assert_eq!(
            x::fmi2SetRealInputDerivatives(c, null(), 0, null(), null()),
            fmi2Status::fmi2Error
        );
        assert_eq!(x::fmi2Reset(c), fmi2Status::fmi2OK);
        assert_eq!(
            x::fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()),
            fmi2Status::fmi2Error
        );
        assert_eq!(x::fmi2Reset(c), fmi2Status::fmi2OK);
        assert_eq!(x::fmi2Terminate(c), fmi2Status::fmi2Error); // not from Instantiated
        assert_eq!(x::fmi2FreeFMUstate(c, &mut st), fmi2Status::fmi2OK);
        assert_eq!(x::fmi2FreeFMUstate(c, &mut st2), fmi2Status::fmi2OK);
        x::fmi2FreeInstance(c);
        x::fmi2FreeInstance(null_mut());
    }
    assert!(log
        .records()
        .iter()
        .any(|r| r.message.contains("fmi2CancelStep: illegal call sequence")));
}
