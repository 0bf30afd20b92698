"""LAI from a look-up table (sylva.lut, docs/lut.md): a small LUT of a random canopy run as a sweep, a synthetic
observation from a separate run off the grid plus seeded noise, and the retrieval's estimate, its reported
uncertainty and its errors.

Budget: the LUT (6 scenes of a 1.5 m tile, 2 bands, 3 views) takes 0.6-1.3 s, the observation 0.2 s, the
whole file about 2 s on 2 cores."""

import copy

import numpy as np
import pytest

import sylva
from sylva import lut as sylva_lut

xr = pytest.importorskip("xarray")

KEY = "scene.random_leaves.lai"
GRID = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
TRUE_LAI = 1.7   # off the grid, inside it
SIGMA = 0.01     # the observation's noise, absolute BRF per band and view: above the LUT's stderr (<= 0.0024)

LUT_EXPERIMENT = {
    "seed": 11,
    "bands": [{"name": "red", "nm": 671}, {"name": "nir", "nm": 867}],
    "materials": {
        "leaf": {"reflectance": [0.0702, 0.5143], "transmittance": [0.033, 0.4324]},
        "soil": {"reflectance": [0.12, 0.20]},   # a dark soil: the NIR rises with LAI (0.24 to 0.41 at nadir)
    },
    "scene": {
        "tile": [1.5, 1.5],
        "random_leaves": {"lai": 1.0, "shape": "disc", "size": 0.04, "layer": [0.3, 1.0], "seed": 2},
        "ground": {"facet": 0.25},
    },
    "sun": {"zenith": 30, "azimuth": 180},
    "radiosity": {"rays_per_side": 32},
    # Rays enough that the stderr stays well below SIGMA (4096 rays: up to 0.0044 in the NIR), so that the
    # spread of estimates over noise draws measures the reported uncertainty; the BRF is 0.3 s of the LUT's 0.6 s.
    "sensor": {"rays": 16384, "batches": 16, "plane": "principal", "zenith": [-30, 0, 30]},
    "sweep": {KEY: GRID},
}

# What the tolerance of the recovery allows beyond 3 reported uncertainties: the observation's own Monte Carlo
# noise, the LUT's, and the BRF's curvature between grid points (linear or cubic along the LAI). Measured on
# the noiseless observation with seeds 12, 13, 14: linear 1.696, 1.719, 1.723; cubic 1.678, 1.700, 1.705
# (errors up to 0.023), against a reported uncertainty of 0.079 for SIGMA; 0.05 is twice the largest.
MODEL_ERROR = 0.05


@pytest.fixture(scope="module")
def lut():
    sylva.set_progress_mode(sylva.ProgressMode.Quiet)
    return sylva.run_sweep(LUT_EXPERIMENT).to_xarray()


@pytest.fixture(scope="module")
def observation():
    """brf over (band, view) of a separate run at TRUE_LAI, with another seed: independent of the LUT's noise."""
    single = copy.deepcopy(LUT_EXPERIMENT)
    del single["sweep"]
    single["seed"] = 12
    single["scene"]["random_leaves"]["lai"] = TRUE_LAI
    return sylva.run_experiment(single, outputs=["brf.csv"]).to_xarray()["brf"]


def noisy(observation, draws: int, seed: int):
    rng = np.random.default_rng(seed)
    noise = rng.normal(0.0, SIGMA, (draws,) + observation.shape)
    return observation.expand_dims(draw=draws) + noise


def test_the_lut_has_the_schema_the_retrieval_reads(lut):
    dim = sylva_lut.dimension_name(KEY)
    assert dim == "scene_random_leaves_lai"
    assert lut["brf"].dims[-2:] == ("band", "view") and lut["stderr"].dims == lut["brf"].dims
    np.testing.assert_array_equal(sylva_lut.parameter_grid(lut, KEY), GRID)
    assert list(lut["band"].values) == ["red", "nir"] and list(lut["vza"].values) == [-30, 0, 30]


def test_the_retrieval_recovers_an_off_grid_lai(lut, observation):
    obs = noisy(observation, 1, seed=1).isel(draw=0)
    r = sylva_lut.retrieve(lut, obs, SIGMA, parameter=KEY)
    assert r.parameter == KEY and r.terms == 6 and r.bounded and not r.at_edge
    assert 0.01 < r.uncertainty < 0.2, r
    assert abs(r.estimate - TRUE_LAI) < 3 * r.uncertainty + MODEL_ERROR, r
    assert r.lower < r.estimate < r.upper
    # chi2 of 6 values with one parameter fitted: 5 degrees of freedom, far below 30 unless the model misfits.
    assert r.chi2 < 30, r
    # The refinement is never worse than the grid, and lands between the grid's neighbours of its minimum.
    assert r.chi2 <= r.grid_chi2.min() + 1e-12
    best = int(np.argmin(r.grid_chi2))
    assert GRID[max(best - 1, 0)] <= r.estimate <= GRID[min(best + 1, len(GRID) - 1)]


def test_the_noiseless_observation_is_within_the_measured_model_error(lut, observation):
    for refine in ("linear", "cubic"):
        r = sylva_lut.retrieve(lut, observation, SIGMA, parameter=KEY, refine=refine)
        assert abs(r.estimate - TRUE_LAI) < MODEL_ERROR, (refine, r)
    grid_only = sylva_lut.retrieve(lut, observation, SIGMA, parameter=KEY, refine=None)
    assert grid_only.estimate in GRID


def test_the_reported_uncertainty_is_the_spread_over_noise_draws(lut, observation):
    draws = noisy(observation, 20, seed=2)
    many = sylva_lut.retrieve_many(lut, draws, SIGMA, parameter=KEY)
    assert many["estimate"].dims == ("draw",)
    spread = float(many["estimate"].std(ddof=1))
    reported = float(many["uncertainty"].mean())
    # 20 draws: the spread's own relative error is 1/sqrt(38) = 16%, so a factor 2 is a loose bound.
    assert reported / 2 < spread < 2 * reported, (spread, reported)
    assert abs(float(many["estimate"].mean()) - TRUE_LAI) < 3 * reported / np.sqrt(20) + MODEL_ERROR
    # The vectorised retrieval is the one-observation retrieval, observation by observation.
    for i in (0, 7):
        one = sylva_lut.retrieve(lut, draws.isel(draw=i), SIGMA, parameter=KEY)
        assert one.estimate == pytest.approx(float(many["estimate"][i]), abs=1e-9)
        assert one.uncertainty == pytest.approx(float(many["uncertainty"][i]), abs=1e-9)


def test_the_bootstrap_agrees_with_delta_chi2(lut, observation):
    obs = noisy(observation, 1, seed=3).isel(draw=0)
    curvature = sylva_lut.retrieve(lut, obs, SIGMA, parameter=KEY)
    boot = sylva_lut.retrieve(lut, obs, SIGMA, parameter=KEY, uncertainty="bootstrap", draws=200, seed=4)
    assert boot.estimate == curvature.estimate and boot.method == "bootstrap"
    assert curvature.uncertainty / 1.5 < boot.uncertainty < 1.5 * curvature.uncertainty, (curvature, boot)


def test_observations_as_arrays_dicts_and_subsets(lut, observation):
    reference = sylva_lut.retrieve(lut, observation, SIGMA, parameter=KEY)
    as_array = sylva_lut.retrieve(lut, observation.values, SIGMA, parameter=KEY)
    assert as_array.estimate == pytest.approx(reference.estimate, abs=1e-12)
    nadir = observation.isel(view=1)
    by_dict = sylva_lut.retrieve(lut, {"nir": float(nadir.sel(band="nir")), "red": float(nadir.sel(band="red"))},
                                 {"red": SIGMA, "nir": SIGMA}, parameter=KEY, views=(0.0, 180.0))
    by_coordinate = sylva_lut.retrieve(lut, nadir, SIGMA, parameter=KEY)
    assert by_dict.terms == by_coordinate.terms == 2
    assert by_dict.estimate == pytest.approx(by_coordinate.estimate, abs=1e-12)
    nir_only = sylva_lut.retrieve(lut, observation.sel(band=["nir"]), SIGMA, parameter=KEY)
    assert nir_only.terms == 3
    # A missing value (NaN) is left out of the sum.
    holed = observation.copy()
    holed[0, 0] = np.nan
    assert sylva_lut.retrieve(lut, holed, SIGMA, parameter=KEY).terms == 5


def with_sun(lut, offset: float):
    """The LUT as if swept over sun.zenith too, [30, 50]: the second slice the first plus `offset`."""
    second = lut.copy()
    second["brf"] = lut["brf"] + offset
    both = xr.concat([lut, second], dim="sun_zenith", data_vars="all", coords="minimal", compat="override")
    both = both.assign_coords(sun_zenith=("sun_zenith", [30.0, 50.0], {"sweep_key": "sun.zenith", "units": "degree"}))
    return both.transpose(..., "band", "view")


def test_a_fixed_coordinate_off_the_grid_is_interpolated(lut, observation):
    two = with_sun(lut, 0.02)
    at_30 = sylva_lut.retrieve(lut, observation, SIGMA, parameter=KEY)
    at_40 = sylva_lut.retrieve(two, observation + 0.01, SIGMA, {"sun.zenith": 40}, parameter=KEY)
    assert at_40.estimate == pytest.approx(at_30.estimate, abs=1e-6)
    by_dimension = sylva_lut.retrieve(two, observation, SIGMA, {"sun_zenith": 30}, parameter=KEY)
    assert by_dimension.estimate == pytest.approx(at_30.estimate, abs=1e-9)


def test_a_zipped_dimension_is_fixed_by_any_of_its_keys(lut, observation):
    """A zipped group (sweep `zip: {sun.zenith: [...], sun.azimuth: [...]}`) is one dimension `zip`; each key a
    variable over it. Fixing one key interpolates along the group (its values monotonic)."""
    two = with_sun(lut, 0.02).rename(sun_zenith="zip").drop_vars("zip")
    two = two.assign(sun_zenith=("zip", [30.0, 50.0], {"sweep_key": "sun.zenith"}),
                     sun_azimuth=("zip", [170.0, 150.0], {"sweep_key": "sun.azimuth"}))
    at_30 = sylva_lut.retrieve(lut, observation, SIGMA, parameter=KEY)
    for fixed in ({"sun.zenith": 40}, {"sun.azimuth": 160}):
        r = sylva_lut.retrieve(two, observation + 0.01, SIGMA, fixed, parameter=KEY)
        assert r.estimate == pytest.approx(at_30.estimate, abs=1e-6), fixed
    with pytest.raises(ValueError, match="fixed keys 'sun.zenith' and 'sun.azimuth' both set dimension 'zip'"):
        sylva_lut.retrieve(two, observation, SIGMA, {"sun.zenith": 40, "sun.azimuth": 160}, parameter=KEY)
    with pytest.raises(ValueError, match=r"'zip' \(keys sun\.zenith, sun\.azimuth"):
        sylva_lut.retrieve(two, observation, SIGMA, parameter=KEY)

    # Views in the principal plane follow the sun's azimuth: vaa is then over (zip, view) too.
    moving = two.assign_coords(vaa=(("zip", "view"), [[(a + 180) % 360, a, a] for a in (170.0, 150.0)]))
    at_150 = observation.assign_coords(vaa=("view", [330.0, 150.0, 150.0]))
    r = sylva_lut.retrieve(moving, at_150 + 0.02, SIGMA, {"sun.azimuth": 150}, parameter=KEY)
    assert r.estimate == pytest.approx(at_30.estimate, abs=1e-6)
    moved = r"\(vza -30, vaa 330\) is not one of the LUT.s views at zip 0 \(its views move"
    with pytest.raises(ValueError, match=moved):
        sylva_lut.retrieve(moving, at_150, SIGMA, {"sun.azimuth": 160}, parameter=KEY)
    by_place = sylva_lut.retrieve(moving, at_150.drop_vars("vaa") + 0.01, SIGMA, {"sun.azimuth": 160}, parameter=KEY)
    assert by_place.estimate == pytest.approx(at_30.estimate, abs=1e-6)


def test_views_are_matched_as_directions(lut, observation):
    """A satellite's unsigned view zenith with the sensor's azimuth finds the LUT's signed one."""
    backward = observation.isel(view=[0])   # vza -30 at vaa 0: the sensor at zenith 30, azimuth 0
    unsigned = backward.assign_coords(vza=("view", [30.0]))
    a = sylva_lut.retrieve(lut, backward, SIGMA, parameter=KEY)
    b = sylva_lut.retrieve(lut, unsigned, SIGMA, parameter=KEY)
    c = sylva_lut.retrieve(lut, backward.values[:, 0], SIGMA, parameter=KEY, views=(30.0, 0.0))
    assert a.estimate == b.estimate == c.estimate


def test_errors_name_the_value(lut, observation):
    with pytest.raises(ValueError, match=r"parameter = 'scene\.random_leaves\.size' is not a dimension"):
        sylva_lut.retrieve(lut, observation, SIGMA, parameter="scene.random_leaves.size")
    with pytest.raises(ValueError, match="band 'swir' is not a band of the LUT"):
        sylva_lut.retrieve(lut, {"red": 0.05, "swir": 0.2}, SIGMA, parameter=KEY, views=1)
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        sylva_lut.retrieve(lut, [0.05, 0.3, 0.2], SIGMA, parameter=KEY, views=1)
    listed = r"view \(vza 45, vaa 180\) is not one of the LUT.s views: \(vza, vaa\) \(-30, 0\), \(0, 180\), \(30, 180\)"
    with pytest.raises(ValueError, match=listed):
        sylva_lut.retrieve(lut, observation.isel(view=[1]).assign_coords(vza=("view", [45.0])), SIGMA, parameter=KEY)
    with pytest.raises(ValueError, match="without vza/vaa"):
        sylva_lut.retrieve(lut, [0.05, 0.3], SIGMA, parameter=KEY)
    with pytest.raises(ValueError, match="sigma = -0.01"):
        sylva_lut.retrieve(lut, observation, -SIGMA, parameter=KEY)
    with pytest.raises(ValueError, match="refine = 'spline'"):
        sylva_lut.retrieve(lut, observation, SIGMA, parameter=KEY, refine="spline")
    with pytest.raises(ValueError, match="uncertainty = 'hessian'"):
        sylva_lut.retrieve(lut, observation, SIGMA, parameter=KEY, uncertainty="hessian")
    with pytest.raises(ValueError, match="retrieve takes one"):
        sylva_lut.retrieve(lut, noisy(observation, 2, seed=5), SIGMA, parameter=KEY)
    two = with_sun(lut, 0.02)
    with pytest.raises(ValueError, match=r"fixed has no value for the sweep dimension 'sun_zenith' \(keys sun\.zenith"):
        sylva_lut.retrieve(two, observation, SIGMA, parameter=KEY)
    with pytest.raises(ValueError, match=r"fixed sun\.zenith = 60 is outside the LUT's range \[30, 50\]"):
        sylva_lut.retrieve(two, observation, SIGMA, {"sun.zenith": 60}, parameter=KEY)
    with pytest.raises(ValueError, match="fixed key = 'sun.azimuth' is not a dimension"):
        sylva_lut.retrieve(two, observation, SIGMA, {"sun.zenith": 40, "sun.azimuth": 180}, parameter=KEY)
    with pytest.raises(ValueError, match="is the retrieved parameter"):
        sylva_lut.retrieve(two, observation, SIGMA, {"sun.zenith": 40, KEY: 1.0}, parameter=KEY)
