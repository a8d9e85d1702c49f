"""Tests of flexflight.core.atmosphere against the U.S. Standard Atmosphere, 1976."""

from __future__ import annotations

import numpy as np
import pytest

from flexflight.core.atmosphere import G0, RHO0, geopotential_altitude, isa

# U.S. Standard Atmosphere, 1976, NOAA/NASA/USAF, Table I (geometric altitude Z):
# Z [m], T [K], p [Pa], rho [kg/m^3]. The table prints 5 (T: 6) significant figures,
# so rounding alone leaves a relative error up to 5e-5; rtol = 1e-4 allows for it and
# for the 5th-digit difference between R = 287.05287 and the table's R*/M0.
TABLE_I = [
    (0.0, 288.150, 1.01325e5, 1.2250),
    (300.0, 286.200, 9.7773e4, 1.1901),
    (1000.0, 281.651, 8.9876e4, 1.1117),
    (5000.0, 255.676, 5.4048e4, 7.3643e-1),
    (10000.0, 223.252, 2.6500e4, 4.1351e-1),
    (15000.0, 216.650, 1.2111e4, 1.9476e-1),
    (20000.0, 216.650, 5.5293e3, 8.8910e-2),
    (25000.0, 221.552, 2.5492e3, 4.0084e-2),
    (30000.0, 226.509, 1.1970e3, 1.8410e-2),
]


@pytest.mark.parametrize(("z", "temperature", "pressure", "density"), TABLE_I)
def test_table_i_geometric_altitudes(
    z: float, temperature: float, pressure: float, density: float
) -> None:
    state = isa(geopotential_altitude(z))
    np.testing.assert_allclose(state.temperature, temperature, rtol=1e-5)
    np.testing.assert_allclose(state.pressure, pressure, rtol=1e-4)
    np.testing.assert_allclose(state.density, density, rtol=1e-4)


def test_layer_bases_at_geopotential_altitudes() -> None:
    # U.S. Standard Atmosphere, 1976, Table 4 (defining layer bases, geopotential H):
    # 11 km: 216.65 K, 22632.06 Pa; 20 km: 5474.889 Pa; 32 km: 228.65 K, 868.0187 Pa.
    # The 1976 document uses R*/M0 = 287.0531 J/(kg K); with R = 287.05287 the
    # base pressures shift by < 5e-6 relative, hence rtol = 1e-5.
    state = isa(np.array([11000.0, 20000.0, 32000.0]))
    np.testing.assert_allclose(state.temperature, [216.65, 216.65, 228.65], rtol=1e-12)
    np.testing.assert_allclose(state.pressure, [22632.06, 5474.889, 868.0187], rtol=1e-5)
    # Density at H = 11 km and 5 km follows from p / (R T): 0.36392 and 0.73612 kg/m^3
    # (5 significant figures, rtol = 1e-4 as for Table I).
    np.testing.assert_allclose(isa(11000.0).density, 0.36392, rtol=1e-4)
    np.testing.assert_allclose(isa(5000.0).density, 0.73612, rtol=1e-4)


def test_sea_level_constants() -> None:
    state = isa(0.0)
    assert G0 == 9.80665
    # rho0 = p0 / (R T0) = 1.2250000 to 8 digits.
    np.testing.assert_allclose(state.density, RHO0, rtol=1e-7)
    # Speed of sound 340.294 m/s, viscosity 1.7894e-5 Pa s (USSA 1976, Table III);
    # table rounding gives rtol 1e-5 / 5e-5.
    np.testing.assert_allclose(state.speed_of_sound, 340.294, rtol=1e-5)
    np.testing.assert_allclose(state.dynamic_viscosity, 1.7894e-5, rtol=5e-5)


def test_shapes_scalar_and_batch() -> None:
    altitudes = np.linspace(0.0, 30000.0, 24).reshape(2, 3, 4)
    state = isa(altitudes)
    for field in state:
        assert np.shape(field) == (2, 3, 4)
    assert np.shape(isa(1000.0).density) == ()
    np.testing.assert_array_equal(state.density[1, 2, 3], isa(altitudes[1, 2, 3]).density)


def test_complex_step_derivative_matches_analytic() -> None:
    # Hydrostatic balance dp/dH = -rho g0 holds exactly in every layer, and the
    # complex step has no subtractive cancellation, so agreement is to ~1e-12.
    h = np.array([-500.0, 5000.0, 11000.0, 15000.0, 20000.0, 25000.0, 31999.0])
    step = 1e-30
    state = isa(h + 1j * step)
    dp_dh = state.pressure.imag / step
    np.testing.assert_allclose(dp_dh, -isa(h).density * G0, rtol=1e-12)
    # Density derivative against central differences away from the layer bases,
    # where d rho/dH has a kink (truncation ~ (dh)^2 rho''' / 6, relative < 1e-7).
    interior = np.abs(h[:, None] - [11000.0, 20000.0]).min(axis=1) > 1.0
    drho = (isa(h + 0.5).density - isa(h - 0.5).density) / 1.0
    np.testing.assert_allclose((state.density.imag / step)[interior], drho[interior], rtol=1e-6)
    np.testing.assert_allclose(state.density.real, isa(h).density, rtol=1e-15)


def test_upper_layers_to_the_top_of_the_1976_model() -> None:
    # U.S. Standard Atmosphere, 1976, Table 4: bases at H = 47, 51, 71 km: 270.65 K, 110.9063 Pa;
    # 270.65 K, 66.93887 Pa; 214.65 K, 3.956420 Pa; the top H = 84.852 km is at 186.946 K.
    # Same tolerance as the lower bases (R = 287.05287 vs the standard's 287.0531).
    state = isa(np.array([47000.0, 51000.0, 71000.0, 84852.0]))
    np.testing.assert_allclose(state.temperature, [270.65, 270.65, 214.65, 186.946], rtol=1e-6)
    np.testing.assert_allclose(state.pressure[:3], [110.9063, 66.93887, 3.956420], rtol=1e-5)


@pytest.mark.parametrize("bad", [-611.0, 84852.5, np.nan])
def test_out_of_range_raises_naming_value(bad: float) -> None:
    with pytest.raises(ValueError, match=str(bad)):
        isa(np.array([0.0, bad]))
