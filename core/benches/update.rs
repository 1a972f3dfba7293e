//! Cost of one `PfcController::update` on the paper's third-order model, for each observer,
//! plain, offset-free and offset-free with the hold logic (`update/reduced`, `update/full`,
//! `update/reduced_offset_free`, `update/full_offset_free`, `update/reduced_offset_free_hold`,
//! `update/full_offset_free_hold`; the sawtooth keeps the hold logic tracking, its common
//! path).
//!
//! Run with `cargo bench -p pneumatic-pfc-core --bench update`. Each iteration feeds a
//! different measured position (a sawtooth over 0..100 mm) through `black_box`, so the
//! update cannot be constant-folded or hoisted out of the loop. `bench/c/floor.c` drives
//! its C implementation of the same arithmetic the same way, for `make bench`'s ratios.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use pfc_core::{ObserverKind, PfcConfig, PfcController};

fn update(c: &mut Criterion) {
    let mut group = c.benchmark_group("update");
    for (name, observer, offset_free, hold_band) in [
        ("reduced", ObserverKind::ReducedOrder, false, 0.0),
        ("full", ObserverKind::FullOrder, false, 0.0),
        ("reduced_offset_free", ObserverKind::ReducedOrder, true, 0.0),
        ("full_offset_free", ObserverKind::FullOrder, true, 0.0),
        (
            "reduced_offset_free_hold",
            ObserverKind::ReducedOrder,
            true,
            0.01,
        ),
        ("full_offset_free_hold", ObserverKind::FullOrder, true, 0.01),
    ] {
        let mut pfc = PfcController::new(&PfcConfig {
            observer,
            offset_free,
            hold_band,
            ..PfcConfig::paper()
        })
        .expect("the paper's configuration is valid");
        assert_eq!(pfc.model().order(), 3);
        let mut position = 0.0f64;
        group.bench_function(name, |b| {
            b.iter(|| {
                position += 0.37;
                if position >= 100.0 {
                    position -= 100.0;
                }
                pfc.update(black_box(100.0), black_box(position))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, update);
criterion_main!(benches);
