"""Flexible-shaft swing, 2 modes, full kinetic energy, CasADi expressions: GENERATED, DO NOT EDIT.

Written by golfswing.models.derivation.codegen from the sympy derivation in golfswing.models.derivation.flexible;
regenerate with `python -m golfswing.models.derivation`.
Q = [alpha, beta, q_1..q_m] (rad, rad, m); the head is the centre of eqs 3-33, 3-34, 3-36;
points are the shoulder, wrist, the shaft's clamp at the grip's end and the head centre.
p is ordered as PARAMETER_NAMES, u as ACTUATOR_NAMES.
"""

# ruff: noqa
import casadi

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


def mass_matrix(Q, p):
    """M(Q), n x n."""
    beta = Q[1]
    q0 = Q[2]
    q1 = Q[3]
    J1 = p[0]
    a1 = p[1]
    m2 = p[3]
    J2 = p[4]
    a2 = p[5]
    mR = p[6]
    JR = p[7]
    LR = p[8]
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
    x1 = a1*casadi.cos(beta)
    x2 = s0*x1
    x3 = a2*m2*x1
    x4 = a1*casadi.sin(beta)
    x5 = q0*x4
    x6 = S0*x5
    x7 = q1*x4
    x8 = S1*x7
    x9 = LR*mR
    x10 = x1*x9
    x11 = q0**2
    x12 = kappa*x11
    x13 = x1*x12
    x14 = q1**2
    x15 = kappa*x14
    x16 = x1*x15
    x17 = mR*t0
    x18 = x17*x5
    x19 = mR*t1
    x20 = x19*x7
    x21 = C00*mR
    x22 = C11*mR
    x23 = q0*q1
    x24 = 2*x23
    x25 = kappa*x24
    x26 = A01*x1
    x27 = C01*mR
    x28 = x1*x27
    x29 = t1*x17
    x30 = mR*t0**2
    x31 = mR*t1**2
    x32 = kappa**2
    x33 = (1/4)*x32
    x34 = q0**4*x33
    x35 = q1**4*x33
    x36 = D0001*x32
    x37 = q0**3*q1
    x38 = D0111*x32
    x39 = q0*q1**3
    x40 = x11*x32
    x41 = D0101*x40
    x42 = C00*C01
    x43 = mR*x32
    x44 = x42*x43
    x45 = C01*C11
    x46 = x43*x45
    x47 = C00**2
    x48 = C11**2
    x49 = (1/2)*x14
    x50 = C01**2
    x51 = mR*x40
    x52 = x50*x51
    x53 = C00*C11
    x54 = -B00*x12 - B01*x25 - B11*x15 - C00*x12*x9 - C01*x25*x9 - C11*x15*x9 + D0000*x34 + D0011*x40*x49 + D1111*x35 + J2 + JR + LR**2*mR + M00*x11 + M01*x24 + M11*x14 + (1/4)*a2**2*m2 + mR*x34*x47 + mR*x35*x48 + s00 + x11*x30 + x14*x31 + x14*x41 + x14*x52 + x24*x29 + x36*x37 + x37*x44 + x38*x39 + x39*x46 + x49*x51*x53
    x55 = (1/2)*x12
    x56 = x1*x55
    x57 = (1/2)*x15
    x58 = x1*x57
    x59 = kappa*x23
    x60 = kappa*x5
    x61 = kappa*x7
    x62 = JR*r0
    x63 = C00*x55
    x64 = C11*x57
    x65 = C00*x19*x59 + C01*x15*x19 + E000*x55 - E011*x57 + E100*x59 + E101*x15 + P0 + t0*x9 + x17*x63 - x17*x64 + x62
    x66 = C01*x12*x17 + C11*x17*x59 + E001*x12 + E011*x59 - E100*x55 + E111*x57 + JR*r1 + P1 + t1*x9 - x19*x63 + x19*x64
    x67 = x14*x32
    x68 = mR*x67
    x69 = x23*x32
    x70 = mR*x69
    m00 = -A00*x13 - A11*x16 + J1 + m2*x0 + m3*x0 + mR*x0 + 2*x10 - x13*x21 - x16*x22 - 2*x18 + 2*x2 - 2*x20 - x25*x26 - x25*x28 + x3 + x54 - 2*x6 - 2*x8
    m01 = -A00*x56 - A11*x58 + x10 - x18 + x2 - x20 - x21*x56 - x22*x58 - x26*x59 - x28*x59 + (1/2)*x3 + x54 - x6 - x8
    m02 = -A00*x60 - A01*x61 + S0*x1 + x1*x17 - x21*x60 - x27*x61 + x65
    m03 = -A01*x60 - A11*x61 + S1*x1 + x1*x19 - x22*x61 - x27*x60 + x66
    m11 = x54
    m12 = x65
    m13 = x66
    m22 = D0000*x40 + D0101*x67 + JR*r0**2 + M00 + x24*x36 + x24*x44 + x30 + x47*x51 + x50*x68
    m23 = D0001*x40 + D0011*x69 + D0101*x69 + D0111*x67 + M01 + r1*x62 + x29 + x42*x51 + x45*x68 + x50*x70 + x53*x70
    m33 = D1111*x67 + JR*r1**2 + M11 + x24*x38 + x24*x46 + x31 + x41 + x48*x68 + x52
    return casadi.vertcat(casadi.horzcat(m00, m01, m02, m03), casadi.horzcat(m01, m11, m12, m13), casadi.horzcat(m02, m12, m22, m23), casadi.horzcat(m03, m13, m23, m33))


def forces(Q, dQ, p):
    """f(Q, dQ): generalized forces without the actuators (M ddQ = f + B u)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    q1 = Q[3]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
    dq1 = dQ[3]
    a1 = p[1]
    m1l1 = p[2]
    m2 = p[3]
    a2 = p[5]
    mR = p[6]
    LR = p[8]
    g0 = p[9]
    c = p[10]
    kappa = p[11]
    m3 = p[12]
    s0 = p[13]
    S0 = p[15]
    S1 = p[16]
    t0 = p[19]
    t1 = p[20]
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
    x0 = casadi.sin(beta)
    x1 = dbeta**2
    x2 = alpha + beta
    x3 = casadi.cos(x2)
    x4 = g0*x3
    x5 = m2*x4
    x6 = casadi.cos(beta)
    x7 = a1*x6
    x8 = casadi.sin(x2)
    x9 = g0*x8
    x10 = a1*x0
    x11 = x10*x9
    x12 = mR*x4
    x13 = mR*x9
    x14 = dq0**2
    x15 = dq1**2
    x16 = q0**2
    x17 = A00*x16
    x18 = kappa*x10
    x19 = (1/2)*x1
    x20 = x18*x19
    x21 = q1**2
    x22 = A11*x21
    x23 = dalpha*dbeta
    x24 = x18*x23
    x25 = kappa*q0
    x26 = A01*x25
    x27 = q1*x10*x26
    x28 = mR*x1
    x29 = (1/2)*x28
    x30 = x18*x29
    x31 = C00*mR
    x32 = C01*x25
    x33 = q1*x10*x32
    x34 = C11*mR
    x35 = 2*dalpha
    x36 = dbeta*x35
    x37 = mR*x36
    x38 = x14*x25
    x39 = x15*x25
    x40 = kappa*q1
    x41 = x14*x40
    x42 = x15*x40
    x43 = (1/2)*a2
    x44 = M00*q0
    x45 = dq0*x44
    x46 = 2*dbeta
    x47 = M01*q1
    x48 = dq0*x47
    x49 = M01*q0
    x50 = dq1*x49
    x51 = M11*q1
    x52 = dq1*x51
    x53 = kappa**2
    x54 = q0**3*x53
    x55 = dalpha*x54
    x56 = D0000*dq0
    x57 = dbeta*x54
    x58 = D0001*dq1
    x59 = q1**3*x53
    x60 = dalpha*x59
    x61 = D0111*dq0
    x62 = dbeta*x59
    x63 = D1111*dq1
    x64 = 2*dq0
    x65 = dq1*x25
    x66 = E001*x65
    x67 = dq1*x64
    x68 = E101*x40
    x69 = mR*x35
    x70 = q0*t0**2
    x71 = dq0*x70
    x72 = q1*t1**2
    x73 = dq1*x72
    x74 = mR*x46
    x75 = q0*x21
    x76 = dq0*x75
    x77 = D0011*x53
    x78 = dalpha*x77
    x79 = q1*x16
    x80 = dq1*x79
    x81 = dbeta*x77
    x82 = C00**2
    x83 = mR*x82
    x84 = dq0*x83
    x85 = C11**2
    x86 = mR*x85
    x87 = dq1*x86
    x88 = D0101*x53
    x89 = x35*x88
    x90 = x46*x88
    x91 = q1*t1
    x92 = t0*x91
    x93 = dq0*x92
    x94 = q0*t0
    x95 = t1*x94
    x96 = dq1*x95
    x97 = 3*dalpha
    x98 = D0001*x79
    x99 = x53*x98
    x100 = dq0*x99
    x101 = 3*dbeta
    x102 = dq1*x53
    x103 = D0111*x75
    x104 = x102*x103
    x105 = C01*x31
    x106 = dq1*x105
    x107 = C01*x34
    x108 = dq0*x107
    x109 = C01*t0*x65
    x110 = mR*x67
    x111 = C01*x40
    x112 = t1*x111
    x113 = C01**2
    x114 = x113*x53
    x115 = x114*x69
    x116 = x114*x74
    x117 = C11*x31
    x118 = x117*x53
    x119 = dalpha*x118
    x120 = dbeta*x118
    x121 = x105*x79
    x122 = dq0*x121*x53
    x123 = x107*x75
    x124 = x102*x123
    x125 = -1/2*A00*g0*kappa*x16*x3 - A01*g0*kappa*q0*q1*x3 - 1/2*A11*g0*kappa*x21*x3 - 2*B00*dalpha*dq0*kappa*q0 - 2*B00*dbeta*dq0*kappa*q0 - 2*B01*dalpha*dq0*kappa*q1 - 2*B01*dalpha*dq1*kappa*q0 - 2*B01*dbeta*dq0*kappa*q1 - 2*B01*dbeta*dq1*kappa*q0 - 2*B11*dalpha*dq1*kappa*q1 - 2*B11*dbeta*dq1*kappa*q1 - 2*C00*LR*dalpha*dq0*kappa*mR*q0 - 2*C00*LR*dbeta*dq0*kappa*mR*q0 - 1/2*C00*g0*kappa*mR*x16*x3 - 2*C01*LR*dalpha*dq0*kappa*mR*q1 - 2*C01*LR*dalpha*dq1*kappa*mR*q0 - 2*C01*LR*dbeta*dq0*kappa*mR*q1 - 2*C01*LR*dbeta*dq1*kappa*mR*q0 - C01*g0*kappa*mR*q0*q1*x3 - 2*C11*LR*dalpha*dq1*kappa*mR*q1 - 2*C11*LR*dbeta*dq1*kappa*mR*q1 - 1/2*C11*g0*kappa*mR*x21*x3 + E000*x38 + E011*x39 + E100*x41 + E111*x42 + LR*x12 - S0*g0*q0*x8 - S1*g0*q1*x8 - g0*mR*q0*t0*x8 - g0*mR*q1*t1*x8 + mR*x109*x64 + s0*x4 + t0*x31*x38 + t0*x34*x39 + t1*x31*x41 + t1*x34*x42 + x100*x101 + x100*x97 + x101*x104 + x101*x122 + x101*x124 + x104*x97 + x106*x55 + x106*x57 + x108*x60 + x108*x62 + x110*x112 + x115*x76 + x115*x80 + x116*x76 + x116*x80 + x119*x76 + x119*x80 + x120*x76 + x120*x80 + x122*x97 + x124*x97 + x35*x45 + x35*x48 + x35*x50 + x35*x52 + x43*x5 + x45*x46 + x46*x48 + x46*x50 + x46*x52 + x55*x56 + x55*x58 + x55*x84 + x56*x57 + x57*x58 + x57*x84 + x60*x61 + x60*x63 + x60*x87 + x61*x62 + x62*x63 + x62*x87 + x64*x66 + x67*x68 + x69*x71 + x69*x73 + x69*x93 + x69*x96 + x71*x74 + x73*x74 + x74*x93 + x74*x96 + x76*x78 + x76*x81 + x76*x89 + x76*x90 + x78*x80 + x80*x81 + x80*x89 + x80*x90
    x126 = dalpha**2
    x127 = mR*x126
    x128 = x126*x7
    x129 = x10*x126
    x130 = x127*x7
    x131 = B00*x25
    x132 = B01*x40
    x133 = E011*x40
    x134 = dq1*x133
    x135 = E100*x65
    x136 = dq1*x68
    x137 = x25*x9
    x138 = x40*x9
    x139 = q0*x53
    x140 = x67*x88
    x141 = LR*x36
    x142 = t1*x69
    x143 = C00*x65
    x144 = t1*x74
    x145 = LR*x111
    x146 = dq1*t1*x111
    x147 = C11*x40
    x148 = x147*x69
    x149 = dq1*t0
    x150 = x147*x74
    x151 = x14*x53
    x152 = q0*x151
    x153 = q1*x151
    x154 = x15*x53
    x155 = q0*x154
    x156 = q1*x154
    x157 = dbeta*x55
    x158 = dbeta*x60
    x159 = x10*x127
    x160 = C00*x25
    x161 = LR*x160
    x162 = x128*x40
    x163 = x75*x77
    x164 = (1/2)*x126
    x165 = D0000*x54
    x166 = D0111*x59
    x167 = x126*x88
    x168 = x1*x88
    x169 = 3*x23
    x170 = x36*x88
    x171 = (3/2)*x53
    x172 = x126*x171
    x173 = x1*x171
    x174 = x118*x23
    x175 = (1/2)*x127
    x176 = C01*x175
    x177 = C11*x59
    x178 = C01*x29
    x179 = x169*x53
    x180 = x54*x82
    x181 = x127*x75
    x182 = x114*x28
    x183 = x127*x79
    x184 = C01*x171
    x185 = C00*x184
    x186 = C11*x75
    x187 = C00*x53
    x188 = x186*x187
    x189 = x114*x37
    x190 = B01*x25
    x191 = B11*x40
    x192 = dq0*x35
    x193 = E001*x25
    x194 = dq0*x46
    x195 = E100*x25
    x196 = dq0*x160
    x197 = LR*x32
    x198 = dq0*t0
    x199 = x198*x32
    x200 = dq0*x112
    x201 = LR*x147
    x202 = x77*x79
    x203 = D0001*x54
    x204 = D1111*x59
    x205 = C00*x54
    x206 = x59*x85
    x207 = C11*x187*x79
    _r0 = 2*A00*a1*dalpha*dq0*kappa*q0*x6 + 2*A00*a1*dbeta*dq0*kappa*q0*x6 + A00*a1*kappa*x0*x14 + 2*A01*a1*dalpha*dq0*kappa*q1*x6 + 2*A01*a1*dalpha*dq1*kappa*q0*x6 + 2*A01*a1*dbeta*dq0*kappa*q1*x6 + 2*A01*a1*dbeta*dq1*kappa*q0*x6 + 2*A01*a1*dq0*dq1*kappa*x0 + 2*A11*a1*dalpha*dq1*kappa*q1*x6 + 2*A11*a1*dbeta*dq1*kappa*q1*x6 + A11*a1*kappa*x0*x15 + 2*C00*a1*dalpha*dq0*kappa*mR*q0*x6 + 2*C00*a1*dbeta*dq0*kappa*mR*q0*x6 + C00*a1*kappa*mR*x0*x14 - C00*x16*x30 + 2*C01*a1*dalpha*dq0*kappa*mR*q1*x6 + 2*C01*a1*dalpha*dq1*kappa*mR*q0*x6 + 2*C01*a1*dbeta*dq0*kappa*mR*q1*x6 + 2*C01*a1*dbeta*dq1*kappa*mR*q0*x6 + 2*C01*a1*dq0*dq1*kappa*mR*x0 + 2*C11*a1*dalpha*dq1*kappa*mR*q1*x6 + 2*C11*a1*dbeta*dq1*kappa*mR*q1*x6 + C11*a1*kappa*mR*x0*x15 - C11*x21*x30 + 2*LR*a1*dalpha*dbeta*mR*x0 + LR*a1*mR*x0*x1 + 2*S0*a1*dalpha*dbeta*q0*x6 + 2*S0*a1*dalpha*dq0*x0 + 2*S0*a1*dbeta*dq0*x0 + S0*a1*q0*x1*x6 + 2*S1*a1*dalpha*dbeta*q1*x6 + 2*S1*a1*dalpha*dq1*x0 + 2*S1*a1*dbeta*dq1*x0 + S1*a1*q1*x1*x6 + a1*a2*dalpha*dbeta*m2*x0 + (1/2)*a1*a2*m2*x0*x1 + 2*a1*dalpha*dbeta*mR*q0*t0*x6 + 2*a1*dalpha*dbeta*mR*q1*t1*x6 + 2*a1*dalpha*dbeta*s0*x0 + 2*a1*dalpha*dq0*mR*t0*x0 + 2*a1*dalpha*dq1*mR*t1*x0 + 2*a1*dbeta*dq0*mR*t0*x0 + 2*a1*dbeta*dq1*mR*t1*x0 + a1*mR*q0*t0*x1*x6 + a1*mR*q1*t1*x1*x6 + a1*s0*x0*x1 - g0*m1l1*casadi.cos(alpha) - m2*x11 - m3*x11 - m3*x4*x7 - x1*x27 - x10*x13 - x12*x7 - x125 - x16*x24*x31 - x17*x20 - x17*x24 - x20*x22 - x21*x24*x34 - x22*x24 - x27*x36 - x28*x33 - x33*x37 - x5*x7
    _r1 = (1/2)*A00*a1*kappa*x0*x126*x16 + A01*a1*kappa*q0*q1*x0*x126 + (1/2)*A11*a1*kappa*x0*x126*x21 + (1/2)*C00*a1*kappa*mR*x0*x126*x16 + C01*a1*kappa*mR*q0*q1*x0*x126 + (1/2)*C11*a1*kappa*mR*x0*x126*x21 - LR*x10*x127 - S0*q0*x128 - S1*q1*x128 - c*dbeta - m2*x129*x43 - s0*x10*x126 - x125 - x130*x91 - x130*x94
    _r2 = -A00*x128*x25 + A00*x137 + A01*x138 - A01*x162 - D0000*x152 + D0000*x157 - D0001*x153 - D0011*x155 - D0111*x156 + D0111*x158 - K00*q0 - K01*q1 - S0*x129 - S0*x4 - d0*dq0 - q1*x110*x114 - q1*x140 - t0*x12 - t0*x159 - x1*x131 - x1*x132 + x1*x44 + x1*x47 - x105*x139*x67 - x105*x153 - x107*x156 + x107*x158 + x109*x69 + x109*x74 + x111*x13 - x111*x130 + x114*x181 - x117*x155 + x121*x179 - x126*x131 - x126*x132 + x126*x44 + x126*x47 - x127*x145 - x127*x161 + x127*x70 + x127*x92 + x13*x160 - x130*x160 - x131*x36 - x132*x36 + x134*x35 + x134*x46 - x135*x35 - x135*x46 - x136*x35 - x136*x46 - x139*x58*x64 - x141*x25*x31 - x142*x143 - x143*x144 - x145*x28 - x145*x37 - x146*x69 - x146*x74 + x148*x149 + x149*x150 - x152*x83 + x157*x83 - x161*x28 + x163*x164 + x163*x19 + x163*x23 + x164*x165 + x164*x166 + x165*x19 + x166*x19 + x167*x75 + x168*x75 + x169*x99 + x170*x75 + x172*x98 + x173*x98 + x174*x75 + x175*x180 + x175*x188 + x176*x177 + x177*x178 + x180*x29 + x182*x75 + x183*x185 + x185*x28*x79 + x188*x29 + x189*x75 + x28*x70 + x28*x92 + x35*x66 + x36*x44 + x36*x47 + x37*x70 + x37*x92 + x46*x66
    _r3 = A01*x137 + A11*x138 - A11*x162 + C11*x181*x184 - D0001*x152 + D0001*x157 - D0011*x153 - D0111*x155 - D1111*x156 + D1111*x158 - K01*q0 - K11*q1 - S1*x129 - S1*x4 - d1*dq1 - q0*x140 - 2*q1*x102*x61 - q1*x107*x53*x67 - t1*x12 - t1*x159 - x1*x190 - x1*x191 + x1*x49 + x1*x51 + x103*x172 + x103*x173 + x103*x179 - x105*x152 + x105*x157 - x107*x155 - x110*x113*x139 + x114*x183 - x117*x153 + x123*x179 - x126*x190 - x126*x191 + x126*x49 + x126*x51 - x127*x197 - x127*x201 + x127*x72 + x127*x95 - x128*x26 + x13*x147 + x13*x32 - x130*x147 - x130*x32 - x133*x192 - x133*x194 - x141*x34*x40 + x142*x196 + x144*x196 - x148*x198 - x150*x198 - x156*x86 + x158*x86 + x164*x202 + x164*x203 + x164*x204 + x167*x79 + x168*x79 + x170*x79 + x174*x79 + x175*x206 + x175*x207 + x176*x205 + x178*x205 + x182*x79 + x184*x186*x28 + x189*x79 + x19*x202 + x19*x203 + x19*x204 - x190*x36 - x191*x36 - x192*x193 + x192*x195 + x192*x68 - x193*x194 + x194*x195 + x194*x68 - x197*x28 - x197*x37 - x199*x69 - x199*x74 + x200*x69 + x200*x74 - x201*x28 + x202*x23 + x206*x29 + x207*x29 + x28*x72 + x28*x95 + x36*x49 + x36*x51 + x37*x72 + x37*x95
    return casadi.vertcat(_r0, _r1, _r2, _r3)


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
    x11 = a1*casadi.cos(beta)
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
    x58 = a1*casadi.sin(beta)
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
    x170 = g0*casadi.sin(x169)
    x171 = g0*casadi.cos(x169)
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
    _r4 = -A01*x177 - A11*x178 + g0*m1l1*casadi.sin(alpha) - m2*x175 + m3*x174 - m3*x175 + mR*x174 + s0*x170 + x10*x172 + x11*x172 + x112*x170 + x134*x171 + x135*x173 - x148*x177 - x149*x178 - x158*x176 + x171*x57 + x171*x60 - x173*x58 - x176*x94
    _r5 = K00*x49 + K01*x22 + K11*x51
    return casadi.vertcat(_r0, _r1, _r2, _r3, _r4, _r5)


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
    x1 = casadi.cos(x0)
    x2 = casadi.sin(x0)
    x3 = a1*casadi.sin(beta)
    x4 = a1*casadi.cos(beta)
    x5 = q0*t0
    x6 = q1*t1
    _r0 = LR*x1 + x1*x4 + x2*x3 - x2*x5 - x2*x6
    _r1 = LR*x2 - x1*x3 + x1*x5 + x1*x6 + x2*x4
    return casadi.vertcat(_r0, _r1)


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
    x1 = casadi.sin(x0)
    x2 = LR*x1
    x3 = dq0*t0
    x4 = dq1*t1
    x5 = casadi.cos(x0)
    x6 = dalpha*x5
    x7 = q0*t0
    x8 = q1*t1
    x9 = dbeta*x5
    x10 = casadi.cos(beta)
    x11 = a1*dalpha
    x12 = x1*x11
    x13 = casadi.sin(beta)
    x14 = LR*x5
    x15 = dalpha*x1
    x16 = dbeta*x1
    _r0 = a1*dalpha*x13*x5 - dalpha*x2 - dbeta*x2 - x1*x3 - x1*x4 - x10*x12 - x6*x7 - x6*x8 - x7*x9 - x8*x9
    _r1 = dalpha*x14 + dbeta*x14 + x10*x11*x5 + x12*x13 - x15*x7 - x15*x8 - x16*x7 - x16*x8 + x3*x5 + x4*x5
    return casadi.vertcat(_r0, _r1)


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
    x1 = casadi.sin(x0)
    x2 = LR*x1
    x3 = q0*t0
    x4 = casadi.cos(x0)
    x5 = ddalpha*x4
    x6 = q1*t1
    x7 = ddbeta*x4
    x8 = dalpha**2
    x9 = LR*x4
    x10 = dbeta**2
    x11 = 2*dalpha
    x12 = dbeta*x11
    x13 = casadi.cos(beta)
    x14 = x11*x4
    x15 = dq0*t0
    x16 = dq1*t1
    x17 = 2*dbeta
    x18 = x17*x4
    x19 = casadi.sin(beta)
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
    return casadi.vertcat(_r0, _r1)


def wrist_acceleration(Q, dQ, ddQ, p):
    """Acceleration of the wrist point, X and Y (m/s^2)."""
    alpha = Q[0]
    dalpha = dQ[0]
    ddalpha = ddQ[0]
    a1 = p[1]
    x0 = casadi.sin(alpha)
    x1 = casadi.cos(alpha)
    x2 = a1*dalpha**2
    _r0 = -a1*ddalpha*x0 - x1*x2
    _r1 = a1*ddalpha*x1 - x0*x2
    return casadi.vertcat(_r0, _r1)


def club_angle(Q, p):
    """Absolute angle of the club from +X (rad)."""
    alpha = Q[0]
    beta = Q[1]
    _r0 = alpha + beta
    return _r0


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
    x0 = a1*casadi.cos(alpha)
    x1 = a1*casadi.sin(alpha)
    x2 = alpha + beta
    x3 = casadi.cos(x2)
    x4 = casadi.sin(x2)
    x5 = a1*casadi.sin(beta)
    x6 = a1*casadi.cos(beta)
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
    return casadi.vertcat(_r0, _r1, _r2, _r3, _r4, _r5, _r6, _r7)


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
    return casadi.vertcat(_r0, _r1)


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
    x1 = casadi.sin(x0)
    x2 = s0*x1
    x3 = LR*mR
    x4 = ddalpha*x1
    x5 = casadi.cos(x0)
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
    x39 = casadi.sin(beta)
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
    x65 = casadi.cos(beta)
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
    return casadi.vertcat(_r0, _r1)


def actuation():
    """B as a CasADi matrix: the generalized forces of actuator torques u are B u."""
    return casadi.DM(ACTUATION)


def inverse_dynamics(Q, dQ, ddQ, p):
    """M(Q) ddQ - f(Q, dQ): the generalized forces the actuators and constraints must supply."""
    return casadi.mtimes(mass_matrix(Q, p), ddQ) - forces(Q, dQ, p)


def accelerations(Q, dQ, p, u, held=()):
    """(ddQ, holding torques) for actuator torques u with the coordinates in held held (ddQ = 0 there).

    held is a sequence of coordinate indices fixed when the expression is built (a phase's
    constraint); the holding torques are (M ddQ - f - B u) at the held coordinates, 0 elsewhere.
    """
    held = sorted(set(int(i) for i in held))
    free = [i for i in range(N_DOF) if i not in held]
    M = mass_matrix(Q, p)
    rhs = forces(Q, dQ, p) + casadi.mtimes(actuation(), u)
    ddq_free = casadi.solve(M[free, free], rhs[free])
    parts = []
    k = 0
    for i in range(N_DOF):
        if i in held:
            parts.append(0)
        else:
            parts.append(ddq_free[k])
            k += 1
    ddQ = casadi.vertcat(*parts)
    residual = casadi.mtimes(M, ddQ) - rhs
    hold = casadi.vertcat(*[residual[i] if i in held else 0 for i in range(N_DOF)])
    return ddQ, hold
