"""Reconstruction stages: orbit generation, fusion, meshing, export (see the reconstruction issue)."""
