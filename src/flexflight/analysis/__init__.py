"""L4: generic analyses of linear models and time histories.

- :mod:`~flexflight.analysis.stability`: labelled modes, eigenvalue tracking, flutter and
  divergence sweeps, root loci;
- :mod:`~flexflight.analysis.response`: frequency responses and factors, residualization and
  truncation, modal alignment by MAC;
- :mod:`~flexflight.analysis.criteria`: handling, PIO and ride criteria with level boundaries,
  rating scales;
- :mod:`~flexflight.analysis.pilot`: pilot models, biodynamic feedthrough, the coupling detector.

The most used names are re-exported here and imported on first use.
"""

from typing import TYPE_CHECKING

from flexflight._lazy import attach

if TYPE_CHECKING:
    from flexflight.analysis.response.alignment import Alignment as Alignment
    from flexflight.analysis.response.alignment import align as align
    from flexflight.analysis.response.alignment import mac_matrix as mac_matrix
    from flexflight.analysis.response.alignment import reorder as reorder
    from flexflight.analysis.response.frequency import FrequencyResponse as FrequencyResponse
    from flexflight.analysis.response.frequency import factorize as factorize
    from flexflight.analysis.response.frequency import frequency_response as frequency_response
    from flexflight.analysis.response.reduction import compare as compare
    from flexflight.analysis.response.reduction import derivative_table as derivative_table
    from flexflight.analysis.response.reduction import residualize as residualize
    from flexflight.analysis.response.reduction import truncate as truncate
    from flexflight.analysis.stability.eigen_tracking import TrackedSweep as TrackedSweep
    from flexflight.analysis.stability.eigen_tracking import track as track
    from flexflight.analysis.stability.flutter import FlutterBoundary as FlutterBoundary
    from flexflight.analysis.stability.flutter import FlutterResult as FlutterResult
    from flexflight.analysis.stability.flutter import Onset as Onset
    from flexflight.analysis.stability.flutter import altitude_sweep as altitude_sweep
    from flexflight.analysis.stability.flutter import flutter_boundary as flutter_boundary
    from flexflight.analysis.stability.flutter import flutter_sweep as flutter_sweep
    from flexflight.analysis.stability.flutter import mass_case_sweep as mass_case_sweep
    from flexflight.analysis.stability.modes import ModalResult as ModalResult
    from flexflight.analysis.stability.modes import Mode as Mode
    from flexflight.analysis.stability.modes import modes as modes
    from flexflight.analysis.stability.root_locus import RootLocus as RootLocus
    from flexflight.analysis.stability.root_locus import root_locus as root_locus

__getattr__, __dir__, __all__ = attach(__name__, __file__)
