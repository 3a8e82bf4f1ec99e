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

In the head's own frame the joint motion alone fixes the kinematics, the mass matrix and the
velocity-independent loads, so these are computed once per stage time (stage_geometry) and
each right-hand side is then the fluid loads and a 3x3 product (stage_accelerations):
periodic gaits revisit the same stage times period after period.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from swimmer_ros.gaits.kernel import gait_joints_sincos as _gait_joints

# How every physics kernel is compiled. error_model="numpy": a division by zero gives inf or
# NaN, which the solvers report as a diverged gait, instead of an exception that would end a
# whole parallel batch; it also drops a zero check from every division (~5 % faster).
KERNEL = {"cache": True, "error_model": "numpy"}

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


@njit(**KERNEL)
def _strip_drag(u, w, h):
    """Exact int_-h^h v|v| dx and int_-h^h x v|v| dx for v(x) = u + w x.

    v|v| is +-v^2 on either side of the zero crossing x0 = -u/w, so with a crossing
    inside the link the integral is s (2 P[-h, x0] - P[-h, h]), s the sign left of x0; on
    [-h, x0] the substitution x = (v - u) / w gives P in powers of a = v(-h) alone.
    """
    h3 = h * h * h
    full0 = 2.0 * h * u * u + 2.0 * h3 * w * w / 3.0
    full1 = 4.0 * u * w * h3 / 3.0
    if abs(u) >= abs(w) * h:          # no sign change inside the link
        sign = 1.0 if u >= 0.0 else -1.0
        return sign * full0, sign * full1
    a = u - w * h
    c = a * a * a / w                 # int_-h^x0 v^2 = -c / 3, int_-h^x0 x v^2 = c (u/3 - a/4) / w
    sign = 1.0 if w < 0.0 else -1.0   # v < 0 left of the root when w > 0
    return (sign * (-2.0 * c / 3.0 - full0),
            sign * (2.0 * c * (u / 3.0 - a / 4.0) / w - full1))


N_FRAME = 5


@njit(**KERNEL)
def link_arrays(p, n):
    """Views (n,) of the per-link blocks of p: length, mass, inertia, added mass, major
    diameter."""
    b = N_SCALARS
    return (p[b + LINK_L * n:b + (LINK_L + 1) * n], p[b + LINK_M * n:b + (LINK_M + 1) * n],
            p[b + LINK_I * n:b + (LINK_I + 1) * n], p[b + LINK_MA * n:b + (LINK_MA + 1) * n],
            p[b + LINK_D * n:b + (LINK_D + 1) * n])


@njit(**KERNEL)
def _link_fluid(vperp, vpar, w, h, lat, fric, ca_ma, strip, link_frame):
    """Velocity-dependent fluid loads on one link from its center's velocity across and along
    it and its rate w: (lateral force, axial force, moment), Jordan's model (eqs. 2.18-2.22)."""
    i0, i1 = _strip_drag(vperp, w, h)
    if strip:
        fperp = -lat * i0
    else:
        fperp = -lat * 2.0 * h * vperp * abs(vperp)
    if link_frame:
        # a_perp = d/dt (v . n) = a . n - w v_par: the known part moves to the right.
        fperp += ca_ma * w * vpar
    return fperp, -fric * vpar * math.sqrt(vperp * vperp + vpar * vpar), -lat * i1


@njit(**KERNEL)
def joint_frames(q, F):
    """Each link's orientation relative to the head from joint motion q (3, n-1).

    F (n, N_FRAME): Phi_i = phi_0 + ... + phi_{i-1}, its cos and sin, and its first two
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


# Head-frame geometry of one stage time (stage_geometry), a row per link: what the fast
# right-hand side reads first, then what link_state needs to rebuild every link's kinematics.
(_G_EX, _G_EY, _G_DN, _G_DE, _G_SN, _G_SE, _G_RN, _G_RE, _G_RATE, _G_H, _G_LAT, _G_FRIC,
 _G_CAMA, _G_RX, _G_RY, _G_DX, _G_DY, _G_SX, _G_SY, _G_B0X, _G_B0Y, _G_B1X, _G_B1Y, _G_PHI,
 _G_AL) = range(25)
N_GEOM = 25
# After the n link rows: a row with H^-1 (row by row), then a row with the velocity-independent
# part of b as a quadratic in omega, (b0, b1, b2) + omega (...) + omega^2 (...).
GEOM_EXTRA_ROWS = 2


@njit(**KERNEL)
def geometry_array(n):
    """An empty stage geometry for n links (stage_geometry's G)."""
    return np.empty((n + GEOM_EXTRA_ROWS, N_GEOM))


@njit(**KERNEL)
def stage_geometry(F, p, G):
    """G (geometry_array(n)): everything the head accelerations need that the joint
    frames F (n, N_FRAME) fix, computed once per stage time and read by every period (and
    every RK4 stage) that passes it.

    In the head frame only the head's own velocity (U, V, omega) is not fixed by the joint
    motion: link i's center is at r_i, its velocity is affine, (U, V) + omega D_i + S_i, its
    acceleration (ax, ay) + theta_dd D_i + B_i with centripetal part B_i = B0_i + omega B1_i
    - omega^2 r_i, and H, the mass matrix with added mass, does not depend on velocity at all.
    The velocity-independent part of b is summed here, so the right-hand side is the fluid
    loads alone.
    """
    n = F.shape[0]
    length, mass, inertia, added, diameter = link_arrays(p, n)
    h00 = h01 = h11 = h02 = h12 = h20 = h21 = h22 = 0.0
    bm = G[n + 1]
    bm[:] = 0.0
    for i in range(n):
        g = G[i]
        h = 0.5 * length[i]
        lat = 0.5 * p[P_CD] * p[P_RHO] * diameter[i]              # lateral drag / v^2 per length
        fric = 0.5 * p[P_RHO] * diameter[i] * length[i] * p[P_CF]  # axial friction / v^2, eq. 2.21
        ca_ma = p[P_CA] * added[i]
        ex, ey, rate, al = F[i, 1], F[i, 2], F[i, 3], F[i, 4]
        if i == 0:
            rx = ry = dx = dy = sx = sy = b0x = b0y = b1x = b1y = 0.0
        else:
            k = i - 1
            pex, pey, prate, pal = F[k, 1], F[k, 2], F[k, 3], F[k, 4]
            hk = 0.5 * length[k]
            # c_i = c_k - h_k e_k - h_i e_i; d/dt e = w n, n = (-ey, ex); d^2/dt^2 e =
            # theta_dd n - w^2 e, each link's w = omega + its rate.
            rx = G[k, _G_RX] - (hk * pex + h * ex)
            ry = G[k, _G_RY] - (hk * pey + h * ey)
            dx = G[k, _G_DX] + (hk * pey + h * ey)
            dy = G[k, _G_DY] - (hk * pex + h * ex)
            sx = G[k, _G_SX] + (hk * prate * pey + h * rate * ey)
            sy = G[k, _G_SY] - (hk * prate * pex + h * rate * ex)
            b0x = G[k, _G_B0X] + hk * (pal * pey + prate * prate * pex) + h * (al * ey + rate * rate * ex)
            b0y = G[k, _G_B0Y] - hk * (pal * pex - prate * prate * pey) - h * (al * ex - rate * rate * ey)
            b1x = G[k, _G_B1X] + 2.0 * (hk * prate * pex + h * rate * ex)
            b1y = G[k, _G_B1Y] + 2.0 * (hk * prate * pey + h * rate * ey)
        nx, ny = -ey, ex
        rn = rx * ny - ry * nx
        nd = nx * dx + ny * dy
        g[_G_EX], g[_G_EY], g[_G_RATE], g[_G_AL], g[_G_PHI] = ex, ey, rate, al, F[i, 0]
        g[_G_RX], g[_G_RY], g[_G_DX], g[_G_DY], g[_G_SX], g[_G_SY] = rx, ry, dx, dy, sx, sy
        g[_G_B0X], g[_G_B0Y], g[_G_B1X], g[_G_B1Y] = b0x, b0y, b1x, b1y
        g[_G_DN] = nd
        g[_G_DE] = ex * dx + ey * dy
        g[_G_SN] = nx * sx + ny * sy
        g[_G_SE] = ex * sx + ey * sy
        g[_G_RN] = rn
        g[_G_RE] = rx * ey - ry * ex
        g[_G_H], g[_G_LAT], g[_G_FRIC], g[_G_CAMA] = h, lat, fric, ca_ma
        m = mass[i]
        J = inertia[i] + p[P_CM] * added[i] * length[i] ** 2 / 12.0
        # K a = m a + C_A m_a (n . a) n, and r x (K a).
        h00 += m + ca_ma * nx * nx
        h01 += ca_ma * nx * ny
        h11 += m + ca_ma * ny * ny
        h02 += m * dx + ca_ma * nd * nx
        h12 += m * dy + ca_ma * nd * ny
        h20 += -m * ry + ca_ma * nx * rn
        h21 += m * rx + ca_ma * ny * rn
        h22 += J + m * (rx * dy - ry * dx) + ca_ma * nd * rn
        # -(m B + C_A m_a (n . B) n) and its moment, for B = B0, B1 and -r (omega's powers;
        # r x r = 0).
        nb = nx * b0x + ny * b0y
        bm[0] -= m * b0x + ca_ma * nb * nx
        bm[1] -= m * b0y + ca_ma * nb * ny
        bm[2] -= m * (rx * b0y - ry * b0x) + ca_ma * nb * rn + J * al
        nb = nx * b1x + ny * b1y
        bm[3] -= m * b1x + ca_ma * nb * nx
        bm[4] -= m * b1y + ca_ma * nb * ny
        bm[5] -= m * (rx * b1y - ry * b1x) + ca_ma * nb * rn
        nb = -(nx * rx + ny * ry)
        bm[6] += m * rx - ca_ma * nb * nx
        bm[7] += m * ry - ca_ma * nb * ny
        bm[8] -= ca_ma * nb * rn
    # H's rows are (h00, h01, h02), (h01, h11, h12), (h20, h21, h22); its inverse by cofactors,
    # the determinant from the first column's.
    c00 = h11 * h22 - h12 * h21
    c10 = h12 * h20 - h01 * h22
    c20 = h01 * h21 - h11 * h20
    det = h00 * c00 + h01 * c10 + h02 * c20
    hi = G[n]
    hi[0] = c00 / det
    hi[1] = (h02 * h21 - h01 * h22) / det
    hi[2] = (h01 * h12 - h02 * h11) / det
    hi[3] = c10 / det
    hi[4] = (h00 * h22 - h02 * h20) / det
    hi[5] = (h02 * h01 - h00 * h12) / det
    hi[6] = c20 / det
    hi[7] = (h01 * h20 - h00 * h21) / det
    hi[8] = (h00 * h11 - h01 * h01) / det


@njit(**KERNEL)
def stage_of(q, F, p, G):
    """The stage geometry G of joint motion q (3, n-1), through its joint frames F (scratch)."""
    joint_frames(q, F)
    stage_geometry(F, p, G)


@njit(**KERNEL)
def _head_frame(th, vx, vy):
    """cos, sin of the heading and the head's velocity (U, V) in its own frame."""
    c = math.cos(th)
    s = math.sin(th)
    return c, s, c * vx + s * vy, -s * vx + c * vy


@njit(**KERNEL)
def _link_velocity(g, U, V, om):
    """Link (row g of a stage geometry) velocity across and along it, and its rate."""
    ex, ey = g[_G_EX], g[_G_EY]
    return (ex * V - ey * U + om * g[_G_DN] + g[_G_SN], ex * U + ey * V + om * g[_G_DE] + g[_G_SE],
            om + g[_G_RATE])


@njit(**KERNEL)
def stage_accelerations(th, vx, vy, om, G, p):
    """Head accelerations (ax, ay, theta_dd), world frame, at heading th, velocity (vx, vy) and
    yaw rate om, for the stage geometry G: H^-1 b with b the fluid loads plus the quadratic in
    omega that stage_geometry summed. No allocation: the innermost call."""
    n = G.shape[0] - GEOM_EXTRA_ROWS
    link_frame = p[P_APERP] == 1.0
    strip = p[P_LAT] == 1.0
    c, s, U, V = _head_frame(th, vx, vy)
    bm = G[n + 1]
    b0 = bm[0] + om * (bm[3] + om * bm[6])
    b1 = bm[1] + om * (bm[4] + om * bm[7])
    b2 = bm[2] + om * (bm[5] + om * bm[8])
    for i in range(n):
        g = G[i]
        vperp, vpar, w = _link_velocity(g, U, V, om)
        fperp, fpar, td = _link_fluid(vperp, vpar, w, g[_G_H], g[_G_LAT], g[_G_FRIC],
                                      g[_G_CAMA], strip, link_frame)
        ex, ey = g[_G_EX], g[_G_EY]
        b0 += ex * fpar - ey * fperp
        b1 += ey * fpar + ex * fperp
        b2 += td + fperp * g[_G_RN] + fpar * g[_G_RE]
    hi = G[n]
    a0 = hi[0] * b0 + hi[1] * b1 + hi[2] * b2
    a1 = hi[3] * b0 + hi[4] * b1 + hi[5] * b2
    return c * a0 - s * a1, s * a0 + c * a1, hi[6] * b0 + hi[7] * b1 + hi[8] * b2


@njit(**KERNEL)
def head_accelerations(state, q, p, G):
    """Head accelerations (ax, ay, theta_dd) for head state (x, y, theta, vx, vy, omega) and
    joint motion q (3, n-1), once: G (geometry_array) receives the stage geometry (for
    link_state, or for more states at the same instant)."""
    stage_of(q, np.empty((q.shape[1] + 1, N_FRAME)), p, G)
    return stage_accelerations(state[2], state[3], state[4], state[5], G, p)


@njit(**KERNEL)
def link_state(state, G, p, W):
    """Fill W (n, N_WORK) with every link's kinematics, world frame (theta_dd's and the head
    acceleration's parts apart: a_i = a_head + theta_dd D_i + B_i), and velocity-dependent
    fluid loads, for the head state (x, y, theta, vx, vy, omega) and stage geometry G."""
    n = W.shape[0]
    link_frame = p[P_APERP] == 1.0
    strip = p[P_LAT] == 1.0
    th, om = state[2], state[5]
    c, s, U, V = _head_frame(th, state[3], state[4])
    for i in range(n):
        g = G[i]
        vperp, vpar, w = _link_velocity(g, U, V, om)
        fperp, fpar, W[i, _TD] = _link_fluid(vperp, vpar, w, g[_G_H], g[_G_LAT], g[_G_FRIC],
                                             g[_G_CAMA], strip, link_frame)
        ex, ey = g[_G_EX], g[_G_EY]
        fx, fy = ex * fpar - ey * fperp, ey * fpar + ex * fperp
        vx = U + om * g[_G_DX] + g[_G_SX]
        vy = V + om * g[_G_DY] + g[_G_SY]
        bx = g[_G_B0X] + om * g[_G_B1X] - om * om * g[_G_RX]
        by = g[_G_B0Y] + om * g[_G_B1Y] - om * om * g[_G_RY]
        W[i, _TH] = th + g[_G_PHI]
        W[i, _W] = w
        W[i, _AL0] = g[_G_AL]
        W[i, _EX], W[i, _EY] = c * ex - s * ey, s * ex + c * ey
        W[i, _RX], W[i, _RY] = c * g[_G_RX] - s * g[_G_RY], s * g[_G_RX] + c * g[_G_RY]
        W[i, _VX], W[i, _VY] = c * vx - s * vy, s * vx + c * vy
        W[i, _DX], W[i, _DY] = c * g[_G_DX] - s * g[_G_DY], s * g[_G_DX] + c * g[_G_DY]
        W[i, _BX], W[i, _BY] = c * bx - s * by, s * bx + c * by
        W[i, _FX], W[i, _FY] = c * fx - s * fy, s * fx + c * fy


@njit(**KERNEL)
def _abs_moments(u, w, h):
    """int_-h^h |v| x^k dx for k = 0, 1, 2 and v(x) = u + w x: the slopes of _strip_drag's
    integrals (d/du int v|v| = 2 int |v|, ...), split at the zero crossing as there."""
    h3 = h * h * h
    full0 = 2.0 * h * u
    full1 = 2.0 * h3 * w / 3.0
    full2 = 2.0 * h3 * u / 3.0
    if abs(u) >= abs(w) * h:
        sign = 1.0 if u >= 0.0 else -1.0
        return sign * full0, sign * full1, sign * full2
    a = u - w * h   # v(-h); on [-h, x0], x = (v - u) / w
    a2 = a * a / w
    left0 = -a2 / 2.0
    left1 = -a2 * (a / 3.0 - u / 2.0) / w
    left2 = -a2 * (a * a / 4.0 - 2.0 * u * a / 3.0 + u * u / 2.0) / (w * w)
    sign = 1.0 if w < 0.0 else -1.0
    return sign * (2.0 * left0 - full0), sign * (2.0 * left1 - full1), sign * (2.0 * left2 - full2)


@njit(**KERNEL)
def stage_jacobian(th, vx, vy, om, a, G, p, A):
    """A (3, 4) = d(ax, ay, theta_dd) / d(theta, vx, vy, omega), world frame, of
    stage_accelerations at that state (a its result).

    H does not depend on velocity, so in the head frame d a / d(U, V, omega) = H^-1 d b /
    d(U, V, omega), summed link by link: each link's loads are linear in the changes of its
    velocity across and along it and of its rate (the slopes of the drag strip integrals are
    the moments int |v| x^k dx, k = 0, 1, 2, exact, split at the zero crossing like the
    integrals themselves), and the centripetal part of b is a quadratic in omega. The
    heading's column follows from the isotropy of the fluid: turning the swimmer and its
    velocity by phi turns its acceleration by phi. No allocation.
    """
    n = G.shape[0] - GEOM_EXTRA_ROWS
    link_frame = p[P_APERP] == 1.0
    strip = p[P_LAT] == 1.0
    c, s, U, V = _head_frame(th, vx, vy)
    bm = G[n + 1]
    # d b / d(U, V, omega), head frame: row r, column d as b<r><d>
    b00 = b01 = b10 = b11 = b20 = b21 = 0.0
    b02 = bm[3] + 2.0 * om * bm[6]
    b12 = bm[4] + 2.0 * om * bm[7]
    b22 = bm[5] + 2.0 * om * bm[8]
    for i in range(n):
        g = G[i]
        ex, ey = g[_G_EX], g[_G_EY]
        nx, ny = -ey, ex
        h, lat, fric, ca_ma = g[_G_H], g[_G_LAT], g[_G_FRIC], g[_G_CAMA]
        vperp, vpar, wi = _link_velocity(g, U, V, om)
        speed = math.sqrt(vperp * vperp + vpar * vpar)
        j0, j1, j2 = _abs_moments(vperp, wi, h)
        # d fperp = f_p dperp + f_w dw + f_a dpar; d fpar = q_p dperp + q_a dpar; d td = t_p dperp
        # + t_w dw, for changes dperp, dpar, dw of the link's velocity across, along, and rate.
        if strip:
            f_p, f_w = -2.0 * lat * j0, -2.0 * lat * j1
        else:
            f_p, f_w = -4.0 * lat * h * abs(vperp), 0.0
        f_a = 0.0
        if link_frame:
            f_w += ca_ma * vpar
            f_a = ca_ma * wi
        q_p = q_a = 0.0
        if speed > 0.0:
            q_p = -fric * vpar * vperp / speed
            q_a = -fric * (speed + vpar * vpar / speed)
        t_p, t_w = -2.0 * lat * j1, -2.0 * lat * j2
        rn, re = g[_G_RN], g[_G_RE]
        # U moves (dperp, dpar, dw) by (nx, ex, 0), V by (ny, ey, 0), omega by (DN, DE, 1).
        dn, de = g[_G_DN], g[_G_DE]
        for d in range(3):
            if d == 0:
                dperp, dpar, dw = nx, ex, 0.0
            elif d == 1:
                dperp, dpar, dw = ny, ey, 0.0
            else:
                dperp, dpar, dw = dn, de, 1.0
            dfperp = f_p * dperp + f_w * dw + f_a * dpar
            dfpar = q_p * dperp + q_a * dpar
            d0 = dfperp * nx + dfpar * ex
            d1 = dfperp * ny + dfpar * ey
            d2 = t_p * dperp + t_w * dw + dfperp * rn + dfpar * re
            if d == 0:
                b00 += d0
                b10 += d1
                b20 += d2
            elif d == 1:
                b01 += d0
                b11 += d1
                b21 += d2
            else:
                b02 += d0
                b12 += d1
                b22 += d2
    hi = G[n]
    for r in range(3):
        # d a_head[r] / d(U, V, omega), then by (vx, vy): a = R(th) a_head(R(th)^T v, omega)
        au = hi[3 * r] * b00 + hi[3 * r + 1] * b10 + hi[3 * r + 2] * b20
        av = hi[3 * r] * b01 + hi[3 * r + 1] * b11 + hi[3 * r + 2] * b21
        A[r, 3] = hi[3 * r] * b02 + hi[3 * r + 1] * b12 + hi[3 * r + 2] * b22
        A[r, 1] = c * au - s * av
        A[r, 2] = s * au + c * av
    for d in range(1, 4):
        x, y = A[0, d], A[1, d]
        A[0, d] = c * x - s * y
        A[1, d] = s * x + c * y
    # d/dphi of u(theta + phi, R(phi) v, omega) = R(phi) u at phi = 0.
    for r in range(3):
        A[r, 0] = A[r, 1] * vy - A[r, 2] * vx
    A[0, 0] += -a[1]
    A[1, 0] += a[0]


@njit(**KERNEL)
def loads(state, q, p, W, u, torque, rec, row):
    """Joint torques (n-1,) [N m] and the energetics of one instant, for head accelerations u
    and W as link_state filled it.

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


@njit(**KERNEL)
def _stage_tangent(Ys, K, A, th, vx, vy, om, a, G, p):
    """The tangent of one RK4 stage: K = d k / d z for the stage state whose tangent is Ys
    (rows theta, vx, vy, omega; one column per direction), k = (omega, u) its slope."""
    stage_jacobian(th, vx, vy, om, a, G, p, A)
    for c in range(Ys.shape[1]):
        K[0, c] = Ys[3, c]
        for r in range(3):
            K[1 + r, c] = (A[r, 0] * Ys[0, c] + A[r, 1] * Ys[1, c] + A[r, 2] * Ys[2, c]
                           + A[r, 3] * Ys[3, c])


# The tangent argument of rk4_step when there is none: no directions.
NO_TANGENT = np.empty((4, 0))


@njit(**KERNEL)
def _tangent_update(Y, Ys, dY, K, weight, shift):
    """dY += weight K; Ys = Y + shift K (the next stage's tangent)."""
    for r in range(4):
        for c in range(Y.shape[1]):
            dY[r, c] += weight * K[r, c]
            Ys[r, c] = Y[r, c] + shift * K[r, c]


@njit(**KERNEL)
def rk4_step(state, dt, u0, G0, G_half, G_end, p, Y=NO_TANGENT):
    """Advance the head state (x, y, theta, vx, vy, omega) in place by one classical RK4 step.

    u0 are the head accelerations already solved at the step's start (reused as the first
    stage); G0, G_half and G_end the stage geometry (stage_geometry) at t, t + dt/2 and
    t + dt. Y (4, m), the derivative of (theta, vx, vy, omega) in m directions, is advanced
    too: by the exact derivative of this step (the variational equations, discretized as the
    step discretizes the motion), one stage_jacobian a stage.
    """
    tangent = Y.shape[1] > 0
    th, vx, vy, om = state[2], state[3], state[4], state[5]
    if tangent:
        A = np.empty((3, 4))
        Ys = np.empty_like(Y)
        K = np.empty_like(Y)
        dY = np.zeros_like(Y)
        _stage_tangent(Y, K, A, th, vx, vy, om, u0, G0, p)
        _tangent_update(Y, Ys, dY, K, 1.0, 0.5 * dt)
    h = 0.5 * dt
    th2, vx2, vy2, om2 = th + h * om, vx + h * u0[0], vy + h * u0[1], om + h * u0[2]
    a2 = stage_accelerations(th2, vx2, vy2, om2, G_half, p)
    if tangent:
        _stage_tangent(Ys, K, A, th2, vx2, vy2, om2, a2, G_half, p)
        _tangent_update(Y, Ys, dY, K, 2.0, 0.5 * dt)
    th3, vx3, vy3, om3 = th + h * om2, vx + h * a2[0], vy + h * a2[1], om + h * a2[2]
    a3 = stage_accelerations(th3, vx3, vy3, om3, G_half, p)
    if tangent:
        _stage_tangent(Ys, K, A, th3, vx3, vy3, om3, a3, G_half, p)
        _tangent_update(Y, Ys, dY, K, 2.0, dt)
    th4, vx4, vy4, om4 = th + dt * om3, vx + dt * a3[0], vy + dt * a3[1], om + dt * a3[2]
    a4 = stage_accelerations(th4, vx4, vy4, om4, G_end, p)
    if tangent:
        _stage_tangent(Ys, K, A, th4, vx4, vy4, om4, a4, G_end, p)
        _tangent_update(Y, Ys, dY, K, 1.0, 0.0)
        for r in range(4):
            for c in range(Y.shape[1]):
                Y[r, c] += dt / 6.0 * dY[r, c]
    w = dt / 6.0
    state[0] += w * (vx + 2.0 * vx2 + 2.0 * vx3 + vx4)
    state[1] += w * (vy + 2.0 * vy2 + 2.0 * vy3 + vy4)
    state[2] += w * (om + 2.0 * om2 + 2.0 * om3 + om4)
    state[3] += w * (u0[0] + 2.0 * a2[0] + 2.0 * a3[0] + a4[0])
    state[4] += w * (u0[1] + 2.0 * a2[1] + 2.0 * a3[1] + a4[1])
    state[5] += w * (u0[2] + 2.0 * a2[2] + 2.0 * a3[2] + a4[2])


@njit(**KERNEL)
def rk4_span(state, dt, Q, p):
    """Advance the head state in place by m = (len(Q) - 1) // 2 RK4 steps of dt, with the joint
    motion Q (2m+1, 3, n-1) at t, t + dt/2, t + dt, ... (each stage's geometry computed once).
    Returns the number of steps done: m, or fewer if the state became non-finite."""
    n = Q.shape[2] + 1
    F = np.empty((n, N_FRAME))
    G0, Gh, G1 = geometry_array(n), geometry_array(n), geometry_array(n)
    u0 = np.empty(3)
    stage_of(Q[0], F, p, G0)
    m = (Q.shape[0] - 1) // 2
    for k in range(m):
        u0[0], u0[1], u0[2] = stage_accelerations(state[2], state[3], state[4], state[5], G0, p)
        stage_of(Q[2 * k + 1], F, p, Gh)
        stage_of(Q[2 * k + 2], F, p, G1)
        rk4_step(state, dt, u0, G0, Gh, G1, p)
        for c in range(6):
            if not math.isfinite(state[c]):
                return k
        G0, G1 = G1, G0
    return m


@njit(**KERNEL)
def simulate_span(state, t0, dt, n_steps, amp, phase, offset, omega, t_ramp, p, rec, jpow):
    """Integrate a coefficient gait for n_steps from (state, t0), recording every node.

    rec (n_steps+1, N_REC) and jpow (n_steps+1, n-1) [W per joint] are filled;
    state is advanced in place.
    """
    nj = amp.size
    W = np.empty((nj + 1, N_WORK))
    q = np.empty((3, nj))
    F = np.empty((nj + 1, N_FRAME))
    G0, Gh, G1 = geometry_array(nj + 1), geometry_array(nj + 1), geometry_array(nj + 1)
    torque = np.empty(nj)
    sp = np.sin(phase)
    cp = np.cos(phase)
    _gait_joints(amp, sp, cp, offset, omega, t_ramp, t0, q)
    stage_of(q, F, p, G0)
    u = np.empty(3)
    for k in range(n_steps + 1):
        t = t0 + k * dt
        u[0], u[1], u[2] = stage_accelerations(state[2], state[3], state[4], state[5], G0, p)
        link_state(state, G0, p, W)
        loads(state, q, p, W, u, torque, rec, k)
        rec[k, R_T] = t
        for j in range(nj):
            jpow[k, j] = -torque[j] * q[1, j]
        if k == n_steps:
            break
        _gait_joints(amp, sp, cp, offset, omega, t_ramp, t + 0.5 * dt, q)
        stage_of(q, F, p, Gh)
        _gait_joints(amp, sp, cp, offset, omega, t_ramp, t + dt, q)
        stage_of(q, F, p, G1)
        rk4_step(state, dt, u, G0, Gh, G1, p)
        G0, G1 = G1, G0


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


@njit(**KERNEL)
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


@njit(**KERNEL)
def _mean_abs(values, steps):
    """(1/T) int_0^T |P| dt over one period from P at the steps + 1 nodes (the period's two
    ends coincide on a closed orbit: the nodes beyond them wrap around), by _abs_interval."""
    total = 0.0
    for k in range(steps):
        before = values[k - 1] if k > 0 else values[steps - 1]
        after = values[k + 2] if k + 2 <= steps else values[k + 2 - steps]
        total += _abs_interval(before, values[k], values[k + 1], after)
    return total / steps


@njit(**KERNEL)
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


@njit(**KERNEL)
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


@njit(parallel=True, **KERNEL)
def steady_batch(amp, phase, offset, omega, t_ramp, p, steps, tol, max_cycles):
    """Evaluate B coefficient gaits (rows of amp/phase/offset (B, n-1); omega, t_ramp (B,))
    from rest to steady state, in parallel across gaits. Returns (B, len(STEADY_COLUMNS))."""
    B = amp.shape[0]
    out = np.empty((B, len(STEADY_COLUMNS)))
    for b in prange(B):
        _steady_one(amp[b], phase[b], offset[b], omega[b], t_ramp[b], p, steps, tol, max_cycles,
                    out[b])
    return out


@njit(parallel=True, **KERNEL)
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
