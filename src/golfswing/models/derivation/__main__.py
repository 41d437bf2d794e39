"""Regenerate the committed numeric modules: ``python -m golfswing.models.derivation``."""

from golfswing.models.derivation.codegen import write_committed

for path in write_committed():
    print(f"wrote {path}")
