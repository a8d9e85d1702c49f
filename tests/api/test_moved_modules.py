"""Old module and name paths of 0.1 import for one release, with a DeprecationWarning."""

import importlib
import sys
import warnings

import pytest

from flexflight import _moved


@pytest.fixture(autouse=True)
def _forget_old_names():
    """Each test imports the old names afresh (another test may have imported them)."""
    for name in [n for n in sys.modules if _moved.new_module_name(n) is not None]:
        del sys.modules[name]


@pytest.mark.parametrize(("old", "new"), sorted(_moved.MOVED_MODULES.items()))
def test_old_module_name_warns_and_is_the_new_module(old, new):
    with pytest.warns(DeprecationWarning, match=f"{old} moved to {new}"):
        module = importlib.import_module(old)
    assert module is importlib.import_module(new)


def test_submodule_of_a_moved_package_follows_it():
    with pytest.warns(DeprecationWarning):
        from flexflight.analysis.handling.cap import cap
    from flexflight.analysis.criteria.cap import cap as moved

    assert cap is moved


@pytest.mark.parametrize(
    ("package", "name"),
    [(package, name) for package, names in _moved.MOVED_NAMES.items() for name in names],
)
def test_moved_name_warns_and_is_the_new_object(package, name):
    with pytest.warns(DeprecationWarning, match=f"{package}.{name} moved to"):
        value = getattr(importlib.import_module(package), name)
    home = _moved.MOVED_NAMES[package][name]
    assert value is getattr(importlib.import_module(home), name)


def test_new_names_import_without_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        from flexflight.analysis.criteria import cap  # noqa: F401
        from flexflight.identify.time_domain.output_error import estimate_output_error  # noqa: F401


def test_unknown_names_still_raise_attribute_error():
    import flexflight.analysis

    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        flexflight.analysis.no_such_name  # noqa: B018
