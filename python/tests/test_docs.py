"""Every code block of README.md and of the FMU's documentation page runs as written, and
every printed excerpt is what its command prints today (conventions: pfc_testing/docs.py).

The Python blocks run through this interpreter (the project's venv) from the repository
root; the C program is compiled and run with the README's own shell commands; the console
sessions (`$ pfc …`) run in a scratch directory with an installed `pfc` on PATH."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys
import zipfile

import fmpy
import pytest

from pfc_testing.docs import (
    code_with_output,
    command_excerpts,
    console_steps,
    excerpt_mismatch,
    fenced_blocks,
    file_excerpts,
    html_pre_blocks,
)
from pfc_testing.fmus import REPO_ROOT, ipa_fmu_path, pfc_fmu_path

README = REPO_ROOT / "README.md"
BLOCKS = fenced_blocks(README.read_text(encoding="utf-8"))
RELEASE = REPO_ROOT / "target" / "release"


def _run(cmd, cwd, timeout=600, env=None, shell=False):
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout,
                          env=env, shell=shell)


def _run_merged(cmd, cwd, env):
    """A shell command with stderr merged into stdout in the order they were written, as a
    terminal shows them."""
    return subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=600, env=env, shell=True)


def _python(code: str, cwd: pathlib.Path):
    return _run([sys.executable, "-c", code], cwd)


def test_readme_has_the_blocks_this_module_runs():
    langs = [b.lang for b in BLOCKS]
    assert langs.count("python") >= 2 and "console" in langs, langs
    assert len(code_with_output(BLOCKS, "c")) == 1, "one C program to build and run"
    assert command_excerpts(BLOCKS), "no `<!-- output of: COMMAND -->` excerpt in README.md"


@pytest.mark.parametrize("block,output", code_with_output(BLOCKS, "python"),
                         ids=lambda x: x.id if x is not None else "no-output")
def test_readme_python_block_runs(block, output):
    res = _python(block.text, REPO_ROOT)
    assert res.returncode == 0, f"README.md line {block.line}:\n{res.stderr}"
    if output is not None:
        assert res.stdout == output.text, f"README.md line {output.line}: printed {res.stdout!r}"


def test_readme_c_program_builds_with_its_commands_and_runs(tmp_path):
    """The C block, saved as app.c, built and run by the sh block that names app.c: cargo
    lines run in the repository root, the rest beside app.c (with include/ and target/ of
    the repository reachable under the same relative paths)."""
    (c_block, _), = code_with_output(BLOCKS, "c")
    sh = [b for b in BLOCKS if b.lang == "sh" and "app.c" in b.text]
    assert len(sh) == 1, "one sh block builds app.c"
    (tmp_path / "app.c").write_text(c_block.text)
    (tmp_path / "include").symlink_to(REPO_ROOT / "include")
    (tmp_path / "target").symlink_to(REPO_ROOT / "target")
    command = ""
    outputs = []
    for line in sh[0].text.splitlines():
        if line.strip().startswith("#") or not line.strip():
            continue
        command += line.removesuffix("\\") + " "
        if line.endswith("\\"):
            continue
        cwd = REPO_ROOT if command.startswith("cargo ") else tmp_path
        res = _run(command, cwd, shell=True)
        assert res.returncode == 0, f"`{command}` failed:\n{res.stdout}{res.stderr}"
        outputs.append(res.stdout)
        command = ""
    runs = [o for o in outputs if o.startswith("position")]
    assert runs == ["position after 20 s: 100.000 mm\n"] * 2, outputs


@pytest.mark.parametrize("path,excerpt", file_excerpts(BLOCKS), ids=lambda x: str(x)[:40])
def test_readme_file_excerpt_stands_in_its_file(path, excerpt):
    text = (REPO_ROOT / path).read_text(encoding="utf-8")
    lines = excerpt.text.splitlines()
    problem = excerpt_mismatch(lines, text)
    assert problem is None, f"README.md line {excerpt.line}, excerpt of {path}: {problem}"


@pytest.mark.parametrize("command,excerpt", command_excerpts(BLOCKS),
                         ids=lambda x: x if isinstance(x, str) else x.id)
def test_readme_excerpt_is_what_its_command_prints(command, excerpt):
    env = dict(os.environ, PATH=f"{pathlib.Path(sys.executable).parent}:{os.environ['PATH']}")
    res = _run_merged(command, REPO_ROOT, env)
    assert res.returncode == 0, f"`{command}` failed:\n{res.stdout}"
    problem = excerpt_mismatch(excerpt.text.splitlines(), res.stdout)
    assert problem is None, f"README.md line {excerpt.line}, `{command}`: {problem}"


def test_readme_console_sessions_print_their_excerpts(tmp_path):
    """All `console` blocks, in order, in one scratch directory (so `pfc identify` reads the
    log `pfc prbs` wrote), with the installed `pfc` (PFC_INSTALLED, as `make python-test`
    sets it) or else the release build first on PATH; `make` runs in the repository root."""
    installed = os.environ.get("PFC_INSTALLED")
    bin_dir = pathlib.Path(installed) / "bin" if installed else RELEASE
    assert (bin_dir / "pfc").exists(), f"no pfc in {bin_dir}: run `make install` or `make fmu`"
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}")
    for block in (b for b in BLOCKS if b.lang == "console"):
        for command, expected in console_steps(block):
            cwd = REPO_ROOT if command.startswith("make ") else tmp_path
            res = _run_merged(command, cwd, env)
            assert res.returncode == 0, f"`{command}` failed:\n{res.stdout}"
            problem = excerpt_mismatch(expected, res.stdout)
            assert problem is None, f"README.md line {block.line}, `{command}`: {problem}"


@pytest.mark.parametrize("fmu_path", [pfc_fmu_path(), ipa_fmu_path()], ids=lambda p: p.stem)
def test_fmu_documentation_code_runs(fmu_path, tmp_path):
    """The Python of documentation/index.html inside the FMU runs beside a copy of the FMU
    named as the page names it."""
    with zipfile.ZipFile(fmu_path) as z:
        page = z.read("documentation/index.html").decode("utf-8")
    snippets = [p for p in html_pre_blocks(page) if "import" in p]
    assert snippets, f"{fmu_path.name}'s documentation shows how to use it from fmpy"
    shutil.copy(fmu_path, tmp_path / fmu_path.name)
    for code in snippets:
        res = _python(code, tmp_path)
        assert res.returncode == 0, f"{fmu_path.name} documentation:\n{code}\n{res.stderr}"


@pytest.mark.parametrize("fmu_path", [pfc_fmu_path(), ipa_fmu_path()], ids=lambda p: p.stem)
def test_fmpy_default_communication_step_is_the_sample_period(fmu_path):
    """fmpy's simulate_fmu doubles DefaultExperiment's stepSize until a run has at most
    1000 steps; the default experiment is chosen so that it keeps the sample period."""
    md = fmpy.read_model_description(str(fmu_path))
    de = md.defaultExperiment
    step = float(de.stepSize)
    while (float(de.stopTime) - float(de.startTime)) / step > 1000:
        step *= 2
    period = next(float(v.start) for v in md.modelVariables if v.name == "sample_period")
    assert step == period
