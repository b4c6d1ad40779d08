"""Creep of the scanner: step/baseline/drift detection, the LTI (or logarithmic) creep law
fitted in log time, and its inverse as a continuous or discrete compensation filter."""

from .fit import choose_drift, fit_creep, prepare, sandwich_covariance
from .model import CreepModel
from .step import StepInfo, check_uniform, find_step, uniform_hold
from .validate import compensated_step, foh_cascade, real_sections, residual_creep

__all__ = ["fit_creep", "CreepModel", "find_step", "StepInfo", "check_uniform", "uniform_hold",
           "prepare", "choose_drift", "sandwich_covariance", "residual_creep",
           "compensated_step", "foh_cascade", "real_sections"]
