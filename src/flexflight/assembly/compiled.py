"""Compiled (numba) right-hand side and RK4 loop of the mean-axis flexible aircraft.

The same equations as :func:`flexflight.assembly.kernel.evaluate` (its
``derivative``), written as scalar loops over a batch of real float64 states
so that numba compiles them to machine code; the numpy kernel stays the
reference and the tests hold the two equal to round-off.

Numba is the optional dependency ``fast`` and is imported on first use, not
when this module is imported. The functions marked ``@_kernel`` stay plain
Python here; :func:`_compiled` builds their ``numba.njit(cache=True,
error_model="numpy")`` dispatchers once, in a namespace of their own (fastmath
off, so IEEE semantics are kept; division by zero gives inf/NaN as in numpy).

Differences from the numpy path, all at round-off level: sums run in a fixed
scalar order instead of BLAS order, the quasi-static modes are solved by an
LU factorization with partial pivoting written out here (LAPACK ``gesv`` in
numpy), and the α̇/β̇ terms are added to the coefficient rows before the loads
are formed (the loads are linear in the rows, so this is the same sum).
A singular quasi-static or α̇/β̇ system gives inf/NaN instead of raising.
"""

from __future__ import annotations

import functools
import math
import types
from collections.abc import Callable
from typing import Any, NamedTuple, TypeVar

import numpy as np
from numpy.typing import NDArray

from flexflight.assembly.kernel import (
    INSIDE,
    LOW_AIRSPEED,
    MIN_AIRSPEED,
    N_GUST,
    N_RIGID,
    OUTSIDE_ATMOSPHERE,
    envelope_error,
)
from flexflight.assembly.parameters import LEADING_FEATURES, Parameters
from flexflight.assembly.system import System
from flexflight.core.atmosphere import (
    BASE_ALTITUDE,
    BASE_PRESSURE,
    BASE_TEMPERATURE,
    G0,
    GAMMA,
    LAPSE_RATE,
    MAX_ALTITUDE,
    MIN_ALTITUDE,
    R_AIR,
    RHO0,
    layer_state,
)
from flexflight.errors import ModelError

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
_F = TypeVar("_F", bound=Callable[..., Any])

_N_LEADING = len(LEADING_FEATURES)

LANES = 16
"""Runs per block of the batched compiled RK4, SIMD over the run axis [-]."""
_WIDTH = 1  # lanes of the kernels, a compile-time constant of each build (_compiled)
_KERNELS: list[Callable[..., Any]] = []
_prange = range  # numba.prange in the namespace of the compiled kernels
_ALLOCATING = frozenset({"_rows_batch", "_rk4_batch"})
"""The kernels that allocate arrays (numba's runtime; see :func:`_compiled`)."""


class CompiledParameters(NamedTuple):
    """Plain arrays and scalars of :class:`~flexflight.assembly.parameters.Parameters`.

    Numba takes this tuple as one argument. Tables are flattened: table ``t``
    has ``table_ndim[t]`` dimensions; dimension ``d`` queries variable
    ``table_variable[t, d]`` (0 alpha [rad], 1 beta [rad], 2 Mach [-]) on the
    breakpoints ``table_grids[table_grid_start[t, d]:][:table_grid_size[t, d]]``;
    its values, C-ordered, start at ``table_values[table_value_start[t]]`` and
    add to coefficient row ``table_row[t]``.
    """

    mass: float  # [kg]
    inertia: FloatArray  # [3, 3] [kg m²]
    inertia_inv: FloatArray  # [3, 3] [1/(kg m²)]
    area: float  # [m²]
    span: float  # [m]
    chord: float  # [m]
    stability_axes: bool
    moment_arm: FloatArray  # [3] [m]
    matrix: FloatArray  # [6 + n_active, n_features]
    matrix_t: FloatArray  # [n_features, 6 + n_active]: matrix transposed (C order)
    n_controls: int
    engine_position: FloatArray  # [n_e, 3] [m]
    engine_direction: FloatArray  # [n_e, 3]
    engine_thrust: FloatArray  # [n_e] [N]
    engine_exponent: FloatArray  # [n_e]
    force_length: float  # [m]
    omega: FloatArray  # [n_active] [rad/s]
    zeta: FloatArray  # [n_active]
    generalized_mass: FloatArray  # [n_active] [kg m²]
    dynamic: IntArray  # [n_dynamic]
    quasi_static: IntArray  # [n_qs]
    wind_e: FloatArray  # [3] [m/s]
    has_implicit_rates: bool
    table_row: IntArray  # [n_tables]
    table_ndim: IntArray  # [n_tables]
    table_variable: IntArray  # [n_tables, max_dim]
    table_grid_start: IntArray  # [n_tables, max_dim]
    table_grid_size: IntArray  # [n_tables, max_dim]
    table_grids: FloatArray
    table_value_start: IntArray  # [n_tables]
    table_values: FloatArray
    station_position: FloatArray  # [n_s, 3] relative to the c.g. [m]
    station_shapes: FloatArray  # [n_s, n_active, 6] [m, rad]
    station_modal: FloatArray  # [n_active, n_s * 6]: station_shapes[s, a, k] at column 6 s + k
    station_dynamic: FloatArray  # [n_dynamic, n_s * 3]: station_shapes[s, dynamic[i], k], k < 3


def compiled_parameters(p: Parameters) -> CompiledParameters:
    """Extract the plain arrays and scalars the compiled kernel takes.

    Parameters
    ----------
    p
        Kernel parameters of a system (``system.params``).

    Returns
    -------
    CompiledParameters
        C-contiguous float64 / int64 arrays and Python scalars, with the same
        array ranks for every aircraft (numba compiles one specialization).
    """
    if p.matrix.ndim != 2:
        raise ModelError(
            f"the compiled kernel takes one coefficient matrix; got a batch of shape "
            f"{p.matrix.shape} (use the numpy kernel for batched derivatives)"
        )
    if p.n_lag_states:
        raise ModelError(
            "the compiled kernel has no aerodynamic lag states; use the numpy kernel "
            "(compiled=False) for a system built with lags"
        )
    variables = {"alpha": 0, "beta": 1, "mach": 2}
    n_tables = len(p.tables)
    max_dim = max([len(part.variables) for part in p.tables], default=1)
    table_variable = np.zeros((n_tables, max_dim), dtype=np.int64)
    grid_start = np.zeros((n_tables, max_dim), dtype=np.int64)
    grid_size = np.zeros((n_tables, max_dim), dtype=np.int64)
    value_start = np.zeros(n_tables, dtype=np.int64)
    grids: list[FloatArray] = []
    values: list[FloatArray] = []
    n_grid = n_values = 0
    for t, part in enumerate(p.tables):
        for d, (name, grid) in enumerate(zip(part.variables, part.table.breakpoints, strict=True)):
            table_variable[t, d] = variables[name]
            grid_start[t, d] = n_grid
            grid_size[t, d] = grid.size
            n_grid += grid.size
            grids.append(np.asarray(grid, dtype=np.float64).ravel())
        value_start[t] = n_values
        n_values += part.table.values.size
        values.append(np.asarray(part.table.values, dtype=np.float64).ravel())

    def floats(a: object, shape: tuple[int, ...] | None = None) -> FloatArray:
        array = np.ascontiguousarray(a, dtype=np.float64)
        return array if shape is None else array.reshape(shape)

    def ints(a: object) -> IntArray:
        return np.ascontiguousarray(a, dtype=np.int64).reshape(-1)

    n_stations = p.station_position.shape[0]
    shapes = floats(p.station_shapes, (n_stations, p.n_active, 6))

    return CompiledParameters(
        mass=float(p.mass),
        inertia=floats(p.inertia, (3, 3)),
        inertia_inv=floats(p.inertia_inv, (3, 3)),
        area=float(p.area),
        span=float(p.span),
        chord=float(p.chord),
        stability_axes=bool(p.stability_axes),
        moment_arm=floats(p.moment_arm, (3,)),
        matrix=floats(p.matrix),
        matrix_t=floats(np.transpose(p.matrix)),
        n_controls=int(p.n_controls),
        engine_position=floats(p.engine_position, (-1, 3)),
        engine_direction=floats(p.engine_direction, (-1, 3)),
        engine_thrust=floats(p.engine_thrust, (-1,)),
        engine_exponent=floats(p.engine_exponent, (-1,)),
        force_length=float(p.force_length),
        omega=floats(p.omega, (-1,)),
        zeta=floats(p.zeta, (-1,)),
        generalized_mass=floats(p.generalized_mass, (-1,)),
        dynamic=ints(p.dynamic),
        quasi_static=ints(p.quasi_static),
        wind_e=floats(p.wind_e, (3,)),
        has_implicit_rates=bool(p.has_implicit_rates),
        table_row=ints([part.row for part in p.tables]),
        table_ndim=ints([len(part.variables) for part in p.tables]),
        table_variable=table_variable,
        table_grid_start=grid_start,
        table_grid_size=grid_size,
        table_grids=np.concatenate(grids) if grids else np.zeros(0),
        table_value_start=value_start,
        table_values=np.concatenate(values) if values else np.zeros(0),
        station_position=floats(p.station_position, (-1, 3)),
        station_shapes=shapes,
        station_modal=floats(shapes.transpose(1, 0, 2), (p.n_active, 6 * n_stations)),
        station_dynamic=floats(
            shapes[:, p.dynamic, :3].transpose(1, 0, 2), (len(p.dynamic), 3 * n_stations)
        ),
    )


def _kernel(function: _F) -> _F:
    """Mark ``function`` for compilation by :func:`_compiled`."""
    _KERNELS.append(function)
    return function


@functools.cache
def _compiled(width: int = 1) -> types.SimpleNamespace:
    """Import numba and compile every ``@_kernel`` function for ``width`` lanes; their
    dispatchers by name.

    Each kernel is rebuilt from its code on a copy of this module's globals in
    which the kernels are their dispatchers, ``_prange`` is ``numba.prange`` and
    ``_WIDTH`` is ``width``. Numba looks callees up there when a caller is first
    compiled, so compiled callers call compiled callees, and freezes ``_WIDTH`` as a
    constant: the loops over lanes have a fixed trip count (straight scalar code for one
    lane, unrolled SIMD code for :data:`LANES`). This module's namespace is left as it is.
    """
    try:
        import numba
    except ImportError as error:
        raise ModelError("numba is not installed; pip install flexflight[fast]") from error
    namespace = dict(globals())
    namespace["_prange"] = numba.prange
    namespace["_WIDTH"] = width
    namespace["layer_state"] = numba.njit(cache=True)(layer_state)  # shared with core.isa
    for function in _KERNELS:
        rebuilt = types.FunctionType(
            function.__code__,
            namespace,
            function.__name__,
            function.__defaults__,
            function.__closure__,
        )
        # one on-disk cache entry per width (numba keys its cache by the qualified name)
        rebuilt.__qualname__ = function.__qualname__ + ("" if width == 1 else f"_{width}_lanes")
        # without numba's runtime (no reference counts) unless the kernel allocates or, in a
        # build of several lanes, calls dgemm (_product): a call otherwise increments and
        # decrements, atomically, the count of every array it is passed (some 30 in
        # CompiledParameters), which cost as much as the derivative's arithmetic; numba's own
        # allocation-free helpers are compiled so too (its private option ``_nrt``)
        runtime: dict[str, Any] = {
            "_nrt": function.__name__ in _ALLOCATING or (width > 1 and function is _product)
        }
        namespace[function.__name__] = numba.njit(
            cache=True,
            error_model="numpy",
            parallel=function.__name__ == "_rk4_batch",
            **runtime,
        )(rebuilt)
    kernels = {f.__name__: namespace[f.__name__] for f in _KERNELS}
    # one block needs no thread pool: waking its threads costs milliseconds on a loaded machine
    serial = types.FunctionType(_rk4_batch.__code__, namespace, "_rk4_batch")
    serial.__qualname__ = f"{_rk4_batch.__qualname__}_serial_{width}"
    kernels["_rk4_serial"] = numba.njit(cache=True, error_model="numpy")(serial)
    return types.SimpleNamespace(**kernels)


@_kernel
def _atmosphere(altitude: float) -> tuple[float, float, bool]:
    """ISA density [kg/m³] and speed of sound [m/s] at a geopotential altitude [m].

    The third value is False (and the others NaN) outside [MIN_ALTITUDE, MAX_ALTITUDE].
    """
    if not (altitude >= MIN_ALTITUDE and altitude <= MAX_ALTITUDE):
        return math.nan, math.nan, False
    layer = 0
    for i in range(1, len(BASE_ALTITUDE)):
        if altitude >= BASE_ALTITUDE[i]:
            layer = i
    temperature, pressure = layer_state(
        altitude - BASE_ALTITUDE[layer],
        BASE_TEMPERATURE[layer],
        BASE_PRESSURE[layer],
        LAPSE_RATE[layer],
    )
    density = pressure / (R_AIR * temperature)
    return density, math.sqrt(GAMMA * R_AIR * temperature), True


_TAN_PI_8 = math.sqrt(2.0) - 1.0  # tan(π/8) [-]
_ATAN_SERIES = tuple((-1.0) ** k / (2 * k + 1) for k in range(11))
"""Taylor coefficients of atan(t)/t in t², k = 0 ... 10: for |t| ≤ tan(π/16) (t² ≤ 0.0396) the
first omitted term, (t²)¹¹/23 ≤ 1.6e-17, is below the float64 rounding of the sum."""


@_kernel
def _atan2(y: float, x: float) -> float:
    """atan2(y, x) [rad] in arithmetic and square roots only, so that a loop over lanes that
    calls it vectorizes (LLVM has no vector atan2 without a vector math library).

    The angle to the nearer axis, atan(a) with a = min/max of |x|, |y| in [0, 1], is reduced
    to |t| ≤ tan(π/8) by atan(a) = π/4 + atan((a − 1)/(a + 1)), halved once by
    atan(t) = 2 atan(t/(1 + √(1 + t²))) and summed as its Taylor series
    (:data:`_ATAN_SERIES`), then placed in its octant. Absolute error a few 1e-16 rad for
    finite arguments; atan2(0, 0) = 0; the sign of y is kept (atan2(±0, x < 0) = ±π).
    """
    ax, ay = abs(x), abs(y)
    large, small = max(ax, ay), min(ax, ay)
    a = small / large if large > 0 else 0.0
    shifted = a > _TAN_PI_8
    t = (a - 1.0) / (a + 1.0) if shifted else a
    t = t / (1.0 + math.sqrt(1.0 + t * t))
    s = t * t
    series = 0.0
    for k in range(len(_ATAN_SERIES) - 1, -1, -1):
        series = series * s + _ATAN_SERIES[k]
    angle = 2.0 * (t * series) + (math.pi / 4 if shifted else 0.0)
    angle = math.pi / 2 - angle if ay > ax else angle
    angle = math.pi - angle if x < 0 else angle
    return math.copysign(angle, y)


@_kernel
def _angle(y: float, x: float) -> float:
    """atan2(y, x) [rad]: the library's for one lane, :func:`_atan2` for several lanes."""
    return math.atan2(y, x) if _WIDTH == 1 else _atan2(y, x)


@_kernel
def _table(p: CompiledParameters, t: int, query: FloatArray, cell: IntArray) -> float:
    """Multilinear value of table ``t`` with end-cell extrapolation.

    ``query`` [3] holds (alpha [rad], beta [rad], Mach [-]); ``cell`` is int
    workspace of at least ``table_ndim[t]`` entries. Same cells, weights and
    corner order as :func:`flexflight.core.interpolation.multilinear`.
    """
    ndim = p.table_ndim[t]
    for d in range(ndim):
        start = p.table_grid_start[t, d]
        size = p.table_grid_size[t, d]
        q = query[p.table_variable[t, d]]
        count = 0  # searchsorted(grid, q, side="right")
        high = size
        while count < high:
            mid = (count + high) // 2
            if p.table_grids[start + mid] <= q:
                count = mid + 1
            else:
                high = mid
        cell[d] = min(max(count - 1, 0), size - 2)
    result = 0.0
    for corner in range(2**ndim):
        weight = 1.0
        flat = 0
        for d in range(ndim):
            bit = (corner >> (ndim - 1 - d)) & 1
            start = p.table_grid_start[t, d]
            i = cell[d]
            lower = p.table_grids[start + i]
            w = (query[p.table_variable[t, d]] - lower) / (p.table_grids[start + i + 1] - lower)
            weight = weight * (w if bit else 1 - w)
            flat = flat * p.table_grid_size[t, d] + i + bit
        result = result + weight * p.table_values[p.table_value_start[t] + flat]
    return result


@_kernel
def _lu_factor(a: FloatArray, n: int, pivot: IntArray) -> None:
    """In-place LU factorization with partial pivoting of ``a`` [n*n], row-major."""
    for k in range(n):
        best = k
        for i in range(k + 1, n):
            if abs(a[i * n + k]) > abs(a[best * n + k]):
                best = i
        pivot[k] = best
        if best != k:
            for j in range(n):
                a[k * n + j], a[best * n + j] = a[best * n + j], a[k * n + j]
        for i in range(k + 1, n):
            a[i * n + k] = a[i * n + k] / a[k * n + k]
            for j in range(k + 1, n):
                a[i * n + j] = a[i * n + j] - a[i * n + k] * a[k * n + j]


@_kernel
def _lu_solve(a: FloatArray, n: int, pivot: IntArray, b: FloatArray) -> None:
    """Solve in place for ``b`` [n] with the factors of :func:`_lu_factor`."""
    for k in range(n):
        if pivot[k] != k:
            b[k], b[pivot[k]] = b[pivot[k]], b[k]
    for i in range(n):
        for j in range(i):
            b[i] = b[i] - a[i * n + j] * b[j]
    for i in range(n - 1, -1, -1):
        for j in range(i + 1, n):
            b[i] = b[i] - a[i * n + j] * b[j]
        b[i] = b[i] / a[i * n + i]


@_kernel
def _quasi_static(
    p: CompiledParameters,
    rows: FloatArray,
    eta_qs: FloatArray,
    lu: FloatArray,
    pivot: IntArray,
    scale: float,
) -> None:
    """Solve the quasi-static modes of ``rows`` into ``eta_qs`` and add their rows.

    ``lu`` holds the factors of ``diag(M ω²) − scale · CQ_η`` (``scale`` =
    q̄ S L_Q [N m]) for the quasi-static modes.
    """
    n_qs = p.quasi_static.size
    eta0 = _N_LEADING + p.n_controls
    for i in range(n_qs):
        eta_qs[i] = scale * rows[6 + p.quasi_static[i]]
    _lu_solve(lu, n_qs, pivot, eta_qs)
    for r in range(rows.size):
        total = 0.0
        for j in range(n_qs):
            total += eta_qs[j] * p.matrix[r, eta0 + p.quasi_static[j]]
        rows[r] = rows[r] + total


# rows of the lane workspace ``work`` [n, lanes]: quantity w of lane j is work[w, j]
_W_C = 0  # body-to-earth direction cosines c00, c01, c02, c10, ..., c22
_W_AIR = 9  # air velocity, body axes [m/s] (3 rows)
_W_SPEED, _W_ALPHA, _W_BETA, _W_MACH, _W_DENSITY = 12, 13, 14, 15, 16  # SI
_W_QBAR, _W_QBAR_S, _W_COS, _W_SIN = 17, 18, 19, 20  # [Pa], [N], cos α, sin α
_W_THRUST = 21  # thrust force [N] (3 rows) and moment [N m] (3 rows), body axes
_W_FORCE = 27  # aerodynamic plus thrust force, body axes [N] (3 rows)
_W_MOMENT = 30  # aerodynamic plus thrust moment about the c.g., body axes [N m] (3 rows)
_W_SIZED = 33  # first row of the blocks sized by the aircraft (_lane_blocks)
# outputs (System.outputs): air data, attitude, γ, h, velocities, rates and load factors at
# the c.g., then η and η̇ of the active modes, then the quantities of each station
_N_CG_OUTPUTS = 19
_N_STATION_OUTPUTS = 18


@_kernel
def _workspace_sizes(p: CompiledParameters) -> tuple[int, int, int]:
    """Rows of the lane workspace and lengths of the float and int scratch of one lane."""
    n_rows, n_features = p.matrix.shape
    n_qs = p.quasi_static.size
    n_stations = p.station_position.shape[0]
    n_work = _W_SIZED + n_features + 3 * n_rows + 3 * n_qs + 15 * n_stations
    return n_work, n_qs * n_qs + n_rows + n_qs + 3, n_qs + p.table_variable.shape[1]


@_kernel
def _lane_blocks(p: CompiledParameters) -> tuple[int, int, int, int, int, int, int]:
    """First workspace rows of the features, coefficient rows, unit α̇ rows, unit β̇ rows,
    η_qs, η_qs of the unit α̇ rows and η_qs of the unit β̇ rows."""
    n_rows, n_features = p.matrix.shape
    n_qs = p.quasi_static.size
    features = _W_SIZED
    rows = features + n_features
    eta_qs = rows + 3 * n_rows
    return (
        features,
        rows,
        rows + n_rows,
        rows + 2 * n_rows,
        eta_qs,
        eta_qs + n_qs,
        eta_qs + 2 * n_qs,
    )


@_kernel
def _product(a_t: FloatArray, b: FloatArray, b0: int, c: FloatArray, c0: int) -> None:
    """Rows ``c0 ... c0 + m`` of ``c`` [., lanes] = ``a_t.T`` [m, n] times rows ``b0 ... b0 + n``
    of ``b`` [., lanes], for ``a_t`` [n, m] (the matrix transposed).

    One lane: the sum of each row in the order of ``f`` (as a scalar loop), accumulated for all
    rows at once with the rows innermost, so that the loop over rows vectorizes; no array views
    (each costs two atomic reference-count updates). Several lanes: dgemm (LLVM leaves the
    loop nest scalar over lanes: it cannot prove that ``b`` and ``c`` do not overlap).
    """
    n, m = a_t.shape
    if _WIDTH == 1:
        first = np.uint64(c0)  # unsigned rows: no negative-index wrap, so the loop vectorizes
        for r in range(m):
            c[first + np.uint64(r), 0] = 0.0
        for f in range(n):
            factor = b[b0 + f, 0]
            for r in range(m):
                c[first + np.uint64(r), 0] += a_t[f, r] * factor
    elif m and n:
        np.dot(a_t.T, b[b0 : b0 + n], c[c0 : c0 + m])
    else:
        c[c0 : c0 + m] = 0.0


@_kernel
def _body_force(
    p: CompiledParameters, c0: float, c1: float, c2: float, ca: float, sa: float
) -> tuple[float, float, float]:
    """Body-axis force coefficients (CX, CY, CZ) of force rows (c0, c1, c2), cos α, sin α."""
    if p.stability_axes:
        return -c0 * ca + c2 * sa, c1, -c0 * sa - c2 * ca
    return c0, c1, c2


@_kernel
def _quasi_static_lane(
    p: CompiledParameters, work: FloatArray, j: int, scratch: FloatArray, iscratch: IntArray
) -> None:
    """Solve the quasi-static modes of lane ``j`` and add their rows, for the coefficient
    rows and (with α̇, β̇ terms) the unit α̇ and β̇ rows; ``scratch``/``iscratch`` of one lane."""
    _, ro, _, _, eq, _, _ = _lane_blocks(p)
    n_rows = p.matrix.shape[0]
    n_qs = p.quasi_static.size
    eta0 = _N_LEADING + p.n_controls
    lu = scratch[0 : n_qs * n_qs]
    line = scratch[n_qs * n_qs : n_qs * n_qs + n_rows]
    eta = scratch[n_qs * n_qs + n_rows : n_qs * n_qs + n_rows + n_qs]
    pivot = iscratch[0:n_qs]
    scale = work[_W_QBAR_S, j] * p.force_length
    for i in range(n_qs):
        for k in range(n_qs):
            lu[i * n_qs + k] = -(scale * p.matrix[6 + p.quasi_static[i], eta0 + p.quasi_static[k]])
        qi = p.quasi_static[i]
        lu[i * n_qs + i] = (
            p.generalized_mass[qi] * p.omega[qi] ** 2 - scale * p.matrix[6 + qi, eta0 + qi]
        )
    _lu_factor(lu, n_qs, pivot)
    for b in range(3 if p.has_implicit_rates else 1):  # coefficient, unit α̇, unit β̇ rows
        rows, etas = ro + b * n_rows, eq + b * n_qs
        for r in range(n_rows):
            line[r] = work[rows + r, j]
        _quasi_static(p, line, eta, lu, pivot, scale)
        for r in range(n_rows):
            work[rows + r, j] = line[r]
        for i in range(n_qs):
            work[etas + i, j] = eta[i]


@_kernel
def _derivative_lanes(
    p: CompiledParameters,
    x: FloatArray,
    u: FloatArray,
    out: FloatArray,
    work: FloatArray,
    scratch: FloatArray,
    iscratch: IntArray,
    status: IntArray,
) -> None:
    """State derivatives of the lanes ``x`` [n_x, lanes] at inputs ``u`` [n_u, lanes] into
    ``out`` [n_x, lanes], the lane (batch) axis innermost so that the loops over lanes
    compile to SIMD instructions.

    ``work`` [n_work, lanes] (:func:`_workspace_sizes`) receives the intermediate quantities
    (rows ``_W_*`` and :func:`_lane_blocks`, read by :func:`_outputs_lanes`); ``scratch`` and
    ``iscratch`` serve one lane at a time. ``status[j]`` receives the envelope status of lane
    ``j`` (:func:`flexflight.assembly.kernel.envelope_status`): INSIDE, or (its ``out`` then
    undefined) OUTSIDE_ATMOSPHERE or LOW_AIRSPEED.
    """
    n_rows, n_features = p.matrix.shape
    n_c = p.n_controls
    n_e = p.engine_thrust.size
    n_d = p.dynamic.size
    n_qs = p.quasi_static.size
    n_active = p.omega.size
    eta0 = _N_LEADING + n_c
    eta_dot0 = eta0 + n_active
    lanes = _WIDTH
    fe, ro, ra, rb, _, _, _ = _lane_blocks(p)
    wind = p.wind_e
    gust = n_c + n_e

    # attitude and air velocity: steady wind (earth axes) and gusts (body axes)
    for j in range(lanes):
        q0, q1, q2, q3 = x[6, j], x[7, j], x[8, j], x[9, j]
        c00 = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3
        c01 = 2 * (q1 * q2 - q0 * q3)
        c02 = 2 * (q1 * q3 + q0 * q2)
        c10 = 2 * (q1 * q2 + q0 * q3)
        c11 = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3
        c12 = 2 * (q2 * q3 - q0 * q1)
        c20 = 2 * (q1 * q3 - q0 * q2)
        c21 = 2 * (q2 * q3 + q0 * q1)
        c22 = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3
        work[_W_C + 0, j], work[_W_C + 1, j], work[_W_C + 2, j] = c00, c01, c02
        work[_W_C + 3, j], work[_W_C + 4, j], work[_W_C + 5, j] = c10, c11, c12
        work[_W_C + 6, j], work[_W_C + 7, j], work[_W_C + 8, j] = c20, c21, c22
        air_x = x[0, j] - (c00 * wind[0] + c10 * wind[1] + c20 * wind[2] + u[gust, j])
        air_y = x[1, j] - (c01 * wind[0] + c11 * wind[1] + c21 * wind[2] + u[gust + 1, j])
        air_z = x[2, j] - (c02 * wind[0] + c12 * wind[1] + c22 * wind[2] + u[gust + 2, j])
        work[_W_AIR + 0, j], work[_W_AIR + 1, j], work[_W_AIR + 2, j] = air_x, air_y, air_z
        work[_W_SPEED, j] = math.sqrt(air_x**2 + air_y**2 + air_z**2)

    # air data: no library call in a build of several lanes (_angle), so this loop vectorizes
    for j in range(lanes):
        air_x, air_y, air_z = work[_W_AIR + 0, j], work[_W_AIR + 1, j], work[_W_AIR + 2, j]
        vu, vw = x[0, j], x[2, j]
        alpha = _angle(air_z, air_x)
        plane = math.sqrt(air_x * air_x + air_z * air_z)
        work[_W_ALPHA, j] = alpha
        work[_W_BETA, j] = _angle(air_y, plane)
        work[fe + 3, j] = _angle(vu * air_z - vw * air_x, vu * air_x + vw * air_z)
        if not p.stability_axes:
            work[_W_COS, j], work[_W_SIN, j] = 1.0, 0.0
        elif lanes == 1:
            work[_W_COS, j], work[_W_SIN, j] = math.cos(alpha), math.sin(alpha)
        else:  # cos and sin of atan2(air_z, air_x), without library calls
            work[_W_COS, j], work[_W_SIN, j] = air_x / plane, air_z / plane
    # atmosphere and thrust: library calls, one lane at a time
    for j in range(lanes):
        speed = work[_W_SPEED, j]
        density, sound, inside = _atmosphere(-x[12, j])
        status[j] = INSIDE if inside else OUTSIDE_ATMOSPHERE
        if inside and not speed >= MIN_AIRSPEED:
            status[j] = LOW_AIRSPEED
        work[_W_MACH, j] = speed / sound
        work[_W_DENSITY, j] = density
        for k in range(6):
            work[_W_THRUST + k, j] = 0.0
        for e in range(n_e):
            exponent = p.engine_exponent[e]  # x ** 0 is 1 for every x: no pow call then
            lapse = 1.0 if exponent == 0.0 else (density / RHO0) ** exponent
            engine = u[n_c + e, j] * p.engine_thrust[e] * lapse
            dx = engine * p.engine_direction[e, 0]
            dy = engine * p.engine_direction[e, 1]
            dz = engine * p.engine_direction[e, 2]
            rx, ry, rz = p.engine_position[e, 0], p.engine_position[e, 1], p.engine_position[e, 2]
            work[_W_THRUST + 0, j] += dx
            work[_W_THRUST + 1, j] += dy
            work[_W_THRUST + 2, j] += dz
            work[_W_THRUST + 3, j] += ry * dz - rz * dy
            work[_W_THRUST + 4, j] += rz * dx - rx * dz
            work[_W_THRUST + 5, j] += rx * dy - ry * dx

    # features (α̇ = β̇ = 0, η_qs = 0) and coefficient rows: matrix times features
    for j in range(lanes):
        speed = work[_W_SPEED, j]
        qbar = 0.5 * work[_W_DENSITY, j] * speed**2
        work[_W_QBAR, j] = qbar
        work[_W_QBAR_S, j] = qbar * p.area
        inv_speed = 1.0 / speed
        work[fe + 0, j] = 1.0
        work[fe + 1, j] = work[_W_ALPHA, j]
        work[fe + 2, j] = work[_W_BETA, j]
        work[fe + 4, j] = 0.0
        work[fe + 5, j] = 0.0
        work[fe + 6, j] = x[3, j] * inv_speed
        work[fe + 7, j] = x[4, j] * inv_speed
        work[fe + 8, j] = x[5, j] * inv_speed
    for i in range(n_c):
        for j in range(lanes):
            work[fe + _N_LEADING + i, j] = u[i, j]
    for f in range(eta0, n_features):
        for j in range(lanes):
            work[fe + f, j] = 0.0
    for i in range(n_d):
        m = p.dynamic[i]
        for j in range(lanes):
            work[fe + eta0 + m, j] = x[N_RIGID + i, j]
            work[fe + eta_dot0 + m, j] = x[N_RIGID + n_d + i, j] / work[_W_SPEED, j]
    _product(p.matrix_t, work, fe, work, ro)
    if p.table_row.size:
        query = scratch[scratch.size - 3 :]
        cell = iscratch[n_qs:]
        for j in range(lanes):
            query[0], query[1], query[2] = work[_W_ALPHA, j], work[_W_BETA, j], work[_W_MACH, j]
            for t in range(p.table_row.size):
                work[ro + p.table_row[t], j] += _table(p, t, query, cell)

    # quasi-static modes, α̇ and β̇ from the translational accelerations they cause
    if p.has_implicit_rates:
        for r in range(n_rows):
            for j in range(lanes):
                inv_speed = 1.0 / work[_W_SPEED, j]
                work[ra + r, j] = p.matrix[r, 4] * inv_speed
                work[rb + r, j] = p.matrix[r, 5] * inv_speed
    if n_qs:
        for j in range(lanes):
            _quasi_static_lane(p, work, j, scratch, iscratch)
    if p.has_implicit_rates:
        for j in range(lanes):
            vu, vv, vw = x[0, j], x[1, j], x[2, j]
            wp, wq, wr = x[3, j], x[4, j], x[5, j]
            ca, sa = work[_W_COS, j], work[_W_SIN, j]
            qbar_s = work[_W_QBAR_S, j]
            gx, gy, gz = G0 * work[_W_C + 6, j], G0 * work[_W_C + 7, j], G0 * work[_W_C + 8, j]
            fx, fy, fz = _body_force(p, work[ro + 0, j], work[ro + 1, j], work[ro + 2, j], ca, sa)
            ax = (qbar_s * fx + work[_W_THRUST + 0, j]) / p.mass + gx - (wq * vw - wr * vv)
            ay = (qbar_s * fy + work[_W_THRUST + 1, j]) / p.mass + gy - (wr * vu - wp * vw)
            az = (qbar_s * fz + work[_W_THRUST + 2, j]) / p.mass + gz - (wp * vv - wq * vu)
            fx, fy, fz = _body_force(p, work[ra + 0, j], work[ra + 1, j], work[ra + 2, j], ca, sa)
            dax, day, daz = qbar_s * fx / p.mass, qbar_s * fy / p.mass, qbar_s * fz / p.mass
            fx, fy, fz = _body_force(p, work[rb + 0, j], work[rb + 1, j], work[rb + 2, j], ca, sa)
            dbx, dby, dbz = qbar_s * fx / p.mass, qbar_s * fy / p.mass, qbar_s * fz / p.mass
            uw2 = vu * vu + vw * vw
            speed2 = uw2 + vv * vv
            alpha_x, alpha_z = -vw / uw2, vu / uw2
            beta_scale = speed2 * math.sqrt(uw2)
            beta_x, beta_y, beta_z = -vu * vv / beta_scale, uw2 / beta_scale, -vv * vw / beta_scale
            a11 = 1 - (alpha_x * dax + alpha_z * daz)
            a12 = -(alpha_x * dbx + alpha_z * dbz)
            a21 = -(beta_x * dax + beta_y * day + beta_z * daz)
            a22 = 1 - (beta_x * dbx + beta_y * dby + beta_z * dbz)
            b1 = alpha_x * ax + alpha_z * az
            b2 = beta_x * ax + beta_y * ay + beta_z * az
            det = a11 * a22 - a12 * a21
            # the α̇ and β̇ solution, kept in the (now free) α̇/β̇ feature rows
            work[fe + 4, j] = (b1 * a22 - a12 * b2) / det
            work[fe + 5, j] = (a11 * b2 - a21 * b1) / det
        for r in range(n_rows):
            for j in range(lanes):
                work[ro + r, j] = work[ro + r, j] + work[fe + 4, j] * work[ra + r, j]
                work[ro + r, j] = work[ro + r, j] + work[fe + 5, j] * work[rb + r, j]

    # loads, rigid-body and modal equations
    inertia = p.inertia
    inv = p.inertia_inv
    arm = p.moment_arm
    # (short loops, each storing few rows, so that LLVM vectorizes them)
    for j in range(lanes):
        ca, sa = work[_W_COS, j], work[_W_SIN, j]
        qbar_s = work[_W_QBAR_S, j]
        fx, fy, fz = _body_force(p, work[ro + 0, j], work[ro + 1, j], work[ro + 2, j], ca, sa)
        fx, fy, fz = qbar_s * fx, qbar_s * fy, qbar_s * fz
        if p.stability_axes:
            roll, yaw = (
                work[ro + 3, j] * ca - work[ro + 5, j] * sa,
                work[ro + 3, j] * sa + work[ro + 5, j] * ca,
            )
        else:
            roll, yaw = work[ro + 3, j], work[ro + 5, j]
        mx = qbar_s * roll * p.span + (arm[1] * fz - arm[2] * fy) + work[_W_THRUST + 3, j]
        my = (
            qbar_s * work[ro + 4, j] * p.chord
            + (arm[2] * fx - arm[0] * fz)
            + work[_W_THRUST + 4, j]
        )
        mz = qbar_s * yaw * p.span + (arm[0] * fy - arm[1] * fx) + work[_W_THRUST + 5, j]
        fx, fy, fz = (
            fx + work[_W_THRUST + 0, j],
            fy + work[_W_THRUST + 1, j],
            fz + work[_W_THRUST + 2, j],
        )
        work[_W_FORCE + 0, j], work[_W_FORCE + 1, j], work[_W_FORCE + 2, j] = fx, fy, fz
        work[_W_MOMENT + 0, j], work[_W_MOMENT + 1, j], work[_W_MOMENT + 2, j] = mx, my, mz
    for j in range(lanes):
        vu, vv, vw = x[0, j], x[1, j], x[2, j]
        wp, wq, wr = x[3, j], x[4, j], x[5, j]
        fx, fy, fz = work[_W_FORCE + 0, j], work[_W_FORCE + 1, j], work[_W_FORCE + 2, j]
        out[0, j] = fx / p.mass + G0 * work[_W_C + 6, j] - (wq * vw - wr * vv)
        out[1, j] = fy / p.mass + G0 * work[_W_C + 7, j] - (wr * vu - wp * vw)
        out[2, j] = fz / p.mass + G0 * work[_W_C + 8, j] - (wp * vv - wq * vu)
    for j in range(lanes):
        wp, wq, wr = x[3, j], x[4, j], x[5, j]
        mx, my, mz = work[_W_MOMENT + 0, j], work[_W_MOMENT + 1, j], work[_W_MOMENT + 2, j]
        hx = wp * inertia[0, 0] + wq * inertia[0, 1] + wr * inertia[0, 2]
        hy = wp * inertia[1, 0] + wq * inertia[1, 1] + wr * inertia[1, 2]
        hz = wp * inertia[2, 0] + wq * inertia[2, 1] + wr * inertia[2, 2]
        ex = mx - (wq * hz - wr * hy)
        ey = my - (wr * hx - wp * hz)
        ez = mz - (wp * hy - wq * hx)
        out[3, j] = ex * inv[0, 0] + ey * inv[0, 1] + ez * inv[0, 2]
        out[4, j] = ex * inv[1, 0] + ey * inv[1, 1] + ez * inv[1, 2]
        out[5, j] = ex * inv[2, 0] + ey * inv[2, 1] + ez * inv[2, 2]
    for j in range(lanes):
        wp, wq, wr = x[3, j], x[4, j], x[5, j]
        q0, q1, q2, q3 = x[6, j], x[7, j], x[8, j], x[9, j]
        correction = 1.0 - (q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
        out[6, j] = 0.5 * (-wp * q1 - wq * q2 - wr * q3) + correction * q0
        out[7, j] = 0.5 * (wp * q0 + wr * q2 - wq * q3) + correction * q1
        out[8, j] = 0.5 * (wq * q0 - wr * q1 + wp * q3) + correction * q2
        out[9, j] = 0.5 * (wr * q0 + wq * q1 - wp * q2) + correction * q3
    for j in range(lanes):
        vu, vv, vw = x[0, j], x[1, j], x[2, j]
        out[10, j] = work[_W_C + 0, j] * vu + work[_W_C + 1, j] * vv + work[_W_C + 2, j] * vw
        out[11, j] = work[_W_C + 3, j] * vu + work[_W_C + 4, j] * vv + work[_W_C + 5, j] * vw
        out[12, j] = work[_W_C + 6, j] * vu + work[_W_C + 7, j] * vv + work[_W_C + 8, j] * vw
    for i in range(n_d):
        m = p.dynamic[i]
        for j in range(lanes):
            eta = x[N_RIGID + i, j]
            eta_dot = x[N_RIGID + n_d + i, j]
            modal_force = work[_W_QBAR_S, j] * p.force_length * work[ro + 6 + m, j]
            out[N_RIGID + i, j] = eta_dot
            out[N_RIGID + n_d + i, j] = (
                modal_force / p.generalized_mass[m]
                - 2 * p.zeta[m] * p.omega[m] * eta_dot
                - p.omega[m] ** 2 * eta
            )


@_kernel
def _outputs_lanes(
    p: CompiledParameters, x: FloatArray, out: FloatArray, work: FloatArray, y: FloatArray
) -> None:
    """Outputs of :meth:`System.output <flexflight.assembly.system.System.output>` into
    ``y`` [n_y, lanes] at the lanes ``x`` [n_x, lanes], from their derivative ``out`` and the
    workspace ``work`` of the :func:`_derivative_lanes` call that computed it.

    Order: air data, Euler angles, γ, h, velocities and rates, load factors at the c.g.,
    η and η̇ of the active modes, then per station displacement, rotation, deformation
    rate, inertial acceleration, load factor and local rates.
    """
    lanes = _WIDTH
    n_d = p.dynamic.size
    n_qs = p.quasi_static.size
    n_active = p.omega.size
    fe, _, _, _, eq, eqa, eqb = _lane_blocks(p)
    # Euler angles and flight-path angle: no library call in a build of several lanes
    for j in range(lanes):
        q0, q1, q2, q3 = x[6, j], x[7, j], x[8, j], x[9, j]
        y[5, j] = _angle(2 * (q0 * q1 + q2 * q3), 1 - 2 * (q1 * q1 + q2 * q2))
        sin_theta = 2 * (q0 * q2 - q3 * q1)
        if lanes == 1:
            y[6, j] = math.asin(sin_theta)
        else:  # asin s = atan2(s, √((1 − s)(1 + s))); (1 − s)(1 + s) keeps its digits at |s| → 1
            y[6, j] = _atan2(sin_theta, math.sqrt((1 - sin_theta) * (1 + sin_theta)))
        y[7, j] = _angle(2 * (q0 * q3 + q1 * q2), 1 - 2 * (q2 * q2 + q3 * q3))
        y[8, j] = _angle(-out[12, j], math.sqrt(out[10, j] ** 2 + out[11, j] ** 2))
    for j in range(lanes):
        y[0, j] = work[_W_SPEED, j]
        y[1, j] = work[_W_ALPHA, j]
        y[2, j] = work[_W_BETA, j]
        y[3, j] = work[_W_MACH, j]
        y[4, j] = work[_W_QBAR, j]
        y[9, j] = -x[12, j]
        for i in range(6):
            y[10 + i, j] = x[i, j]
        y[16, j] = work[_W_FORCE + 0, j] / p.mass / G0
        y[17, j] = work[_W_FORCE + 1, j] / p.mass / G0
        y[18, j] = work[_W_FORCE + 2, j] / p.mass / G0 * -1.0
    for i in range(n_d):
        for j in range(lanes):
            y[_N_CG_OUTPUTS + p.dynamic[i], j] = x[N_RIGID + i, j]
            y[_N_CG_OUTPUTS + n_active + p.dynamic[i], j] = x[N_RIGID + n_d + i, j]
    for i in range(n_qs):
        m = p.quasi_static[i]
        for j in range(lanes):
            value = work[eq + i, j]
            if p.has_implicit_rates:  # α̇ and β̇ in the feature rows 4 and 5
                value = value + work[fe + 4, j] * work[eqa + i, j]
                value = value + work[fe + 5, j] * work[eqb + i, j]
            y[_N_CG_OUTPUTS + m, j] = value
            y[_N_CG_OUTPUTS + n_active + m, j] = 0.0
    # station displacement and rotation (η), deformation and rotation rates (η̇) and elastic
    # accelerations (η̈ of the dynamic modes; 0 for the others): products with the mode shapes
    n_stations = p.station_position.shape[0]
    modal = eq + 3 * n_qs  # workspace rows: shapes times η, shapes times η̇, shapes times η̈
    rates = modal + 6 * n_stations
    accelerations = rates + 6 * n_stations
    _product(p.station_modal, y, _N_CG_OUTPUTS, work, modal)
    _product(p.station_modal, y, _N_CG_OUTPUTS + n_active, work, rates)
    _product(p.station_dynamic, out, N_RIGID + n_d, work, accelerations)
    for s in range(n_stations):
        base = _N_CG_OUTPUTS + 2 * n_active + _N_STATION_OUTPUTS * s
        shape, rate, elastic = modal + 6 * s, rates + 6 * s, accelerations + 3 * s
        px, py, pz = p.station_position[s, 0], p.station_position[s, 1], p.station_position[s, 2]
        for j in range(lanes):  # one pass: the products are read once, each output stored once
            vx, vy, vz = x[0, j], x[1, j], x[2, j]
            wx, wy, wz = x[3, j], x[4, j], x[5, j]
            dwx, dwy, dwz = out[3, j], out[4, j], out[5, j]
            dx, dy, dz = work[shape + 0, j], work[shape + 1, j], work[shape + 2, j]
            rx, ry, rz = px + dx, py + dy, pz + dz
            sx, sy, sz = work[rate + 0, j], work[rate + 1, j], work[rate + 2, j]
            # ω × (ω × r)
            cx, cy, cz = wy * rz - wz * ry, wz * rx - wx * rz, wx * ry - wy * rx
            ax = (
                (out[0, j] + (wy * vz - wz * vy))
                + (dwy * rz - dwz * ry)
                + (wy * cz - wz * cy)
                + 2 * (wy * sz - wz * sy)
                + work[elastic + 0, j]
            )
            ay = (
                (out[1, j] + (wz * vx - wx * vz))
                + (dwz * rx - dwx * rz)
                + (wz * cx - wx * cz)
                + 2 * (wz * sx - wx * sz)
                + work[elastic + 1, j]
            )
            az = (
                (out[2, j] + (wx * vy - wy * vx))
                + (dwx * ry - dwy * rx)
                + (wx * cy - wy * cx)
                + 2 * (wx * sy - wy * sx)
                + work[elastic + 2, j]
            )
            y[base + 0, j], y[base + 1, j], y[base + 2, j] = dx, dy, dz  # displacement
            y[base + 3, j] = work[shape + 3, j]  # rotation
            y[base + 4, j] = work[shape + 4, j]
            y[base + 5, j] = work[shape + 5, j]
            y[base + 6, j], y[base + 7, j], y[base + 8, j] = sx, sy, sz  # deformation rate
            y[base + 9, j], y[base + 10, j], y[base + 11, j] = ax, ay, az  # inertial accel.
            y[base + 12, j] = (ax - G0 * work[_W_C + 6, j]) / G0  # load factor
            y[base + 13, j] = (ay - G0 * work[_W_C + 7, j]) / G0
            y[base + 14, j] = (az - G0 * work[_W_C + 8, j]) / G0 * -1.0
            y[base + 15, j] = wx + work[rate + 3, j]  # local rates
            y[base + 16, j] = wy + work[rate + 4, j]
            y[base + 17, j] = wz + work[rate + 5, j]


@_kernel
def _sample_outputs(
    p: CompiledParameters,
    x: FloatArray,
    out: FloatArray,
    work: FloatArray,
    y: FloatArray,
    sample: FloatArray,
    first: int,
    columns: IntArray,
    every: bool,
    stored: int,
) -> None:
    """:func:`_outputs_lanes` of the lanes ``x``: outputs ``columns`` [n_c] of the first
    ``stored`` lanes into rows ``first ...`` of ``sample`` [k, n_c] (one time sample, or the
    rows of :func:`_rows_batch`). With ``every`` (``columns`` is 0 ... n_y − 1) one lane
    writes them there directly (its row, transposed, is a [n_y, 1] view); otherwise they pass
    through ``y`` [n_y, lanes]."""
    # _WIDTH is a compile-time constant: numba drops this branch from builds of several lanes
    # (so they do not compile the outputs for a [n_y, 1] view), which it cannot with ``and``
    if _WIDTH == 1:  # noqa: SIM102
        if every:
            _outputs_lanes(p, x, out, work, sample[first : first + 1].T)
            return
    _outputs_lanes(p, x, out, work, y)
    for j in range(stored):
        for i in range(columns.size):
            sample[first + j, i] = y[columns[i], j]


@_kernel
def _rows_batch(
    p: CompiledParameters,
    x: FloatArray,
    u: FloatArray,
    out: FloatArray,
    status: IntArray,
    columns: IntArray,
    y: FloatArray,
) -> None:
    """Each row of the states ``x`` [k, n_x] at ``u`` [k, n_u] on its own, the rows as the
    lanes (the lanes past the last row repeat it; their results are dropped): unless empty,
    its derivative into ``out`` [k, n_x] and envelope status into ``status`` [k], and its
    outputs ``columns`` [n_c] (:func:`_outputs_lanes`) into ``y`` [k, n_c]."""
    count, n_x = x.shape
    n_u = u.shape[1]
    n_work, n_scratch, n_iscratch = _workspace_sizes(p)
    work = np.empty((n_work, _WIDTH))
    scratch = np.empty(n_scratch)
    iscratch = np.empty(n_iscratch, dtype=np.int64)
    lanes_x = np.empty((n_x, _WIDTH))
    lanes_u = np.empty((n_u, _WIDTH))
    lanes_out = np.empty((n_x, _WIDTH))
    lanes_y = np.empty((_output_count(p), _WIDTH))
    lanes_status = np.empty(_WIDTH, dtype=np.int64)
    for first in range(0, count, _WIDTH):
        for j in range(_WIDTH):
            row = min(first + j, count - 1)
            for i in range(n_x):
                lanes_x[i, j] = x[row, i]
            for i in range(n_u):
                lanes_u[i, j] = u[row, i]
        _derivative_lanes(p, lanes_x, lanes_u, lanes_out, work, scratch, iscratch, lanes_status)
        filled = min(_WIDTH, count - first)
        if out.shape[0]:
            for j in range(filled):
                for i in range(n_x):
                    out[first + j, i] = lanes_out[i, j]
                status[first + j] = lanes_status[j]
        if y.shape[0]:
            _sample_outputs(p, lanes_x, lanes_out, work, lanes_y, y, first, columns, False, filled)


@_kernel
def _rk4_batch(
    p: CompiledParameters,
    times: FloatArray,
    x0: FloatArray,
    commands: FloatArray,
    states: FloatArray,
    outputs: FloatArray,
    columns: IntArray,
    failed: IntArray,
    failed_time: FloatArray,
    failed_state: FloatArray,
    linear: bool,
) -> None:
    """Classical RK4 of every run over ``times``, inputs held over each step or (``linear``)
    interpolated linearly to the stage times (mid-step mean, end-of-step sample).

    Runs are integrated in blocks of the width (``k`` a multiple of it), the run axis
    innermost (:func:`_derivative_lanes`); blocks run in parallel. ``states`` [n_t, k, n_x]
    receives the trajectories and, unless it is empty, ``outputs`` [n_t, k, n_c] the outputs
    ``columns`` [n_c] (indices into the n_y of :func:`_outputs_lanes`) at every sample (from
    the first stage of each step: the state and input of the sample). A run whose stage
    state leaves the envelope stops (its later states NaN): ``failed[j]`` [k] receives its
    envelope status (INSIDE for a run that completed), ``failed_time[j]`` and
    ``failed_state[j]`` [k, n_x] the stage time and state. The arithmetic is that of
    :func:`flexflight.core.integrators.rk4_step`.
    """
    n_t = times.size
    n_runs, n_x = x0.shape
    n_u = commands.shape[2]
    n_y = _output_count(p)
    with_outputs = outputs.shape[0] > 0
    every = columns.size == n_y  # all outputs, in their order
    for i in range(columns.size):
        every = every and columns[i] == i
    n_work, n_scratch, n_iscratch = _workspace_sizes(p)
    m = _WIDTH
    for block in _prange(n_runs // m):
        first = block * m
        x = np.empty((n_x, m))
        stage = np.empty((n_x, m))
        slopes = np.empty((4, n_x, m))  # k1 ... k4
        u_start = np.empty((n_u, m))
        u_mid = np.empty((n_u, m))
        u_end = np.empty((n_u, m))
        work = np.empty((n_work, m))
        scratch = np.empty(n_scratch)
        iscratch = np.empty(n_iscratch, dtype=np.int64)
        status = np.empty(m, dtype=np.int64)
        y = np.empty((n_y, m))
        for j in range(m):
            failed[first + j] = INSIDE
            for i in range(n_x):
                x[i, j] = x0[first + j, i]
                states[0, first + j, i] = x0[first + j, i]
        for n in range(n_t):
            for i in range(n_u):
                for j in range(m):
                    u_start[i, j] = commands[n, first + j, i]
            if n == n_t - 1:  # the last sample: its outputs only
                if with_outputs:
                    _derivative_lanes(p, x, u_start, slopes[0], work, scratch, iscratch, status)
                    _sample_outputs(p, x, slopes[0], work, y, outputs[n], first, columns, every, m)
                break
            dt = times[n + 1] - times[n]
            half = dt / 2
            for i in range(n_u):
                for j in range(m):
                    u_end[i, j] = commands[n + 1, first + j, i] if linear else u_start[i, j]
                    u_mid[i, j] = 0.5 * (u_start[i, j] + u_end[i, j])
            for s in range(4):
                offset = 0.0 if s == 0 else (half if s < 3 else dt)
                if s == 0:
                    stage[:, :] = x
                else:
                    previous = slopes[s - 1]
                    for i in range(n_x):
                        for j in range(m):
                            stage[i, j] = x[i, j] + offset * previous[i, j]
                u_stage = u_start if s == 0 else (u_mid if s < 3 else u_end)
                _derivative_lanes(p, stage, u_stage, slopes[s], work, scratch, iscratch, status)
                if s == 0 and with_outputs:
                    _sample_outputs(
                        p, stage, slopes[0], work, y, outputs[n], first, columns, every, m
                    )
                for j in range(m):
                    if status[j] != INSIDE and failed[first + j] == INSIDE:
                        failed[first + j] = status[j]
                        failed_time[first + j] = times[n] + offset
                        for i in range(n_x):
                            failed_state[first + j, i] = stage[i, j]
            sixth = dt / 6
            for i in range(n_x):
                for j in range(m):
                    k1, k2, k3, k4 = (
                        slopes[0, i, j],
                        slopes[1, i, j],
                        slopes[2, i, j],
                        slopes[3, i, j],
                    )
                    x[i, j] = x[i, j] + sixth * (k1 + 2 * k2 + 2 * k3 + k4)
            for j in range(m):
                stopped = failed[first + j] != INSIDE
                for i in range(n_x):
                    if stopped:
                        x[i, j] = math.nan
                    states[n + 1, first + j, i] = x[i, j]


def _checked(p: CompiledParameters, x: object, u: object) -> tuple[FloatArray, FloatArray]:
    """States [k, n_x] and inputs [k, n_u] as C-contiguous float64, sizes checked."""
    x_array = np.asarray(x)
    u_array = np.asarray(u)
    if np.iscomplexobj(x_array) or np.iscomplexobj(u_array):
        raise ModelError("the compiled kernel takes real states and inputs; use the numpy kernel")
    n_x = N_RIGID + 2 * p.dynamic.size
    n_u = p.n_controls + p.engine_thrust.size + N_GUST
    if x_array.shape[-1:] != (n_x,) or u_array.shape[-1:] != (n_u,):
        raise ModelError(
            f"expected states [..., {n_x}] and inputs [..., {n_u}], "
            f"got shapes {x_array.shape} and {u_array.shape}"
        )
    return (
        np.ascontiguousarray(x_array, dtype=np.float64),
        np.ascontiguousarray(u_array, dtype=np.float64),
    )


def derivative_compiled(p: CompiledParameters, x: object, u: object) -> FloatArray:
    """Compiled equivalent of ``kernel.evaluate(x, u, params).derivative``.

    Parameters
    ----------
    p
        Parameters from :func:`compiled_parameters`.
    x
        Real states [k, n_x] (SI, quaternion attitude).
    u
        Real inputs [k, n_u] [rad, -, m/s].

    Returns
    -------
    FloatArray
        dx/dt [k, n_x] (SI).

    Raises
    ------
    ModelError
        If numba is missing, or for complex or mis-sized arrays.
    FlightEnvelopeError
        If a state's altitude is outside the standard atmosphere or its airspeed is
        near zero (as the numpy kernel).
    """
    kernels = _compiled()
    x_array, u_array = _checked(p, x, u)
    if x_array.ndim != 2 or u_array.shape != (x_array.shape[0], u_array.shape[-1]):
        raise ModelError(
            f"expected x [k, n_x] and u [k, n_u], got {x_array.shape}, {u_array.shape}"
        )
    out = np.empty_like(x_array)
    status = np.empty(x_array.shape[0], dtype=np.int64)
    no_outputs = np.empty((0, 0))
    kernels._rows_batch(p, x_array, u_array, out, status, np.empty(0, dtype=np.int64), no_outputs)
    bad = np.flatnonzero(status != INSIDE)
    if bad.size:
        raise envelope_error(int(status[bad[0]]), f"batch element {bad[0]}", x_array[bad[0]])
    return out


def rk4_compiled(
    p: CompiledParameters,
    times: object,
    x0: object,
    commands: object,
    linear_inputs: bool = False,
    *,
    out: FloatArray | None = None,
) -> FloatArray:
    """Compiled fixed-step RK4, the whole time loop in machine code.

    Same steps as :func:`flexflight.core.integrators.rk4` with
    :meth:`System.rhs <flexflight.assembly.system.System.rhs>`; runs are
    integrated in blocks of up to :data:`LANES` runs, SIMD over the runs of a
    block, the blocks in parallel on numba's threads (``numba.set_num_threads``).

    Parameters
    ----------
    p
        Parameters from :func:`compiled_parameters`.
    times
        Time grid [n_t] [s], increasing.
    x0
        Initial states [k, n_x].
    commands
        Inputs [n_t, k, n_u], held over each step.
    linear_inputs
        Interpolate the inputs linearly between the samples instead (the mid-step stages
        see the mean of the step's two samples, the last stage the next sample).
    out
        C-contiguous float64 array [n_t, k, n_x] to integrate into (returned), instead of
        a new one.

    Returns
    -------
    FloatArray
        States [n_t, k, n_x].

    Raises
    ------
    ModelError
        If numba is missing, or for complex or mis-sized arrays.
    FlightEnvelopeError
        If a run leaves the standard atmosphere's altitude range or its airspeed
        falls near zero; the message names the first such run, the time and the state.
    """
    states, _ = _integrate(p, times, x0, commands, linear_inputs, None, out, None)
    return states


def rk4_outputs_compiled(
    p: CompiledParameters,
    times: object,
    x0: object,
    commands: object,
    linear_inputs: bool = False,
    *,
    out: tuple[FloatArray, FloatArray] | None = None,
    columns: object = None,
) -> tuple[FloatArray, FloatArray]:
    """:func:`rk4_compiled` that also evaluates the outputs at every sample in the step loop.

    ``columns``, when given, are the indices [n_c] (into the n_y outputs, in the order of
    ``System.outputs``) of the outputs to store, in that order; None stores all of them.
    ``out``, when given, holds C-contiguous float64 arrays [n_t, k, n_x] and [n_t, k, n_c]
    to integrate into (returned) instead of new ones.

    Returns
    -------
    tuple[FloatArray, FloatArray]
        States [n_t, k, n_x] and outputs [n_t, k, n_c], the latter equal to
        ``System.output(0.0, states, commands)[..., columns]`` to round-off (same units).
        In blocks of :data:`LANES` runs the outputs of a sample are read from the first
        RK4 stage of its step (the sample's own state and input): one output evaluation
        and no extra derivative. Runs that fill no block (a single run) get them after
        the integration instead, their samples as the lanes of the wide build: one more
        derivative per sample, but SIMD code instead of one scalar lane.

    Raises
    ------
    ModelError, FlightEnvelopeError
        As :func:`rk4_compiled`, or for columns that are not distinct output indices.
    """
    states, outputs = (None, None) if out is None else out
    return _integrate(p, times, x0, commands, linear_inputs, _columns(p, columns), states, outputs)


def _columns(p: CompiledParameters, columns: object) -> IntArray:
    """``columns`` checked to be distinct indices of the outputs (int64 [n_c]); all if None."""
    n_y = output_count(p)
    if columns is None:
        return np.arange(n_y, dtype=np.int64)
    array = np.asarray(columns)
    if (
        array.ndim != 1
        or (array.size and array.dtype.kind not in "iu")
        or np.any((array < 0) | (array >= n_y))
        or np.unique(array).size != array.size
    ):
        raise ModelError(
            f"columns: expected distinct indices of the {n_y} outputs (0 to {n_y - 1}), "
            f"got {array.tolist()}"
        )
    return np.ascontiguousarray(array, dtype=np.int64)


def output_count(p: CompiledParameters) -> int:
    """Length of the output vector of :func:`rk4_outputs_compiled` [-]."""
    return _output_count(p)


@_kernel
def _output_count(p: CompiledParameters) -> int:
    """Length of the output vector [-]: :data:`_N_CG_OUTPUTS`, η and η̇, the stations'."""
    n_stations: int = p.station_position.shape[0]
    n_active: int = p.omega.size
    return _N_CG_OUTPUTS + 2 * n_active + _N_STATION_OUTPUTS * n_stations


def _integrate(
    p: CompiledParameters,
    times: object,
    x0: object,
    commands: object,
    linear_inputs: bool,
    columns: IntArray | None,
    states_out: FloatArray | None,
    outputs_out: FloatArray | None,
) -> tuple[FloatArray, FloatArray]:
    """States [n_t, k, n_x] and the outputs ``columns`` [n_t, k, n_c] (empty [0, k, 0] for
    None), into ``states_out`` and ``outputs_out`` when given."""
    t = np.ascontiguousarray(times, dtype=np.float64)
    x_array, u_array = _checked(p, x0, commands)
    if t.ndim != 1 or x_array.ndim != 2 or u_array.shape[:2] != (t.size, x_array.shape[0]):
        raise ModelError(
            f"expected times [n_t], x0 [k, n_x], commands [n_t, k, n_u]; got {t.shape}, "
            f"{x_array.shape}, {u_array.shape}"
        )
    runs, n_x = x_array.shape
    states = _destination(states_out, (t.size, runs, n_x), "states")
    outputs = (
        np.empty((0, runs, 0))
        if columns is None
        else _destination(outputs_out, (t.size, runs, columns.size), "outputs")
    )
    # no outputs asked for: none evaluated (the kernels take an empty [0, k, 0] array)
    stored = outputs if outputs.shape[2] else np.empty((0, runs, 0))
    columns = np.empty(0, dtype=np.int64) if columns is None else columns
    failed = np.empty(runs, dtype=np.int64)
    failed_time = np.empty(runs)
    failed_state = np.empty_like(x_array)
    blocked = runs - runs % LANES  # whole blocks of LANES runs, then the rest one by one
    for width, part in ((LANES, slice(0, blocked)), (1, slice(blocked, runs))):
        if part.start == part.stop:
            continue
        whole = part.stop - part.start == runs
        part_states = states if whole else np.empty((t.size, part.stop - part.start, n_x))
        part_outputs = stored if whole else np.empty_like(stored[:, part])
        kernels = _compiled(width)
        one_block = part.stop - part.start == width
        part_inputs = u_array if whole else np.ascontiguousarray(u_array[:, part])
        # runs that fill no lane block: their samples, as lanes, after the integration
        samples = part_states.shape[0] * part_states.shape[1]
        afterwards = width == 1 and stored.shape[0] > 0 and samples >= _AFTERWARDS
        (kernels._rk4_serial if one_block else kernels._rk4_batch)(
            p,
            t,
            x_array[part],
            part_inputs,
            part_states,
            np.empty((0, part_outputs.shape[1], 0)) if afterwards else part_outputs,
            columns,
            failed[part],
            failed_time[part],
            failed_state[part],
            bool(linear_inputs),
        )
        if afterwards and np.all(failed[part] == INSIDE):
            _sample_lanes(p, part_states, part_inputs, columns, part_outputs)
        if not whole:
            states[:, part] = part_states
            stored[:, part] = part_outputs
    bad = np.flatnonzero(failed != INSIDE)
    if bad.size:
        run = int(bad[0])
        where = f"run {run} at t = {failed_time[run]:.9g} s"
        raise envelope_error(int(failed[run]), where, failed_state[run])
    return states, outputs


_AFTERWARDS = 4 * LANES
"""Samples (times runs) from which runs that fill no lane block get their outputs after the
integration, :data:`LANES` samples at a time (:func:`_sample_lanes`), instead of one lane in
the step loop (the step loop's outputs reuse its first stage, but one lane is scalar code)."""


def _sample_lanes(
    p: CompiledParameters, states: FloatArray, inputs: FloatArray, columns: IntArray, y: FloatArray
) -> None:
    """Outputs ``columns`` of every sample of ``states`` [n_t, k, n_x] at ``inputs``
    [n_t, k, n_u] into ``y`` [n_t, k, n_c] (C-contiguous, as the three arrays are here),
    the samples as the lanes of the wide build."""
    count = states.shape[0] * states.shape[1]
    rows = y.view()
    rows.shape = (count, columns.size)  # a view (an error, never a copy, were y strided)
    _compiled(LANES)._rows_batch(
        p,
        states.reshape(count, states.shape[2]),
        inputs.reshape(count, inputs.shape[2]),
        np.empty((0, states.shape[2])),
        np.empty(0, dtype=np.int64),
        columns,
        rows,
    )


def _destination(array: FloatArray | None, shape: tuple[int, ...], name: str) -> FloatArray:
    """``array`` checked to be a C-contiguous float64 array of ``shape``; a new one if None."""
    if array is None:
        return np.empty(shape)
    if array.shape != shape or array.dtype != np.float64 or not array.flags.c_contiguous:
        raise ModelError(
            f"out: expected {name} as a C-contiguous float64 array of shape {shape}, got "
            f"{array.dtype} {array.shape}"
        )
    return array


def compiled_rk4(system: System, times: object, x0: object, commands: object) -> FloatArray:
    """Compiled RK4 of a :class:`~flexflight.assembly.system.System`.

    Parameters
    ----------
    system
        The system; only ``system.params`` is used.
    times
        Time grid [n_t] [s].
    x0
        Initial states [k, n_x].
    commands
        Inputs [n_t, k, n_u].

    Returns
    -------
    FloatArray
        States [n_t, k, n_x], equal to ``rk4(system.rhs, times, x0, commands)``
        to round-off.
    """
    return rk4_compiled(compiled_parameters(system.params), times, x0, commands)


def compiled_rk4_outputs(
    system: System, times: object, x0: object, commands: object
) -> tuple[FloatArray, FloatArray]:
    """Compiled RK4 of a system with its outputs fused into the step loop (for ``simulate``).

    Returns
    -------
    tuple[FloatArray, FloatArray]
        States [n_t, k, n_x] and outputs [n_t, k, n_y] in the order of ``system.outputs``,
        equal to ``rk4(system.rhs, ...)`` and ``system.output(0.0, states, commands)`` to
        round-off.
    """
    return rk4_outputs_compiled(compiled_parameters(system.params), times, x0, commands)
