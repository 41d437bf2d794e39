"""Flexible-shaft swing, 1 mode: GENERATED, DO NOT EDIT.

Written by golfswing.models.derivation.codegen from the sympy derivation in
golfswing.models.derivation.lagrangian; regenerate with `python -m golfswing.models.derivation`.
Q = [alpha, beta, q_1..q_m] (rad, rad, m); p is ordered as PARAMETER_NAMES.
"""

# ruff: noqa
import math

import numba
import numpy as np

N_MODES = 1
N_DOF = 3
PARAMETER_NAMES = (
    "J1",
    "a1",
    "m1l1",
    "m2",
    "J2",
    "a2",
    "mR",
    "JR",
    "LR",
    "g0",
    "c",
    "kappa",
    "m3",
    "s0",
    "s00",
    "S0",
    "P0",
    "t0",
    "r0",
    "d0",
    "M00",
    "K00",
    "A00",
    "B00",
    "C00",
)


@numba.njit(cache=True)
def eom(Q, dQ, p, M, f):
    """Mass matrix M and generalized forces f (no joint torques) into M, f."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    J1 = p[0]
    a1 = p[1]
    m1l1 = p[2]
    m2 = p[3]
    J2 = p[4]
    a2 = p[5]
    mR = p[6]
    JR = p[7]
    LR = p[8]
    g0 = p[9]
    c = p[10]
    kappa = p[11]
    m3 = p[12]
    s0 = p[13]
    s00 = p[14]
    S0 = p[15]
    P0 = p[16]
    t0 = p[17]
    r0 = p[18]
    d0 = p[19]
    M00 = p[20]
    K00 = p[21]
    A00 = p[22]
    B00 = p[23]
    C00 = p[24]
    x0 = a1**2
    x1 = a1*math.cos(beta)
    x2 = s0*x1
    x3 = a2*m2
    x4 = x1*x3
    x5 = S0*q0
    x6 = math.sin(beta)
    x7 = a1*x6
    x8 = x5*x7
    x9 = LR*mR
    x10 = x1*x9
    x11 = q0**2
    x12 = kappa*x11
    x13 = x1*x12
    x14 = A00*x13
    x15 = mR*t0
    x16 = q0*x7
    x17 = x15*x16
    x18 = C00*mR
    x19 = x13*x18
    x20 = B00*kappa
    x21 = t0**2
    x22 = mR*x21
    x23 = C00*x9
    x24 = J2 + JR + LR**2*mR + M00*x11 + (1/4)*a2**2*m2 + s00 - x11*x20 + x11*x22 - x12*x23
    x25 = S0*x1
    x26 = x1*x15
    x27 = A00*kappa
    x28 = kappa*x18
    x29 = JR*r0 + P0 + t0*x9
    x30 = 2*dq0
    x31 = M00*q0*x30
    x32 = dalpha*x31
    x33 = dbeta*x31
    x34 = q0*x20
    x35 = x30*x34
    x36 = alpha + beta
    x37 = math.cos(x36)
    x38 = g0*x37
    x39 = s0*x38
    x40 = math.sin(x36)
    x41 = g0*x40
    x42 = dbeta**2
    x43 = s0*x7
    x44 = x30*x7
    x45 = S0*x44
    x46 = dalpha*dbeta
    x47 = 2*x46
    x48 = x46*x7
    x49 = x38*x9
    x50 = (1/2)*x38
    x51 = x3*x50
    x52 = dq0**2*x7
    x53 = x42*x7
    x54 = q0*x25
    x55 = q0*x22*x30
    x56 = dalpha*x55
    x57 = dbeta*x55
    x58 = x15*x44
    x59 = kappa*x23
    x60 = q0*x59
    x61 = dalpha*x30
    x62 = dbeta*x30
    x63 = (1/2)*x3
    x64 = q0*x26
    x65 = q0*x1
    x66 = x27*x65
    x67 = x41*x7
    x68 = x1*x38
    x69 = x28*x65
    x70 = x12*x50
    x71 = A00*x12
    x72 = x12*x18
    x73 = dalpha**2
    x74 = x7*x73
    x75 = q0*x73
    x76 = x1*x75
    M[0, 0] = J1 + m2*x0 + m3*x0 + mR*x0 + 2*x10 - x14 - 2*x17 - x19 + 2*x2 + x24 + x4 - 2*x8
    M[0, 1] = x10 - 1/2*x14 - x17 - 1/2*x19 + x2 + x24 + (1/2)*x4 - x8
    M[0, 2] = -x16*x27 - x16*x28 + x25 + x26 + x29
    M[1, 1] = x24
    M[1, 2] = x29
    M[2, 2] = JR*r0**2 + M00 + x22
    f[0] = A00*x70 + dalpha*x35 + dalpha*x45 + dalpha*x58 + dbeta*x35 + dbeta*x45 + dbeta*x58 - g0*m1l1*math.cos(alpha) - m2*x67 - m2*x68 - m3*x67 - m3*x68 - mR*x67 - mR*x68 + q0*x15*x41 + x18*x70 + x27*x52 + x28*x52 + x3*x48 - x32 - x33 - x39 + x41*x5 + x42*x43 + x42*x54 + x42*x64 + x43*x47 + x47*x54 + x47*x64 + x47*x7*x9 - x48*x71 - x48*x72 - x49 - x51 + x53*x63 - 1/2*x53*x71 - 1/2*x53*x72 + x53*x9 - x56 - x57 + x60*x61 + x60*x62 + x61*x66 + x61*x69 + x62*x66 + x62*x69
    f[1] = (1/2)*A00*a1*kappa*x11*x6*x73 + (1/2)*A00*g0*kappa*x11*x37 + 2*B00*dalpha*dq0*kappa*q0 + 2*B00*dbeta*dq0*kappa*q0 + 2*C00*LR*dalpha*dq0*kappa*mR*q0 + 2*C00*LR*dbeta*dq0*kappa*mR*q0 + (1/2)*C00*a1*kappa*mR*x11*x6*x73 + (1/2)*C00*g0*kappa*mR*x11*x37 + S0*g0*q0*x40 - c*dbeta + g0*mR*q0*t0*x40 - x32 - x33 - x39 - x43*x73 - x49 - x51 - x54*x73 - x56 - x57 - x63*x74 - x64*x73 - x74*x9
    f[2] = A00*g0*kappa*q0*x40 + C00*g0*kappa*mR*q0*x40 - K00*q0 + 2*M00*dalpha*dbeta*q0 + M00*q0*x42 + M00*q0*x73 - S0*x38 - S0*x74 - d0*dq0 + 2*dalpha*dbeta*mR*q0*x21 + mR*q0*x21*x42 + mR*q0*x21*x73 - x15*x38 - x15*x74 - x27*x76 - x28*x76 - x34*x42 - x34*x47 - x34*x73 - x42*x60 - x47*x60 - x59*x75
    M[1, 0] = M[0, 1]
    M[2, 0] = M[0, 2]
    M[2, 1] = M[1, 2]


@numba.njit(cache=True)
def energies(Q, dQ, p, out):
    """out = [T_arm, T_grip, T_shaft, T_head, U_gravity, U_strain] (J)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    J1 = p[0]
    a1 = p[1]
    m1l1 = p[2]
    m2 = p[3]
    J2 = p[4]
    a2 = p[5]
    mR = p[6]
    JR = p[7]
    LR = p[8]
    g0 = p[9]
    kappa = p[11]
    m3 = p[12]
    s0 = p[13]
    s00 = p[14]
    S0 = p[15]
    P0 = p[16]
    t0 = p[17]
    r0 = p[18]
    M00 = p[20]
    K00 = p[21]
    A00 = p[22]
    B00 = p[23]
    C00 = p[24]
    x0 = dalpha**2
    x1 = (1/2)*x0
    x2 = dalpha*dbeta
    x3 = dbeta**2
    x4 = (1/2)*x3
    x5 = a2**2*m2
    x6 = a1**2*x1
    x7 = (1/8)*x5
    x8 = (1/2)*a2
    x9 = a1*math.cos(beta)
    x10 = m2*x9
    x11 = P0*dq0
    x12 = (1/2)*dq0**2
    x13 = q0**2
    x14 = M00*x13
    x15 = dalpha*dq0
    x16 = x15*x9
    x17 = s0*x9
    x18 = B00*kappa
    x19 = x13*x18
    x20 = S0*q0
    x21 = a1*math.sin(beta)
    x22 = x20*x21
    x23 = x1*x13
    x24 = A00*kappa
    x25 = q0*x15
    x26 = x24*x9
    x27 = (1/2)*x13
    x28 = x2*x27
    x29 = JR*r0
    x30 = dbeta*dq0
    x31 = LR*mR
    x32 = t0*x31
    x33 = LR**2*mR
    x34 = x31*x9
    x35 = mR*t0**2
    x36 = x13*x35
    x37 = q0*t0
    x38 = mR*x21
    x39 = x37*x38
    x40 = C00*kappa
    x41 = x31*x40
    x42 = x13*x41
    x43 = mR*x40
    x44 = x43*x9
    x45 = alpha + beta
    x46 = g0*math.sin(x45)
    x47 = g0*math.cos(x45)
    x48 = m2*x46
    x49 = mR*x47
    x50 = x46*x9
    x51 = x21*x47
    x52 = x27*x46
    out[0] = J1*x1
    out[1] = J2*x1 + J2*x2 + J2*x4 + a2*x1*x10 + m2*x6 + x0*x7 + x10*x2*x8 + (1/4)*x2*x5 + x3*x7
    out[2] = M00*x12 + S0*x16 + dalpha*x11 + dbeta*x11 + m3*x6 + s00*x1 + s00*x2 + s00*x4 + x0*x17 - x0*x22 + x1*x14 + x14*x2 + x14*x4 + x17*x2 - x18*x23 - x19*x2 - x19*x4 - x2*x22 - x21*x24*x25 - x23*x26 - x26*x28
    out[3] = JR*r0**2*x12 + JR*x1 + JR*x2 + JR*x4 + mR*t0*x16 + mR*x6 + x0*x34 - x0*x39 + x1*x33 + x12*x35 + x15*x29 + x15*x32 + x2*x33 + x2*x34 + x2*x36 - x2*x39 - x2*x42 + x23*x35 - x23*x41 - x23*x44 - x25*x38*x40 - x28*x44 + x29*x30 + x30*x32 + x33*x4 + x36*x4 - x4*x42
    out[4] = g0*m1l1*math.sin(alpha) - m2*x51 + m3*x50 - m3*x51 + mR*x50 + s0*x46 + x20*x47 - x21*x49 - x24*x52 + x31*x46 + x37*x49 - x43*x52 + x48*x8 + x48*x9
    out[5] = K00*x27


@numba.njit(cache=True)
def dissipation_power(dQ, p):
    """2 x Rayleigh's function: c beta'^2 + sum d_i q_i'^2 (W)."""
    dbeta = dQ[1]
    dq0 = dQ[2]
    c = p[10]
    d0 = p[19]
    power = c*dbeta**2 + d0*dq0**2
    return power


@numba.njit(cache=True)
def head(Q, dQ, ddQ, p, out):
    """out = [X, Y, VX, VY, AX, AY] of the head centre (eqs 3-33, 3-34, 3-36; m, m/s, m/s^2)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    ddalpha = ddQ[0]
    ddbeta = ddQ[1]
    ddq0 = ddQ[2]
    a1 = p[1]
    LR = p[8]
    t0 = p[17]
    x0 = alpha + beta
    x1 = math.cos(x0)
    x2 = LR*x1
    x3 = math.sin(x0)
    x4 = math.sin(beta)
    x5 = a1*x4
    x6 = x3*x5
    x7 = math.cos(beta)
    x8 = a1*x7
    x9 = x1*x8
    x10 = q0*t0
    x11 = x10*x3
    x12 = LR*x3
    x13 = x1*x10
    x14 = x3*x8
    x15 = dalpha*x12
    x16 = dq0*t0
    x17 = x16*x3
    x18 = dalpha*x13
    x19 = dalpha*x2
    x20 = x1*x16
    x21 = dalpha**2
    x22 = dbeta**2
    x23 = 2*dbeta
    x24 = 2*dalpha
    out[0] = -x11 + x2 + x6 + x9
    out[1] = -x1*x5 + x12 + x13 + x14
    out[2] = a1*dalpha*x1*x4 - dalpha*x14 - dbeta*x12 - dbeta*x13 - x15 - x17 - x18
    out[3] = -dalpha*x11 + dalpha*x6 + dalpha*x9 - dbeta*x11 + dbeta*x2 + x19 + x20
    out[4] = a1*ddalpha*x1*x4 + 2*dalpha*dbeta*q0*t0*x3 - ddalpha*x12 - ddalpha*x13 - ddalpha*x14 - ddbeta*x12 - ddbeta*x13 - ddq0*t0*x3 + q0*t0*x21*x3 + q0*t0*x22*x3 - x19*x23 - x2*x21 - x2*x22 - x20*x23 - x20*x24 - x21*x6 - x21*x9
    out[5] = LR*ddalpha*x1 + LR*ddbeta*x1 + a1*ddalpha*x1*x7 + a1*ddalpha*x3*x4 + a1*x1*x21*x4 - ddalpha*x11 - ddbeta*x11 + ddq0*t0*x1 - x12*x21 - x12*x22 - x13*x21 - x13*x22 - x14*x21 - x15*x23 - x17*x23 - x17*x24 - x18*x23


@numba.njit(cache=True)
def wrist_force(Q, dQ, ddQ, p, out):
    """out = force of the arm on the club at the wrist, X and Y (N)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    ddalpha = ddQ[0]
    ddbeta = ddQ[1]
    ddq0 = ddQ[2]
    a1 = p[1]
    m2 = p[3]
    a2 = p[5]
    mR = p[6]
    LR = p[8]
    g0 = p[9]
    kappa = p[11]
    m3 = p[12]
    s0 = p[13]
    S0 = p[15]
    t0 = p[17]
    A00 = p[22]
    C00 = p[24]
    x0 = alpha + beta
    x1 = math.sin(x0)
    x2 = s0*x1
    x3 = LR*mR
    x4 = ddalpha*x1
    x5 = math.cos(x0)
    x6 = S0*q0
    x7 = x5*x6
    x8 = mR*t0
    x9 = ddq0*x1
    x10 = dalpha**2
    x11 = s0*x5
    x12 = dbeta**2
    x13 = S0*dq0
    x14 = 2*dalpha
    x15 = x14*x5
    x16 = dbeta*x5
    x17 = 2*x13
    x18 = m2*x4
    x19 = (1/2)*a2
    x20 = ddbeta*x1
    x21 = m2*x19
    x22 = dbeta*x14
    x23 = ddq0*x5
    x24 = A00*kappa
    x25 = q0*x24
    x26 = a2*m2
    x27 = q0*x8
    x28 = x27*x5
    x29 = dq0**2
    x30 = x24*x29
    x31 = x3*x5
    x32 = math.cos(beta)
    x33 = a1*x32
    x34 = x33*x4
    x35 = dq0*x8
    x36 = 2*x35
    x37 = C00*kappa*mR
    x38 = q0*x37
    x39 = x21*x5
    x40 = x29*x37
    x41 = math.sin(beta)
    x42 = q0**2
    x43 = a1*x41
    x44 = x1*x10
    x45 = m2*x44
    x46 = a1*x5
    x47 = x10*x32
    x48 = x43*x44
    x49 = x46*x47
    x50 = x1*x14
    x51 = dbeta*x1
    x52 = x1*x12
    x53 = dq0*x25
    x54 = (1/2)*x24*x42*x5
    x55 = x33*x44
    x56 = dq0*x38
    x57 = (1/2)*x37*x42*x5
    out[0] = A00*dalpha*dbeta*kappa*x42*x5 + 2*A00*dalpha*dq0*kappa*q0*x1 + 2*A00*dbeta*dq0*kappa*q0*x1 + (1/2)*A00*ddalpha*kappa*x1*x42 + (1/2)*A00*ddbeta*kappa*x1*x42 + (1/2)*A00*kappa*x10*x42*x5 + (1/2)*A00*kappa*x12*x42*x5 + C00*dalpha*dbeta*kappa*mR*x42*x5 + 2*C00*dalpha*dq0*kappa*mR*q0*x1 + 2*C00*dbeta*dq0*kappa*mR*q0*x1 + (1/2)*C00*ddalpha*kappa*mR*x1*x42 + (1/2)*C00*ddbeta*kappa*mR*x1*x42 + (1/2)*C00*kappa*mR*x10*x42*x5 + (1/2)*C00*kappa*mR*x12*x42*x5 + 2*S0*dalpha*dbeta*q0*x1 - S0*ddq0*x1 + S0*q0*x1*x10 + S0*q0*x1*x12 + a1*ddalpha*m2*x41*x5 + a1*ddalpha*m3*x41*x5 + a1*ddalpha*mR*x41*x5 + 2*dalpha*dbeta*mR*q0*t0*x1 - dalpha*x16*x26 - ddalpha*x2 - ddalpha*x28 - ddalpha*x7 - ddbeta*x1*x3 - ddbeta*x2 - ddbeta*x28 - ddbeta*x7 - m2*x46*x47 - m3*x34 - m3*x48 - m3*x49 + mR*q0*t0*x1*x10 + mR*q0*t0*x1*x12 - mR*x34 - mR*x48 - mR*x49 - x10*x11 - x10*x31 - x10*x39 - x11*x12 - x11*x22 - x12*x31 - x12*x39 - x13*x15 - x15*x35 - x16*x17 - x16*x36 - x18*x19 - x18*x33 - x20*x21 - x22*x31 - x23*x25 - x23*x38 - x3*x4 - x30*x5 - x40*x5 - x43*x45 - x8*x9
    out[1] = A00*dalpha*dbeta*kappa*x1*x42 + (1/2)*A00*kappa*x1*x10*x42 + (1/2)*A00*kappa*x1*x12*x42 + C00*dalpha*dbeta*kappa*mR*x1*x42 + (1/2)*C00*kappa*mR*x1*x10*x42 + (1/2)*C00*kappa*mR*x1*x12*x42 + LR*ddalpha*mR*x5 + LR*ddbeta*mR*x5 + S0*ddq0*x5 + a1*ddalpha*m2*x1*x41 + a1*ddalpha*m2*x32*x5 + a1*ddalpha*m3*x1*x41 + a1*ddalpha*m3*x32*x5 + a1*ddalpha*mR*x1*x41 + a1*ddalpha*mR*x32*x5 + a1*m2*x10*x41*x5 + a1*m3*x10*x41*x5 + a1*mR*x10*x41*x5 + (1/2)*a2*ddalpha*m2*x5 + (1/2)*a2*ddbeta*m2*x5 - dalpha*x26*x51 - dbeta*x15*x27 + ddalpha*s0*x5 - ddalpha*x54 - ddalpha*x57 + ddbeta*s0*x5 - ddbeta*x54 - ddbeta*x57 + ddq0*mR*t0*x5 + g0*m2 + g0*m3 + g0*mR - m3*x55 - mR*x55 - x1*x22*x3 - x1*x30 - x1*x40 - x10*x2 - x10*x28 - x10*x7 - x12*x2 - x12*x28 - x12*x7 - x13*x50 - x15*x53 - x15*x56 - 2*x16*x53 - 2*x16*x56 - x17*x51 - x2*x22 - x20*x27 - x20*x6 - x21*x44 - x21*x52 - x22*x7 - x25*x9 - x27*x4 - x3*x44 - x3*x52 - x33*x45 - x35*x50 - x36*x51 - x38*x9 - x4*x6


@numba.njit(cache=True)
def accelerations(Q, dQ, p, tau_shoulder, tau_wrist, locked, ddQ):
    """Solve M ddQ = f + tau into ddQ; return the wrist torque (the holding torque if locked)."""
    n = N_DOF
    M = np.empty((n, n))
    f = np.empty(n)
    eom(Q, dQ, p, M, f)
    f[0] += tau_shoulder
    if not locked:
        f[1] += tau_wrist
    # Cholesky on the free coordinates (all, or all but the wrist when locked)
    idx = np.empty(n, dtype=np.int64)
    m = 0
    for i in range(n):
        if not (locked and i == 1):
            idx[m] = i
            m += 1
    L = np.zeros((m, m))
    for i in range(m):
        for j in range(i + 1):
            s = M[idx[i], idx[j]]
            for k in range(j):
                s -= L[i, k] * L[j, k]
            if i == j:
                L[i, i] = np.sqrt(s)
            else:
                L[i, j] = s / L[j, j]
    z = np.empty(m)
    for i in range(m):
        s = f[idx[i]]
        for k in range(i):
            s -= L[i, k] * z[k]
        z[i] = s / L[i, i]
    for i in range(m - 1, -1, -1):
        s = z[i]
        for k in range(i + 1, m):
            s -= L[k, i] * z[k]
        z[i] = s / L[i, i]
    for i in range(n):
        ddQ[i] = 0.0
    for i in range(m):
        ddQ[idx[i]] = z[i]
    if not locked:
        return tau_wrist
    holding = -f[1]
    for j in range(n):
        holding += M[1, j] * ddQ[j]
    return holding


@numba.njit(cache=True)
def state_derivative(y, p, tau_shoulder, tau_wrist, locked, dy):
    """dy/dt of y = [Q, dQ, W_shoulder, W_wrist, E_dissipated]; returns the wrist torque."""
    n = N_DOF
    Q = y[:n]
    dQ = y[n : 2 * n]
    ddQ = np.empty(n)
    tau2 = accelerations(Q, dQ, p, tau_shoulder, tau_wrist, locked, ddQ)
    for i in range(n):
        dy[i] = dQ[i]
        dy[n + i] = ddQ[i]
    dy[2 * n] = tau_shoulder * dQ[0]
    dy[2 * n + 1] = tau2 * dQ[1]
    dy[2 * n + 2] = dissipation_power(dQ, p)
    return tau2


@numba.njit(cache=True)
def state_derivative_new(y, p, tau_shoulder, tau_wrist, locked):
    """As state_derivative, returning a new array (one call per right-hand side)."""
    dy = np.empty_like(y)
    state_derivative(y, p, float(tau_shoulder), float(tau_wrist), bool(locked), dy)
    return dy
