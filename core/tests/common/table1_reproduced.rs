//! Table 1 as this project reproduces it, pinned for `core/tests/table1.rs`,
//! `tests/fmu_import.rs` and `cli/tests/simulate.rs` (included with `#[path]`).
#![allow(dead_code)]

/// The reproduction of each row, (alpha, Tr s, Ts s), printed by
/// `cargo test -p pneumatic-pfc-core --test table1 -- --nocapture` with the defaults
/// (n1 = 8, |u| <= 315). From rest both observers give the same response
/// (docs/paper-errata.md §6), so one pair per row. Pinned to [`PIN_TOLERANCE`] so that a
/// changed horizon, limit or law fails here: n1 = 7 or 9 moves the alpha = 0.90 Ts by
/// about 1 % (8 ms), while every row would stay within 5 % of the paper.
pub const REPRODUCED: [(f64, f64, f64); 6] = [
    (0.90, 0.566083, 0.825055),
    (0.95, 0.622577, 1.037338),
    (0.96, 0.674835, 1.168245),
    (0.97, 0.790031, 1.414688),
    (0.98, 1.107964, 1.995517),
    (0.99, 2.183746, 3.904287),
];

/// Absolute tolerance on the pinned Tr and Ts, s (the pins are printed to 1e-6 s).
pub const PIN_TOLERANCE: f64 = 2e-6;
