"""boresight: dynamic pointing simulator for large radio and submillimetre telescopes.

A Python interface to the same library the ``boresight`` command-line tool
uses: load and analyse models, run cases, read run directories, synthesise and
classify wind, run campaigns and read their results. Angles and everything
else are SI (rad, m, s, N m) except where a name says otherwise (``_deg``,
``_hz``, ``_arcsec`` as in summary.json). Guide: docs/python.md.
"""
import math as _math
import os as _os

from . import _core
from ._core import InputError, Model, RunDirectory, RunError, RunResult, load_model, load_run, run
from ._types import LinearModel, Mode
from . import wind

__version__ = _core.__version__
git_commit = _core.git_commit

__all__ = [
    "InputError", "RunError", "Model", "Mode", "LinearModel", "RunResult", "RunDirectory",
    "load_model", "modes", "margins", "bode", "linearize", "run", "load_run", "wind", "campaign", "results",
]

_NON_FINITE = {"inf": _math.inf, "-inf": -_math.inf, "nan": _math.nan}


def _numbers(d):
    """The margins JSON writes non-finite values as "inf"/"nan" strings: floats here."""
    return {k: (_NON_FINITE[v] if isinstance(v, str) and v in _NON_FINITE else v) for k, v in d.items()}


def modes(model, elevation_deg=90.0, azimuth_deg=0.0, gravity=True, drives="locked", count=None, overrides=()):
    """Modes of a model (path or Model) at a pose, as ``boresight modes``: list of Mode."""
    m = model if isinstance(model, Model) else load_model(model, list(overrides))
    return m.modes(elevation_deg=elevation_deg, azimuth_deg=azimuth_deg, gravity=gravity, drives=drives,
                   count=count)


def margins(model, control=None, elevations=(20, 60, 90), azimuth_deg=0.0, overrides=()):
    """Position-loop margins of both axes at each elevation, as ``boresight margins --json``.

    Returns a list of dicts (az first, then el; per elevation in the order given) with axis,
    elevation_deg, phase_margin_deg, gain_margin_db, bandwidth_hz, crossover_hz,
    phase_crossover_hz, gain_crossovers, phase_crossovers, closed_loop_stable. A margin that
    does not exist is inf, an undefined frequency nan.
    """
    rows = _core.margins(model, control, [float(e) for e in elevations], float(azimuth_deg), list(overrides))
    return [_numbers(r) for r in rows]


def bode(model, axis, elevation_deg, control=None, azimuth_deg=0.0, overrides=()):
    """Frequency response of one axis's position loop, as ``boresight bode``.

    Returns a dict: frequency_hz (numpy), open_loop L and closed_loop T (complex numpy at those
    frequencies), margins (dict as in margins()).
    """
    d = _core.bode(model, axis, float(elevation_deg), control, float(azimuth_deg), list(overrides))
    d["margins"] = _numbers(d["margins"])
    return d


def linearize(model, axis, elevation_deg, loop="open", control=None, azimuth_deg=0.0, overrides=()):
    """One axis's discrete SISO state-space model, as ``boresight linearize``.

    loop="open": L(z), the return ratio with the position loop broken (input
    <axis>.loop_input, output -<axis>.encoder); loop="closed": T(z) from <axis>.command to
    <axis>.encoder. Returns a LinearModel (A, B, C, D, dt, input, output); it unpacks as
    ``A, B, C, D, dt = ...`` and ``control.ss(*model)`` builds the python-control system.
    """
    return _core.linearize(model, axis, float(elevation_deg), loop, control, float(azimuth_deg), list(overrides))


def _executable(executable):
    if executable:
        return _os.fspath(executable)
    if _os.environ.get("BORESIGHT_EXECUTABLE"):
        return _os.environ["BORESIGHT_EXECUTABLE"]
    from . import _paths
    return _paths.EXECUTABLE


def campaign(sweep, out, workers=2, max_attempts=3, case_timeout_s=0.0, prune=False, quiet=True, executable=None):
    """Run a sweep file into the campaign folder ``out``, as ``boresight campaign SWEEP --out OUT``.

    Resumes what an earlier run left (done cases are kept). The cases run in ``workers`` worker
    processes of the boresight executable (``executable``, else $BORESIGHT_EXECUTABLE, else
    the one built or installed with this module). Ctrl-C raises KeyboardInterrupt (cases in
    flight go back to pending). Returns results(out); failed cases have status "failed".
    """
    _core._campaign(_os.fspath(sweep), _os.fspath(out), int(workers), int(max_attempts), float(case_timeout_s),
                    bool(prune), bool(quiet), _executable(executable))
    return results(out)


def results(out, as_dataframe=None):
    """The cases of a campaign folder's results database, one row per case.

    Columns as the database's ``cases`` table (docs/campaigns.md): id, name, sweep, status,
    parameters (dict), the extracted case keys (elevation_deg, wind_speed_ms, ...), the 18 figures
    in arcsec (pe_xel_dynamic, ...), timings, run_dir, summary (dict). A pandas DataFrame when
    pandas is installed (as_dataframe=None) or asked for (True), else a list of dicts.
    """
    rows = _core._results(_os.fspath(out))
    if as_dataframe is False:
        return rows
    try:
        import pandas
    except ImportError:
        if as_dataframe:
            raise
        return rows
    return pandas.DataFrame(rows)
