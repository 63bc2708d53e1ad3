"""pc4novis from Python: one photo -> novel views -> fused point cloud -> mesh.

    python examples/api_example.py [IMAGE] [OUT_DIR]
"""

import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from pc4novis.nvs.weights import load_model  # noqa: E402
from pc4novis.recon.export import save_cloud, save_mesh  # noqa: E402
from pc4novis.nvs.photo.load import load_image  # noqa: E402
from pc4novis.recon.mesh import mesh_cloud  # noqa: E402
from pc4novis.recon.preview import cloud_preview, contact_sheet  # noqa: E402
from pc4novis.recon.reconstruct import ReconOptions, reconstruct  # noqa: E402

image = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "examples", "images", "car_on_blobs.jpg")
out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "out", "api_example")
os.makedirs(out, exist_ok=True)

model, card = load_model(os.path.join(ROOT, "weights", "pc4novis64.safetensors"))
inp = load_image(image, model.cfg.image_size)  # reads, removes the background, frames the object
print(f"mask from {inp.mask_source}; frame {inp.frame}")

# input_azimuth / input_elevation None: estimated (the symmetry plane from the predicted cloud; the elevation prior)
opts = ReconOptions(views=18, input_azimuth=None, input_elevation=None)
rec = reconstruct(model, inp.rgb, inp.mask, opts)
print(f"input azimuth {rec.azimuth:g}; {len(rec.cloud.points)} points; timings {rec.timings}")

contact_sheet(rec.orbit.images).save(os.path.join(out, "views.png"))
cloud_preview(np.asarray(rec.cloud.points), np.asarray(rec.cloud.colors)).save(os.path.join(out, "preview.png"))
save_cloud(rec.cloud, os.path.join(out, "cloud.ply"))
# the surface of the TSDF volume the cloud came from (as fast as the cloud itself; "poisson" also works)
save_mesh(mesh_cloud(rec.cloud, "tsdf", fusion=rec.fusion, voxel=opts.voxel), os.path.join(out, "mesh.glb"))
print(f"wrote {out}/views.png, preview.png, cloud.ply, mesh.glb")
