"""Symmetry-plane estimates on held-out renders at known azimuths.

    python bench/experiments/bench_symmetry.py [--weights W] [--json OUT]

For the held-out chairs and cars (test splits of data/r64-chairs, data/r64-cars), views at every
azimuth of elevations 0 and 10 (36 per object): the plane from the predicted cloud alone
(``recon.symmetry``), from the image prior alone (``nvs.azimuth``), and both (prior window, cloud
refinement: what ``reconstruct`` does), plus the cloud search on the rendered depth. Share of
views whose plane is within 10 degrees of the true one, median error, and the share whose plane is
a symmetry plane of the object (mirror error of the mesh's visible surface <= 1.25 x that of the
true plane + 0.003: round stools and four-fold chairs have several).
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np
import torch

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--weights", default=os.path.join(ROOT, "weights", "pc4novis64.safetensors"))
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--prior", default=None, help="azimuth prior weights (default: weights/azimuth64.safetensors)")
    p.add_argument("--json", default=None)
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    from pc4novis.nvs.data.dataset import load_split, load_view
    from pc4novis.nvs.data.layout import RenderFolder
    from pc4novis.nvs.weights import load_model
    from scipy.spatial import cKDTree

    from pc4novis.nvs.data.mesh import mirror_error
    from pc4novis.recon.evaluate import ground_truth_points
    from pc4novis.recon.symmetry import estimate_input_azimuth, plane_error, prior_azimuth

    model, _ = load_model(a.weights)
    from pc4novis.nvs.azimuth import framed

    from pc4novis.nvs.photo.frame import frame_object
    from pc4novis.recon.evaluate import find_mesh
    from pc4novis.nvs.data.mesh import load_mesh
    from pc4novis.nvs.data.render import Renderer

    errs = {"cloud": [], "prior": [], "prior, framed input": [], "prior, photo-framed": [], "prior (shipped)": [], "prior+cloud (+-10 deg)": [], "cloud, rendered depth": []}
    sym_ok = {k: [] for k in errs}
    per_class = {}
    for cls in ("chairs", "cars"):
        root = os.path.join(ROOT, f"data/r64-{cls}")
        for oid in load_split(root)["test"]:
            f = RenderFolder(os.path.join(root, oid))
            K = torch.from_numpy(f.K).float()
            pts = ground_truth_points(f, os.path.join(ROOT, f"data/sh3d-{cls}"), 6000)
            tree = cKDTree(pts)
            e_true = mirror_error(pts, 0.0, tree)
            sel = [i for i in range(len(f.azimuths)) if f.elevations[i] in (0.0, 10.0)]
            # the same views rendered at 256 px and framed as a photo is (sharp, fill 0.73)
            mesh = load_mesh(find_mesh(f, os.path.join(ROOT, f"data/sh3d-{cls}")))
            nm = f.cameras["normalization"]
            mesh.vertices = float(nm["scale"]) * (mesh.vertices @ np.asarray(nm["rotation"]).T - np.asarray(nm["center"]))
            from pc4novis.nvs.geometry import intrinsics_from_fov

            K256 = intrinsics_from_fov(float(f.cameras.get("fov_deg", 40.0)), 256, 256, dtype=torch.float64).numpy()
            hi = Renderer(mesh).render(f.poses[sel], K256, 256, 256, samples=1)
            for j, i in enumerate(sel):
                rgb, mask, dgt = load_view(f, i)
                el, az = float(f.elevations[i]), float(f.azimuths[i])
                hrgb, hm = hi["rgb"][j], hi["hit"][j]
                prgb, pmask, _ = frame_object(np.where(hm[..., None], hrgb, 1.0), hm, rgb.shape[-1])
                with torch.no_grad():
                    d = model.depth(rgb[None])["depth"][0] * mask
                pr = prior_azimuth(rgb, a.prior, mask=mask)
                # as reconstruct sees a photo: re-framed to fill 0.73 (nvs.photo.frame.frame_object)
                prf = prior_azimuth(framed(rgb, mask), a.prior, mask=mask)
                prp = prior_azimuth(prgb, a.prior, mask=pmask)
                e = {"cloud": estimate_input_azimuth(d, mask, K, el, rgb=rgb)["azimuth"],
                     "prior": pr if pr is not None else float("nan"),
                     "prior, framed input": prf if prf is not None else float("nan"),
                     "prior, photo-framed": prp if prp is not None else float("nan"),
                     "prior (shipped)": estimate_input_azimuth(d, mask, K, el, rgb=rgb, prior=pr)["azimuth"],
                     "prior+cloud (+-10 deg)": estimate_input_azimuth(d, mask, K, el, rgb=rgb, prior=pr, window=10)["azimuth"],
                     "cloud, rendered depth": estimate_input_azimuth(dgt, mask, K, el, rgb=rgb)["azimuth"]}
                for k, v in e.items():
                    err = plane_error(v, az) if v == v else float("nan")
                    errs[k].append(err)
                    # round or four-fold objects have other symmetry planes: is the estimate one of them?
                    sym_ok[k].append(bool(v == v and mirror_error(pts, az - v, tree) <= 1.25 * e_true + 0.003))
                    per_class.setdefault((cls, k), []).append(err)
    out = {}
    for k, v in errs.items():
        v = np.asarray(v)
        out[k] = {"within_10deg": float((v <= 10).mean()), "median_error": float(np.nanmedian(v)), "views": len(v),
                  "a_symmetry_plane": float(np.mean(sym_ok[k]))}
        byc = {c: float((np.asarray(per_class[(c, k)]) <= 10).mean()) for c in ("chairs", "cars")}
        print(f"{k:24s} within 10 deg {out[k]['within_10deg']:.3f} (chairs {byc['chairs']:.3f}, cars {byc['cars']:.3f})"
              f"  median error {out[k]['median_error']:.1f} deg; a symmetry plane of the object "
              f"{out[k]['a_symmetry_plane']:.3f}  ({len(v)} views)")
        out[k]["by_class"] = byc
    if a.json:
        from pc4novis.nvs.export import atomic_write_json

        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
