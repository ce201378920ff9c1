import pathlib

import pytest

DIST = pathlib.Path(__file__).resolve().parents[2] / "dist" / "fmi2"


def fmus():
    return sorted(DIST.glob("*.fmu"))


def pytest_generate_tests(metafunc):
    if "fmu" in metafunc.fixturenames:
        paths = fmus()
        if not paths:
            raise pytest.UsageError(f"no FMUs in {DIST}: run scripts/build_fmus.sh")
        metafunc.parametrize("fmu", paths, ids=[p.stem for p in paths])
