"""Seed 000's analysis on the catalog regional jet (issue 4 item 6).

Seed 000 (DLR/Embraer, ``shared/seeds/000_ca129cdb7b049ad9.txt``) aligns the
modes of five mass cases by MAC (section II.B, Table 1: the first 5 modes are
mass-case-independent), builds an "extended flexible" model by halving every
in-vacuo frequency (section II.C, eq. 6), makes modes dynamic one after
another (section IV, Table 2: Case 0 all quasi-static ... Case 8) and finds a
pilot-seat lateral-acceleration peak near 4 Hz for the flexible and near 2 Hz
for the extended-flexible model (section V, Fig. 16), from a "dominant
asymmetric fuselage bending". These tests check what of that the catalog's
conceptual E190-class aircraft (``regional-jet-<mass case>``, at the catalog
condition 224.6 m/s, 10,000 m) reproduces. The full analysis with figures is
``docs/examples/regional_jet_analysis.py`` → ``docs/regional-jet-analysis.md``.

The turbulence checks run the linearized model (trim-point Jacobian,
discretized once with a zero-order hold) through 60 s of Dryden gusts, so
they need neither the optional compiled integrator nor minutes of nonlinear
RK4; the analysis page shows the nonlinear spectra at the same peaks within
0.06 Hz. The mode-case check runs the nonlinear model (``case_responses``).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal

from flexflight.analysis.response.alignment import Alignment
from flexflight.assembly.options import ModeSelection
from flexflight.model.aircraft import Aircraft
from flexflight.simulate.inputs import doublet
from flexflight.studies.regional_jet import (
    CONDITION,
    align_mass_cases,
    dominant_elastic_peak,
    linear_pilot_ny_psd,
    mass_cases,
)
from flexflight.studies.seed000.mode_cases import case_responses, mode_cases

STEP = 0.005  # [s]
DURATION = 60.0  # [s] of turbulence
SEGMENT = 10.0  # [s] Welch segments: 0.1 Hz resolution, 11 averages


@pytest.fixture(scope="module")
def aircraft() -> dict[str, Aircraft]:
    return mass_cases()


@pytest.fixture(scope="module")
def alignment(aircraft: dict[str, Aircraft]) -> Alignment:
    return align_mass_cases(aircraft)


def pilot_ny_psd(aircraft: Aircraft, selection: ModeSelection) -> tuple[np.ndarray, np.ndarray]:
    """Welch PSD of n_y at the pilot seat in 60 s of moderate Dryden turbulence (seed 0)."""
    return linear_pilot_ny_psd(aircraft, selection, DURATION, STEP, SEGMENT)


@pytest.fixture(scope="module")
def peaks(aircraft: dict[str, Aircraft]) -> dict[str, float]:
    reference = aircraft["reference"]
    return {
        "flexible": dominant_elastic_peak(*pilot_ny_psd(reference, ModeSelection.dynamic())),
        "extended": dominant_elastic_peak(
            *pilot_ny_psd(reference, ModeSelection(frequency_scale=0.5))
        ),
    }


def test_alignment_has_a_mass_case_independent_part_of_at_least_five_modes(
    alignment: Alignment,
) -> None:
    # Seed 000 Table 1: the first 5 of its 18 modes are mass-case-independent.
    # Here 13 of 14 pair (MAC >= 0.8) in all five mass cases: the cases differ
    # only in fuel and payload lumps on one stick structure.
    assert alignment.n_independent >= 5
    for case in alignment.cases:
        assert min(case.mac[: alignment.n_independent]) >= alignment.threshold
    # Seed 000 section IV: mode 1 the (symmetric) first wing bending, modes 2
    # and 3 asymmetric, mode 3 an asymmetric fuselage bending — in every mass case.
    for ac in alignment.aligned():
        first = ac.elastic.modes[:3]
        assert [m.symmetry for m in first] == ["symmetric", "antisymmetric", "antisymmetric"]
        assert "wing bending" in first[0].description
        assert "fuselage lateral bending" in first[2].description


def test_extended_flexible_peak_is_about_half_the_flexible_one(peaks: dict[str, float]) -> None:
    # Seed 000 Fig. 16: ~4 Hz flexible, ~2 Hz extended flexible (eq. 6 halves
    # every in-vacuo frequency). The aerodynamic stiffness is not halved, so the
    # aeroelastic poles of the fuselage lateral bending move 4.19 -> 4.31 Hz and
    # 2.09 -> 2.22 Hz (ratio 0.515), and the 0.1 Hz Welch resolution adds about
    # +-0.03 to the ratio. The band 0.4-0.6 holds that and still rejects the
    # neighbouring modes taking over: the halved 2nd fuselage lateral bending
    # (2.9 Hz) against 4.3 Hz gives 0.67, 2.2 Hz against the flexible 2nd lateral
    # bending (5.7 Hz) 0.39.
    ratio = peaks["extended"] / peaks["flexible"]
    assert 0.4 <= ratio <= 0.6, peaks


def test_flexible_peak_lies_in_the_band_of_the_fuselage_lateral_modes(
    aircraft: dict[str, Aircraft], peaks: dict[str, float]
) -> None:
    # Seed 000 section V: the ~4 Hz peak "corresponds to a flexible mode with a
    # dominant asymmetric fuselage bending". The structure's mode table
    # (catalog/structures/regional-jet.md, reference case) has the 1st fuselage
    # lateral bending at 4.19 Hz (4.07-4.45 Hz over the mass cases) and the 2nd
    # at 5.72 Hz; 3-6 Hz holds both and their aeroelastic shifts (+0.1 Hz) and
    # excludes the symmetric wing bending (2.5 Hz, no lateral motion at the
    # cockpit) and the engine lateral modes (8.4-8.6 Hz).
    assert 3.0 <= peaks["flexible"] <= 6.0, peaks
    lateral = [
        m for m in aircraft["reference"].elastic.modes if "fuselage lateral" in m.description
    ]
    assert len(lateral) == 2
    assert all(3.0 <= m.frequency / (2 * np.pi) <= 6.0 for m in lateral)
    # Those two move the pilot seat sideways most of all 14 modes.
    by_dy = sorted(aircraft["reference"].elastic.modes, key=lambda m: -abs(m.shapes["pilot"][1]))
    assert {m.name for m in by_dy[:2]} == {m.name for m in lateral}


def test_case_0_shows_no_elastic_oscillation_in_ny_while_case_8_does(
    alignment: Alignment,
) -> None:
    # Seed 000 Fig. 12 and section IV: n_y at the pilot seat for a rudder
    # doublet; with every mode quasi-static (Case 0) there is no structural
    # oscillation, mode 3 (the fuselage lateral bending, dynamic from Case 3 on)
    # "adds strong higher-frequency oscillations". Measured: the r.m.s. of n_y
    # band-passed to 2-7 Hz (the antisymmetric modes that move the cockpit
    # sideways) from 0.5 s after the doublet has ended: 4.9e-4 (Case 0) against
    # 2.6e-2 (Case 8) when written; a factor 10 leaves room for model changes.
    # (docs/regional-jet-analysis.md tabulates the same ringing, high-passed, per case.)
    reference = alignment.aligned()[0]
    cases = mode_cases(reference, n_quasi_static=6)
    assert [c.name for c in cases] == [f"Case {k}" for k in range(9)]
    start, width, duration = 0.5, 0.5, 4.0
    responses = case_responses(
        reference,
        [cases[0], cases[8]],
        CONDITION,
        {"rudder": lambda t: doublet(t, np.radians(1.0), start, width)},
        ["ny_pilot"],
        duration,
    )
    sos = scipy.signal.butter(4, (2.0, 7.0), "bandpass", fs=1.0 / STEP, output="sos")
    ringing = {}
    for response in responses:
        history = response.history
        filtered = scipy.signal.sosfiltfilt(sos, history.signal("ny_pilot"))
        after = history.times >= start + 2 * width + 0.5
        ringing[response.name] = float(np.sqrt(np.mean(filtered[after] ** 2)))
    assert ringing["Case 0"] < 0.1 * ringing["Case 8"], ringing
    assert ringing["Case 8"] > 1e-3, ringing  # a visible oscillation [g]
