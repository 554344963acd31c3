//! fmi2DoStep (and fmi2GetReal of the outputs) allocate nothing on the hot path: a counting
//! global allocator around the Chassis rlib's exported C functions, during a fishhook at
//! 1 ms and 10 ms communication steps. No timing here (that is `tools/bench`).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::{c_char, c_int, c_uint, c_void};
use std::sync::atomic::{AtomicU64, Ordering};

// Links the rlib, whose #[no_mangle] exports are declared below.
use chassis as _;
use chassis_bench::{AMPLITUDE, INITIAL_SPEED, OUTPUTS};

struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn note() {
    if COUNTING.with(|c| c.get()) {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    }
}

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: caller contract.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: caller contract.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        // SAFETY: caller contract.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: caller contract.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f` on this thread.
fn allocations_in(f: impl FnOnce()) -> u64 {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

type Status = c_int;

#[repr(C)]
struct CallbackFunctions {
    logger: Option<unsafe extern "C" fn()>,
    allocate_memory: *const c_void,
    free_memory: *const c_void,
    step_finished: *const c_void,
    component_environment: *mut c_void,
}

unsafe extern "C" fn silent_logger() {}

extern "C" {
    fn fmi2Instantiate(
        name: *const c_char,
        kind: c_int,
        guid: *const c_char,
        resources: *const c_char,
        functions: *const CallbackFunctions,
        visible: c_int,
        logging: c_int,
    ) -> *mut c_void;
    fn fmi2FreeInstance(c: *mut c_void);
    fn fmi2SetupExperiment(
        c: *mut c_void,
        td: c_int,
        tol: f64,
        t0: f64,
        sd: c_int,
        stop: f64,
    ) -> Status;
    fn fmi2EnterInitializationMode(c: *mut c_void) -> Status;
    fn fmi2ExitInitializationMode(c: *mut c_void) -> Status;
    fn fmi2SetReal(c: *mut c_void, vr: *const c_uint, n: usize, v: *const f64) -> Status;
    fn fmi2SetInteger(c: *mut c_void, vr: *const c_uint, n: usize, v: *const c_int) -> Status;
    fn fmi2GetReal(c: *mut c_void, vr: *const c_uint, n: usize, v: *mut f64) -> Status;
    fn fmi2DoStep(c: *mut c_void, t: f64, h: f64, no_prior: c_int) -> Status;
}

/// Value reference of `name` from the generated model description.
fn vr(xml: &str, name: &str) -> c_uint {
    let pat = format!("name=\"{name}\" valueReference=\"");
    let at = xml
        .find(&pat)
        .unwrap_or_else(|| panic!("{name} not in the model description"));
    let rest = &xml[at + pat.len()..];
    rest[..rest.find('"').unwrap_or(0)]
        .parse()
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The value of Enumeration item `item` (the first item of that name with that type).
fn item(xml: &str, ty: &str, item: &str) -> c_int {
    let block = &xml[xml
        .find(&format!("<SimpleType name=\"{ty}\""))
        .unwrap_or_else(|| panic!("no type {ty}"))..];
    let pat = format!("<Item name=\"{item}\" value=\"");
    let at = block
        .find(&pat)
        .unwrap_or_else(|| panic!("no item {ty}.{item}"));
    let rest = &block[at + pat.len()..];
    rest[..rest.find('"').unwrap_or(0)]
        .parse()
        .unwrap_or_else(|e| panic!("{ty}.{item}: {e}"))
}

/// (allocations in DoStep, allocations in GetReal) over a 4 s fishhook after 1 s of warm-up.
fn count(h: f64) -> (u64, u64) {
    let xml = chassis::model_description_xml();
    let guid_at = xml.find("guid=\"").expect("guid") + 6;
    let guid = &xml[guid_at..guid_at + xml[guid_at..].find('"').expect("guid end")];
    let guid = std::ffi::CString::new(guid).expect("guid");
    let cb = CallbackFunctions {
        logger: Some(silent_logger),
        allocate_memory: std::ptr::null(),
        free_memory: std::ptr::null(),
        step_finished: std::ptr::null(),
        component_environment: std::ptr::null_mut(),
    };
    let reals = [
        vr(&xml, "vehicle.initialSpeed"),
        vr(&xml, "manoeuvre.amplitude"),
    ];
    let real_values = [INITIAL_SPEED, AMPLITUDE];
    let ints = [vr(&xml, "manoeuvre.kind"), vr(&xml, "speed.mode")];
    let int_values = [
        item(&xml, "SteeringProgram", "fishhook"),
        item(&xml, "SpeedMode", "releaseAtStart"),
    ];
    let outs: Vec<c_uint> = OUTPUTS.iter().map(|n| vr(&xml, n)).collect();
    let mut values = vec![0.0; outs.len()];
    let stop = 5.0;
    // SAFETY: valid arguments per FMI 2.0; the instance is freed at the end.
    unsafe {
        let mut c = std::ptr::null_mut();
        let at_instantiation = allocations_in(|| {
            c = fmi2Instantiate(
                c"alloc".as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
            )
        });
        assert!(!c.is_null());
        // The counter sees the rlib's allocations (else a zero below would prove nothing).
        assert!(at_instantiation > 0);
        assert_eq!(fmi2SetReal(c, reals.as_ptr(), 2, real_values.as_ptr()), 0);
        assert_eq!(fmi2SetInteger(c, ints.as_ptr(), 2, int_values.as_ptr()), 0);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, stop), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        let n = (stop / h).round() as u64;
        let warm = (1.0 / h).round() as u64;
        let (mut in_step, mut in_get) = (0, 0);
        for k in 0..n {
            let t = k as f64 * h;
            let mut s = 0;
            let a = allocations_in(|| s = fmi2DoStep(c, t, h, 1));
            assert_eq!(s, 0, "fmi2DoStep at {t}");
            let b = allocations_in(|| {
                s = fmi2GetReal(c, outs.as_ptr(), outs.len(), values.as_mut_ptr())
            });
            assert_eq!(s, 0, "fmi2GetReal at {t}");
            if k >= warm {
                in_step += a;
                in_get += b;
            }
        }
        fmi2FreeInstance(c);
        (in_step, in_get)
    }
}

#[test]
fn do_step_and_get_real_do_not_allocate() {
    for h in [0.001, 0.01] {
        let (step, get) = count(h);
        assert_eq!(
            (step, get),
            (0, 0),
            "allocations during 4 s of fishhook at h = {h}: fmi2DoStep {step}, fmi2GetReal {get}"
        );
    }
}
