"""FMU state in the closed loop (the plant's Python state is copied alongside), and the
FMU's defences against states that are not its own."""

import copy
import ctypes

import fmpy.fmi2 as fmi2

from pfc_testing.fmi import Slave, assert_refused, call_status, same_bits
from pfc_testing.loop import OUTPUTS, closed_loop
from pfc_testing.plant import ArxPlant

N, M = 80, 300  # N samples into the transient, then M more


def run_pair(pfc):
    s = Slave(pfc, name="first")
    s.init(reals={"alpha": 0.95}, integers={"observer": 1})
    plant = ArxPlant()
    closed_loop(s, N, plant=plant)
    return s, plant


def test_set_fmu_state_replays_the_closed_loop_bit_identically(pfc):
    s, plant = run_pair(pfc)
    with s:
        state = s.s.getFMUstate()
        saved_plant = copy.deepcopy(plant)
        _, a = closed_loop(s, M, plant=plant, first=N, outputs=OUTPUTS)
        assert len(set(a["u"])) > 10
        s.s.setFMUstate(state)
        _, b = closed_loop(s, M, plant=copy.deepcopy(saved_plant), first=N, outputs=OUTPUTS)
        for n in OUTPUTS:
            assert same_bits(a[n], b[n]), n
        s.s.freeFMUstate(state)


def test_serialized_state_restores_in_this_and_a_second_instance(pfc):
    s, plant = run_pair(pfc)
    with s:
        at_capture = s.reals(OUTPUTS)
        assert at_capture[0] != 0.0
        data = s.s.serializeFMUstate(s.s.getFMUstate())
        saved_plant = copy.deepcopy(plant)
        _, a = closed_loop(s, M, plant=plant, first=N, outputs=OUTPUTS)
        s.s.setFMUstate(s.s.deSerializeFMUstate(data))
        _, b = closed_loop(s, M, plant=copy.deepcopy(saved_plant), first=N, outputs=OUTPUTS)
        assert same_bits(a["u"], b["u"])
    with Slave(pfc, name="second") as t:  # default parameters until the state is set
        t.s.setFMUstate(t.s.deSerializeFMUstate(data))
        assert t.real("alpha") == 0.95 and t.integer("observer") == 1
        assert same_bits(t.reals(OUTPUTS), at_capture), "outputs right after restoring"
        _, c = closed_loop(t, M, plant=copy.deepcopy(saved_plant), first=N, outputs=OUTPUTS)
        for n in OUTPUTS:
            assert same_bits(a[n], c[n]), n


def test_state_with_alpha_retuned_at_run_time_restores_that_alpha(pfc):
    with Slave(pfc) as s:
        s.init()
        plant = ArxPlant()
        closed_loop(s, 30, plant=plant)
        s.set(reals={"alpha": 0.98, "u_max": 250.0})
        data = s.s.serializeFMUstate(s.s.getFMUstate())
        saved = copy.deepcopy(plant)
        _, a = closed_loop(s, M, plant=plant, first=30)
    with Slave(pfc) as t:
        t.init()  # alpha 0.9 here
        t.s.setFMUstate(t.s.deSerializeFMUstate(data))
        assert t.reals(["alpha", "u_max"]) == [0.98, 250.0]
        _, b = closed_loop(t, M, plant=saved, first=30)
    assert same_bits(a["u"], b["u"])


def test_state_taken_in_initialization_mode_restores_that_mode(pfc):
    with Slave(pfc) as s:
        s.s.setupExperiment(startTime=0.0)
        s.s.enterInitializationMode()
        s.set(reals={"alpha": 0.96, "observer_pole": 0.25}, integers={"coincidence_horizon": 6})
        data = s.s.serializeFMUstate(s.s.getFMUstate())
        s.s.exitInitializationMode()
        _, a = closed_loop(s, 200)
    with Slave(pfc) as t:
        t.s.setFMUstate(t.s.deSerializeFMUstate(data))
        assert t.reals(["alpha", "observer_pole"]) == [0.96, 0.25]  # getting is legal: init mode
        assert t.integer("coincidence_horizon_used") == 6
        assert_refused(t, "fmi2DoStep", t.s.doStep, 0.0, 0.01)
        t.s.exitInitializationMode()
        _, b = closed_loop(t, 200)
    assert same_bits(a["u"], b["u"])


def test_deserialize_into_an_existing_state_reuses_it(pfc):
    s, plant = run_pair(pfc)
    with s:
        data = s.s.serializeFMUstate(s.s.getFMUstate())
        saved = copy.deepcopy(plant)
        _, a = closed_loop(s, M, plant=plant, first=N)
        other = s.s.getFMUstate()  # now at N + M
        address = other.value
        s.s.deSerializeFMUstate(data, state=other)
        assert other.value == address
        s.s.setFMUstate(other)
        _, b = closed_loop(s, M, plant=saved, first=N)
        assert same_bits(a["u"], b["u"])


def test_freed_state_and_foreign_state_are_refused(pfc):
    with Slave(pfc, name="a") as a, Slave(pfc, name="b") as b:
        a.init()
        b.init()
        st = a.s.getFMUstate()
        stale = fmi2.fmi2FMUstate(st.value)
        a.s.freeFMUstate(st)
        assert not st.value
        assert_refused(a, "fmi2SetFMUstate", a.s.setFMUstate, stale)
        assert_refused(a, "fmi2SerializedFMUstateSize", a.s.serializeFMUstate, stale)  # fmpy asks the size first
        assert_refused(a, "fmi2FreeFMUstate", a.s.freeFMUstate, fmi2.fmi2FMUstate(stale.value))
        assert_refused(a, "fmi2SetFMUstate", a.s.setFMUstate, fmi2.fmi2FMUstate(None))
        foreign = b.s.getFMUstate()
        assert_refused(a, "fmi2SetFMUstate", a.s.setFMUstate, foreign)
        assert_refused(a, "fmi2FreeFMUstate", a.s.freeFMUstate, fmi2.fmi2FMUstate(foreign.value))
        b.s.setFMUstate(foreign)  # still valid for its owner
        b.s.freeFMUstate(foreign)
        closed_loop(a, 5)


class _MallInfo2(ctypes.Structure):
    _fields_ = [(n, ctypes.c_size_t) for n in
                "arena ordblks smblks hblks hblkhd usmblks fsmblks uordblks fordblks keepcost".split()]


def _heap_in_use() -> int:
    """Bytes in use in the C heap of this process (glibc's mallinfo2), where the FMU's
    Rust code allocates its instances and FMU states."""
    libc = ctypes.CDLL(None)
    libc.mallinfo2.restype = _MallInfo2
    return libc.mallinfo2().uordblks


def test_states_still_held_are_freed_with_the_instance(pfc):
    """fmi2FreeInstance frees the states the master did not free: instantiating, taking 50
    states and freeing only the instance, 20 times over, leaves the C heap where it was,
    while the same states held with their instances (the positive control) take
    measurable memory. A leak of the states would show as the control's growth."""
    cycles, per_cycle = 20, 50

    def cycle(free):
        s = Slave(pfc, name="held_states")
        s.init()
        states = [s.s.getFMUstate() for _ in range(per_cycle)]
        assert len({st.value for st in states}) == per_cycle
        assert s.errors() == []
        if free:
            s.free()
            return None
        return s

    for _ in range(3):  # warm up the allocator and fmpy's caches
        cycle(free=True)
    before = _heap_in_use()
    for _ in range(cycles):
        cycle(free=True)
    freed_growth = _heap_in_use() - before

    before = _heap_in_use()
    held = [cycle(free=False) for _ in range(cycles)]
    held_growth = _heap_in_use() - before
    for s in held:
        s.free()
    state_bytes = held_growth / (cycles * per_cycle)
    assert state_bytes > 100, f"control: {held_growth} bytes for {cycles * per_cycle} states"
    assert freed_growth < 0.1 * held_growth, (
        f"the heap grew by {freed_growth} bytes over {cycles} freed instances "
        f"(a held state takes about {state_bytes:.0f} bytes)")


def test_every_single_byte_change_is_refused(pfc):
    """Layout-independent: whatever the byte (magic, versions, GUID, lengths, payload,
    checksum), changing it makes the bytes refused, and the instance is unchanged."""
    with Slave(pfc) as s:
        s.init()
        plant = ArxPlant()
        closed_loop(s, 30, plant=plant)
        data = s.s.serializeFMUstate(s.s.getFMUstate())
        before = s.reals(OUTPUTS)
        for i in range(len(data)):
            bad = data[:i] + bytes([(data[i] + 1) % 256]) + data[i + 1:]
            status = call_status(s.s.deSerializeFMUstate, bad)
            assert status == 3, f"byte {i} of {len(data)} changed: status {status}"
        assert len(s.errors()) == len(data)
        assert same_bits(s.reals(OUTPUTS), before)
