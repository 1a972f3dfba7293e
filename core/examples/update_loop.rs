//! `N` core updates of the paper's controller, fed the same sawtooth position as
//! `benches/update.rs`, for counting instructions per update under callgrind (machine load
//! does not change them): `bench/update_instructions.sh` runs it for N and 2N updates and
//! prints the difference divided by N.
//!
//! usage: update_loop reduced|full plain|offset-free HOLD_BAND N
//!
//! (`plain`: without offset-free control, where the hold logic is always off.)

use pfc_core::{ObserverKind, PfcConfig, PfcController};
use std::hint::black_box;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: update_loop reduced|full plain|offset-free HOLD_BAND N";
    let observer = match args.get(1).map(String::as_str) {
        Some("reduced") => ObserverKind::ReducedOrder,
        Some("full") => ObserverKind::FullOrder,
        _ => panic!("{usage}"),
    };
    let offset_free = match args.get(2).map(String::as_str) {
        Some("plain") => false,
        Some("offset-free") => true,
        _ => panic!("{usage}"),
    };
    let hold_band: f64 = args.get(3).and_then(|s| s.parse().ok()).expect(usage);
    let n: usize = args.get(4).and_then(|s| s.parse().ok()).expect(usage);
    let mut pfc = PfcController::new(&PfcConfig {
        observer,
        offset_free,
        hold_band,
        ..PfcConfig::paper()
    })
    .expect("a valid configuration");
    let (mut position, mut sum) = (0.0f64, 0.0f64);
    for _ in 0..n {
        position += 0.37;
        if position >= 100.0 {
            position -= 100.0;
        }
        sum += pfc
            .update(black_box(100.0), black_box(position))
            .expect("finite");
    }
    println!("{sum}");
}
