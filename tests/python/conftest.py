import pathlib

import pytest

DIST = pathlib.Path(__file__).resolve().parents[2] / "dist" / "fmi2"
DIST3 = DIST.parent / "fmi3"


def pytest_generate_tests(metafunc):
    for fixture, folder in (("fmu", DIST), ("fmu3", DIST3)):
        if fixture in metafunc.fixturenames:
            paths = sorted(folder.glob("*.fmu"))
            if not paths:
                raise pytest.UsageError(f"no FMUs in {folder}: run scripts/build_fmus.sh")
            metafunc.parametrize(fixture, paths, ids=[p.stem for p in paths])
