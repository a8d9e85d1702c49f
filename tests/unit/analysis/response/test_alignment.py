"""Modal alignment by MAC and consistent reordering (seed 000 section II.B, Table 1, Fig. 2).

The catalog has one mass case per aircraft, so the "second mass case" here is
synthetic: Geri (mAEWing1) with its modes permuted, some signs flipped,
frequencies perturbed by up to ±5 % and 2 % shape noise. Everything asserted
is an identity of the method, not a published value.
"""

import json
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment
from typer.testing import CliRunner

from flexflight import catalog
from flexflight.analysis.response.alignment import align, mac_matrix, reference_names, reorder
from flexflight.assembly.system import build_system
from flexflight.cli.main import app
from flexflight.errors import ModelError
from flexflight.io.aircraft_file import load_aircraft, save_aircraft
from flexflight.linearize import linearize
from flexflight.simulate import simulate
from flexflight.simulate.inputs import step
from flexflight.trim import TrimCondition, trim

# Geri's package nominal point (catalog REFERENCE_CONDITIONS): 23 m/s, 1000 ft
CONDITION = TrimCondition.level(23.0, 304.8)
PERMUTATION = (2, 0, 5, 1, 4, 3)  # synthetic case mode k = Geri mode PERMUTATION[k]
SIGNS = (1, -1, 1, -1, 1, 1)


@pytest.fixture(scope="module")
def geri():
    return catalog.load("mAEWing1")


def synthetic_case(geri, permutation=PERMUTATION, signs=SIGNS, seed=0, name="synthetic"):
    """Geri's modes permuted and sign-flipped, frequencies ±5 %, 2 % shape noise."""
    rng = np.random.default_rng(seed)
    shuffled = reorder(geri, permutation, [f"m{k + 1}" for k in range(len(permutation))], signs)
    modes = tuple(
        replace(
            mode,
            frequency=mode.frequency * (1.0 + rng.uniform(-0.05, 0.05)),
            shapes={
                s: v + 0.02 * np.abs(v).max() * rng.standard_normal(6)
                for s, v in mode.shapes.items()
            },
        )
        for mode in shuffled.elastic.modes
    )
    return replace(shuffled, name=name, elastic=replace(shuffled.elastic, modes=modes))


def test_mac_of_a_set_with_itself_has_ones_on_a_dominant_diagonal(geri):
    mac = mac_matrix(geri.elastic.modes, geri.elastic.modes)
    assert mac.shape == (6, 6)
    np.testing.assert_allclose(np.diag(mac), 1.0, rtol=0, atol=1e-12)  # round-off only
    np.testing.assert_allclose(mac, mac.T, atol=1e-12)
    off = mac[~np.eye(6, dtype=bool)]
    # 7 sensor stations do not make Geri's modes orthogonal: mode 2 and mode 5
    # (both twist the right tip) reach 0.715, still clearly below the diagonal
    assert off.max() < 0.75
    assert np.all(np.argmax(mac, axis=1) == np.arange(6))


def test_mac_ignores_sign_and_scale_and_weights_select_components(geri):
    modes = geri.elastic.modes
    scaled = [replace(m, shapes={s: -3.0 * v for s, v in m.shapes.items()}) for m in modes]
    np.testing.assert_allclose(mac_matrix(modes, scaled), mac_matrix(modes, modes), atol=1e-12)
    stations = [s.name for s in geri.stations]
    weights = np.zeros((len(stations), 6))
    weights[:, 2] = 1.0  # dz only
    dz = np.array([[m.shapes[s][2] for s in stations] for m in modes])
    by_hand = (dz @ dz.T) ** 2 / np.outer(np.sum(dz**2, 1), np.sum(dz**2, 1))
    np.testing.assert_allclose(mac_matrix(modes, modes, weights=weights), by_hand, atol=1e-12)
    assert not np.allclose(by_hand, mac_matrix(modes, modes))


def test_alignment_recovers_the_inverse_permutation_and_the_signs(geri):
    other = synthetic_case(geri)
    result = align(geri, [other])
    inverse = tuple(int(i) for i in np.argsort(PERMUTATION))
    assert result.n_independent == 6
    assert result.cases[0].order == tuple(range(6))
    assert result.cases[1].order == inverse
    assert result.cases[1].signs == tuple(SIGNS[i] for i in inverse)
    # 2 % noise costs a few thousandths of MAC (measured 0.997-0.999)
    assert min(result.cases[1].mac) > 0.99
    after = result.mac_after[0]
    assert np.all(np.argmax(after, axis=1) == np.arange(6))
    np.testing.assert_allclose(after, result.mac_before[0][:, list(inverse)])
    # aligned, the two cases carry the same names and the shapes point the same way
    ref, aligned = result.aligned()
    assert ref.mode_names == aligned.mode_names == reference_names(6)
    for a, b in zip(ref.elastic.modes, aligned.elastic.modes, strict=True):
        da, db = a.shapes["acc_tip_right_fwd"], b.shapes["acc_tip_right_fwd"]
        assert da @ db > 0


def test_an_unmatched_mode_goes_to_the_dependent_part_by_frequency(geri):
    """Seed 000 Table 1: modes paired in every case first (reference order), the rest by frequency."""
    second = synthetic_case(geri, seed=1, name="second")
    third = synthetic_case(geri, seed=2, name="third")
    # replace the shape of the third case's copy of Geri mode 3 (index 2) by an unrelated one
    k = PERMUTATION.index(2)
    rng = np.random.default_rng(3)
    modes = list(third.elastic.modes)
    modes[k] = replace(modes[k], shapes={s: rng.standard_normal(6) for s in modes[k].shapes})
    third = replace(third, elastic=replace(third.elastic, modes=tuple(modes)))
    result = align(geri, [second, third])
    assert result.n_independent == 5
    assert result.cases[0].order == (0, 1, 3, 4, 5, 2)
    for case, ac in zip(result.cases[1:], (second, third), strict=True):
        leftover = case.order[5:]
        assert len(leftover) == 1 and ac.elastic.modes[leftover[0]].name == f"m{k + 1}"
    table = result.rows()
    assert [row["part"] for row in table] == ["independent"] * 5 + ["dependent"]
    assert table[5]["mAEWing1"]["original"] == 3  # 1-based like seed 000 Table 1
    assert align(geri, [second, third], n_independent=2).n_independent == 2
    with pytest.raises(ModelError, match="n_independent"):
        align(geri, [second, third], n_independent=6)


def _eigenvalues(aircraft):
    system = build_system(aircraft)
    return linearize(system, trim(system, CONDITION), check=False).eigenvalues(), system


def _eigenvalue_distance(a, b):
    """Largest |λa - λb| over a one-to-one pairing, relative to max(|λa|, 1 rad/s).

    The heading and position eigenvalues are 0 (no relative scale), hence the floor.
    """
    distance = np.abs(a[:, None] - b[None, :])
    rows, cols = linear_sum_assignment(distance)
    return float(np.max(distance[rows, cols] / np.maximum(np.abs(a[rows]), 1.0)))


def test_reorder_is_a_permutation_invariant(geri):
    """Reordering, renaming and flipping modes changes no eigenvalue and no station output."""
    shuffled = reorder(geri, PERMUTATION, reference_names(6), SIGNS)
    assert shuffled.mode_names == reference_names(6)
    original, system_a = _eigenvalues(geri)
    permuted, system_b = _eigenvalues(shuffled)
    # equal models up to round-off in the sums and the 1e-9 trim residual (measured 1e-14)
    assert _eigenvalue_distance(original, permuted) < 1e-9
    # negative control: moving the frequencies without their coefficients is caught
    wrong = replace(
        geri,
        elastic=replace(
            geri.elastic,
            modes=tuple(
                replace(m, frequency=geri.elastic.modes[p].frequency)
                for m, p in zip(geri.elastic.modes, PERMUTATION, strict=True)
            ),
        ),
    )
    assert _eigenvalue_distance(original, _eigenvalues(wrong)[0]) > 1e-2
    # the same n_z at a wing tip for a 0.5 deg midboard step (RK4, 5 ms, 1 s)
    inputs = {"midboard": lambda t: step(t, np.radians(0.5), 0.1)}
    histories = [
        simulate(system, trim(system, CONDITION), 1.0, inputs) for system in (system_a, system_b)
    ]
    a, b = (h.signal("nz_acc_tip_left_fwd") for h in histories)
    assert np.ptp(a) > 0.1  # a real response, not a flat line
    np.testing.assert_allclose(b, a, rtol=0, atol=1e-9)  # measured 1e-15


def test_sign_flip_negates_shapes_and_every_coefficient_of_that_mode(geri):
    flipped = reorder(geri, range(6), signs=(1, -1, 1, 1, 1, 1))
    aero, aero_f = geri.aero.coefficients, flipped.aero.coefficients
    gf, gf_f = geri.elastic.generalized_forces, flipped.elastic.generalized_forces
    for feature in ("eta:mode2", "eta_dot:mode2"):
        j, jf = aero.features.index(feature), aero_f.features.index(feature)
        np.testing.assert_array_equal(aero_f.matrix[:, jf], -aero.matrix[:, j])
        np.testing.assert_array_equal(gf_f.matrix[[0, 2], jf], -gf.matrix[[0, 2], j])
        # the mode's own row and column both flip: its diagonal term stays
        np.testing.assert_array_equal(gf_f.matrix[1, jf], gf.matrix[1, j])
    alpha = gf.features.index("alpha")
    assert gf_f.matrix[1, alpha] == -gf.matrix[1, alpha]
    assert gf_f.matrix[0, alpha] == gf.matrix[0, alpha]
    np.testing.assert_array_equal(
        flipped.elastic.modes[1].shapes["iru"], -geri.elastic.modes[1].shapes["iru"]
    )
    system_a, system_b = build_system(geri), build_system(flipped)
    tp_a, tp_b = trim(system_a, CONDITION), trim(system_b, CONDITION)
    assert tp_b.variables["eta_mode2"] == pytest.approx(-tp_a.variables["eta_mode2"], abs=1e-12)
    ev_a = linearize(system_a, tp_a, check=False).eigenvalues()
    ev_b = linearize(system_b, tp_b, check=False).eigenvalues()
    assert _eigenvalue_distance(ev_a, ev_b) < 1e-9


def test_reorder_rejects_what_is_not_a_permutation(geri):
    with pytest.raises(ModelError, match="permutation"):
        reorder(geri, [0, 0, 1, 2, 3, 4])
    with pytest.raises(ModelError, match="signs"):
        reorder(geri, range(6), signs=[1, 1, 1, 1, 1, 2])
    with pytest.raises(ModelError, match="no elastic modes"):
        align(geri.rigid(), [geri])


def test_cli_align_writes_reordered_files_that_load_and_keep_the_eigenvalues(geri, tmp_path):
    """``flexflight align`` (kept here with its library; the CLI suite is tests/unit/cli)."""
    other = synthetic_case(geri)
    other_file = tmp_path / "second.yaml"
    save_aircraft(other, other_file)
    out = tmp_path / "aligned"
    result = CliRunner().invoke(
        app,
        [
            "align",
            "mAEWing1",
            str(other_file),
            "--json",
            "--out",
            str(out),
            "--plot",
            str(tmp_path / "mac"),
        ],
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    inverse = np.argsort(PERMUTATION)
    assert [row["synthetic"]["original"] - 1 for row in data["table"]] == list(inverse)
    assert (tmp_path / "mac.png").exists() and (tmp_path / "mac.svg").exists()
    reloaded = load_aircraft(out / "second_aligned.yaml")
    assert reloaded.mode_names == reference_names(6)
    assert load_aircraft(out / "mAEWing1_aligned.yaml").mode_names == reference_names(6)
    # the written file is the same aircraft in the new order (the file keeps every digit)
    assert _eigenvalue_distance(_eigenvalues(other)[0], _eigenvalues(reloaded)[0]) < 1e-9
    bad = CliRunner().invoke(app, ["align", "mAEWing1", str(other_file), "--threshold", "1.5"])
    assert bad.exit_code != 0
