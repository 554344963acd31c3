"""`chassis study hassan`: Hassan et al.'s Monte Carlo sensitivity through the batch runner,
on reduced budgets (the full study is a benchmark, BENCHMARKS.md)."""
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from chassis_toolkit import ChassisFMU
from chassis_toolkit.studies import hassan
from dask_cluster import dask_cluster

TINY = dict(samples=2, frequencies=2, sobol_samples=0, seed=7, figures=False, progress=False)


@pytest.fixture(scope="module")
def fmu(fmu_path):
    return ChassisFMU(fmu_path)


@pytest.fixture(scope="module")
def tiny(fmu, tmp_path_factory):
    out = tmp_path_factory.mktemp("hassan_tiny")
    return hassan.run(fmu=fmu, out=str(out), workers=0, **TINY), out


def test_forty_runs_per_parameter_give_the_papers_sign_of_the_wheelbase_correlation(fmu, tmp_path):
    # Sec 4: "an increase in the wheelbase length reduces the lateral acceleration".
    s = hassan.run(fmu=fmu, out=str(tmp_path), samples=8, frequencies=5, sobol_samples=0, seed=1, workers=2,
                   progress=False, figures=False)
    t = s["tables"]["montecarlo"]
    assert len(t) == 7 * 40 and (t.groupby("parameter").size() == 40).all()
    assert s["claim"]["correlation"] < -0.3
    assert s["claim"]["sign_agrees"]
    # The factors and frequencies lie in the paper's ranges, and each nominal run normalises
    # its own frequency to exactly 1.
    assert t.factor.between(0.75, 1.25).all() and t.frequency_hz.between(0.0, 30.0).all()
    n = s["tables"]["nominal"]
    assert len(n) == 7 * 5 and n.frequency_hz.is_unique
    for col in ("peak_ay", "rms_roll", "peak_alpha_r"):
        assert (t[col + "_norm"] == t[col] / n.set_index("frequency_hz").loc[t.frequency_hz, col].to_numpy()).all()
    text = (tmp_path / "hassan.md").read_text()
    assert "headline claim" in text and f"{s['claim']['model_pct']:+.2f} %" in text


def test_the_design_is_the_papers_crossing(fmu):
    d = hassan.draws(3, 40, 40, 1e-3)
    assert len(d) == hassan.BUDGET == 11200
    for _, g in d.groupby("parameter"):
        assert g.factor.nunique() == 40 and g.frequency_hz.nunique() == 40 and len(g) == 1600
    assert hassan.sobol_base_samples() == 1024  # 1024 (8 + 2) = 10,240 runs within 11,200


def test_sobol_indices_of_an_additive_function_sum_to_one_within_their_confidence():
    # y = sum a_i x_i over the study's inputs: S1_i = ST_i = a_i^2 var_i / sum a_j^2 var_j.
    problem = hassan.sobol_problem(1e-3)
    a = np.array([3.0, -1.0, 0.5, 2.0, 0.0, 1.0, -2.5, 0.05])
    x = hassan.sobol_design(problem, 1024, seed=11)
    s = hassan.sobol_indices(problem, x @ a, seed=11)
    var = np.array([(hi - lo) ** 2 / 12 for lo, hi in problem["bounds"]])
    exact = a ** 2 * var / np.sum(a ** 2 * var)
    total, conf = s.S1.sum(), np.sqrt(np.sum(s.S1_conf ** 2))
    assert abs(total - 1.0) <= conf, (total, conf)
    assert np.all(np.abs(s.S1 - exact) <= s.S1_conf + 1e-9)
    assert np.all(np.abs(s.ST - exact) <= s.ST_conf + 1e-9)


def test_two_runs_with_the_same_seed_give_identical_tables(fmu, tiny, tmp_path):
    s, out = tiny
    again = hassan.run(fmu=fmu, out=str(tmp_path), workers=0, **TINY)
    for name in ("montecarlo", "nominal", "correlation"):
        assert (out / f"hassan_{name}.csv").read_bytes() == (tmp_path / f"hassan_{name}.csv").read_bytes()
    pd.testing.assert_frame_equal(s["tables"]["montecarlo"], again["tables"]["montecarlo"], check_exact=True)
    other = hassan.run(fmu=fmu, out=str(tmp_path / "other"), workers=0, **{**TINY, "seed": 8})
    assert not other["tables"]["montecarlo"].factor.equals(s["tables"]["montecarlo"].factor)


def test_a_run_on_a_dask_scheduler_and_workers_equals_the_local_run(tiny, tmp_path):
    s, out = tiny
    with open(tmp_path / "dask.log", "w") as log, dask_cluster(log) as address:
        r = subprocess.run([sys.executable, "-m", "chassis_toolkit.cli", "study", "hassan", "--samples", "2",
                            "--frequencies", "2", "--sobol-samples", "0", "--seed", "7", "--scheduler", address,
                            "--quiet", "--out", str(tmp_path / "remote")], capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stderr + (tmp_path / "dask.log").read_text()[-3000:]
    for name in ("montecarlo", "nominal", "correlation"):
        assert (tmp_path / "remote" / f"hassan_{name}.csv").read_bytes() == (out / f"hassan_{name}.csv").read_bytes()


def test_options_the_study_has_no_use_for_are_refused():
    r = subprocess.run([sys.executable, "-m", "chassis_toolkit.cli", "study", "hac", "--samples", "3"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "--samples is not an option of study hac" in r.stderr
    r = subprocess.run([sys.executable, "-m", "chassis_toolkit.cli", "study", "hassan", "--samples", "1"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "samples = 1" in r.stderr


def test_the_monitors_peaks_and_rms_are_those_of_the_series_from_the_steer_on(fmu):
    """The study reads `monitor.afterStart.*` at the end of one 5 s step; the same run
    sampled at every internal step (1 ms) gives the same peaks and, by the trapezoidal rule
    from the steer on, the same RMS."""
    from chassis_toolkit.simulate import simulate
    nominal = hassan.nominal_values(fmu, hassan.VEHICLE, None)
    case = hassan.case_for({}, nominal, {"L": 0.8}, 7.3, hassan.VEHICLE)
    signals = [r[0] for r in hassan.RESPONSES.values()]
    res, _ = simulate(**case.simulate_kwargs(), fmu=fmu, output_interval=1e-3, record=signals + list(hassan.RECORD))
    on = res["time"] >= hassan.STEER_START - 1e-12
    t = res["time"][on]
    assert t[0] == pytest.approx(hassan.STEER_START) and t[-1] == pytest.approx(hassan.DURATION)
    for key, (peak, rms) in hassan.MONITOR_NAMES.items():
        x = res[hassan.RESPONSES[key][0]][on]
        assert res[peak][-1] == pytest.approx(np.max(np.abs(x)), rel=1e-12)
        trapezoid = np.sqrt(np.sum(0.5 * np.diff(t) * (x[:-1] ** 2 + x[1:] ** 2)) / (t[-1] - t[0]))
        assert res[rms][-1] == pytest.approx(trapezoid, rel=1e-9)
        assert res[rms][-1] > 0
