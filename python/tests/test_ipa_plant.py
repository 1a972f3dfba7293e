"""The plant FMU PneumaticIPA with fmpy: it is the ARX model when its effects are off, it
samples the same at a communication step finer than its sample period, its realistic preset
shows the pattern of the paper's Table 2 with the controller FMU, and its parameters are
checked."""

import pathlib
import sys

import pytest
from fmpy.fmi1 import FMICallException

from pfc_testing import paper
from pfc_testing.fmus import ipa_fmu, pfc_fmu, require
from pfc_testing.plant import ArxPlant

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples"))
from cosim import Fmu, closed_loop  # noqa: E402

PFC, IPA = pfc_fmu(), ipa_fmu()


@pytest.fixture
def paths():
    require(PFC)
    require(IPA)
    return PFC.path, IPA.path


def test_plant_without_effects_is_the_arx_model(paths):
    plant = Fmu(paths[1])
    reference = ArxPlant()
    for k in range(500):
        u = 150.0 * ((k // 40) % 2) - 40.0
        assert plant.get("position") == pytest.approx(reference.output(), abs=1e-12), f"sample {k}"
        plant.set("u", u)
        plant.slave.doStep(k * 0.01, 0.01)
        reference.advance(u)
    plant.close()


def test_a_1ms_plant_step_gives_the_samples_of_a_10ms_step(paths):
    coarse = closed_loop(*paths, controller={"alpha": 0.95}, duration=5.0, step=0.01)
    fine = closed_loop(*paths, controller={"alpha": 0.95}, duration=5.0, step=0.001)
    assert len(fine["position"]) == 10 * (len(coarse["position"]) - 1) + 1
    for k, (y, u) in enumerate(zip(coarse["position"], coarse["u"])):
        assert fine["position"][10 * k] == y, f"position at sample {k}"
        assert fine["u"][10 * k] == u, f"u at sample {k}"
    # Between samples the plant holds its output.
    assert all(fine["position"][10 * k + j] == coarse["position"][k] for k in range(50) for j in range(10))


def sse_at_end(run):
    return 100.0 - run["position"][-1]


def test_realistic_preset_shows_the_table2_pattern(paths):
    alphas = [row[0] for row in paper.TABLE2]
    sse = {obs: [sse_at_end(closed_loop(*paths, controller={"alpha": a, "observer": code},
                                        plant={"preset": 2}))
                 for a in alphas]
           for obs, code in (("reduced", 2), ("full", 1))}
    for obs in sse:
        assert all(x > 0 for x in sse[obs]), f"{obs}: the preset must leave an offset: {sse[obs]}"
        assert sse[obs] == sorted(sse[obs]) and len(set(sse[obs])) == len(alphas), \
            f"{obs}: Sse does not grow with alpha: {sse[obs]}"
    for a, r, f in zip(alphas, sse["reduced"], sse["full"]):
        assert r < f, f"alpha {a}: reduced-order Sse {r} is not below full-order {f}"


def test_hysteresis_is_a_play_on_u(paths):
    # Half-width 5: a command of 4 never reaches the valve; 60 acts as 55 (the valve lags the
    # command by the half-width), exactly like the ARX model driven with 55.
    plant = Fmu(paths[1], {"hysteresis": 5.0})
    reference = ArxPlant()
    for k in range(400):
        u, effective = (4.0, 0.0) if k < 100 else (60.0, 55.0)
        assert plant.get("position") == pytest.approx(reference.output(), abs=1e-12), f"sample {k}"
        plant.set("u", u)
        plant.slave.doStep(k * 0.01, 0.01)
        reference.advance(effective)
    assert plant.get("position") > 10.0
    plant.close()


def test_offset_free_controller_removes_the_realistic_offset(paths):
    for code in (1, 2):
        run = closed_loop(*paths, controller={"alpha": 0.95, "observer": code, "offset_free": True},
                          plant={"preset": 2})
        tail = run["position"][-100:]
        assert abs(100.0 - sum(tail) / len(tail)) <= 0.05


def refusing_function(path, parameters):
    """Instantiates the plant with `parameters` (as examples/cosim.Fmu does); returns the
    name of the FMI function that refused, or None when every call succeeded."""
    try:
        Fmu(path, parameters).close()
    except FMICallException as e:
        return e.function
    return None


@pytest.mark.parametrize("name,value,accepted", [("dead_band", -1.0, 0.0), ("stroke", -5.0, 150.0),
                                                 ("quantization", -0.01, 0.01),
                                                 ("hysteresis", -2.0, 2.0)])
def test_negative_effect_parameters_are_refused_at_initialization(paths, name, value, accepted):
    """The setter takes the value (it is checked with the others when initialisation
    ends); fmi2ExitInitializationMode refuses it, and accepts a valid value."""
    assert refusing_function(paths[1], {name: value}) == "fmi2ExitInitializationMode"
    assert refusing_function(paths[1], {name: accepted}) is None


def test_realistic_preset_refuses_effect_parameters_set_beside_it(paths):
    assert refusing_function(paths[1], {"preset": 2, "dead_band": 5.0}) == "fmi2ExitInitializationMode"
    assert refusing_function(paths[1], {"preset": 2}) is None
    assert refusing_function(paths[1], {"preset": 1, "dead_band": 5.0}) is None  # custom takes them


@pytest.mark.parametrize("name,value,accepted", [("delay_samples", 65, 64), ("delay_samples", -1, 0),
                                                 ("preset", 3, 2)])
def test_out_of_range_integer_parameters_are_refused_when_set(paths, name, value, accepted):
    assert refusing_function(paths[1], {name: value}) == "fmi2SetInteger"
    assert refusing_function(paths[1], {name: accepted}) is None
