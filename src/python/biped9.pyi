# Type stubs of the Python module biped9 (src/python, docs/python.md): the planar 9-DOF biped's
# terms of (49), H_T q̈ + C_T q̇ + g_T = τ + J_cᵀ F_c, its forward dynamics, and its scenarios
# simulated and checked. SI units; q = (x, y, psi, q1..q6). Arrays are read-only float64 views.
import os
from typing import Any, Literal, Mapping, Sequence, TypedDict, Union

import numpy as np
import numpy.typing as npt

Vector = Union[Sequence[float], npt.ArrayLike]
Array = npt.NDArray[np.float64]
PathLike = Union[str, os.PathLike[str]]

class InputError(ValueError):
    """Bad input: the message names the argument, or the file and field (as the CLI's)."""

class Terms:
    """The terms of (49) at one state, each a read-only view of this object's memory."""
    @property
    def q(self) -> Array: ...
    @property
    def qd(self) -> Array: ...
    @property
    def H(self) -> Array:
        """H_T, 9×9, kg and kg·m."""
    @property
    def h(self) -> Array:
        """C_T q̇ + g_T, 9."""
    @property
    def C_qd(self) -> Array: ...
    @property
    def g(self) -> Array: ...
    @property
    def Jc(self) -> Array:
        """J_c, 6×9: the toes' ẋ, ẏ and the feet's ω, leg 1 then leg 2."""
    @property
    def Jcdot_qd(self) -> Array: ...
    @property
    def toes(self) -> Array:
        """2×2: row j is toe j+1's position in Σ0, m."""
    @property
    def com(self) -> Array:
        """The whole robot's centre of mass p_G, m."""
    @property
    def J_com(self) -> Array:
        """J_G, 2×9: ṗ_G = J_G q̇."""
    @property
    def Jdot_qd_com(self) -> Array: ...
    @property
    def A_G(self) -> Array:
        """The centroidal momentum matrix, 3×9: (M ẋ_G, M ẏ_G, k_G) = A_G q̇."""
    @property
    def Adot_qd_G(self) -> Array: ...
    @property
    def mass(self) -> float: ...
    @property
    def kinetic_energy(self) -> float: ...
    @property
    def potential_energy(self) -> float: ...

class ForwardDynamics:
    @property
    def qdd(self) -> Array: ...
    @property
    def F_c(self) -> Array:
        """The toe wrenches (fx1, fy1, n1, fx2, fy2, n2), N and N·m; zero for a free foot."""

class Robot:
    def __init__(self) -> None:
        """Table II."""
    @staticmethod
    def load(path: PathLike) -> Robot:
        """A robot file (JSON, docs/files.md "Robot files")."""
    @staticmethod
    def from_dict(parameters: Mapping[str, Any]) -> Robot:
        """The same from a dict in the robot file's format."""
    def to_dict(self) -> dict[str, Any]: ...
    @property
    def mass(self) -> float: ...
    @property
    def gravity(self) -> float: ...
    def terms(self, q: Vector, qd: Vector | None = None) -> Terms: ...
    def forward_dynamics(self, q: Vector, qd: Vector, tau: Vector,
                         held: Sequence[bool] = (False, False)) -> ForwardDynamics:
        """tau: 6 joint torques (tau1..tau6) or 9 generalized forces; held: (foot 1, foot 2)."""

class Check(TypedDict):
    id: str
    name: str
    value: float
    threshold: float
    at_least: bool
    unit: str
    detail: str
    applicable: bool

class Transition(TypedDict):
    t: float
    cause: str
    plan_index: int
    impact: bool
    kinetic_before: float
    kinetic_after: float
    residual: float
    impulse: Array

class Run:
    @property
    def name(self) -> str: ...
    @property
    def kind(self) -> str: ...
    @property
    def columns(self) -> dict[str, npt.NDArray[Any]]:
        """The CSV's columns by name (float64 views of one block; "phase" as str)."""
    @property
    def verdict(self) -> Literal["pass", "fail"]: ...
    @property
    def failure(self) -> str | None: ...
    @property
    def checks(self) -> list[Check]:
        """Each also has "pass" (bool)."""
    @property
    def transitions(self) -> list[Transition]:
        """Each also has "from" and "to" (phase names)."""
    def csv(self) -> bytes: ...
    def write_csv(self, path: PathLike) -> None: ...
    def transition_log(self) -> str: ...

def simulate(scenario: Union[str, os.PathLike[str], Mapping[str, Any]], robot: Robot | None = None,
             *, duration: float = ..., output_dt: float = ..., q0: Vector = ...,
             qd0: Vector = ...) -> Run: ...

class Comparison:
    @property
    def engine(self) -> Literal["box2d", "mujoco"]: ...
    @property
    def run(self) -> Run:
        """The model's side: the scenario's run, as simulate returns it."""
    @property
    def columns(self) -> dict[str, npt.NDArray[Any]]:
        """Box2D: the ragdoll's side, its CSV's columns by name ("phase" as str); MuJoCo: none."""
    @property
    def checks(self) -> list[Check]:
        """The engine's checks (ids box2d_* or mujoco_*), each also with "pass" (bool)."""
    @property
    def verdict(self) -> Literal["pass", "fail"]: ...

def compare(scenario: Union[str, os.PathLike[str], Mapping[str, Any]], robot: Robot | None = None,
            engine: Literal["box2d", "mujoco"] = "box2d", *, duration: float = ...,
            output_dt: float = ..., q0: Vector = ..., qd0: Vector = ...) -> Comparison: ...

class Sweep:
    @property
    def folder(self) -> str: ...
    @property
    def rows(self) -> list[dict[str, Any]]:
        """runs.csv's rows: id (int), the varied fields (float), verdict, check, cause (str),
        the margins and Box2D metrics (float, None where not measured)."""
    @property
    def passed(self) -> int: ...
    @property
    def failed(self) -> int: ...
    @property
    def refused(self) -> int: ...

def sweep(file: PathLike, out: PathLike | None = None, jobs: int | None = None,
          box2d: bool = False, all_variant_files: bool = False) -> Sweep: ...

def render_frame(run: Run, t: float | None = None, width: int = 640,
                 height: int = 360) -> npt.NDArray[np.uint8]:
    """height × width × 3, RGB, rows from the top."""

def render(run: Run, out: PathLike, width: int = 1280, height: int = 720,
           fps: float = 30) -> int:
    """An animated WebP (OUT ends in .webp); the number of frames."""
