"""pc4novis: one photo of an object -> novel views -> a dense coloured point cloud (and mesh).

The repository's root is the ``pc4novis`` package (``setup.cfg``: ``package_dir``),
so its parts install as ``pc4novis.nvs`` (the paper's model), ``pc4novis.recon``
(orbit, fusion, meshing, export) and ``pc4novis.apps`` (command line, web app),
with the shipped ``weights/`` and example images as package data, and nothing
with a generic name lands at the top of site-packages.
"""

import os

PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


def shipped(*parts: str) -> str:
    """The path of a file shipped with the package, e.g. ``shipped("weights", "matte.safetensors")``."""
    return os.path.join(PACKAGE_DIR, *parts)
