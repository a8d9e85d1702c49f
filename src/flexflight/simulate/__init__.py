"""L3: time simulation (fixed-step RK4 and adaptive), input signals, time histories."""

from flexflight.simulate.simulate import RK4, Adaptive, SimulationError, simulate
from flexflight.simulate.time_history import TimeHistory

__all__ = ["RK4", "Adaptive", "SimulationError", "TimeHistory", "simulate"]
