"""Reconstruction: orbit generation, per-view depth, fusion, multi-view registration, meshing, export.

Light to import (no Open3D here): the command options in ``recon.jobs`` are read when the command line is
parsed. The modules that use Open3D turn its C++ warnings (PoissonRecon's "bad data", ICP's mutual-filter
fallback) off when they import it.
"""
