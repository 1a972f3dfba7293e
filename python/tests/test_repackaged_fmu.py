"""`pfc fmu` re-packages the controller with other start values: the FMU validates, keeps the
GUID, and instantiates with the new parameters (read by the binary from
resources/start_values.txt), behaving exactly like the base FMU with those parameters set."""

import pathlib
import subprocess
import sys

import fmpy
from fmpy.validation import validate_fmu

from pfc_testing.fmus import ipa_fmu, pfc_fmu, require
from pfc_testing.repackage import PARAMS

ROOT = pathlib.Path(__file__).resolve().parents[2]


sys.path.insert(0, str(ROOT / "examples"))
from cosim import Fmu, closed_loop  # noqa: E402


def test_repackaged_fmu_starts_with_the_given_parameters(tmp_path):
    require(pfc_fmu())
    require(ipa_fmu())
    params = tmp_path / "params.toml"
    params.write_text(PARAMS)
    out = tmp_path / "Mine.fmu"
    done = subprocess.run(
        ["cargo", "run", "-q", "-p", "pfc-cli", "--", "fmu", "--params", str(params), "-o", str(out),
         "--base", str(pfc_fmu().path)],
        cwd=ROOT, capture_output=True, text=True, timeout=600,
    )
    assert done.returncode == 0, done.stderr
    assert validate_fmu(str(out)) == []
    assert fmpy.read_model_description(str(out)).guid == fmpy.read_model_description(str(pfc_fmu().path)).guid

    mine = Fmu(out)
    expected = {"alpha": 0.95, "coincidence_horizon": 5, "observer": 1, "observer_pole": 0.25,
                "u_min": -250.0, "u_max": 300.0, "offset_free": True}
    for name, value in expected.items():
        assert mine.get(name) == value, name
    mine.close()

    a = closed_loop(out, ipa_fmu().path, controller={}, plant={"preset": 2}, duration=5.0)
    b = closed_loop(pfc_fmu().path, ipa_fmu().path, controller=expected, plant={"preset": 2}, duration=5.0)
    assert a["u"] == b["u"] and a["position"] == b["position"]
