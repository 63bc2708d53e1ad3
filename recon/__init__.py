"""Reconstruction stages: fusion and metrics now; orbit generation, meshing, export next (reconstruction issue)."""
