"""boresight: dynamic pointing simulator for large radio and submillimetre telescopes.

A Python interface to the same library the ``boresight`` command-line tool
uses. Everything is SI (rad, m, s, N m) except where a name says otherwise.
"""
from . import _core
from ._core import InputError, Model, RunError, load_model
from ._types import Mode

__version__ = _core.__version__
git_commit = _core.git_commit


def modes(model, elevation_deg=90.0, azimuth_deg=0.0, gravity=True, drives="locked", count=None, overrides=()):
    """Modes of a model (path or Model) at a pose, as ``boresight modes``: list of Mode."""
    m = model if isinstance(model, Model) else load_model(model, list(overrides))
    return m.modes(elevation_deg=elevation_deg, azimuth_deg=azimuth_deg, gravity=gravity, drives=drives,
                   count=count)
