"""Compiled periodic-orbit solver: the limit cycle of a gait as a fixed point of its period map.

The fluid is still and unbounded, so the dynamics do not change under a rigid motion of the
whole swimmer: position and heading are cyclic. Once the start ramp is over the gait is
T-periodic, so the head-link velocity in the head frame, z = (u, v, omega) at phase 0, fully
determines the next period, and the limit cycle is a fixed point z* = P(z*) of the period map
P: R^3 -> R^3. It is found by Newton's method on G(z) = P(z) - z with a forward-difference
Jacobian (three extra periods, or none when a warm start supplies one), updated by Broyden's
rule after every step. Since the limit cycle does not depend on how the swimmer got there,
the ramp is not integrated at all: every period starts at phase 0 with the gait at full
amplitude.

Cold, the orbit is first found roughly with a few steps per period (from rest in the head
frame: two plain iterations z <- P(z), the Jacobian, Newton-Broyden), then polished at the full
step count from there. A warm start (a nearby gait's z* and monodromy dP/dz, for instance the
same particle's at the previous iteration of an optimizer) goes straight to the full step
count and typically needs one to three periods.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

# numba's cache is keyed on this file alone: after an edit to a compiled function this module
# calls (in _kernel.py or gaits/kernel.py), edit this file too (or delete its __pycache__/*.nb*),
# or the cached machine code keeps calling the old one.
from swimmer_ros.gaits.kernel import gait_joints_sincos
from swimmer_ros.physics._kernel import (
    N_FRAME,
    N_REC,
    N_WORK,
    P_L,
    STATUS_DIVERGED,
    STATUS_LIMIT_CYCLE,
    STATUS_NOT_CONVERGED,
    STEADY_COLUMNS,
    cycle_metrics,
    head_accelerations,
    joint_frames,
    loads,
    rk4_step,
)

# Layout of one row of the limit-cycle array: z* (3) then the monodromy dP/dz row by row (9).
N_CYCLE = 12
_FD_STEP = 1e-6      # relative forward-difference step of the Jacobian
_VELOCITY_FLOOR = 1e-6   # [m/s] scale floor of the residual, for gaits that barely move
PRE_ITERATIONS = 2       # plain iterations before a cold Jacobian, see _broyden
MAX_HALVINGS = 3
COARSE_TOL = 1e-2        # the coarse level only has to land within the fine level's reach


@njit(cache=True)
def _gait_table(amp, phase, offset, omega, dt, steps):
    """Joint frames (2 steps + 1, n, N_FRAME) at every RK4 node and half-step of one period,
    and joint rates (steps + 1, n - 1) at the nodes, ramp over: the gait's trigonometry is
    paid once per gait, not once per period."""
    nj = amp.size
    frames = np.empty((2 * steps + 1, nj + 1, N_FRAME))
    rates = np.empty((steps + 1, nj))
    q = np.empty((3, nj))
    sp = np.sin(phase)
    cp = np.cos(phase)
    for k in range(2 * steps + 1):
        gait_joints_sincos(amp, sp, cp, offset, omega, 0.0, 0.5 * k * dt, q)
        joint_frames(q, frames[k])
        if k % 2 == 0:
            rates[k // 2] = q[1]
    return frames, rates


@njit(cache=True)
def _period_map(z, frames, rates, dt, p, W, g, record, rec, jpow):
    """g = P(z) - z: one period from head-frame velocity z at phase 0. False if it diverged.

    With ``record`` the joint powers and the STEADY_COLUMNS inputs of every node go to rec
    (steps + 1, N_REC) and jpow (steps + 1, n - 1), at one extra right-hand side per period.
    """
    steps = rates.shape[0] - 1
    nj = rates.shape[1]
    state = np.zeros(6)
    state[3], state[4], state[5] = z[0], z[1], z[2]
    u0 = np.empty(3)
    q = np.zeros((3, nj))
    torque = np.empty(nj)
    for k in range(steps + 1):
        if k == steps and not record:
            break
        u0[0], u0[1], u0[2] = head_accelerations(state, frames[2 * k], p, W)
        if record:
            q[1] = rates[k]
            loads(state, q, p, W, u0, torque, rec, k)
            for j in range(nj):
                jpow[k, j] = -torque[j] * rates[k, j]
        if k < steps:
            rk4_step(state, dt, u0, frames[2 * k + 1], frames[2 * k + 2], p, W)
    c = math.cos(state[2])
    s = math.sin(state[2])
    g[0] = c * state[3] + s * state[4] - z[0]
    g[1] = -s * state[3] + c * state[4] - z[1]
    g[2] = state[5] - z[2]
    for i in range(3):
        if not math.isfinite(g[i]):
            return False
    return True


@njit(cache=True)
def _relative(d, z, link):
    """Size of a change d of the velocity state relative to z, yaw rate scaled by a link length."""
    num = max(abs(d[0]), abs(d[1]), link * abs(d[2]))
    return num / max(abs(z[0]), abs(z[1]), link * abs(z[2]), _VELOCITY_FLOOR)


@njit(cache=True)
def _solve3(J, g, step):
    """step = -J^-1 g for a 3x3 J (Gaussian elimination with partial pivoting); False if singular."""
    A = J.copy()
    b = -g.copy()
    for c in range(3):
        piv = c
        for r in range(c + 1, 3):
            if abs(A[r, c]) > abs(A[piv, c]):
                piv = r
        if A[piv, c] == 0.0:
            return False
        for k in range(3):
            A[c, k], A[piv, k] = A[piv, k], A[c, k]
        b[c], b[piv] = b[piv], b[c]
        for r in range(c + 1, 3):
            f = A[r, c] / A[c, c]
            for k in range(c, 3):
                A[r, k] -= f * A[c, k]
            b[r] -= f * b[c]
    for c in range(2, -1, -1):
        acc = b[c]
        for k in range(c + 1, 3):
            acc -= A[c, k] * step[k]
        step[c] = acc / A[c, c]
        if not math.isfinite(step[c]):
            return False
    return True


@njit(cache=True)
def _fd_jacobian(z, g, frames, rates, dt, p, W, J, rec, jpow):
    """J = dG/dz by forward differences (three periods); False if a perturbed period diverged."""
    link = p[P_L]
    zp = np.empty(3)
    gp = np.empty(3)
    scale = max(abs(z[0]), abs(z[1]), link * abs(z[2]), 1e-3)
    for c in range(3):
        h = _FD_STEP * scale / (link if c == 2 else 1.0)
        zp[:] = z
        zp[c] += h
        if not _period_map(zp, frames, rates, dt, p, W, gp, False, rec, jpow):
            return False
        for r in range(3):
            J[r, c] = (gp[r] - g[r]) / h
    return True


@njit(cache=True)
def _broyden(z, J, frames, rates, dt, p, W, tol, max_evals, record, rec, jpow):
    """Newton-Broyden iteration on G(z) = P(z) - z from z with Jacobian J (both updated in
    place); a forward-difference J first if J[0, 0] is NaN. Stops when the cycle-to-cycle change
    |G(z)| relative to z is <= tol. With ``record`` the last period integrated (the one from the
    returned z) is in rec/jpow. Returns (status, residual, periods integrated)."""
    link = p[P_L]
    g = np.empty(3)
    step = np.empty(3)
    z_new = np.empty(3)
    g_new = np.empty(3)
    if not _period_map(z, frames, rates, dt, p, W, g, record, rec, jpow):
        return STATUS_DIVERGED, math.inf, 1
    evals = 1
    residual = _relative(g, z, link)
    if math.isnan(J[0, 0]):
        # From a poor guess (rest, where the quadratic drag has no slope) a few plain
        # iterations z <- P(z) bring z near the orbit, where the Jacobian is worth taking.
        for _ in range(PRE_ITERATIONS):
            if residual <= tol:
                break
            z += g
            evals += 1
            if not _period_map(z, frames, rates, dt, p, W, g, record, rec, jpow):
                return STATUS_DIVERGED, math.inf, evals
            residual = _relative(g, z, link)
    if math.isnan(J[0, 0]) and (residual > tol or not record):
        if not _fd_jacobian(z, g, frames, rates, dt, p, W, J, rec, jpow):
            return STATUS_DIVERGED, math.inf, evals + 3
        evals += 3
    while residual > tol:
        if evals >= max_evals:
            return STATUS_NOT_CONVERGED, residual, evals
        if not _solve3(J, g, step):
            return STATUS_NOT_CONVERGED, residual, evals
        # A step into a state the integrator cannot follow is halved (a few times) before
        # the gait is called divergent.
        for _ in range(MAX_HALVINGS + 1):
            z_new[:] = z + step
            evals += 1
            ok = _period_map(z_new, frames, rates, dt, p, W, g_new, record, rec, jpow)
            if ok:
                break
            step *= 0.5
        if not ok:
            return STATUS_DIVERGED, math.inf, evals
        # Broyden's rank-one update makes J consistent with the step just taken.
        ss = step[0] * step[0] + step[1] * step[1] + step[2] * step[2]
        if ss > 0.0:
            for r in range(3):
                miss = g_new[r] - g[r] - (J[r, 0] * step[0] + J[r, 1] * step[1]
                                          + J[r, 2] * step[2])
                for c in range(3):
                    J[r, c] += miss * step[c] / ss
        z[:] = z_new
        g[:] = g_new
        residual = _relative(g, z, link)
    return STATUS_LIMIT_CYCLE, residual, evals


@njit(cache=True)
def _solve_cold(amp, phase, offset, omega, p, steps, coarse, tol, max_periods, z, J, W, rec,
                jpow):
    """From rest in the head frame: the orbit roughly (to COARSE_TOL, forward-difference
    Jacobian included) with ``coarse`` steps per period, then to ``tol`` with ``steps``.
    Returns (status, residual, periods in periods of ``steps``)."""
    period = 2.0 * math.pi / omega
    z[:] = 0.0
    J[:, :] = math.nan
    periods = 0.0
    if coarse < steps:
        frames, rates = _gait_table(amp, phase, offset, omega, period / coarse, coarse)
        status, _, evals = _broyden(z, J, frames, rates, period / coarse, p, W, COARSE_TOL,
                                    max_periods, False, rec, jpow)
        periods += evals * coarse / steps
        if status != STATUS_LIMIT_CYCLE:   # the fine level starts afresh from rest
            z[:] = 0.0
            J[:, :] = math.nan
    frames, rates = _gait_table(amp, phase, offset, omega, period / steps, steps)
    status, residual, evals = _broyden(z, J, frames, rates, period / steps, p, W, tol,
                                       max(1, max_periods - int(periods)), True, rec, jpow)
    return status, residual, periods + evals


@njit(cache=True)
def _periodic_one(amp, phase, offset, omega, p, steps, coarse, tol, max_periods, start, out,
                  cycle):
    """Limit cycle of one gait, from the warm start ``start`` (z* then dP/dz row by row, as
    ``cycle`` returns them; NaN: none) or cold. A warm start that fails falls back to cold.

    Writes the STEADY_COLUMNS metrics of the period on the limit cycle to ``out`` (cycles:
    periods integrated, counted in periods of ``steps``) and z* with dP/dz to ``cycle``.
    """
    nj = amp.size
    period = 2.0 * math.pi / omega
    rec = np.empty((steps + 1, N_REC))
    jpow = np.empty((steps + 1, nj))
    W = np.empty((nj + 1, N_WORK))
    z = np.zeros(3)
    J = np.empty((3, 3))
    status = STATUS_NOT_CONVERGED
    residual = math.inf
    periods = 0.0
    if np.all(np.isfinite(start)):
        z[:] = start[:3]
        for r in range(3):
            for c in range(3):
                J[r, c] = start[3 + 3 * r + c] - (1.0 if r == c else 0.0)
        frames, rates = _gait_table(amp, phase, offset, omega, period / steps, steps)
        status, residual, evals = _broyden(z, J, frames, rates, period / steps, p, W, tol,
                                           max_periods, True, rec, jpow)
        periods += evals
    if status != STATUS_LIMIT_CYCLE:
        status, residual, evals = _solve_cold(amp, phase, offset, omega, p, steps, coarse, tol,
                                              max_periods, z, J, W, rec, jpow)
        periods += evals
    cycle_metrics(rec, jpow, steps, period, status, periods, residual, out)
    out[6] = math.nan   # no start from rest, so no time to steady state
    cycle[:3] = z
    for r in range(3):
        for c in range(3):
            cycle[3 + 3 * r + c] = J[r, c] + (1.0 if r == c else 0.0)


@njit(cache=True, parallel=True)
def periodic_batch(amp, phase, offset, omega, p, steps, coarse, tol, max_periods, start):
    """Limit cycles of B coefficient gaits (rows of amp/phase/offset (B, n-1); omega (B,)),
    in parallel; start (B, N_CYCLE) warm starts (NaN rows: cold). The ramp plays no part.
    Returns (B, len(STEADY_COLUMNS)) metrics and (B, N_CYCLE) limit cycles."""
    B = amp.shape[0]
    out = np.empty((B, len(STEADY_COLUMNS)))
    cycles = np.empty((B, N_CYCLE))
    for b in prange(B):
        _periodic_one(amp[b], phase[b], offset[b], omega[b], p, steps, coarse, tol, max_periods,
                      start[b], out[b], cycles[b])
    return out, cycles
