"""Result containers of sylva runs: numpy arrays with their coordinates and units.

Every array follows the experiment's band order (Experiment.band_names) and view order (the views of
its sensor). Angles are in degrees: vza_deg is the signed view zenith (vza > 0 at the plane's azimuth; in
the principal plane the sun's side, backscatter), vaa_deg the sensor's azimuth in [0, 360), clockwise
from north (+y) toward east (+x). Irradiance in W/m^2, flux in W, areas in m^2, lengths in m.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field, fields
from typing import Optional

import numpy as np

from . import _sylva


def _build(cls, d: dict, **extra):
    """A dataclass from the binding's dict (keys are the field names), ignoring fields it lacks."""
    names = {f.name for f in fields(cls)}
    values = {k: v for k, v in d.items() if k in names}
    values.update(extra)
    for f in fields(cls):
        values.setdefault(f.name, None)
    return cls(**values)


def _xarray():
    """The xarray module, or an ImportError that says where to get it."""
    try:
        import xarray
    except ImportError:
        raise ImportError("to_xarray() needs xarray: on Debian `apt-get install python3-xarray` "
                          "(and python3-netcdf4 to open brf.nc with xarray.open_dataset)") from None
    return xarray


# The metadata of brf.nc (src/sylva/experiment/output/netcdf_output.cpp writes the same; python/tests/test_netcdf.py
# holds the two equal). `coordinates` goes to a variable's encoding, where xarray.open_dataset puts it.
_BRF_COORDINATES = "band wavelength vza vaa"
_BAND_COORDINATES = "band wavelength"
_COMPONENT_COORDINATES = "component band wavelength"


def _variable(xr, dims, values, long_name, units, coordinates):
    v = xr.Variable(dims, np.asarray(values, dtype=np.float64), {"long_name": long_name, "units": units})
    v.encoding["coordinates"] = coordinates
    return v


def _band_coordinates(band, wavelength_nm) -> dict:
    return {
        "band": ("band", list(band), {"long_name": "spectral band"}),
        "wavelength": ("band", np.asarray(wavelength_nm, dtype=np.float64),
                       {"long_name": "centre wavelength of the band", "standard_name": "radiation_wavelength",
                        "units": "nm"}),
    }


def _brf_kind(quantity: str) -> str:
    return ("hemispherical-directional reflectance factor (HDRF)" if quantity == "HDRF"
            else "bidirectional reflectance factor (BRF)")


class _BandIndexed:
    band: list

    def band_index(self, name: str) -> int:
        """Index of the band called `name` (raises KeyError)."""
        try:
            return self.band.index(name)
        except ValueError:
            raise KeyError(f"no band '{name}' (bands: {', '.join(self.band)})") from None


@dataclass(eq=False)
class ViewFractions:
    """Fractions of each view's rays that see sunlit or shaded leaves and soil, or nothing ('other':
    the sky or lost); arrays of shape (views,), summing to 1 per view. Zero for photon tracing, which
    does not trace view rays."""

    sunlit_leaf: np.ndarray
    shaded_leaf: np.ndarray
    sunlit_soil: np.ndarray
    shaded_soil: np.ndarray
    other: np.ndarray


@dataclass(eq=False)
class BrfTable(_BandIndexed):
    """The canopy BRF (the HDRF when the sky has a diffuse fraction) per band and view.

    band: band names; wavelength_nm: (bands,) centre wavelengths, nm; vza_deg, vaa_deg: (views,) signed
    view zenith and sensor azimuth, degrees. brf, standard_error, single_leaf, single_soil, multiple:
    (bands, views) float64, dimensionless; brf = single_leaf + single_soil + multiple; standard_error is
    the spread of the sensor's independent batches. This is brf.csv as arrays: row (b, v) of the file
    is band b, view v. quantity: "BRF", or "HDRF" when the sky has a diffuse fraction.
    """

    band: list
    wavelength_nm: np.ndarray
    vza_deg: np.ndarray
    vaa_deg: np.ndarray
    brf: np.ndarray
    standard_error: np.ndarray
    single_leaf: np.ndarray
    single_soil: np.ndarray
    multiple: np.ndarray
    fractions: Optional[ViewFractions] = None
    quantity: str = "BRF"

    def __getitem__(self, band: str) -> np.ndarray:
        """The BRF of one band over the views, shape (views,)."""
        return self.brf[self.band_index(band)]

    def to_xarray(self):
        """The table as an xarray.Dataset with the dimensions (band, view), coordinates (band, wavelength,
        vza, vaa), variables (brf, stderr, single_leaf, single_soil, multiple) and their attributes of
        brf.nc (docs/formats.md); RunResult.to_xarray adds the energy budget and the run's attributes.
        Raises ImportError when xarray is not installed."""
        xr = _xarray()
        coords = _band_coordinates(self.band, self.wavelength_nm)
        coords["vza"] = ("view", np.asarray(self.vza_deg, dtype=np.float64), {
            "long_name": "signed view zenith angle: > 0 toward the azimuth of the view's plane (in the principal "
                         "plane the sun's side, backscatter), < 0 opposite", "units": "degree"})
        coords["vaa"] = ("view", np.asarray(self.vaa_deg, dtype=np.float64), {
            "long_name": "sensor azimuth angle, clockwise from north (+y) toward east (+x), in [0, 360)",
            "standard_name": "sensor_azimuth_angle", "units": "degree"})
        parts = {
            "brf": (self.brf, f"canopy {_brf_kind(self.quantity)}: pi L / E_h"),
            "stderr": (self.standard_error, "standard error of brf"),
            "single_leaf": (self.single_leaf, "part of brf: the direct sun scattered once by anything that is not "
                                              "ground (leaves, bark, crown facets)"),
            "single_soil": (self.single_soil, "part of brf: the direct sun scattered once by the ground"),
            "multiple": (self.multiple, "part of brf: light scattered two or more times, and sky light scattered once"),
        }
        data = {name: _variable(xr, ("band", "view"), values, long_name, "1", _BRF_COORDINATES)
                for name, (values, long_name) in parts.items()}
        return xr.Dataset(data, coords=coords, attrs={"Conventions": "CF-1.10"})


@dataclass(eq=False)
class EnergyBudget(_BandIndexed):
    """Fluxes over the tile per band, W (irradiance times area): nominal_incident (E_h times the tile
    area), incident (what reaches patches from the sun and sky), reflected (out through the top), lost
    (through the bottom), unconverged (left in the last order), all (bands,); absorbed (components,
    bands), W, and absorbed_fraction = absorbed / incident (fAPAR of leaves in PAR bands); albedo =
    reflected / incident, (bands,); closure = incident - (absorbed + reflected + lost + unconverged), W.
    Photon runs add albedo_stderr (bands,) and absorbed_stderr (components, bands)."""

    band: list
    components: list
    nominal_incident: np.ndarray
    incident: np.ndarray
    reflected: np.ndarray
    lost: np.ndarray
    unconverged: np.ndarray
    absorbed: np.ndarray
    absorbed_fraction: np.ndarray
    albedo: np.ndarray
    closure: np.ndarray
    albedo_stderr: Optional[np.ndarray] = None
    absorbed_stderr: Optional[np.ndarray] = None

    def to_xarray(self, wavelength_nm):
        """The budget as brf.nc holds it, an xarray.Dataset over (component, band): incident and
        nominal_incident in W; albedo, absorbed (the absorbed_fraction here), lost, unconverged and closure
        as fractions of incident; albedo_stderr and absorbed_stderr for photon runs. wavelength_nm: the
        bands' centres (Experiment.wavelength_nm). Raises ImportError when xarray is not installed."""
        xr = _xarray()
        coords = _band_coordinates(self.band, wavelength_nm)
        coords["component"] = ("component", list(self.components), {"long_name": "scene component"})

        def band(values, long_name, units="1"):
            return _variable(xr, ("band",), values, long_name, units, _BAND_COORDINATES)

        def per_component(values, long_name):
            return _variable(xr, ("component", "band"), values, long_name, "1", _COMPONENT_COORDINATES)

        data = {
            "incident": band(self.incident, "flux reaching the scene's surfaces from the sun and sky", "W"),
            "nominal_incident": band(self.nominal_incident,
                                     "horizontal irradiance at the top of the canopy times the tile's area", "W"),
            "albedo": band(self.albedo, "flux leaving through the top of the canopy / incident"),
            "absorbed": per_component(self.absorbed_fraction, "flux absorbed by the component / incident"),
            "lost": band(self.lost / self.incident, "flux leaving through the bottom of the scene / incident"),
            "unconverged": band(self.unconverged / self.incident,
                                "flux not followed further (the last order's emission, cut paths) / incident"),
            "closure": band(self.closure / self.incident,
                            "(incident - absorbed - reflected - lost - unconverged) / incident"),
        }
        if self.albedo_stderr is not None:
            data["albedo_stderr"] = band(self.albedo_stderr, "standard error of albedo")
            data["absorbed_stderr"] = per_component(self.absorbed_stderr, "standard error of absorbed")
        return xr.Dataset(data, coords=coords, attrs={"Conventions": "CF-1.10"})


@dataclass(eq=False)
class PatchResults(_BandIndexed):
    """Per-patch results, indexed by patch id (the scene's order), as patches.csv holds them.

    irradiance: (patches, 2, bands), W/m^2, on the front (index 0, the side the normal points to) and
    back (1) side, all orders of scattering; sunlit_fraction: (patches,), the fraction of the patch's
    area in the sun, [0, 1]; absorbed: (patches, bands), W, both sides. For the radiosity solver also
    exitance B (patches, 2, bands), W/m^2, and direct_irradiance E_dir (patches, 2, bands), W/m^2 from
    the unscattered sun. Geometry: component (patches,) ids into `components`, area_m2, normal (unit,
    toward the front), centroid (m), plant and organ (-1 when none). Rows are the scene's elements: a
    patch larger than the element size (radiosity.element_size) is split, and `patch` (rows,) gives the
    input patch (as in patches.csv, which sums its elements) of every row.
    """

    band: list
    components: list
    component: np.ndarray
    area_m2: np.ndarray
    normal: np.ndarray
    centroid: np.ndarray
    plant: np.ndarray
    organ: np.ndarray
    irradiance: np.ndarray
    sunlit_fraction: np.ndarray
    absorbed: np.ndarray
    exitance: Optional[np.ndarray] = None
    direct_irradiance: Optional[np.ndarray] = None
    patch: Optional[np.ndarray] = None

    def __len__(self) -> int:
        return len(self.area_m2)


@dataclass(eq=False)
class RadiosityStatus:
    """How the radiosity solver went: orders of scattering summed, convergence, the last relative
    change of total exitance per band, rays cast and seconds per stage."""

    iterations: int
    converged: bool
    residual: np.ndarray
    form_factor_rays: int
    sun_rays: int
    seconds_form_factors: float
    seconds_sun: float
    seconds_iteration: float


@dataclass(eq=False)
class PhotonResult:
    """The photon tracer's estimates (solver 'photon' or 'both'): its BRF table (orthographic, with
    standard errors from its batches), energy budget and per-patch results."""

    brf: BrfTable
    energy: EnergyBudget
    photons: int
    batches: int
    seconds: float
    _run: object = field(default=None, repr=False)

    @property
    def patches(self) -> PatchResults:
        return _patch_results(self._run, self._run.photon_patches())

    def to_xarray(self):
        """The photons' results as brf_photon.nc holds them (RunResult.to_xarray)."""
        return _run_dataset(self._run, photon=self._run.solver == "both")


def _brf_table(d: dict, experiment) -> BrfTable:
    fractions = _build(ViewFractions, d.pop("fractions"))
    quantity = "HDRF" if experiment.diffuse_fraction > 0 else "BRF"
    return _build(BrfTable, d, fractions=fractions, quantity=quantity)


def _run_dataset(run, photon: bool):
    """One solver's brf.nc as a Dataset: written by the same code as `sylva run` writes it, read back."""
    xr = _xarray()
    import tempfile
    with tempfile.TemporaryDirectory(prefix="sylva_brf_") as tmp:
        path = os.path.join(tmp, "brf.nc")
        run.write_netcdf(path, photon)
        with xr.open_dataset(path) as ds:
            return ds.load()


def _patch_results(run, d: dict) -> PatchResults:
    scene = run.experiment.scene  # a copy of the experiment's geometry: taken once
    geometry = scene.patches()
    components = scene.components
    return _build(PatchResults, {**geometry, **d}, components=components)


class RunResult:
    """A finished run of an experiment.

    experiment: the Experiment run; solver: 'radiosity', 'photon' or 'both'; brf: BrfTable (of the
    radiosity solver, or of the photons for solver 'photon'); fractions: ViewFractions; energy:
    EnergyBudget; radiosity: RadiosityStatus (None for solver 'photon'); photon: PhotonResult or None;
    patches: PatchResults (computed when first asked for); files: the paths written (empty when the run
    went to a temporary folder); skipped: the files the default output choice left out (per-patch files
    of large scenes), each with how to ask for it; seconds_total, seconds_scene, seconds_brf: timings, s.
    to_xarray(): the BRF and energy budget as the xarray.Dataset of brf.nc.
    """

    def __init__(self, run, out):
        self._run = run
        self.experiment = run.experiment
        self.solver = run.solver
        self.brf = _brf_table(run.brf(), self.experiment)
        self.fractions = self.brf.fractions
        self.radiosity = None if self.solver == "photon" else _build(RadiosityStatus, run.radiosity())
        self.photon = None
        if run.has_photon:
            energy = run.photon_energy()
            self.photon = PhotonResult(brf=_brf_table(run.photon_brf(), self.experiment), energy=_build(EnergyBudget, energy),
                                       photons=energy["photons"], batches=energy["batches"],
                                       seconds=energy["seconds"], _run=run)
        self.energy = self.photon.energy if self.solver == "photon" else _build(EnergyBudget, run.energy())
        self.files = list(run.files) if out is not None else []
        self.skipped = list(run.skipped)
        self.seconds_total = run.seconds_total
        self.seconds_scene = run.seconds_scene
        self.seconds_brf = run.seconds_brf
        self._patches = None

    @property
    def patches(self) -> PatchResults:
        if self._patches is None:
            self._patches = _patch_results(self._run, self._run.patches())
        return self._patches

    def to_xarray(self):
        """The run's BRF and energy budget as an xarray.Dataset with the dimensions, coordinates,
        variables and attributes of its brf.nc (docs/formats.md), at full precision; for solver 'both'
        the radiosity's (photon.to_xarray() gives brf_photon.nc's). Raises ImportError when xarray is
        not installed."""
        return _run_dataset(self._run, photon=False)

    def write(self, out, force: bool = False, outputs=None) -> list:
        """Writes the run's folder, as `sylva run` does, from these results (nothing is solved again):
        the files of `outputs` (names as the experiment's `outputs:`; None: its own choice) and run.json.
        An existing, non-empty folder needs force=True (else InputError). Returns the paths written,
        which `files` then holds."""
        names = None if outputs is None else ([outputs] if isinstance(outputs, str) else [str(n) for n in outputs])
        self.files = list(_sylva._write_run(self._run, os.fspath(out), force, names))
        return self.files

    def __repr__(self) -> str:
        return (f"<sylva.RunResult '{self.experiment.name}': {self.solver}, {len(self.brf.band)} bands x "
                f"{len(self.brf.vza_deg)} views, {self.seconds_total:.2f} s>")


@dataclass(eq=False)
class GomsProportions:
    """Area proportions of the four GOMS components seen from each view, arrays of the broadcast shape
    of the angles: kc sunlit crown, kt shaded crown, kg sunlit background, kz shaded background; each in
    [0, 1], summing to 1."""

    kc: np.ndarray
    kt: np.ndarray
    kg: np.ndarray
    kz: np.ndarray


@dataclass
class GomsSignatures:
    """Reflectance factors of the four GOMS components (LS92's C, T, G, Z), dimensionless: c sunlit
    crown, t shaded crown, g sunlit background, z shaded background. Numbers or arrays."""

    c: float = 0.0
    t: float = 0.0
    g: float = 0.0
    z: float = 0.0


@dataclass(eq=False)
class GomsTable:
    """The table of `sylva goms` (goms.csv), one row per band and view: band (names per row), vza_deg
    (signed view zenith), vaa_deg (sensor azimuth), kc, kt, kg, kz and brf, arrays of shape (rows,)."""

    band: list
    vza_deg: np.ndarray
    vaa_deg: np.ndarray
    kc: np.ndarray
    kt: np.ndarray
    kg: np.ndarray
    kz: np.ndarray
    brf: np.ndarray


def _coordinate(values: list):
    """A swept key's values as numbers when they all are, else as text."""
    try:
        return np.asarray([float(v) for v in values])
    except ValueError:
        return np.asarray(values, dtype=object)


def _typed(value: str):
    """A swept value as the file means it: a number when it reads as one, else its text."""
    try:
        return float(value)
    except ValueError:
        return value


class SweepResult:
    """The combinations of a sweep solved in memory (sylva.run_sweep without a folder).

    axes: (key, values, dimension) per swept key, in the file's order, values as numbers when they all are
    (else their text); keys of one zipped group share their dimension. runs: one RunResult per combination,
    the last dimension varying fastest, with values (its value of each key, typed likewise) and seconds
    (its wall time) beside them; scenes_built, solvers_made: what the sweep built (the rest it reused);
    seconds_total. to_xarray(): the Dataset of lut.nc (docs/formats.md), a dimension per sweep dimension
    before band, view and component."""

    def __init__(self, d: dict):
        self.axes = [(k, _coordinate(v).tolist(), dim) for k, v, dim in d["axes"]]
        self.runs = [RunResult(run, None) for _, run, _ in d["runs"]]
        self.values = [[_typed(x) for x in v] for v, _, _ in d["runs"]]
        self.seconds = [s for _, _, s in d["runs"]]
        self.scenes_built = d["scenes_built"]
        self.solvers_made = d["solvers_made"]
        self.seconds_total = d["seconds_total"]
        self._cube = d["cube"]

    def to_xarray(self):
        """lut.nc's Dataset, written by the same code as `sylva run` writes it, read back into memory."""
        xr = _xarray()
        import tempfile
        with tempfile.TemporaryDirectory(prefix="sylva_lut_") as tmp:
            path = os.path.join(tmp, "lut.nc")
            self._cube.write(path)
            with xr.open_dataset(path) as ds:
                return ds.load()

    def __repr__(self) -> str:
        dims = {}
        for _, v, dim in self.axes:
            dims[dim] = len(v)
        shape = " x ".join(f"{k} ({n})" for k, n in dims.items())
        return f"<sylva.SweepResult {shape}: {len(self.runs)} runs, {self.scenes_built} scenes built>"
