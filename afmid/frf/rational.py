r"""The modal rational model of a frequency response, with its analytic Jacobian.

    H(s) = K e^{-s tau} prod_z Q_z(s) / prod_p Q_p(s)

Every factor is normalised to 1 at DC, so that K is the DC gain and each factor
is described by the numbers an engineer reads off a Bode plot:

* a pair   Q(s) = 1 + 2 zeta (s/w) + (s/w)^2,  w = 2 pi f   (f > 0; for poles
  zeta > 0, i.e. stable; a zero pair may have zeta < 0: right-half-plane zeros);
* a real root Q(s) = 1 + s/(2 pi f)   (root at s = -2 pi f; poles need f > 0, a
  real zero with f < 0 lies in the right half plane).

The parameter vector, in SI, is ``[K, tau, f and zeta of every pole pair, f of
every real pole, f and zeta of every zero pair, f of every real zero]``, followed,
when ``Structure.background`` is 1 or 2, by the real and imaginary parts of a
background added to the modal response (crosstalk or feed-through that bypasses the
loop, not delayed, in the unit of K):

    H = K e^{-s tau} prod Q_z / prod Q_p + B0 + C s

B0 the direct (frequency-independent) term, C (in s: V/V per rad/s) a capacitive,
first-order feed-through term, present when ``background`` is 2;
:class:`Structure` says how many of each.  ``log_response_gradient`` gives
d ln H / d theta for every parameter at once (no per-point Python), which is all
the Gauss-Newton and Fisher-information computations need: dH/d theta = H d ln H.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class Structure:
    """How many of each factor a model has (delay and gain are always parameters).

    Parameters
    ----------
    pole_pairs : int
        Complex pole pairs (modes).
    real_poles : int
        Real poles.
    zero_pairs : int
        Complex zero pairs.
    real_zeros : int
        Real zeros.
    background : int
        Complex background terms: 0 none, 1 B0, 2 B0 + C s (two parameters each).

    Examples
    --------
    >>> Structure(pole_pairs=2, zero_pairs=1).n_params
    8
    """

    pole_pairs: int = 0
    real_poles: int = 0
    zero_pairs: int = 0
    real_zeros: int = 0
    background: int = 0     # complex background terms: 1 B0, 2 B0 + C s (2 parameters each)

    @property
    def n_params(self) -> int:
        """The length of the parameter vector."""
        return (2 + 2 * self.pole_pairs + self.real_poles + 2 * self.zero_pairs
                + self.real_zeros + 2 * self.background)

    @property
    def n_poles(self) -> int:
        """The number of poles (both members of each pair)."""
        return 2 * self.pole_pairs + self.real_poles

    @property
    def n_zeros(self) -> int:
        """The number of finite zeros (both members of each pair)."""
        return 2 * self.zero_pairs + self.real_zeros

    def names(self) -> list[str]:
        """Parameter names, in vector order.

        Returns
        -------
        list of str
            'dc_gain', 'delay', 'mode<i>_freq', 'mode<i>_zeta', ... as in the
            module's docstring.

        Examples
        --------
        >>> Structure(pole_pairs=1, background=1).names()
        ['dc_gain', 'delay', 'mode1_freq', 'mode1_zeta', 'background_re', 'background_im']
        """
        names = ["dc_gain", "delay"]
        for i in range(1, self.pole_pairs + 1):
            names += [f"mode{i}_freq", f"mode{i}_zeta"]
        names += [f"real_pole{i}_freq" for i in range(1, self.real_poles + 1)]
        for i in range(1, self.zero_pairs + 1):
            names += [f"zero{i}_freq", f"zero{i}_zeta"]
        names += [f"real_zero{i}_freq" for i in range(1, self.real_zeros + 1)]
        names += BACKGROUND_NAMES[:2 * self.background]
        return names

    def units(self) -> dict:
        """The unit of every parameter by name ('V/V', 's', 'Hz' or '').

        Returns
        -------
        dict
            {name: unit}.

        Examples
        --------
        >>> Structure(pole_pairs=1).units()
        {'dc_gain': 'V/V', 'delay': 's', 'mode1_freq': 'Hz', 'mode1_zeta': ''}
        """
        return {name: ("V/V" if name in ("dc_gain", "background_re", "background_im")
                       else "s" if name == "delay" or name.startswith("background_slope")
                       else "Hz" if name.endswith("freq") else "") for name in self.names()}

    def split(self, theta):
        """(K, tau, pole pairs (n,2), real poles, zero pairs (n,2), real zeros) of a vector.

        Parameters
        ----------
        theta : array_like
            The parameter vector (SI).

        Returns
        -------
        tuple
            K, tau (s), pole pairs as rows of (f Hz, zeta), real-pole frequencies
            (Hz), zero pairs as rows, real-zero frequencies (Hz).

        Examples
        --------
        >>> structure, theta = Structure.join(2.0, 1e-6, [(30e3, 0.01)], zero_pairs=[(40e3, 0.02)])
        >>> structure.split(theta)[2].tolist()
        [[30000.0, 0.01]]
        """
        theta = np.asarray(theta, float)
        i = 2
        pole_pairs = theta[i:i + 2 * self.pole_pairs].reshape(-1, 2)
        i += 2 * self.pole_pairs
        real_poles = theta[i:i + self.real_poles]
        i += self.real_poles
        zero_pairs = theta[i:i + 2 * self.zero_pairs].reshape(-1, 2)
        i += 2 * self.zero_pairs
        real_zeros = theta[i:i + self.real_zeros]
        return theta[0], theta[1], pole_pairs, real_poles, zero_pairs, real_zeros

    def background_of(self, theta):
        """The direct background term B0 of a vector (complex), or None without one.

        Parameters
        ----------
        theta : array_like
            The parameter vector.

        Returns
        -------
        complex or None
            B0 in the unit of K.

        Examples
        --------
        >>> structure, theta = Structure.join(1.0, 0.0, [(30e3, 0.01)], background=0.1 + 0.2j)
        >>> structure.background_of(theta)
        (0.1+0.2j)
        """
        terms = self.background_terms(theta)
        return terms[0] if terms else None

    def background_terms(self, theta):
        """(B0,) or (B0, C) of a vector, complex; () without a background.

        Parameters
        ----------
        theta : array_like
            The parameter vector.

        Returns
        -------
        tuple of complex
            B0 (unit of K) and, for a linear background, C (unit of K times s).

        Examples
        --------
        >>> structure, theta = Structure.join(1.0, 0.0, [(30e3, 0.01)], background=(0.1, 1e-6j))
        >>> structure.background_terms(theta)
        ((0.1+0j), 1e-06j)
        """
        if not self.background:
            return ()
        tail = np.asarray(theta, float)[-2 * self.background:]
        return tuple(complex(tail[2 * k], tail[2 * k + 1]) for k in range(self.background))

    @staticmethod
    def join(gain, delay, pole_pairs=(), real_poles=(), zero_pairs=(), real_zeros=(),
             background=None):
        """(Structure, theta) from the pieces.

        Parameters
        ----------
        gain : float
            K, the DC gain.
        delay : float
            tau (s).
        pole_pairs, zero_pairs : array_like, optional
            Rows of (f Hz, zeta).
        real_poles, real_zeros : array_like, optional
            Corner frequencies (Hz).
        background : complex or sequence of complex, optional
            None for none, a complex B0, or a sequence (B0,) or (B0, C).

        Returns
        -------
        structure : Structure
        theta : ndarray
            The parameter vector.

        Examples
        --------
        >>> structure, theta = Structure.join(2.0, 1e-6, [(30e3, 0.01)], zero_pairs=[(40e3, 0.02)])
        >>> structure
        Structure(pole_pairs=1, real_poles=0, zero_pairs=1, real_zeros=0, background=0)
        >>> theta.tolist()
        [2.0, 1e-06, 30000.0, 0.01, 40000.0, 0.02]
        """
        pole_pairs = np.asarray(pole_pairs, float).reshape(-1, 2)
        zero_pairs = np.asarray(zero_pairs, float).reshape(-1, 2)
        real_poles = np.asarray(real_poles, float).ravel()
        real_zeros = np.asarray(real_zeros, float).ravel()
        if background is None:
            terms = ()
        elif np.ndim(background) == 0:
            terms = (complex(background),)
        else:
            terms = tuple(complex(b) for b in background)
            if len(terms) > MAX_BACKGROUND_TERMS:
                raise ValueError(f"a background has at most {MAX_BACKGROUND_TERMS} terms "
                                 "(B0, C)")
        extra = [part for term in terms for part in (term.real, term.imag)]
        structure = Structure(len(pole_pairs), len(real_poles), len(zero_pairs), len(real_zeros),
                              len(terms))
        theta = np.concatenate([[gain, delay], pole_pairs.ravel(), real_poles,
                                zero_pairs.ravel(), real_zeros, extra])
        return structure, theta


BACKGROUND_NAMES = ["background_re", "background_im",
                    "background_slope_re", "background_slope_im"]
MAX_BACKGROUND_TERMS = len(BACKGROUND_NAMES) // 2


def background_response(structure, theta, freq):
    """B0 + C s of the background at ``freq`` (Hz); zeros without a background.

    Parameters
    ----------
    structure : Structure
        The model's structure.
    theta : array_like
        Its parameter vector.
    freq : array_like
        Frequencies (Hz).

    Returns
    -------
    complex ndarray
        The background at ``freq`` (unit of K).

    Examples
    --------
    >>> structure, theta = Structure.join(1.0, 0.0, [(30e3, 0.01)], background=0.5)
    >>> background_response(structure, theta, [1e3, 2e3])
    array([0.5+0.j, 0.5+0.j])
    """
    # B0 + C s written out: the same values as sum_k term_k s^k (numpy's complex power
    # of a small integer exponent multiplies, and 1 times a number is that number),
    # a few microseconds less per evaluation
    terms = structure.background_terms(theta)
    out = np.zeros(len(freq), complex)
    if terms:
        out += terms[0]
    if len(terms) > 1:
        out += terms[1] * (1j * TWO_PI * np.asarray(freq, float))
    return out


def response(structure, theta, freq):
    """H(j 2 pi f) of the model at frequencies ``freq`` (Hz).

    Parameters
    ----------
    structure : Structure
        The model's structure.
    theta : array_like
        Its parameter vector (SI).
    freq : array_like
        Frequencies (Hz).

    Returns
    -------
    complex ndarray
        The response at ``freq`` (unit of K).

    Examples
    --------
    >>> structure, theta = Structure.join(2.0, 1e-6, [(30e3, 0.01)], zero_pairs=[(40e3, 0.02)])
    >>> h = response(structure, theta, [0.0, 30e3])
    >>> round(float(abs(h[0])), 6), round(float(abs(h[1])))   # K at DC; ~K (1 - 9/16) / 2 zeta
    (2.0, 44)
    """
    return _evaluate(structure, theta, freq, gradient=False)[0]


def log_response_gradient(structure, theta, freq):
    """(H, G) with G[:, k] = d ln H / d theta_k, shape (len(freq), n_params).

    With a background B, G is (dH/d theta) / H: what every caller needs is H G =
    dH/d theta, which stays finite where H passes through zero (a notch).

    Parameters
    ----------
    structure : Structure
        The model's structure.
    theta : array_like
        Its parameter vector (SI).
    freq : array_like
        Frequencies (Hz).

    Returns
    -------
    H : complex ndarray
        The response at ``freq``.
    G : complex ndarray
        d ln H / d theta, shape (len(freq), structure.n_params).

    Examples
    --------
    >>> structure, theta = Structure.join(2.0, 1e-6, [(30e3, 0.01)], zero_pairs=[(40e3, 0.02)])
    >>> h, G = log_response_gradient(structure, theta, [10e3, 30e3])
    >>> G.shape, complex(G[0, 1]) == -2j * 3.141592653589793 * 10e3
    ((2, 6), True)
    """
    return _evaluate(structure, theta, freq, gradient=True)


def _evaluate(structure, theta, freq, *, gradient):
    """H and, when asked, d ln H / d theta, from one pass over the factors."""
    s = 1j * TWO_PI * np.asarray(freq, float)
    theta = np.asarray(theta, float)
    gain, delay, pp, rp, zp, rz = structure.split(theta)
    # rows of the transpose: each factor's derivatives are contiguous arrays
    G = np.empty((structure.n_params, len(s)), complex) if gradient else None
    shape = np.ones(len(s), complex)
    column = 2
    for sign, values, paired in ((-1.0, pp, True), (-1.0, rp, False),
                                 (1.0, zp, True), (1.0, rz, False)):
        if len(values) == 0:
            continue
        # x = s / w written as s * (1 / w): numpy divides a complex by a real the same
        # way (Smith's rule with a zero imaginary part scales by 1 / w), so the values
        # are the same to the bit, at a quarter of the cost of a complex division
        x = s[None, :] * (1.0 / (TWO_PI * (values[:, :1] if paired else values[:, None])))
        q = 1.0 + 2.0 * values[:, 1:2] * x + x * x if paired else 1.0 + x
        product = np.prod(q, axis=0)
        shape = shape / product if sign < 0 else shape * product
        if gradient:
            column = _fill_columns(G, column, sign, values, q, x, paired)
    h = gain * np.exp(-s * delay) * shape
    if gradient:
        G[0] = 1.0 / gain if gain != 0 else 0.0
        G[1] = -s
    if structure.background:
        return _with_background(structure, theta, h, G, s)
    return h, (G.T if gradient else None)


def _with_background(structure, theta, modal, G, s):
    """H = modal + B0 (+ C s) and, when asked, (dH/d theta)/H from the modal d ln H rows."""
    h = modal + background_response(structure, theta, s.imag / TWO_PI)
    if G is None:
        return h, None
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(h != 0, modal / h, 0.0)
        inverse = np.where(h != 0, 1.0 / h, 0.0)
    n = structure.n_params - 2 * structure.background
    G[:n] *= ratio
    G[n] = inverse                      # d/dB0 (times 1, j); d/dC is s times it
    G[n + 1] = 1j * inverse
    if structure.background > 1:
        G[n + 2] = inverse * s
        G[n + 3] = 1j * G[n + 2]
    return h, G.T


def _fill_columns(G, row, sign, values, q, x, paired):
    """d ln Q/d theta of each factor into rows of G (the transposed gradient) from
    ``row`` on; returns the next row."""
    x_over_q = x / q
    if paired:
        freq, zeta = values[:, :1], values[:, 1:2]
        n = len(values)
        G[row:row + 2 * n:2] = (-2.0 * sign / freq) * (zeta + x) * x_over_q
        G[row + 1:row + 2 * n:2] = (2.0 * sign) * x_over_q
        return row + 2 * n
    G[row:row + len(values)] = (-sign / values[:, None]) * x_over_q
    return row + len(values)


def roots(structure, theta):
    """(poles, zeros) in rad/s as complex arrays, upper-half-plane member of each pair first.

    Parameters
    ----------
    structure : Structure
        The model's structure.
    theta : array_like
        Its parameter vector (SI).

    Returns
    -------
    poles, zeros : complex ndarray
        rad/s.

    Examples
    --------
    >>> import numpy as np
    >>> structure, theta = Structure.join(2.0, 1e-6, [(30e3, 0.01)], zero_pairs=[(40e3, 0.02)])
    >>> poles, zeros = roots(structure, theta)
    >>> np.round(np.abs(poles) / (2 * np.pi)).tolist()          # |s| / 2 pi = f
    [30000.0, 30000.0]
    """
    _, _, pp, rp, zp, rz = structure.split(theta)
    return _pair_roots(pp, rp), _pair_roots(zp, rz)


def _pair_roots(pairs, reals):
    out = []
    for f, zeta in pairs:
        w = TWO_PI * f
        disc = np.sqrt(complex(zeta * zeta - 1.0))
        out += [w * (-zeta + disc), w * (-zeta - disc)]
    out += [-TWO_PI * f for f in reals]
    return np.array(out, complex)


def polynomial(pairs, reals):
    """Coefficients (highest power first) of the product of DC-normalised factors.

    Parameters
    ----------
    pairs : array_like
        Rows of (f Hz, zeta).
    reals : array_like
        Real-root corner frequencies (Hz).

    Returns
    -------
    ndarray
        Polynomial coefficients in s (rad/s), constant term 1.

    Examples
    --------
    >>> import numpy as np
    >>> polynomial([], [1 / (2 * np.pi)])                       # 1 + s
    array([1., 1.])
    """
    poly = np.array([1.0])
    for f, zeta in pairs:
        w = TWO_PI * f
        poly = np.polymul(poly, [1.0 / w ** 2, 2.0 * zeta / w, 1.0])
    for f in reals:
        poly = np.polymul(poly, [1.0 / (TWO_PI * f), 1.0])
    return poly
