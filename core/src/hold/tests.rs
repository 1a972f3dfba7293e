//! Unit tests of the hold logic.

use super::*;

/// A state with every field set apart from the others.
fn sample_state() -> HoldState {
    HoldState {
        mode: HoldMode::Pulse,
        phase: 7,
        pulse_start: 1.25,
        amplitude: 0.375,
        direction: -1,
        last_motion: 1,
        rest_setpoint: 2.5,
        started: true,
        position: 3.125,
        last_position: [3.1, 3.2],
        noise: 0.001,
        slow_noise: 0.001953125,
        anchor: 3.0,
        still: 11,
        rest_u: 0.3,
        u_filtered: 0.31,
        held_u: -0.0,
        setpoint: 2.75,
        valve: 0.33,
        play: 0.1,
        cycle_start: 9,
        cycle: -2,
    }
}

#[test]
fn fields_round_trip() {
    for mode in [
        HoldMode::Track,
        HoldMode::Pulse,
        HoldMode::Hold,
        HoldMode::Creep,
    ] {
        for amplitude in [0.0, 0.375, NO_PULSES] {
            // No dither cycle is under way while creeping.
            let cycle = if mode == HoldMode::Creep { 0 } else { -2 };
            let state = HoldState {
                mode,
                amplitude,
                cycle,
                ..sample_state()
            };
            let fields = state.fields();
            let back = HoldState::from_fields(&fields).unwrap();
            assert_eq!(back, state);
            // Bit for bit, -0.0 included.
            let bits = |f: &HoldFields| f.reals.map(f64::to_bits);
            assert_eq!(bits(&back.fields()), bits(&fields));
        }
    }
    let fields = HoldState::AT_REST.fields();
    assert_eq!(HoldState::from_fields(&fields), Ok(HoldState::AT_REST));
}

/// A measurement dithering between the setpoint's count and the one below it, 6
/// samples at 12.5 units on the setpoint's and 8 at 13.5 below: at the third entry
/// into the setpoint's count (two agreeing cycles of 14 samples) u is frozen at the
/// cycles' mean input, moved back by [`FREE_HOLD_BACKOFF`] bands' worth.
#[test]
fn a_dither_is_frozen_at_the_mean_input_of_two_agreeing_cycles() {
    let config = HoldConfig::new(0.01, 0.596);
    let setpoint = 10.1;
    let mut state = HoldState::AT_REST;
    let mut last_u = 13.5;
    let mut sample = |state: &mut HoldState, position: f64, u: f64| {
        let applied = state.apply(&config, setpoint, position, u, last_u);
        last_u = applied;
        applied
    };
    // At rest a count below the setpoint, u steady: neither stuck nor frozen.
    for _ in 0..100 {
        assert_eq!(sample(&mut state, 10.09, 13.5), 13.5);
    }
    assert_eq!(state.mode, HoldMode::Track);
    for cycle in 0..2 {
        for _ in 0..6 {
            assert_eq!(sample(&mut state, 10.1, 12.5), 12.5);
        }
        for _ in 0..8 {
            assert_eq!(sample(&mut state, 10.09, 13.5), 13.5);
        }
        assert_eq!(state.mode, HoldMode::Track, "cycle {cycle}");
    }
    let mean = (6.0 * 12.5 + 8.0 * 13.5) / 14.0;
    let expected = mean - FREE_HOLD_BACKOFF * 0.01 / 0.596;
    let held = sample(&mut state, 10.1, 12.5);
    assert!((held - expected).abs() < 1e-9, "{held} != {expected}");
    assert_eq!(state.mode, HoldMode::Hold);
    assert_eq!(sample(&mut state, 10.1, 12.0), held);
}

#[test]
fn letting_go_to_the_law_restarts_the_sum_of_inputs() {
    let config = HoldConfig::new(0.01, 0.596);
    let mut state = HoldState::AT_REST;
    // Armed long after the setpoint moved, `held_u` its equilibrium estimate and
    // `cycle_start` left from before the step.
    state.direction = 1;
    state.held_u = 30.0;
    state.phase = CYCLE_WAIT + 200;
    state.cycle_start = 7;
    state.still = QUIET_SAMPLES;
    // At rest short of the setpoint: it lets go, and the law's input passes.
    assert_eq!(state.govern(&config, 10.0, 9.0, 12.0), 12.0);
    assert_eq!(state.direction, 0);
    assert_eq!(state.summed(), 0);
    // From here the sum is the inputs', its mean theirs.
    for u in [4.0, 5.0, 6.0] {
        state.govern(&config, 10.0, 9.0, u);
        state.phase += 1;
    }
    assert_eq!(state.summed(), 3);
    assert_eq!(state.held_u / f64::from(state.summed()), 5.0);
}

#[test]
fn the_sum_of_inputs_is_not_used_once_its_count_has_wrapped() {
    let config = HoldConfig::new(0.01, 0.596);
    let mut state = HoldState::AT_REST;
    state.play = 0.0;
    state.direction = 0;
    state.cycle = 0;
    state.position = 10.0;
    state.valve = 16.0;
    // The law's input far from its filtered value, as in the fast cycle through play.
    state.u_filtered = 16.0 + 2.0 * FAST_CYCLE_INPUT * config.stuck_input;
    state.held_u = 1000.0 * 16.0;
    state.phase = 1000 + u32::from(FAST_WINDOW);
    state.cycle_start = 1000;
    assert_eq!(state.summed(), FAST_WINDOW);
    assert!(state.fast_cycle(&config, 10.0));
    // The same count modulo 2^16 after more than 65 535 samples: not a count any more.
    state.phase += 1 << 16;
    assert_eq!(state.summed(), 0);
    assert!(!state.fast_cycle(&config, 10.0));
    state.phase = CREEP_GIVEN_UP;
    assert!(!state.fast_cycle(&config, 10.0));
}

/// A free piston frozen at rest on 10 mm, the setpoint moved to 11 mm: while the law
/// asks for more, u is capped at the input that moves the piston by the step less
/// [`SIDED_MARGIN`] bands at the family's largest gain, plus [`SIDED_GAIN`] times the
/// input of the error left; a rest short of the setpoint with u on the cap starts the
/// next stage from the cap.
#[test]
fn the_one_sided_approach_caps_u_and_goes_on_by_stages() {
    let config = HoldConfig::new(0.01, 0.596);
    let mut state = HoldState::AT_REST;
    let mut last_u = 16.0;
    let mut sample = |state: &mut HoldState, setpoint: f64, position: f64, u: f64| {
        let applied = state.apply(&config, setpoint, position, u, last_u);
        last_u = applied;
        applied
    };
    for _ in 0..100 {
        sample(&mut state, 10.0, 10.0, 16.0);
    }
    assert_eq!(state.mode, HoldMode::Hold);
    let held = state.held_u;
    // The setpoint moves: the governor is armed, the law's input passes this sample.
    assert_eq!(sample(&mut state, 11.0, 10.0, 40.0), 40.0);
    assert_eq!(state.direction, SIDED);
    let estimate = held + (1.0 - 0.005) / 0.596 / GAIN_HIGH;
    let cap = |estimate: f64, left: f64| estimate + SIDED_GAIN * left / 0.596;
    let capped = sample(&mut state, 11.0, 10.5, 40.0);
    assert!((capped - cap(estimate, 0.5)).abs() < 1e-9, "{capped}");
    // Within the cap, the law's own input.
    assert_eq!(sample(&mut state, 11.0, 10.6, 20.0), 20.0);
    // At rest 0.2 mm short with u on the cap for SIDED_REST samples: the next stage.
    for _ in 0..=SIDED_REST - 1 {
        let applied = sample(&mut state, 11.0, 10.8, 40.0);
        assert!((applied - cap(estimate, 0.2)).abs() < 1e-9, "{applied}");
    }
    let next = cap(estimate, 0.2) + (0.2 - 0.005) / 0.596 / GAIN_HIGH;
    let applied = sample(&mut state, 11.0, 10.8, 40.0);
    assert!((applied - cap(next, 0.2)).abs() < 1e-9, "{applied}");
    assert_eq!(state.direction, SIDED);
    assert_eq!(state.mode, HoldMode::Track);
}

#[test]
fn from_fields_refuses_invalid_states() {
    let good = sample_state().fields();
    let with = |i: usize, v: f64| {
        let mut f = good;
        f.reals[i] = v;
        HoldState::from_fields(&f)
    };
    let mut f = good;
    f.mode = 4;
    assert_eq!(
        HoldState::from_fields(&f),
        Err(HoldStateError::UnknownMode(4))
    );
    // Creeping, the direction carries the sub-phase: whole numbers up to 6 either way.
    let mut f = good;
    f.mode = HoldMode::Creep.code();
    // A dither cycle under way while creeping: refused (the creep uses its fields).
    for v in [-2.0, -1.0, 1.0, 2.0] {
        f.reals[18] = v;
        assert_eq!(
            HoldState::from_fields(&f),
            Err(HoldStateError::InvalidDither)
        );
    }
    f.reals[18] = 0.0;
    for v in [-6.0, -5.0, -2.0, 0.0, 3.0, 5.0, 6.0] {
        f.reals[2] = v;
        assert_eq!(HoldState::from_fields(&f).map(|s| s.direction), Ok(v as i8));
    }
    for v in [7.0, -7.0, 2.5, 1e9] {
        f.reals[2] = v;
        assert_eq!(
            HoldState::from_fields(&f),
            Err(HoldStateError::InvalidDirection)
        );
    }
    // Tracking or holding, the direction may also mark the one-sided approach (2 or -2),
    // nothing beyond; the last motion stays -1, 0 or 1 (pulsing: see below).
    for mode in [HoldMode::Track, HoldMode::Hold] {
        let mut f = good;
        f.mode = mode.code();
        for v in [-2.0, 2.0] {
            f.reals[2] = v;
            assert_eq!(HoldState::from_fields(&f).map(|s| s.direction), Ok(v as i8));
        }
        for v in [-3.0, 3.0, 1.5] {
            f.reals[2] = v;
            assert_eq!(
                HoldState::from_fields(&f),
                Err(HoldStateError::InvalidDirection)
            );
        }
        f.reals[2] = 1.0;
        f.reals[3] = 2.0;
        assert_eq!(
            HoldState::from_fields(&f),
            Err(HoldStateError::InvalidDirection)
        );
    }
    for i in 0..HoldFields::REALS {
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(
                with(i, v),
                Err(HoldStateError::NotFinite(HoldFields::REAL_NAMES[i]))
            );
        }
    }
    for i in [2, 3] {
        for v in [0.5, 2.0, -2.0, -0.5] {
            assert_eq!(with(i, v), Err(HoldStateError::InvalidDirection));
        }
        assert!(with(i, 0.0).is_ok() && with(i, -1.0).is_ok() && with(i, 1.0).is_ok());
    }
    for v in [-0.5, -2.0, -1e-300] {
        assert_eq!(with(1, v), Err(HoldStateError::InvalidPulse));
    }
    for v in [-0.1, 1e39] {
        assert_eq!(with(16, v), Err(HoldStateError::InvalidPlay));
    }
    assert_eq!(with(16, f64::from(f32::MAX)).map(|s| s.play), Ok(f32::MAX));
    assert_eq!(
        with(9, 1e39),
        Err(HoldStateError::NotFinite(HoldFields::REAL_NAMES[9]))
    );
    for v in [-1.0, 0.5, 65536.0] {
        assert_eq!(with(17, v), Err(HoldStateError::InvalidDither));
    }
    for v in [-3.0, 0.5, 3.0] {
        assert_eq!(with(18, v), Err(HoldStateError::InvalidDither));
    }
    assert_eq!(with(17, 65535.0).map(|s| s.cycle_start), Ok(u16::MAX));
    assert_eq!(with(18, 2.0).map(|s| s.cycle), Ok(2));
}

/// A setpoint that moves while the piston is moving restarts the count of samples since
/// the step, as one that moves at a rest does: the decisions timed from the step (the
/// limit cycle's wait, the sum of inputs) are timed from the new one, not the old.
#[test]
fn a_setpoint_change_while_the_piston_moves_restarts_the_count_since_the_step() {
    let config = HoldConfig::new(0.01, 0.596);
    let u = 20.0;
    // The piston moving two counts a sample, far from the setpoint, past the limit
    // cycle's wait; the setpoint then moves while it goes on moving, and it comes to rest.
    let mut state = HoldState::AT_REST;
    let mut position = 50.0;
    for _ in 0..CYCLE_WAIT + 100 {
        assert_eq!(state.apply(&config, 100.0, position, u, u), u);
        position += 0.02;
    }
    assert!(state.phase >= CYCLE_WAIT);
    for _ in 0..3 {
        assert_eq!(state.apply(&config, 200.0, position, u, u), u);
        position += 0.02;
    }
    position -= 0.02;
    assert_eq!(state.apply(&config, 200.0, position, u, u), u);
    assert!(state.phase < 4, "phase {}", state.phase);
    // The setpoint moves on the sample the piston moves again after a rest: the count,
    // the governor and the sum of inputs start again there.
    let mut state = HoldState::AT_REST;
    let mut position = 50.0;
    for _ in 0..CYCLE_WAIT + 100 {
        state.apply(&config, 100.0, position, u, u);
        position += 0.02;
    }
    position -= 0.02;
    for _ in 0..2 {
        assert_eq!(state.apply(&config, 100.0, position, u, u), u);
    }
    state.cycle_start = 7;
    state.held_u = 3.0;
    assert_eq!(state.apply(&config, 200.0, position + 0.02, u, u), u);
    assert_eq!(state.phase, 1);
    assert_eq!(state.direction, 0);
    assert_eq!(state.summed(), 1);
    assert_eq!(state.held_u, u);
}

#[test]
fn a_reversal_far_from_the_filtered_position_is_the_fast_cycle() {
    let config = HoldConfig::new(0.01, 0.596);
    let mut state = HoldState::AT_REST;
    state.play = 0.0;
    state.direction = 0;
    state.cycle = 0;
    state.position = 10.0;
    state.held_u = 1000.0 * 16.0;
    state.phase = 1000 + u32::from(FAST_WINDOW);
    state.cycle_start = 1000;
    let lead = FAST_LEAD * config.band;
    assert!(state.fast_reversal(&config, 10.0, 10.0 + 1.5 * lead));
    assert!(state.fast_reversal(&config, 10.0, 10.0 - 1.5 * lead));
    // Within the lead (a count of noise), or the play measured: not the fast cycle.
    assert!(!state.fast_reversal(&config, 10.0, 10.0 + 0.5 * lead));
    state.play = 1.0;
    assert!(!state.fast_reversal(&config, 10.0, 10.0 + 1.5 * lead));
    state.play = 0.0;
    // Too soon after the setpoint moved, the governor armed, or far from the setpoint.
    state.phase = CYCLE_WAIT - 1;
    assert!(!state.fast_reversal(&config, 10.0, 10.0 + 1.5 * lead));
    state.phase = 1000 + u32::from(FAST_WINDOW);
    state.direction = 1;
    assert!(!state.fast_reversal(&config, 10.0, 10.0 + 1.5 * lead));
    state.direction = 0;
    assert!(!state.fast_reversal(&config, 11.0, 10.0 + 1.5 * lead));
    // A sum longer than FAST_SPAN: its mean is not the cycle's.
    state.phase = 1000 + u32::from(FAST_SPAN);
    assert!(state.fast_reversal(&config, 10.0, 10.0 + 1.5 * lead));
    state.phase += 1;
    assert!(!state.fast_reversal(&config, 10.0, 10.0 + 1.5 * lead));
    state.phase = 1000 + u32::from(FAST_WINDOW);
    // The sum's count wrapped: no mean to freeze at.
    state.phase += 1 << 16;
    assert!(!state.fast_reversal(&config, 10.0, 10.0 + 1.5 * lead));
}
