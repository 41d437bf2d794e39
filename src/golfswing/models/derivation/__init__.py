"""Symbolic derivation of the flexible-shaft model and generation of its numeric code.

``lagrangian.derive(n_modes)`` builds the equations with sympy;
``codegen.generate(n_modes)`` prints them as a numba module (committed under
``golfswing.models.generated``).  Regenerate with
``python -m golfswing.models.derivation``.
"""
