# Type stubs of the invoc package (the extension invoc._invoc); docs/python.md has the details.
import os
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]
PathLike = Union[str, os.PathLike]
ProblemLike = Union["Problem", PathLike, Dict[str, Any]]
Progress = Optional[Callable[[Dict[str, Any]], Optional[bool]]]

class InputError(ValueError):
    file: str
    line: int      # 1-based; 0 = unknown
    column: int    # 1-based; 0 = unknown
    message: str

class Problem:
    file: str
    directory: str
    yaml: str
    model: str
    description: str
    intervals: int
    terms: List[str]
    weights: Array
    has_source: bool

def load_problem(path: PathLike) -> Problem: ...
def problem_from_dict(problem: Dict[str, Any], directory: Optional[PathLike] = ...) -> Problem: ...

class Recording:
    def __init__(self, time: npt.ArrayLike, hand: npt.ArrayLike,
                 elbow: Optional[npt.ArrayLike] = ...) -> None: ...
    time: Array             # (N,) s
    hand: Array             # (N, 3) m
    elbow: Optional[Array]  # (N, 3) m
    def __len__(self) -> int: ...

class Motion:
    time: Array                # (N,) s
    q: Array                   # (N, joints) rad
    joint_names: List[str]
    points: Dict[str, Array]   # name -> (N, 3) m
    hand: Optional[Array]      # (N, 3) m
    elbow: Optional[Array]     # (N, 3) m
    def resample(self, dt: float) -> "Motion": ...
    def __len__(self) -> int: ...

class SolveResult:
    status: str
    message: str
    solved: bool
    iterations: int
    objective: float
    report: Dict[str, Any]
    model: str
    joint_names: List[str]
    intervals: int
    duration: float
    duration_free: bool
    initial_duration: float
    shortest_duration: Optional[float]
    terms: List[str]
    weights: Array
    term_values: Array
    references: Array
    start_q: Array
    goal_q: Array
    motion: Motion
    timing: Dict[str, float]
    warnings: List[str]
    stopped_by: Optional[BaseException]
    def write(self, folder: PathLike) -> None: ...

class IdentifyResult:
    status: str
    message: str
    converged: bool
    method: str
    count_word: str
    iterations: int
    objective: float
    report: Dict[str, Any]
    terms: List[str]
    initial_weights: Array
    weights: Array
    rmsd_mm: float
    fit_residual_mm: float
    single_term_rmsd_mm: Array
    single_term_status: List[str]
    term_values: Array
    references: Array
    start_q: Array
    goal_q: Array
    motion: Motion
    recording: Recording
    smoothed: Recording
    identifiability: Dict[str, Any]
    weight_uncertainty: Dict[str, Any]
    weight_bootstrap: Optional[Dict[str, Any]]
    bootstrap_weights: Optional[Array]   # (replicas, terms)
    method_figures: Dict[str, Any]
    range_warnings: List[str]
    timing: Dict[str, float]
    warnings: List[str]
    stopped_by: Optional[BaseException]
    def write(self, folder: PathLike) -> None: ...

class SweepResult:
    status: str
    message: str
    terms: List[str]
    total: int
    done: int
    succeeded: int
    crashed: int
    iterations: int
    runs: List[Dict[str, Any]]
    initial_weights: Array  # (runs, terms)
    final_weights: Array    # (runs, terms)
    objectives: Array       # (runs,)
    rmsd_mm: Array          # (runs,)
    run_status: List[str]
    solutions: List[Dict[str, Any]]
    timing: Dict[str, float]
    warnings: List[str]
    stopped_by: Optional[BaseException]
    def write(self, folder: PathLike) -> None: ...

class TransferResult:
    status: str
    message: str
    ok: bool
    report: Dict[str, Any]
    duration: float
    initial_duration: float
    rounds: int
    duration_mode: str
    time_weight: float
    binding_limit: Dict[str, Any]
    iterations: int
    robot: str
    joint_names: List[str]
    velocity_limits: Array
    start_q: Array
    goal_q: Array
    terms: List[str]
    weights: Array
    term_values: Array
    motion: Motion
    reference: Dict[str, Any]
    executed: Dict[str, Any]
    within_limits: bool
    planned_goal_error: float
    executed_goal_error: float
    warnings: List[str]
    stopped_by: Optional[BaseException]
    def write(self, folder: PathLike) -> None: ...

class ClusterResult:
    status: str
    k: int
    k_chosen_by: str
    names: List[str]
    motions: List[Recording]
    labels: List[int]
    sizes: List[int]
    silhouette: float
    medoids: List[int]
    inertia: float
    distances: Array  # (N, N)
    representatives: List[Recording]
    warnings: List[str]
    stopped_by: Optional[BaseException]
    def write(self, folder: PathLike) -> None: ...

class SynthesizeResult:
    status: str
    message: str
    solves: int
    joints: List[str]
    time: Array
    poses: Array  # (frames, joints, 3) mm
    labels: List[str]
    segments: int
    warnings: List[str]
    stopped_by: Optional[BaseException]
    def write(self, folder: PathLike) -> None: ...

class SparsityResult:
    status: str
    model: str
    cases: List[Dict[str, Any]]
    def write(self, folder: PathLike) -> None: ...

class KitchenPipelineResult:
    status: str
    terms: List[str]
    k: int
    labels: List[int]
    clusters: List[Dict[str, Any]]
    weights: Array  # (clusters, terms)
    failed_clusters: int
    warnings: List[str]
    stopped_by: Optional[BaseException]
    def write(self, folder: PathLike) -> None: ...

class Model:
    def __init__(self, name_or_path: PathLike) -> None: ...
    @staticmethod
    def of(problem: ProblemLike) -> "Model": ...
    name: str
    dof: int
    joint_names: List[str]
    points: List[str]
    def forward_kinematics(self, q: npt.ArrayLike) -> Dict[str, Array]: ...
    def inverse_dynamics(self, q: npt.ArrayLike, qd: npt.ArrayLike, qdd: npt.ArrayLike) -> Array: ...
    def mass_matrix(self, q: npt.ArrayLike) -> Array: ...

def solve(problem: ProblemLike, *, progress: Progress = ...) -> SolveResult: ...
def identify(problem: ProblemLike, *, recording: Optional[Recording] = ..., method: Optional[str] = ...,
             method_options: Optional[Dict[str, Union[float, str]]] = ...,
             bootstrap: Optional[int] = ..., bootstrap_workers: int = ...,
             bootstrap_seed: int = ...,
             progress: Progress = ...) -> IdentifyResult: ...
def sweep(problem: ProblemLike, *, recording: Optional[Recording] = ..., inits: int = ...,
          init: str = ..., seed: int = ..., starts: Optional[npt.ArrayLike] = ..., workers: int = ...,
          cluster_tolerance: float = ..., method_options: Optional[Dict[str, Union[float, str]]] = ...,
          progress: Progress = ...) -> SweepResult: ...
def transfer(problem: ProblemLike, *, progress: Progress = ...) -> TransferResult: ...
def cluster(file: PathLike, *, threads: int = ..., progress: Progress = ...) -> ClusterResult: ...
def synthesize(file: PathLike, *, progress: Progress = ...) -> SynthesizeResult: ...
def sparsity(file: PathLike, *, cases: Optional[Sequence[Tuple[int, str]]] = ...,
             orderings: bool = ...) -> SparsityResult: ...
def kitchen_pipeline(file: PathLike, *, threads: int = ..., progress: Progress = ...) -> KitchenPipelineResult: ...
def method_names() -> List[str]: ...
