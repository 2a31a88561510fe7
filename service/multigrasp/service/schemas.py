"""Request and response models of ``POST /grasps`` (pydantic, so OpenAPI documents them).

Why the points are special: a real request carries two 640×480 clouds (≈600k numbers).
Validating those as pydantic lists costs more than the detection itself, so
:mod:`multigrasp.service.decoding` turns every encoding's points into numpy arrays *before*
the rest of the request is validated here; ``CloudIn.points`` exists in the schema so the
JSON form is documented, and is ``None`` once decoded. Everything else is validated by
pydantic, and semantic checks the core owns (a rotation that is not one, NaN points) come back
from the core as :class:`multigrasp.errors.InputError`.

Input models are *strict*: a boolean is only ``true``/``false``, a number only a JSON number
(``"1.5"`` and ``true`` are not numbers), an integer only an integer — so a field of the wrong
type is a 422 naming it rather than a value guessed at. The decoder validates the parts of a
cloud entry that describe its data (intrinsics, depth_scale, a PointCloud2 layout) with these
same models before it reads the data, so each rule is written once.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import AliasChoices, BaseModel, ConfigDict, Field, field_validator, model_validator

from multigrasp.budget import DEFAULT_MAX_SCORED

Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Vec4 = Annotated[list[float], Field(min_length=4, max_length=4)]
Row4 = Annotated[list[float], Field(min_length=4, max_length=4)]
Matrix4 = Annotated[
    list[Row4], Field(min_length=4, max_length=4, description="4×4 row-major homogeneous matrix")
]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)


class PoseIn(_Strict):
    """A pose as position (m) + unit quaternion **xyzw** (normalised by the server)."""

    position: Vec3
    quaternion: Vec4 = Field(description="x, y, z, w")

    @field_validator("quaternion")
    @classmethod
    def _normalisable(cls, value: list[float]) -> list[float]:
        # components near 1e200 overflow the norm to inf, and q / |q| to zeros: a 500 deep in scipy
        if not sum(v * v for v in value) < 1e300:
            raise ValueError(
                "quaternion components too large (or not finite); give a unit quaternion x, y, z, w"
            )
        return value


class EncodedArray(_Strict):
    """A binary array inside JSON: ``data`` is base64 of the raw little-endian bytes."""

    data: str = Field(description="base64 (standard alphabet) of the array's bytes, C order")
    shape: Annotated[list[Annotated[int, Field(ge=0)]], Field(min_length=2, max_length=2)] = Field(
        description="[N, 3]"
    )
    dtype: Literal["float32", "<f4", "float64", "<f8"] = Field("float32", description="little-endian")


Finite = Annotated[float, Field(allow_inf_nan=False)]
Pixels = Annotated[int, Field(ge=1, le=65535)]
DepthScale = Annotated[
    float,
    Field(
        gt=0,
        allow_inf_nan=False,
        strict=True,
        description="metres per depth unit (default 0.001 for 16-bit images, 1 for float images)",
    ),
]


class Intrinsics(_Strict):
    """Pinhole intrinsics of a rectified depth image, in pixels: either fx, fy, cx, cy or the 9
    numbers of ``K`` (row-major) — or a whole ROS 1 / ROS 2 ``sensor_msgs/CameraInfo`` as
    rosbridge sends it (``K``/``k`` is used; ``D``/``d`` must be all zeros, as it is for a
    rectified image; ``P``, ``R``, ``roi``, ``header``, binning are accepted and not used).
    width/height, when given, must match the image."""

    fx: Finite | None = Field(None, gt=0, description="focal length x (pixels)")
    fy: Finite | None = Field(None, gt=0, description="focal length y (pixels)")
    cx: Finite | None = Field(None, description="principal point x (pixels, 0 = centre of the first column)")
    cy: Finite | None = Field(None, description="principal point y (pixels)")
    K: Annotated[list[Finite], Field(min_length=9, max_length=9)] | None = Field(
        None, validation_alias=AliasChoices("K", "k"), description="CameraInfo K: fx 0 cx 0 fy cy 0 0 1"
    )
    skew: Finite | None = Field(None, description="K[0][1]; 0 for every common camera")
    width: Pixels | None = None
    height: Pixels | None = None
    D: Annotated[list[Finite], Field(max_length=64)] | None = Field(
        None,
        validation_alias=AliasChoices("D", "d"),
        description="CameraInfo D: must be all zeros (a rectified image); a non-zero D is refused",
    )
    distortion_model: str | None = Field(
        None, max_length=64, description="CameraInfo distortion_model (not used)"
    )
    R: Annotated[list[Finite], Field(min_length=9, max_length=9)] | None = Field(
        None, validation_alias=AliasChoices("R", "r"), description="CameraInfo R (not used)"
    )
    P: Annotated[list[Finite], Field(min_length=12, max_length=12)] | None = Field(
        None, validation_alias=AliasChoices("P", "p"), description="CameraInfo P (not used)"
    )
    binning_x: Annotated[int, Field(ge=0, le=65535)] | None = None
    binning_y: Annotated[int, Field(ge=0, le=65535)] | None = None
    roi: dict[str, Any] | None = Field(None, description="CameraInfo roi (not used)")
    header: dict[str, Any] | None = Field(None, description="CameraInfo header (not used)")

    @model_validator(mode="after")
    def _complete(self) -> Intrinsics:
        four = [self.fx, self.fy, self.cx, self.cy]
        if self.K is None and any(v is None for v in four):
            raise ValueError("give fx, fy, cx, cy (pixels) or the 9 numbers of CameraInfo K")
        if self.K is not None and any(v is not None for v in four):
            raise ValueError("give either K or fx, fy, cx, cy, not both")
        return self


class DepthIn(_Strict):
    """A depth image file inside JSON: a 16-bit grayscale PNG (millimetres) or an H×W ``.npy``
    (uint16 millimetres, float32 metres)."""

    data: str = Field(description="base64 (standard alphabet) of the PNG / .npy file; raw bytes in msgpack")


class PointFieldIn(BaseModel):
    """A ``sensor_msgs/PointField``. Fields other than x, y, z are ignored."""

    model_config = ConfigDict(extra="ignore", strict=True)

    name: str = Field(max_length=256)
    offset: int = Field(ge=0, le=65535, description="bytes from the start of the point")
    datatype: Annotated[int, Field(ge=1, le=8)] | str = Field(
        description="1–8: INT8 … FLOAT64 (or the name); x, y, z must be 7 (FLOAT32) or 8 (FLOAT64)"
    )
    count: int = Field(1, ge=1, le=65535)


class PointCloud2In(BaseModel):
    """A ``sensor_msgs/PointCloud2``'s layout and data (``header`` and other keys ignored)."""

    model_config = ConfigDict(extra="ignore", strict=True)

    height: int = Field(ge=1, le=2**31 - 1, description="1 for an unorganised cloud")
    width: int = Field(ge=1, le=2**31 - 1)
    fields: Annotated[list[PointFieldIn], Field(min_length=1, max_length=1024)]
    is_bigendian: bool = Field(False, description="a JSON boolean (ROS 1's uint8 0 / 1 is accepted too)")
    point_step: int = Field(ge=1, le=65535, description="bytes per point")
    row_step: int | None = Field(
        None, ge=1, le=2**32 - 1, description="bytes per row (default point_step × width)"
    )
    is_dense: bool | None = None
    data: str | None = Field(
        None,
        description="base64 of msg.data (what rosbridge sends); raw bytes in msgpack; omitted in multipart "
        "(the cloud's file part holds the bytes)",
    )

    @field_validator("is_bigendian", "is_dense", mode="before")
    @classmethod
    def _ros1_flag(cls, value: object) -> object:
        # rosbridge serialises ROS 1's bool as true/false, some bridges as uint8 0 / 1
        if type(value) is int and value in (0, 1):
            return bool(value)
        return value


class CloudIn(_Strict):
    """One camera's data — a cloud, a depth image or a PointCloud2 — with its camera→world pose."""

    points: list[Vec3] | EncodedArray | None = Field(
        None,
        description="N×3 points in metres, camera frame: nested lists or base64 float32. "
        "Omitted in the multipart form (the i-th `cloud` file part is the i-th cloud).",
    )
    depth: DepthIn | None = Field(
        None, description="a depth image instead of points (needs `intrinsics`); multipart: the file part"
    )
    intrinsics: Intrinsics | None = Field(None, description="pinhole intrinsics of the depth image")
    depth_scale: DepthScale | None = None
    pointcloud2: PointCloud2In | None = Field(None, description="a ROS PointCloud2 instead of points")
    camera_pose: PoseIn | Matrix4 | None = Field(
        None,
        description="camera→world: position+quaternion xyzw, or a 4×4 matrix. Omitted (on every cloud): the "
        "identity — points stay in the camera frame, and so do the grasps",
    )
    frame_id: str | None = Field(
        None, max_length=128, description="name of the world frame the pose maps into (echoed back)"
    )


class AxisBox(_Strict):
    """An axis-aligned box in the world frame."""

    min: Vec3
    max: Vec3

    @model_validator(mode="after")
    def _ordered(self) -> AxisBox:
        if any(lo >= hi for lo, hi in zip(self.min, self.max)):
            raise ValueError("each min must be smaller than the matching max")
        return self


class Plane(_Strict):
    """The plane a·x + b·y + c·z + d = 0 (world frame); (a, b, c) need not be unit length."""

    a: float
    b: float
    c: float
    d: float

    @model_validator(mode="after")
    def _nonzero(self) -> Plane:
        if self.a == 0 and self.b == 0 and self.c == 0:
            raise ValueError("(a, b, c) must not be all zero")
        return self


class Target(_Strict):
    """Grasp one object: sample candidates only inside a box, or only at masked points."""

    box: AxisBox | None = Field(None, description="world-frame box around the object")
    mask: list[list[bool]] | None = Field(
        None, description="per cloud, one boolean per input point: true = the object's points"
    )

    @model_validator(mode="after")
    def _one(self) -> Target:
        if (self.box is None) == (self.mask is None):
            raise ValueError("give exactly one of `box` or `mask`")
        return self


class ObstacleBox(_Strict):
    """A static box the hand must not hit (bin wall, robot base), world frame."""

    type: Literal["box"] = "box"
    center: Vec3
    half_extents: Vec3
    quaternion: Vec4 = Field([0.0, 0.0, 0.0, 1.0], description="orientation, xyzw")

    @field_validator("half_extents")
    @classmethod
    def _positive(cls, value: list[float]) -> list[float]:
        if any(v <= 0 for v in value):
            raise ValueError("half extents must be positive")
        return value


class ObstacleMesh(_Strict):
    """A small static triangle mesh (world frame): a surface, whose every triangle is tested
    exactly against the hand's boxes (a box wholly inside a closed mesh touches none)."""

    type: Literal["mesh"] = "mesh"
    vertices: Annotated[list[Vec3], Field(min_length=3, max_length=20000)]
    faces: Annotated[
        list[Annotated[list[Annotated[int, Field(ge=0)]], Field(min_length=3, max_length=3)]],
        Field(min_length=1, max_length=40000),
    ]


class FailedGraspIn(_Strict):
    """A grasp that was executed and failed: its ``pose`` and ``type`` as this service returned
    them (the palm pose at grasp time), in the world frame of the camera poses."""

    pose: PoseIn | Matrix4 = Field(
        description="palm pose at grasp time: position+quaternion xyzw, or a 4×4 matrix"
    )
    type: str = Field(description="grasp type name, e.g. pincher")


class HistoryIn(_Strict):
    """Recent failed attempts: candidates of the same type within ``radius`` of a failure's
    candidate point and within ``angle_deg`` of its hand frame (a 180° turn about the approach
    counts as the same frame) have their probability multiplied by ``factor``, once per matching
    failure, before ranking (``counts.history_downweighted`` says how many pairs)."""

    failures: Annotated[list[FailedGraspIn], Field(max_length=100)] = Field(
        default_factory=list, description="most recent last; at most 100"
    )
    radius: float = Field(
        0.02, ge=0.0, le=1.0, description="m, between candidate points (GEN's frame radius)"
    )
    angle_deg: float = Field(20.0, ge=0.0, le=180.0, description="degrees, between hand frames")
    factor: float = Field(
        0.5, ge=0.0, le=1.0, description="per matching failure; 0 drops repeats, 1 ignores them"
    )


class SegmentsIn(_Strict):
    """Object-aware candidates: the table-free cloud is split into objects by DBSCAN (scipy)
    and a (candidate, type) whose closing volume holds points of more than one object is
    rejected (``counts.segments``, ``counts.after_segments``)."""

    enabled: bool = True
    eps: float = Field(
        0.01,
        gt=0.0,
        le=0.03,
        description="DBSCAN neighbourhood radius, m (≈ 3 voxels; the cost grows as eps²)",
    )
    min_points: int = Field(10, ge=1, le=1000, description="DBSCAN points within eps for a core point")


class SuppressionIn(_Strict):
    """When two poses are the same grasp under ``ranking: distinct``: candidate points within
    ``radius`` and hand frames within ``angle_deg`` (a 180° turn about the approach counts as the
    same frame). 0 and 0 keep every candidate's best type (one grasp per candidate)."""

    radius: float = Field(0.02, ge=0.0, le=1.0, description="m, between candidate points (contact points)")
    angle_deg: float = Field(20.0, ge=0.0, le=180.0, description="degrees, rotation between hand frames")


class ApproachIn(_Strict):
    """Only grasps whose approach (+z of the gripper frame: the direction the hand moves in,
    world frame) lies within ``max_angle_deg`` of ``direction``; the rest are neither scored nor
    returned (``counts.after_approach_cone``)."""

    direction: Vec3 = Field(description="world frame, any length; [0, 0, -1] is straight down (top-down)")
    max_angle_deg: float = Field(30.0, ge=0.0, le=180.0, description="half-angle of the cone")

    @field_validator("direction")
    @classmethod
    def _nonzero(cls, value: list[float]) -> list[float]:
        if not 1e-18 < sum(v * v for v in value) < 1e300:
            raise ValueError("give a non-zero, finite direction, e.g. [0, 0, -1] for top-down")
        return value


class GraspRequest(_Strict):
    """``POST /grasps``: clouds + camera poses and the detection options."""

    clouds: Annotated[list[CloudIn], Field(min_length=1)]
    workspace: AxisBox | None = Field(None, description="crop the merged cloud to this box")
    table: Plane | Literal["auto", "none"] | None = Field(
        "auto",
        description="remove the table: a known plane, `auto` (the default: RANSAC's largest plane if it is "
        "large, extends around what stands on it and has the points on one side — else nothing is removed and "
        "a `table_not_found` warning says why), or null / `none` (there is no table: keep every point)",
    )
    num_candidates: int = Field(400, ge=2, description="k, candidates in the first round")
    grasp_types: list[str] | None = Field(
        None, min_length=1, description="only these types (the paper's masking); default all"
    )
    target: Target | None = None
    top_k: int = Field(10, ge=1, le=10000, description="return at most this many grasps")
    min_probability: float = Field(0.0, ge=0.0, le=1.0)
    max_retries: int = Field(
        2,
        ge=0,
        le=2,
        description=(
            "more rounds, doubling k, when nothing is feasible (the paper's protocol: at most 2; each "
            "round doubles the work, so more is refused rather than risking a request that outlives its caller)"
        ),
    )
    seed: int = Field(0, ge=0, le=2**32 - 1)
    voxel_size: float = Field(0.003, ge=0.0, le=0.05, description="voxel downsampling (m); 0 = off")
    max_scored: int | None = Field(
        DEFAULT_MAX_SCORED,
        ge=0,
        description="scoring budget: at most this many candidate crops go through the network per round; when "
        "more are feasible, a seeded farthest-point spread of them over the scene is scored "
        "(`counts.not_scored_budget` says how many were left out). 0 or null: score every feasible candidate "
        "(the paper's protocol; the network time then grows with k)",
        examples=[64],
    )
    placement_margin: float = Field(
        0.002,
        ge=0.0,
        le=0.05,
        description="finger placement: the least clearance (m) of the whole closing hand from the table and "
        "the obstacles; the palm backs off along the approach (fingertip types up to 4 cm) until it holds, "
        "and a (candidate, type) no depth clears is rejected (`counts.no_placement`)",
    )
    auto_workspace: bool = Field(
        True,
        description="with no `workspace` and a table: grasp only over the table's extent (its inliers' hull + "
        "2 cm); points beside it (a mounting plate, the robot's base) still count as obstacles. "
        "`counts.outside_table_extent` and an `outside_table_extent` warning say how many points it left out; "
        "false grasps anywhere",
    )
    obstacles: list[Annotated[ObstacleBox | ObstacleMesh, Field(discriminator="type")]] = Field(
        default_factory=list, max_length=64
    )
    history: HistoryIn | None = Field(
        None, description="recent failed attempts, so the same grasp is not proposed again (default: none)"
    )
    segments: SegmentsIn | None = Field(
        None,
        description="object-aware candidates: true (default parameters) or {eps, min_points}; false / null: off, "
        "the default until it measures better in the clearing benchmark",
    )

    ranking: Literal["distinct", "per_type"] = Field(
        "distinct",
        description="`distinct` (default): the best type of each pose, then poses that are the same grasp as a "
        "better one (`suppression`) are dropped — each grasp lists its pose's other types in `probabilities` and "
        "`feasible_types`; `per_type`: every feasible (pose, type) pair, the paper's list",
    )
    suppression: SuppressionIn = Field(
        default_factory=SuppressionIn,
        description="with `ranking: distinct`: how close two poses may be and still both be returned",
        examples=[{"radius": 0.02, "angle_deg": 20.0}],
    )
    approach: ApproachIn | None = Field(
        None,
        description="only approaches inside this cone (world frame); default: any direction",
        examples=[{"direction": [0.0, 0.0, -1.0], "max_angle_deg": 30.0}],
    )
    tool_frame: PoseIn | Matrix4 | None = Field(
        None,
        description="the robot's TCP in the palm frame (palm→tool: position + quaternion xyzw, or a 4×4; at most 2 m), so "
        "each grasp's `tool_pose` = `pose` · tool_frame is what the arm is commanded to; default: the gripper "
        "spec's, else the palm frame itself",
        examples=[{"position": [0.0, 0.0, -0.05], "quaternion": [0.0, 0.0, 0.0, 1.0]}],
    )

    @field_validator("segments", mode="before")
    @classmethod
    def _segments_flag(cls, value: object) -> object:
        # true / false are shorthands; a bool | model union would name its branches in errors
        if value is True:
            return {}
        if value is False:
            return None
        return value


# ---------------------------------------------------------------------------------------- out
class PoseOut(BaseModel):
    position: list[float]
    quaternion: list[float] = Field(description="x, y, z, w")
    matrix: list[list[float]]


class GraspOut(BaseModel):
    """One grasp: a palm pose, a grasp type, and the network's probability of success."""

    id: int = Field(description="rank, 0 = best")
    type: str
    type_index: int
    probability: float
    probabilities: dict[str, float] = Field(description="all n types' probabilities for this candidate pose")
    feasible_types: list[str] = Field(
        description="the types feasible at this pose (passed the filters, allowed by `grasp_types`), best "
        "first: the alternatives when `type` cannot be executed"
    )
    pose: PoseOut = Field(
        description="palm frame at grasp time: c − palm_offset·approach (the type's d, plus the finger "
        "placement's back-off where the hand had to stay clear of the table or an obstacle while closing)"
    )
    pregrasp: PoseOut = Field(description="palm frame before the straight approach")
    tool_pose: PoseOut = Field(
        description="the robot's TCP at grasp time: `pose` · tool_frame (equal to `pose` without a tool frame)"
    )
    tool_pregrasp: PoseOut = Field(description="the TCP at the pre-grasp: `pregrasp` · tool_frame")
    contact_point: list[float] = Field(description="candidate point c")
    palm_offset: float = Field(
        description="m from contact_point back to the palm along −approach: the type's nominal d (1.9 cm "
        "power, 8.22 cm precision) plus the placement's back-off (0 where the nominal hand fits)"
    )
    approach: list[float] = Field(description="+z of the gripper frame")
    closing: list[float] = Field(description="+x of the gripper frame (thumb → fingers)")
    axis: list[float] = Field(description="+y = approach × closing")
    candidate_index: int


class ModelRef(BaseModel):
    name: str
    version: str


class WarningOut(BaseModel):
    """Something the service assumed or could not do; the grasps are still valid."""

    code: str = Field(description="machine-readable: table_not_found, many_invalid_points, camera_frame")
    message: str = Field(description="what happened and what to send instead")


class ChecksOut(BaseModel):
    """Which scene checks ran: the approach-from-below check needs "up" (the table normal)."""

    table: Literal["given", "found", "not_found", "none"] = Field(
        description="the plane came with the request, `auto` found one, `auto` found none, or no table"
    )
    table_plane: list[float] | None = Field(
        None, description="(a, b, c, d) used, unit normal toward the cameras; null without a table"
    )
    approach_from_below: Literal["applied", "skipped"] = Field(
        description="grasps approaching from below the table removed (applied) or not checked (no table known)"
    )


class GraspResponse(BaseModel):
    request_id: str
    frame_id: str | None
    grasps: list[GraspOut]
    counts: dict[str, int] = Field(
        description="points and candidates surviving each stage; points_received, invalid_points (NaN, inf, "
        "zero depth: dropped), points_in (the valid ones), after_workspace, after_table, after_voxel, "
        "outside_table_extent (points the auto workspace leaves ungrasped), organised_clouds (clouds read on "
        "their pixel grid), …, scored (crops the network scored), not_scored_budget (feasible candidates the "
        "scoring budget `max_scored` left unscored)"
    )
    timings_ms: dict[str, float]
    rounds: int = Field(description="detection rounds run (1 + retries used)")
    num_candidates: int = Field(description="k of the last round")
    model: ModelRef
    warnings: list[WarningOut] = Field(default_factory=list)
    checks: ChecksOut | None = None
    outcome_id: str | None = Field(
        None,
        description="with outcome storage on: the id to report outcomes under (POST /grasps/{outcome_id}/outcomes); "
        "null when this response was not stored",
    )


class ErrorBody(BaseModel):
    code: str = Field(description="machine-readable: invalid_input, decode_error, too_large, …")
    message: str = Field(description="what is wrong and how to fix it")
    field: str | None = Field(None, description="dotted path of the offending field, if any")


class ErrorResponse(BaseModel):
    error: ErrorBody


class Health(BaseModel):
    status: str


class Readiness(BaseModel):
    ready: bool
    reason: str | None = None
    model: ModelRef | None = None
    failed: bool = Field(
        False,
        description="the model failed to load: this process will not become ready; fix the model or settings and restart it",
    )
