//! Chassis.fmu through its exported C symbols, in-process (the `chassis` rlib): call
//! sequences, NULL arguments, unknown value references, settability, NaN, communication
//! points, FMU state round trips (in place, serialised, into another instance), corrupted
//! bytes, start values against the XML, threads, and (feature `panic-test`) a panic coming
//! back as fmi2Fatal. Variables are picked from the table by kind, not by hard-coded name.
//!
//! The logger is the variadic C function of tests/c/logger.c, which formats with vsnprintf
//! as importers do (a '%' passed as format would show); see `c_logger` for the fallback.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod exported {
    use chassis::Chassis;
    use fmi2::model::Model;
    use fmi2::types::fmi2Status::*;
    use fmi2::types::*;
    use fmi2::variable::{Accessor, Causality, Variability, Variable};
    use std::ffi::{c_char, CStr, CString};
    use std::ptr::{null, null_mut};
    use std::sync::Mutex;

    // The exports of the chassis library (`fmi2::export!(Chassis)` in src/lib.rs).
    extern "C" {
        fn fmi2GetVersion() -> *const c_char;
        fn fmi2GetTypesPlatform() -> *const c_char;
        fn fmi2SetDebugLogging(
            c: fmi2Component,
            on: fmi2Boolean,
            n: usize,
            categories: *const fmi2String,
        ) -> fmi2Status;
        fn fmi2Instantiate(
            name: fmi2String,
            ty: fmi2Type,
            guid: fmi2String,
            resources: fmi2String,
            functions: *const fmi2CallbackFunctions,
            visible: fmi2Boolean,
            logging_on: fmi2Boolean,
        ) -> fmi2Component;
        fn fmi2FreeInstance(c: fmi2Component);
        fn fmi2SetupExperiment(
            c: fmi2Component,
            tol_defined: fmi2Boolean,
            tol: fmi2Real,
            start: fmi2Real,
            stop_defined: fmi2Boolean,
            stop: fmi2Real,
        ) -> fmi2Status;
        fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status;
        fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status;
        fn fmi2Terminate(c: fmi2Component) -> fmi2Status;
        fn fmi2Reset(c: fmi2Component) -> fmi2Status;
        fn fmi2GetReal(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *mut fmi2Real,
        ) -> fmi2Status;
        fn fmi2GetInteger(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *mut fmi2Integer,
        ) -> fmi2Status;
        fn fmi2GetBoolean(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *mut fmi2Boolean,
        ) -> fmi2Status;
        fn fmi2GetString(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *mut fmi2String,
        ) -> fmi2Status;
        fn fmi2SetReal(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *const fmi2Real,
        ) -> fmi2Status;
        fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status;
        fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status;
        fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status;
        fn fmi2SerializedFMUstateSize(
            c: fmi2Component,
            s: fmi2FMUstate,
            size: *mut usize,
        ) -> fmi2Status;
        fn fmi2SerializeFMUstate(
            c: fmi2Component,
            s: fmi2FMUstate,
            bytes: *mut fmi2Byte,
            size: usize,
        ) -> fmi2Status;
        fn fmi2DeSerializeFMUstate(
            c: fmi2Component,
            bytes: *const fmi2Byte,
            size: usize,
            s: *mut fmi2FMUstate,
        ) -> fmi2Status;
        fn fmi2DoStep(
            c: fmi2Component,
            t: fmi2Real,
            h: fmi2Real,
            no_set_prior: fmi2Boolean,
        ) -> fmi2Status;
        fn fmi2CancelStep(c: fmi2Component) -> fmi2Status;
        fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, v: *mut fmi2Real) -> fmi2Status;
        fn fmi2GetBooleanStatus(
            c: fmi2Component,
            s: fmi2StatusKind,
            v: *mut fmi2Boolean,
        ) -> fmi2Status;
        fn fmi2GetIntegerStatus(
            c: fmi2Component,
            s: fmi2StatusKind,
            v: *mut fmi2Integer,
        ) -> fmi2Status;
    }

    // ---- harness ----

    #[derive(Default)]
    struct Env {
        lines: Mutex<Vec<(String, fmi2Status, String, String)>>,
    }

    type VariadicLogger = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );

    /// Stores one formatted message; `format` is what the FMU passed as the format string.
    unsafe fn record(
        env: fmi2ComponentEnvironment,
        name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        format: fmi2String,
        text: fmi2String,
    ) {
        let s = |p: fmi2String| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
        assert_eq!(s(format), "%s", "messages go through %s");
        let env = unsafe { &*(env as *const Env) };
        env.lines
            .lock()
            .unwrap()
            .push((s(name), status, s(category), s(text)));
    }

    // The real variadic C logger of tests/c/logger.c (vsnprintf, like an importer), linked
    // in by build.rs; it calls back here.
    #[cfg(c_test_logger)]
    mod c_logger {
        use super::*;
        extern "C" {
            pub fn fmi2_test_logger(
                env: fmi2ComponentEnvironment,
                name: fmi2String,
                status: fmi2Status,
                category: fmi2String,
                message: fmi2String,
                ...
            );
        }
        #[no_mangle]
        unsafe extern "C" fn fmi2_test_record(
            env: fmi2ComponentEnvironment,
            name: fmi2String,
            status: fmi2Status,
            category: fmi2String,
            format: fmi2String,
            text: fmi2String,
        ) {
            unsafe { record(env, name, status, category, format, text) }
        }
        pub fn logger() -> VariadicLogger {
            fmi2_test_logger
        }
    }

    // Without a C compiler: Rust cannot define a variadic function on stable, so the stand-in
    // takes the one argument the FMU passes after "%s" as a sixth fixed argument, which on
    // x86-64 System V arrives in the same register as the variadic one.
    #[cfg(not(c_test_logger))]
    mod c_logger {
        use super::*;
        type FixedLogger = unsafe extern "C" fn(
            fmi2ComponentEnvironment,
            fmi2String,
            fmi2Status,
            fmi2String,
            fmi2String,
            fmi2String,
        );
        unsafe extern "C" fn stand_in(
            env: fmi2ComponentEnvironment,
            name: fmi2String,
            status: fmi2Status,
            category: fmi2String,
            format: fmi2String,
            arg: fmi2String,
        ) {
            unsafe { record(env, name, status, category, format, arg) }
        }
        pub fn logger() -> VariadicLogger {
            let f: FixedLogger = stand_in;
            // SAFETY: see the comment above this module.
            unsafe { std::mem::transmute::<FixedLogger, VariadicLogger>(f) }
        }
    }

    fn callbacks(env: &Env) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: Some(c_logger::logger()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: env as *const Env as *mut _,
        }
    }

    fn guid() -> CString {
        CString::new(fmi2::guid::<Chassis>()).unwrap()
    }

    fn resources() -> CString {
        CString::new(format!(
            "file://{}/resources/",
            env!("CARGO_MANIFEST_DIR").replace(' ', "%20")
        ))
        .unwrap()
    }

    struct Fmu {
        c: fmi2Component,
        env: Box<Env>,
        _functions: Box<fmi2CallbackFunctions>,
    }

    impl Drop for Fmu {
        fn drop(&mut self) {
            unsafe { fmi2FreeInstance(self.c) }
        }
    }

    impl Fmu {
        fn new() -> Fmu {
            let env = Box::<Env>::default();
            let functions = Box::new(callbacks(&env));
            let (g, r) = (guid(), resources());
            let c = unsafe {
                fmi2Instantiate(
                    c"chassis1".as_ptr(),
                    fmi2Type::fmi2CoSimulation,
                    g.as_ptr(),
                    r.as_ptr(),
                    &*functions,
                    fmi2False,
                    fmi2False,
                )
            };
            assert!(
                !c.is_null(),
                "instantiate failed: {:?}",
                env.lines.lock().unwrap()
            );
            Fmu {
                c,
                env,
                _functions: functions,
            }
        }
        fn initialised() -> Fmu {
            let f = Fmu::new();
            f.init();
            f
        }
        fn init(&self) {
            unsafe {
                assert_eq!(
                    fmi2SetupExperiment(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                    fmi2OK
                );
                assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
                let s = fmi2ExitInitializationMode(self.c);
                assert!(
                    s <= fmi2Warning,
                    "exit initialization: {s:?} {:?}",
                    self.lines()
                );
            }
        }
        fn lines(&self) -> Vec<(String, fmi2Status, String, String)> {
            std::mem::take(&mut *self.env.lines.lock().unwrap())
        }
        fn expect_log(&self, status: fmi2Status, text: &str) {
            let lines = self.lines();
            assert!(
                lines
                    .iter()
                    .any(|l| l.1 == status && l.3.contains(text) && l.0 == "chassis1"),
                "no {status:?} line with {text:?} in {lines:#?}"
            );
        }
        fn get(&self, vr: u32) -> (fmi2Status, f64) {
            let mut x = f64::NAN;
            let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut x) };
            (s, x)
        }
        /// The instance time (the FMU declares no `time` variable).
        fn time(&self) -> (fmi2Status, f64) {
            let mut t = f64::NAN;
            let s = unsafe {
                fmi2GetRealStatus(self.c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut t)
            };
            (s, t)
        }
        fn set(&self, vr: u32, x: f64) -> fmi2Status {
            unsafe { fmi2SetReal(self.c, &vr, 1, &x) }
        }
        fn step(&self, t: f64, h: f64) -> fmi2Status {
            unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
        }
        /// Every Real output's bits.
        fn outputs(&self) -> Vec<u64> {
            let vrs = real_vrs(|v| v.causality == Causality::Output);
            let mut values = vec![0.0; vrs.len()];
            assert_eq!(
                unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) },
                fmi2OK
            );
            values.iter().map(|x| x.to_bits()).collect()
        }
        /// `n` steps of `h` from `t`, returning the outputs after each.
        fn run(&self, t: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
            (0..n)
                .map(|k| {
                    let s = self.step(t + k as f64 * h, h);
                    assert!(
                        s <= fmi2Warning,
                        "step {k} from {t}: {s:?} {:?}",
                        self.lines()
                    );
                    self.outputs()
                })
                .collect()
        }
        fn state(&self) -> fmi2FMUstate {
            let mut s = null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, fmi2OK);
            s
        }
        fn free_state(&self, mut s: fmi2FMUstate) {
            assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, fmi2OK);
            assert!(s.is_null());
        }
        fn serialise(&self, s: fmi2FMUstate) -> Vec<u8> {
            let mut size = 0;
            assert_eq!(
                unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) },
                fmi2OK
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr().cast(), size) },
                fmi2OK
            );
            bytes
        }
    }

    /// The variable table, built once for the test process.
    fn table() -> &'static [Variable<Chassis>] {
        static TABLE: std::sync::OnceLock<Vec<Variable<Chassis>>> = std::sync::OnceLock::new();
        TABLE.get_or_init(Chassis::variables)
    }

    fn real_vrs(filter: impl Fn(&Variable<Chassis>) -> bool) -> Vec<u32> {
        table()
            .iter()
            .filter(|v| matches!(v.accessor, Accessor::Real { .. }) && filter(v))
            .map(|v| v.vr)
            .collect()
    }

    /// A Real variable of this kind, with its name and range.
    fn pick(filter: impl Fn(&Variable<Chassis>) -> bool) -> &'static Variable<Chassis> {
        table()
            .iter()
            .find(|v| {
                matches!(v.accessor, Accessor::Real { .. })
                    && filter(v)
                    && !v.name.starts_with("test.")
            })
            .expect("the table has a variable of this kind")
    }

    fn fixed_parameter() -> &'static Variable<Chassis> {
        pick(|v| v.causality == Causality::Parameter && v.variability == Variability::Fixed)
    }

    fn input() -> &'static Variable<Chassis> {
        pick(|v| v.causality == Causality::Input)
    }

    fn start_of(v: &Variable<Chassis>) -> f64 {
        match &v.accessor {
            Accessor::Real { get, .. } => get(&Chassis::new(&fmi2::description::start_context())),
            _ => unreachable!(),
        }
    }

    // ---- tests ----

    #[test]
    fn version_platform_and_guid() {
        unsafe {
            assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str(), Ok("2.0"));
            assert_eq!(
                CStr::from_ptr(fmi2GetTypesPlatform()).to_str(),
                Ok("default")
            );
        }
        assert!(chassis::model_description_xml()
            .contains(&format!("guid=\"{}\"", fmi2::guid::<Chassis>())));
    }

    #[test]
    fn instantiate_refusals() {
        let env = Env::default();
        let functions = callbacks(&env);
        let (g, r) = (guid(), resources());
        unsafe {
            assert!(fmi2Instantiate(
                c"a".as_ptr(),
                fmi2Type::fmi2CoSimulation,
                g.as_ptr(),
                r.as_ptr(),
                null(),
                0,
                0
            )
            .is_null());
            let no_logger = fmi2CallbackFunctions {
                logger: None,
                ..functions
            };
            assert!(fmi2Instantiate(
                c"a".as_ptr(),
                fmi2Type::fmi2CoSimulation,
                g.as_ptr(),
                r.as_ptr(),
                &no_logger,
                0,
                0
            )
            .is_null());
            assert!(fmi2Instantiate(
                c"".as_ptr(),
                fmi2Type::fmi2CoSimulation,
                g.as_ptr(),
                r.as_ptr(),
                &functions,
                0,
                0
            )
            .is_null());
            assert!(fmi2Instantiate(
                null(),
                fmi2Type::fmi2CoSimulation,
                g.as_ptr(),
                r.as_ptr(),
                &functions,
                0,
                0
            )
            .is_null());
            assert!(fmi2Instantiate(
                c"a".as_ptr(),
                fmi2Type::fmi2CoSimulation,
                c"{0}".as_ptr(),
                r.as_ptr(),
                &functions,
                0,
                0
            )
            .is_null());
            assert!(fmi2Instantiate(
                c"a".as_ptr(),
                fmi2Type(2),
                g.as_ptr(),
                r.as_ptr(),
                &functions,
                0,
                0
            )
            .is_null());
            // Model Exchange is the FMU's other interface.
            let me = fmi2Instantiate(
                c"a".as_ptr(),
                fmi2Type::fmi2ModelExchange,
                g.as_ptr(),
                r.as_ptr(),
                &functions,
                0,
                0,
            );
            assert!(!me.is_null());
            fmi2FreeInstance(me);
        }
        let lines = env.lines.lock().unwrap();
        let errors: Vec<&str> = lines
            .iter()
            .filter(|l| l.1 == fmi2Error)
            .map(|l| l.3.as_str())
            .collect();
        assert_eq!(errors.len(), 4, "{lines:?}");
        assert!(errors[2].contains("GUID {0} does not match"));
        assert!(errors[3].contains("fmuType 2 is neither"));
    }

    #[test]
    fn percent_signs_in_messages_are_data_not_format() {
        let f = Fmu::new();
        let category = c"log%s%n%d";
        let p = category.as_ptr();
        assert_eq!(
            unsafe { fmi2SetDebugLogging(f.c, fmi2True, 1, &p) },
            fmi2Warning
        );
        f.expect_log(fmi2Warning, "unknown log category \"log%s%n%d\"");
    }

    #[test]
    fn odd_resource_location_is_a_warning_not_a_crash() {
        let env = Env::default();
        let functions = callbacks(&env);
        let g = guid();
        for uri in [
            c"http://example.com/x".as_ptr(),
            c"file:///a%zz".as_ptr(),
            null(),
        ] {
            let c = unsafe {
                fmi2Instantiate(
                    c"a".as_ptr(),
                    fmi2Type::fmi2CoSimulation,
                    g.as_ptr(),
                    uri,
                    &functions,
                    0,
                    0,
                )
            };
            assert!(!c.is_null());
            unsafe { fmi2FreeInstance(c) };
        }
        assert_eq!(
            env.lines
                .lock()
                .unwrap()
                .iter()
                .filter(|l| l.1 == fmi2Warning)
                .count(),
            3
        );
    }

    #[test]
    fn illegal_call_sequences() {
        let f = Fmu::new();
        assert_eq!(f.step(0.0, 0.01), fmi2Error);
        f.expect_log(fmi2Error, "fmi2DoStep: illegal call sequence");
        // In Error: Set and Terminate refused, Get and Reset accepted (FMI 2.0 table).
        assert_eq!(f.set(input().vr, 0.0), fmi2Error);
        assert_eq!(f.get(input().vr).0, fmi2OK);
        assert_eq!(unsafe { fmi2Terminate(f.c) }, fmi2Error);
        f.expect_log(
            fmi2Error,
            "fmi2Terminate: illegal call sequence (in state Error)",
        );
        assert_eq!(unsafe { fmi2Reset(f.c) }, fmi2OK);
        assert_eq!(f.get(input().vr).0, fmi2Error);
        f.expect_log(fmi2Error, "fmi2GetReal: illegal call sequence");
        unsafe { fmi2Reset(f.c) };
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, fmi2Error);
        unsafe { fmi2Reset(f.c) };
        assert_eq!(unsafe { fmi2Terminate(f.c) }, fmi2Error);
        unsafe { fmi2Reset(f.c) };
        f.init();
        assert_eq!(
            unsafe { fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) },
            fmi2Error
        );
        unsafe { fmi2Reset(f.c) };
        f.init();
        assert_eq!(unsafe { fmi2Terminate(f.c) }, fmi2OK);
        assert_eq!(unsafe { fmi2Terminate(f.c) }, fmi2Error);
        f.expect_log(fmi2Error, "fmi2Terminate: illegal call sequence");
        assert_eq!(unsafe { fmi2CancelStep(f.c) }, fmi2Error);
    }

    #[test]
    fn null_arrays_and_unknown_value_references() {
        let f = Fmu::initialised();
        unsafe {
            assert_eq!(fmi2GetReal(f.c, null(), 0, null_mut()), fmi2OK);
            assert_eq!(fmi2SetReal(f.c, null(), 0, null()), fmi2OK);
            assert_eq!(fmi2GetReal(f.c, &input().vr, 1, null_mut()), fmi2Error);
        }
        f.expect_log(fmi2Error, "NULL array");
        let f = Fmu::initialised();
        let unknown = table().iter().map(|v| v.vr).max().unwrap() + 1;
        assert_eq!(f.get(unknown).0, fmi2Error);
        f.expect_log(fmi2Error, &format!("unknown value reference {unknown}"));
        let f = Fmu::initialised();
        let mut n = 0;
        assert_eq!(
            unsafe { fmi2GetInteger(f.c, &input().vr, 1, &mut n) },
            fmi2Error
        );
        f.expect_log(
            fmi2Error,
            &format!(
                "{} (vr {}) is a Real variable, not Integer",
                input().name,
                input().vr
            ),
        );
        let f = Fmu::initialised();
        let (mut b, mut s) = (0, null());
        unsafe {
            assert_eq!(fmi2GetBoolean(f.c, null(), 0, &mut b), fmi2OK);
            assert_eq!(fmi2GetString(f.c, null(), 0, &mut s), fmi2OK);
            assert_eq!(fmi2SetDebugLogging(f.c, fmi2True, 1, null()), fmi2Error);
        }
    }

    #[test]
    fn fixed_parameter_after_initialisation_and_nan_are_errors() {
        let p = fixed_parameter();
        let f = Fmu::initialised();
        assert_eq!(f.set(p.vr, start_of(p)), fmi2Error);
        f.expect_log(
            fmi2Error,
            &format!("{}: cannot be set in StepComplete", p.name),
        );
        let u = input();
        let f = Fmu::initialised();
        assert_eq!(f.set(u.vr, f64::NAN), fmi2Error);
        f.expect_log(fmi2Error, &format!("{}: value NaN is not finite", u.name));
        let f = Fmu::new();
        assert_eq!(f.set(p.vr, f64::INFINITY), fmi2Error);
        // Out of range, when the table gives a range.
        if let Some(max) = p.max {
            let f = Fmu::new();
            assert_eq!(f.set(p.vr, max * 2.0 + 1.0), fmi2Error);
            f.expect_log(fmi2Error, &format!("{}: value", p.name));
        }
        // Inputs stay settable after initialisation.
        let f = Fmu::initialised();
        assert_eq!(f.set(u.vr, start_of(u)), fmi2OK);
        // Outputs are never settable.
        let o = pick(|v| v.causality == Causality::Output);
        let f = Fmu::new();
        assert_eq!(f.set(o.vr, 0.0), fmi2Error);
        f.expect_log(
            fmi2Error,
            &format!("{}: cannot be set in Instantiated", o.name),
        );
    }

    #[test]
    fn wrong_communication_point_and_step_size() {
        let f = Fmu::initialised();
        assert_eq!(f.step(0.5, 0.01), fmi2Error);
        f.expect_log(
            fmi2Error,
            "currentCommunicationPoint 0.5 differs from the instance time 0",
        );
        let f = Fmu::initialised();
        assert_eq!(f.step(0.0, 0.0), fmi2Error);
        f.expect_log(fmi2Error, "communicationStepSize 0 must be positive");
        let f = Fmu::new();
        unsafe {
            fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2True, 0.05);
            fmi2EnterInitializationMode(f.c);
            fmi2ExitInitializationMode(f.c);
        }
        assert!(f.step(0.0, 0.04) <= fmi2Warning);
        assert_eq!(f.step(0.04, 0.02), fmi2Error);
        f.expect_log(fmi2Error, "past the stop time");
    }

    #[test]
    fn a_start_time_other_than_zero() {
        let f = Fmu::new();
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(f.c, fmi2True, 1e-6, 2.0, fmi2True, 3.0),
                fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
            assert!(fmi2ExitInitializationMode(f.c) <= fmi2Warning);
        }
        assert_eq!(f.time(), (fmi2OK, 2.0));
        assert_eq!(f.step(0.0, 0.01), fmi2Error);
        f.expect_log(fmi2Error, "differs from the instance time 2");
        unsafe { fmi2Reset(f.c) };
        unsafe {
            fmi2SetupExperiment(f.c, fmi2False, 0.0, 2.0, fmi2True, 3.0);
            fmi2EnterInitializationMode(f.c);
            fmi2ExitInitializationMode(f.c);
        }
        f.run(2.0, 0.01, 10);
        assert!((f.time().1 - 2.1).abs() < 1e-9);
    }

    #[test]
    fn a_run_with_accumulated_time_reports_its_last_successful_time() {
        let f = Fmu::initialised();
        let mut t = 0.0;
        for _ in 0..50 {
            let s = f.step(t, 0.01);
            assert!(s <= fmi2Warning, "{s:?} at {t}: {:?}", f.lines());
            t += 0.01;
        }
        let mut last = 0.0;
        let mut terminated = -1;
        unsafe {
            assert_eq!(
                fmi2GetRealStatus(f.c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut last),
                fmi2OK
            );
            assert_eq!(
                fmi2GetBooleanStatus(f.c, fmi2StatusKind::fmi2Terminated, &mut terminated),
                fmi2OK
            );
            let mut n = 0;
            assert_eq!(
                fmi2GetIntegerStatus(f.c, fmi2StatusKind::fmi2DoStepStatus, &mut n),
                fmi2Discard
            );
        }
        assert!((last - 0.5).abs() < 1e-9 && terminated == fmi2False);
    }

    #[test]
    fn results_do_not_depend_on_the_communication_step_size() {
        // Driving (when the table has an initial speed), with a step on the first Real input
        // (the steering wheel, in the table's order).
        let u = input();
        let speed = table().iter().find(|v| v.name == "vehicle.initialSpeed");
        let at_end = |h: f64, n: usize| {
            let f = Fmu::new();
            if let Some(v) = speed {
                assert_eq!(f.set(v.vr, 20.0), fmi2OK);
            }
            f.init();
            assert_eq!(f.set(u.vr, 0.1 * u.max.unwrap_or(1.0).min(5.0)), fmi2OK);
            let mut t = 0.0;
            for _ in 0..n {
                assert!(f.step(t, h) <= fmi2Warning, "{:?}", f.lines());
                t += h;
            }
            let vrs = real_vrs(|v| v.causality == Causality::Output);
            vrs.iter().map(|vr| f.get(*vr).1).collect::<Vec<f64>>()
        };
        let fine = at_end(0.001, 500);
        for (h, n) in [(0.01, 50), (0.1, 5), (0.5, 1)] {
            let coarse = at_end(h, n);
            for ((a, b), v) in fine
                .iter()
                .zip(&coarse)
                .zip(real_vrs(|v| v.causality == Causality::Output))
            {
                let name = table().iter().find(|x| x.vr == v).map_or("?", |x| x.name);
                assert!(
                    (a - b).abs() <= 1e-4 * a.abs().max(1.0),
                    "{name}: {a} with h = 0.001, {b} with h = {h}"
                );
            }
        }
    }

    #[test]
    fn state_round_trip_continues_bitwise_identically() {
        let f = Fmu::initialised();
        f.run(0.0, 0.01, 10);
        let s = f.state();
        let first = f.run(0.1, 0.01, 20);
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, fmi2OK);
        assert_eq!(f.run(0.1, 0.01, 20), first);
        // GetFMUstate reuses the given state.
        let mut again = s;
        assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut again) }, fmi2OK);
        assert_eq!(again, s);
        f.free_state(s);
    }

    #[test]
    fn serialised_state_continues_bitwise_identically_in_another_instance() {
        let a = Fmu::initialised();
        a.run(0.0, 0.01, 10);
        let s = a.state();
        let bytes = a.serialise(s);
        let expected = a.run(0.1, 0.01, 20);
        a.free_state(s);
        drop(a);

        let b = Fmu::new();
        let mut t = null_mut();
        assert_eq!(
            unsafe { fmi2DeSerializeFMUstate(b.c, bytes.as_ptr().cast(), bytes.len(), &mut t) },
            fmi2OK
        );
        assert_eq!(unsafe { fmi2SetFMUstate(b.c, t) }, fmi2OK);
        assert_eq!(b.run(0.1, 0.01, 20), expected);
        b.free_state(t);
    }

    /// A stable digest of a run's output bits, to compare runs across processes.
    fn digest(run: &[Vec<u64>]) -> u64 {
        run.iter().flatten().fold(0xcbf2_9ce4_8422_2325, |h, x| {
            (h ^ x).wrapping_mul(0x100_0000_01b3)
        })
    }

    const STATE_FILE: &str = "CHASSIS_FFI_STATE_FILE";

    #[test]
    fn serialised_state_continues_identically_in_a_fresh_process() {
        let a = Fmu::initialised();
        a.run(0.0, 0.01, 10);
        let s = a.state();
        let bytes = a.serialise(s);
        a.free_state(s);
        let expected = digest(&a.run(0.1, 0.01, 20));
        let path = std::env::temp_dir().join(format!("chassis-state-{}.bin", std::process::id()));
        std::fs::write(&path, &bytes).unwrap();
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "--exact",
                "exported::fresh_process_child",
                "--ignored",
                "--nocapture",
                "--test-threads=1",
            ])
            .env(STATE_FILE, &path)
            .output()
            .unwrap();
        let _ = std::fs::remove_file(&path);
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            stdout.contains(&format!("DIGEST {expected:016x}")),
            "child printed: {stdout}"
        );
    }

    /// The other half of the test above, in its own process.
    #[test]
    #[ignore = "run by serialised_state_continues_identically_in_a_fresh_process"]
    fn fresh_process_child() {
        let Some(path) = std::env::var_os(STATE_FILE) else {
            return;
        };
        let bytes = std::fs::read(path).unwrap();
        let f = Fmu::new();
        let mut t = null_mut();
        assert_eq!(
            unsafe { fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), bytes.len(), &mut t) },
            fmi2OK
        );
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, t) }, fmi2OK);
        println!("DIGEST {:016x}", digest(&f.run(0.1, 0.01, 20)));
        f.free_state(t);
    }

    #[test]
    fn corrupted_serialised_state_is_an_error() {
        let a = Fmu::initialised();
        a.run(0.0, 0.01, 3);
        let s = a.state();
        let bytes = a.serialise(s);
        a.free_state(s);
        let mut bad = vec![
            bytes[..bytes.len() - 1].to_vec(),
            [bytes.clone(), vec![7]].concat(),
            Vec::new(),
        ];
        for k in [0, 9, 20, bytes.len() / 2, bytes.len() - 1] {
            let mut b = bytes.clone();
            b[k] ^= 0x41;
            bad.push(b);
        }
        for b in bad {
            let f = Fmu::new();
            let mut t = null_mut();
            assert_eq!(
                unsafe { fmi2DeSerializeFMUstate(f.c, b.as_ptr().cast(), b.len(), &mut t) },
                fmi2Error
            );
            assert!(t.is_null());
            f.expect_log(fmi2Error, "fmi2DeSerializeFMUstate: serialised FMU state");
        }
    }

    /// `(name, value reference, element, start)` of every ScalarVariable with a start attribute.
    fn xml_starts(xml: &str) -> Vec<(String, u32, String, String)> {
        let attr = |s: &str, a: &str| -> Option<String> {
            let k = s.find(&format!(" {a}=\""))? + a.len() + 3;
            Some(s[k..k + s[k..].find('"')?].to_owned())
        };
        xml.split("<ScalarVariable ")
            .skip(1)
            .filter_map(|sv| {
                let sv = format!(" {}", &sv[..sv.find("</ScalarVariable>")?]);
                let (head, body) = sv.split_at(sv.find('>')? + 1);
                let element = body
                    .trim_start()
                    .trim_start_matches('<')
                    .split([' ', '/'])
                    .next()?
                    .to_owned();
                Some((
                    attr(head, "name")?,
                    attr(head, "valueReference")?.parse().ok()?,
                    element,
                    attr(body, "start")?,
                ))
            })
            .collect()
    }

    #[test]
    fn binary_start_values_equal_the_xml_after_instantiate_and_after_reset() {
        let starts = xml_starts(&chassis::model_description_xml());
        assert!(starts.len() > 10);
        let f = Fmu::new();
        for round in 0..2 {
            assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, fmi2OK);
            for (name, vr, element, start) in &starts {
                match element.as_str() {
                    "Real" => {
                        let (s, x) = f.get(*vr);
                        assert_eq!(s, fmi2OK);
                        assert_eq!(
                            x.to_bits(),
                            start.parse::<f64>().unwrap().to_bits(),
                            "{name} (round {round})"
                        );
                    }
                    "Integer" | "Enumeration" => {
                        let mut n = 0;
                        assert_eq!(unsafe { fmi2GetInteger(f.c, vr, 1, &mut n) }, fmi2OK);
                        assert_eq!(n.to_string(), *start, "{name}");
                    }
                    "Boolean" => {
                        let mut b = 0;
                        assert_eq!(unsafe { fmi2GetBoolean(f.c, vr, 1, &mut b) }, fmi2OK);
                        assert_eq!(if b != 0 { "true" } else { "false" }, start, "{name}");
                    }
                    _ => {}
                }
            }
            // Change things, step, then Reset and compare again.
            unsafe { fmi2ExitInitializationMode(f.c) };
            f.run(0.0, 0.01, 5);
            assert_eq!(unsafe { fmi2Reset(f.c) }, fmi2OK);
        }
    }

    #[test]
    fn instances_on_threads_match_one_instance_alone() {
        let reference = Fmu::initialised().run(0.0, 0.01, 30);
        let handles: Vec<_> = (0..4)
            .map(|_| std::thread::spawn(|| Fmu::initialised().run(0.0, 0.01, 30)))
            .collect();
        for h in handles {
            assert_eq!(h.join().unwrap(), reference);
        }
    }

    #[test]
    fn many_instantiate_free_cycles() {
        for _ in 0..1000 {
            let f = Fmu::initialised();
            assert!(f.step(0.0, 0.01) <= fmi2Warning);
        }
    }

    #[cfg(feature = "panic-test")]
    #[test]
    fn panic_in_a_setter_comes_back_as_fatal() {
        let v = table()
            .iter()
            .find(|v| v.name == "test.panic")
            .expect("the panic-test variable");
        let f = Fmu::new();
        let status = f.set(v.vr, 0.5);
        assert_eq!(status, fmi2Fatal);
        f.expect_log(fmi2Fatal, "fmi2SetReal: panic: test.panic set to 0.5");
        // Only FreeInstance is left.
        assert_eq!(unsafe { fmi2Reset(f.c) }, fmi2Error);
        assert_eq!(f.get(input().vr).0, fmi2Error);
    }
}
