"""Look-up-table (LUT) retrieval: the value of one swept parameter (LAI, ...) that best explains observed
reflectances, from a sweep's Dataset (lut.nc, or sylva.run_sweep(...).to_xarray(); docs/lut.md).

The cost of a parameter value x is the chi-square over the observation's bands and views

    chi2(x) = sum ((brf(x) - obs) / sqrt(sigma^2 + stderr(x)^2))^2

where brf and stderr are the LUT's, taken at the observation's fixed coordinates (e.g. its sun zenith,
linear between grid values), at its views, and interpolated along the parameter between grid points
(`refine`: "linear", piecewise-linear; "cubic", a cubic Hermite curve with three-point slopes, for brf; the
stderr stays piecewise-linear; None, the grid only). sigma is the observation's noise (absolute BRF), stderr
the LUT entry's Monte Carlo standard error. The minimum is found on the grid, then by golden-section search
inside every interval between grid points (the interpolated cost of one interval is close to convex, two
neighbouring intervals together need not be), the best of them kept.

The uncertainty is the half width of the interval where chi2 <= chi2_min + 1 (one parameter, Gaussian errors:
a 68% interval; `lower`, `upper` are its ends, found by bisection on the same interpolated cost). It uses the
same variances as the cost: sigma^2 + stderr^2, the observation's noise and the LUT's. With
uncertainty="bootstrap" it is instead the standard deviation of the estimates of `draws` synthetic
observations: the LUT's reflectance at the estimate plus Gaussian noise of sigma^2 + stderr^2 (seeded).

Parameters, bands and sweep keys are named as in the experiment file (`scene.plants[0].lai`, `sun.zenith`) or
by their dimension in the Dataset (`scene_plants_0_lai`, `sun_zenith`). Errors in the arguments raise
ValueError naming the value.
"""

from __future__ import annotations

import itertools
import math
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Optional

import numpy as np

__all__ = ["Retrieval", "retrieve", "retrieve_many", "dimension_name", "parameter_grid"]

_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
_GOLDEN_STEPS = 48      # shrinks each interval by 0.618^48 = 1e-10 of its width
_BISECTION_STEPS = 48
_ANGLE_TOLERANCE_DEG = 1e-6
_VIEW_DIMS = ("band", "view", "component")


@dataclass(frozen=True)
class Retrieval:
    """One observation's retrieval.

    estimate: the parameter value of least chi-square (the parameter's units, e.g. m^2/m^2 for LAI).
    chi2: the chi-square there; terms: the number of (band, view) values in it (degrees of freedom terms - 1).
    uncertainty: one standard deviation of the estimate (see method). lower, upper: the ends of the
    chi2 <= chi2 + 1 interval (with either method). bounded: both ends were found inside the LUT's range (else
    the interval, and the uncertainty, are cut at the grid's end). at_edge: the minimum is at the first or the
    last grid value: the best value may lie outside the LUT. grid: the parameter's grid values; grid_chi2:
    chi2 at each of them. parameter: the swept key; method: "delta_chi2" or "bootstrap"; refine as given."""

    parameter: str
    estimate: float
    chi2: float
    terms: int
    uncertainty: float
    lower: float
    upper: float
    bounded: bool
    at_edge: bool
    grid: np.ndarray
    grid_chi2: np.ndarray
    method: str
    refine: Optional[str]

    @property
    def dof(self) -> int:
        return self.terms - 1


def dimension_name(key: str) -> str:
    """The Dataset dimension of a single swept key: every character that is not a letter, digit or
    underscore replaced by '_', runs of '_' collapsed, trailing '_' stripped (`scene.plants[0].lai` ->
    `scene_plants_0_lai`)."""
    return re.sub(r"_+", "_", re.sub(r"[^A-Za-z0-9_]", "_", key)).rstrip("_")


def _sweep_dims(lut) -> list:
    return [d for d in lut["brf"].dims if d not in _VIEW_DIMS]


def _key_of(lut, name: str) -> str:
    var = lut[name]
    return str(var.attrs.get("sweep_key", name))


def _keys_of_dim(lut, dim: str) -> list:
    """The swept keys along a sweep dimension (several for a zipped group), else the dimension's name."""
    keys = [_key_of(lut, n) for n in list(lut.coords) + list(lut.data_vars)
            if lut[n].dims == (dim,) and (n == dim or "sweep_key" in lut[n].attrs)]
    return keys or [dim]


def _describe(lut, dim: str) -> str:
    values = list(lut[dim].values) if dim in lut.variables else list(range(lut.sizes[dim]))
    return f"'{dim}' (keys {', '.join(_keys_of_dim(lut, dim))}; values {values})"


def _resolve_key(lut, key: str, what: str):
    """(variable name, dimension) of a swept key given as its key text, its variable or its dimension."""
    if not isinstance(key, str):
        raise ValueError(f"{what} = {key!r} is not a swept key's name (a string such as 'sun.zenith')")
    dims = _sweep_dims(lut)
    candidates = [n for n in list(lut.coords) + list(lut.data_vars) if lut[n].attrs.get("sweep_key") == key]
    for name in candidates + [key, dimension_name(key)]:
        if name in lut.variables and lut[name].ndim == 1 and lut[name].dims[0] in dims:
            return name, lut[name].dims[0]
    known = "; ".join(_describe(lut, d) for d in dims) or "none"
    raise ValueError(f"{what} = '{key}' is not a dimension of the LUT (its sweep dimensions: {known})")


def _numeric(values: np.ndarray) -> Optional[np.ndarray]:
    try:
        return np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        return None


def parameter_grid(lut, parameter: str = "scene.plants[0].lai") -> np.ndarray:
    """The parameter's grid values in the LUT, increasing."""
    lut = _dataset(lut)
    name, _ = _resolve_key(lut, parameter, "parameter")
    values = _numeric(lut[name].values)
    if values is None:
        raise ValueError(f"parameter = '{parameter}' has values that are not numbers: {list(lut[name].values)}")
    return np.sort(values)


def _dataset(lut):
    if isinstance(lut, (str, os.PathLike)):
        import xarray

        return xarray.open_dataset(lut)
    if not hasattr(lut, "data_vars") or "brf" not in lut or "stderr" not in lut:
        raise ValueError(f"lut = {type(lut).__name__}: not a LUT Dataset (needs the variables brf and stderr)")
    return lut


# --- The LUT at the observation's fixed coordinates --------------------------------------------------------


def _weights_along(coordinate: np.ndarray, value, key: str):
    """[(index, weight)] of a linear interpolation of `coordinate` (1-D) at value: exact match for text,
    linear between the neighbours for numbers (the coordinate strictly monotonic)."""
    numbers = _numeric(coordinate)
    if numbers is None or isinstance(value, str):
        matches = [i for i, c in enumerate(coordinate) if str(c) == str(value)]
        if not matches:
            raise ValueError(f"fixed {key} = {value!r} is not one of its values {list(coordinate)}")
        return [(matches[0], 1.0)]
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"fixed {key} = {value!r} is not a number (its values: {list(numbers)})") from None
    exact = np.flatnonzero(numbers == v)
    if exact.size:
        return [(int(exact[0]), 1.0)]
    steps = np.diff(numbers)
    if numbers.size < 2 or not (np.all(steps > 0) or np.all(steps < 0)):
        raise ValueError(f"fixed {key} = {v:g} is not one of its values {list(numbers)} (not monotonic: "
                         "no interpolation)")
    order = np.argsort(numbers)
    sorted_values = numbers[order]
    if not sorted_values[0] <= v <= sorted_values[-1] or not math.isfinite(v):
        raise ValueError(f"fixed {key} = {v:g} is outside the LUT's range [{sorted_values[0]:g}, "
                         f"{sorted_values[-1]:g}] (no extrapolation)")
    j = int(np.searchsorted(sorted_values, v)) - 1
    u = (v - sorted_values[j]) / (sorted_values[j + 1] - sorted_values[j])
    return [(int(order[j]), 1.0 - u), (int(order[j + 1]), u)]


def _fixed_slice(lut, parameter_dim: str, fixed: Mapping, parameter: str):
    """brf and stderr over (parameter, band, view) at the fixed coordinates: linear interpolation of both
    along each fixed dimension (the stderr of correlated neighbours, an upper bound for independent ones);
    and the indices each fixed dimension took."""
    fixed = dict(fixed or {})
    chosen = {}
    for key, value in fixed.items():
        name, dim = _resolve_key(lut, key, "fixed key")
        if dim == parameter_dim:
            raise ValueError(f"fixed key '{key}' is the retrieved parameter '{parameter}' (or zipped with it)")
        if dim in chosen:
            raise ValueError(f"fixed keys '{chosen[dim][0]}' and '{key}' both set dimension '{dim}' "
                             "(keys zipped together: give one)")
        chosen[dim] = (key, _weights_along(lut[name].values, value, key))
    brf, stderr = lut["brf"], lut["stderr"]
    for dim in _sweep_dims(lut):
        if dim == parameter_dim:
            continue
        if dim not in chosen:
            if lut.sizes[dim] == 1:
                brf, stderr = brf.isel({dim: 0}), stderr.isel({dim: 0})
                continue
            raise ValueError(f"fixed has no value for the sweep dimension {_describe(lut, dim)}: give "
                             f"fixed={{'{_keys_of_dim(lut, dim)[0]}': value}}")
        terms = chosen[dim][1]
        brf = sum(w * brf.isel({dim: i}, drop=True) for i, w in terms)
        stderr = sum(w * stderr.isel({dim: i}, drop=True) for i, w in terms)
    terms = {dim: [i for i, _ in t] for dim, (_, t) in chosen.items()}
    return brf.transpose(parameter_dim, "band", "view"), stderr.transpose(parameter_dim, "band", "view"), terms


# --- The observation: bands, views, values ------------------------------------------------------------------


def _view_tables(lut, parameter_dim: str, terms: dict) -> list:
    """[(vza, vaa, where)]: the LUT's views (1-D, degrees) in each slice a retrieval reads. vza and vaa are over
    `view` alone, or also over sweep dimensions when the views move with them (a plane that follows a swept
    sun azimuth): then one table per combination of the fixed dimensions' indices."""
    import xarray

    vza, vaa = xarray.broadcast(lut["vza"], lut["vaa"])
    dims = [d for d in vza.dims if d != "view"]
    for d in dims:
        if d not in terms:   # the parameter's dimension, or a dimension of one value
            first = vza.isel({d: 0}), vaa.isel({d: 0})
            if not (np.allclose(vza, first[0]) and np.allclose(vaa, first[1])):
                raise ValueError(f"the LUT's views change along its dimension '{d}': a retrieval along "
                                 f"'{parameter_dim}' needs the same views at every value")
            vza, vaa = first
    tables = []
    for corner in itertools.product(*[[(d, i) for i in terms[d]] for d in dims if d in terms]):
        where = dict(corner)
        tables.append((np.atleast_1d(np.asarray(vza.isel(where).values, dtype=np.float64)),
                       np.atleast_1d(np.asarray(vaa.isel(where).values, dtype=np.float64)),
                       ", ".join(f"{d} {i}" for d, i in corner)))
    return tables


def _view_index(lut_vza, lut_vaa, vza: float, vaa: Optional[float], where: str) -> int:
    """The LUT's view in the direction (|vza|, vaa): vaa is the sensor's azimuth, so a signed view zenith
    (brf.nc's) and an unsigned one (a satellite's) match alike; at nadir the azimuth does not matter. Without
    vaa, the LUT's signed vza (the position in its plane)."""
    if vaa is None:
        same = np.abs(lut_vza - vza) <= _ANGLE_TOLERANCE_DEG
    else:
        same = np.abs(np.abs(lut_vza) - abs(vza)) <= _ANGLE_TOLERANCE_DEG
        if abs(vza) > _ANGLE_TOLERANCE_DEG:
            same &= np.abs((lut_vaa - vaa + 180.0) % 360.0 - 180.0) <= _ANGLE_TOLERANCE_DEG
    found = np.flatnonzero(same)
    if found.size > 1 and abs(vza) <= _ANGLE_TOLERANCE_DEG:
        found = found[:1]   # nadir in several planes: one direction
    if found.size != 1:
        listed = ", ".join(f"({z:g}, {a:g})" for z, a in zip(lut_vza, lut_vaa))
        what = f"(vza {vza:g}, vaa {vaa:g})" if vaa is not None else f"vza {vza:g}"
        problem = "is not one of" if found.size == 0 else "matches several of"
        at = (f" at {where} (its views move with the sweep: give the signed vza alone, the view's place in its "
              "plane, or views= indices)") if where else ""
        raise ValueError(f"the observation's view {what} {problem} the LUT's views{at}: (vza, vaa) {listed}")
    return int(found[0])


def _view_indices(tables: list, specs: list) -> list:
    """The LUT view index of each of the observation's views (an index, or a direction matched in every
    table, which must agree)."""
    out = []
    for spec in specs:
        if spec[0] == "index":
            out.append(spec[1])
            continue
        found = {_view_index(vza, vaa, spec[1], spec[2], where) for vza, vaa, where in tables}
        if len(found) != 1:
            raise ValueError(f"the observation's view (vza {spec[1]:g}, vaa {spec[2]:g}) is a different LUT view "
                             f"in the slices it interpolates between ({', '.join(t[2] for t in tables)}): the "
                             "views move with the sweep; give vza alone (its signed zenith in the plane) or views=")
        out.append(found.pop())
    if len(set(out)) != len(out):
        raise ValueError(f"the observation's views repeat a LUT view: indices {out}")
    return out


def _views_argument(lut, views) -> list:
    """The specs of `views`: an index, a (vza, vaa) tuple, or a list of either."""
    if isinstance(views, (int, np.integer, tuple)):
        views = [views]
    out = []
    n = lut.sizes["view"]
    for v in views:
        if isinstance(v, (int, np.integer)):
            if not 0 <= int(v) < n:
                raise ValueError(f"views: view index {int(v)} is outside the LUT's {n} views")
            out.append(("index", int(v)))
        elif isinstance(v, (tuple, list)) and len(v) == 2:
            out.append(("direction", float(v[0]), float(v[1])))
        else:
            raise ValueError(f"views: {v!r} is neither a view index nor a (vza, vaa) pair in degrees")
    return out


def _band_indices(lut, bands) -> list:
    names = [str(b) for b in lut["band"].values]
    out = []
    for b in bands:
        if str(b) not in names:
            raise ValueError(f"the observation's band '{b}' is not a band of the LUT ({', '.join(names)})")
        out.append(names.index(str(b)))
    if len(set(out)) != len(out):
        raise ValueError(f"the observation lists a band twice: {list(bands)}")
    return out


def _observation(lut, observed, views):
    """(values over (obs, band, view), observation dims and their coords, band indices, view specs: ("index", i)
    or ("direction", vza, vaa or None), matched to the LUT's views slice by slice in _slices)."""
    import xarray

    n_bands, n_views = lut.sizes["band"], lut.sizes["view"]
    band_names = [str(b) for b in lut["band"].values]
    if isinstance(observed, Mapping):
        bands = list(observed)
        rows = [np.atleast_1d(np.asarray(observed[b], dtype=np.float64)) for b in bands]
        if len({r.shape for r in rows}) != 1 or rows[0].ndim != 1:
            raise ValueError(f"observed: the bands' values differ in shape ({[r.shape for r in rows]}): give one "
                             "number a band, or one a view for every band")
        values = np.stack(rows)
        per_view = values.shape[1] > 1 or views is not None
        observed = xarray.DataArray(values if per_view else values[:, 0],
                                    dims=("band", "view") if per_view else ("band",), coords={"band": bands})
    if not isinstance(observed, xarray.DataArray):
        values = np.asarray(observed, dtype=np.float64)
        views_given = len(_views_argument(lut, views)) if views is not None else n_views
        def lead(k):   # the leading axes: observations
            return tuple(f"observation_{i}" for i in range(values.ndim - k))

        if values.ndim >= 2 and values.shape[-2:] == (n_bands, views_given):
            dims = lead(2) + ("band", "view")
        elif values.ndim >= 1 and values.shape[-1] == n_bands:
            dims = lead(1) + ("band",)
        else:
            raise ValueError(f"observed has shape {values.shape}: a numpy observation's last axes are the LUT's "
                             f"{n_bands} bands ({', '.join(band_names)}) and, if it has them, its {views_given} views; "
                             "or pass a DataArray with a band coordinate, or a dict keyed by band")
        observed = xarray.DataArray(values, dims=dims, coords={"band": band_names})
    if "band" not in observed.dims:
        raise ValueError(f"observed has dimensions {observed.dims}: it needs a 'band' dimension")
    if "band" not in observed.coords:
        if observed.sizes["band"] != n_bands:
            raise ValueError(f"observed has {observed.sizes['band']} bands without names; the LUT has {n_bands}")
        observed = observed.assign_coords(band=band_names)
    band_idx = _band_indices(lut, [str(b) for b in observed["band"].values])
    if "view" not in observed.dims:
        observed = observed.expand_dims("view", axis=-1)
    if views is not None:
        view_specs = _views_argument(lut, views)
    elif "vza" in observed.coords:
        vza = np.atleast_1d(np.asarray(observed["vza"].values, dtype=np.float64))
        vaa = (np.atleast_1d(np.asarray(observed["vaa"].values, dtype=np.float64)) if "vaa" in observed.coords
               else [None] * vza.size)
        view_specs = [("direction", float(z), None if a is None else float(a)) for z, a in zip(vza, vaa)]
    elif observed.sizes["view"] == n_views:
        view_specs = [("index", v) for v in range(n_views)]
    else:
        raise ValueError(f"observed has {observed.sizes['view']} view(s) without vza/vaa coordinates and the LUT has "
                         f"{n_views}: say which with views=[index or (vza, vaa), ...]")
    if len(view_specs) != observed.sizes["view"]:
        raise ValueError(f"views gives {len(view_specs)} views for an observation of {observed.sizes['view']}")
    extra = [d for d in observed.dims if d not in ("band", "view")]
    observed = observed.transpose(*extra, "band", "view")
    shape = tuple(observed.sizes[d] for d in extra)
    coords = {d: observed[d] for d in extra if d in observed.coords}
    values = np.asarray(observed.values, dtype=np.float64).reshape((-1, len(band_idx), len(view_specs)))
    return values, (extra, shape, coords), band_idx, view_specs


def _per_observation(value, extra, shape, band_names, n_views, what: str) -> np.ndarray:
    """sigma (a number, {band: value}, an array or a DataArray) broadcast to (obs, band, view)."""
    import xarray

    if isinstance(value, Mapping):
        missing = [b for b in band_names if b not in value]
        if missing:
            raise ValueError(f"{what} has no value for band '{missing[0]}' (its keys: {list(value)})")
        unknown = [b for b in value if b not in band_names]
        if unknown:
            raise ValueError(f"{what} names band '{unknown[0]}', which the observation does not have ({band_names})")
        value = xarray.DataArray([float(value[b]) for b in band_names], dims=("band",), coords={"band": band_names})
    if isinstance(value, xarray.DataArray):
        value = value.reset_coords(drop=True)
        if "band" in value.indexes:
            value = value.sel(band=band_names).drop_vars("band")
        target = xarray.DataArray(np.zeros(shape + (len(band_names), n_views)), dims=(*extra, "band", "view"))
        try:
            array = (target + value).transpose(*extra, "band", "view").values
        except ValueError as e:
            raise ValueError(f"{what} (a DataArray over {value.dims}) does not broadcast against the "
                             f"observation's {(*extra, 'band', 'view')}: {e}") from None
        except KeyError:
            raise ValueError(f"{what} names bands the observation does not all have ({band_names})") from None
    else:
        array = np.asarray(value, dtype=np.float64)
        if array.ndim == 1 and array.size == len(band_names):
            array = array[:, None]
        try:
            array = np.broadcast_to(array, shape + (len(band_names), n_views))
        except ValueError:
            raise ValueError(f"{what} has shape {np.shape(value)}: not one number, one per band "
                             f"({len(band_names)}) or one per band and view") from None
    return np.asarray(array, dtype=np.float64).reshape((-1, len(band_names), n_views))


# --- The cost and its minimisation, vectorised over observations and intervals -----------------------------


class _Cost:
    """chi2 of observations o at parameter positions (interval j, fraction u in [0, 1]).

    model, slope, error: (groups, grid, terms); group[o] picks an observation's LUT slice; y, variance
    (sigma^2), weight (1 for a value, 0 for a missing one): (obs, terms)."""

    def __init__(self, grid, model, error, group, y, variance, weight, refine):
        self.grid, self.model, self.error, self.group = grid, model, error, group
        self.y, self.variance, self.weight, self.refine = y, variance, weight, refine
        self.width = np.diff(grid)
        if refine == "cubic":
            self.slope = np.gradient(model, grid, axis=1, edge_order=2) if grid.size > 2 else \
                np.repeat((model[:, 1:] - model[:, :1]) / self.width[0], 2, axis=1)

    def model_at(self, j, u):
        """(brf, stderr) of the LUT, (obs, ..., terms), with j, u of shape (obs, ...)."""
        o = np.arange(self.y.shape[0]).reshape((-1,) + (1,) * (j.ndim - 1))
        g = self.group[o]
        t = u[..., None]
        m0, m1 = self.model[g, j], self.model[g, j + 1]
        if self.refine == "cubic":   # cubic Hermite basis on the interval, slopes scaled by its width
            h = self.width[j][..., None]
            t2, t3 = t * t, t * t * t
            m = ((2 * t3 - 3 * t2 + 1) * m0 + (t3 - 2 * t2 + t) * h * self.slope[g, j]
                 + (-2 * t3 + 3 * t2) * m1 + (t3 - t2) * h * self.slope[g, j + 1])
        else:
            m = m0 + t * (m1 - m0)
        return m, self.error[g, j] + t * (self.error[g, j + 1] - self.error[g, j])

    def at(self, j, u):
        """chi2 with j, u of shape (obs, ...) (broadcast), for the observations in order."""
        m, e = self.model_at(j, u)
        yb = self.y.reshape(self.y.shape[:1] + (1,) * (j.ndim - 1) + self.y.shape[1:])
        vb = self.variance.reshape(yb.shape)
        wb = self.weight.reshape(yb.shape)
        return np.sum(wb * (m - yb) ** 2 / (vb + e * e), axis=-1)

    def at_value(self, x):
        """chi2 at parameter values x (obs,), inside the grid."""
        j = np.clip(np.searchsorted(self.grid, x, side="right") - 1, 0, self.grid.size - 2)
        u = np.clip((x - self.grid[j]) / self.width[j], 0.0, 1.0)
        return self.at(j, u)

    def on_grid(self):
        """chi2 at every grid value: (obs, grid)."""
        n = self.grid.size
        j = np.broadcast_to(np.minimum(np.arange(n), n - 2), (self.y.shape[0], n))
        u = np.broadcast_to((np.arange(n) == n - 1).astype(np.float64), (self.y.shape[0], n))
        return self.at(j, u)


def _golden_minimum(cost: _Cost):
    """(j, u, chi2) of the least chi2 over every interval, golden section in each."""
    n_obs, n_seg = cost.y.shape[0], cost.grid.size - 1
    j = np.broadcast_to(np.arange(n_seg), (n_obs, n_seg))
    a, b = np.zeros((n_obs, n_seg)), np.ones((n_obs, n_seg))
    c, d = b - _GOLDEN * (b - a), a + _GOLDEN * (b - a)
    fc, fd = cost.at(j, c), cost.at(j, d)
    for _ in range(_GOLDEN_STEPS):
        left = fc < fd   # the minimum is in [a, d]
        b = np.where(left, d, b)
        a = np.where(left, a, c)
        d_new = np.where(left, c, a + _GOLDEN * (b - a))
        c_new = np.where(left, b - _GOLDEN * (b - a), d)
        f_new = cost.at(j, np.where(left, c_new, d_new))
        fc, fd = np.where(left, f_new, fd), np.where(left, fc, f_new)
        c, d = c_new, d_new
    u = np.where(fc < fd, c, d)
    # The interval's ends are candidates too (golden section never evaluates them).
    candidates = np.concatenate([u, np.zeros((n_obs, 1)), np.ones((n_obs, 1))], axis=1)
    seg = np.concatenate([j, np.zeros((n_obs, 1), int), np.full((n_obs, 1), n_seg - 1)], axis=1)
    f = cost.at(seg, candidates)
    best = np.argmin(f, axis=1)
    rows = np.arange(n_obs)
    return seg[rows, best], candidates[rows, best], f[rows, best]


def _crossing(cost: _Cost, x_min, target, side: int, grid_chi2):
    """The parameter where chi2 first reaches target from x_min toward side (+1 up, -1 down), by bisection
    between x_min (or the last grid value below target) and the first grid value at or above it; the grid's end
    and bounded False when none is."""
    grid = cost.grid
    n = grid.size
    above = grid_chi2 >= target[:, None]
    beyond = (grid[None, :] > x_min[:, None]) if side > 0 else (grid[None, :] < x_min[:, None])
    candidates = above & beyond
    if side > 0:
        first = np.where(candidates.any(axis=1), np.argmax(candidates, axis=1), -1)
    else:
        last = n - 1 - np.argmax(candidates[:, ::-1], axis=1)
        first = np.where(candidates.any(axis=1), last, -1)
    bounded = first >= 0
    end = np.where(bounded, grid[np.maximum(first, 0)], grid[-1] if side > 0 else grid[0])
    inner = np.where(bounded, grid[np.clip(first - side, 0, n - 1)], x_min)
    start = np.where(side * (inner - x_min) > 0, inner, x_min)
    lo, hi = start.copy(), end.copy()   # cost(lo) < target <= cost(hi)
    for _ in range(_BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        up = cost.at_value(mid) >= target
        hi = np.where(up, mid, hi)
        lo = np.where(up, lo, mid)
    return np.where(bounded, 0.5 * (lo + hi), end), bounded


def _minimise(cost: _Cost):
    grid_chi2 = cost.on_grid()
    best_grid = np.argmin(grid_chi2, axis=1)
    rows = np.arange(grid_chi2.shape[0])
    if cost.refine is None:
        x = cost.grid[best_grid]
        chi2 = grid_chi2[rows, best_grid]
    else:
        j, u, chi2 = _golden_minimum(cost)
        x = cost.grid[j] + u * cost.width[j]
        worse = grid_chi2[rows, best_grid] < chi2   # the refinement never loses to the grid
        x = np.where(worse, cost.grid[best_grid], x)
        chi2 = np.where(worse, grid_chi2[rows, best_grid], chi2)
    return x, chi2, grid_chi2, best_grid


def _interval(cost: _Cost, x, chi2, grid_chi2):
    if cost.refine is None:
        cost = _Cost(cost.grid, cost.model, cost.error, cost.group, cost.y, cost.variance, cost.weight, "linear")
    lower, lower_ok = _crossing(cost, x, chi2 + 1.0, -1, grid_chi2)
    upper, upper_ok = _crossing(cost, x, chi2 + 1.0, +1, grid_chi2)
    return lower, upper, lower_ok & upper_ok


_REFINES = ("linear", "cubic", None)
_METHODS = ("delta_chi2", "bootstrap")


def retrieve_many(lut, observed, sigma, fixed: Optional[Mapping] = None,
                  parameter: str = "scene.plants[0].lai", *, views=None, refine: Optional[str] = "linear",
                  uncertainty: str = "delta_chi2", draws: int = 200, seed: int = 0):
    """Retrieves the parameter for many observations at once; returns an xarray Dataset over the
    observations' dimensions with `estimate`, `chi2`, `terms`, `uncertainty`, `lower`, `upper`, `bounded`,
    `at_edge` (as Retrieval's fields) and `grid_chi2` (over an extra dimension `grid`).

    lut: a LUT Dataset (lut.nc's schema: brf and stderr over the sweep's dimensions, band and view; vza, vaa)
    or the path of a lut.nc.
    observed: BRF values, absolute. An xarray DataArray with a `band` dimension (its coordinate the band
    names: any of the LUT's, in any order), optionally `view` (with `vza` and `vaa` coordinates in degrees,
    each matched to one of the LUT's views as a direction, |vza| and the sensor's azimuth vaa; with vza alone,
    the LUT's signed vza: the view's place in its plane, for views that move with an interpolated sun
    azimuth), and any other dimensions, one retrieval per element of them
    (pixels: `y`, `x`). Or a numpy array whose last axes are the LUT's bands (and views), in the LUT's
    order, the leading ones the observations; or a dict {band: value or values per view}. NaN values are
    left out of the sum (a missing band of one pixel).
    sigma: the observation's noise, one standard deviation, absolute BRF: one number, a dict {band: sigma},
    an array per band (and view), or a DataArray broadcast against observed. Must be >= 0.
    fixed: {key: value} for every sweep dimension other than the parameter's that has more than one value
    (`{'sun.zenith': 38.2}`); a number off the grid is interpolated linearly between its neighbours (no
    extrapolation), text must match. A value may be a DataArray over observed's dimensions (each pixel its
    sun), or an array over the observations.
    parameter: the swept key to retrieve (`scene.plants[0].lai`) or its dimension name.
    views: the LUT views of an observation without vza/vaa coordinates: indices or (vza, vaa) pairs, one
    per view of observed; by default the LUT's views when observed has as many, else ValueError.
    refine: "linear", "cubic" or None (see the module's docstring). uncertainty: "delta_chi2" or "bootstrap"
    (with `draws` synthetic observations from numpy's default_rng(seed)).
    Raises ValueError naming the offending value: a parameter that is not a sweep dimension (or not
    numbers), an observation's band or view the LUT does not have, a missing or out-of-range fixed value."""
    import xarray

    if refine not in _REFINES:
        raise ValueError(f"refine = {refine!r} is not one of 'linear', 'cubic', None")
    if uncertainty not in _METHODS:
        raise ValueError(f"uncertainty = {uncertainty!r} is not one of {', '.join(map(repr, _METHODS))}")
    lut = _dataset(lut)
    key, parameter_dim, order, grid = _parameter(lut, parameter)
    y, (extra, shape, coords), band_idx, view_specs = _observation(lut, observed, views)
    band_names = [str(lut["band"].values[b]) for b in band_idx]
    s = _per_observation(sigma, extra, shape, band_names, len(view_specs), "sigma")
    if not np.all(np.isfinite(s)) or np.any(s < 0):
        raise ValueError(f"sigma = {s[~(np.isfinite(s) & (s >= 0))].flat[0]} is not a finite number >= 0")
    model, error, group = _slices(lut, fixed, (extra, shape), (parameter, parameter_dim, order), band_idx, view_specs)

    n_obs = y.shape[0]
    values = y.reshape(n_obs, -1)
    weight = np.isfinite(values).astype(np.float64)
    variance = s.reshape(n_obs, -1) ** 2
    if np.any((variance[:, None, :] + error[group] ** 2 <= 0) & (weight[:, None, :] > 0)):
        raise ValueError("sigma = 0 where the LUT's stderr is 0 too: the chi-square would divide by zero")
    cost = _Cost(grid, model, error, group, np.where(weight > 0, values, 0.0), variance, weight, refine)
    x, chi2, grid_chi2, best_grid = _minimise(cost)
    lower, upper, bounded = _interval(cost, x, chi2, grid_chi2)
    spread = 0.5 * (upper - lower) if uncertainty == "delta_chi2" else _bootstrap(cost, x, draws, seed)

    def over(v, attrs, more=()):
        return (*extra, *more), np.asarray(v).reshape(shape + tuple(grid.size for _ in more)), attrs

    data = {
        "estimate": over(x, {"long_name": f"retrieved {key}", "sweep_key": key}),
        "chi2": over(chi2, {"long_name": "chi-square at the estimate", "units": "1"}),
        "terms": over(weight.sum(axis=1).astype(int), {"long_name": "band and view values in the chi-square"}),
        "uncertainty": over(spread, {"long_name": f"one standard deviation of the estimate ({uncertainty})"}),
        "lower": over(lower, {"long_name": "lower end of chi2 <= chi2 at the estimate + 1"}),
        "upper": over(upper, {"long_name": "upper end of chi2 <= chi2 at the estimate + 1"}),
        "bounded": over(bounded, {"long_name": "both ends inside the grid"}),
        "at_edge": over((best_grid == 0) | (best_grid == grid.size - 1),
                        {"long_name": "the grid's least chi-square at its first or last value"}),
        "grid_chi2": over(grid_chi2, {"long_name": "chi-square at each grid value"}, ("grid",)),
    }
    return xarray.Dataset(data, coords={**coords, "grid": ("grid", grid, {"sweep_key": key})},
                          attrs={"parameter": key, "refine": str(refine), "uncertainty": uncertainty})


def _parameter(lut, parameter: str):
    """(key, dimension, the order that sorts its values, its grid increasing) of the retrieved parameter."""
    name, dim = _resolve_key(lut, parameter, "parameter")
    coordinate = _numeric(lut[name].values)
    if coordinate is None:
        raise ValueError(f"parameter = '{parameter}' has values that are not numbers: {list(lut[name].values)}")
    if coordinate.size < 2:
        raise ValueError(f"parameter = '{parameter}' has {coordinate.size} value in the LUT: a retrieval needs 2")
    order = np.argsort(coordinate, kind="stable")
    grid = coordinate[order]
    if np.any(np.diff(grid) <= 0) or not np.all(np.isfinite(grid)):
        raise ValueError(f"parameter = '{parameter}' repeats a value or is not finite: {list(coordinate)}")
    return _key_of(lut, name), dim, order, grid


def _slices(lut, fixed, observations, parameter, band_idx, view_specs):
    """(model, error, group): brf and stderr over (slice, grid, terms), one slice per distinct combination of
    fixed values (its views matched to the observation's there), and each observation's slice."""
    import xarray

    extra, shape = observations
    parameter, parameter_dim, order = parameter
    n_obs = int(np.prod(shape, dtype=int))
    fixed = dict(fixed or {})
    columns = []
    for v in fixed.values():
        if isinstance(v, xarray.DataArray):
            v = v.broadcast_like(xarray.DataArray(np.zeros(shape), dims=extra)).transpose(*extra).values
        if np.ndim(v) > 0 and not isinstance(v, str):
            columns.append(np.broadcast_to(np.asarray(v), shape).reshape(-1))
        else:
            columns.append(np.full(n_obs, v, dtype=object))
    combos = list(zip(*columns)) if columns else [()] * n_obs
    index = {}
    group = np.asarray([index.setdefault(c, len(index)) for c in combos], dtype=int)
    models, errors = [], []
    for combo in index:
        brf, stderr, terms = _fixed_slice(lut, parameter_dim, dict(zip(fixed, combo)), parameter)
        view_idx = _view_indices(_view_tables(lut, parameter_dim, terms), view_specs)
        for values, out in ((brf, models), (stderr, errors)):
            out.append(np.asarray(values.values)[order][:, band_idx][:, :, view_idx].reshape(order.size, -1))
    return np.stack(models), np.stack(errors), group


def _bootstrap(cost: _Cost, x, draws: int, seed: int):
    """Standard deviation of the estimates of `draws` synthetic observations per observation: the LUT at x
    plus Gaussian noise of variance sigma^2 + stderr^2 (the parametric bootstrap)."""
    if int(draws) < 2:
        raise ValueError(f"draws = {draws}: the bootstrap needs at least 2")
    draws = int(draws)
    n_obs = x.size
    j = np.clip(np.searchsorted(cost.grid, x, side="right") - 1, 0, cost.grid.size - 2)
    m, e = cost.model_at(j, np.clip((x - cost.grid[j]) / cost.width[j], 0.0, 1.0))
    g = cost.group
    rng = np.random.default_rng(seed)
    noise = rng.standard_normal((draws,) + m.shape) * np.sqrt(cost.variance + e * e)
    y = (m[None] + noise).reshape(draws * n_obs, -1)
    many = _Cost(cost.grid, cost.model, cost.error, np.tile(g, draws), y, np.tile(cost.variance, (draws, 1)),
                 np.tile(cost.weight, (draws, 1)), cost.refine)
    estimates, _, _, _ = _minimise(many)
    return estimates.reshape(draws, n_obs).std(axis=0, ddof=1)


def retrieve(lut, observed, sigma, fixed: Optional[Mapping] = None, parameter: str = "scene.plants[0].lai", *,
             views=None, refine: Optional[str] = "linear", uncertainty: str = "delta_chi2", draws: int = 200,
             seed: int = 0) -> Retrieval:
    """Retrieves the parameter from one observation: a Retrieval (estimate, chi2, uncertainty, ...).

    observed is one observation: a DataArray over `band` (and `view`, with `vza`, `vaa`), an array over the
    LUT's bands (and views), or a dict {band: value}; the other arguments are retrieve_many's. E.g.

        lut = xarray.open_dataset("out/lut.nc")
        obs = xarray.open_dataset("obs/brf.nc")["brf"]          # a separate run, bands x views
        r = sylva.lut.retrieve(lut, obs, sigma=0.005, fixed={"sun.zenith": 40})
        r.estimate, r.uncertainty
    """
    ds = retrieve_many(lut, observed, sigma, fixed, parameter, views=views, refine=refine,
                       uncertainty=uncertainty, draws=draws, seed=seed)
    extra = [d for d in ds["estimate"].dims]
    if any(ds.sizes[d] != 1 for d in extra):
        raise ValueError(f"observed holds {int(np.prod([ds.sizes[d] for d in extra]))} observations over {extra}: "
                         "retrieve takes one (retrieve_many takes many)")
    one = ds.squeeze([d for d in extra]) if extra else ds
    return Retrieval(parameter=ds.attrs["parameter"], estimate=float(one["estimate"]), chi2=float(one["chi2"]),
                     terms=int(one["terms"]), uncertainty=float(one["uncertainty"]), lower=float(one["lower"]),
                     upper=float(one["upper"]), bounded=bool(one["bounded"]), at_edge=bool(one["at_edge"]),
                     grid=np.asarray(ds["grid"].values), grid_chi2=np.asarray(one["grid_chi2"].values),
                     method=uncertainty, refine=refine)
