"""The training camera's numbers (docs/camera.md), without importing torch: option defaults read them."""

DEFAULT_FOV_DEG = 40.0  # vertical field of view, degrees
DEFAULT_DISTANCE = 3.0  # camera distance to the object's centre, object units (the object lies in the unit sphere)
PAPER_AZIMUTHS = tuple(range(0, 360, 20))  # the paper's rendered views: every 20 degrees ...
PAPER_ELEVATIONS = (0, 10, 20)  # ... at these elevations (degrees)
