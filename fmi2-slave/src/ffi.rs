//! The FMU's own handles: an `fmi2Component` is a boxed [`Instance`], an `fmi2FMUstate` a
//! boxed [`Snapshot`] registered with its instance, and `with_instance` runs a call on an
//! instance inside the panic boundary. The generic pointer conversions are in
//! [`crate::boundary`], the master's callbacks in [`crate::callback`].
#![allow(unsafe_code)]

use crate::fmu_state::Snapshot;
use crate::instance::Instance;
use crate::serialize::fnv1a;
use crate::{Model, Status, VariableTable};
use fmi::fmi2::binding as fmi2;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What an `fmi2Component` points to.
struct Component<M: Model> {
    magic: u64,
    instance: Instance<M>,
}

impl<M: Model> Component<M> {
    /// Marks a live instance of this model: a hash of its model identifier, checked before a
    /// component pointer is used, so a stale pointer or one of another FMU's instance is
    /// usually caught (a NULL one always is).
    const MAGIC: u64 = fnv1a(<M::Table as VariableTable>::MODEL_IDENTIFIER.as_bytes());
}

/// Moves `instance` to the heap and returns it as an `fmi2Component`.
pub fn into_component<M: Model>(instance: Instance<M>) -> fmi2::fmi2Component {
    Box::into_raw(Box::new(Component {
        magic: Component::<M>::MAGIC,
        instance,
    }))
    .cast()
}

/// Frees a component made by [`into_component`] and every FMU state it still owns.
pub fn free_component<M: Model>(c: fmi2::fmi2Component) {
    let Some(component) = component_mut::<M>(c) else {
        return;
    };
    for address in component.instance.snapshots_mut().take_all() {
        // SAFETY: registered addresses come from `Box::into_raw` in `into_snapshot` and are
        // removed from the registry when freed, so each is freed exactly once.
        drop(unsafe { Box::from_raw(address as *mut Snapshot<M>) });
    }
    component.magic = 0;
    // SAFETY: `c` came from `Box::into_raw` in `into_component` (checked by the magic).
    drop(unsafe { Box::from_raw(c.cast::<Component<M>>()) });
}

fn component_mut<'a, M: Model>(c: fmi2::fmi2Component) -> Option<&'a mut Component<M>> {
    let ptr = c.cast::<Component<M>>();
    if !crate::boundary::usable(ptr) {
        return None;
    }
    // SAFETY: a non-NULL component pointer is one we handed out (FMI forbids anything
    // else); the magic guards against most stale pointers.
    let component = unsafe { &mut *ptr };
    (component.magic == Component::<M>::MAGIC).then_some(component)
}

/// The instance behind `c`, or `None` for NULL or a pointer that is not a live instance.
pub fn instance_mut<'a, M: Model>(c: fmi2::fmi2Component) -> Option<&'a mut Instance<M>> {
    component_mut(c).map(|comp| &mut comp.instance)
}

/// Runs `f` on the instance behind `c` inside the panic boundary: NULL gives fmi2Error, a
/// panic gives fmi2Fatal and leaves the instance in the fatal state.
#[inline(always)]
pub fn with_instance<M: Model>(
    c: fmi2::fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi2::fmi2Status {
    let Some(instance) = instance_mut::<M>(c) else {
        return Status::Error.to_fmi2();
    };
    match catch_unwind(AssertUnwindSafe(|| {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip(function);
        f(instance)
    })) {
        Ok(status) => status.to_fmi2(),
        Err(_) => fatal::<M>(c, function),
    }
}

/// The fast path of a call, inside the same panic boundary as [`with_instance`]: `f` runs
/// on the instance behind `c` and returns `None` when the call must take its full path
/// (through [`with_instance`]), which then does everything again; `None` also for NULL or
/// a pointer that is not a live instance, for the full path to refuse. A panic gives
/// fmi2Fatal and leaves the instance in the fatal state, as in [`with_instance`].
///
/// With `f` inlined and free of calls that can unwind, the boundary costs nothing (no
/// landing pad on the way through); the full path is called after it, outside it.
#[inline(always)]
pub fn try_with_instance<M: Model>(
    c: fmi2::fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> Option<Status>,
) -> Option<fmi2::fmi2Status> {
    let instance = instance_mut::<M>(c)?;
    match catch_unwind(AssertUnwindSafe(|| {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip(function);
        f(instance)
    })) {
        Ok(status) => status.map(Status::to_fmi2),
        Err(_) => Some(fatal::<M>(c, function)),
    }
}

/// [`try_with_instance`] for a fast path that takes two C arrays of `n` elements, `a` and
/// `b` (writable): the pointers of the instance and of both arrays are tested together
/// ([`crate::boundary::slices_mut_with`]), then the instance's marker; `f` gets the arrays
/// as slices. `None` also when any pointer is NULL or misaligned, for the full path to
/// decide.
#[inline(always)]
pub fn try_with_instance_and_slices<M: Model, A, B>(
    c: fmi2::fmi2Component,
    a: *const A,
    b: *mut B,
    n: usize,
    function: &str,
    f: impl FnOnce(&mut Instance<M>, &[A], &mut [B]) -> Option<Status>,
) -> Option<fmi2::fmi2Status> {
    let ptr = c.cast::<Component<M>>();
    let (a, b) = crate::boundary::slices_mut_with(ptr, a, b, n)?;
    // SAFETY: `ptr` is non-NULL and aligned (tested with the arrays); a non-NULL component
    // pointer is one we handed out (FMI forbids anything else), and the magic guards
    // against most stale pointers, as in `component_mut`.
    let component = unsafe { &mut *ptr };
    if component.magic != Component::<M>::MAGIC {
        return None;
    }
    let instance = &mut component.instance;
    match catch_unwind(AssertUnwindSafe(|| {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip(function);
        f(instance, a, b)
    })) {
        Ok(status) => status.map(Status::to_fmi2),
        Err(_) => Some(fatal::<M>(c, function)),
    }
}

/// After a panic in a call of `function` on `c`: the instance, if still recognisable, is
/// marked fatal; fmi2Fatal.
#[cold]
#[inline(never)]
fn fatal<M: Model>(c: fmi2::fmi2Component, function: &str) -> fmi2::fmi2Status {
    if let Some(instance) = instance_mut::<M>(c) {
        instance.set_fatal(function);
    }
    Status::Fatal.to_fmi2()
}

/// Moves a snapshot to the heap, registers it with `instance` and returns it as an
/// `fmi2FMUstate`.
pub(crate) fn into_snapshot<M: Model>(
    instance: &mut Instance<M>,
    snapshot: Snapshot<M>,
) -> fmi2::fmi2FMUstate {
    let ptr = Box::into_raw(Box::new(snapshot));
    instance.snapshots_mut().register(ptr as usize);
    ptr.cast()
}

/// The snapshot behind `state`, only if `instance` handed it out and has not freed it.
pub(crate) fn snapshot_mut<'a, M: Model>(
    instance: &Instance<M>,
    state: fmi2::fmi2FMUstate,
) -> Option<&'a mut Snapshot<M>> {
    let address = state as usize;
    if state.is_null() || !instance.snapshots().owns(address) {
        return None;
    }
    // SAFETY: registered addresses point to live boxed snapshots of this instance.
    Some(unsafe { &mut *(state.cast::<Snapshot<M>>()) })
}

/// Frees a snapshot of `instance`; false if it is not one of its live snapshots.
pub(crate) fn free_snapshot<M: Model>(
    instance: &mut Instance<M>,
    state: fmi2::fmi2FMUstate,
) -> bool {
    if state.is_null() || !instance.snapshots_mut().unregister(state as usize) {
        return false;
    }
    // SAFETY: the address was registered, so it came from `into_snapshot`; it was just
    // removed from the registry, so it is freed once.
    drop(unsafe { Box::from_raw(state.cast::<Snapshot<M>>()) });
    true
}
