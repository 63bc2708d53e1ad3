import os

import numpy as np
import pytest
import torch

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = os.path.join(ROOT, "examples", "meshes")
CHAIR = os.path.join(EXAMPLES, "BlendSwap-CC-0__chair", "chair.obj")
CAR = os.path.join(EXAMPLES, "Scopia__smart-car", "smart-car.obj")

torch.set_num_threads(2)


def render_pair(mesh, azimuths, elevations, size=256, samples=1):
    """Render views of a canonical mesh; returns torch tensors and the raw dict."""
    from pc4novis.nvs.data.render import Renderer
    from pc4novis.nvs.geometry import intrinsics_from_fov, pose_from_angles

    K = intrinsics_from_fov(40.0, size, size, dtype=torch.float64)
    T = pose_from_angles(torch.tensor(azimuths, dtype=torch.float64), torch.tensor(elevations, dtype=torch.float64))
    out = Renderer(mesh).render(T.numpy(), K.numpy(), size, size, samples)
    # Depth as stored on disk (16-bit, 1e-4 units), so tests see what training sees.
    depth = np.round(out["depth"] * 10000.0) / 10000.0
    return {
        "rgb": torch.from_numpy(out["rgb"]).permute(0, 3, 1, 2).float(),
        "mask": torch.from_numpy(out["hit"])[:, None].float(),
        "depth": torch.from_numpy(depth)[:, None].float(),
        "normal": torch.from_numpy(out["normal"]).float(),  # object frame, facing the camera
        "K": K.float(),
        "T": T.float(),
    }


@pytest.fixture(scope="session")
def chair_mesh():
    from pc4novis.nvs.data.mesh import canonicalize, load_mesh

    return canonicalize(load_mesh(CHAIR))


@pytest.fixture(scope="session")
def car_mesh():
    from pc4novis.nvs.data.mesh import canonicalize, load_mesh

    return canonicalize(load_mesh(CAR))


TINY_MODEL = {"image_size": 32, "depth_channels": [8, 8, 16, 16], "completion_channels": [8, 16, 16, 16],
              "disc_channels": [8, 16], "theta_dim": 8}


@pytest.fixture(scope="session")
def tiny_renders(tmp_path_factory):
    """32 px renders of the two bundled meshes, 6 azimuths x 2 elevations."""
    from pc4novis.nvs.data.batch import RenderSettings, render_mesh_dir

    out = tmp_path_factory.mktemp("tiny_renders")
    render_mesh_dir(EXAMPLES, str(out), RenderSettings(size=32, azimuths=tuple(range(0, 360, 60)), elevations=(0.0, 20.0)),
                    progress=False)
    return str(out)


def tiny_config(root, out_dir, steps=4, **train):
    from pc4novis.nvs.config import config_from_dict

    return config_from_dict({"data": {"root": root}, "model": dict(TINY_MODEL),
                             "train": {"out_dir": str(out_dir), "steps": steps, "batch_size": 2, "log_every": 1,
                                       "checkpoint_every": 1, "threads": 1, **train}})


@pytest.fixture(scope="session")
def tiny_weights(tmp_path_factory):
    """A randomly initialised tiny model saved as shipped weights (the pipeline must run with any weights).

    Its depth head gives a flat depth map through the object's centre, so a random model still yields reliable points."""
    from pc4novis.nvs.config import model_config_from_dict
    from pc4novis.nvs.models import NVSModel
    from pc4novis.nvs.weights import save_weights

    torch.manual_seed(0)
    cfg = model_config_from_dict({**TINY_MODEL, "image_size": 32})
    path = str(tmp_path_factory.mktemp("w") / "tiny")
    model = NVSModel(cfg)
    with torch.no_grad():
        model.depth.head.weight.zero_()
        model.depth.head.bias.fill_(-1.0986)  # sigmoid -> 0.25 -> depth 3, the object's centre
    save_weights(model, path, {"data": {}, "training": {}, "metrics": {}})
    return path + ".safetensors"


@pytest.fixture(scope="session")
def input_png(tmp_path_factory, chair_mesh):
    from PIL import Image

    v = render_pair(chair_mesh, [40.0], [10.0], size=96)
    rgba = torch.cat([v["rgb"][0] * v["mask"][0] + (1 - v["mask"][0]), v["mask"][0]]).permute(1, 2, 0).numpy()
    p = tmp_path_factory.mktemp("img") / "chair.png"
    Image.fromarray(np.round(rgba * 255).astype(np.uint8)).save(p)
    return str(p)


def flip_winding(mesh, share=0.3, seed=0):
    """(reference, flipped): the mesh with ``share`` of its faces' winding reversed, as exported game and CAD
    meshes often are, both with trimesh's area-weighted vertex normals of their own faces (what a file without
    normals gets), so the flipped one's normals are averaged over faces of mixed winding."""
    from dataclasses import replace

    import trimesh

    sel = np.random.default_rng(seed).random(len(mesh.faces)) < share
    faces = mesh.faces.copy()
    faces[sel] = faces[sel][:, [0, 2, 1]]

    def swap(a):
        return None if a is None else np.where(sel[:, None, None], a[:, [0, 2, 1]], a)

    def normals(f):
        return trimesh.Trimesh(mesh.vertices, f, process=False).vertex_normals[f].astype(np.float32)

    ref = replace(mesh, corner_normal=normals(mesh.faces))
    flipped = replace(mesh, faces=faces, corner_uv=swap(mesh.corner_uv), corner_color=swap(mesh.corner_color),
                      corner_normal=normals(faces))
    return ref, flipped
