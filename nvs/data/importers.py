"""Every ``pc4novis data SOURCE`` in one table, for the CLI (each importer lives in its own module)."""

from __future__ import annotations

from functools import partial

from . import sweethome3d as sh, sweethome3d_default as sd
from .sources import SourceImportOptions, import_source


def importers() -> dict:
    """Every ``pc4novis data SOURCE``: name -> (help, options dataclass, run(options, progress) -> manifest)."""
    return {"sweethome3d": ("Debian's sweethome3d-furniture catalogues (CC0 / CC-BY)", sh.ImportOptions,
                            lambda o, progress: sh.import_catalogs(o.out_dir, o.category, o.deb, progress)),
            "sweethome3d-default": ("Sweet Home 3D's own default catalogue (Debian sweethome3d, GPL-2+)",
                                    sd.DefaultCatalogOptions, sd.import_default_catalog),
            **{n: (h, SourceImportOptions, partial(import_source, n))
               for n, h in (("quaternius", "Quaternius' CC0 model packs (GLB)"), ("ycb", "the YCB objects (CC-BY-4.0)"),
                                    ("kenney", "Kenney's CC0 Furniture Pack (FBX, converted by assimp)"),
                                    ("flightgear", "FlightGear's vehicles and street furniture (Debian "
                                                   "flightgear-data-base, GPL-2+; AC3D, converted by assimp)"),
                                    ("redeclipse", "Nieb's CC0 office props from Red Eclipse (Debian "
                                                   "redeclipse-data; OBJ, textured from their obj.cfg)"),
                                    ("pybullet-shapes", "pybullet's 1000 random shapes (zlib; untextured OBJ)"))}}
