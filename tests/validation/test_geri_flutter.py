"""Geri (mAEWing1): the second flutter onset against the model package's own statement.

Source: the public Geri model package (padmassun/mAEWing1, Software/Geri_Model_Package,
MIT licence) sets the structural damping of elastic mode 2 to 0.045 instead of the 0.02
of the other modes, with the code comment "to raise 2nd flutter speed to 61 kt"
(shared/reference/mAEWing1-geri/README.md; src/flexflight/catalog/data/mAEWing1.md).
The package's reference condition is 1000 ft (ρ = 0.0023081 slug/ft³), the package's
speed range 15–40 m/s.

Quantities and tolerances:

* the claim of the source: raising ζ2 from 0.02 to 0.045 raises the second flutter
  onset (the mode-2 branch crossing into the right half plane). Asserted with a margin
  of 3 m/s, ten times the 0.25 m/s sweep step (the refined speeds are good to 1e-3 m/s);
* how close the shipped model lands to 61 kt (31.38 m/s): the statement is given to two
  digits, so it holds ±0.5 kt by rounding; the package does not say which model or
  density gave it (its own linear form at 1000 ft is the natural reading). Asserted to
  1 kt (0.51 m/s): rounding plus the difference between our re-trimmed nonlinear model
  and the package's fixed-α linear form, which is checked separately to 0.1 m/s;
* the package's own linear form (rebuilt by docs/examples/geri_package_form.py, fixed
  α = 2°, as in Ndof6_FDFLEX) has the same second onset to 0.1 m/s: the elastic roots of
  the two forms agree to < 0.3 % at 23 m/s (tests/validation/test_geri_package_form.py)
  and their onset speeds to the size of the trim-α difference (α falls from 2° at
  23 m/s to 1.2° at 31.5 m/s in the re-trimmed model).

Measured (docs/flutter.md): ζ2 = 0.045: BFF 31.00 m/s (60.3 kt) at 33.5 rad/s, mode 2
31.54 m/s (61.3 kt) at 55.7 rad/s; ζ2 = 0.02: mode 2 24.92 m/s (48.4 kt) at 58.3 rad/s,
BFF 31.01 m/s.
"""

import dataclasses
import importlib.util
from pathlib import Path

import numpy as np
import pytest
import scipy.optimize

from flexflight import catalog
from flexflight.analysis.stability.flutter import flutter_sweep
from flexflight.assembly.system import build_system

KNOT = 1852.0 / 3600.0  # [m/s]
ALTITUDE = 304.8  # [m], the package's 1000 ft
SPEEDS = np.linspace(15.0, 40.0, 101)  # [m/s]
PACKAGE_SECOND_ONSET = 61.0 * KNOT  # [m/s]

_PATH = Path(__file__).parents[2] / "docs" / "examples" / "geri_package_form.py"
_spec = importlib.util.spec_from_file_location("geri_package_form", _PATH)
package_module = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(package_module)


def with_mode2_damping(zeta):
    geri = catalog.load("mAEWing1")
    modes = tuple(
        dataclasses.replace(m, damping=zeta) if m.name == "mode2" else m for m in geri.elastic.modes
    )
    return dataclasses.replace(geri, elastic=dataclasses.replace(geri.elastic, modes=modes))


@pytest.fixture(scope="module")
def sweeps():
    return {
        zeta: flutter_sweep(build_system(with_mode2_damping(zeta)), SPEEDS, ALTITUDE)
        for zeta in (0.045, 0.02)
    }


def second_onset(result):
    (onset,) = [o for o in result.elastic_onsets if o.mode == "elastic mode2"]
    return onset


def test_shipped_damping_is_the_package_value():
    geri = catalog.load("mAEWing1")
    assert {m.name: m.damping for m in geri.elastic.modes}["mode2"] == 0.045


def test_both_onsets_exist_in_the_package_speed_range(sweeps):
    for result in sweeps.values():
        assert {o.mode for o in result.elastic_onsets} == {"elastic mode1", "elastic mode2"}
        assert all(15.0 < o.speed < 40.0 and o.type == "flutter" for o in result.elastic_onsets)


def test_raising_mode2_damping_raises_the_second_onset(sweeps):
    raised, low = second_onset(sweeps[0.045]), second_onset(sweeps[0.02])
    assert raised.speed > low.speed + 3.0
    # with ζ2 = 0.02 mode 2 goes unstable before the BFF; the BFF onset (mode 1, mostly
    # symmetric) hardly notices mode 2's damping
    assert sweeps[0.02].elastic_onsets[0].mode == "elastic mode2"
    bff = [next(o for o in r.elastic_onsets if o.mode == "elastic mode1") for r in sweeps.values()]
    assert abs(bff[0].speed - bff[1].speed) < 0.05


def test_second_onset_lands_near_61_kt(sweeps):
    onset = second_onset(sweeps[0.045])
    assert abs(onset.speed - PACKAGE_SECOND_ONSET) < 1.0 * KNOT


def test_package_linear_form_has_the_same_second_onset(sweeps):
    geri = with_mode2_damping(0.045)
    onset = second_onset(sweeps[0.045])
    density = 0.0023081 * package_module.SLUG / package_module.FT**3
    alpha = np.deg2rad(2.0)  # the package's fixed trim angle of attack

    def real_part(speed):
        values = np.linalg.eigvals(package_module.package_form(geri, speed, density, alpha, alpha))
        return values[np.argmin(np.abs(values - 1j * onset.frequency))].real

    package_speed = scipy.optimize.brentq(real_part, onset.speed - 2.0, onset.speed + 2.0)
    assert abs(package_speed - onset.speed) < 0.1
