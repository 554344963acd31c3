//! Cost of one force evaluation per law, at a combined-slip operating point.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use tyre::{Burckhardt, ForceLaw, Linear, MagicFormula, TyreInput};

fn input() -> TyreInput {
    TyreInput {
        fz: 4200.0,
        kappa: -0.04,
        alpha: 0.06,
        gamma: 0.01,
        vx: 25.0,
        mu_scale: 1.0,
        ..Default::default()
    }
}

fn bench_law<L: ForceLaw>(c: &mut Criterion, name: &str, law: L) {
    let i = input();
    c.bench_function(name, |b| b.iter(|| law.forces(black_box(&i))));
}

fn laws(c: &mut Criterion) {
    bench_law(c, "magic_formula_combined", MagicFormula::default());
    bench_law(c, "burckhardt_combined", Burckhardt::default());
    bench_law(c, "linear", Linear::default());
}

criterion_group!(benches, laws);
criterion_main!(benches);
