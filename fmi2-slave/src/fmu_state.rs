//! What an FMU state captures ([`FmuState`]), the opaque copy handed out by
//! fmi2GetFMUstate ([`Snapshot`]) and the registry of the copies an instance handed out.

use crate::state::FmiState;
use crate::Model;

/// The largest sample index `k` a step may reach: up to 2^53, `k` and the instants
/// `start + k * Ts` are exact in an f64; fmi2DoStep refuses steps that would go beyond it.
pub const MAX_SAMPLE_INDEX: f64 = 9_007_199_254_740_992.0;

/// Everything an FMU state (fmi2GetFMUstate, serialization) captures.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuState<M> {
    /// Where the instance is in the FMI state machine.
    pub phase: FmiState,
    /// Start time from fmi2SetupExperiment, s.
    pub start_time: f64,
    /// The current communication point, s.
    pub time: f64,
    /// Index `k` of the next sample, at `start_time + k * sample_period`.
    pub next_sample: u64,
    /// The model.
    pub model: M,
}

impl<M: Model> FmuState<M> {
    /// A freshly instantiated FMU with the model at `start`.
    pub fn new(start: M) -> Self {
        FmuState {
            phase: FmiState::Instantiated,
            start_time: 0.0,
            time: 0.0,
            next_sample: 0,
            model: start,
        }
    }
}

/// An opaque FMU state handed out by fmi2GetFMUstate.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot<M>(pub FmuState<M>);

/// Addresses of the FMU states an instance handed out and has not freed: a state pointer
/// is only used after it is found here.
#[derive(Debug, Default)]
pub struct SnapshotRegistry {
    addresses: Vec<usize>,
}

impl SnapshotRegistry {
    /// Records that the FMU state at `address` belongs to this instance.
    pub fn register(&mut self, address: usize) {
        self.addresses.push(address);
    }

    /// Whether `address` is an FMU state this instance handed out and has not freed.
    pub fn owns(&self, address: usize) -> bool {
        self.addresses.contains(&address)
    }

    /// Forgets the FMU state at `address`; returns whether it was ours.
    pub fn unregister(&mut self, address: usize) -> bool {
        match self.addresses.iter().position(|&a| a == address) {
            Some(i) => {
                self.addresses.swap_remove(i);
                true
            }
            None => false,
        }
    }

    /// Every FMU state still registered (to free them with the instance).
    pub fn take_all(&mut self) -> Vec<usize> {
        std::mem::take(&mut self.addresses)
    }
}
