"""Offscreen RGB, depth and segmentation from a model camera, with intrinsics and pose.

Depth and segmentation come from ONE render pass (segment + id-colour flags, then one ``mjr_readPixels`` of both
buffers), RGB from a second pass only when asked for: on software GL this is about twice as fast as
``mujoco.Renderer``'s separate passes (REFERENCE.md section 2). Depth is metric z-depth along the optical axis,
converted with the same reversed-Z formula ``mujoco.Renderer`` uses. Shadows and MSAA are off unless asked for.

Frustum culling (``cull=True``, the default): before the scene update, every geom whose bounding sphere lies
wholly outside the camera's view frustum (its four side planes and the near plane) gets alpha 0 for that one
update, which ``mjv_updateScene`` skips, and its alpha back right after. A geom outside the frustum cannot put a
pixel in the image, so the frames are the same (``tests/test_camera.py`` compares them pose by pose); the GL pass
draws fewer geoms: in an 8-room house most of them are behind the camera or off to the side (a median 67 of 561
drawn, 2.4x faster; a room 1.1x). Geoms with a material (whose colour is the material's) are always drawn, and
nothing is culled with shadows on (a geom outside the frustum can cast one into it).

Image conventions: row 0 at the top; camera frame x right, y up, looking along -z; a pixel (u, v) at depth d
back-projects to ``cam_pos + cam_rot @ [(u + 0.5 - cx) d / f, -(v + 0.5 - cy) d / f, -d]``.
"""

from __future__ import annotations

import atexit
import weakref
from dataclasses import dataclass

import mujoco
import numpy as np

from . import gl

_LIVE: weakref.WeakSet = weakref.WeakSet()
_HOOKED = False


def _close_all() -> None:
    """Free GL contexts before the interpreter tears down what their free() needs (OSMesa's modules)."""
    for r in list(_LIVE):
        try:
            r.close()
        except Exception:  # noqa: BLE001 - at exit a half-torn-down GL stack may refuse; nothing is lost
            pass


def _track(renderer) -> None:
    # registered after the backend module (whose own exit hook ends the EGL display), so this runs first
    global _HOOKED
    if not _HOOKED:
        atexit.register(_close_all)
        _HOOKED = True
    _LIVE.add(renderer)


HIDDEN_GROUPS = (2, 3, 4)  # 2: the ego's own body, 3: collision primitives; 5 (ceilings) stays visible


@dataclass(frozen=True)
class CameraView:
    """One rendered view. Arrays are (H, W[, 3]); units metres; pose in the world frame.

    rgb: uint8 or None when not rendered; depth: float32 z-depth (0 where nothing was hit);
    geom_ids: int32 MuJoCo geom id per pixel, -1 for background, or what ``render``'s ``seg_map`` maps geom ids
    to (simulator-internal: ``env`` has it map them to object indices before anything leaves ``sim/``).
    """

    rgb: np.ndarray | None
    depth: np.ndarray | None
    geom_ids: np.ndarray | None
    intrinsics: np.ndarray  # 3x3 K
    cam_pos: np.ndarray  # (3,)
    cam_rot: np.ndarray  # (3, 3) camera-to-world rotation (columns: camera x, y, z axes)


def intrinsics(width: int, height: int, fovy_deg: float) -> np.ndarray:
    f = 0.5 * height / np.tan(np.radians(fovy_deg) / 2)
    return np.array([[f, 0, width / 2], [0, f, height / 2], [0, 0, 1]], dtype=np.float64)


class Renderer:
    """Renders one camera of a model. Use as a context manager or call close()."""

    def __init__(self, model: mujoco.MjModel, *, width: int = 400, height: int = 400, camera: str | int = 0,
                 shadows: bool = False, hidden_groups=HIDDEN_GROUPS, cull: bool = True):
        if width > model.vis.global_.offwidth or height > model.vis.global_.offheight:
            raise ValueError(f"{width}x{height} exceeds the model's offscreen buffer "
                             f"{model.vis.global_.offwidth}x{model.vis.global_.offheight}")
        self.model, self.width, self.height = model, width, height
        self.cam_id = (camera if isinstance(camera, int)
                       else mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera))
        if self.cam_id < 0:
            raise ValueError(f"camera '{camera}' is not in the model")
        self._gl = gl.context_class()(width, height)
        self._gl.make_current()
        self._con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100.value)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, self._con)
        self._con.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._scene = mujoco.MjvScene(model, maxgeom=max(1000, 2 * model.ngeom))
        self._scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = shadows
        self._opt = mujoco.MjvOption()
        for g in range(len(self._opt.geomgroup)):
            self._opt.geomgroup[g] = 0 if g in hidden_groups else 1
        self._opt.sitegroup[:] = 0  # sites mark places (a user asset's surfaces): no camera sees them
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._cam.fixedcamid = self.cam_id
        self._rect = mujoco.MjrRect(0, 0, width, height)
        self._rgb = np.empty((height, width, 3), np.uint8)
        self._ids = np.empty((height, width, 3), np.uint8)
        self._zbuf = np.empty((height, width), np.float32)
        self._blank: tuple[np.ndarray, np.ndarray] | None = None
        # culling candidates: drawn geoms (a shown group, some alpha) without a material, with their bounding radii
        shown = np.array([g not in hidden_groups for g in range(len(self._opt.geomgroup))])
        group = np.clip(model.geom_group, 0, len(shown) - 1)
        cull = cull and not shadows  # a geom outside the frustum can cast a shadow into it
        self._cullable = np.flatnonzero(cull & shown[group] & (model.geom_matid < 0) & (model.geom_rgba[:, 3] > 0)
                                        & (model.geom_rbound > 0))
        self._rbound = model.geom_rbound[self._cullable]
        # the side planes' slopes: tan of half the field of view, vertically and horizontally
        ty = np.tan(np.radians(float(model.cam_fovy[self.cam_id])) / 2)
        self._slopes = (ty * width / height, ty)
        near = model.vis.map.znear * model.stat.extent
        far = model.vis.map.zfar * model.stat.extent
        # reversed-Z perspective coefficients, in float32 as OpenGL computes them
        zn, zf = np.float32(near), np.float32(far)
        c = -(zf + zn) / (zf - zn)
        d = -(np.float32(2) * zf * zn) / (zf - zn)
        self._c, self._d = float(np.float32(-0.5) * c - np.float32(0.5)), float(np.float32(-0.5) * d)
        _track(self)

    @property
    def K(self) -> np.ndarray:
        return intrinsics(self.width, self.height, float(self.model.cam_fovy[self.cam_id]))

    def render(self, data: mujoco.MjData, *, rgb: bool = True, depth: bool = True, seg: bool = True,
               seg_map: np.ndarray | None = None) -> CameraView:
        """Render the camera's view of ``data`` (kinematics must be current).

        ``seg_map`` (int32, ``ngeom + 1`` entries, the last one for background) maps geom ids to what the
        segmentation image holds instead of geom ids: it is folded into the per-frame lookup table, so the image
        is indexed once.
        """
        if self._con is None:
            raise RuntimeError("renderer is closed")
        self._gl.make_current()
        hide = self._outside(data)
        alpha = self.model.geom_rgba[:, 3]
        saved = alpha[hide].copy()
        alpha[hide] = 0.0  # skipped by this update only
        try:
            mujoco.mjv_updateScene(self.model, data, self._opt, None, self._cam, mujoco.mjtCatBit.mjCAT_ALL.value,
                                   self._scene)
        finally:
            alpha[hide] = saved
        out_rgb = out_depth = out_ids = None
        if rgb:
            mujoco.mjr_render(self._rect, self._scene, self._con)
            mujoco.mjr_readPixels(self._rgb, None, self._rect, self._con)
            out_rgb = np.flipud(self._rgb).copy()
        if depth or seg:
            flags = self._scene.flags
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
            try:
                mujoco.mjr_render(self._rect, self._scene, self._con)
                mujoco.mjr_readPixels(self._ids, self._zbuf, self._rect, self._con)
            finally:
                flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
                flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0
            if depth:
                z = self._d / (self._zbuf.astype(np.float64) + self._c)
                z[self._zbuf <= 0] = 0.0  # nothing hit: the far plane maps to zero depth
                out_depth = np.flipud(z).astype(np.float32)
            if seg:
                out_ids = self._decode_ids(seg_map)
        rot = data.cam_xmat[self.cam_id].reshape(3, 3).copy()
        return CameraView(out_rgb, out_depth, out_ids, self.K, data.cam_xpos[self.cam_id].copy(), rot)

    def _outside(self, data: mujoco.MjData) -> np.ndarray:
        """Ids of the culling candidates whose bounding sphere is wholly outside the view frustum (module doc)."""
        if not len(self._cullable):
            return self._cullable
        rot = data.cam_xmat[self.cam_id].reshape(3, 3)
        p = (data.geom_xpos[self._cullable] - data.cam_xpos[self.cam_id]) @ rot  # camera frame: x right, y up, -z
        ahead, r = -p[:, 2], self._rbound
        out = ahead + r < self.model.vis.map.znear * self.model.stat.extent  # behind the near plane
        for axis, t in ((0, self._slopes[0]), (1, self._slopes[1])):
            reach = (np.abs(p[:, axis]) - t * ahead) / np.hypot(1.0, t)  # distance outside the nearer side plane
            out |= reach > r
        return self._cullable[out]

    def blank(self, data: mujoco.MjData) -> CameraView:
        """The camera's pose with an empty frame (depth 0, segment -1) and nothing rendered: for blind checks."""
        if self._blank is None:  # shared by every blank view: read-only
            self._blank = (np.zeros((self.height, self.width), np.float32),
                           np.full((self.height, self.width), -1, np.int32))
            for a in self._blank:
                a.flags.writeable = False
        depth, ids = self._blank
        rot = data.cam_xmat[self.cam_id].reshape(3, 3).copy()
        return CameraView(None, depth, ids, self.K, data.cam_xpos[self.cam_id].copy(), rot)

    def _decode_ids(self, seg_map: np.ndarray | None) -> np.ndarray:
        # the id colour is segid + 1 in 24 bits, low byte first: read only the bytes that can be non-zero
        n = self._scene.ngeom
        ids = self._ids[::-1]
        segid = ids[..., 0].astype(np.intp)
        for byte in range(1, 1 + max(n.bit_length() - 1, 0) // 8):  # the bytes the largest colour, n, uses
            segid |= ids[..., byte].astype(np.intp) << (8 * byte)
        lut = np.full(n + 1, -1, dtype=np.int32)
        geom_type = int(mujoco.mjtObj.mjOBJ_GEOM)
        for k in range(n):
            g = self._scene.geoms[k]
            if g.objtype == geom_type and g.segid >= 0:
                lut[g.segid + 1] = g.objid
        if seg_map is not None:
            lut = seg_map[lut]
        return np.take(lut, segid, mode="clip")  # clip: never out of the table's range

    def close(self) -> None:
        if self._con is not None:
            self._gl.make_current()
            self._con.free()
            self._con = None
            self._gl.free()
            self._gl = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown: GL may already be gone
            pass
