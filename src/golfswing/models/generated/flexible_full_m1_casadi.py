"""Flexible-shaft swing, 1 mode, full kinetic energy, CasADi expressions: GENERATED, DO NOT EDIT.

Written by golfswing.models.derivation.codegen from the sympy derivation in golfswing.models.derivation.flexible;
regenerate with `python -m golfswing.models.derivation`.
Q = [alpha, beta, q_1..q_m] (rad, rad, m); the head is the centre of eqs 3-33, 3-34, 3-36;
points are the shoulder, wrist, the shaft's clamp at the grip's end and the head centre.
p is ordered as PARAMETER_NAMES, u as ACTUATOR_NAMES.
"""

# ruff: noqa
import casadi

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


def mass_matrix(Q, p):
    """M(Q), n x n."""
    beta = Q[1]
    q0 = Q[2]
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
    P0 = p[16]
    t0 = p[17]
    r0 = p[18]
    M00 = p[20]
    A00 = p[22]
    B00 = p[23]
    C00 = p[24]
    D0000 = p[25]
    E000 = p[26]
    x0 = a1**2
    x1 = a1*casadi.cos(beta)
    x2 = s0*x1
    x3 = a2*m2*x1
    x4 = a1*q0*casadi.sin(beta)
    x5 = S0*x4
    x6 = LR*mR
    x7 = x1*x6
    x8 = q0**2
    x9 = kappa*x8
    x10 = x1*x9
    x11 = mR*t0
    x12 = x11*x4
    x13 = C00*mR
    x14 = mR*t0**2
    x15 = kappa**2
    x16 = D0000*x15
    x17 = (1/4)*q0**4
    x18 = C00**2*mR*x15
    x19 = -B00*x9 - C00*x6*x9 + J2 + JR + LR**2*mR + M00*x8 + (1/4)*a2**2*m2 + s00 + x14*x8 + x16*x17 + x17*x18
    x20 = (1/2)*x9
    x21 = x1*x20
    x22 = kappa*x4
    x23 = C00*x11*x20 + E000*x20 + JR*r0 + P0 + t0*x6
    m00 = -A00*x10 + J1 + m2*x0 + m3*x0 + mR*x0 - x10*x13 - 2*x12 + x19 + 2*x2 + x3 - 2*x5 + 2*x7
    m01 = -A00*x21 - x12 - x13*x21 + x19 + x2 + (1/2)*x3 - x5 + x7
    m02 = -A00*x22 + S0*x1 + x1*x11 - x13*x22 + x23
    m11 = x19
    m12 = x23
    m22 = JR*r0**2 + M00 + x14 + x16*x8 + x18*x8
    return casadi.vertcat(casadi.horzcat(m00, m01, m02), casadi.horzcat(m01, m11, m12), casadi.horzcat(m02, m12, m22))


def forces(Q, dQ, p):
    """f(Q, dQ): generalized forces without the actuators (M ddQ = f + B u)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    dalpha = dQ[0]
    dbeta = dQ[1]
    dq0 = dQ[2]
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
    t0 = p[17]
    d0 = p[19]
    M00 = p[20]
    K00 = p[21]
    A00 = p[22]
    B00 = p[23]
    C00 = p[24]
    D0000 = p[25]
    E000 = p[26]
    x0 = dalpha*dq0
    x1 = 2*M00*q0
    x2 = x0*x1
    x3 = dbeta*dq0
    x4 = x1*x3
    x5 = kappa*q0
    x6 = B00*x5
    x7 = 2*x6
    x8 = alpha + beta
    x9 = casadi.cos(x8)
    x10 = g0*x9
    x11 = s0*x10
    x12 = dq0**2
    x13 = x12*x5
    x14 = E000*x13
    x15 = S0*q0
    x16 = casadi.sin(x8)
    x17 = g0*x16
    x18 = dbeta**2
    x19 = casadi.sin(beta)
    x20 = a1*x19
    x21 = s0*x20
    x22 = 2*x0
    x23 = S0*x20
    x24 = 2*x3
    x25 = dalpha*dbeta
    x26 = 2*x25
    x27 = m2*x20
    x28 = mR*x10
    x29 = LR*x28
    x30 = m2*x10
    x31 = (1/2)*a2
    x32 = x30*x31
    x33 = A00*kappa
    x34 = x12*x20
    x35 = mR*x20
    x36 = LR*x18
    x37 = a1*casadi.cos(beta)
    x38 = x15*x37
    x39 = t0**2
    x40 = mR*q0
    x41 = 2*x39*x40
    x42 = x0*x41
    x43 = x3*x41
    x44 = t0*x40
    x45 = t0*x35
    x46 = C00*mR
    x47 = LR*x46
    x48 = x22*x5
    x49 = x24*x5
    x50 = t0*x13*x46
    x51 = x37*x44
    x52 = A00*x37
    x53 = q0**3
    x54 = kappa**2
    x55 = D0000*x54
    x56 = x53*x55
    x57 = x0*x56
    x58 = x3*x56
    x59 = x17*x20
    x60 = x46*x5
    x61 = x37*x60
    x62 = q0**2
    x63 = (1/2)*x62
    x64 = x33*x63
    x65 = x25*x62
    x66 = C00*kappa
    x67 = x63*x66
    x68 = C00**2
    x69 = x54*x68
    x70 = mR*x53*x69
    x71 = x0*x70
    x72 = x3*x70
    x73 = dalpha**2
    x74 = x20*x73
    x75 = mR*x74
    x76 = x5*x73
    x77 = x37*x76
    _r0 = LR*x26*x35 + a2*x25*x27 - g0*m1l1*casadi.cos(alpha) + kappa*x34*x46 - m2*x59 - m3*x10*x37 - m3*x59 + x0*x7 + x10*x64 - x11 - x14 + x15*x17 - x17*x35 + x17*x44 - x18*x20*x64 + x18*x21 + x18*x27*x31 - x18*x35*x67 + x18*x38 + x18*x51 - x2 - x20*x33*x65 + x21*x26 + x22*x23 + x22*x45 + x22*x61 + x23*x24 + x24*x45 + x24*x61 + x26*x38 + x26*x51 - x28*x37 + x28*x67 - x29 + x3*x7 - x30*x37 - x32 + x33*x34 + x35*x36 - x35*x65*x66 - x4 - x42 - x43 + x47*x48 + x47*x49 + x48*x52 + x49*x52 - x50 - x57 - x58 - x71 - x72
    _r1 = (1/2)*A00*a1*kappa*x19*x62*x73 + (1/2)*A00*g0*kappa*x62*x9 + 2*B00*dalpha*dq0*kappa*q0 + 2*B00*dbeta*dq0*kappa*q0 + 2*C00*LR*dalpha*dq0*kappa*mR*q0 + 2*C00*LR*dbeta*dq0*kappa*mR*q0 + (1/2)*C00*a1*kappa*mR*x19*x62*x73 + (1/2)*C00*g0*kappa*mR*x62*x9 - LR*x75 + S0*g0*q0*x16 - c*dbeta + g0*mR*q0*t0*x16 - m2*x31*x74 - x11 - x14 - x2 - x21*x73 - x29 - x32 - x38*x73 - x4 - x42 - x43 - x50 - x51*x73 - x57 - x58 - x71 - x72
    _r2 = A00*g0*kappa*q0*x16 - A00*x77 + C00*g0*kappa*mR*q0*x16 + D0000*dalpha*dbeta*x53*x54 + (1/2)*D0000*x18*x53*x54 + (1/2)*D0000*x53*x54*x73 - K00*q0 + 2*M00*dalpha*dbeta*q0 + M00*q0*x18 + M00*q0*x73 - S0*x10 - S0*x74 - d0*dq0 + 2*dalpha*dbeta*mR*q0*x39 + dalpha*dbeta*mR*x53*x54*x68 + mR*q0*x18*x39 + mR*q0*x39*x73 + (1/2)*mR*x18*x53*x54*x68 + (1/2)*mR*x53*x54*x68*x73 - q0*x12*x55 - t0*x28 - t0*x75 - x12*x40*x69 - x18*x6 - x25*x7 - x26*x47*x5 - x36*x60 - x46*x77 - x47*x76 - x6*x73
    return casadi.vertcat(_r0, _r1, _r2)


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
    x11 = a1*casadi.cos(beta)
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
    x27 = a1*casadi.sin(beta)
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
    x58 = g0*casadi.sin(x57)
    x59 = g0*casadi.cos(x57)
    x60 = m2*x58
    x61 = mR*x59
    x62 = x11*x58
    x63 = x27*x59
    x64 = x23*x58
    _r0 = J1*x1
    _r1 = J2*x1 + J2*x2 + J2*x4 + a2*x1*x12 + m2*x7 + x10*x12*x2 + x5*x6 + x5*x8 + x5*x9
    _r2 = -A00*x37 + M00*x14 + S0*x18 + dalpha*x13 + dbeta*x13 + m3*x7 + s00*x1 + s00*x2 + s00*x4 + x0*x19 - x0*x28 + x1*x16 + x16*x2 + x16*x4 + x17*x24 + x19*x2 - x2*x21 - x2*x28 - x20*x29 - x21*x4 + x24*x25 - x27*x30*x31 - x30*x38 + x34*x36 + x35*x6 + x35*x8 + x35*x9
    _r3 = JR*r0**2*x14 + JR*x1 + JR*x2 + JR*x4 - mR*x38*x50 + mR*x7 + x0*x43 - x0*x49 + x1*x42 + x14*x45 + x17*x39 + x17*x41 + x17*x53 + x18*x44 + x2*x42 + x2*x43 + x2*x46 - x2*x49 - x2*x52 + x25*x39 + x25*x41 + x25*x53 + x29*x45 - x29*x51 - x31*x48*x50 + x36*x55 - x37*x54 + x4*x42 + x4*x46 - x4*x52 + x56*x6 + x56*x8 + x56*x9
    _r4 = -A00*x64 + g0*m1l1*casadi.sin(alpha) - m2*x63 + m3*x62 - m3*x63 + mR*x62 + s0*x58 + x10*x60 + x11*x60 + x26*x59 - x27*x61 + x40*x58 + x47*x61 - x54*x64
    _r5 = K00*x22
    return casadi.vertcat(_r0, _r1, _r2, _r3, _r4, _r5)


def dissipation_power(Q, dQ, p):
    """2 x Rayleigh's function: the power dissipated (W)."""
    dbeta = dQ[1]
    dq0 = dQ[2]
    c = p[10]
    d0 = p[19]
    _r0 = c*dbeta**2 + d0*dq0**2
    return _r0


def head_position(Q, p):
    """Club head X, Y (m)."""
    alpha = Q[0]
    beta = Q[1]
    q0 = Q[2]
    a1 = p[1]
    LR = p[8]
    t0 = p[17]
    x0 = alpha + beta
    x1 = casadi.cos(x0)
    x2 = casadi.sin(x0)
    x3 = a1*casadi.sin(beta)
    x4 = a1*casadi.cos(beta)
    x5 = q0*t0
    _r0 = LR*x1 + x1*x4 + x2*x3 - x2*x5
    _r1 = LR*x2 - x1*x3 + x1*x5 + x2*x4
    return casadi.vertcat(_r0, _r1)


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
    x1 = casadi.sin(x0)
    x2 = LR*x1
    x3 = dq0*t0
    x4 = casadi.cos(x0)
    x5 = q0*t0
    x6 = x4*x5
    x7 = casadi.cos(beta)
    x8 = a1*dalpha
    x9 = x1*x8
    x10 = casadi.sin(beta)
    x11 = LR*x4
    x12 = x1*x5
    _r0 = a1*dalpha*x10*x4 - dalpha*x2 - dalpha*x6 - dbeta*x2 - dbeta*x6 - x1*x3 - x7*x9
    _r1 = dalpha*x11 - dalpha*x12 + dbeta*x11 - dbeta*x12 + x10*x9 + x3*x4 + x4*x7*x8
    return casadi.vertcat(_r0, _r1)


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
    x1 = casadi.sin(x0)
    x2 = LR*x1
    x3 = casadi.cos(x0)
    x4 = q0*t0
    x5 = x3*x4
    x6 = dalpha**2
    x7 = LR*x3
    x8 = dbeta**2
    x9 = 2*dalpha
    x10 = dbeta*x9
    x11 = casadi.cos(beta)
    x12 = dq0*t0
    x13 = x12*x3
    x14 = 2*dbeta
    x15 = casadi.sin(beta)
    x16 = x1*x6
    x17 = a1*x11
    x18 = x3*x6
    x19 = x1*x4
    x20 = x1*x12
    _r0 = -a1*ddalpha*x1*x11 + a1*ddalpha*x15*x3 - a1*x15*x16 + 2*dalpha*dbeta*q0*t0*x1 - ddalpha*x2 - ddalpha*x5 - ddbeta*x2 - ddbeta*x5 - ddq0*t0*x1 + q0*t0*x1*x6 + q0*t0*x1*x8 - x10*x7 - x13*x14 - x13*x9 - x17*x18 - x6*x7 - x7*x8
    _r1 = LR*ddalpha*x3 + LR*ddbeta*x3 + a1*ddalpha*x1*x15 + a1*ddalpha*x11*x3 + a1*x15*x3*x6 - ddalpha*x19 - ddbeta*x19 + ddq0*t0*x3 - x10*x2 - x10*x5 - x14*x20 - x16*x17 - x18*x4 - x2*x6 - x2*x8 - x20*x9 - x5*x8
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
    a1 = p[1]
    a2 = p[5]
    LR = p[8]
    t0 = p[17]
    x0 = a1*casadi.cos(alpha)
    x1 = a1*casadi.sin(alpha)
    x2 = alpha + beta
    x3 = casadi.cos(x2)
    x4 = casadi.sin(x2)
    x5 = a1*casadi.sin(beta)
    x6 = a1*casadi.cos(beta)
    x7 = q0*t0
    _r0 = 0.0
    _r1 = 0.0
    _r2 = x0
    _r3 = x1
    _r4 = a2*x3 + x0
    _r5 = a2*x4 + x1
    _r6 = LR*x3 + x3*x6 + x4*x5 - x4*x7
    _r7 = LR*x4 - x3*x5 + x3*x7 + x4*x6
    return casadi.vertcat(_r0, _r1, _r2, _r3, _r4, _r5, _r6, _r7)


def extras(Q, p):
    """Named extra quantities: tip_deflection_m, tip_foreshortening_m."""
    q0 = Q[2]
    t0 = p[17]
    C00 = p[24]
    _r0 = q0*t0
    _r1 = (1/2)*C00*q0**2
    return casadi.vertcat(_r0, _r1)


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
    x1 = casadi.sin(x0)
    x2 = s0*x1
    x3 = LR*mR
    x4 = ddalpha*x1
    x5 = casadi.cos(x0)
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
    x32 = casadi.cos(beta)
    x33 = a1*x32
    x34 = x33*x4
    x35 = dq0*x8
    x36 = 2*x35
    x37 = C00*kappa*mR
    x38 = q0*x37
    x39 = x21*x5
    x40 = x29*x37
    x41 = casadi.sin(beta)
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
