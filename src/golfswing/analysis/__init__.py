"""Analyses of swings: impact criteria, energy, sweeps and scaling."""

from golfswing.analysis.criteria import CRITERIA, Criterion, get_criterion
from golfswing.analysis.energy import EnergySummary

__all__ = ["CRITERIA", "Criterion", "EnergySummary", "get_criterion"]
