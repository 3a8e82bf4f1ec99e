"""Compiled physics kernel: reduced force-balance dynamics of the n-link swimmer.

Conventions (docs/physics.md has the derivation):

- links 0..n-1 run head to tail; link i has center of mass c_i, angle theta_i and
  unit vectors e_i = (cos, sin) pointing towards the head, n_i = (-sin, cos);
- joint j joins links j and j+1 at c_j - (L_j/2) e_j (L_j link j's own length); its angle is
  phi_j = theta_{j+1} - theta_j (prescribed, with exact rates);
- the state is the head link's (x, y, theta, vx, vy, omega).

The thesis's 6n-3 force-balance system (eqs. 2.8-2.17) is reduced exactly to
three unknowns, the head accelerations u = (ax, ay, theta_dd): every link's
acceleration is affine in u through the kinematic constraints, and the sums of
all links' force and moment balances (about c_0) eliminate the joint forces.
Added-mass forces and moments are linear in u and sit on the left-hand side.
Joint forces and torques are then recovered by recursion from the tail
(eq. 2.8-2.15 read backwards); the residual left at the head is a check.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from swimmer_ros.gaits.kernel import gait_joints_sincos as _gait_joints

# Layout of SwimmerParams.as_kernel_array(): these scalars (P_L is the mean link length, a
# length scale), then one block of n values per link property, head first.
P_L, P_RHO, P_CD, P_CA, P_CF, P_CM, P_APERP, P_LAT = range(8)
N_SCALARS = 8
LINK_L, LINK_M, LINK_I, LINK_MA, LINK_D = range(5)   # length, mass, inertia, added mass, D
N_LINK_ARRAYS = 5

# Work-array columns, one row per link.
_TH, _W, _AL0, _EX, _EY, _RX, _RY, _VX, _VY, _DX, _DY, _BX, _BY, _FX, _FY, _TD = range(16)
N_WORK = 16

# Quantities recorded at every step node by simulate_span (columns of `rec`).
R_T, R_X, R_Y, R_TH, R_VX, R_VY, R_OM = range(7)        # time and head state
R_COMX, R_COMY, R_COMVX, R_COMVY, R_COMAX, R_COMAY = range(7, 13)
R_TAILX, R_TAILY, R_PJ, R_PFL, R_DKE, R_KE, R_RESF, R_REST, R_TQ = range(13, 22)
N_REC = 22


@njit(cache=True)
def _square_integrals(u, w, a, b):
    """int_a^b (u + w x)^2 dx and int_a^b x (u + w x)^2 dx."""
    i0 = u * u * (b - a) + u * w * (b * b - a * a) + w * w * (b ** 3 - a ** 3) / 3.0
    i1 = (u * u * (b * b - a * a) / 2.0 + 2.0 * u * w * (b ** 3 - a ** 3) / 3.0
          + w * w * (b ** 4 - a ** 4) / 4.0)
    return i0, i1


@njit(cache=True)
def _strip_drag(u, w, h):
    """Exact int_-h^h v|v| dx and int_-h^h x v|v| dx for v(x) = u + w x.

    v|v| is +-v^2 on either side of the zero crossing x0 = -u/w, so with a crossing
    inside the link the integral is s (2 P[-h, x0] - P[-h, h]), s the sign left of x0.
    """
    full0 = 2.0 * h * u * u + 2.0 * h ** 3 * w * w / 3.0
    full1 = 4.0 * u * w * h ** 3 / 3.0
    if abs(u) >= abs(w) * h:          # no sign change inside the link
        sign = 1.0 if u >= 0.0 else -1.0
        return sign * full0, sign * full1
    x0 = -u / w
    left0, left1 = _square_integrals(u, w, -h, x0)
    sign = 1.0 if w < 0.0 else -1.0   # v < 0 left of the root when w > 0
    return sign * (2.0 * left0 - full0), sign * (2.0 * left1 - full1)


N_FRAME = 5


@njit(cache=True)
def link_arrays(p, n):
    """Views (n,) of the per-link blocks of p: length, mass, inertia, added mass, major
    diameter."""
    b = N_SCALARS
    return (p[b + LINK_L * n:b + (LINK_L + 1) * n], p[b + LINK_M * n:b + (LINK_M + 1) * n],
            p[b + LINK_I * n:b + (LINK_I + 1) * n], p[b + LINK_MA * n:b + (LINK_MA + 1) * n],
            p[b + LINK_D * n:b + (LINK_D + 1) * n])


@njit(cache=True)
def joint_frames(q, F):
    """Each link's orientation relative to the head from joint motion q (3, n-1).

    F (n, 5): Phi_i = phi_0 + ... + phi_{i-1}, its cos and sin, and its first two
    rates. Computed once per joint motion, so the four RK4 stages pay for the
    joints' trigonometry only twice per step (the heading costs one sin/cos).
    """
    F[0, :] = 0.0
    F[0, 1] = 1.0
    for i in range(1, F.shape[0]):
        F[i, 0] = F[i - 1, 0] + q[0, i - 1]
        F[i, 1] = math.cos(F[i, 0])
        F[i, 2] = math.sin(F[i, 0])
        F[i, 3] = F[i - 1, 3] + q[1, i - 1]
        F[i, 4] = F[i - 1, 4] + q[2, i - 1]


@njit(cache=True)
def _kinematics_and_fluid(state, F, p, W):
    """Fill W with every link's kinematics (affine in u) and velocity-dependent fluid loads,
    for head state and joint frames F (see joint_frames)."""
    n = W.shape[0]
    length, _, _, added, diameter = link_arrays(p, n)
    link_frame = p[P_APERP] == 1.0
    strip = p[P_LAT] == 1.0
    c0 = math.cos(state[2])
    s0 = math.sin(state[2])
    for i in range(n):
        h = 0.5 * length[i]
        lat = 0.5 * p[P_CD] * p[P_RHO] * diameter[i]          # lateral drag per unit length / v^2
        fric = 0.5 * p[P_RHO] * diameter[i] * length[i] * p[P_CF]  # eq. 2.21
        ca_ma = p[P_CA] * added[i]
        W[i, _TH] = state[2] + F[i, 0]
        W[i, _W] = state[5] + F[i, 3]
        W[i, _AL0] = F[i, 4]
        W[i, _EX] = c0 * F[i, 1] - s0 * F[i, 2]
        W[i, _EY] = s0 * F[i, 1] + c0 * F[i, 2]
        ex, ey, wi = W[i, _EX], W[i, _EY], W[i, _W]
        if i == 0:
            W[0, _RX] = 0.0
            W[0, _RY] = 0.0
            W[0, _VX] = state[3]
            W[0, _VY] = state[4]
            W[0, _DX] = 0.0
            W[0, _DY] = 0.0
            W[0, _BX] = 0.0
            W[0, _BY] = 0.0
        else:
            k = i - 1
            pex, pey, pw, pal = W[k, _EX], W[k, _EY], W[k, _W], W[k, _AL0]
            al = W[i, _AL0]
            hk = 0.5 * length[k]
            # c_i = c_k - h_k e_k - h_i e_i; d/dt e = w n, n = (-ey, ex).
            W[i, _RX] = W[k, _RX] - (hk * pex + h * ex)
            W[i, _RY] = W[k, _RY] - (hk * pey + h * ey)
            W[i, _VX] = W[k, _VX] + (hk * pw * pey + h * wi * ey)
            W[i, _VY] = W[k, _VY] - (hk * pw * pex + h * wi * ex)
            # d^2/dt^2 e = theta_dd n - w^2 e with theta_dd = u2 + al: the u2 part goes to D.
            W[i, _DX] = W[k, _DX] + (hk * pey + h * ey)
            W[i, _DY] = W[k, _DY] - (hk * pex + h * ex)
            W[i, _BX] = W[k, _BX] - (hk * (-pal * pey - pw * pw * pex) + h * (-al * ey - wi * wi * ex))
            W[i, _BY] = W[k, _BY] - (hk * (pal * pex - pw * pw * pey) + h * (al * ex - wi * wi * ey))
        vx, vy = W[i, _VX], W[i, _VY]
        nx, ny = -ey, ex
        vperp = vx * nx + vy * ny
        vpar = vx * ex + vy * ey
        i0, i1 = _strip_drag(vperp, wi, h)
        if strip:
            fperp = -lat * i0
        else:
            fperp = -lat * 2.0 * h * vperp * abs(vperp)
        if link_frame:
            # a_perp = d/dt (v . n) = a . n - w v_par: the known part moves to the right.
            fperp += ca_ma * wi * vpar
        fpar = -fric * vpar * math.sqrt(vx * vx + vy * vy)
        W[i, _FX] = fperp * nx + fpar * ex
        W[i, _FY] = fperp * ny + fpar * ey
        W[i, _TD] = -lat * i1


@njit(cache=True)
def _det3(a, b, c, d, e, f, g, h, i):
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)


@njit(cache=True)
def _assemble(p, W):
    """The 3x3 system H u = b from the sums of every link's balances, for the kinematics and
    loads in W: (h00, h01, h11, h02, h12, h20, h21, h22, b0, b1, b2), H's row 1 being
    (h01, h11, h12). No allocation: this is the innermost call."""
    n = W.shape[0]
    length, mass, inertia, added, _ = link_arrays(p, n)
    h00 = h01 = h11 = h02 = h12 = h20 = h21 = h22 = 0.0
    b0 = b1 = b2 = 0.0
    for i in range(n):
        m = mass[i]
        ca_ma = p[P_CA] * added[i]
        J = inertia[i] + p[P_CM] * added[i] * length[i] ** 2 / 12.0
        nx, ny = -W[i, _EY], W[i, _EX]
        rx, ry = W[i, _RX], W[i, _RY]
        dx, dy = W[i, _DX], W[i, _DY]
        bx, by = W[i, _BX], W[i, _BY]
        fx, fy = W[i, _FX], W[i, _FY]
        rn = rx * ny - ry * nx
        nd = nx * dx + ny * dy
        nb = nx * bx + ny * by
        # K a = m a + C_A m_a (n . a) n, and r x (K a).
        h00 += m + ca_ma * nx * nx
        h01 += ca_ma * nx * ny
        h11 += m + ca_ma * ny * ny
        h02 += m * dx + ca_ma * nd * nx
        h12 += m * dy + ca_ma * nd * ny
        h20 += -m * ry + ca_ma * nx * rn
        h21 += m * rx + ca_ma * ny * rn
        h22 += J + m * (rx * dy - ry * dx) + ca_ma * nd * rn
        b0 += fx - (m * bx + ca_ma * nb * nx)
        b1 += fy - (m * by + ca_ma * nb * ny)
        b2 += (W[i, _TD] + rx * fy - ry * fx - J * W[i, _AL0]
               - m * (rx * by - ry * bx) - ca_ma * nb * rn)
    return h00, h01, h11, h02, h12, h20, h21, h22, b0, b1, b2


@njit(cache=True)
def _cramer(h00, h01, h11, h02, h12, h20, h21, h22, b0, b1, b2):
    """H^-1 b by Cramer's rule; H is a mass matrix, positive definite up to the moment-arm
    coupling."""
    det = _det3(h00, h01, h02, h01, h11, h12, h20, h21, h22)
    return (_det3(b0, h01, h02, b1, h11, h12, b2, h21, h22) / det,
            _det3(h00, b0, h02, h01, b1, h12, h20, b2, h22) / det,
            _det3(h00, h01, b0, h01, h11, b1, h20, h21, b2) / det)


@njit(cache=True)
def head_accelerations(state, F, p, W):
    """Head accelerations (ax, ay, theta_dd) for head state and joint frames F (n, 5)."""
    _kinematics_and_fluid(state, F, p, W)
    return _cramer(*_assemble(p, W))


@njit(cache=True)
def _abs_moments(u, w, h):
    """int_-h^h |v| x^k dx for k = 0, 1, 2 and v(x) = u + w x: the slopes of _strip_drag's
    integrals (d/du int v|v| = 2 int |v|, ...), split at the zero crossing as there."""
    full0 = 2.0 * h * u
    full1 = 2.0 * h ** 3 * w / 3.0
    full2 = 2.0 * h ** 3 * u / 3.0
    if abs(u) >= abs(w) * h:
        sign = 1.0 if u >= 0.0 else -1.0
        return sign * full0, sign * full1, sign * full2
    x0 = -u / w
    a = -h
    left0 = u * (x0 - a) + w * (x0 ** 2 - a ** 2) / 2.0
    left1 = u * (x0 ** 2 - a ** 2) / 2.0 + w * (x0 ** 3 - a ** 3) / 3.0
    left2 = u * (x0 ** 3 - a ** 3) / 3.0 + w * (x0 ** 4 - a ** 4) / 4.0
    sign = 1.0 if w < 0.0 else -1.0
    return sign * (2.0 * left0 - full0), sign * (2.0 * left1 - full1), sign * (2.0 * left2 - full2)


@njit(cache=True)
def head_jacobian(state, a, p, W, A):
    """A (3, 4) = d(ax, ay, theta_dd) / d(theta, vx, vy, omega) of the head at ``state``, whose
    kinematics W holds (head_accelerations(state, ...) was the last call on W; a its result).

    H depends on the velocities not at all, so d u / d v = H^-1 d b / d v, with d b / d v summed
    link by link (the link velocities are affine in (vx, vy, omega): d v_i / d omega = D_i,
    d w_i / d omega = 1, and the centripetal terms of B_i are quadratic in the link rates).
    The heading's column follows from the isotropy of the fluid: turning the swimmer and its
    velocity by phi turns its acceleration by phi.
    """
    n = W.shape[0]
    length, mass, inertia, added, diameter = link_arrays(p, n)
    link_frame = p[P_APERP] == 1.0
    strip = p[P_LAT] == 1.0
    db = np.zeros((3, 3))
    dbx = dby = 0.0   # d B_i / d omega
    for i in range(n):
        h = 0.5 * length[i]
        m = mass[i]
        lat = 0.5 * p[P_CD] * p[P_RHO] * diameter[i]
        fric = 0.5 * p[P_RHO] * diameter[i] * length[i] * p[P_CF]
        ca_ma = p[P_CA] * added[i]
        ex, ey, wi = W[i, _EX], W[i, _EY], W[i, _W]
        nx, ny = -ey, ex
        rx, ry = W[i, _RX], W[i, _RY]
        rn = rx * ny - ry * nx
        if i > 0:
            k = i - 1
            hk = 0.5 * length[k]
            dbx += 2.0 * (hk * W[k, _W] * W[k, _EX] + h * wi * ex)
            dby += 2.0 * (hk * W[k, _W] * W[k, _EY] + h * wi * ey)
        vx, vy = W[i, _VX], W[i, _VY]
        vperp = vx * nx + vy * ny
        vpar = vx * ex + vy * ey
        speed = math.sqrt(vx * vx + vy * vy)
        j0, j1, j2 = _abs_moments(vperp, wi, h)
        for d in range(3):
            if d == 0:
                dvx, dvy, dw = 1.0, 0.0, 0.0
            elif d == 1:
                dvx, dvy, dw = 0.0, 1.0, 0.0
            else:
                dvx, dvy, dw = W[i, _DX], W[i, _DY], 1.0
            dperp = dvx * nx + dvy * ny
            dpar = dvx * ex + dvy * ey
            if strip:
                dfperp = -lat * 2.0 * (j0 * dperp + j1 * dw)
            else:
                dfperp = -lat * 4.0 * h * abs(vperp) * dperp
            if link_frame:
                dfperp += ca_ma * (dw * vpar + wi * dpar)
            dfpar = 0.0
            if speed > 0.0:
                dfpar = -fric * (dpar * speed + vpar * (vx * dvx + vy * dvy) / speed)
            dfx = dfperp * nx + dfpar * ex
            dfy = dfperp * ny + dfpar * ey
            dtd = -lat * 2.0 * (j1 * dperp + j2 * dw)
            bx, by = (dbx, dby) if d == 2 else (0.0, 0.0)
            nb = nx * bx + ny * by
            db[0, d] += dfx - (m * bx + ca_ma * nb * nx)
            db[1, d] += dfy - (m * by + ca_ma * nb * ny)
            db[2, d] += dtd + rx * dfy - ry * dfx - m * (rx * by - ry * bx) - ca_ma * nb * rn
    h00, h01, h11, h02, h12, h20, h21, h22, _, _, _ = _assemble(p, W)
    for d in range(3):
        A[0, 1 + d], A[1, 1 + d], A[2, 1 + d] = _cramer(h00, h01, h11, h02, h12, h20, h21, h22,
                                                       db[0, d], db[1, d], db[2, d])
    # d/dphi of u(theta + phi, R(phi) v, omega) = R(phi) u at phi = 0.
    for r in range(3):
        A[r, 0] = A[r, 1] * state[4] - A[r, 2] * state[3]
    A[0, 0] += -a[1]
    A[1, 0] += a[0]


@njit(cache=True)
def loads(state, q, p, W, u, torque, rec, row):
    """Joint torques (n-1,) [N m] and the energetics of one instant, after head_accelerations.

    torque[j] is the moment link j+1 exerts on link j; joint power is -torque[j] * phi_dot[j]
    (eq. 2.23; positive when the actuator delivers energy). Writes center-of-mass,
    tail-tip, power, residual and largest-|torque| columns of rec[row].
    """
    n = W.shape[0]
    length, mass, inertias, added, _ = link_arrays(p, n)
    fx_next = 0.0  # force on link i from link i+1 (zero beyond the tail)
    fy_next = 0.0
    t_next = 0.0
    p_fluid = 0.0
    dke = 0.0
    ke = 0.0
    comx = comy = comvx = comvy = comax = comay = total = 0.0
    for i in range(n - 1, -1, -1):
        h = 0.5 * length[i]
        m = mass[i]
        inertia = inertias[i]
        ca_ma = p[P_CA] * added[i]
        jm = p[P_CM] * added[i] * length[i] ** 2 / 12.0
        ex, ey = W[i, _EX], W[i, _EY]
        nx, ny = -ey, ex
        ax = u[0] + u[2] * W[i, _DX] + W[i, _BX]
        ay = u[1] + u[2] * W[i, _DY] + W[i, _BY]
        thdd = u[2] + W[i, _AL0]
        vx, vy = W[i, _VX], W[i, _VY]
        wi = W[i, _W]
        na = nx * ax + ny * ay
        ffx = W[i, _FX] - ca_ma * na * nx
        ffy = W[i, _FY] - ca_ma * na * ny
        tf = W[i, _TD] - jm * thdd
        # m a_i = F_i - F_{i-1} + F_fluid, with F_i from link i+1 at joint i (-h e_i).
        fx_prev = fx_next + ffx - m * ax
        fy_prev = fy_next + ffy - m * ay
        # I thdd = T_i - T_{i-1} + T_fluid + (-h e) x F_i - (h e) x F_{i-1}
        cross_next = -h * (ex * fy_next - ey * fx_next)
        cross_prev = h * (ex * fy_prev - ey * fx_prev)
        t_prev = t_next + tf + cross_next - cross_prev - inertia * thdd
        if i > 0:
            torque[i - 1] = t_prev
        p_fluid += ffx * vx + ffy * vy + tf * wi
        dke += m * (vx * ax + vy * ay) + inertia * wi * thdd
        ke += 0.5 * m * (vx * vx + vy * vy) + 0.5 * inertia * wi * wi
        # The center of mass weighs each link by its mass.
        total += m
        comx += m * W[i, _RX]
        comy += m * W[i, _RY]
        comvx += m * vx
        comvy += m * vy
        comax += m * ax
        comay += m * ay
        fx_next, fy_next, t_next = fx_prev, fy_prev, t_prev
    pj = 0.0
    tq = 0.0
    for j in range(n - 1):
        pj += -torque[j] * q[1, j]
        tq = max(tq, abs(torque[j]))
    rec[row, R_TQ] = tq
    rec[row, R_X] = state[0]
    rec[row, R_Y] = state[1]
    rec[row, R_TH] = state[2]
    rec[row, R_VX] = state[3]
    rec[row, R_VY] = state[4]
    rec[row, R_OM] = state[5]
    rec[row, R_COMX] = state[0] + comx / total
    rec[row, R_COMY] = state[1] + comy / total
    rec[row, R_COMVX] = comvx / total
    rec[row, R_COMVY] = comvy / total
    rec[row, R_COMAX] = comax / total
    rec[row, R_COMAY] = comay / total
    h = 0.5 * length[n - 1]
    rec[row, R_TAILX] = state[0] + W[n - 1, _RX] - h * W[n - 1, _EX]
    rec[row, R_TAILY] = state[1] + W[n - 1, _RY] - h * W[n - 1, _EY]
    rec[row, R_PJ] = pj
    rec[row, R_PFL] = p_fluid
    rec[row, R_DKE] = dke
    rec[row, R_KE] = ke
    # What is left at the head once every other balance is used: zero up to rounding.
    rec[row, R_RESF] = math.sqrt(fx_next * fx_next + fy_next * fy_next)
    rec[row, R_REST] = t_next


@njit(cache=True)
def _stage_tangent(Ys, K, A, state, a, p, W):
    """The tangent of one RK4 stage: K = d k / d z for the stage state whose tangent is Ys
    (rows theta, vx, vy, omega; one column per direction), k = (omega, u) its slope."""
    head_jacobian(state, a, p, W, A)
    for c in range(Ys.shape[1]):
        K[0, c] = Ys[3, c]
        for r in range(3):
            K[1 + r, c] = (A[r, 0] * Ys[0, c] + A[r, 1] * Ys[1, c] + A[r, 2] * Ys[2, c]
                           + A[r, 3] * Ys[3, c])


# The tangent argument of rk4_step when there is none: no directions.
NO_TANGENT = np.empty((4, 0))


@njit(cache=True)
def _tangent_update(Y, Ys, dY, K, weight, shift):
    """dY += weight K; Ys = Y + shift K (the next stage's tangent)."""
    for r in range(4):
        for c in range(Y.shape[1]):
            dY[r, c] += weight * K[r, c]
            Ys[r, c] = Y[r, c] + shift * K[r, c]


@njit(cache=True)
def rk4_step(state, dt, u0, F_half, F_end, p, W, Y=NO_TANGENT):
    """Advance the head state (x, y, theta, vx, vy, omega) in place by one classical RK4 step.

    u0 are the head accelerations already solved at the step's start (reused as
    the first stage; W still holds that state's kinematics); F_half and F_end are the joint
    frames at t + dt/2 and t + dt. Y (4, m), the derivative of (theta, vx, vy, omega) in m
    directions, is advanced too: by the exact derivative of this step (the variational
    equations, discretized as the step discretizes the motion), one head_jacobian a stage.
    """
    tangent = Y.shape[1] > 0
    s = np.empty(6)
    k1 = (state[3], state[4], state[5], u0[0], u0[1], u0[2])
    if tangent:
        A = np.empty((3, 4))
        Ys = np.empty_like(Y)
        K = np.empty_like(Y)
        dY = np.zeros_like(Y)
        _stage_tangent(Y, K, A, state, u0, p, W)
        _tangent_update(Y, Ys, dY, K, 1.0, 0.5 * dt)
    for c in range(6):
        s[c] = state[c] + 0.5 * dt * k1[c]
    a = head_accelerations(s, F_half, p, W)
    k2 = (s[3], s[4], s[5], a[0], a[1], a[2])
    if tangent:
        _stage_tangent(Ys, K, A, s, a, p, W)
        _tangent_update(Y, Ys, dY, K, 2.0, 0.5 * dt)
    for c in range(6):
        s[c] = state[c] + 0.5 * dt * k2[c]
    a = head_accelerations(s, F_half, p, W)
    k3 = (s[3], s[4], s[5], a[0], a[1], a[2])
    if tangent:
        _stage_tangent(Ys, K, A, s, a, p, W)
        _tangent_update(Y, Ys, dY, K, 2.0, dt)
    for c in range(6):
        s[c] = state[c] + dt * k3[c]
    a = head_accelerations(s, F_end, p, W)
    k4 = (s[3], s[4], s[5], a[0], a[1], a[2])
    if tangent:
        _stage_tangent(Ys, K, A, s, a, p, W)
        _tangent_update(Y, Ys, dY, K, 1.0, 0.0)
        for r in range(4):
            for c in range(Y.shape[1]):
                Y[r, c] += dt / 6.0 * dY[r, c]
    for c in range(6):
        state[c] += dt / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c])


@njit(cache=True)
def rk4_span(state, dt, Q, p, W):
    """Advance the head state in place by m = (len(Q) - 1) // 2 RK4 steps of dt, with the joint
    motion Q (2m+1, 3, n-1) at t, t + dt/2, t + dt, ... (each stage's frames computed once).
    Returns the number of steps done: m, or fewer if the state became non-finite."""
    n = W.shape[0]
    F0 = np.empty((n, N_FRAME))
    Fh = np.empty((n, N_FRAME))
    F1 = np.empty((n, N_FRAME))
    u0 = np.empty(3)
    joint_frames(Q[0], F0)
    m = (Q.shape[0] - 1) // 2
    for k in range(m):
        u0[0], u0[1], u0[2] = head_accelerations(state, F0, p, W)
        joint_frames(Q[2 * k + 1], Fh)
        joint_frames(Q[2 * k + 2], F1)
        rk4_step(state, dt, u0, Fh, F1, p, W)
        for c in range(6):
            if not math.isfinite(state[c]):
                return k
        F0, F1 = F1, F0
    return m


@njit(cache=True)
def simulate_span(state, t0, dt, n_steps, amp, phase, offset, omega, t_ramp, p, rec, jpow):
    """Integrate a coefficient gait for n_steps from (state, t0), recording every node.

    rec (n_steps+1, N_REC) and jpow (n_steps+1, n-1) [W per joint] are filled;
    state is advanced in place.
    """
    nj = amp.size
    W = np.empty((nj + 1, N_WORK))
    q0 = np.empty((3, nj))
    qh = np.empty((3, nj))
    q1 = np.empty((3, nj))
    F0 = np.empty((nj + 1, N_FRAME))
    Fh = np.empty((nj + 1, N_FRAME))
    F1 = np.empty((nj + 1, N_FRAME))
    torque = np.empty(nj)
    sp = np.sin(phase)
    cp = np.cos(phase)
    _gait_joints(amp, sp, cp, offset, omega, t_ramp, t0, q0)
    joint_frames(q0, F0)
    for k in range(n_steps + 1):
        t = t0 + k * dt
        u = head_accelerations(state, F0, p, W)
        loads(state, q0, p, W, u, torque, rec, k)
        rec[k, R_T] = t
        for j in range(nj):
            jpow[k, j] = -torque[j] * q0[1, j]
        if k == n_steps:
            break
        _gait_joints(amp, sp, cp, offset, omega, t_ramp, t + 0.5 * dt, qh)
        _gait_joints(amp, sp, cp, offset, omega, t_ramp, t + dt, q1)
        joint_frames(qh, Fh)
        joint_frames(q1, F1)
        rk4_step(state, dt, u, Fh, F1, p, W)
        q0[:, :] = q1
        F0[:, :] = F1


# Columns of the steady-state output (steady_batch and _periodic.periodic_batch).
STEADY_COLUMNS = ("speed", "power_abs", "power_net", "te_abs", "te_net", "strouhal",
                  "t_steady", "joint_power_peak", "tail_amplitude", "turn_rate",
                  "converged", "cycles", "status", "residual", "power_abs_total",
                  "joint_torque_peak")
# Codes of the status column: why a gait has, or has no, steady state.
STATUS_NOT_CONVERGED, STATUS_LIMIT_CYCLE, STATUS_TURNING, STATUS_DIVERGED = range(4)
STATUS_NAMES = ("not_converged", "limit_cycle", "turning", "diverged")
# A steady cycle whose heading changes by more than this [rad] per period is a turn: its
# speed is the chord of a circle, not a straight-line speed.
TURNING_PER_CYCLE = 1e-3


@njit(cache=True)
def _abs_interval(a, b, c, d):
    """int_0^1 |f| for the cubic f through (-1, a), (0, b), (1, c), (2, d), exact across a sign
    change of f in (0, 1): |P| has a kink where P changes sign, where the trapezoid rule is
    only second order (on a periodic stretch of one sign the rule sums to the trapezoid's)."""
    a1 = -a / 3.0 - b / 2.0 + c - d / 6.0
    a2 = 0.5 * a - b + 0.5 * c
    a3 = (d - a) / 6.0 + 0.5 * (b - c)
    whole = b + a1 / 2.0 + a2 / 3.0 + a3 / 4.0
    if b * c >= 0.0:
        return abs(whole)
    r = b / (b - c)
    for _ in range(3):   # Newton from the linear root; the cubic is nearly linear here
        f = b + r * (a1 + r * (a2 + r * a3))
        df = a1 + r * (2.0 * a2 + 3.0 * r * a3)
        if df != 0.0:
            r = min(max(r - f / df, 0.0), 1.0)
    left = r * (b + r * (a1 / 2.0 + r * (a2 / 3.0 + r * a3 / 4.0)))
    return abs(left) + abs(whole - left)


@njit(cache=True)
def _mean_abs(values, steps):
    """(1/T) int_0^T |P| dt over one period from P at the steps + 1 nodes (the period's two
    ends coincide on a closed orbit: the nodes beyond them wrap around), by _abs_interval."""
    total = 0.0
    for k in range(steps):
        before = values[k - 1] if k > 0 else values[steps - 1]
        after = values[k + 2] if k + 2 <= steps else values[k + 2 - steps]
        total += _abs_interval(before, values[k], values[k + 1], after)
    return total / steps


@njit(cache=True)
def cycle_metrics(rec, jpow, steps, period, status, cycles, residual, out):
    """STEADY_COLUMNS of one recorded period (rec, jpow over steps + 1 nodes) into out: net
    power by the trapezoid rule over the step nodes (spectrally accurate on a smooth periodic
    integrand), the mean |P_j| by _mean_abs (fourth order across the kinks of |P_j| too: the
    trapezoid rule's error there was a few 1e-4 at 64 steps, 2e-3 at worst)."""
    nj = jpow.shape[1]
    dx = rec[steps, R_COMX] - rec[0, R_COMX]
    dy = rec[steps, R_COMY] - rec[0, R_COMY]
    dist = math.sqrt(dx * dx + dy * dy)
    speed = dist / period
    p_net = 0.0
    peak = 0.0
    torque_peak = 0.0
    for k in range(steps):
        p_net += 0.5 * (rec[k, R_PJ] + rec[k + 1, R_PJ])
        torque_peak = max(torque_peak, rec[k, R_TQ])
        for j in range(nj):
            peak = max(peak, abs(jpow[k, j]))
    p_net /= steps
    p_abs = 0.0
    for j in range(nj):
        p_abs += _mean_abs(jpow[:, j], steps)
    # |sum_j P_j|: the sensitivity study's labelled experiment, not eq. 2.27
    p_total = _mean_abs(rec[:, R_PJ], steps)
    # Tail-tip excursion across the mean swimming direction over the cycle.
    ux, uy = (dx / dist, dy / dist) if dist > 0.0 else (math.cos(rec[0, R_TH]), math.sin(rec[0, R_TH]))
    lo = 1e300
    hi = -1e300
    for k in range(steps + 1):
        lat = -(rec[k, R_TAILX] - rec[0, R_COMX]) * uy + (rec[k, R_TAILY] - rec[0, R_COMY]) * ux
        lo = min(lo, lat)
        hi = max(hi, lat)
    tail = hi - lo
    turn = rec[steps, R_TH] - rec[0, R_TH]
    if status == STATUS_LIMIT_CYCLE and abs(turn) > TURNING_PER_CYCLE:
        status = STATUS_TURNING
    out[0] = speed
    out[1] = p_abs
    out[2] = p_net
    out[3] = speed / p_abs if p_abs > 0.0 else 0.0
    out[4] = speed / p_net if p_net > 0.0 else math.inf
    out[5] = tail / period / speed if speed > 0.0 else math.inf
    out[6] = cycles * period
    out[7] = peak
    out[8] = tail
    out[9] = turn / period
    out[10] = 1.0 if status == STATUS_LIMIT_CYCLE or status == STATUS_TURNING else 0.0
    out[11] = cycles
    out[12] = status
    out[13] = residual
    out[14] = p_total
    out[15] = torque_peak


@njit(cache=True)
def _steady_one(amp, phase, offset, omega, t_ramp, p, steps, tol, max_cycles, out):
    """The thesis's rule: from rest, period after period, until the cycle-mean speed changes by
    less than tol (relative) from one cycle to the next, judged after the ramp."""
    nj = amp.size
    period = 2.0 * math.pi / omega
    dt = period / steps
    state = np.zeros(6)
    rec = np.empty((steps + 1, N_REC))
    jpow = np.empty((steps + 1, nj))
    # First cycle that starts after the ramp has ended: steady state is judged from there.
    first = int(math.ceil(t_ramp / period - 1e-12))
    prev = -1.0
    status = STATUS_NOT_CONVERGED
    change = math.inf
    cycle = 0
    for cycle in range(max_cycles):
        simulate_span(state, cycle * period, dt, steps, amp, phase, offset, omega, t_ramp, p,
                      rec, jpow)
        if not math.isfinite(rec[steps, R_COMX] + rec[steps, R_COMY]):
            status = STATUS_DIVERGED
            break
        if cycle < first:
            continue
        dx = rec[steps, R_COMX] - rec[0, R_COMX]
        dy = rec[steps, R_COMY] - rec[0, R_COMY]
        speed = math.sqrt(dx * dx + dy * dy) / period
        if prev >= 0.0:
            change = abs(speed - prev) / speed if speed > 0.0 else math.inf
            if abs(speed - prev) <= tol * speed + 1e-9:
                status = STATUS_LIMIT_CYCLE
                break
        prev = speed
    cycle_metrics(rec, jpow, steps, period, status, cycle + 1, change, out)


@njit(cache=True, parallel=True)
def steady_batch(amp, phase, offset, omega, t_ramp, p, steps, tol, max_cycles):
    """Evaluate B coefficient gaits (rows of amp/phase/offset (B, n-1); omega, t_ramp (B,))
    from rest to steady state, in parallel across gaits. Returns (B, len(STEADY_COLUMNS))."""
    B = amp.shape[0]
    out = np.empty((B, len(STEADY_COLUMNS)))
    for b in prange(B):
        _steady_one(amp[b], phase[b], offset[b], omega[b], t_ramp[b], p, steps, tol, max_cycles,
                    out[b])
    return out


@njit(cache=True, parallel=True)
def trajectory_batch(amp, phase, offset, omega, t_ramp, p, dt, n_steps):
    """Record B gaits from rest for n_steps of dt: (B, n_steps+1, N_REC), (B, n_steps+1, n-1)."""
    B = amp.shape[0]
    nj = amp.shape[1]
    rec = np.empty((B, n_steps + 1, N_REC))
    jpow = np.empty((B, n_steps + 1, nj))
    for b in prange(B):
        state = np.zeros(6)
        simulate_span(state, 0.0, dt, n_steps, amp[b], phase[b], offset[b], omega[b], t_ramp[b],
                      p, rec[b], jpow[b])
    return rec, jpow
