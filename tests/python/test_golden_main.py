"""Golden output of the main job: the CSV and JSON that `chassis simulate --out DIR` writes
with the default vehicle and manoeuvre (the NHTSA fishhook on the small SUV), compared value
for value with `tests/golden/main_simulate.txt`.

The CSV is kept as one SHA-256 per column of its text (np.savetxt's 18 significant digits
round-trip every double, so equal text is equal values): a failure names the columns that
moved. The JSON summary is kept whole but for the FMU's GUID (its numbers are repr-exact). Refactors leave both as
they are; a physics or numerics change that moves them regenerates the file with
`CHASSIS_WRITE_GOLDEN=1 .venv/bin/python -m pytest tests/python/test_golden_main.py` and says
so in its commit.
"""
import hashlib
import json
import os
from pathlib import Path

from chassis_toolkit.cli import main

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "main_simulate.txt"
STEM = "fishhook_smallSuv"


def _record(out):
    """Per-column hashes of the CSV, then the JSON summary, as the lines of the golden file."""
    lines = (out / f"{STEM}.csv").read_text().splitlines()
    names = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    assert all(len(r) == len(names) for r in rows), "ragged CSV"
    record = [f"rows {len(rows)}"]
    for k, name in enumerate(names):
        column = "\n".join(r[k] for r in rows).encode()
        record.append(f"csv {name} {hashlib.sha256(column).hexdigest()}")
    summary = json.loads((out / f"{STEM}.json").read_text())
    # The GUID hashes the whole model description, descriptions included: not a result.
    summary["case"].pop("fmu_guid")
    record.append("json " + json.dumps(summary, sort_keys=True))
    return record


def test_main_job_outputs_are_golden(fmu_path, tmp_path, capsys):
    assert main(["--fmu", fmu_path, "simulate", "--out", str(tmp_path)]) == 0
    printed = capsys.readouterr().out
    assert f"{STEM}.csv" in printed
    got = _record(tmp_path)
    if os.environ.get("CHASSIS_WRITE_GOLDEN") == "1":
        GOLDEN.write_text("\n".join(got) + "\n")
        return
    want = GOLDEN.read_text().splitlines()
    assert got[0] == want[0], f"row count moved: {got[0]} != {want[0]}"
    moved = sorted(set(want) ^ set(got))
    names = sorted({line.split(" ")[1] for line in moved if line.startswith("csv ")})
    assert not names, f"CSV columns moved or appeared/disappeared: {', '.join(names)}"
    assert got[-1] == want[-1], f"JSON summary moved:\n got  {got[-1]}\n want {want[-1]}"
    assert got == want
