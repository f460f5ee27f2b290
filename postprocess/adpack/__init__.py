"""adpack: run adhesive DEM scenes in LAMMPS and analyse their dumps.

The library is organised one module per job (readers, each analysis, plotting,
scene running); :mod:`adpack.cli` is a thin command line over it.
"""

__version__ = "0.1.0"
