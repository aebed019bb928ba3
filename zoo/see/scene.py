"""A MuJoCo model as a Rerun 3D scene: geoms logged once as static shapes under their body, and
each body's world pose logged per step as a transform, so the viewer shows a scene to orbit.

Works for Gymnasium MuJoCo, Gymnasium-Robotics and dm_control (through shimmy) envs alike.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import rerun as rr

ROOT = "scene"
_PLANE_HALF = 2.5  # floors are drawn as a 5 m square at most, so the robot fills the view
_FLOOR = [90, 90, 90, 255]  # textured floors have a white material colour


def mujoco_handles(env: gym.Env) -> tuple[Any, Any] | None:
    """(MjModel, MjData) of a MuJoCo-based env, or None for other simulators."""
    import mujoco

    inner = env.unwrapped
    model, data = getattr(inner, "model", None), getattr(inner, "data", None)
    if isinstance(model, mujoco.MjModel) and isinstance(data, mujoco.MjData):
        return model, data
    physics = getattr(getattr(inner, "_env", None), "physics", None)  # shimmy's dm_control env
    if physics is not None:
        return physics.model.ptr, physics.data.ptr
    return None


def _name(model: Any, body: int) -> str:
    import mujoco

    name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, body) or f"body{body}"
    return "".join(c if c.isalnum() or c in "_-" else "_" for c in name)


def _xyzw(wxyz: np.ndarray) -> rr.Quaternion:
    """MuJoCo's w-first quaternion as Rerun's (x, y, z, w)."""
    return rr.Quaternion(xyzw=[float(wxyz[1]), float(wxyz[2]), float(wxyz[3]), float(wxyz[0])])


_DEFAULT_RGBA = (0.5, 0.5, 0.5, 1.0)


def _colour(model: Any, geom: int) -> list[int]:
    """MuJoCo's rule: a geom's own rgba wins over its material's unless it is the default grey
    (the Fetch arm's materials are white; its blue and grey are on the geoms)."""
    mat, own = model.geom_matid[geom], model.geom_rgba[geom]
    rgba = model.mat_rgba[mat] if mat >= 0 and np.allclose(own, _DEFAULT_RGBA) else own
    return [int(255 * min(max(c, 0.0), 1.0)) for c in rgba]


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit normals per vertex (area-weighted over its faces), so the viewer shades a mesh's
    shape instead of drawing it as one flat silhouette."""
    tri = vertices[faces]
    face_normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals = np.zeros_like(vertices)
    for corner in range(3):
        np.add.at(normals, faces[:, corner], face_normals)
    return normals / np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)


def _shape(model: Any, geom: int) -> Any | None:
    """The Rerun archetype for one geom, in the geom's own frame; None if it is not drawn."""
    import mujoco

    kind, size, colour = model.geom_type[geom], model.geom_size[geom], [_colour(model, geom)]
    t = mujoco.mjtGeom
    if kind == t.mjGEOM_BOX:
        return rr.Boxes3D(half_sizes=[size[:3]], colors=colour, fill_mode="solid")
    if kind == t.mjGEOM_PLANE:
        hx, hy = min(size[0] or _PLANE_HALF, _PLANE_HALF), min(size[1] or _PLANE_HALF, _PLANE_HALF)
        return rr.Boxes3D(half_sizes=[[hx, hy, 0.001]], colors=[_FLOOR], fill_mode="solid")
    if kind == t.mjGEOM_SPHERE:
        return rr.Ellipsoids3D(half_sizes=[[size[0]] * 3], colors=colour, fill_mode="solid")
    if kind == t.mjGEOM_ELLIPSOID:
        return rr.Ellipsoids3D(half_sizes=[size[:3]], colors=colour, fill_mode="solid")
    if kind in (t.mjGEOM_CAPSULE, t.mjGEOM_CYLINDER):  # a cylinder drawn as its capsule
        return rr.Capsules3D(lengths=[2 * size[1]], radii=[size[0]], translations=[[0, 0, -size[1]]],
                             colors=colour)
    if kind == t.mjGEOM_MESH:
        mesh = model.geom_dataid[geom]
        v0, nv = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        f0, nf = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
        vertices, faces = model.mesh_vert[v0:v0 + nv], model.mesh_face[f0:f0 + nf]
        return rr.Mesh3D(vertex_positions=vertices, triangle_indices=faces,
                         vertex_normals=vertex_normals(vertices, faces), albedo_factor=colour[0])
    return None


def log_static(rec: rr.RecordingStream, model: Any) -> int:
    """Log every visible geom once (static); returns how many were logged."""
    count = 0
    for geom in range(model.ngeom):
        # MuJoCo's default view shows geom groups 0-2; alpha 0 marks collision-only geoms
        if model.geom_group[geom] > 2 or model.geom_rgba[geom][3] == 0 and model.geom_matid[geom] < 0:
            continue
        shape = _shape(model, geom)
        if shape is None:
            continue
        path = f"{ROOT}/{_name(model, model.geom_bodyid[geom])}/geom{geom}"
        rec.log(path, rr.Transform3D(translation=model.geom_pos[geom],
                                     quaternion=_xyzw(model.geom_quat[geom])), static=True)
        rec.log(path, shape, static=True)
        count += 1
    return count


def log_poses(rec: rr.RecordingStream, model: Any, data: Any) -> None:
    """Each body's world pose at the current time (body 0, the world, never moves)."""
    for body in range(1, model.nbody):
        rec.log(f"{ROOT}/{_name(model, body)}",
                rr.Transform3D(translation=data.xpos[body], quaternion=_xyzw(data.xquat[body])))
