"""Pilot rating scales as data, and recording a rating against its scale.

Scales (``handling/data/ratings.yaml``):

``cooper-harper``  Cooper–Harper HQR 1-10 with its decision tree (NASA TN D-5153);
                   integers plus half points; wording: the note's summary [L].
``pio``            PIO tendency rating 1-6 (MIL-STD-1797A); wording: the note's summary [L].
``rqr``, ``cir``   Raney's ride quality and control influence ratings 1-6,
                   wording verbatim from seed 001 Table 5 (confirmed).

A rating is validated against its scale and carries the descriptor of its
point; ratings of several pilots are kept separate (never averaged here).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from flexflight.analysis.criteria.levels import read_data
from flexflight.errors import ModelError


@dataclass(frozen=True)
class RatingPoint:
    """One point of a scale.

    Parameters
    ----------
    value
        The integer rating.
    descriptor
        Its wording.
    assessment
        Acceptable / Marginal / Unacceptable (RQR, CIR), else empty.
    """

    value: int
    descriptor: str
    assessment: str = ""


@dataclass(frozen=True)
class RatingScale:
    """A pilot rating scale.

    Parameters
    ----------
    name
        Key (``cooper-harper``, ``pio``, ``rqr``, ``cir``).
    title, citation, source
        What it is, its primary document, where the wording was copied from.
    confirmed
        True when the wording is verbatim from the primary document or its reproduction.
    half_points
        Whether x.5 ratings are allowed.
    points
        The points, in order.
    decision_tree
        Questions in order, each with the ratings a "no" (and "yes") answer leads to.
    level_limits
        Upper ratings of Level 1 and Level 2 (HQR 3.5, 6.5; PIOR 2, 4), if any.
    footnotes
        Assessment -> meaning (RQR, CIR).
    """

    name: str
    title: str
    citation: str
    source: str
    confirmed: bool
    half_points: bool
    points: tuple[RatingPoint, ...]
    decision_tree: tuple[dict[str, Any], ...] = ()
    level_limits: tuple[float, float] | None = None
    footnotes: dict[str, str] | None = None

    def point(self, value: float) -> RatingPoint:
        """The point of an integer rating (the lower point of a half rating)."""
        return next(p for p in self.points if p.value == int(value))

    def validate(self, value: float) -> float:
        """``value`` if it is on the scale (integer, or x.5 where allowed); else ModelError."""
        step = 0.5 if self.half_points else 1.0
        low, high = self.points[0].value, self.points[-1].value
        if not (low <= value <= high and (value / step) == int(value / step)):
            allowed = "integers or half points" if self.half_points else "integers"
            raise ModelError(
                f"{self.name} rating {value!r} is not on the scale: {allowed} {low}-{high}"
            )
        return float(value)


@dataclass(frozen=True)
class Rating:
    """One recorded rating.

    Parameters
    ----------
    scale
        Scale key.
    value
        The rating.
    descriptor
        Wording of its point.
    level
        Level the rating maps to (Cooper–Harper, PIOR), else None.
    pilot, task, comment
        Who, what, and the pilot's words.
    """

    scale: str
    value: float
    descriptor: str
    level: int | None
    pilot: str
    task: str
    comment: str

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return dict(self.__dict__)


def scale(name: str) -> RatingScale:
    """The rating scale ``name`` from the data file."""
    scales = read_data("ratings.yaml")["scales"]
    if name not in scales:
        raise ModelError(f"unknown rating scale {name!r}; known: {sorted(scales)}")
    d = scales[name]
    limits = d.get("level_limits")
    return RatingScale(
        name=name,
        title=d["title"],
        citation=d["citation"],
        source=d["source"],
        confirmed=bool(d["confirmed"]),
        half_points=bool(d["half_points"]),
        points=tuple(RatingPoint(**p) for p in d["points"]),
        decision_tree=tuple(d.get("decision_tree", ())),
        level_limits=(float(limits[0]), float(limits[1])) if limits else None,
        footnotes=d.get("footnotes"),
    )


def scales() -> tuple[str, ...]:
    """Names of the rating scales."""
    return tuple(read_data("ratings.yaml")["scales"])


def record_rating(
    scale_name: str,
    value: float,
    *,
    pilot: str = "",
    task: str = "",
    comment: str = "",
) -> Rating:
    """Record one rating, validated against its scale.

    Parameters
    ----------
    scale_name
        ``cooper-harper``, ``pio``, ``rqr`` or ``cir``.
    value
        The rating.
    pilot, task, comment
        Who rated, the task, and the pilot's comment.

    Raises
    ------
    ModelError
        For an unknown scale or a value not on it.
    """
    s = scale(scale_name)
    v = s.validate(value)
    level = None
    if s.level_limits is not None:
        level = 1 if v <= s.level_limits[0] else 2 if v <= s.level_limits[1] else 3
    return Rating(scale_name, v, s.point(v).descriptor, level, pilot, task, comment)
