//! The FMI cycle a master runs per communication step, through the C ABI of the exports:
//! fmi2SetReal(setpoint, position) + fmi2DoStep(t, Ts) + fmi2GetReal(u). Target: <= 50 ns.

#[path = "../tests/support/mod.rs"]
mod support;

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn fmi_cycle(c: &mut Criterion) {
    let inputs = [support::vr("setpoint"), support::vr("position")];
    let u = support::vr("u");
    let fmu = support::Running::new();
    let mut k: u64 = 0;
    c.bench_function("fmi2/SetReal+DoStep+GetReal", |b| {
        b.iter(|| {
            let position = (k % 1000) as f64 * 0.1;
            let out = fmu.cycle(
                &inputs,
                u,
                black_box(100.0),
                black_box(position),
                k as f64 * 0.01,
                0.01,
            );
            k += 1;
            black_box(out)
        })
    });
}

criterion_group!(benches, fmi_cycle);
criterion_main!(benches);
