"""Wind: synthetic turbulent series, measured sonic-anemometer files, blocks and classes (docs/wind-data.md)."""
import os as _os

from . import _core

_wind = _core.wind


def synth(speed_ms, duration_s, rate_hz=20.0, spectrum="kaimal", turbulence_intensity=None, length_scale_m=None,
          height_m=10.0, direction_deg=270.0, seed=1):
    """Synthetic wind, as ``boresight wind synth``: the same series for the same options and seed.

    Returns a dict: t, u, v, w (numpy; s and m/s, x east, y north, z up), rate_hz, the resolved
    spectrum model (mean_speed_ms, turbulence_intensity, sigma_ms, length_m, scale) and
    description (the two parameter lines of the CSV header).
    """
    return _wind.synth(float(speed_ms), float(duration_s), float(rate_hz), spectrum, turbulence_intensity,
                       length_scale_m, float(height_m), float(direction_deg), int(seed))


def _paths(files):
    if isinstance(files, (str, bytes, _os.PathLike)):
        return [_os.fspath(files)]
    return [_os.fspath(f) for f in files]


def read(files, format="auto", columns=""):
    """Read measured wind files (joined in the order given) and clean them, as ``boresight wind blocks`` does.

    Returns a dict: t, u, v, w (numpy, NaN where missing), rate_hz, start_time, source_files.
    """
    return _wind.read(_paths(files), format, columns)


def blocks(files, block_s=1000.0, class_step_ms=1.0, max_missing=0.05, format="auto", columns=""):
    """Blocks and wind classes of measured files: the catalog of ``boresight wind blocks --json``.

    Returns a dict with 'blocks' (list of dicts, one per block), 'classes', 'sources' and the options.
    """
    return _wind.blocks(_paths(files), float(block_s), float(class_step_ms), float(max_missing), format, columns)
