"""ModelStructure/Outputs tells a master which inputs each output depends on at the current
communication point (direct feedthrough). A master that orders FMUs or detects algebraic
loops relies on it, so it must be true: an output with an empty dependency list must not
move when the inputs are set without a step, and one that lists inputs (or has no list,
which the standard reads as "every input") must move. Runs for every FMU of the suite."""

from __future__ import annotations

import pytest

from pfc_testing.fmi import Slave


def _inputs(fmu):
    return [v for v in fmu.variables if v.causality == "input"]


def _outputs(fmu):
    return [u.variable for u in fmu.md.outputs]


def _declared(fmu) -> dict[str, list[str] | None]:
    """Output name -> the input names it depends on (None: no list, i.e. every input)."""
    inputs = {v.name for v in _inputs(fmu)}
    return {
        u.variable.name: None if u.dependencies is None
        else [d.name for d in u.dependencies if d.name in inputs]
        for u in fmu.md.outputs
    }


def test_every_output_is_in_model_structure(fmu):
    causal = sorted(v.name for v in fmu.variables if v.causality == "output")
    assert sorted(v.name for v in _outputs(fmu)) == causal


def test_every_output_declares_its_dependencies(fmu):
    """An output without a dependencies attribute claims feedthrough from every input; none
    of these FMUs has feedthrough, so each output must say so with an explicit list."""
    missing = [name for name, deps in _declared(fmu).items() if deps is None]
    assert not missing, f"outputs without a dependencies attribute: {missing}"


@pytest.mark.parametrize("steps_before", [0, 150])
def test_setting_inputs_moves_exactly_the_outputs_that_depend_on_them(fmu, steps_before):
    """After `steps_before` steps of a non-trivial run, each input is set to a new value
    without a step; every output is read before and after. Outputs whose list names the
    input must change, the others must keep their exact bits."""
    declared = _declared(fmu)
    h = fmu.step_size
    with Slave(fmu, "dependencies") as s:
        s.init()
        for k in range(steps_before):
            for v in _inputs(fmu):
                s.put(v, 100.0 if v.type == "Real" else 1)
            s.s.doStep(k * h, h)
        if steps_before:
            # Guard against a vacuous check: the run has moved the outputs off their start.
            assert any(s.get(v) != 0.0 for v in _outputs(fmu)), "outputs never moved"
        for inp in _inputs(fmu):
            before = [s.get(v) for v in _outputs(fmu)]
            s.put(inp, -37.5 if inp.type == "Real" else 2)
            after = [s.get(v) for v in _outputs(fmu)]
            for v, b, a in zip(_outputs(fmu), before, after):
                deps = declared[v.name]
                if deps is not None and inp.name not in deps:
                    assert repr(a) == repr(b), (
                        f"{v.name} changed from {b!r} to {a!r} when {inp.name} was set, "
                        f"but its dependencies do not list {inp.name}")
                else:
                    assert a != b, f"{v.name} is declared to depend on {inp.name} but did not move"
