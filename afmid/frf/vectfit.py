"""Weighted relaxed vector fitting (Gustavsen & Semlyen 1999, Gustavsen 2006) on numpy.

The linear start of the modal fit: poles are relocated by solving one linear least
squares problem per iteration for f(s) sigma(s) ~ (sigma f)(s), where sigma has the
current poles and a free constant (the relaxation, which keeps the iteration from
locking onto the starting poles); the zeros of sigma are the next poles.  Unstable
poles are reflected into the left half plane after every relocation, so the model
is stable by construction.  Real arithmetic throughout: a complex pair p, p* is
described by the two real basis functions 1/(s-p) + 1/(s-p*) and j/(s-p) - j/(s-p*).

Everything works in normalised frequency (s divided by a reference rad/s chosen
by the caller) so that the least squares matrices stay well conditioned.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import linalg

# Poles whose imaginary part is below this fraction of their magnitude count as real.
_REAL_TOLERANCE = 1e-9
# Smallest pivot^2 / trace of a Gram matrix trusted to Cholesky (else SVD).
_GRAM_RCOND = 1e-13


@dataclass(frozen=True)
class VectorFit:
    """A pole-residue model f(s) = sum_k r_k/(s - p_k) + d, in normalised s.

    ``poles`` hold real poles and the upper member of each complex pair;
    ``coefficients`` are the real basis coefficients (see the module docstring).

    Parameters
    ----------
    poles : ndarray
        Real poles and upper members of the pairs (normalised s), sorted by magnitude.
    coefficients : ndarray
        Real coefficients of the basis functions, in pole order.
    constant : float
        d.
    iterations : int
        Pole relocations made.
    converged : bool
        True when the poles stopped moving within the tolerance.

    Examples
    --------
    >>> import numpy as np
    >>> s = 1j * np.linspace(0.2, 5.0, 300)                    # normalised s
    >>> pole = -0.02 + 1j
    >>> h = 1 / (s - pole) + 1 / (s - np.conj(pole)) + 0.1
    >>> fit = vector_fit(s, h, np.ones(300), starting_poles(1, 0.2, 5.0))
    >>> fit.converged, np.round(fit.poles, 6).tolist(), round(fit.constant, 6)
    (True, [(-0.02+1j)], 0.1)
    """

    poles: np.ndarray
    coefficients: np.ndarray
    constant: float
    iterations: int
    converged: bool

    def basis(self, s):
        """The real basis functions at ``s`` (see the module docstring).

        Parameters
        ----------
        s : ndarray
            Normalised complex frequencies.

        Returns
        -------
        complex ndarray
            One column per coefficient, shape (len(s), len(coefficients)).

        Examples
        --------
        >>> import numpy as np
        >>> s = 1j * np.linspace(0.2, 5.0, 300)                    # normalised s
        >>> pole = -0.02 + 1j
        >>> h = 1 / (s - pole) + 1 / (s - np.conj(pole)) + 0.1
        >>> fit = vector_fit(s, h, np.ones(300), starting_poles(1, 0.2, 5.0))
        >>> fit.basis(s).shape
        (300, 2)
        """
        return _basis(s, self.poles)

    def __call__(self, s):
        return _basis(s, self.poles) @ self.coefficients + self.constant

    def zeros(self):
        """Finite zeros of the model (normalised s), from its state-space realisation.

        Returns
        -------
        complex ndarray
            The finite generalised eigenvalues of the realisation's pencil.

        Examples
        --------
        >>> import numpy as np
        >>> s = 1j * np.linspace(0.2, 5.0, 300)                    # normalised s
        >>> pole = -0.02 + 1j
        >>> h = 1 / (s - pole) + 1 / (s - np.conj(pole)) + 0.1
        >>> fit = vector_fit(s, h, np.ones(300), starting_poles(1, 0.2, 5.0))
        >>> zeros = fit.zeros()                     # 0.1 (s^2 + 0.04 s + 1) + 2 s + 0.04 = 0
        >>> bool(np.allclose(np.sort(zeros.real), [-19.97, -0.0701], rtol=1e-3))
        True
        """
        a, b = _realisation(self.poles)
        c, d = self.coefficients, self.constant
        n = len(b)
        pencil_a = np.block([[a, b[:, None]], [c[None, :], np.array([[d]])]])
        pencil_b = np.zeros((n + 1, n + 1))
        pencil_b[:n, :n] = np.eye(n)
        with np.errstate(all="ignore"):
            values = linalg.eigvals(pencil_a, pencil_b)
        return values[np.isfinite(values)]


def starting_poles(n_pairs, s_low, s_high):
    """Complex pairs log-spaced over the band, damping 1 % (Gustavsen's recipe).

    Parameters
    ----------
    n_pairs : int
        Pairs wanted.
    s_low, s_high : float
        The band's edges (normalised angular frequency).

    Returns
    -------
    complex ndarray
        The upper members -beta/100 + j beta.

    Examples
    --------
    >>> starting_poles(2, 1.0, 100.0).tolist()
    [(-0.01+1j), (-1+100j)]
    """
    beta = np.geomspace(s_low, s_high, n_pairs) if n_pairs > 1 else np.array([np.sqrt(s_low * s_high)])
    return -beta / 100.0 + 1j * beta


def vector_fit(s, h, weight, poles, *, max_iterations=30, tolerance=1e-7):
    """Relocate ``poles`` to fit h(s) (weights ``weight`` per point), then fit residues.

    Stops when the poles move by less than ``tolerance`` (relative) or after
    ``max_iterations``; ``converged`` says which.

    Parameters
    ----------
    s : ndarray
        Normalised complex frequencies (j omega / omega_ref).
    h : ndarray
        The complex response at ``s``.
    weight : ndarray
        Weight per point (1/sigma).
    poles : array_like
        Starting poles (see :func:`starting_poles`).
    max_iterations : int, optional
        Relocations at most.
    tolerance : float, optional
        Relative pole movement below which the iteration stops.

    Returns
    -------
    VectorFit
        The relocated poles (stable), the residue coefficients and the constant.

    Examples
    --------
    >>> import numpy as np
    >>> s = 1j * np.linspace(0.2, 5.0, 300)                    # normalised s
    >>> pole = -0.02 + 1j
    >>> h = 1 / (s - pole) + 1 / (s - np.conj(pole)) + 0.1
    >>> fit = vector_fit(s, h, np.ones(300), starting_poles(1, 0.2, 5.0))
    >>> bool(np.allclose(fit(s), h))
    True
    """
    poles = _canonical(np.asarray(poles, complex))
    converged = False
    iteration = 0
    for iteration in range(1, max_iterations + 1):
        moved = _relocate(s, h, weight, poles)
        moved = -np.abs(moved.real) + 1j * moved.imag        # reflected: stable
        converged = len(moved) == len(poles) and bool(
            np.all(np.abs(moved - poles) <= tolerance * np.abs(poles)))
        poles = moved
        if converged:
            break
    coefficients, constant = fit_residues(s, h, weight, poles)
    return VectorFit(poles, coefficients, constant, iteration, converged)


def fit_residues(s, h, weight, poles):
    """Basis coefficients and constant minimising the weighted error, poles fixed.

    Parameters
    ----------
    s : ndarray
        Normalised complex frequencies.
    h : ndarray
        The complex response at ``s``.
    weight : ndarray
        Weight per point (1/sigma).
    poles : ndarray
        Real poles and upper members of the pairs.

    Returns
    -------
    coefficients : ndarray
        Real basis coefficients.
    constant : float
        d.

    Examples
    --------
    >>> import numpy as np
    >>> s = 1j * np.linspace(0.2, 5.0, 300)                    # normalised s
    >>> pole = -0.02 + 1j
    >>> h = 1 / (s - pole) + 1 / (s - np.conj(pole)) + 0.1
    >>> coefficients, constant = fit_residues(s, h, np.ones(300), np.array([pole]))
    >>> (np.round(coefficients, 9) + 0.0).tolist(), round(constant, 9)     # + 0.0: no -0.0
    ([1.0, 0.0], 0.1)
    """
    phi = _basis(s, poles)
    design = np.column_stack([phi, np.ones(len(s))]) * weight[:, None]
    target = h * weight
    solution = _solve(np.vstack([design.real, design.imag]),
                      np.concatenate([target.real, target.imag]))
    return solution[:-1], float(solution[-1])


def _relocate(s, h, weight, poles):
    phi = _basis(s, poles) * weight[:, None]
    n, n_basis = len(s), phi.shape[1]
    weighted_h = weight * h
    # real rows [Re; Im; relaxation] x columns [c, d, c~, d~] of
    # w (phi c + d) - w h (phi c~ + d~) = 0 and Re sum sigma(s_k) = N
    design = np.zeros((2 * n + 1, 2 * n_basis + 2))
    h_phi = -h[:, None] * phi
    design[:n, :n_basis], design[n:2 * n, :n_basis] = phi.real, phi.imag
    design[:n, n_basis] = weight
    design[:n, n_basis + 1:-1], design[n:2 * n, n_basis + 1:-1] = h_phi.real, h_phi.imag
    design[:n, -1], design[n:2 * n, -1] = -weighted_h.real, -weighted_h.imag
    scale = np.linalg.norm(weighted_h) / n       # the relaxation row, scaled like the data
    design[-1, n_basis + 1:-1] = (phi.real / weight[:, None]).sum(axis=0) * scale
    design[-1, -1] = n * scale
    rhs = np.zeros(2 * n + 1)
    rhs[-1] = n * scale
    solution = _solve(design, rhs)
    sigma_coefficients = solution[n_basis + 1:2 * n_basis + 1]
    sigma_constant = solution[-1]
    if abs(sigma_constant) < 1e-8:       # relaxation degenerate: fall back to sigma(inf) = 1
        sigma_constant = np.copysign(1e-8, sigma_constant) if sigma_constant else 1e-8
    a, b = _realisation(poles)
    return _canonical(np.linalg.eigvals(a - np.outer(b, sigma_coefficients) / sigma_constant))


def _basis(s, poles):
    """Columns 1/(s-p) for real poles, and 1/(s-p) + 1/(s-p*), j/(s-p) - j/(s-p*) for
    each complex pair, in pole order."""
    poles = np.asarray(poles, complex)
    real = poles.imag == 0
    widths = np.where(real, 1, 2)
    starts = np.concatenate([[0], np.cumsum(widths)[:-1]]).astype(int)
    out = np.empty((len(s), int(widths.sum())), complex)
    first = 1.0 / (s[:, None] - poles[None, :])
    second = 1.0 / (s[:, None] - poles.conj()[None, :])
    out[:, starts[real]] = first[:, real]
    out[:, starts[~real]] = first[:, ~real] + second[:, ~real]
    out[:, starts[~real] + 1] = 1j * (first[:, ~real] - second[:, ~real])
    return out


def _realisation(poles):
    """(A, b) of the real block-diagonal state space whose basis is ``_basis``."""
    blocks, b = [], []
    for p in poles:
        if p.imag == 0:
            blocks.append(np.array([[p.real]]))
            b.append(1.0)
        else:
            blocks.append(np.array([[p.real, p.imag], [-p.imag, p.real]]))
            b += [2.0, 0.0]
    return linalg.block_diag(*blocks) if blocks else np.zeros((0, 0)), np.array(b)


def _canonical(values):
    """Real poles and the upper member of each complex pair, sorted by magnitude."""
    values = np.asarray(values, complex)
    real = np.abs(values.imag) <= _REAL_TOLERANCE * np.abs(values)
    upper = values[~real & (values.imag > 0)]
    out = np.concatenate([values[real].real.astype(complex), upper])
    return out[np.argsort(np.abs(out))]


def _solve(design, rhs):
    """Least squares through the normal equations of the column-scaled matrix.

    Faster than an SVD for these tall matrices (docs/frf.md, "Design
    measurements"); when the scaled Gram matrix is too ill conditioned for Cholesky,
    an SVD solve takes over.
    """
    norms = np.linalg.norm(design, axis=0)
    norms[norms == 0] = 1.0
    scaled = design / norms
    gram = scaled.T @ scaled
    try:
        factor = linalg.cho_factor(gram, check_finite=False)
        if np.min(np.abs(np.diag(factor[0]))) ** 2 > _GRAM_RCOND * np.trace(gram):
            return linalg.cho_solve(factor, scaled.T @ rhs, check_finite=False) / norms
    except linalg.LinAlgError:
        pass
    return np.linalg.lstsq(scaled, rhs, rcond=None)[0] / norms
