//! Benchmarks of Chassis.fmu (see the benches, `src/bin/native_bench.rs` and the tests).
