"""Request and response models of ``POST /grasps`` (pydantic, so OpenAPI documents them).

Why the points are special: a real request carries two 640×480 clouds (≈600k numbers).
Validating those as pydantic lists costs more than the detection itself, so
:mod:`multigrasp.service.decoding` turns every encoding's points into numpy arrays *before*
the rest of the request is validated here; ``CloudIn.points`` exists in the schema so the
JSON form is documented, and is ``None`` once decoded. Everything else is validated by
pydantic, and semantic checks the core owns (a rotation that is not one, NaN points) come back
from the core as :class:`multigrasp.errors.InputError`.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Vec4 = Annotated[list[float], Field(min_length=4, max_length=4)]
Row4 = Annotated[list[float], Field(min_length=4, max_length=4)]
Matrix4 = Annotated[list[Row4], Field(min_length=4, max_length=4, description="4×4 row-major homogeneous matrix")]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class PoseIn(_Strict):
    """A pose as position (m) + unit quaternion **xyzw** (normalised by the server)."""

    position: Vec3
    quaternion: Vec4 = Field(description="x, y, z, w")

    @field_validator("quaternion")
    @classmethod
    def _normalisable(cls, value: list[float]) -> list[float]:
        # components near 1e200 overflow the norm to inf, and q / |q| to zeros: a 500 deep in scipy
        if not sum(v * v for v in value) < 1e300:
            raise ValueError("quaternion components too large (or not finite); give a unit quaternion x, y, z, w")
        return value


class EncodedArray(_Strict):
    """A binary array inside JSON: ``data`` is base64 of the raw little-endian bytes."""

    data: str = Field(description="base64 (standard alphabet) of the array's bytes, C order")
    shape: Annotated[list[Annotated[int, Field(ge=0)]], Field(min_length=2, max_length=2)] = Field(
        description="[N, 3]"
    )
    dtype: Literal["float32", "<f4", "float64", "<f8"] = Field("float32", description="little-endian")


class CloudIn(_Strict):
    """One depth camera's cloud, in the camera frame, with its camera→world pose."""

    points: list[Vec3] | EncodedArray | None = Field(
        None,
        description="N×3 points in metres, camera frame: nested lists or base64 float32. "
        "Omitted in the multipart form (the i-th `cloud` file part is the i-th cloud).",
    )
    camera_pose: PoseIn | Matrix4 = Field(description="camera→world: position+quaternion xyzw, or a 4×4 matrix")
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
    """A small static triangle mesh (world frame)."""

    type: Literal["mesh"] = "mesh"
    vertices: Annotated[list[Vec3], Field(min_length=3, max_length=20000)]
    faces: Annotated[
        list[Annotated[list[Annotated[int, Field(ge=0)]], Field(min_length=3, max_length=3)]],
        Field(min_length=1, max_length=40000),
    ]


class GraspRequest(_Strict):
    """``POST /grasps``: clouds + camera poses and the detection options."""

    clouds: Annotated[list[CloudIn], Field(min_length=1)]
    workspace: AxisBox | None = Field(None, description="crop the merged cloud to this box")
    table: Plane | Literal["auto"] | None = Field(
        "auto", description="remove the table: a known plane, `auto` (RANSAC, the default), or null (keep it)"
    )
    num_candidates: int = Field(400, ge=2, description="k, candidates in the first round")
    grasp_types: list[str] | None = Field(
        None, min_length=1, description="only these types (the paper's masking); default all"
    )
    target: Target | None = None
    top_k: int = Field(10, ge=1, le=10000, description="return at most this many grasps")
    min_probability: float = Field(0.0, ge=0.0, le=1.0)
    max_retries: int = Field(
        2, ge=0, le=2,
        description=(
            "more rounds, doubling k, when nothing is feasible (the paper's protocol: at most 2; each "
            "round doubles the work, so more is refused rather than risking a request that outlives its caller)"
        ),
    )
    seed: int = Field(0, ge=0, le=2**32 - 1)
    voxel_size: float = Field(0.003, ge=0.0, le=0.05, description="voxel downsampling (m); 0 = off")
    obstacles: list[Annotated[ObstacleBox | ObstacleMesh, Field(discriminator="type")]] = Field(
        default_factory=list, max_length=64
    )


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
    probabilities: dict[str, float] = Field(description="all n types' probabilities for this candidate")
    pose: PoseOut = Field(description="palm frame at grasp time: c − d·approach")
    pregrasp: PoseOut = Field(description="palm frame before the straight approach")
    contact_point: list[float] = Field(description="candidate point c")
    approach: list[float] = Field(description="+z of the gripper frame")
    closing: list[float] = Field(description="+x of the gripper frame (thumb → fingers)")
    axis: list[float] = Field(description="+y = approach × closing")
    candidate_index: int


class ModelRef(BaseModel):
    name: str
    version: str


class GraspResponse(BaseModel):
    request_id: str
    frame_id: str | None
    grasps: list[GraspOut]
    counts: dict[str, int] = Field(description="points and candidates surviving each stage")
    timings_ms: dict[str, float]
    rounds: int = Field(description="detection rounds run (1 + retries used)")
    num_candidates: int = Field(description="k of the last round")
    model: ModelRef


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
