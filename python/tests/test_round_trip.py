"""An experiment run from Python equals the same run from the command line, at the files' precision."""

import numpy as np
import pytest

import sylva
from conftest import read_csv, run_cli


@pytest.fixture(scope="module")
def runs(cli, source_dir, tmp_path_factory):
    """examples/random_canopy_brf.yaml run by `sylva run` and by sylva.run_experiment."""
    sylva.set_progress_mode(sylva.ProgressMode.Quiet)
    example = source_dir / "examples" / "random_canopy_brf.yaml"
    cli_out = tmp_path_factory.mktemp("cli")
    run_cli(cli, "run", example, "-o", cli_out, "--force")
    py_out = tmp_path_factory.mktemp("py")
    result = sylva.run_experiment(example, out=py_out, force=True)
    return cli_out, py_out, result


def test_brf_equals_the_command_line(runs):
    cli_out, _, r = runs
    rows = read_csv(cli_out / "brf.csv")
    nb, nv = r.brf.brf.shape
    assert len(rows) == nb * nv
    for i, row in enumerate(rows):
        b, v = divmod(i, nv)
        assert row["band"] == r.brf.band[b]
        assert float(row["wavelength_nm"]) == r.brf.wavelength_nm[b]
        assert float(row["vza_deg"]) == r.brf.vza_deg[v]
        assert float(row["vaa_deg"]) == r.brf.vaa_deg[v]
        # Same digits as the file prints.
        assert row["brf"] == f"{r.brf.brf[b, v]:.6f}"
        assert row["stderr"] == f"{r.brf.standard_error[b, v]:.6f}"
        assert row["single_leaf"] == f"{r.brf.single_leaf[b, v]:.6f}"
        assert row["single_soil"] == f"{r.brf.single_soil[b, v]:.6f}"
        assert row["multiple"] == f"{r.brf.multiple[b, v]:.6f}"


def test_files_written_from_python_equal_the_command_line(runs):
    cli_out, py_out, r = runs
    for name in ("brf.csv", "fractions.csv", "energy.csv", "patches.csv"):
        assert (py_out / name).read_bytes() == (cli_out / name).read_bytes(), name
    assert {p.name for p in r.files} >= {"brf.csv", "energy.csv", "patches.csv", "run.json"}


def test_energy_and_fractions_equal_the_command_line(runs):
    cli_out, _, r = runs
    for b, row in enumerate(read_csv(cli_out / "energy.csv")):
        assert row["band"] == r.energy.band[b]
        assert row["albedo"] == f"{r.energy.albedo[b]:.7f}"
        for c, name in enumerate(r.energy.components):
            assert row["absorbed_" + name] == f"{r.energy.absorbed_fraction[c, b]:.7f}"
    for v, row in enumerate(read_csv(cli_out / "fractions.csv")):
        assert row["sunlit_leaf"] == f"{r.fractions.sunlit_leaf[v]:.6f}"
        assert row["shaded_soil"] == f"{r.fractions.shaded_soil[v]:.6f}"


def test_patches_equal_the_command_line(runs):
    cli_out, _, r = runs
    rows = read_csv(cli_out / "patches.csv")
    p = r.patches
    assert len(rows) == len(p)
    area = np.array([float(x["area_m2"]) for x in rows])
    sunlit = np.array([float(x["sunlit_fraction"]) for x in rows])
    np.testing.assert_allclose(area, p.area_m2, rtol=1e-6)
    np.testing.assert_allclose(sunlit, p.sunlit_fraction, rtol=1e-4, atol=1e-6)
    for b, band in enumerate(p.band):
        for side, key in enumerate(("h_front_", "h_back_")):
            h = np.array([float(x[key + band]) for x in rows])
            np.testing.assert_allclose(h, p.irradiance[:, side, b], rtol=1e-6, atol=1e-30)
        absorbed = np.array([float(x["absorbed_" + band]) for x in rows])
        np.testing.assert_allclose(absorbed, p.absorbed[:, b], rtol=1e-6, atol=1e-30)
    assert [p.components[c] for c in p.component[:3]] == [x["component"] for x in rows[:3]]


def test_a_dict_runs_as_the_file(runs):
    """The example as a dict: the same parser, so the same numbers to the last bit."""
    _, _, from_file = runs
    d = {
        "seed": 1,
        "bands": [{"name": "blue", "nm": 446}, {"name": "green", "nm": 557}, {"name": "red", "nm": 671},
                  {"name": "nir", "nm": 867}],
        "materials": {
            "leaf": {"reflectance": [0.0537, 0.1220, 0.0702, 0.5143], "transmittance": [0.095, 0.081, 0.033, 0.4324]},
            "soil": {"reflectance": np.array([0.0506, 0.1455, 0.1880, 0.5624])},
        },
        "scene": {"tile": (4.0, 4.0),
                  "random_leaves": {"lai": 1.26, "shape": "disc", "size": 0.03, "layer": [1.0, 3.0], "seed": 1},
                  "ground": {"facet": 0.1}},
        "sun": {"zenith": 45, "azimuth": 180},
        "sky": {"diffuse_fraction": 0},
        "sensor": {"type": "orthographic", "plane": "principal", "zenith": {"from": -65, "to": 65, "step": 5}},
    }
    r = sylva.run_experiment(d)
    assert r.files == []
    np.testing.assert_array_equal(r.brf.brf, from_file.brf.brf)
    np.testing.assert_array_equal(r.brf.standard_error, from_file.brf.standard_error)
    np.testing.assert_array_equal(r.energy.albedo, from_file.energy.albedo)
