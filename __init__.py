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


def _defer_open3d_plotly() -> None:
    """Let ``import open3d`` skip its Plotly / Dash viewer until someone calls it.

    Why: ``open3d/visualization/__init__.py`` imports ``draw_plotly``, which imports Dash and Plotly (Flask and
    more): about half of Open3D's import time (0.4-0.9 s of every command's start-up on 2 cores), for a notebook
    viewer pc4novis never uses. A stand-in module takes its place; its three functions load the real module on
    their first call, so ``open3d.visualization.draw_plotly(...)`` still works. Nothing happens once open3d is
    imported."""
    import sys
    import types

    name = "open3d.visualization.draw_plotly"
    if "open3d" in sys.modules or name in sys.modules:
        return

    def real() -> types.ModuleType:
        import importlib.util

        import open3d.visualization

        mod = sys.modules.get(name)
        if mod is stand_in:
            path = os.path.join(os.path.dirname(open3d.visualization.__file__), "draw_plotly.py")
            spec = importlib.util.spec_from_file_location(name, path)
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
            sys.modules[name] = mod
        return mod

    def deferred(fn: str):
        def call(*args, **kwargs):
            return getattr(real(), fn)(*args, **kwargs)

        call.__name__ = fn
        return call

    stand_in = types.ModuleType(name, "pc4novis' stand-in: the real module loads on the first call")
    for fn in ("get_plotly_fig", "draw_plotly", "draw_plotly_server"):
        setattr(stand_in, fn, deferred(fn))

    def other(attr: str):
        # another public name: the real module's; a private one is absent (torch's import probes every loaded
        # module's private names, which must not load Dash)
        if attr.startswith("_"):
            raise AttributeError(attr)
        return getattr(real(), attr)

    stand_in.__getattr__ = other
    sys.modules[name] = stand_in


_defer_open3d_plotly()
