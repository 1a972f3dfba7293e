"""Where a parameter is refused: a value that is invalid on its own is refused by fmi2Set*
(status fmi2Error, a message naming the parameter and its allowed range, the value
unchanged), whatever the state the setter is legal in; only combinations (u_min < u_max,
the model, the horizon's prediction gain, observability) wait for
fmi2ExitInitializationMode (test_pfc_parameters.py). Every range is also stated in the
variable's description in modelDescription.xml and in the README's variable table."""

import math
import pathlib

import pytest

from pfc_testing.fmi import Slave, assert_refused, start_value

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"

# (parameter, the allowed range as messages state it, values refused on their own, values
# at the edges of the range that are accepted)
RANGES = [
    ("alpha", "0 < alpha <= 1", [0.0, -0.1, 1.5, 1.0 + 1e-15], [1e-9, 1.0]),
    ("coincidence_horizon", "0 (automatic) or 1 <= n1 <= 1000", [-1, 1001, 100000], [0, 1, 1000]),
    ("observer", "1 (full order) or 2 (reduced order)", [0, 3, -1], [1, 2]),
    ("observer_pole", "0 <= observer_pole < 1", [-0.1, 1.0, 2.0], [0.0, 0.999]),
    ("sample_period", "sample_period > 0 s", [0.0, -0.01], [1e-6, 1.0]),
]
# Parameters whose own range is "any finite number" (their combinations are checked at exit).
FINITE_ONLY = [
    ("u_min", "finite u_min < u_max"),
    ("u_max", "finite u_min < u_max"),
    ("a[1]", "a finite number (0 for an unused coefficient)"),
    ("b[8]", "a finite number (0 for an unused coefficient)"),
]


def _setter(pfc, s, name):
    v = pfc.var(name)
    if v.type == "Real":
        return "fmi2SetReal", s.s.setReal
    return "fmi2SetInteger", s.s.setInteger


def _enter_init(s):
    s.s.setupExperiment(startTime=0.0)
    s.s.enterInitializationMode()


def _assert_refused_naming_the_range(s, function, setter, vr, value, name, allowed):
    errors = assert_refused(s, function, setter, [vr], [value])
    assert any(name in m.message and allowed in m.message for m in errors), (
        f"{name} = {value}: the message does not name the parameter and the range "
        f"{allowed!r}:\n{s.log_text()}"
    )


@pytest.mark.parametrize("name,allowed,bad,good", RANGES, ids=[r[0] for r in RANGES])
def test_value_invalid_on_its_own_is_refused_in_initialization_mode(pfc, name, allowed, bad, good):
    with Slave(pfc) as s:
        _enter_init(s)
        function, setter = _setter(pfc, s, name)
        vr = pfc.vr(name)
        for value in bad:
            before = s.get(pfc.var(name))
            _assert_refused_naming_the_range(s, function, setter, vr, value, name, allowed)
            assert s.get(pfc.var(name)) == before, f"{name} = {value} changed the value"
        for value in good:
            s.clear_log()
            setter([vr], [value])
            assert s.get(pfc.var(name)) == value
            assert not s.errors(), s.log_text()


@pytest.mark.parametrize("name,allowed,bad,good", RANGES, ids=[r[0] for r in RANGES])
def test_value_invalid_on_its_own_is_refused_before_initialization_mode(pfc, name, allowed, bad,
                                                                         good):
    """Instantiated (getting is illegal there): the value is still the start value once the
    instance is in initialization mode."""
    with Slave(pfc) as s:
        function, setter = _setter(pfc, s, name)
        for value in bad:
            _assert_refused_naming_the_range(s, function, setter, pfc.vr(name), value, name,
                                             allowed)
        _enter_init(s)
        assert s.get(pfc.var(name)) == start_value(pfc.var(name))


def test_refused_value_leaves_a_configuration_that_initializes(pfc):
    """A refused value changes nothing: exit succeeds with the previous values."""
    with Slave(pfc) as s:
        _enter_init(s)
        for name, _, bad, _ in RANGES:
            function, setter = _setter(pfc, s, name)
            for value in bad:
                assert_refused(s, function, setter, [pfc.vr(name)], [value])
        s.s.exitInitializationMode()
        assert s.real("alpha") == 0.9
        assert s.integer("coincidence_horizon_used") == 8


def test_tunable_alpha_out_of_range_is_refused_by_the_setter_after_initialization(pfc):
    with Slave(pfc) as s:
        s.init()
        for value in (0.0, 1.5):
            errors = assert_refused(s, "fmi2SetReal", s.s.setReal, [pfc.vr("alpha")], [value])
            assert any("0 < alpha <= 1" in m.message for m in errors), s.log_text()
            assert s.real("alpha") == 0.9


@pytest.mark.parametrize("name,allowed", FINITE_ONLY, ids=[f[0] for f in FINITE_ONLY])
def test_finite_only_parameters_accept_any_finite_value_at_the_setter(pfc, name, allowed):
    with Slave(pfc) as s:
        _enter_init(s)
        for value in (-1e300, 1e300):
            s.s.setReal([pfc.vr(name)], [value])
            assert s.real(name) == value
        for value in (math.nan, math.inf):
            assert_refused(s, "fmi2SetReal", s.s.setReal, [pfc.vr(name)], [value])


@pytest.mark.parametrize("name,allowed", [(r[0], r[1]) for r in RANGES] + FINITE_ONLY,
                         ids=[r[0] for r in RANGES] + [f[0] for f in FINITE_ONLY])
def test_every_enforced_range_is_documented(pfc, name, allowed):
    description = pfc.var(name).description or ""
    assert allowed in description, f"{name}: description {description!r} omits {allowed!r}"
    base = name.split("[")[0]
    rows = [line for line in README.read_text().splitlines()
            if line.startswith("| `") and (f"`{name}`" in line or f"`{base}[1]`" in line)]
    assert rows, f"README.md has no variable-table row for {name}"
    assert any(allowed in row for row in rows), f"README.md's row of {name} omits {allowed!r}"
