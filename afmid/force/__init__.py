"""Force-curve analysis: preprocessing (baseline, contact point, sign), calibration
(InvOLS, contact stiffness) and contact-mechanics fits."""

from .batch import fit_many, plot_map
from .calibration import (ContactStiffness, InvolsResult, SegmentStiffness, contact_stiffness,
                          fit_invols)
from .fit import ContactFit, ForceEvent, fit_contact
from .preprocess import (Baseline, ContactEstimate, PreparedSegment, check_deflection_sign,
                         estimate_contact_point, fit_baseline, locate_contact, prepare)

__all__ = ["Baseline", "ContactEstimate", "PreparedSegment", "fit_baseline",
           "estimate_contact_point", "locate_contact", "check_deflection_sign", "prepare",
           "InvolsResult", "ContactStiffness", "SegmentStiffness", "fit_invols", "contact_stiffness",
           "ContactFit", "ForceEvent", "fit_contact", "fit_many", "plot_map"]
