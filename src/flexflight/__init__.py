"""flexflight: flight dynamics of flexible aircraft.

The main verbs, re-exported from their layers::

    import flexflight
    ac = flexflight.catalog.load("mAEWing1")          # or flexflight.load_aircraft("my.yaml")
    sys = flexflight.build_system(ac, modes=flexflight.ModeSelection.dynamic())
    tp = flexflight.trim(sys, flexflight.TrimCondition.level(speed=23.0, altitude=305.0))
    lin = flexflight.linearize(sys, tp)
    md = flexflight.modes(lin)
    th = flexflight.simulate(sys, tp, 10.0, {"midboard": lambda t: 0.01 * (t > 1)})

Names are imported on first use (:mod:`flexflight._lazy`); no submodule imports this facade.
"""

from typing import TYPE_CHECKING

from flexflight import _moved
from flexflight._lazy import attach

if TYPE_CHECKING:
    from flexflight import catalog as catalog
    from flexflight.analysis.stability.modes import modes as modes
    from flexflight.assembly.options import ModeSelection as ModeSelection
    from flexflight.assembly.options import ModeTreatment as ModeTreatment
    from flexflight.assembly.system import OperatingPoint as OperatingPoint
    from flexflight.assembly.system import System as System
    from flexflight.assembly.system import build_system as build_system
    from flexflight.io.aircraft_file import load_aircraft as load_aircraft
    from flexflight.io.aircraft_file import save_aircraft as save_aircraft
    from flexflight.linearize import LinearModel as LinearModel
    from flexflight.linearize import linearize as linearize
    from flexflight.simulate import RK4 as RK4
    from flexflight.simulate import Adaptive as Adaptive
    from flexflight.simulate import TimeHistory as TimeHistory
    from flexflight.simulate import simulate as simulate
    from flexflight.trim import TrimCondition as TrimCondition
    from flexflight.trim import TrimPoint as TrimPoint
    from flexflight.trim import trim as trim

_moved.install()
__getattr__, __dir__, __all__ = attach(__name__, __file__)
