"""brf.nc and brf_photon.nc of a run, read by xarray: the numbers of brf.csv and energy.csv, and the same
dataset as RunResult.to_xarray()."""

import sys

import numpy as np
import pytest

import sylva
from conftest import SMALL, read_csv

# Debian's netCDF4 (Cython) warns so on import under pytest, whose warning filters replace numpy's own that
# silence this known false alarm.
pytestmark = pytest.mark.filterwarnings("ignore:numpy.ndarray size changed:RuntimeWarning")


@pytest.fixture(scope="module")
def xr():
    return pytest.importorskip("xarray")  # scripts/setup installs python3-xarray: CI does not skip


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """The small experiment by both solvers, written to a folder."""
    sylva.set_progress_mode(sylva.ProgressMode.Quiet)
    x = dict(SMALL, solver="both", photon={"photons": 20000, "photons_per_batch": 2000})
    out = tmp_path_factory.mktemp("netcdf")
    return out, sylva.run_experiment(x, out=out)


def open_file(xr, path):
    # netcdf4: the reader scripts/setup installs (python3-netcdf4), over the library that wrote the file.
    return xr.open_dataset(path, engine="netcdf4")


def test_brf_nc_holds_brf_csv(xr, run):
    out, _ = run
    assert {p.name for p in out.iterdir()} >= {"brf.nc", "brf_photon.nc"}
    for stem in ("brf", "brf_photon"):
        with open_file(xr, out / f"{stem}.nc") as ds:
            assert dict(ds.sizes) == {"band": 2, "view": 9, "component": 2, "response_sample": 1}
            assert list(ds.band.values) == ["red", "nir"]
            assert ds.wavelength.attrs["units"] == "nm" and ds.vza.attrs["units"] == "degree"
            assert "clockwise from north" in ds.vaa.attrs["long_name"]
            assert ds.brf.dims == ("band", "view")
            assert ds.brf.encoding["coordinates"] == "band wavelength vza vaa plane"
            rows = read_csv(out / f"{stem}.csv")
            assert len(rows) == 2 * 9
            for i, row in enumerate(rows):
                b, v = divmod(i, 9)
                assert row["band"] == ds.band.values[b]
                assert float(row["wavelength_nm"]) == ds.wavelength.values[b]
                assert float(row["vza_deg"]) == ds.vza.values[v] and float(row["vaa_deg"]) == ds.vaa.values[v]
                for name in ("brf", "stderr", "single_leaf", "single_soil", "multiple"):
                    assert row[name] == f"{ds[name].values[b, v]:.6f}", (stem, name, i)
            # Labels select: the NIR's BRF of every view.
            np.testing.assert_array_equal(ds.brf.sel(band="nir").values, ds.brf.values[1])


def test_brf_nc_holds_energy_csv(xr, run):
    out, _ = run
    for stem, solver in (("", "radiosity"), ("_photon", "photon")):
        with open_file(xr, out / f"brf{stem}.nc") as ds:
            assert ds.attrs["solver"] == solver
            assert ds.incident.attrs["units"] == "W" and ds.absorbed.dims == ("component", "band")
            for b, row in enumerate(read_csv(out / f"energy{stem}.csv")):
                assert row["incident_w"] == f"{ds.incident.values[b]:.9g}"
                assert row["albedo"] == f"{ds.albedo.values[b]:.7f}"
                for c, component in enumerate(ds.component.values):
                    assert row["absorbed_" + component] == f"{ds.absorbed.values[c, b]:.7f}"
                if solver == "photon":
                    assert row["albedo_stderr"] == f"{ds.albedo_stderr.values[b]:.7f}"
            assert ("albedo_stderr" in ds) == (solver == "photon")


def assert_same_dataset(file, made):
    """Same dimensions, coordinates, variables, values, attributes and coordinates attributes; the
    global attributes too but the history (the time each was made)."""
    assert dict(file.sizes) == dict(made.sizes)
    assert set(file.coords) == set(made.coords) == {"band", "wavelength", "vza", "vaa", "plane", "component"}
    assert set(file.data_vars) == set(made.data_vars)
    for name in list(file.coords) + list(file.data_vars):
        assert file[name].dims == made[name].dims, name
        assert file[name].attrs == made[name].attrs, name
        assert file[name].encoding.get("coordinates") == made[name].encoding.get("coordinates"), name
        if file[name].dtype.kind in "OSU":
            assert list(file[name].values) == list(made[name].values), name
        else:
            np.testing.assert_array_equal(file[name].values, made[name].values, err_msg=name)
    history = "history"
    assert {k: v for k, v in file.attrs.items() if k != history} == {k: v for k, v in made.attrs.items() if k != history}
    assert " written by sylva " in made.attrs[history]


def test_to_xarray_is_the_file(xr, run, tmp_path):
    out, r = run
    with open_file(xr, out / "brf.nc") as ds:
        assert_same_dataset(ds, r.to_xarray())
        assert ds.attrs["Conventions"] == "CF-1.10"
        assert ds.attrs["experiment_text"] == r.experiment.source and ds.attrs["seed"] == "3"
        assert ds.attrs["sun_zenith_deg"] == 30
    with open_file(xr, out / "brf_photon.nc") as ds:
        assert_same_dataset(ds, r.photon.to_xarray())
    # What to_xarray gives writes back to netCDF and reads the same.
    r.to_xarray().to_netcdf(tmp_path / "again.nc", format="NETCDF4_CLASSIC")
    with open_file(xr, tmp_path / "again.nc") as again:
        np.testing.assert_array_equal(again.brf.values, r.brf.brf)
        assert list(again.band.values) == r.brf.band


def test_to_xarray_without_xarray_names_the_package(run, monkeypatch):
    monkeypatch.setitem(sys.modules, "xarray", None)  # import xarray now raises ImportError
    with pytest.raises(ImportError, match="python3-xarray"):
        run[1].to_xarray()
    with pytest.raises(ImportError, match="python3-xarray"):
        run[1].brf.to_xarray()
