"""afmid: identified physical models from measured atomic force microscope data."""

from .data import CreepTrace, ForceCurve, FrequencyResponse, Segment, ThermalSpectrum
from .errors import AfmidError, DataError, FitError
from .io import (read_creep, read_force_curve, read_force_curves, read_frf,
                 read_thermal)

__version__ = "0.1.0"

__all__ = [
    "AfmidError", "DataError", "FitError",
    "ForceCurve", "Segment", "FrequencyResponse", "CreepTrace", "ThermalSpectrum",
    "read_force_curve", "read_force_curves", "read_frf", "read_creep", "read_thermal",
]
