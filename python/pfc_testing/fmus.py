"""Which FMUs the suite tests, and how to find them.

The generic conformance tests (python/tests/test_fmi_conformance.py) run once for every entry
of `conformance_fmus()`: both FMUs in their FMI 2.0 and their FMI 3.0 versions. To add an FMU (e.g. the plant `PneumaticIPA`), append
an `FmuUnderTest` to `_KNOWN` below, or list extra FMU files in the environment variable
`PFC_CONFORMANCE_EXTRA` (separated by the OS path separator) to try one without editing.
"""

from __future__ import annotations

import os
import pathlib
from dataclasses import dataclass, field

REPO_ROOT = pathlib.Path(__file__).resolve().parents[2]


@dataclass(frozen=True)
class FmuUnderTest:
    id: str
    path: pathlib.Path
    build_hint: str = "run `make fmu`"
    # Expected values, with the default parameters, of variables that have no start
    # attribute (calculated parameters with initial="calculated").
    calculated: dict = field(default_factory=dict)


def pfc_fmu_path() -> pathlib.Path:
    """PFC_FMU, or target/fmu/PneumaticPFC.fmu in the repository."""
    env = os.environ.get("PFC_FMU")
    return pathlib.Path(env) if env else REPO_ROOT / "target" / "fmu" / "PneumaticPFC.fmu"


def pfc_fmu() -> FmuUnderTest:
    return FmuUnderTest(
        id="PneumaticPFC",
        path=pfc_fmu_path(),
        build_hint="run `make fmu` (writes target/fmu/PneumaticPFC.fmu) or set PFC_FMU",
        calculated={"coincidence_horizon_used": 8},
    )


def ipa_fmu_path() -> pathlib.Path:
    """IPA_FMU, or target/fmu/PneumaticIPA.fmu in the repository."""
    env = os.environ.get("IPA_FMU")
    return pathlib.Path(env) if env else REPO_ROOT / "target" / "fmu" / "PneumaticIPA.fmu"


def ipa_fmu() -> FmuUnderTest:
    return FmuUnderTest(
        id="PneumaticIPA",
        path=ipa_fmu_path(),
        build_hint="run `make fmu` (writes target/fmu/PneumaticIPA.fmu) or set IPA_FMU",
    )


def fmi3_fmu_path(name: str) -> pathlib.Path:
    """PFC_FMU3 / IPA_FMU3, or target/fmu/fmi3/<name>.fmu in the repository."""
    env = os.environ.get("PFC_FMU3" if name == "PneumaticPFC" else "IPA_FMU3")
    return pathlib.Path(env) if env else REPO_ROOT / "target" / "fmu" / "fmi3" / f"{name}.fmu"


def fmi3_fmus() -> list[FmuUnderTest]:
    """The FMI 3.0 versions of both FMUs."""
    calculated = {"PneumaticPFC": {"coincidence_horizon_used": 8}, "PneumaticIPA": {}}
    return [FmuUnderTest(id=f"{name}-fmi3", path=fmi3_fmu_path(name),
                         build_hint=f"run `make fmu` (writes target/fmu/fmi3/{name}.fmu)",
                         # time (FMI 3's independent variable) is the start time then.
                         calculated={**calculated[name], "time": 0.0})
            for name in ("PneumaticPFC", "PneumaticIPA")]


def conformance_fmus() -> list[FmuUnderTest]:
    known = [pfc_fmu(), ipa_fmu(), *fmi3_fmus()]
    extra = os.environ.get("PFC_CONFORMANCE_EXTRA", "")
    for p in filter(None, extra.split(os.pathsep)):
        path = pathlib.Path(p)
        known.append(FmuUnderTest(path.stem, path, f"{path} is listed in PFC_CONFORMANCE_EXTRA"))
    return known


def missing_message(fut: FmuUnderTest) -> str | None:
    if fut.path.is_file():
        return None
    return f"FMU {fut.id} not found at {fut.path}: {fut.build_hint}"


def require(fut: FmuUnderTest):
    """The opened FMU, or a test failure saying how to build it."""
    import pytest

    from .fmi import open_fmu

    msg = missing_message(fut)
    if msg:
        pytest.fail(msg, pytrace=False)
    return open_fmu(fut.path)
