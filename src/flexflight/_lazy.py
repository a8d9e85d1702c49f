"""Lazy re-exports: a package names what it exports once, in an ``if TYPE_CHECKING:`` block.

Type checkers read the block as ordinary imports; at run time :func:`attach` reads the same
block from the package's source and imports each name on first use, so ``import flexflight``
and ``flexflight --help`` do not import scipy, pint or matplotlib before they are needed.
"""

from __future__ import annotations

import ast
import importlib
import sys
from collections.abc import Callable
from pathlib import Path
from types import ModuleType
from typing import Any


def _exports(source_file: str) -> dict[str, tuple[str, str]]:
    """Exported name → (module, attribute) from the TYPE_CHECKING block."""
    tree = ast.parse(Path(source_file).read_text(encoding="utf-8"))
    exports: dict[str, tuple[str, str]] = {}
    for node in tree.body:
        if not (isinstance(node, ast.If) and getattr(node.test, "id", None) == "TYPE_CHECKING"):
            continue
        for statement in node.body:
            if isinstance(statement, ast.ImportFrom) and statement.module:
                for alias in statement.names:
                    exports[alias.asname or alias.name] = (statement.module, alias.name)
    return exports


class _Package(ModuleType):
    """A package whose exported functions keep their names when a same-named subpackage loads.

    ``flexflight.trim`` is the function :func:`flexflight.trim.trim`; importing the subpackage
    ``flexflight.trim`` makes the import system bind the module to that name, which would
    hide the export. The binding is skipped, and the name resolves through ``__getattr__``.
    """

    def __setattr__(self, name: str, value: Any) -> None:
        exports: dict[str, tuple[str, str]] = self.__dict__.get("_exports", {})
        if isinstance(value, ModuleType) and name in exports and exports[name][0] != self.__name__:
            return
        super().__setattr__(name, value)


def attach(
    package: str, source_file: str
) -> tuple[Callable[[str], Any], Callable[[], list[str]], list[str]]:
    """``__getattr__``, ``__dir__`` and ``__all__`` of a package, from its name and file."""
    exports = _exports(source_file)
    module = sys.modules[package]
    module.__dict__["_exports"] = exports
    module.__class__ = _Package

    def __getattr__(name: str) -> Any:  # noqa: N807 (module __getattr__, PEP 562)
        if name not in exports:
            from flexflight._moved import moved_name

            return moved_name(package, name)
        module_name, attribute = exports[name]
        if module_name == package:  # ``from flexflight import catalog``: a submodule
            value = importlib.import_module(f"{package}.{attribute}")
        else:
            value = getattr(importlib.import_module(module_name), attribute)
        module.__dict__[name] = value
        return value

    def __dir__() -> list[str]:  # noqa: N807
        return sorted(exports)

    return __getattr__, __dir__, sorted(exports)
