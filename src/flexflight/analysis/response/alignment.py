"""Modal alignment of mass cases by the modal assurance criterion (seed 000 section II.B).

Elastic modes are numbered by rising frequency, so the same physical mode
(first wing bending, first torsion ...) sits at different positions in
different mass cases. :func:`align` finds, by the modal assurance criterion
(MAC) on the mode shapes at the stations the cases share, a *reference
sequence*: the modes that match in every mass case come first, ordered like
the reference case (the mass-case-independent part), the others follow per
case by rising frequency (the mass-case-dependent part) — seed 000 Table 1.
:func:`reorder` then rewrites an aircraft in that sequence, moving every
aeroelastic coefficient with its mode ("while reordering the structural
modes ... the related aerodynamic cross-coupling parameters thereby have to
be reordered correspondingly", seed 000 section II.B), and optionally flips
the sign of a mode so that paired shapes have a positive cross product.

Indices in this module are 0-based positions in an aircraft's mode tuple
(its file order); tables written for people (:meth:`Alignment.rows`) count
from 1 like seed 000 Table 1.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import linear_sum_assignment

from flexflight.core import modal_assurance
from flexflight.errors import ModelError
from flexflight.io.json_values import json_value
from flexflight.model.aircraft import Aircraft, CoefficientSet, ElasticMode, ElasticModel

FloatArray = NDArray[np.float64]

#: Components of a mode shape at one station, in storage order.
SHAPE_COMPONENTS = ("dx", "dy", "dz", "rx", "ry", "rz")


def common_stations(
    modes_a: Sequence[ElasticMode], modes_b: Sequence[ElasticMode]
) -> tuple[str, ...]:
    """Stations at which every mode of both sets has a shape, in the order of the first mode.

    Parameters
    ----------
    modes_a, modes_b
        Two mode sets.

    Returns
    -------
    tuple of str
        Station names.

    Raises
    ------
    ModelError
        When a mode has no shapes or the sets share no station.
    """
    modes = [*modes_a, *modes_b]
    if not modes:
        raise ModelError("no modes to compare")
    bare = [m.name for m in modes if not m.shapes]
    if bare:
        raise ModelError(f"modes {bare} have no shapes; the MAC needs shapes at stations")
    shared = set.intersection(*(set(m.shapes) for m in modes))
    stations = tuple(s for s in modes[0].shapes if s in shared)
    if not stations:
        raise ModelError("the mode sets share no station with a shape")
    return stations


def shape_matrix(modes: Sequence[ElasticMode], stations: Sequence[str]) -> FloatArray:
    """Shapes stacked as columns: ``[dx, dy, dz, rx, ry, rz]`` per station, stations in order.

    Parameters
    ----------
    modes
        The modes (one column each).
    stations
        Station names (six rows each).

    Returns
    -------
    numpy.ndarray
        Shape ``(6 * len(stations), len(modes))`` [m and rad per unit η].
    """
    missing = [(m.name, s) for m in modes for s in stations if s not in m.shapes]
    if missing:
        raise ModelError(f"modes lack shapes at stations: {missing}")
    columns = [np.concatenate([m.shapes[s] for s in stations]) for m in modes]
    return np.array(columns, dtype=float).reshape(len(modes), 6 * len(stations)).T


def _weight_matrix(weights: ArrayLike | None, n_stations: int) -> FloatArray:
    """W of the MAC: identity, a diagonal from ``(n_s, 6)`` or ``(6 n_s,)``, or a full matrix."""
    size = 6 * n_stations
    if weights is None:
        return np.eye(size)
    w = np.asarray(weights, dtype=float)
    if w.shape in ((n_stations, 6), (size,)):
        diagonal = w.reshape(size)
        if np.any(diagonal < 0) or not np.any(diagonal > 0):
            raise ModelError("MAC weights must be non-negative and not all zero")
        return np.diag(diagonal)
    if w.shape == (size, size):
        if not np.allclose(w, w.T) or np.min(np.linalg.eigvalsh(w)) < -1e-12 * np.abs(w).max():
            raise ModelError("a full MAC weight matrix must be symmetric positive semi-definite")
        return w
    raise ModelError(
        f"MAC weights of shape {w.shape}: expected ({n_stations}, 6), ({size},) or ({size}, {size})"
    )


def cross_products(
    modes_a: Sequence[ElasticMode],
    modes_b: Sequence[ElasticMode],
    stations: Sequence[str] | None = None,
    weights: ArrayLike | None = None,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Weighted products of two mode sets, the ingredients of the MAC.

    Parameters
    ----------
    modes_a, modes_b
        Two mode sets.
    stations
        Stations to use; default :func:`common_stations`.
    weights
        W: ``None`` (identity), per-component weights of shape
        ``(n_stations, 6)`` or ``(6 n_stations,)``, or a full symmetric
        positive semi-definite ``(6 n_stations, 6 n_stations)`` matrix.
        Weights balance displacements [m] against rotations [rad].

    Returns
    -------
    cross, norms_a, norms_b
        ``φ_aᵢᵀ W φ_bⱼ`` of shape ``(n_a, n_b)``; ``φ_aᵢᵀ W φ_aᵢ`` and ``φ_bⱼᵀ W φ_bⱼ``.
    """
    phi_a, phi_b, w, norms_a, norms_b = _weighted_shapes(modes_a, modes_b, stations, weights)
    return phi_a.T @ w @ phi_b, norms_a, norms_b


def _weighted_shapes(
    modes_a: Sequence[ElasticMode],
    modes_b: Sequence[ElasticMode],
    stations: Sequence[str] | None,
    weights: ArrayLike | None,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Shape matrices of both sets, W and the weighted norms; no shape may vanish."""
    if stations is None:
        stations = common_stations(modes_a, modes_b)
    w = _weight_matrix(weights, len(stations))
    phi_a = shape_matrix(modes_a, stations)
    phi_b = shape_matrix(modes_b, stations)
    norms_a = np.einsum("ki,kl,li->i", phi_a, w, phi_a)
    norms_b = np.einsum("kj,kl,lj->j", phi_b, w, phi_b)
    empty = [
        m.name for m, n in zip([*modes_a, *modes_b], [*norms_a, *norms_b], strict=True) if n <= 0
    ]
    if empty:
        raise ModelError(f"modes {empty} have zero (weighted) shape at stations {list(stations)}")
    return phi_a, phi_b, w, norms_a, norms_b


def mac_matrix(
    modes_a: Sequence[ElasticMode],
    modes_b: Sequence[ElasticMode],
    stations: Sequence[str] | None = None,
    weights: ArrayLike | None = None,
) -> FloatArray:
    """Modal assurance criterion between two mode sets (seed 000 section II.B, Fig. 2).

    ``MAC_ij = (φ_aᵢᵀ W φ_bⱼ)² / ((φ_aᵢᵀ W φ_aᵢ)(φ_bⱼᵀ W φ_bⱼ))`` on all six shape
    components at the common stations (:func:`flexflight.core.modal_assurance.mac`): 1 for
    shapes that are multiples of each other (whatever their sign and scale), 0 for
    W-orthogonal ones.

    Parameters
    ----------
    modes_a, modes_b
        Two mode sets (rows and columns of the result).
    stations
        Stations to use; default every station both sets have shapes at.
    weights
        See :func:`cross_products`.

    Returns
    -------
    numpy.ndarray
        MAC values in [0, 1], shape ``(len(modes_a), len(modes_b))``.
    """
    phi_a, phi_b, w, _, _ = _weighted_shapes(modes_a, modes_b, stations, weights)
    return modal_assurance.mac(phi_a, phi_b, w)


@dataclass(frozen=True)
class CaseOrder:
    """One mass case's column of the reference sequence (seed 000 Table 1).

    Parameters
    ----------
    aircraft
        Name of the aircraft (mass case) it belongs to.
    order
        For each new position, the 0-based index of the original mode.
    signs
        +1 or -1 per new position: the sign applied to the original mode so
        that its shape has a positive cross product with its reference mode.
    mac
        Per new position, MAC with the reference mode at the same position
        (NaN where the reference has no mode there).
    frequencies
        In-vacuo natural frequency per new position [rad/s].
    """

    aircraft: str
    order: tuple[int, ...]
    signs: tuple[int, ...]
    mac: tuple[float, ...]
    frequencies: tuple[float, ...]


@dataclass(frozen=True)
class Alignment:
    """A reference sequence for several mass cases, built by :func:`align`.

    Parameters
    ----------
    threshold
        MAC at or above which two modes count as the same mode [-].
    n_independent
        Length of the mass-case-independent part (the first positions).
    cases
        Column of each mass case, the reference first.
    mac_before
        Per other case, the MAC of the reference modes (rows) against that
        case's modes (columns), both in their original order.
    mac_after
        The same after alignment (both in the new order).
    aircraft
        The aircraft that were aligned, reference first.
    """

    threshold: float
    n_independent: int
    cases: tuple[CaseOrder, ...]
    mac_before: tuple[FloatArray, ...] = field(repr=False)
    mac_after: tuple[FloatArray, ...] = field(repr=False)
    aircraft: tuple[Aircraft, ...] = field(repr=False)

    @property
    def names(self) -> tuple[str, ...]:
        """Common mode names of the new sequence: ``ref1`` .. ``refN`` (N: longest case)."""
        return reference_names(max(len(case.order) for case in self.cases))

    def aligned(self) -> tuple[Aircraft, ...]:
        """Every aircraft rewritten in the reference sequence with the common names and signs.

        Returns
        -------
        tuple of Aircraft
            Reference first, from :func:`reorder`.
        """
        return tuple(
            reorder(ac, case.order, self.names[: len(case.order)], case.signs)
            for ac, case in zip(self.aircraft, self.cases, strict=True)
        )

    def rows(self) -> list[dict[str, object]]:
        """Seed 000 Table 1 as records, one per new position.

        Returns
        -------
        list of dict
            ``new`` (1-based position), ``name``, ``part`` (``independent`` or
            ``dependent``) and per case (by aircraft name) the 1-based
            ``original`` position, the original mode ``mode``, ``sign``,
            ``mac`` and ``frequency`` [rad/s], or ``None`` where the case has
            fewer modes.
        """
        records: list[dict[str, object]] = []
        for k, name in enumerate(self.names):
            record: dict[str, object] = {
                "new": k + 1,
                "name": name,
                "part": "independent" if k < self.n_independent else "dependent",
            }
            for case, ac in zip(self.cases, self.aircraft, strict=True):
                if k >= len(case.order):
                    record[case.aircraft] = None
                    continue
                record[case.aircraft] = {
                    "original": case.order[k] + 1,
                    "mode": ac.mode_names[case.order[k]],
                    "sign": case.signs[k],
                    "mac": json_value(case.mac[k]),
                    "frequency": case.frequencies[k],
                }
            records.append(record)
        return records

    def to_dict(self) -> dict[str, object]:
        """JSON-ready summary: threshold, parts, the table and the MAC matrices."""
        return {
            "threshold": self.threshold,
            "n_independent": self.n_independent,
            "reference": self.cases[0].aircraft,
            "others": [case.aircraft for case in self.cases[1:]],
            "table": self.rows(),
            "mac_before": [m.tolist() for m in self.mac_before],
            "mac_after": [m.tolist() for m in self.mac_after],
        }


def reference_names(n: int) -> tuple[str, ...]:
    """The common names ``ref1`` .. ``ref<n>`` of a reference sequence."""
    return tuple(f"ref{k + 1}" for k in range(n))


def _elastic(aircraft: Aircraft) -> ElasticModel:
    if aircraft.elastic is None or not aircraft.elastic.modes:
        raise ModelError(f"aircraft {aircraft.name} has no elastic modes")
    return aircraft.elastic


def align(
    reference: Aircraft,
    others: Sequence[Aircraft],
    *,
    threshold: float = 0.8,
    n_independent: int | None = None,
    stations: Sequence[str] | None = None,
    weights: ArrayLike | None = None,
) -> Alignment:
    """Reference sequence of several mass cases by MAC (seed 000 section II.B, Table 1).

    For each other case, the reference modes are paired one-to-one with that
    case's modes by maximum total MAC (``scipy.optimize.linear_sum_assignment``);
    a pair counts when its MAC is at least ``threshold``. Reference modes
    paired in *every* other case form the mass-case-independent part, in the
    reference's order; each case's remaining modes follow by rising
    frequency (the mass-case-dependent part). A paired mode whose shape has a
    negative cross product with its reference mode gets sign -1.

    Parameters
    ----------
    reference
        The aircraft (mass case) that defines the sequence.
    others
        The other mass cases (at least one).
    threshold
        MAC at or above which two modes are the same mode [-], in (0, 1].
    n_independent
        Keep at most this many modes in the independent part (the first
        paired ones in reference order); ``None`` keeps every paired mode.
    stations
        Stations for the MAC; default those every mode of every case has.
    weights
        MAC weights, see :func:`cross_products`.

    Returns
    -------
    Alignment
        Per case the new order, signs, MAC values and frequencies, with the
        MAC matrices before and after.

    Raises
    ------
    ModelError
        Without other cases, modes or common stations, for a threshold outside
        (0, 1], or when fewer than ``n_independent`` modes pair in every case.
    """
    if not others:
        raise ModelError("align needs at least one other mass case")
    if not 0.0 < threshold <= 1.0:
        raise ModelError(f"MAC threshold must be in (0, 1], got {threshold}")
    ref_modes = _elastic(reference).modes
    other_modes = [_elastic(ac).modes for ac in others]
    if stations is None:
        stations = common_stations(ref_modes, [m for modes in other_modes for m in modes])
    pairings: list[dict[int, int]] = []
    products: list[FloatArray] = []
    before: list[FloatArray] = []
    for modes in other_modes:
        phi_ref, phi, w, _, _ = _weighted_shapes(ref_modes, modes, stations, weights)
        cross = phi_ref.T @ w @ phi
        mac = modal_assurance.mac(phi_ref, phi, w)
        rows, cols = linear_sum_assignment(mac, maximize=True)
        pairings.append(
            {int(i): int(j) for i, j in zip(rows, cols, strict=True) if mac[i, j] >= threshold}
        )
        products.append(cross)
        before.append(mac)
    independent = [i for i in range(len(ref_modes)) if all(i in p for p in pairings)]
    if n_independent is not None:
        if n_independent < 0 or n_independent > len(independent):
            raise ModelError(
                f"n_independent={n_independent}, but {len(independent)} reference modes pair "
                f"with MAC >= {threshold} in every mass case"
            )
        independent = independent[:n_independent]
    ref_order = _sequence(independent, ref_modes)
    cases = [
        _case(reference.name, ref_order, [1] * len(ref_order), np.ones(len(ref_order)), ref_modes)
    ]
    after: list[FloatArray] = []
    for ac, modes, pairing, cross, mac in zip(
        others, other_modes, pairings, products, before, strict=True
    ):
        order = _sequence([pairing[i] for i in independent], modes)
        signs = [1] * len(order)
        for k, i in enumerate(independent):
            signs[k] = -1 if cross[i, pairing[i]] < 0 else 1
        reordered = mac[np.ix_(ref_order, order)]
        n = min(len(ref_order), len(order))
        values = np.full(len(order), np.nan)
        values[:n] = np.diag(reordered)[:n]
        cases.append(_case(ac.name, order, signs, values, modes))
        after.append(reordered)
    return Alignment(
        threshold=threshold,
        n_independent=len(independent),
        cases=tuple(cases),
        mac_before=tuple(before),
        mac_after=tuple(after),
        aircraft=(reference, *others),
    )


def _sequence(leading: Sequence[int], modes: Sequence[ElasticMode]) -> list[int]:
    """``leading`` then the other mode indices by rising frequency (ties: file order)."""
    rest = sorted(
        (i for i in range(len(modes)) if i not in leading), key=lambda i: modes[i].frequency
    )
    return [*leading, *rest]


def _case(
    name: str,
    order: Sequence[int],
    signs: Sequence[int],
    mac: FloatArray,
    modes: Sequence[ElasticMode],
) -> CaseOrder:
    return CaseOrder(
        aircraft=name,
        order=tuple(order),
        signs=tuple(signs),
        mac=tuple(float(v) for v in mac),
        frequencies=tuple(modes[i].frequency for i in order),
    )


def reorder(
    aircraft: Aircraft,
    order: Sequence[int],
    names: Sequence[str] | None = None,
    signs: Sequence[int] | None = None,
) -> Aircraft:
    """The same aircraft with its elastic modes in a new order, renamed and sign-normalized.

    Mode ``k`` of the result is ``signs[k]`` times original mode ``order[k]``:
    its shapes are multiplied by the sign, and every coefficient follows —
    the ``eta:`` and ``eta_dot:`` columns of the aerodynamic coefficients and
    of the generalized forces move with (and are multiplied by the sign of)
    their mode, and each generalized-force row moves with its mode and is
    multiplied by its sign (η → −η flips the modal equation). The physics is
    unchanged: eigenvalues and station outputs are the same.

    Parameters
    ----------
    aircraft
        An aircraft with elastic modes.
    order
        A permutation of ``range(n_modes)``: original index of each new mode.
    names
        New mode names (e.g. :func:`reference_names`); default the original names.
    signs
        +1 or -1 per new mode; default all +1.

    Returns
    -------
    Aircraft
        A new aircraft; coefficient columns in the canonical feature order
        (non-modal features as before, then ``eta:`` and ``eta_dot:`` in the
        new mode order). A provenance note records the reordering.

    Raises
    ------
    ModelError
        When ``order`` is not a permutation, or names or signs do not fit.
    """
    elastic = _elastic(aircraft)
    modes = elastic.modes
    order = [int(i) for i in order]
    if sorted(order) != list(range(len(modes))):
        raise ModelError(
            f"order {order} is not a permutation of the {len(modes)} modes of {aircraft.name}"
        )
    new_names = [modes[i].name for i in order] if names is None else list(names)
    new_signs = [1] * len(order) if signs is None else [int(s) for s in signs]
    if len(new_names) != len(order) or len(set(new_names)) != len(new_names):
        raise ModelError(f"need {len(order)} distinct mode names, got {new_names}")
    if len(new_signs) != len(order) or any(s not in (1, -1) for s in new_signs):
        raise ModelError(f"need {len(order)} signs of +1 or -1, got {new_signs}")
    old_names = [modes[i].name for i in order]
    renamed = {
        prefix + old: (prefix + new, sign)
        for prefix in ("eta:", "eta_dot:")
        for old, new, sign in zip(old_names, new_names, new_signs, strict=True)
    }
    new_modes = tuple(
        replace(
            modes[i],
            name=name,
            shapes={s: sign * np.asarray(v) for s, v in modes[i].shapes.items()},
        )
        for i, name, sign in zip(order, new_names, new_signs, strict=True)
    )
    gf = _reorder_columns(elastic.generalized_forces, renamed)
    rows = [gf.rows.index(name) for name in old_names]
    gf = CoefficientSet(
        tuple(new_names),
        gf.features,
        np.array(new_signs, dtype=float)[:, None] * gf.matrix[rows],
        gf.unknown[rows],
    )
    note = "elastic modes reordered by flexflight.analysis.response.alignment.reorder: "
    note += ", ".join(
        f"{new} = {'-' if sign < 0 else ''}{old}"
        for new, old, sign in zip(new_names, old_names, new_signs, strict=True)
    )
    return replace(
        aircraft,
        provenance=replace(aircraft.provenance, notes=(*aircraft.provenance.notes, note)),
        aero=replace(
            aircraft.aero, coefficients=_reorder_columns(aircraft.aero.coefficients, renamed)
        ),
        elastic=ElasticModel(new_modes, elastic.force_length, gf),
    )


def _reorder_columns(
    coefficients: CoefficientSet, renamed: Mapping[str, tuple[str, int]]
) -> CoefficientSet:
    """Modal feature columns renamed, signed and put in the order of ``renamed`` (others kept)."""
    plain = [j for j, f in enumerate(coefficients.features) if f not in renamed]
    modal = [
        (coefficients.features.index(old), new, sign)
        for old, (new, sign) in renamed.items()
        if old in coefficients.features
    ]
    columns = plain + [j for j, _, _ in modal]
    scale = np.array([1.0] * len(plain) + [float(sign) for _, _, sign in modal])
    return CoefficientSet(
        coefficients.rows,
        tuple(coefficients.features[j] for j in plain) + tuple(new for _, new, _ in modal),
        coefficients.matrix[:, columns] * scale,
        coefficients.unknown[:, columns],
    )
