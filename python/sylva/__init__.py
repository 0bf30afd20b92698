"""sylva: the radiation regime of 3D vegetation canopies, from Python.

The same library as the command line `sylva`: experiments (from files or dicts with the same keys),
scenes, the radiosity and photon solvers, BRF results as numpy arrays, the GOMS model, L-system plants
and mesh files. docs/python.md is the reference; docs/experiment.md lists the keys of experiment files.

Conventions (docs/physics.md): frame x east, y north, z up, metres; angles in degrees; azimuths
clockwise from north (+y) toward east (+x), as a compass reads; a direction (zenith, azimuth) points away
from the scene toward the sun or the sensor; signed view zenith vza > 0 at the plane's azimuth (in the
principal plane the sun's side, where the hotspot is). Irradiance in W/m^2, flux in W.

Errors the library raises on purpose are sylva.Error: InputError (with file, line and column when
known), IoError, LimitError, InternalError; str(e) is the library's message.
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Mapping
from typing import Optional, Sequence, Union

from ._build import PYTHON as _BUILT_FOR, PYTHON_VERSION as _BUILT_FOR_VERSION


def _import_error(what: str, error: ImportError) -> ImportError:
    """An import this interpreter cannot make, with the interpreter the module was built for."""
    return ImportError(
        f"sylva: {sys.executable} (Python {sys.version.split()[0]}) cannot import {what} ({error}). This build of "
        f"sylva is for {_BUILT_FOR} (Python {_BUILT_FOR_VERSION}): run it with that interpreter, e.g. "
        f"`PYTHONPATH=build/python {_BUILT_FOR} ...`, or build sylva for this one "
        "(cmake -DPython3_EXECUTABLE=... with its numpy and headers)")


try:
    import numpy as np
except ImportError as _e:
    raise _import_error("numpy", _e) from _e
try:
    from . import _sylva
except ImportError as _e:
    raise _import_error("the compiled module sylva._sylva", _e) from _e
from ._sylva import (
    Error,
    InputError,
    InternalError,
    IoError,
    LimitError,
    Experiment,
    GomsParameters,
    GomsSweep,
    ObjComponentSource,
    ProgressMode,
    ReportResult,
    Scene,
    Tile,
    __version__,
    build_scene,
    git_revision,
    goms_terms,
    load_experiment,
    load_goms_file,
    load_goms_string,
    load_scene_file,
    parse_experiment,
    per_patch_output_limit,
    output_formats,
    output_names,
    read_obj,
    read_sweep,
    set_progress_mode,
    set_thread_count,
    thread_count,
    to_yaml,
    write_obj,
    write_plot,
    write_ply,
    write_scene_picture,
)
from ._results import (
    BrfTable,
    EnergyBudget,
    GomsProportions,
    GomsSignatures,
    GomsTable,
    PatchResults,
    PhotonResult,
    RadiosityStatus,
    RunResult,
    SweepResult,
    ViewFractions,
    _build,
)

from . import lut  # LUT retrieval from a sweep's Dataset (docs/lut.md)

lsystem = _sylva.lsystem
sys.modules[__name__ + ".lsystem"] = lsystem

ExperimentSource = Union[Experiment, Mapping, str, os.PathLike]


def _experiment(source: ExperimentSource) -> Experiment:
    if isinstance(source, Experiment):
        return source
    if isinstance(source, Mapping):
        return parse_experiment(source)
    return load_experiment(source)


def _spec(source: Union[Mapping, str, os.PathLike], name: str = "<dict>"):
    """The specification of a file (a path) or of a dict with the keys of one."""
    if isinstance(source, Mapping):
        return _sylva._parse_spec(source, name)
    return _sylva._load_spec(os.fspath(source))


def load(source: Union[Mapping, str, os.PathLike], name: str = "<dict>") -> Experiment:
    """An experiment from a file's path or a dict with the keys of one, read, checked and built (its scene,
    materials and views), nothing solved yet: experiment.solve() solves it in memory. `name` stands for a
    dict's file in messages (their lines refer to sylva.to_yaml's text of it) and anchors its relative
    paths. A file with a `sweep:` section is refused by solve(); run_sweep(source) runs its combinations.
    Raises InputError naming file:line:column, the key and the value; IoError when a file is unreadable."""
    return _sylva._build(_spec(source, name))


def _solve(self: Experiment) -> RunResult:
    """Solves and senses the experiment in memory, writing nothing: a RunResult with the BRF, energy budget
    and per-patch results as numpy arrays, to_xarray() for brf.nc's Dataset, and write(folder) to write the
    run's folder. Raises InputError for a sweep file (run_sweep runs it) and LimitError past the memory cap."""
    return RunResult(_sylva._solve_experiment(self), None)


Experiment.solve = _solve


def run_sweep(source: Union[Mapping, str, os.PathLike], out: Optional[Union[str, os.PathLike]] = None,
              force: bool = False, name: str = "<dict>", resume: bool = False):
    """Runs every combination of the `sweep:` section of a file (a path) or a dict (docs/experiment.md,
    "Sweeps"), reusing the scene and form factors where that gives the same numbers.

    With `out`: into that folder, as `sylva run` does for such a file (brf.csv and energy.csv with a
    leading column per swept key, lut.nc, run.json, the record of its combinations; with resume=True,
    continuing the sweep recorded there); returns a dict: runs, resumed, scenes_built, solvers_made,
    seconds_total, files. Without: in memory, writing nothing; returns a SweepResult whose runs are
    RunResults and whose to_xarray() is lut.nc's Dataset."""
    spec = _spec(source, name)
    if out is not None:
        return _sylva.run_sweep(spec, os.fspath(out), force, resume)
    if resume:
        raise ValueError("run_sweep: resume=True needs the folder `out` the sweep was started in")
    return SweepResult(_sylva._solve_sweep(spec))


def run_experiment(experiment: ExperimentSource, out: Optional[Union[str, os.PathLike]] = None,
                   force: bool = False, outputs: Optional[Sequence[str]] = None) -> RunResult:
    """Runs an experiment: scene, radiosity (or photon tracing), BRF sensor, as `sylva run` does.

    experiment: an Experiment, a path to an experiment file, or a dict with the keys of one (read by
    parse_experiment). out: the folder to write the run's files into (brf.csv, energy.csv, patches.csv,
    scene.ply, plots, pictures, run.json: docs/experiment.md); None runs in a temporary folder that is
    removed afterwards. An existing, non-empty `out` needs force=True (else InputError). outputs: the
    files to write, in place of the experiment's `outputs:` key (names as there: "brf.csv", "plots",
    "default", "all", ...); by default patches.csv and scene.ply are left out above
    per_patch_output_limit patches (RunResult.skipped says so).
    Returns a RunResult whose arrays hold what the files hold, at full precision. A file with a
    `sweep:` section is refused (InputError at its line): run_sweep runs its combinations.
    """
    x = _experiment(experiment)
    if out is not None:
        return RunResult(_sylva._run_experiment(x, os.fspath(out), force, _names(outputs)), out)
    with tempfile.TemporaryDirectory(prefix="sylva-run-") as tmp:
        return RunResult(_sylva._run_experiment(x, tmp, False, _names(outputs)), None)


def _names(outputs: Optional[Sequence[str]]) -> Optional[list]:
    if outputs is None:
        return None
    if isinstance(outputs, str):
        return [outputs]
    return [str(n) for n in outputs]


def write_report(run_dir: Union[str, os.PathLike], max_patches: int = 200_000) -> ReportResult:
    """Writes run_dir/report.html, as `sylva report` does: the run (or a `sylva compare` folder) as one
    self-contained page for a browser (docs/report.md). max_patches: the 3D view's budget; larger scenes
    are thinned to it. Raises InputError naming the folder when it is not a run folder, or the file
    when one of its files is malformed."""
    if max_patches < 1:
        raise ValueError(f"max_patches = {max_patches}: the 3D view needs at least 1")
    return _sylva._write_report(os.fspath(run_dir), max_patches)


def goms_proportions(parameters: Optional[GomsParameters], sun_zenith_deg, sun_azimuth_deg, view_zenith_deg,
                     view_azimuth_deg) -> GomsProportions:
    """GOMS area proportions (Li & Strahler 1992; docs/goms.md) for arrays of sun and view directions.

    parameters: the stand (GomsParameters; None for the paper's Table 3 defaults). Angles in degrees,
    numbers or arrays broadcast against each other: zenith from the vertical, azimuth clockwise from
    north. A negative view zenith is the direction at azimuth + 180 (the signed view zenith of plane
    sweeps). Both directions must be above the horizon. Returns GomsProportions with kc, kt, kg, kz of
    the broadcast shape. Raises InputError for invalid parameters or directions.
    """
    p = parameters if parameters is not None else GomsParameters()
    d = _sylva._goms_proportions(p, np.asarray(sun_zenith_deg, dtype=float), np.asarray(sun_azimuth_deg, dtype=float),
                                 np.asarray(view_zenith_deg, dtype=float), np.asarray(view_azimuth_deg, dtype=float))
    return GomsProportions(**d)


def goms_brf(k: GomsProportions, s: GomsSignatures):
    """BRF = Kc C + Kt T + Kg G + Kz Z (LS92), elementwise over the proportions' arrays."""
    return k.kc * s.c + k.kt * s.t + k.kg * s.g + k.kz * s.z


def run_goms(sweep: Union[GomsSweep, Mapping, str, os.PathLike]) -> GomsTable:
    """The GOMS table `sylva goms` writes (goms.csv) for a GomsSweep, a GOMS file's path, or a dict
    with the keys of one (docs/goms.md)."""
    if isinstance(sweep, Mapping):
        sweep = load_goms_string(sweep)
    elif not isinstance(sweep, GomsSweep):
        sweep = load_goms_file(sweep)
    return _build(GomsTable, _sylva.run_goms(sweep))


def write_brf_plot(brf: BrfTable, png: Union[str, os.PathLike], *, title: str = "",
                   sun_zenith_deg: Optional[float] = None, svg: Union[str, os.PathLike, None] = None,
                   y_label: str = "BRF") -> None:
    """Draws a BrfTable of a plane sweep as `sylva run` draws brf.png: one line per band against the
    signed view zenith (degrees; > 0 on the sun's side of the principal plane), with +- standard error
    bars, and a dashed line at the sun's zenith when given. Needs no plotting package."""
    series = [{"label": f"{name} {brf.wavelength_nm[b]:g} nm", "x": brf.vza_deg, "y": brf.brf[b],
               "error": brf.standard_error[b]} for b, name in enumerate(brf.band)]
    write_plot(os.fspath(png), series, title=title, x_label="view zenith (degrees; > 0 on the sun's side)",
               y_label=y_label, marker_x=sun_zenith_deg, marker_label="sun" if sun_zenith_deg is not None else "",
               svg=os.fspath(svg) if svg is not None else "")


__all__ = [
    "Error", "InputError", "IoError", "LimitError", "InternalError",
    "Experiment", "load", "load_experiment", "parse_experiment", "to_yaml", "run_experiment", "run_sweep", "read_sweep",
    "SweepResult",
    "per_patch_output_limit", "output_formats", "output_names",
    "RunResult", "BrfTable", "ViewFractions", "EnergyBudget", "PatchResults", "RadiosityStatus", "PhotonResult",
    "Scene", "Tile", "load_scene_file", "build_scene", "read_obj", "write_obj", "write_ply", "write_scene_picture",
    "ObjComponentSource",
    "GomsParameters", "GomsProportions", "GomsSignatures", "GomsSweep", "GomsTable", "goms_proportions", "goms_brf",
    "goms_terms", "load_goms_file", "load_goms_string", "run_goms",
    "write_plot", "write_brf_plot", "write_report", "ReportResult",
    "lsystem", "set_thread_count", "thread_count", "set_progress_mode", "ProgressMode",
    "__version__", "git_revision",
]
