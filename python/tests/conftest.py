"""Shared fixtures: the source tree, the command-line tool of the same build, and small experiments.

ctest sets PYTHONPATH to the build's python/ folder, SYLVA_CLI to the build's sylva executable and
SYLVA_SOURCE_DIR to the source tree (python/CMakeLists.txt). Run by hand:
    PYTHONPATH=build/python SYLVA_CLI=build/apps/sylva/sylva python3 -m pytest python/tests
"""

import csv
import os
import pathlib
import subprocess

import pytest

import sylva

SOURCE_DIR = pathlib.Path(os.environ.get("SYLVA_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))

# A small, fast experiment in the form of an experiment file: 2 m x 2 m of random disc leaves over soil.
SMALL = {
    "seed": 3,
    "bands": [{"name": "red", "nm": 671}, {"name": "nir", "nm": 867}],
    "materials": {
        "leaf": {"reflectance": [0.0702, 0.5143], "transmittance": [0.033, 0.4324]},
        "soil": {"reflectance": [0.188, 0.5624]},
    },
    "scene": {
        "tile": [2.0, 2.0],
        "random_leaves": {"lai": 1.0, "shape": "disc", "size": 0.05, "layer": [0.5, 1.5], "seed": 2},
        "ground": {"facet": 0.25},
    },
    "sun": {"zenith": 30, "azimuth": 180},
    "radiosity": {"rays_per_side": 32},
    "sensor": {"rays": 2048, "batches": 8, "plane": "principal", "zenith": {"from": -60, "to": 60, "step": 15}},
}


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def cli():
    """Path of the sylva executable of this build."""
    path = os.environ.get("SYLVA_CLI")
    if not path:
        for build in ("build", "build-photon"):
            candidate = SOURCE_DIR / build / "apps" / "sylva" / "sylva"
            if candidate.exists():
                path = str(candidate)
                break
    if not path or not os.path.exists(path):
        pytest.skip("the sylva executable was not found (set SYLVA_CLI)")
    return path


def run_cli(cli, *args):
    return subprocess.run([cli, "-q", *map(str, args)], check=True, capture_output=True, text=True)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture
def small():
    """A fresh copy of the small experiment dict."""
    import copy

    return copy.deepcopy(SMALL)


@pytest.fixture(scope="session")
def small_run():
    sylva.set_progress_mode(sylva.ProgressMode.Quiet)
    return sylva.run_experiment(SMALL)
