//! The serialized FMU state: a versioned, checksummed, portable byte format.
//!
//! Layout (all little-endian): magic `PPFCSTAT` (8 bytes), format version (u32), payload
//! length (u32), payload, FNV-1a 64 checksum of everything before it (u64). The payload holds
//! the FMI phase, every parameter, the inputs, the time and sample counter, and the
//! controller's running state. Decoding checks each of these, rebuilds the controller from
//! the parameters and refuses anything that does not make a valid instance: truncated,
//! oversized, corrupted or foreign bytes give an error, never a half-restored instance.

use super::instance::Simulation;
use super::state::FmiState;
use pfc_core::{DynamicState, ObserverKind, PfcConfig, PfcController};

const MAGIC: &[u8; 8] = b"PPFCSTAT";
/// Version of the layout; bump it when the payload changes.
pub const FORMAT_VERSION: u32 = 1;
const HEADER: usize = 16;
const TRAILER: usize = 8;

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Encodes `sim`.
pub fn encode(sim: &Simulation) -> Vec<u8> {
    let mut w = Vec::with_capacity(512);
    let c = &sim.config;
    w.push(match sim.phase {
        FmiState::Instantiated => 0,
        FmiState::InitializationMode => 1,
        FmiState::StepComplete => 2,
        FmiState::Terminated => 3,
        FmiState::Fatal => 4,
    });
    put_all(&mut w, &c.a);
    put_all(&mut w, &c.b);
    put_all(&mut w, &[c.alpha]);
    w.extend_from_slice(&(c.coincidence_horizon as u64).to_le_bytes());
    w.push(match c.observer {
        ObserverKind::FullOrder => 1,
        ObserverKind::ReducedOrder => 2,
    });
    w.push(u8::from(c.offset_free));
    put_all(
        &mut w,
        &[
            c.observer_pole,
            c.u_min,
            c.u_max,
            c.sample_period,
            sim.setpoint,
            sim.position,
            sim.start_time,
            sim.time,
        ],
    );
    w.extend_from_slice(&sim.next_sample.to_le_bytes());
    match &sim.controller {
        None => w.push(0),
        Some(ctrl) => {
            w.push(1);
            let d = ctrl.dynamic_state();
            put_all(&mut w, &d.observer);
            put_all(&mut w, &d.x_hat);
            put_all(&mut w, &[d.disturbance, d.u]);
        }
    }
    let mut out = Vec::with_capacity(HEADER + w.len() + TRAILER);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(w.len() as u32).to_le_bytes());
    out.extend_from_slice(&w);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

fn put_all(w: &mut Vec<u8>, values: &[f64]) {
    for v in values {
        w.extend_from_slice(&v.to_le_bytes());
    }
}

/// Reads fields from a byte slice, failing on truncation.
struct Reader<'a> {
    bytes: &'a [u8],
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> Result<[u8; N], String> {
        if self.bytes.len() < N {
            return Err("truncated FMU state".into());
        }
        let (head, rest) = self.bytes.split_at(N);
        self.bytes = rest;
        let mut out = [0; N];
        out.copy_from_slice(head);
        Ok(out)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take::<1>()?[0])
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take()?))
    }
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        let v = f64::from_le_bytes(self.take()?);
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("FMU state holds a non-finite {what}"))
        }
    }
    fn f64s<const N: usize>(&mut self, what: &str) -> Result<[f64; N], String> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.f64(what)?;
        }
        Ok(out)
    }
}

/// Decodes bytes made by [`encode`] into a valid simulation state.
pub fn decode(bytes: &[u8]) -> Result<Simulation, String> {
    if bytes.len() < HEADER + TRAILER {
        return Err(format!("FMU state of {} bytes is too short", bytes.len()));
    }
    if &bytes[..8] != MAGIC {
        return Err("bytes are not a PneumaticPFC FMU state (wrong magic)".into());
    }
    let version = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
    if version != FORMAT_VERSION {
        return Err(format!(
            "FMU state format version {version} is not supported (this FMU reads version {FORMAT_VERSION})"
        ));
    }
    let len = u32::from_le_bytes([bytes[12], bytes[13], bytes[14], bytes[15]]) as usize;
    if bytes.len() != HEADER + len + TRAILER {
        return Err(format!(
            "FMU state is {} bytes but its header announces {}",
            bytes.len(),
            HEADER + len + TRAILER
        ));
    }
    let (body, sum) = bytes.split_at(HEADER + len);
    let mut sum_bytes = [0; 8];
    sum_bytes.copy_from_slice(sum);
    if fnv1a(body) != u64::from_le_bytes(sum_bytes) {
        return Err("FMU state checksum mismatch (corrupted bytes)".into());
    }
    let mut r = Reader {
        bytes: &body[HEADER..],
    };
    let phase = match r.u8()? {
        0 => FmiState::Instantiated,
        1 => FmiState::InitializationMode,
        2 => FmiState::StepComplete,
        3 => FmiState::Terminated,
        p => return Err(format!("FMU state holds an invalid phase {p}")),
    };
    let a = r.f64s("a[i]")?;
    let b = r.f64s("b[i]")?;
    let alpha = r.f64("alpha")?;
    let coincidence_horizon =
        usize::try_from(r.u64()?).map_err(|_| "coincidence_horizon too large")?;
    let observer = match r.u8()? {
        1 => ObserverKind::FullOrder,
        2 => ObserverKind::ReducedOrder,
        o => return Err(format!("FMU state holds an invalid observer {o}")),
    };
    let offset_free = match r.u8()? {
        0 => false,
        1 => true,
        f => return Err(format!("FMU state holds an invalid offset_free flag {f}")),
    };
    let config = PfcConfig {
        a,
        b,
        alpha,
        coincidence_horizon,
        observer,
        observer_pole: r.f64("observer_pole")?,
        u_min: r.f64("u_min")?,
        u_max: r.f64("u_max")?,
        sample_period: r.f64("sample_period")?,
        offset_free,
    };
    let setpoint = r.f64("setpoint")?;
    let position = r.f64("position")?;
    let start_time = r.f64("start time")?;
    let time = r.f64("time")?;
    let next_sample = r.u64()?;
    let controller = match r.u8()? {
        0 => None,
        1 => {
            let state = DynamicState {
                observer: r.f64s("observer state")?,
                x_hat: r.f64s("state estimate")?,
                disturbance: r.f64("disturbance estimate")?,
                u: r.f64("u")?,
            };
            let mut ctrl = PfcController::new(&config).map_err(|e| format!("FMU state: {e}"))?;
            ctrl.restore(&state);
            Some(ctrl)
        }
        f => return Err(format!("FMU state holds an invalid controller flag {f}")),
    };
    if !r.bytes.is_empty() {
        return Err("FMU state has trailing bytes".into());
    }
    let initialised = matches!(phase, FmiState::StepComplete | FmiState::Terminated);
    if initialised != controller.is_some() {
        return Err("FMU state is inconsistent: phase and controller disagree".into());
    }
    Ok(Simulation {
        phase,
        config,
        setpoint,
        position,
        controller,
        start_time,
        time,
        next_sample,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn running() -> Simulation {
        let mut sim = Simulation::new();
        let mut ctrl = PfcController::new(&sim.config).unwrap();
        for k in 0..50 {
            ctrl.update(100.0, k as f64).unwrap();
        }
        sim.controller = Some(ctrl);
        sim.phase = FmiState::StepComplete;
        sim.time = 0.5;
        sim.next_sample = 50;
        sim
    }

    #[test]
    fn round_trip_is_exact() {
        let sim = running();
        assert_eq!(decode(&encode(&sim)).unwrap(), sim);
        let fresh = Simulation::new();
        assert_eq!(decode(&encode(&fresh)).unwrap(), fresh);
    }

    #[test]
    fn every_truncation_and_every_bit_flip_is_refused() {
        let bytes = encode(&running());
        for len in 0..bytes.len() {
            assert!(decode(&bytes[..len]).is_err(), "truncated to {len}");
        }
        for i in 0..bytes.len() {
            for bit in 0..8 {
                let mut bad = bytes.clone();
                bad[i] ^= 1 << bit;
                assert!(decode(&bad).is_err(), "flip byte {i} bit {bit}");
            }
        }
        let mut long = bytes.clone();
        long.push(0);
        assert!(decode(&long).is_err());
    }
}
