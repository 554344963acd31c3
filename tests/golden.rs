//! Golden outputs: every output of a set of runs (presets, programs, tyre laws, solvers, a
//! rough road) hashed bit for bit and compared with `tests/golden/outputs.txt`. Refactors
//! must leave every hash as it is; a physics or numerics change that moves a result
//! regenerates the file (`CHASSIS_WRITE_GOLDEN=1 cargo test -p chassis --test golden`) and
//! says so in its commit.
//!
//! A hash is kept per output variable, so a failure names the variables that moved. Outputs
//! added after the file was written are not compared; outputs that disappeared are a failure.

mod common;

use common::*;
use fmi2::types::fmi2Status::*;
use fmi2::variable::{Accessor, Causality};
use std::collections::BTreeMap;
use std::fmt::Write;

struct Case {
    name: &'static str,
    preset: &'static str,
    ints: Vec<(&'static str, &'static str)>,
    reals: Vec<(&'static str, f64)>,
    strings: Vec<(&'static str, String)>,
    stop: f64,
}

fn case(name: &'static str, preset: &'static str, program: &'static str, stop: f64) -> Case {
    Case {
        name,
        preset,
        ints: vec![("manoeuvre.kind", program)],
        reals: vec![],
        strings: vec![],
        stop,
    }
}

fn cases() -> Vec<Case> {
    let tir = resources()
        .join("tyres/passengerCar_mf52.tir")
        .display()
        .to_string();
    let mut all = Vec::new();
    for preset in ["passengerCar", "smallSuv", "mediumSuv", "truck", "pickup"] {
        all.push(case("fishhook", preset, "fishhook", 7.0));
        all.push(case("sineWithDwell", preset, "sineWithDwell", 5.0));
        all.push(case("jTurn", preset, "jTurn", 4.0));
    }
    let mut c = case("step, burckhardt, rk4", "passengerCar", "step", 3.0);
    c.ints.extend([
        ("tyre.front.law", "burckhardt"),
        ("tyre.rear.law", "burckhardt"),
        ("solver.kind", "rk4"),
    ]);
    all.push(c);
    let mut c = case(
        "sineSweep, linear, dormandPrince",
        "passengerCar",
        "sineSweep",
        3.0,
    );
    c.ints.extend([
        ("tyre.front.law", "linear"),
        ("tyre.rear.law", "linear"),
        ("solver.kind", "dormandPrince"),
    ]);
    all.push(c);
    let mut c = case("fishhook, mf61 from .tir", "passengerCar", "fishhook", 5.0);
    c.ints
        .extend([("tyre.front.law", "mf61"), ("tyre.rear.law", "mf61")]);
    c.strings = vec![
        ("tyre.front.tirFile", tir.clone()),
        ("tyre.rear.tirFile", tir),
    ];
    all.push(c);
    let mut c = case("iso8608 class C road", "passengerCar", "external", 3.0);
    c.ints.push(("road.profile", "iso8608"));
    c.reals.push(("vehicle.initialSpeed", 20.0));
    all.push(c);
    all
}

/// FNV-1a over the bits of a value sequence.
#[derive(Clone, Copy)]
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    fn add(&mut self, bits: u64) {
        for b in bits.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

/// Every output of one run, hashed per variable over the 10 ms communication points.
fn run(c: &Case) -> BTreeMap<String, String> {
    let fmu = Fmu::new();
    assert_eq!(fmu.preset(c.preset), fmi2OK, "{}: preset", c.name);
    for (name, item) in &c.ints {
        assert_eq!(
            fmu.set_int(name, enum_value(name, item)),
            fmi2OK,
            "{}: {name}",
            c.name
        );
    }
    for (name, x) in &c.reals {
        assert_eq!(fmu.set_real(name, *x), fmi2OK, "{}: {name}", c.name);
    }
    for (name, s) in &c.strings {
        assert_eq!(fmu.set_str(name, s), fmi2OK, "{}: {name}", c.name);
    }
    assert_eq!(fmu.exit(), fmi2OK, "{}: {}", c.name, fmu.errors());
    let outputs: Vec<_> = table()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let mut hashes = vec![Fnv::new(); outputs.len()];
    let h = 0.01;
    let n = (c.stop / h).round() as usize;
    let mut status = fmi2OK;
    for k in 0..=n {
        for (v, hash) in outputs.iter().zip(hashes.iter_mut()) {
            hash.add(match v.accessor {
                Accessor::Real { .. } => fmu.real(v.name).to_bits(),
                Accessor::Boolean { .. } => u64::from(fmu.boolean(v.name)),
                _ => fmu.int(v.name) as u64,
            });
        }
        if k == n || status != fmi2OK {
            break;
        }
        status = fmu.step(k as f64 * h, h);
        if status == fmi2Discard {
            // Left the model's validity: the outputs stay at the last good point.
            for hash in hashes.iter_mut() {
                hash.add(u64::MAX);
            }
        } else {
            assert_eq!(
                status,
                fmi2OK,
                "{}: step at {}: {}",
                c.name,
                k as f64 * h,
                fmu.errors()
            );
        }
    }
    outputs
        .iter()
        .zip(hashes)
        .map(|(v, hash)| (v.name.to_string(), format!("{:016x}", hash.0)))
        .collect()
}

fn golden_path() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/outputs.txt")
}

#[test]
fn every_output_of_every_golden_run_is_unchanged_to_the_bit() {
    let mut text = String::from(
        "# case<TAB>preset<TAB>output<TAB>FNV-1a of its bits at every 10 ms point (tests/golden.rs)\n",
    );
    let mut now = BTreeMap::new();
    for c in cases() {
        for (name, hash) in run(&c) {
            writeln!(text, "{}\t{}\t{name}\t{hash}", c.name, c.preset).unwrap();
            now.insert((c.name.to_string(), c.preset.to_string(), name), hash);
        }
    }
    if std::env::var_os("CHASSIS_WRITE_GOLDEN").is_some() {
        std::fs::create_dir_all(golden_path().parent().unwrap()).unwrap();
        std::fs::write(golden_path(), text).unwrap();
        return;
    }
    let golden = std::fs::read_to_string(golden_path()).expect("tests/golden/outputs.txt");
    let mut moved = Vec::new();
    for line in golden.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = line.split('\t').collect();
        let key = (f[0].to_string(), f[1].to_string(), f[2].to_string());
        match now.get(&key) {
            Some(h) if h == f[3] => {}
            Some(_) => moved.push(format!("{} / {}: {} moved", f[0], f[1], f[2])),
            None => moved.push(format!("{} / {}: {} is gone", f[0], f[1], f[2])),
        }
    }
    assert!(
        moved.is_empty(),
        "{} golden outputs differ (regenerate only for a stated physics change):\n{}",
        moved.len(),
        moved[..moved.len().min(40)].join("\n")
    );
}
