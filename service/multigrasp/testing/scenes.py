"""Analytic depth cameras: ray-cast a table with boxes, cylinders and spheres.

Why: the benchmarks and the tests need realistic two-camera clouds (640×480, points on the
table and on objects, self-occlusion, the far sides unseen) without a renderer (no
simulator: numpy only). Each pixel's ray is intersected exactly with every primitive; the
nearest hit wins.

Camera convention (OpenCV): +z forward, +x right, +y down; poses are camera→world.
Clouds come back in the camera frame, as a depth camera would give them.

:func:`render_frame` makes what a real depth camera sends instead: a 16-bit depth image at a
real resolution (1280×720 or 640×480) of a finite table with seeded clutter, a robot's mounting
plate beside it and the floor below, with a stereo sensor's noise, holes, flying pixels and
shadows (:class:`Frame`: the image, its organised and unorganised clouds, its PNG).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from multigrasp.cloud import look_at


@dataclass(frozen=True)
class Box:
    center: tuple[float, float, float]
    half: tuple[float, float, float]
    yaw: float = 0.0


@dataclass(frozen=True)
class Cylinder:
    center_xy: tuple[float, float]
    radius: float
    height: float  # standing on z = base (the table, z = 0, by default)
    base: float = 0.0


@dataclass(frozen=True)
class Sphere:
    center: tuple[float, float, float]
    radius: float


def _ray_dirs(width: int, height: int, fx: float) -> np.ndarray:
    u, v = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    d = np.stack([(u - width / 2) / fx, (v - height / 2) / fx, np.ones_like(u)], axis=-1)
    return d.reshape(-1, 3)  # z = 1: t is the depth


def _hit_plane(o, d):
    t = np.full(len(d), np.inf)
    ok = d[:, 2] < -1e-12
    t[ok] = -o[2] / d[ok, 2]
    return t


def _hit_sphere(o, d, s: Sphere):
    oc = o - np.asarray(s.center)
    a = np.einsum("ij,ij->i", d, d)
    b = 2 * d @ oc
    c = oc @ oc - s.radius**2
    disc = b * b - 4 * a * c
    t = np.full(len(d), np.inf)
    ok = disc >= 0
    t0 = (-b[ok] - np.sqrt(disc[ok])) / (2 * a[ok])
    t[ok] = np.where(t0 > 0, t0, np.inf)
    return t


def _hit_cylinder(o, d, cyl: Cylinder):
    cx, cy = cyl.center_xy
    ox, oy = o[0] - cx, o[1] - cy
    a = d[:, 0] ** 2 + d[:, 1] ** 2
    b = 2 * (ox * d[:, 0] + oy * d[:, 1])
    c = ox * ox + oy * oy - cyl.radius**2
    disc = b * b - 4 * a * c
    t = np.full(len(d), np.inf)
    ok = (disc >= 0) & (a > 1e-12)
    ts = (-b[ok] - np.sqrt(disc[ok])) / (2 * a[ok])
    z = o[2] + ts * d[ok, 2]
    t[ok] = np.where((ts > 0) & (z >= cyl.base) & (z <= cyl.base + cyl.height), ts, np.inf)
    # top cap
    cap = np.full(len(d), np.inf)
    down = d[:, 2] < -1e-12
    tc = (cyl.base + cyl.height - o[2]) / d[down, 2]
    px, py = ox + tc * d[down, 0], oy + tc * d[down, 1]
    cap[down] = np.where((tc > 0) & (px * px + py * py <= cyl.radius**2), tc, np.inf)
    return np.minimum(t, cap)


def _hit_box(o, d, box: Box):
    c, s = np.cos(box.yaw), np.sin(box.yaw)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    lo_o = (o - np.asarray(box.center)) @ rot
    ld = d @ rot
    half = np.asarray(box.half)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - lo_o) / ld
        t2 = (half - lo_o) / ld
    tmin = np.nanmax(np.minimum(t1, t2), axis=1)
    tmax = np.nanmin(np.maximum(t1, t2), axis=1)
    return np.where((tmax >= tmin) & (tmin > 0), tmin, np.inf)


def render(objects, pose: np.ndarray, width=640, height=480, fx=525.0, noise=0.0, seed=0, table=True):
    """One depth view: N×3 points in the camera frame (rays that hit nothing are dropped).
    ``noise``: σ of Gaussian depth noise in metres (seeded)."""
    dirs_cam = _ray_dirs(width, height, fx)
    d = dirs_cam @ pose[:3, :3].T
    o = pose[:3, 3]
    t = _hit_plane(o, d) if table else np.full(len(d), np.inf)
    for obj in objects:
        hit = {Box: _hit_box, Cylinder: _hit_cylinder, Sphere: _hit_sphere}[type(obj)]
        t = np.minimum(t, hit(o, d, obj))
    ok = np.isfinite(t) & (t < 5.0)
    depth = t[ok]
    if noise > 0:
        depth = depth + np.random.default_rng(seed).normal(0, noise, len(depth))
    return dirs_cam[ok] * depth[:, None]


DEFAULT_OBJECTS = (
    Box((0.00, 0.00, 0.04), (0.04, 0.03, 0.04), yaw=0.3),
    Box((-0.14, 0.10, 0.025), (0.06, 0.025, 0.025), yaw=-0.5),
    Cylinder((0.13, 0.05), 0.035, 0.14),
    Cylinder((0.10, -0.14), 0.025, 0.09),
    Sphere((-0.10, -0.10, 0.04), 0.04),
    Sphere((0.02, 0.16, 0.03), 0.03),
)


def two_camera_poses(distance=0.9, elevation_deg=50.0, separation_deg=54.0):
    """Two cameras ``separation_deg`` apart in azimuth (the paper's two views are 54° apart)."""
    poses = []
    for az in (-separation_deg / 2, separation_deg / 2):
        a, e = np.radians(az - 90), np.radians(elevation_deg)
        eye = distance * np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
        poses.append(look_at(eye))
    return poses


def two_camera_scene(objects=DEFAULT_OBJECTS, width=640, height=480, noise=0.001, seed=0):
    """(clouds in camera frames, camera poses) for a table with objects seen by two cameras."""
    poses = two_camera_poses()
    clouds = [render(objects, p, width, height, noise=noise, seed=seed + i) for i, p in enumerate(poses)]
    return clouds, poses


# ---- realistic depth frames ---------------------------------------------------------------
# What a real RGB-D camera adds to the ideal ray cast, each part seeded:
SENSOR_SIGMA_M = (0.0005, 0.0012)  # depth noise σ = a + b·z² (stereo depth: error grows with z²)
DROPOUT = 0.01  # isolated pixels with no return
HOLE_SHARE = 0.03  # blobs with no return (specular, dark or textureless patches)
FLYING_SHARE = 0.5  # edge pixels whose depth is a blend of the two sides (flying pixels)
EDGE_STEP_M = 0.02  # a depth step larger than this between neighbours is an edge
SHADOW_PX = 3  # pixels on the far side of an edge with no return (the projector's shadow)
MAX_RANGE_M = 3.0


@dataclass(frozen=True)
class Camera:
    """A rectified depth stream: its size and pinhole intrinsics (pixel (0, 0) is the centre of
    the top-left pixel, as in ROS ``CameraInfo``)."""

    width: int
    height: int
    fx: float
    fy: float

    @property
    def cx(self) -> float:
        return (self.width - 1) / 2

    @property
    def cy(self) -> float:
        return (self.height - 1) / 2

    def intrinsics(self) -> dict[str, float]:
        return {
            "fx": self.fx,
            "fy": self.fy,
            "cx": self.cx,
            "cy": self.cy,
            "width": self.width,
            "height": self.height,
        }


# the two depth modes of a RealSense-class stereo camera
HD = Camera(1280, 720, 640.0, 640.0)
VGA = Camera(640, 480, 385.0, 385.0)


@dataclass(frozen=True)
class Frame:
    """One rendered depth frame: ``depth_mm`` (H×W uint16, 0 = no return), the camera, its
    camera→world ``pose``, and the scene: ``objects`` on the table, ``beside`` (off the table),
    the table's top rectangle ``table_xy`` ((xmin, ymin), (xmax, ymax)) at z = 0."""

    depth_mm: np.ndarray
    camera: Camera
    pose: np.ndarray
    objects: tuple
    beside: tuple
    table_xy: tuple[tuple[float, float], tuple[float, float]]

    def organised(self) -> np.ndarray:
        """H×W×3 float32 camera-frame points, NaN where there is no return (a driver's organised cloud)."""
        from multigrasp.depth import backproject

        return backproject(self.depth_mm, self.camera.intrinsics()).reshape(
            self.camera.height, self.camera.width, 3
        )

    def points(self) -> np.ndarray:
        """N×3 float32: the valid points only, in pixel order (an unorganised cloud)."""
        flat = self.organised().reshape(-1, 3)
        return np.ascontiguousarray(flat[np.isfinite(flat[:, 2])])

    def png(self) -> bytes:
        """The depth image as a 16-bit PNG (millimetres), as a driver saves it."""
        import io

        from PIL import Image

        buf = io.BytesIO()
        Image.fromarray(self.depth_mm).save(buf, format="PNG")
        return buf.getvalue()


def _rays(cam: Camera) -> np.ndarray:
    v, u = np.mgrid[0 : cam.height, 0 : cam.width]
    d = np.stack([(u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, np.ones(u.shape)], axis=-1)
    return d.reshape(-1, 3)  # z = 1: t is the depth


def _hit_floor(o, d, z: float):
    t = np.full(len(d), np.inf)
    ok = d[:, 2] < -1e-12
    t[ok] = (z - o[2]) / d[ok, 2]
    return t


def clutter(seed: int, count: int = 10, table_xy=((-0.3, -0.22), (0.3, 0.22))) -> tuple:
    """``count`` graspable objects (boxes, cylinders, spheres of 2–8 cm) at seeded places on the
    table, none overlapping another."""
    rng = np.random.default_rng(seed)
    (x0, y0), (x1, y1) = table_xy
    placed: list[tuple[float, float, float]] = []
    out = []
    for _ in range(count * 30):
        if len(out) == count:
            break
        kind = rng.integers(0, 3)
        r = float(rng.uniform(0.02, 0.045))
        x, y = float(rng.uniform(x0 + r, x1 - r)), float(rng.uniform(y0 + r, y1 - r))
        if any(np.hypot(x - px, y - py) < r + pr + 0.015 for px, py, pr in placed):
            continue
        placed.append((x, y, r))
        if kind == 0:
            half = (r * 0.8, float(rng.uniform(0.5, 1.0)) * r * 0.8, float(rng.uniform(0.015, 0.05)))
            out.append(Box((x, y, half[2]), half, yaw=float(rng.uniform(0, np.pi))))
        elif kind == 1:
            out.append(Cylinder((x, y), r * 0.8, float(rng.uniform(0.04, 0.16))))
        else:
            out.append(Sphere((x, y, r), r))
    return tuple(out)


# a robot's mounting plate beside the table (2 cm higher, 4 cm away), with the arm's base on it
MOUNTING_PLATE = (
    Box((0.0, 0.42, 0.01), (0.15, 0.12, 0.01)),
    Cylinder((0.0, 0.42), 0.06, 0.12, base=0.02),
    Box((0.1, 0.36, 0.035), (0.02, 0.02, 0.015)),  # a clamp on the plate
)
TABLE_XY = ((-0.75, -0.55), (0.75, 0.26))
FLOOR_Z = -0.72


def _ideal_depth(objects, pose: np.ndarray, cam: Camera) -> np.ndarray:
    """H×W depth of the nearest hit (inf where none): table slab, floor, objects."""
    dirs = _rays(cam)
    d = dirs @ pose[:3, :3].T
    o = pose[:3, 3]
    (x0, y0), (x1, y1) = TABLE_XY
    slab = Box(((x0 + x1) / 2, (y0 + y1) / 2, -0.015), ((x1 - x0) / 2, (y1 - y0) / 2, 0.015))
    t = np.minimum(_hit_floor(o, d, FLOOR_Z), _hit_box(o, d, slab))
    for obj in objects:
        hit = {Box: _hit_box, Cylinder: _hit_cylinder, Sphere: _hit_sphere}[type(obj)]
        t = np.minimum(t, hit(o, d, obj))
    return t.reshape(cam.height, cam.width)  # ray z-component is 1: t is the depth


def _blobs(rng: np.random.Generator, shape: tuple[int, int], share: float) -> np.ndarray:
    """A seeded mask of smooth blobs covering about ``share`` of the image."""
    h, w = shape
    coarse = rng.random((h // 24 + 2, w // 24 + 2))
    rows = np.linspace(0, coarse.shape[0] - 1.001, h)
    cols = np.linspace(0, coarse.shape[1] - 1.001, w)
    r0, c0 = rows.astype(int), cols.astype(int)
    fr, fc = (rows - r0)[:, None], (cols - c0)[None, :]
    top = coarse[r0][:, c0] * (1 - fc) + coarse[r0][:, c0 + 1] * fc
    bot = coarse[r0 + 1][:, c0] * (1 - fc) + coarse[r0 + 1][:, c0 + 1] * fc
    smooth = top * (1 - fr) + bot * fr
    return smooth > np.quantile(smooth, 1 - share)


def _sensor(z: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Ideal depth (inf: no hit) → what the sensor reports (NaN: no return)."""
    z = z.copy()
    z[~np.isfinite(z) | (z > MAX_RANGE_M)] = np.nan
    # edges: a step between horizontal or vertical neighbours
    near = np.where(np.isnan(z), 9.0, z)  # no return: far behind everything
    step_x = np.abs(np.diff(near, axis=1)) > EDGE_STEP_M
    step_y = np.abs(np.diff(near, axis=0)) > EDGE_STEP_M
    edge = np.zeros(z.shape, bool)
    edge[:, 1:] |= step_x
    edge[:, :-1] |= step_x
    edge[1:] |= step_y
    edge[:-1] |= step_y
    # flying pixels: the far side of an edge pixel takes a blend of its neighbours' depths
    lo = np.minimum.reduce([np.roll(near, s, axis=a) for a in (0, 1) for s in (-1, 1)])
    fly = edge & (rng.random(z.shape) < FLYING_SHARE) & np.isfinite(lo) & np.isfinite(near)
    z[fly] = lo[fly] + rng.random(int(fly.sum())) * (near[fly] - lo[fly])
    # shadow: a few pixels to the left of each far-to-near step (the projector sits to one side)
    shadow = np.zeros(z.shape, bool)
    rising = np.zeros(z.shape, bool)
    rising[:, :-1] = (near[:, :-1] - near[:, 1:]) > EDGE_STEP_M
    for s in range(SHADOW_PX):
        shadow[:, : z.shape[1] - s] |= rising[:, s:]
    z[shadow] = np.nan
    z = z + rng.normal(0.0, 1.0, z.shape) * (SENSOR_SIGMA_M[0] + SENSOR_SIGMA_M[1] * np.nan_to_num(z) ** 2)
    z[(rng.random(z.shape) < DROPOUT) | _blobs(rng, z.shape, HOLE_SHARE)] = np.nan
    return z


def frame_pose(distance: float = 0.7, elevation_deg: float = 62.0, azimuth_deg: float = -90.0) -> np.ndarray:
    """camera→world of a camera ``distance`` from the table centre, looking at it."""
    a, e = np.radians(azimuth_deg), np.radians(elevation_deg)
    eye = distance * np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    return look_at(eye, target=(0.0, 0.05, 0.0))


def render_frame(camera: Camera = HD, seed: int = 0, objects=None, beside=MOUNTING_PLATE, pose=None) -> Frame:
    """A realistic depth frame of a cluttered table with a mounting plate beside it: the ideal
    ray cast plus depth-dependent noise, dropouts and holes, flying pixels at edges and the
    projector's shadow, quantised to millimetres (a 16-bit depth image). All seeded."""
    objects = clutter(seed) if objects is None else tuple(objects)
    pose = frame_pose() if pose is None else pose
    rng = np.random.default_rng(seed + 1_000_003)
    z = _sensor(_ideal_depth(objects + tuple(beside), pose, camera), rng)
    depth = np.where(np.isfinite(z) & (z > 0), np.round(z * 1000.0), 0).astype(np.uint16)
    return Frame(depth, camera, pose, objects, tuple(beside), TABLE_XY)


TABLE_PLANE = (0.0, 0.0, 1.0, 0.0)
WORKSPACE = ((-0.35, -0.35, -0.05), (0.35, 0.35, 0.5))


__all__ = [
    "DEFAULT_OBJECTS",
    "HD",
    "MOUNTING_PLATE",
    "TABLE_PLANE",
    "VGA",
    "WORKSPACE",
    "Box",
    "Camera",
    "Cylinder",
    "Frame",
    "Sphere",
    "clutter",
    "render",
    "render_frame",
    "two_camera_poses",
    "two_camera_scene",
]
