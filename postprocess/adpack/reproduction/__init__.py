"""adpack's runs against the seed paper's numbers (issue 26): runs grouped into cases (:mod:`.runs`), P(f) and Z
pooled over runs (:mod:`.pooled`), the seed's checkable numbers evaluated (:mod:`.checks`) and written as the
table of ``docs/reproduction.md`` (:mod:`.tables`).

The command lines are ``bench/seed_checks.py`` and ``bench/pooled_forces.py``.
"""
