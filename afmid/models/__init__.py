"""Pure, vectorised physics: no fitting and no I/O (SI units throughout).

- :mod:`afmid.models.contact` - sphere/cone/pyramid contact: Hertz, Sneddon, DMT, JKR,
  Maugis-Dugdale, van der Waals join, friction; :class:`~afmid.models.contact.ContactLaw`.
- :mod:`afmid.models.quasistatic` - quasi-static force curves with pull-in and pull-off.
- :mod:`afmid.models.zdynamics` - in-contact Z dynamics V_z -> PSD as a python-control
  TransferFunction for a contact stiffness ratio k_s/k_c.
- :mod:`afmid.models.creep` - LTI creep of relative degree zero, the log law, the
  compensator and its first-order-cascade discretisation.
- :mod:`afmid.models.noise` - thermal noise (SHO, beam-mode optical-lever factors),
  simulated traces and spectra, shot noise, FRF noise.
- :mod:`afmid.models.scan` - a PI contact-mode Z loop scanning a profile.
"""
