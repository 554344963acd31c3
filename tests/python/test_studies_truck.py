"""`chassis study truck`: the J-turn mechanism map against the truck paper's own points."""
import math
import subprocess
import sys

import pytest

from chassis_toolkit import ChassisFMU, truck_paper
from chassis_toolkit.studies import truck

SPEEDS = tuple(float(v) for v in range(25, 61, 5))
# The paper's points: its J-turn table (sec 3.1, 3.2) and its boundary map (sec 3.3), all at 120 deg.
POINTS = sorted({(s, float(v)): p["mechanism"] for (s, v), p in truck_paper.PAPER.items()}.items()
                | {((s, v), m) for s, v, m in truck_paper.boundary_points()})
# Where the paper's eta_max "approaches unity" with the wheels lifted it calls the state
# combined; the FMU's monitor calls it combined only when eta saturates before the lift-off.
# The study's `paper_reading` applies the paper's reading (truck.ETA_APPROACHES_UNITY).
KNOWN = {("dry", 55.0), ("dry", 60.0)}


@pytest.fixture(scope="module")
def study(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("truck")
    return truck.run(fmu=ChassisFMU(fmu_path), out=str(out), speeds=SPEEDS, amplitudes=(120.0,), workers=0,
                     progress=False), out


@pytest.mark.parametrize("point,mechanism", POINTS)
def test_the_maps_mechanism_at_the_papers_points_is_the_papers(study, point, mechanism):
    """On the paper's reading of combined; the FMU's strict verdict equals it except at
    KNOWN (next test)."""
    t = study[0]["tables"]["map"]
    row = t[(t.surface == point[0]) & (t.speed_kmh == point[1])]
    assert len(row) == 1
    assert row.paper_reading.iloc[0] == mechanism
    if point not in KNOWN:
        assert row.mechanism.iloc[0] == mechanism


def test_the_known_difference_is_a_lift_off_with_eta_near_one(study):
    t = study[0]["tables"]["map"]
    for s, v in KNOWN:
        r = t[(t.surface == s) & (t.speed_kmh == v)].iloc[0]
        assert r.mechanism == "wheelLiftOff" and r.peak_ltr == 1.0 and 0.95 <= r.eta_max < 1.0
        assert r.paper_reading == "combined"
    # The paper's own wheel lift-off at 50 km/h stays one on the reading: eta_max well below.
    r = t[(t.surface == "dry") & (t.speed_kmh == 50.0)].iloc[0]
    assert r.mechanism == r.paper_reading == "wheelLiftOff" and r.eta_max < 0.93


def test_the_map_table_agrees_with_the_paper_points_table_and_the_report(study):
    s, out = study
    p = s["tables"]["paper_points"]
    assert len(p) == len(POINTS) and s["paper_points_agree"] == len(POINTS)
    assert s["paper_points_agree_strict"] == len(POINTS) - len(KNOWN)
    assert set(p.loc[~p.agrees_strict].apply(lambda r: (r.surface, r.speed_kmh), axis=1)) == KNOWN
    assert (out / "truck_map.png").stat().st_size > 10_000
    assert f"{s['paper_points_agree']} of {s['paper_points']} points have the paper's mechanism" in (out / "truck.md").read_text()


def test_the_grid_is_speed_by_surface_by_amplitude_and_the_cli_runs_it(tmp_path):
    cases = truck.cases()
    assert len(cases) == 13 * 3 * 5
    assert {c.surface for c in cases} == {"dry", "wet", "ice"}
    assert {round(math.degrees(c.amplitude), 9) for c in cases} == {60.0, 90.0, 120.0, 150.0, 180.0}
    assert all(c.params["speed.mode"] == "hold" for c in cases)
    r = subprocess.run([sys.executable, "-m", "chassis_toolkit.cli", "study", "truck", "--speeds", "50",
                        "--amplitudes", "120", "--surfaces", "wet", "--workers", "0", "--quiet", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "wet 50 km/h 120 deg: paper sideSlip, map sideSlip" in r.stdout
    bad = subprocess.run([sys.executable, "-m", "chassis_toolkit.cli", "study", "truck", "--surfaces", "snow"],
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "unknown surface 'snow'" in bad.stderr
