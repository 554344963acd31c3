"""Shared fixtures: the packaged FMU and its model description (names are read from it)."""
from pathlib import Path

import pytest
from fmpy import read_model_description

ROOT = Path(__file__).resolve().parents[2]
FMU = ROOT / "fmu" / "Chassis.fmu"


@pytest.fixture(scope="session")
def fmu_path():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: build it with tools/build-fmu")
    return str(FMU)


@pytest.fixture(scope="session")
def md(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def variables(md):
    return {v.name: v for v in md.modelVariables}
