"""Handling- and PIO-quality criteria with level boundaries as data.

One module per criterion, each taking a :class:`~flexflight.linearize.LinearModel`
(input and output names with defaults) and returning a
:class:`~flexflight.analysis.criteria.result.CriterionResult`:

:mod:`.loes`          low-order equivalent systems, mismatch, MUAD envelopes, τe
:mod:`.cap`           CAP, ωsp, ζsp by class and category
:mod:`.bandwidth`     attitude bandwidth and phase delay (pitch, roll)
:mod:`.gibson`        dropback, pitch-rate overshoot, phase rate
:mod:`.cstar`         C* time response
:mod:`.neal_smith`    Neal–Smith compensation and resonant peak
:mod:`.smith_geddes`  Smith–Geddes criterion frequency, phase and PIO type
:mod:`.lateral`       roll mode, Dutch roll, spiral and phugoid requirements

Boundaries live in ``data/*.yaml`` (:mod:`.levels`); every table cites its
source and says whether it was confirmed against the primary document, and
every result of an unconfirmed table carries :data:`~.result.UNCONFIRMED`.
"""

from typing import TYPE_CHECKING

from flexflight._lazy import attach

if TYPE_CHECKING:
    from flexflight.analysis.criteria.bandwidth import BandwidthNumbers as BandwidthNumbers
    from flexflight.analysis.criteria.bandwidth import bandwidth as bandwidth
    from flexflight.analysis.criteria.bandwidth import bandwidth_numbers as bandwidth_numbers
    from flexflight.analysis.criteria.cap import cap as cap
    from flexflight.analysis.criteria.cap import rate_short_period as rate_short_period
    from flexflight.analysis.criteria.cstar import cstar as cstar
    from flexflight.analysis.criteria.gibson import dropback as dropback
    from flexflight.analysis.criteria.gibson import phase_rate as phase_rate
    from flexflight.analysis.criteria.lateral import mode_requirement as mode_requirement
    from flexflight.analysis.criteria.lateral import mode_requirements as mode_requirements
    from flexflight.analysis.criteria.levels import BoundaryTable as BoundaryTable
    from flexflight.analysis.criteria.levels import LevelRegion as LevelRegion
    from flexflight.analysis.criteria.levels import data_files as data_files
    from flexflight.analysis.criteria.levels import tables as tables
    from flexflight.analysis.criteria.loes import LoesFit as LoesFit
    from flexflight.analysis.criteria.loes import equivalent_delay as equivalent_delay
    from flexflight.analysis.criteria.loes import fit_loes as fit_loes
    from flexflight.analysis.criteria.loes import muad_envelopes as muad_envelopes
    from flexflight.analysis.criteria.neal_smith import neal_smith as neal_smith
    from flexflight.analysis.criteria.response import short_term as short_term
    from flexflight.analysis.criteria.response import (
        transfer_function_model as transfer_function_model,
    )
    from flexflight.analysis.criteria.response import with_output as with_output
    from flexflight.analysis.criteria.result import UNCONFIRMED as UNCONFIRMED
    from flexflight.analysis.criteria.result import CriterionResult as CriterionResult
    from flexflight.analysis.criteria.result import Quantity as Quantity
    from flexflight.analysis.criteria.smith_geddes import smith_geddes as smith_geddes

__getattr__, __dir__, __all__ = attach(__name__, __file__)
