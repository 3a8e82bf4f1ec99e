"""The thesis's own method, kept as the reference the fast kernel is checked against.

At every instant the full force-balance system of eqs. 2.8-2.17 is assembled for
all n links, 6n-3 equations in the 6n-3 unknowns (joint forces F_j (2), joint
torques T_j, link accelerations a_i (2) and angular accelerations theta_dd_i),
and solved with a dense linear solve; the head state is integrated with SciPy's
adaptive RK45 (the thesis used MATLAB's ODE45). Only the head is integrated: the
other links follow from the prescribed joint angles, so the constraints cannot
drift. Plain numpy, deliberately unoptimized: it is the baseline of the benchmark.
It shares only the link kinematics and velocity-dependent fluid loads with the kernel.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.integrate import solve_ivp

from swimmer_ros.gaits.coefficients import GaitCoefficients
from swimmer_ros.physics import _kernel
from swimmer_ros.physics.errors import SimulationError
from swimmer_ros.physics.params import SwimmerParams


def full_system(state: np.ndarray, q: np.ndarray, params: SwimmerParams) -> dict:
    """Solve the 6n-3 system at one instant.

    state: head (x, y, theta, vx, vy, omega); q: (3, n-1) joint angles, rates and
    accelerations. Returns a dict with ``acc`` (n, 2), ``thdd`` (n,), ``force`` (n-1, 2)
    (on link j from link j+1), ``torque`` (n-1,), and the fluid loads ``fluid_force`` (n, 2),
    ``fluid_torque`` (n,), plus link velocities ``vel`` (n, 2) and rates ``omega`` (n,).
    """
    p = params.as_kernel_array()
    n = params.n_links
    W = np.empty((n, _kernel.N_WORK))
    G = _kernel.geometry_array(n)
    _kernel.stage_of(q, np.empty((n, _kernel.N_FRAME)), p, G)
    _kernel.link_state(state, G, p, W)  # kinematics and velocity-dependent loads
    e = W[:, [_kernel._EX, _kernel._EY]]
    nrm = np.column_stack([-e[:, 1], e[:, 0]])
    omega = W[:, _kernel._W]
    h = 0.5 * params.link_lengths                       # (n,) every per-link property
    m, inertia = params.link_masses, params.link_inertias
    ca_ma = params.added_mass_coefficient * params.added_masses
    jm = params.moment_coefficient * params.added_masses * params.link_lengths ** 2 / 12.0

    nF, nT = 2 * (n - 1), n - 1
    iF = lambda j, c: 2 * j + c                     # noqa: E731  force on link j from j+1
    iT = lambda j: nF + j                           # noqa: E731
    ia = lambda i, c: nF + nT + 2 * i + c           # noqa: E731
    ith = lambda i: nF + nT + 2 * n + i             # noqa: E731
    size = 6 * n - 3
    A = np.zeros((size, size))
    b = np.zeros(size)
    row = 0
    for i in range(n):
        # m a_i + C_A m_a n (n . a_i) - F_i + F_{i-1} = velocity-dependent fluid force
        for c in range(2):
            A[row, ia(i, c)] += m[i]
            for d in range(2):
                A[row, ia(i, d)] += ca_ma[i] * nrm[i, c] * nrm[i, d]
            if i < n - 1:
                A[row, iF(i, c)] -= 1.0
            if i > 0:
                A[row, iF(i - 1, c)] += 1.0
            b[row] = W[i, _kernel._FX + c]
            row += 1
        # (I + C_M m_a L^2/12) thdd_i - T_i + T_{i-1} - (-h e_i) x F_i + (h e_i) x F_{i-1} = T_D;
        # both cross products are h (ex Fy - ey Fx).
        A[row, ith(i)] = inertia[i] + jm[i]
        for j, sign in ((i, -1.0), (i - 1, 1.0)):
            if 0 <= j < n - 1:
                A[row, iT(j)] = sign
                A[row, iF(j, 0)] = -h[i] * e[i, 1]
                A[row, iF(j, 1)] = h[i] * e[i, 0]
        b[row] = W[i, _kernel._TD]
        row += 1
    for i in range(1, n):
        k = i - 1
        # theta_dd_i - theta_dd_k = phi_dd_k (eq. 2.12)
        A[row, ith(i)] = 1.0
        A[row, ith(k)] = -1.0
        b[row] = q[2, k]
        row += 1
        # a_i = a_k - h_k (thdd_k n_k - w_k^2 e_k) - h_i (thdd_i n_i - w_i^2 e_i)   (eq. 2.13)
        for c in range(2):
            A[row, ia(i, c)] = 1.0
            A[row, ia(k, c)] = -1.0
            A[row, ith(k)] = h[k] * nrm[k, c]
            A[row, ith(i)] = h[i] * nrm[i, c]
            b[row] = h[k] * omega[k] ** 2 * e[k, c] + h[i] * omega[i] ** 2 * e[i, c]
            row += 1
    x = np.linalg.solve(A, b)
    acc = x[nF + nT:nF + nT + 2 * n].reshape(n, 2)
    thdd = x[nF + nT + 2 * n:]
    na = np.einsum("ij,ij->i", nrm, acc)
    vel = W[:, [_kernel._VX, _kernel._VY]]
    return {
        "acc": acc, "thdd": thdd, "force": x[:nF].reshape(n - 1, 2), "torque": x[nF:nF + nT],
        "fluid_force": W[:, [_kernel._FX, _kernel._FY]] - (ca_ma * na)[:, None] * nrm,
        "fluid_torque": W[:, _kernel._TD] - jm * thdd, "vel": vel, "omega": omega,
    }


def _rhs(coef: GaitCoefficients, params: SwimmerParams, counter: list[int]):
    def rhs(t, y):
        counter[0] += 1
        sol = full_system(y, coef.joints(t), params)
        return np.array([y[3], y[4], y[5], sol["acc"][0, 0], sol["acc"][0, 1], sol["thdd"][0]])
    return rhs


def _cycle(res, coef: GaitCoefficients, params: SwimmerParams, t0: float, t1: float,
           samples: int) -> dict:
    """Speed and powers of one integrated period [t0, t1] (dense output ``res.sol``)."""
    period = t1 - t0
    com_start, com_end = (_center_of_mass(res.sol(t), coef.joints(t), params) for t in (t0, t1))
    ts = np.linspace(t0, t1, samples + 1)
    powers = np.array([-full_system(res.sol(t), coef.joints(t), params)["torque"]
                       * coef.joints(t)[1] for t in ts])
    return {"speed": float(np.linalg.norm(com_end - com_start) / period),
            "power_abs": float(np.trapezoid(np.abs(powers).sum(axis=1), ts) / period),
            "power_net": float(np.trapezoid(powers.sum(axis=1), ts) / period)}


def steady_state_reference(coef: GaitCoefficients, params: SwimmerParams = SwimmerParams(),
                           tol: float = 0.01, rtol: float = 1e-6, atol: float = 1e-9,
                           max_cycles: int = 120, samples_per_cycle: int = 512) -> dict:
    """The thesis's steady-state evaluation done literally: RK45 on the full system.

    Same steady-state rule as the kernel (cycle-mean center-of-mass speed changes by
    less than tol, judged after the ramp). Powers are averaged over the last cycle on
    ``samples_per_cycle`` points of the dense output. Returns speed, power_abs,
    power_net, cycles and the number of right-hand-side evaluations.
    """
    period = coef.period
    nfev = [0]
    rhs = _rhs(coef, params, nfev)
    first = int(math.ceil(coef.ramp_time / period - 1e-12))
    y = np.zeros(6)
    prev = -1.0
    for cycle in range(max_cycles):
        t0, t1 = cycle * period, (cycle + 1) * period
        res = solve_ivp(rhs, (t0, t1), y, method="RK45", rtol=rtol, atol=atol, dense_output=True)
        if not res.success:
            raise SimulationError(f"reference integration failed: {res.message}")
        y = res.y[:, -1]
        if cycle < first:
            continue
        com_start, com_end = (_center_of_mass(res.sol(t), coef.joints(t), params) for t in (t0, t1))
        speed = float(np.linalg.norm(com_end - com_start) / period)
        converged = prev >= 0.0 and abs(speed - prev) <= tol * speed + 1e-9
        prev = speed
        if converged or cycle == max_cycles - 1:
            return {**_cycle(res, coef, params, t0, t1, samples_per_cycle),
                    "cycles": cycle + 1, "converged": bool(converged), "nfev": nfev[0]}
    raise SimulationError("reference: no cycle simulated")


def limit_cycle_reference(coef: GaitCoefficients, params: SwimmerParams = SwimmerParams(),
                          start: np.ndarray | None = None, tol: float = 1e-7,
                          rtol: float = 1e-8, atol: float = 1e-11, max_cycles: int = 400,
                          samples_per_cycle: int = 512) -> dict:
    """The literal method's own limit cycle: RK45 on the full system, the ramp over, period
    after period until the head-frame velocity at phase 0, z = (u, v, omega), changes by
    less than ``tol`` (relative) over a period: plain iteration of the period map, no solver.

    start: z to begin from (default rest); where it begins changes the cost, not the answer.
    Returns speed, power_abs, power_net of the last period, z (3,), cycles, change, nfev.
    """
    steady = dataclasses.replace(coef, ramp_time=0.0)
    period = coef.period
    nfev = [0]
    rhs = _rhs(steady, params, nfev)
    z = np.zeros(3) if start is None else np.asarray(start, dtype=float).copy()
    link = params.mean_link_length
    for cycle in range(max_cycles):
        y0 = np.array([0.0, 0.0, 0.0, *z])
        res = solve_ivp(rhs, (0.0, period), y0, method="RK45", rtol=rtol, atol=atol,
                        dense_output=True)
        if not res.success:
            raise SimulationError(f"reference integration failed: {res.message}")
        th, vx, vy, om = res.y[2:, -1]
        z_next = np.array([math.cos(th) * vx + math.sin(th) * vy,
                           -math.sin(th) * vx + math.cos(th) * vy, om])
        scale = np.array([1.0, 1.0, link])
        change = float(np.max(np.abs((z_next - z) * scale)) / max(np.max(np.abs(z * scale)), 1e-6))
        if change <= tol or cycle == max_cycles - 1:
            return {**_cycle(res, steady, params, 0.0, period, samples_per_cycle), "z": z,
                    "cycles": cycle + 1, "change": change, "converged": change <= tol,
                    "nfev": nfev[0]}
        z = z_next
    raise SimulationError("reference: no cycle simulated")


def _center_of_mass(state: np.ndarray, q: np.ndarray, params: SwimmerParams) -> np.ndarray:
    """Center of mass [m] (2,) of the body for head state and joint angles: each link's center
    weighed by its mass."""
    theta = state[2] + np.concatenate([[0.0], np.cumsum(q[0])])
    e = np.column_stack([np.cos(theta), np.sin(theta)])
    h = 0.5 * params.link_lengths[:, None]
    steps = -(h[:-1] * e[:-1] + h[1:] * e[1:])
    rel = np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])
    return state[:2] + np.average(rel, axis=0, weights=params.link_masses)
