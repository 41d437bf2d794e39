"""Flexible-shaft swing, 1 mode, full kinetic energy, numba functions: GENERATED, DO NOT EDIT.

Written by golfswing.models.derivation.codegen from the sympy derivation in golfswing.models.derivation.flexible;
regenerate with `python -m golfswing.models.derivation`.
Q = [alpha, beta, q_1..q_m] (rad, rad, m); the head is the centre of eqs 3-33, 3-34, 3-36;
points are the shoulder, wrist, the shaft's clamp at the grip's end and the head centre.
p is ordered as PARAMETER_NAMES, u as ACTUATOR_NAMES.
"""

# ruff: noqa
import math

import numba
import numpy as np

NAME = 'flexible_full_m1'
N_DOF = 3
N_ACTUATORS = 2
COORDINATE_NAMES = ('alpha', 'beta', 'q0')
COORDINATE_UNITS = ('rad', 'rad', 'm')
COORDINATE_LABELS = ('arm', 'wrist', 'q1')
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
    "D0000",
    "E000",
)
ACTUATOR_NAMES = ('shoulder', 'wrist')
# B: the generalized force of actuator k on coordinate i is ACTUATION[i][k] times its torque
ACTUATION = ((1.0, 0.0), (0.0, 1.0), (0.0, 0.0))
HOLDABLE = (0, 1)
BODY_NAMES = ('arm', 'grip', 'shaft', 'head')
CLUB_BODIES = ('grip', 'shaft', 'head')
N_POINTS = 4
EXTRA_NAMES = ('tip_deflection_m', 'tip_foreshortening_m')
HAS_WRIST_FORCE = True


@numba.njit(cache=True)
def eom(Q, dQ, p, M, f):
    """Mass matrix M(Q) and generalized forces f(Q, dQ) without the actuators, into M and f."""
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
    D0000 = p[25]
    E000 = p[26]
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
    x14 = mR*t0
    x15 = q0*x14
    x16 = x15*x7
    x17 = C00*mR
    x18 = t0**2
    x19 = mR*x18
    x20 = kappa**2
    x21 = D0000*x20
    x22 = (1/4)*q0**4
    x23 = C00*x9
    x24 = C00**2
    x25 = mR*x20*x24
    x26 = -B00*x12 + J2 + JR + LR**2*mR + M00*x11 + (1/4)*a2**2*m2 + s00 + x11*x19 - x12*x23 + x21*x22 + x22*x25
    x27 = (1/2)*x12
    x28 = A00*x27
    x29 = x17*x27
    x30 = S0*x1
    x31 = x1*x14
    x32 = kappa*q0
    x33 = A00*x7
    x34 = x17*x7
    x35 = C00*x14
    x36 = E000*x27 + JR*r0 + P0 + t0*x9 + x27*x35
    x37 = dalpha*dq0
    x38 = 2*M00*q0
    x39 = x37*x38
    x40 = dbeta*dq0
    x41 = x38*x40
    x42 = B00*x32
    x43 = 2*x42
    x44 = alpha + beta
    x45 = math.cos(x44)
    x46 = g0*x45
    x47 = s0*x46
    x48 = dq0**2
    x49 = x32*x48
    x50 = E000*x49
    x51 = math.sin(x44)
    x52 = g0*x51
    x53 = dbeta**2
    x54 = s0*x7
    x55 = 2*x7
    x56 = S0*x55
    x57 = dalpha*dbeta
    x58 = 2*x57
    x59 = x46*x9
    x60 = (1/2)*x3
    x61 = x46*x60
    x62 = kappa*x48
    x63 = x53*x7
    x64 = q0*x30
    x65 = 2*q0*x19
    x66 = x37*x65
    x67 = x40*x65
    x68 = x14*x55
    x69 = x23*x32
    x70 = 2*x37
    x71 = 2*x40
    x72 = x35*x49
    x73 = q0*x31
    x74 = x1*x32
    x75 = A00*x74
    x76 = q0**3
    x77 = x21*x76
    x78 = x37*x77
    x79 = x40*x77
    x80 = x52*x7
    x81 = x1*x46
    x82 = x17*x74
    x83 = x12*x57
    x84 = x25*x76
    x85 = x37*x84
    x86 = x40*x84
    x87 = dalpha**2
    x88 = x7*x87
    x89 = q0*x48
    x90 = x32*x87
    x91 = x1*x90
    M[0, 0] = -A00*x13 + J1 + m2*x0 + m3*x0 + mR*x0 + 2*x10 - x13*x17 - 2*x16 + 2*x2 + x26 + x4 - 2*x8
    M[0, 1] = -x1*x28 - x1*x29 + x10 - x16 + x2 + x26 + (1/2)*x4 - x8
    M[0, 2] = x30 + x31 - x32*x33 - x32*x34 + x36
    M[1, 1] = x26
    M[1, 2] = x36
    M[2, 2] = JR*r0**2 + M00 + x11*x21 + x11*x25 + x19
    f[0] = -g0*m1l1*math.cos(alpha) - m2*x80 - m2*x81 - m3*x80 - m3*x81 - mR*x80 - mR*x81 + x15*x52 - x27*x33*x53 + x28*x46 + x29*x46 - x29*x63 + x3*x57*x7 + x33*x62 - x33*x83 + x34*x62 - x34*x83 + x37*x43 + x37*x56 + x37*x68 - x39 + x40*x43 + x40*x56 + x40*x68 - x41 - x47 + x5*x52 - x50 + x53*x54 + x53*x64 + x53*x73 + x54*x58 + x55*x57*x9 + x58*x64 + x58*x73 - x59 + x60*x63 - x61 + x63*x9 - x66 - x67 + x69*x70 + x69*x71 + x70*x75 + x70*x82 + x71*x75 + x71*x82 - x72 - x78 - x79 - x85 - x86
    f[1] = (1/2)*A00*a1*kappa*x11*x6*x87 + (1/2)*A00*g0*kappa*x11*x45 + 2*B00*dalpha*dq0*kappa*q0 + 2*B00*dbeta*dq0*kappa*q0 + 2*C00*LR*dalpha*dq0*kappa*mR*q0 + 2*C00*LR*dbeta*dq0*kappa*mR*q0 + (1/2)*C00*a1*kappa*mR*x11*x6*x87 + (1/2)*C00*g0*kappa*mR*x11*x45 + S0*g0*q0*x51 - c*dbeta + g0*mR*q0*t0*x51 - x39 - x41 - x47 - x50 - x54*x87 - x59 - x60*x88 - x61 - x64*x87 - x66 - x67 - x72 - x73*x87 - x78 - x79 - x85 - x86 - x88*x9
    f[2] = A00*g0*kappa*q0*x51 - A00*x91 + C00*g0*kappa*mR*q0*x51 + D0000*dalpha*dbeta*x20*x76 + (1/2)*D0000*x20*x53*x76 + (1/2)*D0000*x20*x76*x87 - K00*q0 + 2*M00*dalpha*dbeta*q0 + M00*q0*x53 + M00*q0*x87 - S0*x46 - S0*x88 - d0*dq0 + 2*dalpha*dbeta*mR*q0*x18 + dalpha*dbeta*mR*x20*x24*x76 + mR*q0*x18*x53 + mR*q0*x18*x87 + (1/2)*mR*x20*x24*x53*x76 + (1/2)*mR*x20*x24*x76*x87 - x14*x46 - x14*x88 - x17*x91 - x21*x89 - x23*x90 - x25*x89 - x42*x53 - x42*x87 - x43*x57 - x53*x69 - x58*x69
    M[1, 0] = M[0, 1]
    M[2, 0] = M[0, 2]
    M[2, 1] = M[1, 2]


@numba.njit(cache=True, inline="always")
def solve(Q, dQ, p, u, held, extra):
    """(ddQ, hold) as tuples: M ddQ = f + B u + extra with ddQ[i] = 0 where held[i], and
    hold[i] = (M ddQ - f - B u - extra)[i], the torque that holds coordinate i (0 where free).
    u, held and extra are sequences (arrays or tuples) of N_ACTUATORS, N_DOF and N_DOF entries."""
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
    D0000 = p[25]
    E000 = p[26]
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
    x14 = mR*t0
    x15 = q0*x14
    x16 = x15*x7
    x17 = C00*mR
    x18 = t0**2
    x19 = mR*x18
    x20 = kappa**2
    x21 = D0000*x20
    x22 = (1/4)*q0**4
    x23 = C00*x9
    x24 = C00**2
    x25 = mR*x20*x24
    x26 = -B00*x12 + J2 + JR + LR**2*mR + M00*x11 + (1/4)*a2**2*m2 + s00 + x11*x19 - x12*x23 + x21*x22 + x22*x25
    x27 = (1/2)*x12
    x28 = A00*x27
    x29 = x17*x27
    x30 = S0*x1
    x31 = x1*x14
    x32 = kappa*q0
    x33 = A00*x7
    x34 = x17*x7
    x35 = C00*x14
    x36 = E000*x27 + JR*r0 + P0 + t0*x9 + x27*x35
    x37 = dalpha*dq0
    x38 = 2*M00*q0
    x39 = x37*x38
    x40 = dbeta*dq0
    x41 = x38*x40
    x42 = B00*x32
    x43 = 2*x42
    x44 = alpha + beta
    x45 = math.cos(x44)
    x46 = g0*x45
    x47 = s0*x46
    x48 = dq0**2
    x49 = x32*x48
    x50 = E000*x49
    x51 = math.sin(x44)
    x52 = g0*x51
    x53 = dbeta**2
    x54 = s0*x7
    x55 = 2*x7
    x56 = S0*x55
    x57 = dalpha*dbeta
    x58 = 2*x57
    x59 = x46*x9
    x60 = (1/2)*x3
    x61 = x46*x60
    x62 = kappa*x48
    x63 = x53*x7
    x64 = q0*x30
    x65 = 2*q0*x19
    x66 = x37*x65
    x67 = x40*x65
    x68 = x14*x55
    x69 = x23*x32
    x70 = 2*x37
    x71 = 2*x40
    x72 = x35*x49
    x73 = q0*x31
    x74 = x1*x32
    x75 = A00*x74
    x76 = q0**3
    x77 = x21*x76
    x78 = x37*x77
    x79 = x40*x77
    x80 = x52*x7
    x81 = x1*x46
    x82 = x17*x74
    x83 = x12*x57
    x84 = x25*x76
    x85 = x37*x84
    x86 = x40*x84
    x87 = dalpha**2
    x88 = x7*x87
    x89 = q0*x48
    x90 = x32*x87
    x91 = x1*x90
    _m0_0 = -A00*x13 + J1 + m2*x0 + m3*x0 + mR*x0 + 2*x10 - x13*x17 - 2*x16 + 2*x2 + x26 + x4 - 2*x8
    _m1_0 = -x1*x28 - x1*x29 + x10 - x16 + x2 + x26 + (1/2)*x4 - x8
    _m1_1 = x26
    _m2_0 = x30 + x31 - x32*x33 - x32*x34 + x36
    _m2_1 = x36
    _m2_2 = JR*r0**2 + M00 + x11*x21 + x11*x25 + x19
    _f0 = -g0*m1l1*math.cos(alpha) - m2*x80 - m2*x81 - m3*x80 - m3*x81 - mR*x80 - mR*x81 + x15*x52 - x27*x33*x53 + x28*x46 + x29*x46 - x29*x63 + x3*x57*x7 + x33*x62 - x33*x83 + x34*x62 - x34*x83 + x37*x43 + x37*x56 + x37*x68 - x39 + x40*x43 + x40*x56 + x40*x68 - x41 - x47 + x5*x52 - x50 + x53*x54 + x53*x64 + x53*x73 + x54*x58 + x55*x57*x9 + x58*x64 + x58*x73 - x59 + x60*x63 - x61 + x63*x9 - x66 - x67 + x69*x70 + x69*x71 + x70*x75 + x70*x82 + x71*x75 + x71*x82 - x72 - x78 - x79 - x85 - x86
    _f1 = (1/2)*A00*a1*kappa*x11*x6*x87 + (1/2)*A00*g0*kappa*x11*x45 + 2*B00*dalpha*dq0*kappa*q0 + 2*B00*dbeta*dq0*kappa*q0 + 2*C00*LR*dalpha*dq0*kappa*mR*q0 + 2*C00*LR*dbeta*dq0*kappa*mR*q0 + (1/2)*C00*a1*kappa*mR*x11*x6*x87 + (1/2)*C00*g0*kappa*mR*x11*x45 + S0*g0*q0*x51 - c*dbeta + g0*mR*q0*t0*x51 - x39 - x41 - x47 - x50 - x54*x87 - x59 - x60*x88 - x61 - x64*x87 - x66 - x67 - x72 - x73*x87 - x78 - x79 - x85 - x86 - x88*x9
    _f2 = A00*g0*kappa*q0*x51 - A00*x91 + C00*g0*kappa*mR*q0*x51 + D0000*dalpha*dbeta*x20*x76 + (1/2)*D0000*x20*x53*x76 + (1/2)*D0000*x20*x76*x87 - K00*q0 + 2*M00*dalpha*dbeta*q0 + M00*q0*x53 + M00*q0*x87 - S0*x46 - S0*x88 - d0*dq0 + 2*dalpha*dbeta*mR*q0*x18 + dalpha*dbeta*mR*x20*x24*x76 + mR*q0*x18*x53 + mR*q0*x18*x87 + (1/2)*mR*x20*x24*x53*x76 + (1/2)*mR*x20*x24*x76*x87 - x14*x46 - x14*x88 - x17*x91 - x21*x89 - x23*x90 - x25*x89 - x42*x53 - x42*x87 - x43*x57 - x53*x69 - x58*x69
    _f0 = _f0 + u[0] + extra[0]
    _f1 = _f1 + u[1] + extra[1]
    _f2 = _f2 + extra[2]
    _d0 = 1.0 if held[0] else _m0_0
    _l1_0 = 0.0 if held[1] or held[0] else (_m1_0) / _d0
    _d1 = 1.0 if held[1] else _m1_1 - _l1_0 * _l1_0 * _d0
    _l2_0 = 0.0 if held[2] or held[0] else (_m2_0) / _d0
    _l2_1 = 0.0 if held[2] or held[1] else (_m2_1 - _l2_0 * _l1_0 * _d0) / _d1
    _d2 = 1.0 if held[2] else _m2_2 - _l2_0 * _l2_0 * _d0 - _l2_1 * _l2_1 * _d1
    _z0 = 0.0 if held[0] else _f0
    _z1 = 0.0 if held[1] else _f1 - _l1_0 * _z0
    _z2 = 0.0 if held[2] else _f2 - _l2_0 * _z0 - _l2_1 * _z1
    _x2 = 0.0 if held[2] else _z2 / _d2
    _x1 = 0.0 if held[1] else _z1 / _d1 - _l2_1 * _x2
    _x0 = 0.0 if held[0] else _z0 / _d0 - _l1_0 * _x1 - _l2_0 * _x2
    _h0 = (_m0_0 * _x0 + _m1_0 * _x1 + _m2_0 * _x2 - _f0) if held[0] else 0.0
    _h1 = (_m1_0 * _x0 + _m1_1 * _x1 + _m2_1 * _x2 - _f1) if held[1] else 0.0
    _h2 = (_m2_0 * _x0 + _m2_1 * _x1 + _m2_2 * _x2 - _f2) if held[2] else 0.0
    return (_x0, _x1, _x2), (_h0, _h1, _h2)


@numba.njit(cache=True, inline="always")
def kernel_solve(Q, dQ, p, u, held, extra):
    """(ddQ, hold) as tuples: M ddQ = f + B u + extra with ddQ[i] = 0 where held[i], and
    hold[i] = (M ddQ - f - B u - extra)[i], the torque that holds coordinate i (0 where free).
    u, held and extra are sequences (arrays or tuples) of N_ACTUATORS, N_DOF and N_DOF entries.
    As solve, with M and f in the model's kernel form (the rates' products and the sines and cosines
    collected): the same equations to rounding in fewer operations, for the compiled kernels."""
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
    D0000 = p[25]
    E000 = p[26]
    x0 = a1**2
    x1 = a2*m2
    x2 = LR*mR
    x3 = q0**2
    x4 = kappa*x3
    x5 = A00*x4
    x6 = C00*mR
    x7 = x4*x6
    x8 = 2*s0 + x1 + 2*x2 - x5 - x7
    x9 = a1*math.cos(beta)
    x10 = mR*t0
    x11 = S0 + x10
    x12 = math.sin(beta)
    x13 = a1*x12
    x14 = x11*x13
    x15 = q0*x14
    x16 = B00*kappa
    x17 = mR*t0**2
    x18 = kappa**2
    x19 = D0000*x18
    x20 = (1/4)*q0**4
    x21 = C00*x2
    x22 = C00**2*mR
    x23 = x18*x22
    x24 = J2 + JR + LR**2*mR + M00*x3 + (1/4)*a2**2*m2 + s00 - x16*x3 + x17*x3 + x19*x20 + x20*x23 - x21*x4
    x25 = s0 + (1/2)*x1 + x2 - 1/2*x5 - 1/2*x7
    x26 = x11*x9
    x27 = kappa*q0
    x28 = A00 + x6
    x29 = x13*x28
    x30 = (1/2)*x4
    x31 = C00*x10
    x32 = E000*x30 + JR*r0 + LR*x10 + P0 + x30*x31
    x33 = x19*x3
    x34 = x23*x3
    x35 = x33 + x34
    x36 = M00 + x17
    x37 = dbeta**2
    x38 = q0*x26
    x39 = dq0**2
    x40 = x27*(E000 + x31)
    x41 = x27*x28*x9
    x42 = -2*B00*kappa - 2*C00*LR*kappa*mR + 2*M00 + 2*x17 + x35
    x43 = -q0*x42
    x44 = dq0*(2*x14 + 2*x41 + x43)
    x45 = m2 + m3 + mR
    x46 = alpha + beta
    x47 = g0*math.cos(x46)
    x48 = math.sin(x46)
    x49 = g0*x48
    x50 = -x25
    x51 = q0*x11*x49 + x47*x50
    x52 = dalpha**2
    x53 = dq0*x43
    x54 = -kappa*x21 - x16 + (1/2)*x33 + (1/2)*x34 + x36
    _m0_0 = J1 + m2*x0 + m3*x0 + mR*x0 - 2*x15 + x24 + x8*x9
    _m1_0 = -x15 + x24 + x25*x9
    _m1_1 = x24
    _m2_0 = x26 - x27*x29 + x32
    _m2_1 = x32
    _m2_2 = JR*r0**2 + x35 + x36
    _f0 = dalpha*dbeta*(x13*x8 + 2*x38) + dalpha*x44 + dbeta*x44 - g0*m1l1*math.cos(alpha) - x13*x45*x49 + x37*(x13*x25 + x38) + x39*(kappa*x29 - x40) - x45*x47*x9 + x51
    _f1 = -c*dbeta + dalpha*x53 + dbeta*x53 - x39*x40 + x51 + x52*(a1*x12*x50 - x38)
    _f2 = -K00*q0 - d0*dq0 + dalpha*dbeta*q0*x42 + g0*kappa*q0*x28*x48 - q0*x18*x39*(D0000 + x22) + q0*x37*x54 - x11*x47 + x52*(q0*x54 - x14 - x41)
    _f0 = _f0 + u[0] + extra[0]
    _f1 = _f1 + u[1] + extra[1]
    _f2 = _f2 + extra[2]
    _d0 = 1.0 if held[0] else _m0_0
    _l1_0 = 0.0 if held[1] or held[0] else (_m1_0) / _d0
    _d1 = 1.0 if held[1] else _m1_1 - _l1_0 * _l1_0 * _d0
    _l2_0 = 0.0 if held[2] or held[0] else (_m2_0) / _d0
    _l2_1 = 0.0 if held[2] or held[1] else (_m2_1 - _l2_0 * _l1_0 * _d0) / _d1
    _d2 = 1.0 if held[2] else _m2_2 - _l2_0 * _l2_0 * _d0 - _l2_1 * _l2_1 * _d1
    _z0 = 0.0 if held[0] else _f0
    _z1 = 0.0 if held[1] else _f1 - _l1_0 * _z0
    _z2 = 0.0 if held[2] else _f2 - _l2_0 * _z0 - _l2_1 * _z1
    _x2 = 0.0 if held[2] else _z2 / _d2
    _x1 = 0.0 if held[1] else _z1 / _d1 - _l2_1 * _x2
    _x0 = 0.0 if held[0] else _z0 / _d0 - _l1_0 * _x1 - _l2_0 * _x2
    _h0 = (_m0_0 * _x0 + _m1_0 * _x1 + _m2_0 * _x2 - _f0) if held[0] else 0.0
    _h1 = (_m1_0 * _x0 + _m1_1 * _x1 + _m2_1 * _x2 - _f1) if held[1] else 0.0
    _h2 = (_m2_0 * _x0 + _m2_1 * _x1 + _m2_2 * _x2 - _f2) if held[2] else 0.0
    return (_x0, _x1, _x2), (_h0, _h1, _h2)


@numba.njit(cache=True)
def energies(Q, dQ, p):
    """[T_arm, T_grip, T_shaft, T_head, U_gravity, U_strain] (J)."""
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
    D0000 = p[25]
    E000 = p[26]
    x0 = dalpha**2
    x1 = (1/2)*x0
    x2 = dalpha*dbeta
    x3 = dbeta**2
    x4 = (1/2)*x3
    x5 = a2**2*m2
    x6 = (1/4)*x2
    x7 = a1**2*x1
    x8 = (1/8)*x0
    x9 = (1/8)*x3
    x10 = (1/2)*a2
    x11 = a1*math.cos(beta)
    x12 = m2*x11
    x13 = P0*dq0
    x14 = (1/2)*dq0**2
    x15 = q0**2
    x16 = M00*x15
    x17 = dalpha*dq0
    x18 = x11*x17
    x19 = s0*x11
    x20 = B00*kappa
    x21 = x15*x20
    x22 = (1/2)*x15
    x23 = kappa*x22
    x24 = E000*x23
    x25 = dbeta*dq0
    x26 = S0*q0
    x27 = a1*math.sin(beta)
    x28 = x26*x27
    x29 = x1*x15
    x30 = A00*kappa
    x31 = q0*x17
    x32 = q0**4
    x33 = kappa**2
    x34 = D0000*x33
    x35 = x32*x34
    x36 = x14*x15
    x37 = x11*x2*x23
    x38 = x11*x29
    x39 = JR*r0
    x40 = LR*mR
    x41 = t0*x40
    x42 = LR**2*mR
    x43 = x11*x40
    x44 = mR*t0
    x45 = mR*t0**2
    x46 = x15*x45
    x47 = q0*t0
    x48 = mR*x27
    x49 = x47*x48
    x50 = C00*kappa
    x51 = x40*x50
    x52 = x15*x51
    x53 = C00*x23*x44
    x54 = C00*mR
    x55 = C00**2*mR*x33
    x56 = x32*x55
    x57 = alpha + beta
    x58 = g0*math.sin(x57)
    x59 = g0*math.cos(x57)
    x60 = m2*x58
    x61 = mR*x59
    x62 = x11*x58
    x63 = x27*x59
    x64 = x23*x58
    _r0 = J1*x1
    _r1 = J2*x1 + J2*x2 + J2*x4 + a2*x1*x12 + m2*x7 + x10*x12*x2 + x5*x6 + x5*x8 + x5*x9
    _r2 = -A00*x37 + M00*x14 + S0*x18 + dalpha*x13 + dbeta*x13 + m3*x7 + s00*x1 + s00*x2 + s00*x4 + x0*x19 - x0*x28 + x1*x16 + x16*x2 + x16*x4 + x17*x24 + x19*x2 - x2*x21 - x2*x28 - x20*x29 - x21*x4 + x24*x25 - x27*x30*x31 - x30*x38 + x34*x36 + x35*x6 + x35*x8 + x35*x9
    _r3 = JR*r0**2*x14 + JR*x1 + JR*x2 + JR*x4 - mR*x38*x50 + mR*x7 + x0*x43 - x0*x49 + x1*x42 + x14*x45 + x17*x39 + x17*x41 + x17*x53 + x18*x44 + x2*x42 + x2*x43 + x2*x46 - x2*x49 - x2*x52 + x25*x39 + x25*x41 + x25*x53 + x29*x45 - x29*x51 - x31*x48*x50 + x36*x55 - x37*x54 + x4*x42 + x4*x46 - x4*x52 + x56*x6 + x56*x8 + x56*x9
    _r4 = -A00*x64 + g0*m1l1*math.sin(alpha) - m2*x63 + m3*x62 - m3*x63 + mR*x62 + s0*x58 + x10*x60 + x11*x60 + x26*x59 - x27*x61 + x40*x58 + x47*x61 - x54*x64
    _r5 = K00*x22
    return _r0, _r1, _r2, _r3, _r4, _r5


@numba.njit(cache=True)
def dissipation_power(Q, dQ, p):
    """2 x Rayleigh's function: the power dissipated (W)."""
    dbeta = dQ[1]
    dq0 = dQ[2]
    c = p[10]
    d0 = p[19]
    _r0 = c*dbeta**2 + d0*dq0**2
    return _r0


@numba.njit(cache=True, inline="always")
def head_position(Q, p):
    """Club head X, Y (m)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    a1 = p[1]
    LR = p[8]
    t0 = p[17]
    x0 = alpha + beta
    x1 = math.cos(x0)
    x2 = math.sin(x0)
    x3 = a1*math.sin(beta)
    x4 = a1*math.cos(beta)
    x5 = q0*t0
    _r0 = LR*x1 + x1*x4 + x2*x3 - x2*x5
    _r1 = LR*x2 - x1*x3 + x1*x5 + x2*x4
    return _r0, _r1


@numba.njit(cache=True, inline="always")
def head_velocity(Q, dQ, p):
    """Club head VX, VY (m/s)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    a1 = p[1]
    LR = p[8]
    t0 = p[17]
    x0 = alpha + beta
    x1 = math.sin(x0)
    x2 = LR*x1
    x3 = dq0*t0
    x4 = math.cos(x0)
    x5 = q0*t0
    x6 = x4*x5
    x7 = math.cos(beta)
    x8 = a1*dalpha
    x9 = x1*x8
    x10 = math.sin(beta)
    x11 = LR*x4
    x12 = x1*x5
    _r0 = a1*dalpha*x10*x4 - dalpha*x2 - dalpha*x6 - dbeta*x2 - dbeta*x6 - x1*x3 - x7*x9
    _r1 = dalpha*x11 - dalpha*x12 + dbeta*x11 - dbeta*x12 + x10*x9 + x3*x4 + x4*x7*x8
    return _r0, _r1


@numba.njit(cache=True, inline="always")
def head_acceleration(Q, dQ, ddQ, p):
    """Club head AX, AY (m/s^2)."""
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
    x1 = math.sin(x0)
    x2 = LR*x1
    x3 = math.cos(x0)
    x4 = q0*t0
    x5 = x3*x4
    x6 = dalpha**2
    x7 = LR*x3
    x8 = dbeta**2
    x9 = 2*dalpha
    x10 = dbeta*x9
    x11 = math.cos(beta)
    x12 = dq0*t0
    x13 = x12*x3
    x14 = 2*dbeta
    x15 = math.sin(beta)
    x16 = x1*x6
    x17 = a1*x11
    x18 = x3*x6
    x19 = x1*x4
    x20 = x1*x12
    _r0 = -a1*ddalpha*x1*x11 + a1*ddalpha*x15*x3 - a1*x15*x16 + 2*dalpha*dbeta*q0*t0*x1 - ddalpha*x2 - ddalpha*x5 - ddbeta*x2 - ddbeta*x5 - ddq0*t0*x1 + q0*t0*x1*x6 + q0*t0*x1*x8 - x10*x7 - x13*x14 - x13*x9 - x17*x18 - x6*x7 - x7*x8
    _r1 = LR*ddalpha*x3 + LR*ddbeta*x3 + a1*ddalpha*x1*x15 + a1*ddalpha*x11*x3 + a1*x15*x3*x6 - ddalpha*x19 - ddbeta*x19 + ddq0*t0*x3 - x10*x2 - x10*x5 - x14*x20 - x16*x17 - x18*x4 - x2*x6 - x2*x8 - x20*x9 - x5*x8
    return _r0, _r1


@numba.njit(cache=True)
def wrist_acceleration(Q, dQ, ddQ, p):
    """Acceleration of the wrist point, X and Y (m/s^2)."""
    alpha = Q[0]
    dalpha = dQ[0]
    ddalpha = ddQ[0]
    a1 = p[1]
    x0 = math.sin(alpha)
    x1 = math.cos(alpha)
    x2 = a1*dalpha**2
    _r0 = -a1*ddalpha*x0 - x1*x2
    _r1 = a1*ddalpha*x1 - x0*x2
    return _r0, _r1


@numba.njit(cache=True, inline="always")
def club_angle(Q, p):
    """Absolute angle of the club from +X (rad)."""
    alpha = Q[0]
    beta = Q[1]
    _r0 = alpha + beta
    return _r0


@numba.njit(cache=True)
def points(Q, p):
    """x0, y0, x1, y1, ... of the points drawn, shoulder first (m)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    a1 = p[1]
    a2 = p[5]
    LR = p[8]
    t0 = p[17]
    x0 = a1*math.cos(alpha)
    x1 = a1*math.sin(alpha)
    x2 = alpha + beta
    x3 = math.cos(x2)
    x4 = math.sin(x2)
    x5 = a1*math.sin(beta)
    x6 = a1*math.cos(beta)
    x7 = q0*t0
    _r0 = 0.0
    _r1 = 0.0
    _r2 = x0
    _r3 = x1
    _r4 = a2*x3 + x0
    _r5 = a2*x4 + x1
    _r6 = LR*x3 + x3*x6 + x4*x5 - x4*x7
    _r7 = LR*x4 - x3*x5 + x3*x7 + x4*x6
    return _r0, _r1, _r2, _r3, _r4, _r5, _r6, _r7


@numba.njit(cache=True)
def extras(Q, p):
    """Named extra quantities: tip_deflection_m, tip_foreshortening_m."""
    q0 = Q[2]
    t0 = p[17]
    C00 = p[24]
    _r0 = q0*t0
    _r1 = (1/2)*C00*q0**2
    return _r0, _r1


@numba.njit(cache=True)
def wrist_force(Q, dQ, ddQ, p):
    """Force of the arm on the club at the wrist, X and Y (N): the club's momentum rate plus its weight."""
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
    _r0 = A00*dalpha*dbeta*kappa*x42*x5 + 2*A00*dalpha*dq0*kappa*q0*x1 + 2*A00*dbeta*dq0*kappa*q0*x1 + (1/2)*A00*ddalpha*kappa*x1*x42 + (1/2)*A00*ddbeta*kappa*x1*x42 + (1/2)*A00*kappa*x10*x42*x5 + (1/2)*A00*kappa*x12*x42*x5 + C00*dalpha*dbeta*kappa*mR*x42*x5 + 2*C00*dalpha*dq0*kappa*mR*q0*x1 + 2*C00*dbeta*dq0*kappa*mR*q0*x1 + (1/2)*C00*ddalpha*kappa*mR*x1*x42 + (1/2)*C00*ddbeta*kappa*mR*x1*x42 + (1/2)*C00*kappa*mR*x10*x42*x5 + (1/2)*C00*kappa*mR*x12*x42*x5 + 2*S0*dalpha*dbeta*q0*x1 - S0*ddq0*x1 + S0*q0*x1*x10 + S0*q0*x1*x12 + a1*ddalpha*m2*x41*x5 + a1*ddalpha*m3*x41*x5 + a1*ddalpha*mR*x41*x5 + 2*dalpha*dbeta*mR*q0*t0*x1 - dalpha*x16*x26 - ddalpha*x2 - ddalpha*x28 - ddalpha*x7 - ddbeta*x1*x3 - ddbeta*x2 - ddbeta*x28 - ddbeta*x7 - m2*x46*x47 - m3*x34 - m3*x48 - m3*x49 + mR*q0*t0*x1*x10 + mR*q0*t0*x1*x12 - mR*x34 - mR*x48 - mR*x49 - x10*x11 - x10*x31 - x10*x39 - x11*x12 - x11*x22 - x12*x31 - x12*x39 - x13*x15 - x15*x35 - x16*x17 - x16*x36 - x18*x19 - x18*x33 - x20*x21 - x22*x31 - x23*x25 - x23*x38 - x3*x4 - x30*x5 - x40*x5 - x43*x45 - x8*x9
    _r1 = A00*dalpha*dbeta*kappa*x1*x42 + (1/2)*A00*kappa*x1*x10*x42 + (1/2)*A00*kappa*x1*x12*x42 + C00*dalpha*dbeta*kappa*mR*x1*x42 + (1/2)*C00*kappa*mR*x1*x10*x42 + (1/2)*C00*kappa*mR*x1*x12*x42 + LR*ddalpha*mR*x5 + LR*ddbeta*mR*x5 + S0*ddq0*x5 + a1*ddalpha*m2*x1*x41 + a1*ddalpha*m2*x32*x5 + a1*ddalpha*m3*x1*x41 + a1*ddalpha*m3*x32*x5 + a1*ddalpha*mR*x1*x41 + a1*ddalpha*mR*x32*x5 + a1*m2*x10*x41*x5 + a1*m3*x10*x41*x5 + a1*mR*x10*x41*x5 + (1/2)*a2*ddalpha*m2*x5 + (1/2)*a2*ddbeta*m2*x5 - dalpha*x26*x51 - dbeta*x15*x27 + ddalpha*s0*x5 - ddalpha*x54 - ddalpha*x57 + ddbeta*s0*x5 - ddbeta*x54 - ddbeta*x57 + ddq0*mR*t0*x5 + g0*m2 + g0*m3 + g0*mR - m3*x55 - mR*x55 - x1*x22*x3 - x1*x30 - x1*x40 - x10*x2 - x10*x28 - x10*x7 - x12*x2 - x12*x28 - x12*x7 - x13*x50 - x15*x53 - x15*x56 - 2*x16*x53 - 2*x16*x56 - x17*x51 - x2*x22 - x20*x27 - x20*x6 - x21*x44 - x21*x52 - x22*x7 - x25*x9 - x27*x4 - x3*x44 - x3*x52 - x33*x45 - x35*x50 - x36*x51 - x38*x9 - x4*x6
    return _r0, _r1


@numba.njit(cache=True)
def accelerations(Q, dQ, p, u, held, extra, ddQ, hold):
    """solve() into the arrays ddQ and hold."""
    dd, hh = solve(Q, dQ, p, u, held, extra)
    for i in range(N_DOF):
        ddQ[i] = dd[i]
        hold[i] = hh[i]


@numba.njit(cache=True)
def state_derivative(y, p, drive, tau, held, dy):
    """dy/dt of y = [Q, dQ, W_1..W_m, E_dissipated] for channel torques tau (m), u = drive @ tau.

    W_c is channel c's work: the power tau_c (B drive[:, c]) . dQ of its torques plus that of the
    holding torques of the held coordinates it is the first to actuate; E is the dissipated energy.
    """
    n = N_DOF
    m = tau.shape[0]
    Q = y[:n]
    dQ = y[n : 2 * n]
    n_act = drive.shape[0]
    u = np.zeros(n_act)
    for k in range(n_act):
        for c in range(m):
            u[k] += drive[k, c] * tau[c]
    dd, hold = solve(Q, dQ, p, u, held, np.zeros(n))
    for i in range(n):
        dy[i] = dQ[i]
        dy[n + i] = dd[i]
    for c in range(m):
        rate = 0.0
        for i in range(n):
            g = 0.0
            for k in range(n_act):
                g += ACTUATION[i][k] * drive[k, c]
            rate += g * dQ[i]
        dy[2 * n + c] = tau[c] * rate
    for i in range(n):
        if held[i]:
            for c in range(m):
                g = 0.0
                for k in range(n_act):
                    g += ACTUATION[i][k] * drive[k, c]
                if g != 0.0:
                    dy[2 * n + c] += hold[i] * dQ[i]
                    break
    dy[2 * n + m] = dissipation_power(Q, dQ, p)


@numba.njit(cache=True)
def state_derivative_new(y, p, drive, tau, held):
    """As state_derivative, returning a new array (one call per right-hand side)."""
    dy = np.empty_like(y)
    state_derivative(y, p, drive, tau, held, dy)
    return dy


# The two-channel interface of the current phase machine: a shoulder and a wrist torque,
# u = drive @ (tau_shoulder, tau_wrist), and the wrist (coordinate 1) locked or free.
@numba.njit(cache=True)
def _channels(tau_shoulder, tau_wrist, locked):
    tau = np.empty(2)
    tau[0] = tau_shoulder
    tau[1] = 0.0 if locked else tau_wrist
    held = np.zeros(N_DOF, dtype=np.bool_)
    held[1] = locked
    return tau, held


@numba.njit(cache=True)
def channel_accelerations(Q, dQ, p, drive, tau_shoulder, tau_wrist, locked):
    """(ddQ, wrist torque): the holding torque while the wrist is locked, else tau_wrist."""
    tau, held = _channels(tau_shoulder, tau_wrist, locked)
    dd, hold = solve(Q, dQ, p, drive @ tau, held, np.zeros(N_DOF))
    ddQ = np.empty(N_DOF)
    for i in range(N_DOF):
        ddQ[i] = dd[i]
    return ddQ, (hold[1] if locked else tau[1])


@numba.njit(cache=True)
def channel_state_derivative(y, p, drive, tau_shoulder, tau_wrist, locked):
    """state_derivative_new for the two channels, the wrist locked or free."""
    tau, held = _channels(tau_shoulder, tau_wrist, locked)
    return state_derivative_new(y, p, drive, tau, held)
