"""Trivial.fmu (crates/bench/trivial: y = u), built only from `fmi2::export!` and
`fmi2_package`, through fmpy: it validates, simulates to the analytic answer, and its packager
writes one binary per platform and refuses bad arguments without touching the output.

tools/build-fmu builds and packages it (fmu/Trivial.fmu)."""
import os
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
TRIVIAL = ROOT / "fmu" / "Trivial.fmu"
RELEASE = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "release"
PACKAGER = RELEASE / "package-trivial"
LIBRARY = RELEASE / "libtrivial.so"


@pytest.fixture(scope="module")
def trivial():
    for f in (TRIVIAL, PACKAGER, LIBRARY):
        if not f.exists():
            pytest.fail(f"{f} is missing: build it with tools/build-fmu")
    return str(TRIVIAL)


def package(*args):
    return subprocess.run([str(PACKAGER), *map(str, args)], capture_output=True, text=True, timeout=60)


def test_trivial_validates(trivial):
    assert validate_fmu(trivial) == []
    md = read_model_description(trivial)
    assert md.coSimulation.modelIdentifier == "Trivial"
    assert [(v.name, v.causality) for v in md.modelVariables] == [
        ("time", "independent"), ("u", "input"), ("y", "output")]
    with zipfile.ZipFile(trivial) as z:
        names = z.namelist()
    assert "binaries/linux64/Trivial.so" in names
    assert "documentation/index.html" in names


def test_trivial_output_follows_its_input(trivial):
    # The input is held over each communication step and y = u at its end, so the output at
    # t_k is the input applied at t_(k-1) (and at t_0 the initial input).
    h = 0.01
    t = np.arange(0.0, 1.0 + h / 2, h)
    signal = np.array(list(zip(t, np.sin(2 * np.pi * t))), dtype=[("time", float), ("u", float)])
    res = simulate_fmu(trivial, stop_time=1.0, step_size=h, output_interval=h, input=signal, output=["u", "y"])
    assert len(res) == len(t)
    np.testing.assert_allclose(res["time"], t, atol=1e-12)
    expected = np.interp(np.maximum(res["time"] - h, 0.0), t, signal["u"])
    np.testing.assert_allclose(res["y"], expected, atol=1e-9)
    assert np.ptp(res["y"]) > 1.9  # it did follow the sine


def test_packager_writes_one_binary_per_platform(trivial, tmp_path):
    # A second platform's library goes to its own folder, named by the target triple (a
    # copy of the Linux library stands in for a Windows build here: only the layout is checked).
    out = tmp_path / "Two.fmu"
    r = package("--lib", LIBRARY, "--binary", f"x86_64-pc-windows-gnu={LIBRARY}", "--out", out)
    assert r.returncode == 0, r.stderr
    assert "2 binaries" in r.stdout
    with zipfile.ZipFile(out) as z:
        names = z.namelist()
        assert z.read("binaries/win64/Trivial.dll") == LIBRARY.read_bytes()
    assert "binaries/linux64/Trivial.so" in names
    res = simulate_fmu(str(out), stop_time=0.1, step_size=0.01)
    assert res["time"][-1] == pytest.approx(0.1)


@pytest.mark.parametrize("args, message", [
    (["--binary", "aarch64-unknown-linux-gnu=lib.so"], "'aarch64-unknown-linux-gnu' has no FMI 2.0 platform folder"),
    (["--lib", "/nonexistent/libtrivial.so"], "cannot read the shared library /nonexistent/libtrivial.so"),
    (["--lib", LIBRARY, "--lib", LIBRARY], "two libraries for binaries/linux64"),
    (["--resources", "/nonexistent", "--lib", LIBRARY], "resources folder /nonexistent does not exist"),
    ([], "no shared library given"),
    (["--shiny"], "unknown argument '--shiny'"),
])
def test_packager_refuses_bad_arguments_and_keeps_the_old_fmu(trivial, tmp_path, args, message):
    out = tmp_path / "Old.fmu"
    out.write_bytes(b"the previous archive")
    r = package(*args, "--out", out)
    assert r.returncode == 2
    assert r.stderr.startswith("package-trivial: error: ") and message in r.stderr, r.stderr
    assert out.read_bytes() == b"the previous archive"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["Old.fmu"]
