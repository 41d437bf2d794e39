"""The ``golfswing`` command: a thin shell over :mod:`golfswing.api`."""
