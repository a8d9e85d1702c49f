"""Modal assurance criterion (MAC) of two sets of vectors.

One definition for every comparison of shapes in the package: eigenvector
tracking across a sweep (:mod:`flexflight.analysis.stability.eigen_tracking`)
and the pairing of mode shapes across mass cases
(:mod:`flexflight.analysis.response.alignment`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def mac(a: ArrayLike, b: ArrayLike, weights: ArrayLike | None = None) -> FloatArray:
    """Modal assurance criterion of every column of ``a`` with every column of ``b``.

    ``MAC_ij = |a_iᴴ W b_j|² / ((a_iᴴ W a_i)(b_jᴴ W b_j))``: 1 for vectors that are
    (complex) multiples of each other, 0 for W-orthogonal ones and where a vector
    has zero (weighted) norm; clipped to [0, 1] against round-off.

    Parameters
    ----------
    a, b
        Vectors as columns [n, m_a] and [n, m_b], real or complex.
    weights
        W [n, n], symmetric positive semi-definite; ``None`` is the identity.

    Returns
    -------
    numpy.ndarray
        [m_a, m_b], each in [0, 1].
    """
    a = np.asarray(a)
    b = np.asarray(b)
    if weights is None:
        cross = np.abs(a.conj().T @ b) ** 2
        norms = np.outer(np.sum(np.abs(a) ** 2, axis=0), np.sum(np.abs(b) ** 2, axis=0))
    else:
        w = np.asarray(weights, dtype=float)
        cross = np.abs(a.conj().T @ w @ b) ** 2
        norms = np.outer(
            np.einsum("ki,kl,li->i", a.conj(), w, a).real,
            np.einsum("kj,kl,lj->j", b.conj(), w, b).real,
        )
    with np.errstate(invalid="ignore", divide="ignore"):
        values = np.where(norms > 0, cross / np.where(norms > 0, norms, 1.0), 0.0)
    return np.asarray(np.clip(values, 0.0, 1.0), dtype=np.float64)
