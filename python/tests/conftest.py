"""Shared fixtures. `fmu` is the FMU under test for the generic conformance module
(parametrized over pfc_testing.fmus.conformance_fmus()); `pfc` is the PneumaticPFC FMU for
the controller-specific modules.

A missing FMU file makes every test that needs it FAIL (not skip, not error) with a message
saying how to build it: the fixtures note the problem and the test's call phase fails."""

import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from pfc_testing.fmi import open_fmu  # noqa: E402
from pfc_testing.fmus import conformance_fmus, missing_message, pfc_fmu  # noqa: E402


def _open_or_note(request, fut):
    msg = missing_message(fut)
    if msg:
        request.node._missing_fmu = msg
        return None
    return open_fmu(fut.path)


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_call(item):
    msg = getattr(item, "_missing_fmu", None)
    if msg:
        pytest.fail(msg, pytrace=False)


@pytest.fixture(params=conformance_fmus(), ids=lambda f: f.id)
def fut(request):
    """The FmuUnderTest description (path, expected calculated values)."""
    return request.param


@pytest.fixture
def fmu(request, fut):
    """The opened (extracted, model description read) FMU under test."""
    return _open_or_note(request, fut)


@pytest.fixture
def fmu_path(request, fut):
    _open_or_note(request, fut)
    return fut.path


@pytest.fixture
def pfc(request):
    """The opened PneumaticPFC FMU."""
    return _open_or_note(request, pfc_fmu())
