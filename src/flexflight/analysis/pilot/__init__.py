"""Pilot models (crossover, precision, Hess structural) and their connection to aircraft
models, biodynamic feedthrough, and the biodynamic-coupling detector.

The pilot models of :mod:`.models` are re-exported here and imported on first use.
"""

from typing import TYPE_CHECKING

from flexflight._lazy import attach

if TYPE_CHECKING:
    from flexflight.analysis.pilot.models import AttitudeLoop as AttitudeLoop
    from flexflight.analysis.pilot.models import PilotModel as PilotModel
    from flexflight.analysis.pilot.models import close_attitude_loops as close_attitude_loops
    from flexflight.analysis.pilot.models import connect as connect
    from flexflight.analysis.pilot.models import crossover_frequency as crossover_frequency
    from flexflight.analysis.pilot.models import crossover_model as crossover_model
    from flexflight.analysis.pilot.models import junction as junction
    from flexflight.analysis.pilot.models import open_loop as open_loop
    from flexflight.analysis.pilot.models import precision_model as precision_model
    from flexflight.analysis.pilot.models import structural_model as structural_model

__getattr__, __dir__, __all__ = attach(__name__, __file__)
