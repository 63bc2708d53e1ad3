"""Reconstruction: orbit generation, per-view depth, fusion, multi-view registration, meshing, export."""

import open3d as _o3d

# Open3D's C++ warnings (PoissonRecon's "bad data", ICP's mutual-filter fallback) are noise for users.
_o3d.utility.set_verbosity_level(_o3d.utility.VerbosityLevel.Error)
