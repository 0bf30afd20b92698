"""Experiments from dicts and files: results as numpy arrays with coordinates, shapes and dtypes."""

import json
import os

import numpy as np
import pytest

import sylva


def test_parse_experiment_reads_the_dict(small):
    x = sylva.parse_experiment(small, name="small")
    assert x.name == "small"
    assert x.band_names == ["red", "nir"]
    np.testing.assert_array_equal(x.wavelength_nm, [671, 867])
    assert (x.sun_zenith_deg, x.sun_azimuth_deg) == (30, 180)
    np.testing.assert_array_equal(x.vza_deg, [-60, -45, -30, -15, 0, 15, 30, 45, 60])
    # Principal plane, sun in the south: vza > 0 is the sun's side, azimuth 180.
    np.testing.assert_array_equal(x.vaa_deg, [0, 0, 0, 0, 180, 180, 180, 180, 180])
    assert x.solver == "radiosity"
    assert x.scene.patch_count > 0
    assert "sun:" in x.source and "zenith: 30" in x.source


def test_to_yaml_keeps_floats_exact():
    text = sylva.to_yaml({"a": 0.1, "b": [1e-300, 1 / 3], "c": "principal", "d": True, "e": None, "f": np.float32(0.5)})
    assert "a: 0.1\n" in text
    assert repr(1 / 3) in text and "1e-300" in text
    assert '"principal"' in text and "d: true" in text
    with pytest.raises(TypeError, match=r"x\.y: cannot write a set"):
        sylva.to_yaml({"x": {"y": {1, 2}}})


def test_brf_table_shapes_and_coordinates(small_run):
    r = small_run
    t = r.brf
    assert isinstance(t, sylva.BrfTable)
    assert t.band == ["red", "nir"]
    assert t.wavelength_nm.dtype == np.float64 and t.wavelength_nm.shape == (2,)
    assert t.vza_deg.shape == (9,) and t.vaa_deg.shape == (9,)
    for name in ("brf", "standard_error", "single_leaf", "single_soil", "multiple"):
        a = getattr(t, name)
        assert a.dtype == np.float64 and a.shape == (2, 9), name
        assert np.all(np.isfinite(a))
    np.testing.assert_allclose(t.single_leaf + t.single_soil + t.multiple, t.brf, rtol=1e-12, atol=1e-15)
    assert np.all(t.standard_error > 0)
    np.testing.assert_array_equal(t["nir"], t.brf[1])
    assert np.all(t["nir"] > t["red"])  # leaves and soil are brighter in the NIR
    with pytest.raises(KeyError):
        t["blue"]
    f = r.fractions
    total = f.sunlit_leaf + f.shaded_leaf + f.sunlit_soil + f.shaded_soil + f.other
    np.testing.assert_allclose(total, 1, rtol=1e-12)


def test_energy_closes(small_run):
    e = small_run.energy
    assert e.components == small_run.experiment.scene.components
    assert e.absorbed.shape == (len(e.components), 2)
    np.testing.assert_allclose(e.albedo + e.absorbed_fraction.sum(axis=0) + (e.lost + e.unconverged) / e.incident, 1,
                               rtol=1e-9)
    assert np.all(np.abs(e.closure) <= 1e-9 * e.incident)
    assert small_run.radiosity.converged and small_run.radiosity.iterations > 1


def test_patch_results(small_run):
    p = small_run.patches
    n = small_run.experiment.scene.patch_count
    assert len(p) == n
    assert p.irradiance.shape == (n, 2, 2) and p.irradiance.dtype == np.float64
    assert p.exitance.shape == (n, 2, 2) and p.direct_irradiance.shape == (n, 2, 2)
    assert p.absorbed.shape == (n, 2) and p.sunlit_fraction.shape == (n,)
    assert p.normal.shape == (n, 3) and p.centroid.shape == (n, 3)
    assert np.all((p.sunlit_fraction >= 0) & (p.sunlit_fraction <= 1))
    # Absorbed flux of all patches, per component, is the energy budget's (W).
    e = small_run.energy
    for c, name in enumerate(e.components):
        np.testing.assert_allclose(p.absorbed[p.component == c].sum(axis=0), e.absorbed[c], rtol=1e-9)


def test_photon_solver(small):
    small["solver"] = "both"
    small["photon"] = {"photons": 20000, "photons_per_batch": 2000}
    r = sylva.run_experiment(small)
    assert r.solver == "both" and r.photon is not None
    assert r.photon.brf.brf.shape == r.brf.brf.shape
    assert r.photon.energy.albedo_stderr.shape == (2,)
    assert r.photon.patches.irradiance.shape == r.patches.irradiance.shape
    # Two solvers of one canopy agree within a few standard errors plus the radiosity model's bias.
    assert np.all(np.abs(r.photon.energy.albedo - r.energy.albedo) < 5 * r.photon.energy.albedo_stderr + 0.02)


def test_output_folder_and_force(small, tmp_path):
    r = sylva.run_experiment(small, out=tmp_path)
    assert (tmp_path / "brf.csv").exists() and len(r.files) >= 5
    # run.json holds the estimate printed before the run beside what the process held: the peak covers at
    # least the ray caster (Embree's own count) and the estimate is of the same order as the peak.
    mem = json.loads((tmp_path / "run.json").read_text())["memory"]
    assert mem["peak_bytes"] > mem["ray_caster_bytes"] > 0
    assert 0 < mem["estimate_bytes"] < mem["peak_bytes"] * 10
    with pytest.raises(sylva.InputError, match="exists and is not empty; use --force"):
        sylva.run_experiment(small, out=tmp_path)
    sylva.run_experiment(sylva.parse_experiment(small), out=tmp_path, force=True)


def test_outputs_choose_the_files(small, tmp_path):
    r = sylva.run_experiment(small, out=tmp_path, outputs=["brf.csv", "energy.csv"])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["brf.csv", "energy.csv", "run.json"]
    assert r.skipped == [] and sylva.per_patch_output_limit == 100000
    with pytest.raises(sylva.InputError, match=r"outputs=: outputs\[0\] = 'brf' is not an output \(names: brf.csv, "):
        sylva.run_experiment(small, outputs="brf")


def test_brf_plot_with_numpy_alone(small_run, tmp_path):
    sylva.write_brf_plot(small_run.brf, tmp_path / "brf.png", title="small", sun_zenith_deg=30, svg=tmp_path / "brf.svg")
    assert (tmp_path / "brf.png").read_bytes()[:4] == b"\x89PNG"
    assert b"<svg" in (tmp_path / "brf.svg").read_bytes()[:400]
    with pytest.raises(ValueError, match="differ in length"):
        sylva.write_plot(tmp_path / "bad.png", [{"label": "a", "x": [0, 1], "y": [1]}])


def test_a_sweep_file_is_refused_as_a_single_run(small, tmp_path):
    small["sweep"] = {"sun.zenith": [20, 40]}
    file = tmp_path / "sweep.yaml"
    file.write_text(sylva.to_yaml(small))
    with pytest.raises(sylva.InputError, match="sweep: this file is a sweep; run_sweep"):
        sylva.run_experiment(file, tmp_path / "single")
    assert not (tmp_path / "single").exists()


def test_sweep_of_a_file(small, tmp_path):
    small["sweep"] = {"sun.zenith": [20, 40]}
    file = tmp_path / "sweep.yaml"
    file.write_text(sylva.to_yaml(small))
    assert sylva.read_sweep(file) == [("sun.zenith", ["20", "40"])]
    r = sylva.run_sweep(file, tmp_path / "out")
    assert r["runs"] == 2 and r["scenes_built"] == 1
    assert (tmp_path / "out" / "brf.csv").exists()


def test_the_outputs_come_from_one_catalogue(small, tmp_path):
    formats = {f["name"]: f for f in sylva.output_formats()}
    assert sylva.output_names()[0] == "brf.csv" and "plots" in sylva.output_names()
    units = {c["name"]: c["unit"] for c in formats["energy.csv"]["columns"]}
    assert units["incident_w"] == "W" and units["albedo"] == "1"
    assert formats["patches.csv"]["per_patch"] and formats["brf.csv"]["photon_twin"]
    # The tables a run writes have the catalogue's columns.
    r = sylva.run_experiment(small, tmp_path / "out", outputs=["brf.csv"])
    header = (tmp_path / "out" / "brf.csv").read_text().splitlines()[0].split(",")
    assert header == [c["name"] for c in formats["brf.csv"]["columns"]]
    assert [p.name for p in map(__import__("pathlib").Path, r.files)] == ["brf.csv", "run.json"]


def test_load_solve_and_write_in_two_steps(small, tmp_path):
    x = sylva.load(small)
    r = x.solve()  # in memory: nothing written
    assert r.files == [] and not any(tmp_path.iterdir())
    ds = r.to_xarray()
    assert ds["brf"].dims == ("band", "view") and ds["brf"].attrs["units"] == "1"
    files = r.write(tmp_path / "run")
    assert [os.path.basename(f) for f in files][-1] == "run.json"
    # The files hold what the run held in memory, and what a one-step run of the same file writes.
    one = sylva.run_experiment(small, tmp_path / "one")
    for name in ("brf.csv", "energy.csv", "fractions.csv"):
        assert (tmp_path / "run" / name).read_text() == (tmp_path / "one" / name).read_text(), name
    assert np.array_equal(r.brf.brf, one.brf.brf)
    with pytest.raises(sylva.InputError, match="exists and is not empty"):
        r.write(tmp_path / "run")


def test_a_sweep_in_memory_is_one_dataset_with_a_dimension_per_key(small, tmp_path):
    small["sweep"] = {"sun.zenith": [20, 40], "materials.soil.reflectance": [[0.19, 0.56], [0.25, 0.6]]}
    s = sylva.run_sweep(small)
    assert len(s.runs) == 4 and s.scenes_built == 1
    # Values as the file means them: numbers, or the text of a list.
    assert s.axes[0] == ("sun.zenith", [20.0, 40.0], "sun.zenith")
    assert s.values[1] == [20.0, "[0.25, 0.6]"]
    ds = s.to_xarray()
    assert ds["brf"].dims == ("sun_zenith", "materials_soil_reflectance", "band", "view")
    assert list(ds["sun_zenith"].values) == [20.0, 40.0]
    assert ds["sun_zenith"].attrs["sweep_key"] == "sun.zenith" and ds["sun_zenith"].attrs["units"] == "degree"
    assert list(ds["materials_soil_reflectance"].values) == ["[0.19, 0.56]", "[0.25, 0.6]"]
    # Each cell is the run of the file with those values.
    one = dict(small)
    del one["sweep"]
    one["sun"] = dict(small["sun"], zenith=40)
    one["materials"] = dict(small["materials"], soil={"reflectance": [0.25, 0.6]})
    r = sylva.run_experiment(one)
    assert np.array_equal(ds["brf"].isel(sun_zenith=1, materials_soil_reflectance=1).values, r.brf.brf)
    # The same sweep into a folder: the same numbers in its brf.csv.
    d = sylva.run_sweep(small, tmp_path / "out")
    assert d["runs"] == 4 and d["scenes_built"] == 1
    # Its lut.nc is the Dataset to_xarray() gave, but for the wall times.
    import xarray as xr
    with xr.open_dataset(tmp_path / "out" / "lut.nc") as f:
        disk = f.load()
    assert disk.drop_vars("seconds").equals(ds.drop_vars("seconds"))
    # ... and brf.csv's numbers cell by cell (the table prints 6 decimals).
    import csv
    with open(tmp_path / "out" / "brf.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == disk["brf"].size
    for row in rows:
        i = [20.0, 40.0].index(float(row["sun.zenith"]))
        j = ["[0.19, 0.56]", "[0.25, 0.6]"].index(row["materials.soil.reflectance"])
        b = ["red", "nir"].index(row["band"])
        v = [k for k in range(disk.sizes["view"]) if float(disk["vza"][k]) == float(row["vza_deg"])][0]
        assert abs(float(row["brf"]) - float(disk["brf"][i, j, b, v])) <= 5e-7
        assert abs(float(row["stderr"]) - float(disk["stderr"][i, j, b, v])) <= 5e-7
    assert set(disk.data_vars) >= {"brf", "stderr", "albedo", "absorbed", "absorbed_canopy", "transmitted", "seed"}
