"""P(f) exponents of several packings pooled (docs/notes/reproduction-findings.md, finding 11; seed Table III).

Each run's live contacts (final_contacts.dump) are normalised by that run's own mean force, f = |F| / <|F|>
(seed §3.4), separately for the normal and the tangential force; the normalised forces of all runs are then
pooled and fitted with adpack's estimator (postprocess/adpack/analysis/forces.py: P(f) ∝ f^θ e^{-βf}, θ on
0 < f <= 0.5, β on f >= 1.5, maximum likelihood, bootstrap errors). One packing of N = 1000 has a few hundred
contacts; the seed fits thousands.

    .venv/bin/python bench/pooled_forces.py RUN_DIR [RUN_DIR ...] [--bootstrap 200] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from adpack.analysis.forces import fit_exponents
from adpack.readers.contacts import read_last_contact_frame

SEED_EXPONENTS = {"normal": (0.879, 0.839), "tangential": (0.848, 0.888)}  # seed §3.4 (θ, β)


def normalised_forces(run: Path) -> dict[str, np.ndarray]:
    """|F| / <|F|> of the live contacts of one run, normal and tangential."""
    path = run / "final_contacts.dump"
    if not path.is_file():
        raise SystemExit(f"pooled_forces: {run} has no final_contacts.dump (not a finished deposition run folder)")
    frame = read_last_contact_frame(path)
    alive = frame.alive()
    out = {}
    for kind, column in (("normal", "normal_force"), ("tangential", "tangential_force")):
        values = np.abs(frame.quantities[column][alive])
        values = values[values > 0]
        out[kind] = values / values.mean() if values.size else values
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path, help="deposition run folders")
    parser.add_argument("--bootstrap", type=int, default=200, help="bootstrap resamples (default 200)")
    parser.add_argument("--json", type=Path, help="also write the numbers here")
    args = parser.parse_args(argv)
    pooled: dict[str, list[np.ndarray]] = {"normal": [], "tangential": []}
    for run in args.runs:
        for kind, values in normalised_forces(run).items():
            pooled[kind].append(values)
    result = {"runs": [str(r) for r in args.runs]}
    for kind, parts in pooled.items():
        forces = np.concatenate(parts)
        fit = fit_exponents(forces, normalise=False, n_bootstrap=args.bootstrap, seed=1)
        theta_seed, beta_seed = SEED_EXPONENTS[kind]
        result[kind] = {
            "n_forces": int(forces.size),
            "theta": fit.theta,
            "theta_error": fit.theta_error_bootstrap,
            "beta": fit.beta,
            "beta_error": fit.beta_error_bootstrap,
            "seed_theta": theta_seed,
            "seed_beta": beta_seed,
        }
        print(
            f"{kind:10s} {forces.size:6d} forces from {len(parts)} runs: "
            f"theta {fit.theta:.3f} +- {fit.theta_error_bootstrap:.3f} (seed {theta_seed}), "
            f"beta {fit.beta:.3f} +- {fit.beta_error_bootstrap:.3f} (seed {beta_seed})"
        )
    if args.json:
        args.json.write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
