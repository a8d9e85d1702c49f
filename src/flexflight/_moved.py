"""Modules that moved in 0.2, importable under their old names for one release.

Importing an old name warns (:class:`DeprecationWarning`) and gives the module at its new
place; submodules of a moved package follow it (``flexflight.analysis.handling.cap`` is
``flexflight.analysis.criteria.cap``). :data:`MOVED_NAMES` does the same for names that a
module no longer defines because they moved to another module.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import warnings
from types import ModuleType

#: Old module name → new module name.
MOVED_MODULES: dict[str, str] = {
    "flexflight.analysis.modes": "flexflight.analysis.stability.modes",
    "flexflight.analysis.tracking": "flexflight.analysis.stability.eigen_tracking",
    "flexflight.analysis.flutter": "flexflight.analysis.stability.flutter",
    "flexflight.analysis.root_locus": "flexflight.analysis.stability.root_locus",
    "flexflight.analysis.frequency": "flexflight.analysis.response.frequency",
    "flexflight.analysis.reduction": "flexflight.analysis.response.reduction",
    "flexflight.analysis.alignment": "flexflight.analysis.response.alignment",
    "flexflight.analysis.handling": "flexflight.analysis.criteria",
    "flexflight.analysis.ride": "flexflight.analysis.criteria.ride",
    "flexflight.analysis.ratings": "flexflight.analysis.criteria.ratings",
    "flexflight.analysis.biodynamics": "flexflight.analysis.pilot.biodynamics",
    "flexflight.analysis.bdc_detector": "flexflight.analysis.pilot.coupling_detector",
    "flexflight.analysis.cases": "flexflight.studies.seed000.mode_cases",
    "flexflight.analysis.tracking_task": "flexflight.studies.seed000.tracking_task",
    "flexflight.identify.preprocess": "flexflight.identify.data.preprocess",
    "flexflight.identify.compatibility": "flexflight.identify.data.compatibility",
    "flexflight.identify.input_design": "flexflight.identify.data.input_design",
    "flexflight.identify.frequency_response": (
        "flexflight.identify.frequency_domain.frequency_response"
    ),
    "flexflight.identify.transfer_function": (
        "flexflight.identify.frequency_domain.transfer_function"
    ),
    "flexflight.identify.state_space_fit": "flexflight.identify.frequency_domain.state_space_fit",
    "flexflight.identify.output_error": "flexflight.identify.time_domain.output_error",
    "flexflight.identify.filter_error": "flexflight.identify.time_domain.filter_error",
    "flexflight.identify.regression": "flexflight.identify.time_domain.regression",
    "flexflight.identify.coloured_residuals": "flexflight.identify.time_domain.coloured_residuals",
    "flexflight.identify.time_domain_estimate": "flexflight.identify.time_domain.estimate",
    "flexflight.identify.verification": "flexflight.identify.time_domain.verification",
    "flexflight.identify.linear_structure": "flexflight.identify.structures.linear_structure",
    "flexflight.identify.parameterized_model": "flexflight.identify.structures.parameterized_model",
    "flexflight.identify.model_structure_file": (
        "flexflight.identify.structures.model_structure_file"
    ),
    "flexflight.identify.expressions": "flexflight.identify.structures.expressions",
    "flexflight.identify.aircraft_model": "flexflight.identify.structures.aircraft_model",
    "flexflight.identify.mode_buildup": "flexflight.studies.seed000.mode_buildup",
    "flexflight.identify.wide_body_lateral": "flexflight.studies.seed002.lateral_model",
    "flexflight.identify.simulated_campaign": "flexflight.studies.seed002.campaign",
    "flexflight.identify.wide_body_identification": "flexflight.studies.seed002.identification",
    "flexflight.demo": "flexflight.workflows.demo",
}

#: Package → {name it no longer exports → module that defines it now}.
MOVED_NAMES: dict[str, dict[str, str]] = {
    "flexflight.analysis": {
        name: "flexflight.studies.seed000.mode_cases"
        for name in ("case_responses", "extended_flexible", "mode_cases")
    },
    "flexflight.compose.unsteady": {
        **{
            name: "flexflight.analysis.stability.clamped_wing"
            for name in (
                "NEUTRAL_DAMPING",
                "PKOptions",
                "PKResult",
                "pk_analysis",
                "state_space_onsets",
            )
        },
        "Onset": "flexflight.analysis.stability.onset",
    },
    "flexflight.analysis.stability.eigen_tracking": {"mac": "flexflight.core.modal_assurance"},
}


def new_module_name(name: str) -> str | None:
    """The current name of module ``name`` if it moved, else None."""
    for old, new in MOVED_MODULES.items():
        if name == old or name.startswith(old + "."):
            return new + name[len(old) :]
    return None


def moved_name(package: str, name: str) -> object:
    """``name`` of ``package`` from the module it moved to, with a DeprecationWarning."""
    home = MOVED_NAMES.get(package, {}).get(name)
    if home is None:
        raise AttributeError(f"module {package!r} has no attribute {name!r}")
    warnings.warn(
        f"{package}.{name} moved to {home}.{name}; the old name goes in the next release",
        DeprecationWarning,
        stacklevel=3,
    )
    return getattr(importlib.import_module(home), name)


class _AliasLoader(importlib.abc.Loader):
    """Loads an old module name as the module at its new place."""

    def __init__(self, new: str) -> None:
        self.new = new

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> ModuleType | None:
        return None

    def exec_module(self, module: ModuleType) -> None:
        warnings.warn(
            f"{module.__name__} moved to {self.new}; the old name goes in the next release",
            DeprecationWarning,
            stacklevel=2,
        )
        # the import system returns what sys.modules holds after exec_module
        sys.modules[module.__name__] = importlib.import_module(self.new)


class _MovedFinder(importlib.abc.MetaPathFinder):
    """Finds old module names of :data:`MOVED_MODULES`."""

    def find_spec(
        self, fullname: str, path: object = None, target: object = None
    ) -> importlib.machinery.ModuleSpec | None:
        new = new_module_name(fullname)
        if new is None:
            return None
        return importlib.machinery.ModuleSpec(fullname, _AliasLoader(new))


def install() -> None:
    """Put the finder on ``sys.meta_path`` once."""
    if not any(isinstance(finder, _MovedFinder) for finder in sys.meta_path):
        sys.meta_path.insert(0, _MovedFinder())
