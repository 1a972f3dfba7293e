//! The serialized FMU state: a versioned, checksummed, portable byte format.
//!
//! Layout (all little-endian): magic `FMI2SLV1` (8 bytes), the model's GUID (u32 length +
//! bytes), the glue's format version and the model's state version (u32 each), payload
//! length (u32), payload, FNV-1a 64 checksum of everything before it (u64). The payload is
//! the FMI phase, the start time, the communication point and the sample counter, then the
//! model's own state ([`crate::Model::encode`]). Decoding checks every one of these and lets
//! the model refuse anything that does not make a valid model: truncated, oversized,
//! corrupted or foreign bytes give an error, never a half-restored instance.

use crate::fmu_state::{FmuState, MAX_SAMPLE_INDEX};
use crate::state::FmiState;
use crate::{Model, VariableTable};

const MAGIC: &[u8; 8] = b"FMI2SLV1";
/// Version of the glue's part of the layout.
pub const FORMAT_VERSION: u32 = 1;

/// FNV-1a 64 of `bytes` (the FMU-state checksum; `const` so that it can also mark an
/// instance of a model at compile time).
pub const fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut i = 0;
    while i < bytes.len() {
        h = (h ^ bytes[i] as u64).wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}

/// Appends little-endian values to a byte buffer.
#[derive(Debug, Default)]
pub struct Writer {
    bytes: Vec<u8>,
}

impl Writer {
    /// A byte.
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }
    /// A boolean as one byte (0 or 1).
    pub fn bool(&mut self, v: bool) {
        self.bytes.push(u8::from(v));
    }
    /// A u32.
    pub fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    /// A u64.
    pub fn u64(&mut self, v: u64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    /// Reals.
    pub fn f64s(&mut self, values: &[f64]) {
        for v in values {
            self.bytes.extend_from_slice(&v.to_le_bytes());
        }
    }
}

/// Reads little-endian values, failing on truncation and on non-finite reals.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    /// A reader over `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes }
    }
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
    /// A byte.
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take::<1>()?[0])
    }
    /// A boolean written by [`Writer::bool`]; any other byte is an error naming `what`.
    pub fn bool(&mut self, what: &str) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("FMU state holds an invalid {what} flag {b}")),
        }
    }
    /// A u32.
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take()?))
    }
    /// A u64.
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take()?))
    }
    /// A finite real; `what` names it in the error.
    pub fn f64(&mut self, what: &str) -> Result<f64, String> {
        let v = f64::from_le_bytes(self.take()?);
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("FMU state holds a non-finite {what}"))
        }
    }
    /// `N` finite reals.
    pub fn f64s<const N: usize>(&mut self, what: &str) -> Result<[f64; N], String> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.f64(what)?;
        }
        Ok(out)
    }
    /// Whether every byte was read.
    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }
}

fn header<M: Model>(payload_len: usize) -> Vec<u8> {
    let mut w = Writer::default();
    w.bytes.extend_from_slice(MAGIC);
    w.u32(<M::Table as VariableTable>::GUID.len() as u32);
    w.bytes
        .extend_from_slice(<M::Table as VariableTable>::GUID.as_bytes());
    w.u32(FORMAT_VERSION);
    w.u32(M::STATE_VERSION);
    w.u32(payload_len as u32);
    w.bytes
}

/// Encodes `sim`.
pub fn encode<M: Model>(sim: &FmuState<M>) -> Vec<u8> {
    let mut w = Writer::default();
    w.u8(match sim.phase {
        FmiState::Instantiated => 0,
        FmiState::InitializationMode => 1,
        FmiState::StepComplete => 2,
        FmiState::Terminated => 3,
        FmiState::Fatal => 4,
    });
    w.f64s(&[sim.start_time, sim.time]);
    w.u64(sim.next_sample);
    sim.model.encode(&mut w);
    let mut out = header::<M>(w.bytes.len());
    out.extend_from_slice(&w.bytes);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// Decodes bytes made by [`encode`] for the same model into a valid simulation state.
pub fn decode<M: Model>(bytes: &[u8]) -> Result<FmuState<M>, String> {
    let expected = header::<M>(0);
    let head_len = expected.len();
    if bytes.len() < head_len + 8 {
        return Err(format!("FMU state of {} bytes is too short", bytes.len()));
    }
    if &bytes[..8] != MAGIC {
        return Err("bytes are not an FMU state of this FMU (wrong magic)".into());
    }
    if bytes[8..head_len - 12] != expected[8..head_len - 12] {
        return Err("FMU state belongs to another FMU (GUID differs)".into());
    }
    let mut r = Reader::new(&bytes[head_len - 12..head_len]);
    let (format, state_version, len) = (r.u32()?, r.u32()?, r.u32()? as usize);
    if format != FORMAT_VERSION || state_version != M::STATE_VERSION {
        return Err(format!(
            "FMU state format {format}.{state_version} is not supported (this FMU reads {FORMAT_VERSION}.{})",
            M::STATE_VERSION
        ));
    }
    if bytes.len() != head_len + len + 8 {
        return Err(format!(
            "FMU state is {} bytes but its header announces {}",
            bytes.len(),
            head_len + len + 8
        ));
    }
    let (body, sum) = bytes.split_at(head_len + len);
    let mut sum_bytes = [0; 8];
    sum_bytes.copy_from_slice(sum);
    if fnv1a(body) != u64::from_le_bytes(sum_bytes) {
        return Err("FMU state checksum mismatch (corrupted bytes)".into());
    }
    let mut r = Reader::new(&body[head_len..]);
    let phase = match r.u8()? {
        0 => FmiState::Instantiated,
        1 => FmiState::InitializationMode,
        2 => FmiState::StepComplete,
        3 => FmiState::Terminated,
        p => return Err(format!("FMU state holds an invalid phase {p}")),
    };
    let start_time = r.f64("start time")?;
    let time = r.f64("time")?;
    let next_sample = r.u64()?;
    let model = M::decode(&mut r)?;
    if !r.is_empty() {
        return Err("FMU state has trailing bytes".into());
    }
    let initialised = matches!(phase, FmiState::StepComplete | FmiState::Terminated);
    if initialised != model.is_initialized() {
        return Err("FMU state is inconsistent: phase and model disagree".into());
    }
    if !sampling_consistent(
        initialised,
        start_time,
        time,
        next_sample,
        model.sample_period(),
    ) {
        return Err(format!(
            "FMU state is inconsistent: time {time} s and next sample {next_sample} disagree \
             (start {start_time} s, sample period {} s)",
            model.sample_period()
        ));
    }
    Ok(FmuState {
        phase,
        start_time,
        time,
        next_sample,
        model,
    })
}

/// Whether the communication point `time` and the index `next` of the next sample are what
/// stepping from `start` can produce: before initialisation both at the start; after it a
/// countable index (at most 2^53) whose instant `start + next * ts` lies within one sample
/// period after `time`. A state that breaks this (crafted bytes with a valid checksum, say)
/// would make the next fmi2DoStep take samples that were never due, up to 10^15 of them.
fn sampling_consistent(initialised: bool, start: f64, time: f64, next: u64, ts: f64) -> bool {
    if !initialised {
        return time == start && next == 0;
    }
    if !(ts > 0.0 && ts.is_finite()) || next as f64 > MAX_SAMPLE_INDEX || time < start {
        return false;
    }
    // fmi2DoStep's tolerance (1e-6 of the period, 1e-12 of the time), doubled.
    let slack = 2e-6 * ts + 2e-12 * time.abs();
    let t_next = start + next as f64 * ts;
    t_next >= time - slack && t_next <= time + ts + slack
}

/// Checks, for the tests of a model, that `sim` survives serialization exactly and that
/// every truncation, every single-bit flip and one extra byte of its bytes are refused.
/// Panics with the failing case otherwise.
pub fn assert_round_trip_and_corruption<M: Model>(sim: &FmuState<M>) {
    let bytes = encode(sim);
    assert_eq!(&decode::<M>(&bytes).expect("decode"), sim, "round trip");
    for len in 0..bytes.len() {
        assert!(
            decode::<M>(&bytes[..len]).is_err(),
            "truncated to {len} bytes"
        );
    }
    for i in 0..bytes.len() {
        for bit in 0..8 {
            let mut bad = bytes.clone();
            bad[i] ^= 1 << bit;
            assert!(decode::<M>(&bad).is_err(), "flip of byte {i} bit {bit}");
        }
    }
    let mut long = bytes;
    long.push(0);
    assert!(decode::<M>(&long).is_err(), "one extra byte");
}
