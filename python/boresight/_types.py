"""Plain result types of the boresight module."""
from dataclasses import dataclass, field
from typing import Dict, Optional, Tuple

import numpy


@dataclass
class Mode:
    """One mode about the static equilibrium (``Model.modes()``).

    shape: the mode shape over the system's mobilities (u-space, numpy, mass-normalised; locked
    motor dofs 0). pointing_gain: (xel, el) line-of-sight error per unit of the mass-normalised
    modal coordinate (rad per sqrt(kg) m; None for a model without optics).
    """
    index: int
    frequency_hz: float
    damping_ratio: float
    dominant_part: str
    label: str
    energy_share: Dict[str, float] = field(repr=False)
    shape: numpy.ndarray = field(repr=False)
    pointing_gain: Optional[Tuple[float, float]] = None


@dataclass
class LinearModel:
    """A discrete SISO state-space model x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k] (``linearize()``).

    Input and output in rad; dt is the control sample period (s). Unpacks as (A, B, C, D, dt).
    """
    A: numpy.ndarray
    B: numpy.ndarray
    C: numpy.ndarray
    D: numpy.ndarray
    dt: float
    input: str
    output: str

    def __iter__(self):
        return iter((self.A, self.B, self.C, self.D, self.dt))
