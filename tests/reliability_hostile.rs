//! Hostile bytes and extreme parameters, through the C ABI of the PneumaticPFC exports:
//!
//! - fmi2DeSerializeFMUstate with random, truncated, bit-flipped and oversized blobs is
//!   refused and leaves `*FMUstate` alone; a valid blob of another instance is accepted;
//!   blobs with a valid checksum but a mutated payload (what a fuzzer or a broken master
//!   makes) give an error or a controller whose outputs stay finite and whose steps end;
//! - parameter sets with extreme values (1e308, subnormals, alpha = 1 - 1e-16, order 8 with
//!   random coefficients, huge and subnormal sample periods, huge input limits) and extreme
//!   inputs give an error at fmi2ExitInitializationMode or a controller whose outputs stay
//!   finite at every step;
//! - and the regression tests of the bugs these checks found.
#![allow(unsafe_code)]

mod support;

use fmi::fmi2::binding::{self as fmi2, fmi2Component, fmi2FMUstate};
use pfc_core::{InputError, PfcConfig, PfcController};
use pneumatic_pfc::fmi2::exports::*;

type Status = fmi2::fmi2Status;
const OK: Status = fmi2::fmi2Status_fmi2OK;
const ERROR: Status = fmi2::fmi2Status_fmi2Error;
const WARNING: Status = fmi2::fmi2Status_fmi2Warning;

/// The outputs: u, position_estimate, x_hat[1..8], disturbance_estimate.
use support::OUTPUTS;

/// A deterministic pseudo-random sequence (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<T: Copy>(&mut self, values: &[T]) -> T {
        values[self.below(values.len())]
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// How many times to repeat the randomized checks: fewer in a debug build (`cargo test`;
/// `make reliability` runs the release build with the full counts).
fn scaled(release: usize) -> usize {
    if cfg!(debug_assertions) {
        release / 50
    } else {
        release
    }
}

struct Fmu {
    c: fmi2Component,
    _callbacks: Box<fmi2::fmi2CallbackFunctions>,
}

impl Fmu {
    fn new() -> Self {
        let callbacks = support::callbacks();
        let c = support::instantiate("hostile", &callbacks);
        assert!(!c.is_null());
        Fmu {
            c,
            _callbacks: callbacks,
        }
    }

    /// Instantiated, set up at t = 0 and initialised with the default parameters.
    fn running() -> Self {
        let f = Fmu::new();
        assert_eq!(unsafe { fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
        f
    }

    fn set_real(&self, vr: u32, v: f64) -> Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }

    fn set_integer(&self, vr: u32, v: i32) -> Status {
        unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
    }

    fn outputs(&self) -> [f64; OUTPUTS.len()] {
        let mut out = [f64::NAN; OUTPUTS.len()];
        assert_eq!(
            unsafe { fmi2GetReal(self.c, OUTPUTS.as_ptr(), OUTPUTS.len(), out.as_mut_ptr()) },
            OK
        );
        out
    }

    fn real(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) }, OK);
        v
    }

    fn integer(&self, vr: u32) -> i32 {
        let mut v = -1;
        assert_eq!(unsafe { fmi2GetInteger(self.c, &vr, 1, &mut v) }, OK);
        v
    }

    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe {
                fmi2GetRealStatus(self.c, fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
            },
            OK
        );
        t
    }

    /// The index of the next controller update, from the serialized state: the number of
    /// updates performed since initialisation.
    fn next_sample(&self) -> u64 {
        let p = payload(&self.blob());
        u64::from_le_bytes(p[NEXT_SAMPLE..NEXT_SAMPLE + 8].try_into().unwrap())
    }

    /// One step of `h` from the current time. It must perform no more controller updates
    /// than `h` holds sample periods (plus one for rounding), and none when refused: a step
    /// that loops over far more samples than asked (the regressions below) fails here.
    fn step(&self, h: f64) -> Status {
        let t = self.time();
        let ts = self.real(20);
        let before = self.next_sample();
        let s = unsafe { fmi2DoStep(self.c, t, h, 1) };
        let updates = self.next_sample().wrapping_sub(before);
        if s == OK || s == WARNING {
            let allowed = (h / ts).ceil() + 1.0;
            assert!(
                (updates as f64) <= allowed,
                "fmi2DoStep({t}, {h}) performed {updates} updates, Ts = {ts}"
            );
        } else {
            assert_eq!(updates, 0, "refused fmi2DoStep({t}, {h}) performed updates");
        }
        s
    }

    fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        s
    }

    fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) },
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr().cast(), size) },
            OK
        );
        bytes
    }

    /// The current state as bytes.
    fn blob(&self) -> Vec<u8> {
        let mut s = self.get_state();
        let bytes = self.serialize(s);
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, OK);
        bytes
    }

    /// Deserializes `bytes` into a new state: its status, and the state when OK.
    fn deserialize(&self, bytes: &[u8]) -> (Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let status =
            unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) };
        assert!(status == OK || status == ERROR, "status {status}");
        assert_eq!(status == OK, !s.is_null(), "*FMUstate set iff OK");
        (status, s)
    }

    /// Restores `bytes` into this instance; false if they were refused.
    fn restore(&self, bytes: &[u8]) -> bool {
        let (status, mut s) = self.deserialize(bytes);
        if status != OK {
            return false;
        }
        assert_eq!(unsafe { fmi2SetFMUstate(self.c, s) }, OK);
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, OK);
        true
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

fn assert_finite(outputs: &[f64], context: &dyn Fn() -> String) {
    assert!(
        outputs.iter().all(|v| v.is_finite()),
        "non-finite outputs {outputs:?}: {}",
        context()
    );
}

/// Valid serialized states in every phase the FMU can save.
fn sample_blobs() -> Vec<Vec<u8>> {
    let mut blobs = Vec::new();
    let fresh = Fmu::new();
    blobs.push(fresh.blob());
    assert_eq!(unsafe { fmi2EnterInitializationMode(fresh.c) }, OK);
    blobs.push(fresh.blob());
    for offset_free in [false, true] {
        let f = Fmu::new();
        assert_eq!(
            unsafe { fmi2SetBoolean(f.c, &37, 1, &i32::from(offset_free)) },
            OK
        );
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
        assert_eq!(f.set_real(1, 100.0), OK);
        for k in 0..100 {
            assert_eq!(f.set_real(2, k as f64 * 0.7), OK);
            assert_eq!(f.step(0.01), OK);
        }
        blobs.push(f.blob());
        assert_eq!(unsafe { fmi2Terminate(f.c) }, OK);
        blobs.push(f.blob());
    }
    blobs
}

// --- The serialized layout (serialize.rs): header, payload, FNV-1a 64 of both. ---------

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Length of the header before the payload.
fn header_len(blob: &[u8]) -> usize {
    let guid_len = u32::from_le_bytes(blob[8..12].try_into().unwrap()) as usize;
    12 + guid_len + 12
}

/// `blob`'s payload.
fn payload(blob: &[u8]) -> Vec<u8> {
    blob[header_len(blob)..blob.len() - 8].to_vec()
}

/// `blob`'s header with `payload`, the length field and the checksum made right again.
fn reseal(blob: &[u8], payload: &[u8]) -> Vec<u8> {
    let head = header_len(blob);
    let mut out = blob[..head].to_vec();
    out[head - 4..head].copy_from_slice(&(payload.len() as u32).to_le_bytes());
    out.extend_from_slice(payload);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// Payload offsets: phase (u8), start time, time (f64), next sample (u64), then the model.
const TIME: usize = 9;
const NEXT_SAMPLE: usize = 17;

#[test]
fn deserialize_refuses_random_truncated_bit_flipped_and_oversized_bytes() {
    let f = Fmu::running();
    let mut refused = 0usize;
    let mut refuse = |bytes: &[u8], what: &dyn Fn() -> String| {
        let (status, _) = f.deserialize(bytes);
        assert_eq!(status, ERROR, "{} was accepted", what());
        refused += 1;
    };
    for blob in sample_blobs() {
        for len in 0..blob.len() {
            refuse(&blob[..len], &|| format!("truncation to {len} bytes"));
        }
        for i in 0..blob.len() {
            for bit in 0..8 {
                let mut bad = blob.clone();
                bad[i] ^= 1 << bit;
                refuse(&bad, &|| format!("flip of byte {i} bit {bit}"));
            }
        }
        for extra in [1usize, 8, 1000, 1 << 20] {
            let mut long = blob.clone();
            long.resize(blob.len() + extra, 0);
            refuse(&long, &|| format!("{extra} extra bytes"));
        }
        // Announcing a longer payload than there is.
        let mut announced = blob.clone();
        let head = header_len(&blob);
        announced[head - 4..head].copy_from_slice(&u32::MAX.to_le_bytes());
        refuse(&announced, &|| "a payload length of u32::MAX".into());
    }
    let mut rng = Rng(0x5eed);
    for n in 0..scaled(20_000) {
        let len = rng.below(2048);
        let bytes: Vec<u8> = (0..len).map(|_| rng.next() as u8).collect();
        refuse(&bytes, &|| format!("random blob {n}"));
    }
    // A NULL buffer of any size, and an empty one.
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    for size in [0usize, 1, 100, usize::MAX] {
        assert_eq!(
            unsafe { fmi2DeSerializeFMUstate(f.c, std::ptr::null(), size, &mut s) },
            ERROR
        );
        assert!(s.is_null());
    }
    // The instance is untouched by all of this.
    assert_eq!(f.time(), 0.0);
    assert_eq!(f.step(0.01), OK);
    assert_finite(&f.outputs(), &|| "after the refusals".into());
    println!("hostile blobs refused: {refused}");
}

#[test]
fn deserialize_accepts_the_bytes_of_another_instance_and_continues_bitwise_alike() {
    let source = Fmu::running();
    assert_eq!(source.set_real(1, 80.0), OK);
    for _ in 0..50 {
        assert_eq!(source.step(0.01), OK);
    }
    let bytes = source.blob();
    let target = Fmu::running();
    assert!(target.restore(&bytes));
    for k in 0..200 {
        for f in [&source, &target] {
            assert_eq!(f.set_real(2, k as f64 * 0.3), OK);
            assert_eq!(f.step(0.01), OK);
        }
        assert_eq!(
            source.outputs().map(f64::to_bits),
            target.outputs().map(f64::to_bits)
        );
    }
}

#[test]
fn resealed_payload_mutations_give_an_error_or_a_finite_controller_whose_steps_end() {
    let blobs = sample_blobs();
    let mut rng = Rng(0xfeed_beef);
    let extremes = [
        1e308,
        -1e308,
        5e-324,
        -5e-324,
        0.0,
        1e13,
        -1e13,
        1.0 - 1e-16,
        f64::MAX,
        f64::NAN,
        f64::INFINITY,
    ];
    let (mut accepted, mut refused) = (0usize, 0usize);
    let f = Fmu::running();
    for n in 0..scaled(20_000) {
        let blob = &blobs[rng.below(blobs.len())];
        let mut p = payload(blob);
        match rng.below(4) {
            // A few random bytes.
            0 => {
                for _ in 0..1 + rng.below(8) {
                    let i = rng.below(p.len());
                    p[i] = rng.next() as u8;
                }
            }
            // A real field (8-byte aligned after the phase byte... or not) set to an extreme.
            1 => {
                let at = 1 + rng.below((p.len() - 9) / 8) * 8;
                p[at..at + 8].copy_from_slice(&rng.pick(&extremes).to_le_bytes());
            }
            // The time and the sample counter.
            2 => {
                let t: f64 = rng.pick(&extremes);
                p[TIME..TIME + 8].copy_from_slice(&t.to_le_bytes());
                let next = rng.pick(&[0u64, 1, 100, 1 << 53, u64::MAX]);
                p[NEXT_SAMPLE..NEXT_SAMPLE + 8].copy_from_slice(&next.to_le_bytes());
            }
            // Shorter or longer, resealed.
            _ => {
                if rng.below(2) == 0 {
                    p.truncate(rng.below(p.len()));
                } else {
                    p.extend((0..1 + rng.below(16)).map(|_| rng.next() as u8));
                }
            }
        }
        let bytes = reseal(blob, &p);
        if !f.restore(&bytes) {
            refused += 1;
            continue;
        }
        accepted += 1;
        let context = || format!("mutation {n} accepted: {p:?}");
        let mut t = f64::NAN;
        let stepping =
            unsafe { fmi2GetRealStatus(f.c, fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) }
                == OK;
        if stepping {
            assert_finite(&f.outputs(), &context);
            for k in 0..20 {
                let s = f.set_real(2, k as f64);
                assert!(s == OK || s == ERROR, "{s}: {}", context());
                let s = f.step(rng.pick(&[0.01, 0.005, 0.1]));
                // fmi2Warning: the instance's first step longer than its sample period.
                assert!(s == OK || s == WARNING || s == ERROR, "{s}: {}", context());
                assert_finite(&f.outputs(), &context);
            }
        }
        // Back to a known state for the next mutation.
        assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    }
    println!(
        "resealed mutations: {accepted} accepted (stepped, outputs finite), {refused} refused"
    );
    assert!(refused > 0 && accepted > 0);
}

/// Regression: a crafted state whose time is far past its sample counter (t = 1e13 s with
/// sample 0 next) was accepted, and the next fmi2DoStep then took 10^15 samples (hours).
#[test]
fn a_state_whose_time_and_sample_counter_disagree_is_refused() {
    let f = Fmu::running();
    for _ in 0..10 {
        assert_eq!(f.step(0.01), OK);
    }
    let blob = f.blob();
    let mut p = payload(&blob);
    for (time, next) in [
        (1e13, 0u64),
        (0.1, 0),
        (0.1, 1000),
        (0.1, u64::MAX),
        (-1.0, 10),
    ] {
        p[TIME..TIME + 8].copy_from_slice(&f64::to_le_bytes(time));
        p[NEXT_SAMPLE..NEXT_SAMPLE + 8].copy_from_slice(&next.to_le_bytes());
        let (status, _) = f.deserialize(&reseal(&blob, &p));
        assert_eq!(status, ERROR, "time {time}, next sample {next}");
    }
    // The consistent neighbours are accepted: 10 samples done at t = 0.1.
    p[TIME..TIME + 8].copy_from_slice(&f64::to_le_bytes(0.1));
    p[NEXT_SAMPLE..NEXT_SAMPLE + 8].copy_from_slice(&10u64.to_le_bytes());
    assert!(f.restore(&reseal(&blob, &p)));
}

/// Regression: a step of 1e300 s (or f64::MAX, or any step with a subnormal sample period)
/// was accepted and looped until the sample counter overflowed (a panic in a debug build, an
/// endless loop in release).
#[test]
fn a_step_that_ends_beyond_sample_index_2_pow_53_is_refused_at_once() {
    let f = Fmu::running();
    for h in [1e300, f64::MAX, 1e14] {
        assert_eq!(f.step(h), ERROR, "h = {h}");
        assert_eq!(f.time(), 0.0);
    }
    assert_eq!(f.step(1.0), WARNING, "the first step longer than Ts warns");
    let tiny = Fmu::new();
    assert_eq!(tiny.set_real(20, 5e-324), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(tiny.c) }, OK);
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(tiny.c) },
        OK,
        "Ts > 0 is valid"
    );
    assert_eq!(
        tiny.step(0.01),
        ERROR,
        "0.01 s is 2e321 samples of 5e-324 s"
    );
    assert_finite(&tiny.outputs(), &|| "subnormal Ts".into());
}

/// Regression: with coincidence_horizon = 0 (automatic) and alpha retuned after
/// initialization, the serialized state rebuilt the controller with a new automatic search
/// for the new alpha (n1 = 9 instead of the 2 in force): restoring it changed the controller.
#[test]
fn a_serialized_state_keeps_the_automatic_horizon_in_force_after_alpha_was_retuned() {
    let f = Fmu::new();
    assert_eq!(f.set_integer(14, 0), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    let n1 = f.integer(15);
    assert_eq!(f.set_real(13, 0.5), OK);
    assert_eq!(f.integer(15), n1, "retuning keeps the horizon in force");
    assert_eq!(f.set_real(1, 100.0), OK);
    for _ in 0..20 {
        assert_eq!(f.step(0.01), OK);
    }
    let bytes = f.blob();
    let copy = Fmu::running();
    assert!(copy.restore(&bytes));
    assert_eq!(copy.integer(15), n1);
    for k in 0..100 {
        for g in [&f, &copy] {
            assert_eq!(g.set_real(2, k as f64), OK);
            assert_eq!(g.step(0.01), OK);
        }
        assert_eq!(
            f.outputs().map(f64::to_bits),
            copy.outputs().map(f64::to_bits)
        );
    }
}

/// Regression: a finite but huge position (1e308 mm) overflowed the observer state to
/// infinity and NaN: the outputs were no longer finite and the FMU's own serialized state
/// was refused by fmi2DeSerializeFMUstate ("non-finite observer state").
#[test]
fn an_update_that_would_overflow_the_state_estimate_is_refused_and_changes_nothing() {
    // The model the state-machine test found it with: a[1] = 0.01.
    let mut cfg = PfcConfig::paper();
    cfg.a[0] = 0.01;
    let mut pfc = PfcController::new(&cfg).unwrap();
    pfc.update(100.0, 1.0).unwrap();
    let before = pfc.clone();
    for (r, y) in [(100.0, 1e308), (-1e308, 1e308), (0.0, -1e308)] {
        assert_eq!(
            pfc.update(r, y),
            Err(InputError::StateOverflow),
            "r {r}, y {y}"
        );
        assert_eq!(pfc, before);
    }
    // A setpoint so large that the control law overflows is refused too.
    assert_eq!(pfc.update(1e308, 1.0), Err(InputError::StateOverflow));
    assert_eq!(pfc, before);
    // A large one the law can compute only saturates the input.
    assert!(matches!(pfc.update(1e300, 1.0), Ok(u) if u.abs() == 315.0));
    let f = Fmu::new();
    assert_eq!(f.set_real(21, 0.01), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.set_real(1, 100.0), OK);
    assert_eq!(f.step(0.01), OK);
    let held = f.outputs();
    assert_eq!(f.set_real(2, 1e308), OK);
    for _ in 0..10 {
        assert_eq!(f.step(0.01), ERROR, "the update is refused");
        assert_eq!(f.outputs(), held, "the controller holds");
    }
    assert!(f.restore(&f.blob()), "its own state round-trips");
}

/// A parameter set: (value reference, value) of the Real and of the Integer parameters.
type ParameterSet = (Vec<(u32, f64)>, Vec<(u32, i32)>);

/// One parameter set drawn from plausible and extreme values.
fn extreme_parameters(rng: &mut Rng) -> ParameterSet {
    let mut reals = Vec::new();
    let mut choose = |rng: &mut Rng, vr: u32, plausible: &[f64], extreme: &[f64]| {
        let v = if rng.below(3) == 0 {
            rng.pick(extreme)
        } else {
            rng.pick(plausible)
        };
        reals.push((vr, v));
    };
    choose(
        rng,
        13,
        &[0.9, 0.5, 0.99],
        &[1.0 - 1e-16, 1.0, 5e-324, 1e-308, 2.2e-308],
    );
    choose(rng, 17, &[0.5, 0.0, 0.8], &[1.0 - 1e-16, 5e-324, 0.999_999]);
    choose(rng, 18, &[-315.0, -100.0], &[-1e308, -5e-324, -f64::MAX]);
    choose(rng, 19, &[315.0, 100.0], &[1e308, 5e-324, f64::MAX]);
    choose(rng, 20, &[0.01, 0.005], &[5e-324, 1e308, 1e-300, 2.2e-308]);
    let mut integers = vec![(14u32, rng.pick(&[8, 0, 1, 2, 1000, 0, 50]))];
    integers.push((16, rng.pick(&[1, 2])));
    match rng.below(4) {
        // Order 8 with random coefficients.
        0 => {
            for i in 0..8u32 {
                reals.push((21 + i, rng.uniform(-1.0, 1.0) * 0.5f64.powi(i as i32)));
                reals.push((29 + i, rng.uniform(-1.0, 1.0) * 1e-3));
            }
        }
        // Coefficients at the extremes of f64.
        1 => {
            for _ in 0..1 + rng.below(4) {
                let vr = 21 + rng.below(16) as u32;
                reals.push((vr, rng.pick(&[1e308, -1e308, 5e-324, 1e-300, 1e150])));
            }
        }
        // The paper's model, slightly off.
        _ => {
            reals.push((21, -1.932 + rng.uniform(-0.01, 0.01)));
            reals.push((29, 0.001269 * rng.uniform(0.5, 2.0)));
        }
    }
    (reals, integers)
}

#[test]
fn extreme_parameter_sets_give_an_error_or_a_controller_whose_outputs_stay_finite() {
    let mut rng = Rng(0x0dd_ba11);
    let inputs = [
        0.0, 50.0, 100.0, -30.0, 1e308, -1e308, 5e-324, 1e150, -1e150,
    ];
    let (mut designed, mut refused, mut steps_refused, mut steps) = (0, 0, 0, 0);
    for n in 0..scaled(3000) {
        let (reals, integers) = extreme_parameters(&mut rng);
        let f = Fmu::new();
        let offset_free = i32::from(rng.below(2) == 0);
        assert_eq!(unsafe { fmi2SetBoolean(f.c, &37, 1, &offset_free) }, OK);
        for &(vr, v) in &reals {
            assert_eq!(f.set_real(vr, v), OK);
        }
        for &(vr, v) in &integers {
            assert_eq!(f.set_integer(vr, v), OK);
        }
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        let context = || format!("set {n}: {reals:?} {integers:?} offset_free {offset_free}");
        match unsafe { fmi2ExitInitializationMode(f.c) } {
            ERROR => {
                refused += 1;
                // Still in initialization mode, the parameters readable and refused again.
                let mut v = 0.0;
                assert_eq!(
                    unsafe { fmi2GetReal(f.c, &13, 1, &mut v) },
                    OK,
                    "{}",
                    context()
                );
                assert_eq!(
                    unsafe { fmi2ExitInitializationMode(f.c) },
                    ERROR,
                    "{}",
                    context()
                );
                continue;
            }
            OK => designed += 1,
            s => panic!("fmi2ExitInitializationMode returned {s}: {}", context()),
        }
        assert_finite(&f.outputs(), &context);
        for k in 0..200 {
            if k % 50 == 25 {
                // Online retuning to extremes: accepted or refused, never broken.
                let s = f.set_real(13, rng.pick(&[1.0 - 1e-16, 5e-324, 1.0, 0.3]));
                assert!(s == OK || s == ERROR);
                let limits = [18u32, 19];
                let v = rng.pick(&[[-1e308, 1e308], [-5e-324, 5e-324], [-315.0, 315.0]]);
                let s = unsafe { fmi2SetReal(f.c, limits.as_ptr(), 2, v.as_ptr()) };
                assert!(s == OK || s == ERROR);
            }
            assert_eq!(f.set_real(1, rng.pick(&inputs)), OK);
            assert_eq!(f.set_real(2, rng.pick(&inputs)), OK);
            steps += 1;
            match f.step(0.01) {
                // fmi2Warning: the first step, if the sample period is shorter than 0.01 s.
                OK | WARNING => {}
                ERROR => steps_refused += 1,
                s => panic!("fmi2DoStep returned {s}: {}", context()),
            }
            assert_finite(&f.outputs(), &|| format!("step {k} of {}", context()));
        }
        assert!(f.restore(&f.blob()), "{}", context());
    }
    println!(
        "extreme parameter sets: {designed} designed (outputs finite over {steps} steps, \
         {steps_refused} steps refused), {refused} refused at initialization"
    );
    assert!(designed > 0 && refused > 0);
}
