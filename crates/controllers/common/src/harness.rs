//! A controller instance driven through the generic `fmi2::api` functions (the path the
//! exported C functions take), for the controllers' Rust tests: variables by name, an
//! in-memory log.

use fmi2::api;
use fmi2::log::MemorySink;
use fmi2::model::Model;
use fmi2::types::fmi2Status::{self, *};
use fmi2::types::*;
use fmi2::variable::Variable;
use std::ffi::CString;
use std::marker::PhantomData;

pub struct Harness<M: Model> {
    pub c: fmi2Component,
    pub log: MemorySink,
    table: Vec<Variable<M>>,
    _m: PhantomData<M>,
}

impl<M: Model> Harness<M> {
    /// Instantiated (resources folder `resources`, if any), experiment set up at t = 0, in
    /// Initialization Mode.
    pub fn new(resources: Option<&std::path::Path>) -> Self {
        let log = MemorySink::default();
        let uri = resources.map(|r| format!("file://{}/", r.display()));
        let guid = fmi2::guid::<M>();
        let c = api::instantiate_with_sink::<M>(
            Some("test"),
            fmi2Type::fmi2CoSimulation,
            Some(&guid),
            uri.as_deref(),
            Box::new(log.clone()),
            true,
        );
        assert!(!c.is_null(), "instantiate: {:?}", log.records());
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                api::fmi2SetupExperiment::<M>(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2OK
            );
            assert_eq!(api::fmi2EnterInitializationMode::<M>(c), fmi2OK);
        }
        Harness {
            c,
            log,
            table: M::variables(),
            _m: PhantomData,
        }
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.table
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    pub fn set(&self, name: &str, x: f64) -> fmi2Status {
        let vr = self.vr(name);
        // SAFETY: a live instance, one value.
        unsafe { api::fmi2SetReal::<M>(self.c, &vr, 1, &x) }
    }

    pub fn set_int(&self, name: &str, x: i32) -> fmi2Status {
        let vr = self.vr(name);
        // SAFETY: a live instance, one value.
        unsafe { api::fmi2SetInteger::<M>(self.c, &vr, 1, &x) }
    }

    pub fn set_bool(&self, name: &str, x: bool) -> fmi2Status {
        let vr = self.vr(name);
        let b = if x { fmi2True } else { fmi2False };
        // SAFETY: a live instance, one value.
        unsafe { api::fmi2SetBoolean::<M>(self.c, &vr, 1, &b) }
    }

    pub fn set_str(&self, name: &str, x: &str) -> fmi2Status {
        let vr = self.vr(name);
        let s = CString::new(x).expect("no NUL");
        let p = s.as_ptr();
        // SAFETY: a live instance, one value.
        unsafe { api::fmi2SetString::<M>(self.c, &vr, 1, &p) }
    }

    pub fn get(&self, name: &str) -> f64 {
        let vr = self.vr(name);
        let mut x = f64::NAN;
        // SAFETY: a live instance, one value.
        let st = unsafe { api::fmi2GetReal::<M>(self.c, &vr, 1, &mut x) };
        assert_eq!(st, fmi2OK, "get {name}: {:?}", self.log.records());
        x
    }

    pub fn get_int(&self, name: &str) -> i32 {
        let vr = self.vr(name);
        let mut x = 0;
        // SAFETY: a live instance, one value.
        let st = unsafe { api::fmi2GetInteger::<M>(self.c, &vr, 1, &mut x) };
        assert_eq!(st, fmi2OK, "get {name}");
        x
    }

    pub fn get_bool(&self, name: &str) -> bool {
        let vr = self.vr(name);
        let mut x = fmi2False;
        // SAFETY: a live instance, one value.
        let st = unsafe { api::fmi2GetBoolean::<M>(self.c, &vr, 1, &mut x) };
        assert_eq!(st, fmi2OK, "get {name}");
        x != fmi2False
    }

    pub fn exit_init(&self) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { api::fmi2ExitInitializationMode::<M>(self.c) }
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { api::fmi2DoStep::<M>(self.c, t, h, fmi2True) }
    }

    /// Whether the log holds a message containing `text`.
    pub fn logged(&self, text: &str) -> bool {
        self.log.records().iter().any(|r| r.message.contains(text))
    }
}

impl<M: Model> Drop for Harness<M> {
    fn drop(&mut self) {
        // SAFETY: the instance is live until here and freed once.
        unsafe { api::fmi2FreeInstance::<M>(self.c) }
    }
}
