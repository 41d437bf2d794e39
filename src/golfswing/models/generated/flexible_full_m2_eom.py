"""Flexible-shaft swing, 2 modes, full kinetic energy, numba functions: GENERATED, DO NOT EDIT.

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

NAME = 'flexible_full_m2'
N_DOF = 4
N_ACTUATORS = 2
COORDINATE_NAMES = ('alpha', 'beta', 'q0', 'q1')
COORDINATE_UNITS = ('rad', 'rad', 'm', 'm')
COORDINATE_LABELS = ('arm', 'wrist', 'q1', 'q2')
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
    "S1",
    "P0",
    "P1",
    "t0",
    "t1",
    "r0",
    "r1",
    "d0",
    "d1",
    "M00",
    "M01",
    "M11",
    "K00",
    "K01",
    "K11",
    "A00",
    "A01",
    "A11",
    "B00",
    "B01",
    "B11",
    "C00",
    "C01",
    "C11",
    "D0000",
    "D0001",
    "D0011",
    "D0101",
    "D0111",
    "D1111",
    "E000",
    "E001",
    "E011",
    "E100",
    "E101",
    "E111",
)
ACTUATOR_NAMES = ('shoulder', 'wrist')
# B: the generalized force of actuator k on coordinate i is ACTUATION[i][k] times its torque
ACTUATION = ((1.0, 0.0), (0.0, 1.0), (0.0, 0.0), (0.0, 0.0))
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
    q1 = Q[3]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    dq1 = dQ[3]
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
    S1 = p[16]
    P0 = p[17]
    P1 = p[18]
    t0 = p[19]
    t1 = p[20]
    r0 = p[21]
    r1 = p[22]
    d0 = p[23]
    d1 = p[24]
    M00 = p[25]
    M01 = p[26]
    M11 = p[27]
    K00 = p[28]
    K01 = p[29]
    K11 = p[30]
    A00 = p[31]
    A01 = p[32]
    A11 = p[33]
    B00 = p[34]
    B01 = p[35]
    B11 = p[36]
    C00 = p[37]
    C01 = p[38]
    C11 = p[39]
    D0000 = p[40]
    D0001 = p[41]
    D0011 = p[42]
    D0101 = p[43]
    D0111 = p[44]
    D1111 = p[45]
    E000 = p[46]
    E001 = p[47]
    E011 = p[48]
    E100 = p[49]
    E101 = p[50]
    E111 = p[51]
    x0 = a1**2
    x1 = math.cos(beta)
    x2 = a1*x1
    x3 = s0*x2
    x4 = a2*m2
    x5 = x2*x4
    x6 = 2*q0
    x7 = math.sin(beta)
    x8 = a1*x7
    x9 = x6*x8
    x10 = S1*q1*x8
    x11 = LR*mR
    x12 = x11*x2
    x13 = q0**2
    x14 = kappa*x13
    x15 = x14*x2
    x16 = q1**2
    x17 = kappa*x16
    x18 = x17*x2
    x19 = mR*t0
    x20 = mR*t1
    x21 = q1*x20*x8
    x22 = C00*mR
    x23 = C11*mR
    x24 = kappa*q1
    x25 = x24*x6
    x26 = C01*mR
    x27 = M01*q1
    x28 = B01*x24
    x29 = t1*x19
    x30 = q1*x29
    x31 = mR*t0**2
    x32 = mR*t1**2
    x33 = C01*x11
    x34 = kappa**2
    x35 = (1/4)*x34
    x36 = q0**4*x35
    x37 = q1**4*x35
    x38 = q0**3
    x39 = q1*x34
    x40 = D0001*x39
    x41 = q1**3
    x42 = q0*x34
    x43 = D0111*x42
    x44 = C00*x11
    x45 = C11*x11
    x46 = x13*x34
    x47 = D0101*x46
    x48 = C00*C01
    x49 = mR*x48
    x50 = x39*x49
    x51 = C01*C11
    x52 = mR*x51
    x53 = C00**2
    x54 = mR*x53
    x55 = C11**2
    x56 = mR*x55
    x57 = D0011*x46
    x58 = (1/2)*x16
    x59 = C01**2
    x60 = mR*x46
    x61 = x59*x60
    x62 = C00*C11
    x63 = x60*x62
    x64 = -B00*x14 - B11*x17 + D0000*x36 + D1111*x37 + J2 + JR + LR**2*mR + M00*x13 + M11*x16 + (1/4)*a2**2*m2 + s00 + x13*x31 - x14*x44 + x16*x32 + x16*x47 + x16*x61 - x17*x45 - x25*x33 + x27*x6 - x28*x6 + x30*x6 + x36*x54 + x37*x56 + x38*x40 + x38*x50 + x41*x42*x52 + x41*x43 + x57*x58 + x58*x63
    x65 = (1/2)*x14
    x66 = A00*x65
    x67 = (1/2)*x17
    x68 = A11*x67
    x69 = kappa*q0
    x70 = q1*x69
    x71 = A01*x70
    x72 = x22*x65
    x73 = x23*x67
    x74 = x26*x70
    x75 = S0*x2
    x76 = x19*x2
    x77 = x69*x8
    x78 = x24*x8
    x79 = JR*r0
    x80 = C00*x20
    x81 = C01*x20
    x82 = C00*x65
    x83 = C11*x67
    x84 = E000*x65 - E011*x67 + E100*x70 + E101*x17 + P0 + t0*x11 + x17*x81 + x19*x82 - x19*x83 + x70*x80 + x79
    x85 = S1*x2
    x86 = x2*x20
    x87 = C11*x19
    x88 = C01*x19
    x89 = E001*x14 + E011*x70 - E100*x65 + E111*x67 + JR*r1 + P1 + t1*x11 + x14*x88 - x20*x82 + x20*x83 + x70*x87
    x90 = x16*x34
    x91 = D0101*x90
    x92 = mR*x90
    x93 = x59*x92
    x94 = q0*x39
    x95 = D0001*x46
    x96 = D0111*x90
    x97 = mR*x94
    x98 = x48*x60
    x99 = x51*x92
    x100 = D0111*x39
    x101 = dbeta**2
    x102 = alpha + beta
    x103 = math.cos(x102)
    x104 = g0*x103
    x105 = x104*x2
    x106 = math.sin(x102)
    x107 = g0*x106
    x108 = x107*x8
    x109 = dq0**2
    x110 = dq1**2
    x111 = x101*x8
    x112 = dalpha*dbeta
    x113 = x112*x8
    x114 = x113*x14
    x115 = x113*x17
    x116 = x112*x24*x9
    x117 = x109*x69
    x118 = x110*x69
    x119 = x109*x24
    x120 = x110*x24
    x121 = (1/2)*x4
    x122 = 2*dalpha
    x123 = M00*q0
    x124 = dq0*x123
    x125 = 2*dbeta
    x126 = dq0*x27
    x127 = M01*q0
    x128 = dq1*x127
    x129 = M11*q1
    x130 = dq1*x129
    x131 = dalpha*dq0
    x132 = x34*x38
    x133 = D0000*x132
    x134 = dbeta*dq0
    x135 = dalpha*dq1
    x136 = D0001*x132
    x137 = dbeta*dq1
    x138 = x34*x41
    x139 = D0111*x138
    x140 = D1111*x138
    x141 = dq0*dq1
    x142 = kappa*x6
    x143 = E001*x142
    x144 = 2*x141
    x145 = E101*x24
    x146 = x31*x6
    x147 = q1*x32
    x148 = dq1*x147
    x149 = q0*x131
    x150 = D0011*x90
    x151 = q1*x57
    x152 = q0*x150
    x153 = x132*x54
    x154 = x138*x56
    x155 = x6*x91
    x156 = q1*x47
    x157 = dq1*x122
    x158 = dq1*x125
    x159 = dq0*x122
    x160 = x29*x6
    x161 = dq0*x125
    x162 = q1*x95
    x163 = 3*x162
    x164 = q0*x96
    x165 = 3*x164
    x166 = x132*x49
    x167 = x138*x52
    x168 = x142*x88
    x169 = x24*x81
    x170 = x6*x93
    x171 = q1*x61
    x172 = x62*x92
    x173 = q1*x63
    x174 = q0*x172
    x175 = q1*x98
    x176 = 3*x175
    x177 = q0*x99
    x178 = 3*x177
    x179 = -1/2*A00*g0*kappa*x103*x13 - A01*g0*kappa*q0*q1*x103 - 1/2*A11*g0*kappa*x103*x16 - 2*B00*dalpha*dq0*kappa*q0 - 2*B00*dbeta*dq0*kappa*q0 - 2*B01*dalpha*dq0*kappa*q1 - 2*B01*dalpha*dq1*kappa*q0 - 2*B01*dbeta*dq0*kappa*q1 - 2*B01*dbeta*dq1*kappa*q0 - 2*B11*dalpha*dq1*kappa*q1 - 2*B11*dbeta*dq1*kappa*q1 - 2*C00*LR*dalpha*dq0*kappa*mR*q0 - 2*C00*LR*dbeta*dq0*kappa*mR*q0 - 1/2*C00*g0*kappa*mR*x103*x13 + C00*x117*x19 - 2*C01*LR*dalpha*dq0*kappa*mR*q1 - 2*C01*LR*dalpha*dq1*kappa*mR*q0 - 2*C01*LR*dbeta*dq0*kappa*mR*q1 - 2*C01*LR*dbeta*dq1*kappa*mR*q0 - C01*g0*kappa*mR*q0*q1*x103 - 2*C11*LR*dalpha*dq1*kappa*mR*q1 - 2*C11*LR*dbeta*dq1*kappa*mR*q1 - 1/2*C11*g0*kappa*mR*x103*x16 + C11*x120*x20 + E000*x117 + E011*x118 + E100*x119 + E111*x120 - S0*g0*q0*x106 - S1*g0*q1*x106 - g0*mR*q0*t0*x106 - g0*mR*q1*t1*x106 + s0*x104 + x104*x11 + x104*x121 + x118*x87 + x119*x80 + x122*x124 + x122*x126 + x122*x128 + x122*x130 + x122*x148 + x124*x125 + x125*x126 + x125*x128 + x125*x130 + x125*x148 + x131*x133 + x131*x139 + x131*x146 + x131*x153 + x131*x155 + x131*x163 + x131*x167 + x131*x170 + x131*x176 + x133*x134 + x134*x139 + x134*x146 + x134*x152 + x134*x153 + x134*x155 + x134*x163 + x134*x167 + x134*x170 + x134*x174 + x134*x176 + x135*x136 + x135*x140 + x135*x151 + x135*x154 + x135*x160 + x135*x165 + x135*x166 + x135*x173 + x135*x178 + x136*x137 + x137*x140 + x137*x151 + x137*x154 + x137*x160 + x137*x165 + x137*x166 + x137*x173 + x137*x178 + x141*x143 + x141*x168 + x144*x145 + x144*x169 + x149*x150 + x149*x172 + x156*x157 + x156*x158 + x157*x171 + x158*x171 + x159*x30 + x161*x30
    x180 = dalpha**2
    x181 = x180*x8
    x182 = dbeta*x122
    x183 = E011*x24
    x184 = x125*x183
    x185 = E100*x142
    x186 = dq1*x145
    x187 = B00*x69
    x188 = q0*x31
    x189 = x107*x69
    x190 = x107*x24
    x191 = x141*x34*x6
    x192 = x144*x39
    x193 = x142*x80
    x194 = x109*x42
    x195 = x110*x42
    x196 = x110*x39
    x197 = x44*x69
    x198 = x180*x24
    x199 = x101*x33
    x200 = x180*x2
    x201 = x200*x69
    x202 = x200*x24
    x203 = (1/2)*x133
    x204 = (1/2)*x139
    x205 = q0*x91
    x206 = x109*x39
    x207 = C11*x22
    x208 = mR*x59
    x209 = (3/2)*x180
    x210 = (3/2)*x101
    x211 = (1/2)*x152
    x212 = (1/2)*x167
    x213 = (1/2)*x153
    x214 = q0*x93
    x215 = (1/2)*x174
    x216 = B11*x24
    x217 = B01*x69
    x218 = q0*x29
    x219 = x24*x45
    x220 = x24*x87
    x221 = (1/2)*x136
    x222 = (1/2)*x140
    x223 = (1/2)*x151
    x224 = (1/2)*x166
    x225 = (1/2)*x154
    x226 = (1/2)*x173
    M[0, 0] = -A00*x15 - A01*x2*x25 - A11*x18 + J1 - S0*x9 + m2*x0 + m3*x0 + mR*x0 - 2*x10 + 2*x12 - x15*x22 - x18*x23 - x19*x9 - x2*x25*x26 - 2*x21 + 2*x3 + x5 + x64
    M[0, 1] = -S0*q0*x8 - q0*x19*x8 - x10 + x12 - x2*x66 - x2*x68 - x2*x71 - x2*x72 - x2*x73 - x2*x74 - x21 + x3 + (1/2)*x5 + x64
    M[0, 2] = -A00*x77 - A01*x78 - x22*x77 - x26*x78 + x75 + x76 + x84
    M[0, 3] = -A01*x77 - A11*x78 - x23*x78 - x26*x77 + x85 + x86 + x89
    M[1, 1] = x64
    M[1, 2] = x84
    M[1, 3] = x89
    M[2, 2] = D0000*x46 + JR*r0**2 + M00 + x31 + x40*x6 + x50*x6 + x53*x60 + x91 + x93
    M[2, 3] = D0011*x94 + D0101*x94 + M01 + r1*x79 + x29 + x59*x97 + x62*x97 + x95 + x96 + x98 + x99
    M[3, 3] = D1111*x90 + JR*r1**2 + M11 + x100*x6 + x32 + x39*x52*x6 + x47 + x55*x92 + x61
    f[0] = 2*A00*a1*dalpha*dq0*kappa*q0*x1 + 2*A00*a1*dbeta*dq0*kappa*q0*x1 + A00*a1*kappa*x109*x7 - A00*x114 + 2*A01*a1*dalpha*dq0*kappa*q1*x1 + 2*A01*a1*dalpha*dq1*kappa*q0*x1 + 2*A01*a1*dbeta*dq0*kappa*q1*x1 + 2*A01*a1*dbeta*dq1*kappa*q0*x1 + 2*A01*a1*dq0*dq1*kappa*x7 - A01*x116 + 2*A11*a1*dalpha*dq1*kappa*q1*x1 + 2*A11*a1*dbeta*dq1*kappa*q1*x1 + A11*a1*kappa*x110*x7 - A11*x115 + 2*C00*a1*dalpha*dq0*kappa*mR*q0*x1 + 2*C00*a1*dbeta*dq0*kappa*mR*q0*x1 + C00*a1*kappa*mR*x109*x7 + 2*C01*a1*dalpha*dq0*kappa*mR*q1*x1 + 2*C01*a1*dalpha*dq1*kappa*mR*q0*x1 + 2*C01*a1*dbeta*dq0*kappa*mR*q1*x1 + 2*C01*a1*dbeta*dq1*kappa*mR*q0*x1 + 2*C01*a1*dq0*dq1*kappa*mR*x7 + 2*C11*a1*dalpha*dq1*kappa*mR*q1*x1 + 2*C11*a1*dbeta*dq1*kappa*mR*q1*x1 + C11*a1*kappa*mR*x110*x7 + 2*LR*a1*dalpha*dbeta*mR*x7 + LR*a1*mR*x101*x7 + 2*S0*a1*dalpha*dbeta*q0*x1 + 2*S0*a1*dalpha*dq0*x7 + 2*S0*a1*dbeta*dq0*x7 + S0*a1*q0*x1*x101 + 2*S1*a1*dalpha*dbeta*q1*x1 + 2*S1*a1*dalpha*dq1*x7 + 2*S1*a1*dbeta*dq1*x7 + S1*a1*q1*x1*x101 + a1*a2*dalpha*dbeta*m2*x7 + (1/2)*a1*a2*m2*x101*x7 + 2*a1*dalpha*dbeta*mR*q0*t0*x1 + 2*a1*dalpha*dbeta*mR*q1*t1*x1 + 2*a1*dalpha*dbeta*s0*x7 + 2*a1*dalpha*dq0*mR*t0*x7 + 2*a1*dalpha*dq1*mR*t1*x7 + 2*a1*dbeta*dq0*mR*t0*x7 + 2*a1*dbeta*dq1*mR*t1*x7 + a1*mR*q0*t0*x1*x101 + a1*mR*q1*t1*x1*x101 + a1*s0*x101*x7 - g0*m1l1*math.cos(alpha) - m2*x105 - m2*x108 - m3*x105 - m3*x108 - mR*x105 - mR*x108 - x111*x66 - x111*x68 - x111*x71 - x111*x72 - x111*x73 - x111*x74 - x114*x22 - x115*x23 - x116*x26 - x179
    f[1] = (1/2)*A00*a1*kappa*x13*x180*x7 + A01*a1*kappa*q0*q1*x180*x7 + (1/2)*A11*a1*kappa*x16*x180*x7 + (1/2)*C00*a1*kappa*mR*x13*x180*x7 + C01*a1*kappa*mR*q0*q1*x180*x7 + (1/2)*C11*a1*kappa*mR*x16*x180*x7 - c*dbeta - q0*x180*x75 - q0*x180*x76 - q1*x180*x85 - q1*x180*x86 - s0*x180*x8 - x11*x181 - x121*x181 - x179
    f[2] = A00*x189 - A00*x201 + A01*x190 - A01*x202 - B00*x112*x142 - D0000*x194 - D0001*x191 - D0011*x195 - D0101*x192 - D0111*x196 - K00*q0 - K01*q1 - S0*x104 - S0*x181 - d0*dq0 + dq1*x184 + x101*x123 - x101*x187 + x101*x188 - x101*x197 + x101*x203 + x101*x204 + x101*x205 + x101*x211 + x101*x212 + x101*x213 + x101*x214 + x101*x215 + x101*x27 - x101*x28 + x101*x30 - x104*x19 - x109*x40 + x112*x133 + x112*x139 - x112*x142*x44 + x112*x146 + x112*x152 + x112*x153 + x112*x155 + x112*x163 + x112*x167 + x112*x174 + x112*x176 + x112*x6*x93 - x122*x186 + x123*x180 + x123*x182 - x125*x186 + x135*x143 + x135*x168 - x135*x185 - x135*x193 + x137*x143 + x137*x168 - x137*x185 - x137*x193 - x157*x169 + x157*x183 + x157*x24*x87 - x158*x169 + x158*x24*x87 + x162*x209 + x162*x210 + x175*x209 + x175*x210 - x180*x187 + x180*x188 - x180*x197 + x180*x203 + x180*x204 + x180*x205 + x180*x211 + x180*x212 + x180*x213 + x180*x214 + x180*x215 + x180*x27 - x180*x28 + x180*x30 - x181*x19 - x182*x24*x33 + x182*x27 - x182*x28 + x182*x30 + x189*x22 + x190*x26 - x191*x49 - x192*x208 - x194*x54 - x195*x207 - x196*x52 - x198*x33 - x199*x24 - x201*x22 - x202*x26 - x206*x49
    f[3] = A01*x189 - A01*x201 + A11*x190 - A11*x202 - B01*x112*x142 - D0001*x194 - D0011*x206 - D0101*x191 - D1111*x196 - K01*q0 - K11*q1 - S1*x104 - S1*x181 - d1*dq1 - dq0*x184 - x100*x144 + x101*x127 + x101*x129 + x101*x147 + x101*x156 + x101*x171 - x101*x216 - x101*x217 + x101*x218 - x101*x219 + x101*x221 + x101*x222 + x101*x223 + x101*x224 + x101*x225 + x101*x226 - x104*x20 - x110*x43 + x112*x136 + x112*x140 - x112*x142*x33 + x112*x151 + x112*x154 + x112*x160 + x112*x165 + x112*x166 + x112*x173 + x112*x178 + x127*x180 + x127*x182 + x129*x180 + x129*x182 + x131*x142*x80 - x131*x143 - x131*x168 + x131*x185 + x134*x142*x80 - x134*x143 - x134*x168 + x134*x185 + x145*x159 + x145*x161 + x147*x180 + x147*x182 + x156*x180 + x156*x182 + x159*x169 - x159*x183 - x159*x220 + x161*x169 - x161*x220 + x164*x209 + x164*x210 + x171*x180 + x171*x182 + x177*x209 + x177*x210 - x180*x216 - x180*x217 + x180*x218 + x180*x221 + x180*x222 + x180*x223 + x180*x224 + x180*x225 + x180*x226 - x180*x33*x69 - x181*x20 - x182*x216 - x182*x219 + x189*x26 + x190*x23 - x191*x208 - x192*x52 - x194*x49 - x195*x52 - x196*x56 - x198*x45 - x199*x69 - x201*x26 - x202*x23 - x206*x207
    M[1, 0] = M[0, 1]
    M[2, 0] = M[0, 2]
    M[3, 0] = M[0, 3]
    M[2, 1] = M[1, 2]
    M[3, 1] = M[1, 3]
    M[3, 2] = M[2, 3]


@numba.njit(cache=True, inline="always")
def solve(Q, dQ, p, u, held, extra):
    """(ddQ, hold) as tuples: M ddQ = f + B u + extra with ddQ[i] = 0 where held[i], and
    hold[i] = (M ddQ - f - B u - extra)[i], the torque that holds coordinate i (0 where free).
    u, held and extra are sequences (arrays or tuples) of N_ACTUATORS, N_DOF and N_DOF entries."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    q1 = Q[3]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    dq1 = dQ[3]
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
    S1 = p[16]
    P0 = p[17]
    P1 = p[18]
    t0 = p[19]
    t1 = p[20]
    r0 = p[21]
    r1 = p[22]
    d0 = p[23]
    d1 = p[24]
    M00 = p[25]
    M01 = p[26]
    M11 = p[27]
    K00 = p[28]
    K01 = p[29]
    K11 = p[30]
    A00 = p[31]
    A01 = p[32]
    A11 = p[33]
    B00 = p[34]
    B01 = p[35]
    B11 = p[36]
    C00 = p[37]
    C01 = p[38]
    C11 = p[39]
    D0000 = p[40]
    D0001 = p[41]
    D0011 = p[42]
    D0101 = p[43]
    D0111 = p[44]
    D1111 = p[45]
    E000 = p[46]
    E001 = p[47]
    E011 = p[48]
    E100 = p[49]
    E101 = p[50]
    E111 = p[51]
    x0 = a1**2
    x1 = math.cos(beta)
    x2 = a1*x1
    x3 = s0*x2
    x4 = a2*m2
    x5 = x2*x4
    x6 = 2*q0
    x7 = math.sin(beta)
    x8 = a1*x7
    x9 = x6*x8
    x10 = S1*q1*x8
    x11 = LR*mR
    x12 = x11*x2
    x13 = q0**2
    x14 = kappa*x13
    x15 = x14*x2
    x16 = q1**2
    x17 = kappa*x16
    x18 = x17*x2
    x19 = mR*t0
    x20 = mR*t1
    x21 = q1*x20*x8
    x22 = C00*mR
    x23 = C11*mR
    x24 = kappa*q1
    x25 = x24*x6
    x26 = C01*mR
    x27 = M01*q1
    x28 = B01*x24
    x29 = t1*x19
    x30 = q1*x29
    x31 = mR*t0**2
    x32 = mR*t1**2
    x33 = C01*x11
    x34 = kappa**2
    x35 = (1/4)*x34
    x36 = q0**4*x35
    x37 = q1**4*x35
    x38 = q0**3
    x39 = q1*x34
    x40 = D0001*x39
    x41 = q1**3
    x42 = q0*x34
    x43 = D0111*x42
    x44 = C00*x11
    x45 = C11*x11
    x46 = x13*x34
    x47 = D0101*x46
    x48 = C00*C01
    x49 = mR*x48
    x50 = x39*x49
    x51 = C01*C11
    x52 = mR*x51
    x53 = C00**2
    x54 = mR*x53
    x55 = C11**2
    x56 = mR*x55
    x57 = D0011*x46
    x58 = (1/2)*x16
    x59 = C01**2
    x60 = mR*x46
    x61 = x59*x60
    x62 = C00*C11
    x63 = x60*x62
    x64 = -B00*x14 - B11*x17 + D0000*x36 + D1111*x37 + J2 + JR + LR**2*mR + M00*x13 + M11*x16 + (1/4)*a2**2*m2 + s00 + x13*x31 - x14*x44 + x16*x32 + x16*x47 + x16*x61 - x17*x45 - x25*x33 + x27*x6 - x28*x6 + x30*x6 + x36*x54 + x37*x56 + x38*x40 + x38*x50 + x41*x42*x52 + x41*x43 + x57*x58 + x58*x63
    x65 = (1/2)*x14
    x66 = A00*x65
    x67 = (1/2)*x17
    x68 = A11*x67
    x69 = kappa*q0
    x70 = q1*x69
    x71 = A01*x70
    x72 = x22*x65
    x73 = x23*x67
    x74 = x26*x70
    x75 = S0*x2
    x76 = x19*x2
    x77 = x69*x8
    x78 = x24*x8
    x79 = JR*r0
    x80 = C00*x20
    x81 = C01*x20
    x82 = C00*x65
    x83 = C11*x67
    x84 = E000*x65 - E011*x67 + E100*x70 + E101*x17 + P0 + t0*x11 + x17*x81 + x19*x82 - x19*x83 + x70*x80 + x79
    x85 = x16*x34
    x86 = D0101*x85
    x87 = mR*x85
    x88 = x59*x87
    x89 = S1*x2
    x90 = x2*x20
    x91 = C11*x19
    x92 = C01*x19
    x93 = E001*x14 + E011*x70 - E100*x65 + E111*x67 + JR*r1 + P1 + t1*x11 + x14*x92 - x20*x82 + x20*x83 + x70*x91
    x94 = q0*x39
    x95 = D0001*x46
    x96 = D0111*x85
    x97 = mR*x94
    x98 = x48*x60
    x99 = x51*x87
    x100 = D0111*x39
    x101 = dbeta**2
    x102 = alpha + beta
    x103 = math.cos(x102)
    x104 = g0*x103
    x105 = x104*x2
    x106 = math.sin(x102)
    x107 = g0*x106
    x108 = x107*x8
    x109 = dq0**2
    x110 = dq1**2
    x111 = x101*x8
    x112 = dalpha*dbeta
    x113 = x112*x8
    x114 = x113*x14
    x115 = x113*x17
    x116 = x112*x24*x9
    x117 = x109*x69
    x118 = x110*x69
    x119 = x109*x24
    x120 = x110*x24
    x121 = (1/2)*x4
    x122 = 2*dalpha
    x123 = M00*q0
    x124 = dq0*x123
    x125 = 2*dbeta
    x126 = dq0*x27
    x127 = M01*q0
    x128 = dq1*x127
    x129 = M11*q1
    x130 = dq1*x129
    x131 = dalpha*dq0
    x132 = x34*x38
    x133 = D0000*x132
    x134 = dbeta*dq0
    x135 = dalpha*dq1
    x136 = D0001*x132
    x137 = dbeta*dq1
    x138 = x34*x41
    x139 = D0111*x138
    x140 = D1111*x138
    x141 = dq0*dq1
    x142 = kappa*x6
    x143 = E001*x142
    x144 = 2*x141
    x145 = E101*x24
    x146 = x31*x6
    x147 = q1*x32
    x148 = dq1*x147
    x149 = q0*x131
    x150 = D0011*x85
    x151 = q1*x57
    x152 = q0*x150
    x153 = x132*x54
    x154 = x138*x56
    x155 = x6*x86
    x156 = q1*x47
    x157 = dq1*x122
    x158 = dq1*x125
    x159 = dq0*x122
    x160 = x29*x6
    x161 = dq0*x125
    x162 = q1*x95
    x163 = 3*x162
    x164 = q0*x96
    x165 = 3*x164
    x166 = x132*x49
    x167 = x138*x52
    x168 = x142*x92
    x169 = x24*x81
    x170 = x6*x88
    x171 = q1*x61
    x172 = x62*x87
    x173 = q1*x63
    x174 = q0*x172
    x175 = q1*x98
    x176 = 3*x175
    x177 = q0*x99
    x178 = 3*x177
    x179 = -1/2*A00*g0*kappa*x103*x13 - A01*g0*kappa*q0*q1*x103 - 1/2*A11*g0*kappa*x103*x16 - 2*B00*dalpha*dq0*kappa*q0 - 2*B00*dbeta*dq0*kappa*q0 - 2*B01*dalpha*dq0*kappa*q1 - 2*B01*dalpha*dq1*kappa*q0 - 2*B01*dbeta*dq0*kappa*q1 - 2*B01*dbeta*dq1*kappa*q0 - 2*B11*dalpha*dq1*kappa*q1 - 2*B11*dbeta*dq1*kappa*q1 - 2*C00*LR*dalpha*dq0*kappa*mR*q0 - 2*C00*LR*dbeta*dq0*kappa*mR*q0 - 1/2*C00*g0*kappa*mR*x103*x13 + C00*x117*x19 - 2*C01*LR*dalpha*dq0*kappa*mR*q1 - 2*C01*LR*dalpha*dq1*kappa*mR*q0 - 2*C01*LR*dbeta*dq0*kappa*mR*q1 - 2*C01*LR*dbeta*dq1*kappa*mR*q0 - C01*g0*kappa*mR*q0*q1*x103 - 2*C11*LR*dalpha*dq1*kappa*mR*q1 - 2*C11*LR*dbeta*dq1*kappa*mR*q1 - 1/2*C11*g0*kappa*mR*x103*x16 + C11*x120*x20 + E000*x117 + E011*x118 + E100*x119 + E111*x120 - S0*g0*q0*x106 - S1*g0*q1*x106 - g0*mR*q0*t0*x106 - g0*mR*q1*t1*x106 + s0*x104 + x104*x11 + x104*x121 + x118*x91 + x119*x80 + x122*x124 + x122*x126 + x122*x128 + x122*x130 + x122*x148 + x124*x125 + x125*x126 + x125*x128 + x125*x130 + x125*x148 + x131*x133 + x131*x139 + x131*x146 + x131*x153 + x131*x155 + x131*x163 + x131*x167 + x131*x170 + x131*x176 + x133*x134 + x134*x139 + x134*x146 + x134*x152 + x134*x153 + x134*x155 + x134*x163 + x134*x167 + x134*x170 + x134*x174 + x134*x176 + x135*x136 + x135*x140 + x135*x151 + x135*x154 + x135*x160 + x135*x165 + x135*x166 + x135*x173 + x135*x178 + x136*x137 + x137*x140 + x137*x151 + x137*x154 + x137*x160 + x137*x165 + x137*x166 + x137*x173 + x137*x178 + x141*x143 + x141*x168 + x144*x145 + x144*x169 + x149*x150 + x149*x172 + x156*x157 + x156*x158 + x157*x171 + x158*x171 + x159*x30 + x161*x30
    x180 = dalpha**2
    x181 = x180*x8
    x182 = dbeta*x122
    x183 = E011*x24
    x184 = x125*x183
    x185 = E100*x142
    x186 = dq1*x145
    x187 = B00*x69
    x188 = q0*x31
    x189 = x107*x69
    x190 = x107*x24
    x191 = x141*x34*x6
    x192 = x144*x39
    x193 = x142*x80
    x194 = x109*x42
    x195 = x110*x42
    x196 = x110*x39
    x197 = x44*x69
    x198 = x180*x24
    x199 = x101*x33
    x200 = x180*x2
    x201 = x200*x69
    x202 = x200*x24
    x203 = (1/2)*x133
    x204 = (1/2)*x139
    x205 = q0*x86
    x206 = x109*x39
    x207 = C11*x22
    x208 = mR*x59
    x209 = (3/2)*x180
    x210 = (3/2)*x101
    x211 = (1/2)*x152
    x212 = (1/2)*x167
    x213 = (1/2)*x153
    x214 = q0*x88
    x215 = (1/2)*x174
    x216 = B11*x24
    x217 = B01*x69
    x218 = q0*x29
    x219 = x24*x45
    x220 = x24*x91
    x221 = (1/2)*x136
    x222 = (1/2)*x140
    x223 = (1/2)*x151
    x224 = (1/2)*x166
    x225 = (1/2)*x154
    x226 = (1/2)*x173
    _m0_0 = -A00*x15 - A01*x2*x25 - A11*x18 + J1 - S0*x9 + m2*x0 + m3*x0 + mR*x0 - 2*x10 + 2*x12 - x15*x22 - x18*x23 - x19*x9 - x2*x25*x26 - 2*x21 + 2*x3 + x5 + x64
    _m1_0 = -S0*q0*x8 - q0*x19*x8 - x10 + x12 - x2*x66 - x2*x68 - x2*x71 - x2*x72 - x2*x73 - x2*x74 - x21 + x3 + (1/2)*x5 + x64
    _m1_1 = x64
    _m2_0 = -A00*x77 - A01*x78 - x22*x77 - x26*x78 + x75 + x76 + x84
    _m2_1 = x84
    _m2_2 = D0000*x46 + JR*r0**2 + M00 + x31 + x40*x6 + x50*x6 + x53*x60 + x86 + x88
    _m3_0 = -A01*x77 - A11*x78 - x23*x78 - x26*x77 + x89 + x90 + x93
    _m3_1 = x93
    _m3_2 = D0011*x94 + D0101*x94 + M01 + r1*x79 + x29 + x59*x97 + x62*x97 + x95 + x96 + x98 + x99
    _m3_3 = D1111*x85 + JR*r1**2 + M11 + x100*x6 + x32 + x39*x52*x6 + x47 + x55*x87 + x61
    _f0 = 2*A00*a1*dalpha*dq0*kappa*q0*x1 + 2*A00*a1*dbeta*dq0*kappa*q0*x1 + A00*a1*kappa*x109*x7 - A00*x114 + 2*A01*a1*dalpha*dq0*kappa*q1*x1 + 2*A01*a1*dalpha*dq1*kappa*q0*x1 + 2*A01*a1*dbeta*dq0*kappa*q1*x1 + 2*A01*a1*dbeta*dq1*kappa*q0*x1 + 2*A01*a1*dq0*dq1*kappa*x7 - A01*x116 + 2*A11*a1*dalpha*dq1*kappa*q1*x1 + 2*A11*a1*dbeta*dq1*kappa*q1*x1 + A11*a1*kappa*x110*x7 - A11*x115 + 2*C00*a1*dalpha*dq0*kappa*mR*q0*x1 + 2*C00*a1*dbeta*dq0*kappa*mR*q0*x1 + C00*a1*kappa*mR*x109*x7 + 2*C01*a1*dalpha*dq0*kappa*mR*q1*x1 + 2*C01*a1*dalpha*dq1*kappa*mR*q0*x1 + 2*C01*a1*dbeta*dq0*kappa*mR*q1*x1 + 2*C01*a1*dbeta*dq1*kappa*mR*q0*x1 + 2*C01*a1*dq0*dq1*kappa*mR*x7 + 2*C11*a1*dalpha*dq1*kappa*mR*q1*x1 + 2*C11*a1*dbeta*dq1*kappa*mR*q1*x1 + C11*a1*kappa*mR*x110*x7 + 2*LR*a1*dalpha*dbeta*mR*x7 + LR*a1*mR*x101*x7 + 2*S0*a1*dalpha*dbeta*q0*x1 + 2*S0*a1*dalpha*dq0*x7 + 2*S0*a1*dbeta*dq0*x7 + S0*a1*q0*x1*x101 + 2*S1*a1*dalpha*dbeta*q1*x1 + 2*S1*a1*dalpha*dq1*x7 + 2*S1*a1*dbeta*dq1*x7 + S1*a1*q1*x1*x101 + a1*a2*dalpha*dbeta*m2*x7 + (1/2)*a1*a2*m2*x101*x7 + 2*a1*dalpha*dbeta*mR*q0*t0*x1 + 2*a1*dalpha*dbeta*mR*q1*t1*x1 + 2*a1*dalpha*dbeta*s0*x7 + 2*a1*dalpha*dq0*mR*t0*x7 + 2*a1*dalpha*dq1*mR*t1*x7 + 2*a1*dbeta*dq0*mR*t0*x7 + 2*a1*dbeta*dq1*mR*t1*x7 + a1*mR*q0*t0*x1*x101 + a1*mR*q1*t1*x1*x101 + a1*s0*x101*x7 - g0*m1l1*math.cos(alpha) - m2*x105 - m2*x108 - m3*x105 - m3*x108 - mR*x105 - mR*x108 - x111*x66 - x111*x68 - x111*x71 - x111*x72 - x111*x73 - x111*x74 - x114*x22 - x115*x23 - x116*x26 - x179
    _f1 = (1/2)*A00*a1*kappa*x13*x180*x7 + A01*a1*kappa*q0*q1*x180*x7 + (1/2)*A11*a1*kappa*x16*x180*x7 + (1/2)*C00*a1*kappa*mR*x13*x180*x7 + C01*a1*kappa*mR*q0*q1*x180*x7 + (1/2)*C11*a1*kappa*mR*x16*x180*x7 - c*dbeta - q0*x180*x75 - q0*x180*x76 - q1*x180*x89 - q1*x180*x90 - s0*x180*x8 - x11*x181 - x121*x181 - x179
    _f2 = A00*x189 - A00*x201 + A01*x190 - A01*x202 - B00*x112*x142 - D0000*x194 - D0001*x191 - D0011*x195 - D0101*x192 - D0111*x196 - K00*q0 - K01*q1 - S0*x104 - S0*x181 - d0*dq0 + dq1*x184 + x101*x123 - x101*x187 + x101*x188 - x101*x197 + x101*x203 + x101*x204 + x101*x205 + x101*x211 + x101*x212 + x101*x213 + x101*x214 + x101*x215 + x101*x27 - x101*x28 + x101*x30 - x104*x19 - x109*x40 + x112*x133 + x112*x139 - x112*x142*x44 + x112*x146 + x112*x152 + x112*x153 + x112*x155 + x112*x163 + x112*x167 + x112*x174 + x112*x176 + x112*x6*x88 - x122*x186 + x123*x180 + x123*x182 - x125*x186 + x135*x143 + x135*x168 - x135*x185 - x135*x193 + x137*x143 + x137*x168 - x137*x185 - x137*x193 - x157*x169 + x157*x183 + x157*x24*x91 - x158*x169 + x158*x24*x91 + x162*x209 + x162*x210 + x175*x209 + x175*x210 - x180*x187 + x180*x188 - x180*x197 + x180*x203 + x180*x204 + x180*x205 + x180*x211 + x180*x212 + x180*x213 + x180*x214 + x180*x215 + x180*x27 - x180*x28 + x180*x30 - x181*x19 - x182*x24*x33 + x182*x27 - x182*x28 + x182*x30 + x189*x22 + x190*x26 - x191*x49 - x192*x208 - x194*x54 - x195*x207 - x196*x52 - x198*x33 - x199*x24 - x201*x22 - x202*x26 - x206*x49
    _f3 = A01*x189 - A01*x201 + A11*x190 - A11*x202 - B01*x112*x142 - D0001*x194 - D0011*x206 - D0101*x191 - D1111*x196 - K01*q0 - K11*q1 - S1*x104 - S1*x181 - d1*dq1 - dq0*x184 - x100*x144 + x101*x127 + x101*x129 + x101*x147 + x101*x156 + x101*x171 - x101*x216 - x101*x217 + x101*x218 - x101*x219 + x101*x221 + x101*x222 + x101*x223 + x101*x224 + x101*x225 + x101*x226 - x104*x20 - x110*x43 + x112*x136 + x112*x140 - x112*x142*x33 + x112*x151 + x112*x154 + x112*x160 + x112*x165 + x112*x166 + x112*x173 + x112*x178 + x127*x180 + x127*x182 + x129*x180 + x129*x182 + x131*x142*x80 - x131*x143 - x131*x168 + x131*x185 + x134*x142*x80 - x134*x143 - x134*x168 + x134*x185 + x145*x159 + x145*x161 + x147*x180 + x147*x182 + x156*x180 + x156*x182 + x159*x169 - x159*x183 - x159*x220 + x161*x169 - x161*x220 + x164*x209 + x164*x210 + x171*x180 + x171*x182 + x177*x209 + x177*x210 - x180*x216 - x180*x217 + x180*x218 + x180*x221 + x180*x222 + x180*x223 + x180*x224 + x180*x225 + x180*x226 - x180*x33*x69 - x181*x20 - x182*x216 - x182*x219 + x189*x26 + x190*x23 - x191*x208 - x192*x52 - x194*x49 - x195*x52 - x196*x56 - x198*x45 - x199*x69 - x201*x26 - x202*x23 - x206*x207
    _f0 = _f0 + u[0] + extra[0]
    _f1 = _f1 + u[1] + extra[1]
    _f2 = _f2 + extra[2]
    _f3 = _f3 + extra[3]
    _d0 = 1.0 if held[0] else _m0_0
    _l1_0 = 0.0 if held[1] or held[0] else (_m1_0) / _d0
    _d1 = 1.0 if held[1] else _m1_1 - _l1_0 * _l1_0 * _d0
    _l2_0 = 0.0 if held[2] or held[0] else (_m2_0) / _d0
    _l2_1 = 0.0 if held[2] or held[1] else (_m2_1 - _l2_0 * _l1_0 * _d0) / _d1
    _d2 = 1.0 if held[2] else _m2_2 - _l2_0 * _l2_0 * _d0 - _l2_1 * _l2_1 * _d1
    _l3_0 = 0.0 if held[3] or held[0] else (_m3_0) / _d0
    _l3_1 = 0.0 if held[3] or held[1] else (_m3_1 - _l3_0 * _l1_0 * _d0) / _d1
    _l3_2 = 0.0 if held[3] or held[2] else (_m3_2 - _l3_0 * _l2_0 * _d0 - _l3_1 * _l2_1 * _d1) / _d2
    _d3 = 1.0 if held[3] else _m3_3 - _l3_0 * _l3_0 * _d0 - _l3_1 * _l3_1 * _d1 - _l3_2 * _l3_2 * _d2
    _z0 = 0.0 if held[0] else _f0
    _z1 = 0.0 if held[1] else _f1 - _l1_0 * _z0
    _z2 = 0.0 if held[2] else _f2 - _l2_0 * _z0 - _l2_1 * _z1
    _z3 = 0.0 if held[3] else _f3 - _l3_0 * _z0 - _l3_1 * _z1 - _l3_2 * _z2
    _x3 = 0.0 if held[3] else _z3 / _d3
    _x2 = 0.0 if held[2] else _z2 / _d2 - _l3_2 * _x3
    _x1 = 0.0 if held[1] else _z1 / _d1 - _l2_1 * _x2 - _l3_1 * _x3
    _x0 = 0.0 if held[0] else _z0 / _d0 - _l1_0 * _x1 - _l2_0 * _x2 - _l3_0 * _x3
    _h0 = (_m0_0 * _x0 + _m1_0 * _x1 + _m2_0 * _x2 + _m3_0 * _x3 - _f0) if held[0] else 0.0
    _h1 = (_m1_0 * _x0 + _m1_1 * _x1 + _m2_1 * _x2 + _m3_1 * _x3 - _f1) if held[1] else 0.0
    _h2 = (_m2_0 * _x0 + _m2_1 * _x1 + _m2_2 * _x2 + _m3_2 * _x3 - _f2) if held[2] else 0.0
    _h3 = (_m3_0 * _x0 + _m3_1 * _x1 + _m3_2 * _x2 + _m3_3 * _x3 - _f3) if held[3] else 0.0
    return (_x0, _x1, _x2, _x3), (_h0, _h1, _h2, _h3)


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
    q1 = Q[3]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    dq1 = dQ[3]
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
    S1 = p[16]
    P0 = p[17]
    P1 = p[18]
    t0 = p[19]
    t1 = p[20]
    r0 = p[21]
    r1 = p[22]
    d0 = p[23]
    d1 = p[24]
    M00 = p[25]
    M01 = p[26]
    M11 = p[27]
    K00 = p[28]
    K01 = p[29]
    K11 = p[30]
    A00 = p[31]
    A01 = p[32]
    A11 = p[33]
    B00 = p[34]
    B01 = p[35]
    B11 = p[36]
    C00 = p[37]
    C01 = p[38]
    C11 = p[39]
    D0000 = p[40]
    D0001 = p[41]
    D0011 = p[42]
    D0101 = p[43]
    D0111 = p[44]
    D1111 = p[45]
    E000 = p[46]
    E001 = p[47]
    E011 = p[48]
    E100 = p[49]
    E101 = p[50]
    E111 = p[51]
    x0 = a1**2
    x1 = q0**2
    x2 = kappa*x1
    x3 = A00*x2
    x4 = q1**2
    x5 = kappa*x4
    x6 = A11*x5
    x7 = A01*q1
    x8 = 2*kappa
    x9 = q0*x8
    x10 = C00*mR
    x11 = x10*x2
    x12 = C11*mR
    x13 = x12*x5
    x14 = C01*mR
    x15 = q1*x14
    x16 = 2*LR*mR + a2*m2 + 2*s0 - x11 - x13 - x15*x9 - x3 - x6 - x7*x9
    x17 = math.cos(beta)
    x18 = a1*x17
    x19 = mR*t0
    x20 = q0*x19
    x21 = mR*t1
    x22 = q1*x21
    x23 = S0*q0 + S1*q1 + x20 + x22
    x24 = math.sin(beta)
    x25 = a1*x24
    x26 = x23*x25
    x27 = M01*q1
    x28 = 2*x27
    x29 = t1*x20
    x30 = 2*x29
    x31 = mR*t0**2
    x32 = mR*t1**2
    x33 = LR*mR
    x34 = kappa*q0
    x35 = kappa**2
    x36 = (1/4)*x35
    x37 = q0**4*x36
    x38 = q1**4*x36
    x39 = D0001*q1
    x40 = q0**3*x35
    x41 = D0111*q0
    x42 = q1**3*x35
    x43 = C00*x33
    x44 = C11*x33
    x45 = x1*x35
    x46 = D0101*x45
    x47 = q1*x10
    x48 = C01*x47
    x49 = C01*x12
    x50 = q0*x49
    x51 = C00**2
    x52 = mR*x51
    x53 = C11**2
    x54 = mR*x53
    x55 = (1/2)*x45
    x56 = x4*x55
    x57 = C01**2
    x58 = mR*x45
    x59 = x57*x58
    x60 = -B00*x2 - B01*q1*x9 - B11*x5 - 2*C01*q1*x33*x34 + C11*x10*x56 + D0000*x37 + D0011*x56 + D1111*x38 + J2 + JR + LR**2*mR + M00*x1 + M11*x4 + (1/4)*a2**2*m2 + q0*x28 + q1*x30 + s00 + x1*x31 - x2*x43 + x32*x4 + x37*x52 + x38*x54 + x39*x40 + x4*x46 + x4*x59 + x40*x48 + x41*x42 + x42*x50 - x44*x5
    x61 = -LR*mR - 1/2*a2*m2 - s0 + (1/2)*x11 + (1/2)*x13 + x15*x34 + (1/2)*x3 + x34*x7 + (1/2)*x6
    x62 = -x61
    x63 = S0 + x19
    x64 = q0*x10
    x65 = A00*q0 + x15 + x64 + x7
    x66 = kappa*x25
    x67 = JR*r0
    x68 = E100*q1
    x69 = (1/2)*x2
    x70 = (1/2)*x5
    x71 = C00*x22
    x72 = C00*x19*x69 + C01*x21*x5 - C11*x19*x70 + E000*x69 - E011*x70 + E101*x5 + P0 + t0*x33 + x34*x68 + x34*x71 + x67
    x73 = x35*x4
    x74 = q0*x35
    x75 = 2*x74
    x76 = q1*x35
    x77 = C01*x64
    x78 = mR*x73
    x79 = S1 + x21
    x80 = q1*x12
    x81 = A01*q0 + A11*q1 + q0*x14 + x80
    x82 = E011*q0
    x83 = kappa*q1
    x84 = C11*x20
    x85 = C00*x21
    x86 = C01*x19*x2 + C11*x21*x70 + E001*x2 - E100*x69 + E111*x70 + JR*r1 + P1 + t1*x33 - x69*x85 + x82*x83 + x83*x84
    x87 = t1*x19
    x88 = D0011*q0
    x89 = D0101*q1
    x90 = C11*x64
    x91 = C01*x10
    x92 = mR*q0
    x93 = x57*x92
    x94 = D0111*q1
    x95 = C01*x80
    x96 = dbeta**2
    x97 = x18*x23
    x98 = dq0**2
    x99 = kappa*(C00*x20 + E000*q0 + x68 + x71)
    x100 = dq1**2
    x101 = kappa*(C11*x22 + E111*q1 + x82 + x84)
    x102 = M00*q0
    x103 = q1*x87
    x104 = q0*x31
    x105 = D0000*x40
    x106 = D0111*x42
    x107 = x73*x88
    x108 = x39*x45
    x109 = D0101*q0
    x110 = x109*x73
    x111 = x42*x49
    x112 = x40*x52
    x113 = x73*x90
    x114 = x45*x48
    x115 = x73*x93
    x116 = -2*B00*kappa*q0 - 2*B01*kappa*q1 - 2*C00*LR*kappa*mR*q0 - 2*C01*LR*kappa*mR*q1 + 2*x102 + 2*x103 + 2*x104 + x105 + x106 + x107 + 3*x108 + 2*x110 + x111 + x112 + x113 + 3*x114 + 2*x115 + x28
    x117 = dq0*(2*a1*kappa*x17*x65 + 2*a1*x24*x63 - x116)
    x118 = M01*q0
    x119 = M11*q1
    x120 = q1*x32
    x121 = D0001*x40
    x122 = D1111*x42
    x123 = D0011*q1
    x124 = x123*x45
    x125 = x45*x89
    x126 = x41*x73
    x127 = x40*x91
    x128 = x42*x54
    x129 = C11*x47
    x130 = x50*x73
    x131 = mR*q1
    x132 = x131*x57
    x133 = x132*x45
    x134 = -2*B01*kappa*q0 - 2*B11*kappa*q1 - 2*C01*LR*kappa*mR*q0 - 2*C11*LR*kappa*mR*q1 + 2*x118 + 2*x119 + 2*x120 + x121 + x122 + x124 + 2*x125 + 3*x126 + x127 + x128 + x129*x45 + 3*x130 + 2*x133 + x30
    x135 = dq1*(2*a1*kappa*x17*x81 + 2*a1*x24*x79 - x134)
    x136 = C01*x22 + E101*q1
    x137 = x8*(C01*x20 + E001*q0 + x136)
    x138 = dq0*dq1
    x139 = m2 + m3 + mR
    x140 = alpha + beta
    x141 = g0*math.cos(x140)
    x142 = math.sin(x140)
    x143 = g0*x142
    x144 = x141*x61 + x143*x23
    x145 = dalpha**2
    x146 = -dq0*x116
    x147 = -dq1*x134
    x148 = C01*x33
    x149 = -B00*x34 - B01*x83 + x102 + x103 + x104 + (1/2)*x105 + (1/2)*x106 + (1/2)*x107 + (3/2)*x108 + x110 + (1/2)*x111 + (1/2)*x112 + (1/2)*x113 + (3/2)*x114 + x115 - x148*x83 + x27 - x34*x43
    x150 = x35*x98
    x151 = x94 + x95
    x152 = x100*x35
    x153 = -C01*mR*q0*t0 - C11*mR*q1*t0 - E001*q0 - E011*q1 + E100*q0 + q0*x85 + x136
    x154 = -x153
    x155 = D0001*q0 + x77
    x156 = 2*x138*x35
    x157 = -B01*x34 - B11*x83 + x118 + x119 + x120 + (1/2)*x121 + (1/2)*x122 + (1/2)*x124 + x125 + (3/2)*x126 + (1/2)*x127 + (1/2)*x128 + x129*x55 + (3/2)*x130 + x133 - x148*x34 + x29 - x44*x83
    _m0_0 = J1 + m2*x0 + m3*x0 + mR*x0 + x16*x18 - 2*x26 + x60
    _m1_0 = x18*x62 - x26 + x60
    _m1_1 = x60
    _m2_0 = x18*x63 - x65*x66 + x72
    _m2_1 = x72
    _m2_2 = D0000*x45 + D0101*x73 + JR*r0**2 + M00 + x31 + x39*x75 + x51*x58 + x57*x78 + 2*x76*x77
    _m3_0 = x18*x79 - x66*x81 + x86
    _m3_1 = x86
    _m3_2 = D0001*x45 + D0111*x73 + M01 + r1*x67 + x45*x91 + x49*x73 + x74*x89 + x76*x88 + x76*x90 + x76*x93 + x87
    _m3_3 = D1111*x73 + JR*r1**2 + M11 + x32 + x46 + x53*x78 + x59 + x75*x94 + x75*x95
    _f0 = dalpha*dbeta*(x16*x25 + 2*x97) + dalpha*x117 + dalpha*x135 + dbeta*x117 + dbeta*x135 - g0*m1l1*math.cos(alpha) + x100*(-x101 + x66*(A11 + x12)) + x138*(-x137 + x25*x8*(A01 + x14)) - x139*x141*x18 - x139*x143*x25 + x144 + x96*(x25*x62 + x97) + x98*(x66*(A00 + x10) - x99)
    _f1 = -c*dbeta + dalpha*x146 + dalpha*x147 + dbeta*x146 + dbeta*x147 - x100*x101 - x137*x138 + x144 + x145*(a1*x24*x61 - x97) - x98*x99
    _f2 = -K00*q0 - K01*q1 - d0*dq0 + dalpha*dbeta*x116 + 2*dalpha*dq1*kappa*x154 + 2*dbeta*dq1*kappa*x154 + g0*kappa*x142*x65 - x141*x63 + x145*(-kappa*x18*x65 + x149 - x25*x63) + x149*x96 - x150*(D0000*q0 + x39 + x48 + x51*x92) - x152*(x151 + x88 + x90) - x156*(x132 + x155 + x89)
    _f3 = -K01*q0 - K11*q1 - d1*dq1 + dalpha*dbeta*x134 + 2*dalpha*dq0*kappa*x153 + 2*dbeta*dq0*kappa*x153 + g0*kappa*x142*x81 - x141*x79 + x145*(-kappa*x18*x81 + x157 - x25*x79) - x150*(x123 + x129 + x155) - x152*(D1111*q1 + x131*x53 + x41 + x50) - x156*(x109 + x151 + x93) + x157*x96
    _f0 = _f0 + u[0] + extra[0]
    _f1 = _f1 + u[1] + extra[1]
    _f2 = _f2 + extra[2]
    _f3 = _f3 + extra[3]
    _d0 = 1.0 if held[0] else _m0_0
    _l1_0 = 0.0 if held[1] or held[0] else (_m1_0) / _d0
    _d1 = 1.0 if held[1] else _m1_1 - _l1_0 * _l1_0 * _d0
    _l2_0 = 0.0 if held[2] or held[0] else (_m2_0) / _d0
    _l2_1 = 0.0 if held[2] or held[1] else (_m2_1 - _l2_0 * _l1_0 * _d0) / _d1
    _d2 = 1.0 if held[2] else _m2_2 - _l2_0 * _l2_0 * _d0 - _l2_1 * _l2_1 * _d1
    _l3_0 = 0.0 if held[3] or held[0] else (_m3_0) / _d0
    _l3_1 = 0.0 if held[3] or held[1] else (_m3_1 - _l3_0 * _l1_0 * _d0) / _d1
    _l3_2 = 0.0 if held[3] or held[2] else (_m3_2 - _l3_0 * _l2_0 * _d0 - _l3_1 * _l2_1 * _d1) / _d2
    _d3 = 1.0 if held[3] else _m3_3 - _l3_0 * _l3_0 * _d0 - _l3_1 * _l3_1 * _d1 - _l3_2 * _l3_2 * _d2
    _z0 = 0.0 if held[0] else _f0
    _z1 = 0.0 if held[1] else _f1 - _l1_0 * _z0
    _z2 = 0.0 if held[2] else _f2 - _l2_0 * _z0 - _l2_1 * _z1
    _z3 = 0.0 if held[3] else _f3 - _l3_0 * _z0 - _l3_1 * _z1 - _l3_2 * _z2
    _x3 = 0.0 if held[3] else _z3 / _d3
    _x2 = 0.0 if held[2] else _z2 / _d2 - _l3_2 * _x3
    _x1 = 0.0 if held[1] else _z1 / _d1 - _l2_1 * _x2 - _l3_1 * _x3
    _x0 = 0.0 if held[0] else _z0 / _d0 - _l1_0 * _x1 - _l2_0 * _x2 - _l3_0 * _x3
    _h0 = (_m0_0 * _x0 + _m1_0 * _x1 + _m2_0 * _x2 + _m3_0 * _x3 - _f0) if held[0] else 0.0
    _h1 = (_m1_0 * _x0 + _m1_1 * _x1 + _m2_1 * _x2 + _m3_1 * _x3 - _f1) if held[1] else 0.0
    _h2 = (_m2_0 * _x0 + _m2_1 * _x1 + _m2_2 * _x2 + _m3_2 * _x3 - _f2) if held[2] else 0.0
    _h3 = (_m3_0 * _x0 + _m3_1 * _x1 + _m3_2 * _x2 + _m3_3 * _x3 - _f3) if held[3] else 0.0
    return (_x0, _x1, _x2, _x3), (_h0, _h1, _h2, _h3)


@numba.njit(cache=True)
def energies(Q, dQ, p):
    """[T_arm, T_grip, T_shaft, T_head, U_gravity, U_strain] (J)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    q1 = Q[3]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    dq1 = dQ[3]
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
    S1 = p[16]
    P0 = p[17]
    P1 = p[18]
    t0 = p[19]
    t1 = p[20]
    r0 = p[21]
    r1 = p[22]
    M00 = p[25]
    M01 = p[26]
    M11 = p[27]
    K00 = p[28]
    K01 = p[29]
    K11 = p[30]
    A00 = p[31]
    A01 = p[32]
    A11 = p[33]
    B00 = p[34]
    B01 = p[35]
    B11 = p[36]
    C00 = p[37]
    C01 = p[38]
    C11 = p[39]
    D0000 = p[40]
    D0001 = p[41]
    D0011 = p[42]
    D0101 = p[43]
    D0111 = p[44]
    D1111 = p[45]
    E000 = p[46]
    E001 = p[47]
    E011 = p[48]
    E100 = p[49]
    E101 = p[50]
    E111 = p[51]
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
    x13 = dq0*dq1
    x14 = P0*dq0
    x15 = P1*dq1
    x16 = dq0**2
    x17 = (1/2)*x16
    x18 = dq1**2
    x19 = (1/2)*x18
    x20 = q0**2
    x21 = M00*x20
    x22 = q0*q1
    x23 = M01*x22
    x24 = q1**2
    x25 = M11*x24
    x26 = 2*x2
    x27 = dalpha*x11
    x28 = dq0*x27
    x29 = dq1*x27
    x30 = s0*x11
    x31 = dalpha*kappa
    x32 = dq1*x31
    x33 = E011*x22
    x34 = dbeta*kappa
    x35 = dq1*x34
    x36 = dq0*x31
    x37 = E100*x22
    x38 = dq0*x34
    x39 = E001*x20
    x40 = E101*x24
    x41 = kappa*x2
    x42 = x22*x41
    x43 = 2*x42
    x44 = B00*x20
    x45 = x0*x22
    x46 = B01*kappa
    x47 = x22*x3
    x48 = B11*x24
    x49 = (1/2)*x20
    x50 = E000*x49
    x51 = (1/2)*x24
    x52 = E011*x51
    x53 = E100*x49
    x54 = E111*x51
    x55 = kappa**2
    x56 = x13*x22*x55
    x57 = S0*q0
    x58 = a1*math.sin(beta)
    x59 = x2*x58
    x60 = S1*q1
    x61 = kappa*x1
    x62 = kappa*x4
    x63 = D0001*x55
    x64 = x13*x20
    x65 = x16*x22
    x66 = D0111*x55
    x67 = x13*x24
    x68 = x18*x22
    x69 = x0*x58
    x70 = x36*x58
    x71 = q0*x70
    x72 = q1*x70
    x73 = x32*x58
    x74 = q0*x73
    x75 = q1*x73
    x76 = q0**4
    x77 = D0000*x76
    x78 = x55*x6
    x79 = q1**4
    x80 = D1111*x79
    x81 = q0**3*q1
    x82 = x63*x81
    x83 = q0*q1**3
    x84 = x66*x83
    x85 = A01*x11
    x86 = x55*x8
    x87 = x55*x9
    x88 = x17*x55
    x89 = x20*x88
    x90 = D0101*x24
    x91 = x19*x55
    x92 = x20*x91
    x93 = x24*x91
    x94 = A00*x49
    x95 = x11*x41
    x96 = kappa*x45
    x97 = x51*x95
    x98 = x11*x61
    x99 = x20*x98
    x100 = x24*x98
    x101 = x20*x55
    x102 = x101*x90
    x103 = D0011*x24
    x104 = x2*x55
    x105 = x104*x49
    x106 = (1/4)*x101
    x107 = x103*x106
    x108 = JR*dalpha
    x109 = dq0*r0
    x110 = dq1*r1
    x111 = JR*dbeta
    x112 = LR*mR
    x113 = dalpha*x112
    x114 = dq0*t0
    x115 = dq1*t1
    x116 = dbeta*x112
    x117 = mR*t0
    x118 = t1*x117
    x119 = LR**2*mR
    x120 = x11*x112
    x121 = mR*t1
    x122 = mR*t0**2
    x123 = mR*t1**2
    x124 = x121*x36
    x125 = C00*x22
    x126 = x121*x38
    x127 = x117*x32
    x128 = C11*x22
    x129 = x117*x35
    x130 = x122*x20
    x131 = x123*x24
    x132 = C01*x24
    x133 = C01*x20
    x134 = q0*x117
    x135 = q1*t1
    x136 = mR*x135
    x137 = C01*x112
    x138 = C00*x20
    x139 = x112*x41
    x140 = C00*x49
    x141 = x117*x36
    x142 = x121*x32
    x143 = x117*x38
    x144 = x121*x35
    x145 = C11*x24
    x146 = C11*x51
    x147 = C00*mR
    x148 = C01*mR
    x149 = C11*mR
    x150 = x112*x61
    x151 = x112*x62
    x152 = C01*x55
    x153 = x147*x152
    x154 = x149*x152
    x155 = C01**2*mR
    x156 = x11*x148
    x157 = C01*x104
    x158 = x147*x49
    x159 = C00**2*mR
    x160 = x159*x76
    x161 = C11**2*mR
    x162 = x161*x79
    x163 = x155*x24
    x164 = x153*x81
    x165 = x154*x83
    x166 = x101*x163
    x167 = x145*x147
    x168 = x106*x167
    x169 = alpha + beta
    x170 = g0*math.sin(x169)
    x171 = g0*math.cos(x169)
    x172 = m2*x170
    x173 = mR*x171
    x174 = x11*x170
    x175 = x171*x58
    x176 = kappa*x170
    x177 = x176*x22
    x178 = x176*x51
    _r0 = J1*x1
    _r1 = J2*x1 + J2*x2 + J2*x4 + a2*x1*x12 + m2*x7 + x10*x12*x2 + x5*x6 + x5*x8 + x5*x9
    _r2 = -A00*x71 - A00*x99 - A01*x72 - A01*x74 - A11*x100 - A11*x75 - A11*x97 - B01*x43 + D0000*x89 + D0011*x56 + D0101*x56 + D0101*x92 + D1111*x93 + M00*x17 + M01*x13 + M11*x19 + S0*x28 + S1*x29 + dalpha*x14 + dalpha*x15 + dbeta*x14 + dbeta*x15 + m3*x7 + s00*x1 + s00*x2 + s00*x4 + x0*x107 + x0*x23 + x0*x30 + x1*x102 + x1*x21 + x1*x25 + x1*x82 + x1*x84 + x102*x2 + x102*x4 + x103*x105 + x107*x3 + x2*x21 + x2*x25 + x2*x30 + x2*x82 + x2*x84 + x21*x4 + x23*x26 + x23*x3 + x25*x4 + x32*x33 + x32*x39 - x32*x53 + x32*x54 + x33*x35 + x35*x39 - x35*x53 + x35*x54 + x36*x37 + x36*x40 + x36*x50 - x36*x52 + x37*x38 + x38*x40 + x38*x50 - x38*x52 + x4*x82 + x4*x84 - x41*x44 - x41*x48 - x42*x85 - x44*x61 - x44*x62 - x45*x46 - x46*x47 - x48*x61 - x48*x62 - x57*x59 - x57*x69 - x59*x60 - x60*x69 + x63*x64 + x63*x65 + x66*x67 + x66*x68 + x77*x78 + x77*x86 + x77*x87 + x78*x80 + x80*x86 + x80*x87 - x85*x96 + x88*x90 - x94*x95
    _r3 = C11*x147*x56 + JR*r0**2*x17 + JR*r0*r1*x13 + JR*r1**2*x19 + JR*x1 + JR*x2 + JR*x4 - kappa*x137*x47 + mR*x7 + x0*x120 + x0*x168 + x1*x119 + x1*x130 + x1*x131 + x1*x164 + x1*x165 + x1*x166 - x100*x149 + x105*x167 + x108*x109 + x108*x110 + x109*x111 + x110*x111 + x113*x114 + x113*x115 + x114*x116 + x115*x116 + x117*x28 + x118*x13 + x118*x22*x26 + x118*x45 + x118*x47 + x119*x2 + x119*x4 + x120*x2 + x121*x29 + x122*x17 + x123*x19 + x124*x125 + x124*x132 + x125*x126 + x126*x132 + x127*x128 + x127*x133 + x128*x129 + x129*x133 + x130*x2 + x130*x4 + x131*x2 + x131*x4 - x134*x59 - x134*x69 - x136*x59 - x136*x69 - x137*x43 - x137*x96 - x138*x139 - x138*x150 - x138*x151 - x139*x145 + x140*x141 - x140*x142 + x140*x143 - x140*x144 - x141*x146 + x142*x146 - x143*x146 + x144*x146 - x145*x150 - x145*x151 + x147*x157*x81 - x147*x71 - x147*x99 - x148*x72 - x148*x74 + x149*x157*x83 - x149*x75 - x149*x97 + x153*x64 + x153*x65 + x154*x67 + x154*x68 + x155*x56 + x155*x92 - x156*x42 - x156*x96 - x158*x95 + x159*x89 + x160*x78 + x160*x86 + x160*x87 + x161*x93 + x162*x78 + x162*x86 + x162*x87 + x163*x88 + x164*x4 + x165*x4 + x166*x2 + x166*x4 + x168*x3
    _r4 = -A01*x177 - A11*x178 + g0*m1l1*math.sin(alpha) - m2*x175 + m3*x174 - m3*x175 + mR*x174 + s0*x170 + x10*x172 + x11*x172 + x112*x170 + x134*x171 + x135*x173 - x148*x177 - x149*x178 - x158*x176 + x171*x57 + x171*x60 - x173*x58 - x176*x94
    _r5 = K00*x49 + K01*x22 + K11*x51
    return _r0, _r1, _r2, _r3, _r4, _r5


@numba.njit(cache=True)
def dissipation_power(Q, dQ, p):
    """2 x Rayleigh's function: the power dissipated (W)."""
    dbeta = dQ[1]
    dq0 = dQ[2]
    dq1 = dQ[3]
    c = p[10]
    d0 = p[23]
    d1 = p[24]
    _r0 = c*dbeta**2 + d0*dq0**2 + d1*dq1**2
    return _r0


@numba.njit(cache=True, inline="always")
def head_position(Q, p):
    """Club head X, Y (m)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    q1 = Q[3]
    a1 = p[1]
    LR = p[8]
    t0 = p[19]
    t1 = p[20]
    x0 = alpha + beta
    x1 = math.cos(x0)
    x2 = math.sin(x0)
    x3 = a1*math.sin(beta)
    x4 = a1*math.cos(beta)
    x5 = q0*t0
    x6 = q1*t1
    _r0 = LR*x1 + x1*x4 + x2*x3 - x2*x5 - x2*x6
    _r1 = LR*x2 - x1*x3 + x1*x5 + x1*x6 + x2*x4
    return _r0, _r1


@numba.njit(cache=True, inline="always")
def head_velocity(Q, dQ, p):
    """Club head VX, VY (m/s)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    q1 = Q[3]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    dq1 = dQ[3]
    a1 = p[1]
    LR = p[8]
    t0 = p[19]
    t1 = p[20]
    x0 = alpha + beta
    x1 = math.sin(x0)
    x2 = LR*x1
    x3 = dq0*t0
    x4 = dq1*t1
    x5 = math.cos(x0)
    x6 = dalpha*x5
    x7 = q0*t0
    x8 = q1*t1
    x9 = dbeta*x5
    x10 = math.cos(beta)
    x11 = a1*dalpha
    x12 = x1*x11
    x13 = math.sin(beta)
    x14 = LR*x5
    x15 = dalpha*x1
    x16 = dbeta*x1
    _r0 = a1*dalpha*x13*x5 - dalpha*x2 - dbeta*x2 - x1*x3 - x1*x4 - x10*x12 - x6*x7 - x6*x8 - x7*x9 - x8*x9
    _r1 = dalpha*x14 + dbeta*x14 + x10*x11*x5 + x12*x13 - x15*x7 - x15*x8 - x16*x7 - x16*x8 + x3*x5 + x4*x5
    return _r0, _r1


@numba.njit(cache=True, inline="always")
def head_acceleration(Q, dQ, ddQ, p):
    """Club head AX, AY (m/s^2)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    q1 = Q[3]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    dq1 = dQ[3]
    ddalpha = ddQ[0]
    ddbeta = ddQ[1]
    ddq0 = ddQ[2]
    ddq1 = ddQ[3]
    a1 = p[1]
    LR = p[8]
    t0 = p[19]
    t1 = p[20]
    x0 = alpha + beta
    x1 = math.sin(x0)
    x2 = LR*x1
    x3 = q0*t0
    x4 = math.cos(x0)
    x5 = ddalpha*x4
    x6 = q1*t1
    x7 = ddbeta*x4
    x8 = dalpha**2
    x9 = LR*x4
    x10 = dbeta**2
    x11 = 2*dalpha
    x12 = dbeta*x11
    x13 = math.cos(beta)
    x14 = x11*x4
    x15 = dq0*t0
    x16 = dq1*t1
    x17 = 2*dbeta
    x18 = x17*x4
    x19 = math.sin(beta)
    x20 = x1*x8
    x21 = a1*x13
    x22 = x4*x8
    x23 = ddalpha*x1
    x24 = ddbeta*x1
    x25 = x1*x11
    x26 = x1*x17
    x27 = x10*x4
    x28 = x12*x4
    _r0 = -a1*ddalpha*x1*x13 + a1*ddalpha*x19*x4 - a1*x19*x20 + 2*dalpha*dbeta*q0*t0*x1 + 2*dalpha*dbeta*q1*t1*x1 - ddalpha*x2 - ddbeta*x2 - ddq0*t0*x1 - ddq1*t1*x1 + q0*t0*x1*x10 + q0*t0*x1*x8 + q1*t1*x1*x10 + q1*t1*x1*x8 - x10*x9 - x12*x9 - x14*x15 - x14*x16 - x15*x18 - x16*x18 - x21*x22 - x3*x5 - x3*x7 - x5*x6 - x6*x7 - x8*x9
    _r1 = LR*ddalpha*x4 + LR*ddbeta*x4 + a1*ddalpha*x1*x19 + a1*ddalpha*x13*x4 + a1*x19*x4*x8 + ddq0*t0*x4 + ddq1*t1*x4 - x10*x2 - x12*x2 - x15*x25 - x15*x26 - x16*x25 - x16*x26 - x2*x8 - x20*x21 - x22*x3 - x22*x6 - x23*x3 - x23*x6 - x24*x3 - x24*x6 - x27*x3 - x27*x6 - x28*x3 - x28*x6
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
    q1 = Q[3]
    a1 = p[1]
    a2 = p[5]
    LR = p[8]
    t0 = p[19]
    t1 = p[20]
    x0 = a1*math.cos(alpha)
    x1 = a1*math.sin(alpha)
    x2 = alpha + beta
    x3 = math.cos(x2)
    x4 = math.sin(x2)
    x5 = a1*math.sin(beta)
    x6 = a1*math.cos(beta)
    x7 = q0*t0
    x8 = q1*t1
    _r0 = 0.0
    _r1 = 0.0
    _r2 = x0
    _r3 = x1
    _r4 = a2*x3 + x0
    _r5 = a2*x4 + x1
    _r6 = LR*x3 + x3*x6 + x4*x5 - x4*x7 - x4*x8
    _r7 = LR*x4 - x3*x5 + x3*x7 + x3*x8 + x4*x6
    return _r0, _r1, _r2, _r3, _r4, _r5, _r6, _r7


@numba.njit(cache=True)
def extras(Q, p):
    """Named extra quantities: tip_deflection_m, tip_foreshortening_m."""
    q0 = Q[2]
    q1 = Q[3]
    t0 = p[19]
    t1 = p[20]
    C00 = p[37]
    C01 = p[38]
    C11 = p[39]
    _r0 = q0*t0 + q1*t1
    _r1 = (1/2)*C00*q0**2 + C01*q0*q1 + (1/2)*C11*q1**2
    return _r0, _r1


@numba.njit(cache=True)
def wrist_force(Q, dQ, ddQ, p):
    """Force of the arm on the club at the wrist, X and Y (N): the club's momentum rate plus its weight."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    q1 = Q[3]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    dq1 = dQ[3]
    ddalpha = ddQ[0]
    ddbeta = ddQ[1]
    ddq0 = ddQ[2]
    ddq1 = ddQ[3]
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
    S1 = p[16]
    t0 = p[19]
    t1 = p[20]
    A00 = p[31]
    A01 = p[32]
    A11 = p[33]
    C00 = p[37]
    C01 = p[38]
    C11 = p[39]
    x0 = alpha + beta
    x1 = math.sin(x0)
    x2 = s0*x1
    x3 = LR*mR
    x4 = ddalpha*x1
    x5 = math.cos(x0)
    x6 = 2*x5
    x7 = dalpha*x6
    x8 = S0*dq0
    x9 = dbeta*x6
    x10 = S0*q0
    x11 = x10*x5
    x12 = S1*dq1
    x13 = S1*q1
    x14 = x13*x5
    x15 = m2*x4
    x16 = (1/2)*a2
    x17 = ddbeta*x1
    x18 = m2*x16
    x19 = s0*x5
    x20 = dalpha*dbeta
    x21 = 2*x20
    x22 = mR*x1
    x23 = dalpha**2
    x24 = dbeta**2
    x25 = x1*x23
    x26 = x1*x24
    x27 = kappa*x5
    x28 = ddq0*x27
    x29 = A00*q0
    x30 = A01*q1
    x31 = ddq1*x27
    x32 = A01*q0
    x33 = 2*dq0
    x34 = dq1*x33
    x35 = A01*x34
    x36 = A11*q1
    x37 = x3*x5
    x38 = x1*x21
    x39 = math.sin(beta)
    x40 = ddalpha*x39
    x41 = a1*x5
    x42 = m2*x41
    x43 = m3*x41
    x44 = mR*x5
    x45 = a1*x44
    x46 = a2*m2*x20
    x47 = dalpha*x44
    x48 = t0*x33
    x49 = 2*dq1
    x50 = t1*x49
    x51 = dbeta*x44
    x52 = q0*t0
    x53 = ddalpha*x44
    x54 = q1*t1
    x55 = ddbeta*x44
    x56 = kappa*x4
    x57 = q0*x30
    x58 = kappa*x1
    x59 = ddbeta*x58
    x60 = dq0**2
    x61 = A00*x60
    x62 = dq1**2
    x63 = A11*x62
    x64 = x18*x5
    x65 = math.cos(beta)
    x66 = a1*x65
    x67 = x4*x66
    x68 = mR*x25
    x69 = mR*x26
    x70 = dalpha*x58
    x71 = x29*x33
    x72 = dbeta*x58
    x73 = x30*x33
    x74 = x32*x49
    x75 = x36*x49
    x76 = mR*x28
    x77 = C00*q0
    x78 = C01*q1
    x79 = mR*x31
    x80 = C01*q0
    x81 = mR*x27
    x82 = C01*x34
    x83 = C11*q1
    x84 = x21*x22
    x85 = mR*x4
    x86 = kappa*x85
    x87 = q0*x78
    x88 = kappa*x22
    x89 = ddbeta*x88
    x90 = q0**2
    x91 = A00*x90
    x92 = (1/2)*x91
    x93 = q1**2
    x94 = A11*x93
    x95 = (1/2)*x94
    x96 = C00*x60
    x97 = C11*x62
    x98 = x20*x27
    x99 = x27*x57
    x100 = dalpha*x88
    x101 = x33*x77
    x102 = dbeta*x88
    x103 = x33*x78
    x104 = x49*x80
    x105 = x49*x83
    x106 = a1*x39
    x107 = m2*x25
    x108 = x23*x65
    x109 = C00*x90
    x110 = (1/2)*x109
    x111 = C11*x93
    x112 = (1/2)*x111
    x113 = x20*x81
    x114 = x81*x87
    x115 = x27*x92
    x116 = x27*x95
    x117 = x110*x81
    x118 = x112*x81
    x119 = 2*x1
    x120 = x119*x8
    x121 = x119*x12
    x122 = ddq0*x58
    x123 = ddq1*x58
    x124 = ddbeta*x22
    x125 = dalpha*x22
    x126 = dbeta*x22
    x127 = ddq0*x88
    x128 = ddq1*x88
    x129 = x44*x52
    x130 = x44*x54
    x131 = x27*x71
    x132 = dalpha*x27
    x133 = dbeta*x27
    x134 = x101*x81
    x135 = dalpha*x81
    x136 = dbeta*x81
    _r0 = -S0*ddq0*x1 - S1*ddq1*x1 - ddalpha*x11 - ddalpha*x14 - ddalpha*x2 - ddbeta*x1*x3 - ddbeta*x11 - ddbeta*x14 - ddbeta*x2 - ddq0*t0*x22 - ddq1*t1*x22 - m3*x106*x25 - m3*x67 - mR*x67 + x10*x25 + x10*x26 + x10*x38 + x100*x101 + x100*x103 + x100*x104 + x100*x105 + x101*x102 + x102*x103 + x102*x104 + x102*x105 - x106*x107 - x106*x68 - x108*x42 - x108*x43 - x108*x45 + x109*x113 + x110*x86 + x110*x89 + x111*x113 + x112*x86 + x112*x89 + x114*x21 + x114*x23 + x114*x24 + x115*x23 + x115*x24 + x116*x23 + x116*x24 + x117*x23 + x117*x24 + x118*x23 + x118*x24 - x12*x7 - x12*x9 + x13*x25 + x13*x26 + x13*x38 - x15*x16 - x15*x66 - x17*x18 - x19*x21 - x19*x23 - x19*x24 - x21*x37 + x21*x99 - x23*x37 - x23*x64 + x23*x99 - x24*x37 - x24*x64 + x24*x99 - x27*x35 - x27*x61 - x27*x63 - x28*x29 - x28*x30 - x3*x4 - x31*x32 - x31*x36 + x40*x42 + x40*x43 + x40*x45 - x46*x5 - x47*x48 - x47*x50 - x48*x51 - x50*x51 - x52*x53 - x52*x55 + x52*x68 + x52*x69 + x52*x84 - x53*x54 - x54*x55 + x54*x68 + x54*x69 + x54*x84 + x56*x57 + x56*x92 + x56*x95 + x57*x59 + x59*x92 + x59*x95 - x7*x8 + x70*x71 + x70*x73 + x70*x74 + x70*x75 + x71*x72 + x72*x73 + x72*x74 + x72*x75 - x76*x77 - x76*x78 - x79*x80 - x79*x83 - x8*x9 - x81*x82 - x81*x96 - x81*x97 + x86*x87 + x87*x89 + x91*x98 + x94*x98
    _r1 = A00*dalpha*dbeta*kappa*x1*x90 + (1/2)*A00*kappa*x1*x23*x90 + (1/2)*A00*kappa*x1*x24*x90 + 2*A01*dalpha*dbeta*kappa*q0*q1*x1 + A01*kappa*q0*q1*x1*x23 + A01*kappa*q0*q1*x1*x24 + A11*dalpha*dbeta*kappa*x1*x93 + (1/2)*A11*kappa*x1*x23*x93 + (1/2)*A11*kappa*x1*x24*x93 + C00*dalpha*dbeta*kappa*mR*x1*x90 + (1/2)*C00*kappa*mR*x1*x23*x90 + (1/2)*C00*kappa*mR*x1*x24*x90 + 2*C01*dalpha*dbeta*kappa*mR*q0*q1*x1 + C01*kappa*mR*q0*q1*x1*x23 + C01*kappa*mR*q0*q1*x1*x24 + C11*dalpha*dbeta*kappa*mR*x1*x93 + (1/2)*C11*kappa*mR*x1*x23*x93 + (1/2)*C11*kappa*mR*x1*x24*x93 + LR*ddalpha*mR*x5 + LR*ddbeta*mR*x5 + S0*ddq0*x5 + S1*ddq1*x5 + a1*ddalpha*m2*x1*x39 + a1*ddalpha*m2*x5*x65 + a1*ddalpha*m3*x1*x39 + a1*ddalpha*m3*x5*x65 + a1*ddalpha*mR*x1*x39 + a1*ddalpha*mR*x5*x65 + a1*m2*x23*x39*x5 + a1*m3*x23*x39*x5 + a1*mR*x23*x39*x5 + (1/2)*a2*ddalpha*m2*x5 + (1/2)*a2*ddbeta*m2*x5 - dalpha*x120 - dalpha*x121 - dalpha*x131 - dalpha*x134 - dbeta*x120 - dbeta*x121 - dbeta*x131 - dbeta*x134 + ddalpha*s0*x5 - ddalpha*x114 - ddalpha*x115 - ddalpha*x116 - ddalpha*x117 - ddalpha*x118 - ddalpha*x99 + ddbeta*s0*x5 - ddbeta*x114 - ddbeta*x115 - ddbeta*x116 - ddbeta*x117 - ddbeta*x118 - ddbeta*x99 + ddq0*mR*t0*x5 + ddq1*mR*t1*x5 + g0*m2 + g0*m3 + g0*mR - m3*x25*x66 - x1*x46 - x10*x17 - x10*x4 - x103*x135 - x103*x136 - x104*x135 - x104*x136 - x105*x135 - x105*x136 - x107*x66 - x11*x21 - x11*x23 - x11*x24 - x122*x29 - x122*x30 - x123*x32 - x123*x36 - x124*x52 - x124*x54 - x125*x48 - x125*x50 - x126*x48 - x126*x50 - x127*x77 - x127*x78 - x128*x80 - x128*x83 - x129*x21 - x129*x23 - x129*x24 - x13*x17 - x13*x4 - x130*x21 - x130*x23 - x130*x24 - x132*x73 - x132*x74 - x132*x75 - x133*x73 - x133*x74 - x133*x75 - x14*x21 - x14*x23 - x14*x24 - x18*x25 - x18*x26 - x2*x21 - x2*x23 - x2*x24 - x25*x3 - x26*x3 - x3*x38 - x35*x58 - x52*x85 - x54*x85 - x58*x61 - x58*x63 - x66*x68 - x82*x88 - x88*x96 - x88*x97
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
