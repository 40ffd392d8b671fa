# Type stubs of the foresight package (python/foresight/__init__.py and the
# compiled _foresight module), for editors and type checkers.
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

class InputError(ValueError): ...
class SessionError(ValueError): ...

class Map:
    path: str
    node_count: int
    nodes: npt.NDArray[np.float64]  # N x 2, metres
    edges: npt.NDArray[np.int64]  # E x 2 node indices
    destinations: List[Tuple[str, int]]
    step_seconds: float
    robot: Dict[str, float]  # radius_m, speed_mps, fov_deg, range_m, rotate_s
    graph_quality: Dict[str, Any]
    def visible_nodes(self, k: int) -> List[int]: ...
    def fov_nodes(self, k: int) -> List[List[int]]: ...
    def robot_distances_from(self, k: int) -> npt.NDArray[np.float64]: ...
    def node_at(self, x: float, y: float) -> Optional[int]: ...
    def info(self) -> Dict[str, Any]: ...

def load(path: str) -> Map: ...
def compile(input_yaml: str, output_fsm: str, progress: bool = ..., **options: Any) -> Map: ...

class Observation:
    pose: Tuple[float, float, float]
    elapsed_s: float
    person: Optional[Tuple[float, float]]
    rotated_last_step: bool
    observed_nodes: Optional[List[int]]
    def __init__(
        self,
        pose: Sequence[float] = ...,
        elapsed_s: float = ...,
        person: Optional[Sequence[float]] = ...,
        rotated_last_step: bool = ...,
        observed_nodes: Optional[Sequence[int]] = ...,
    ) -> None: ...

class Decision:
    kind: str  # "move", "observe", "wait"
    mode: str  # "searching", "following", "refinding"
    finished: bool
    reason: Optional[str]  # "time_limit", "person_lost"
    path: npt.NDArray[np.float64]  # K x 2, from the robot's position
    waypoints: npt.NDArray[np.float64]
    route: List[int]
    stop: int
    target_node: Optional[int]
    target_position: Optional[Tuple[float, float]]
    robot_node: Optional[int]
    person_visible: bool
    person_position: Optional[Tuple[float, float]]
    step: int
    new_plan: bool
    switched_to_greedy: bool
    predicted_node: Optional[int]

class SearchSession:
    belief: npt.NDArray[np.float64]
    finished: bool
    step_seconds: float
    rotation_steps: int
    map: Map
    options: Dict[str, Any]
    def __init__(self, map: Map, selector: str = ..., seed: int = ..., **options: Any) -> None: ...
    def step(self, observation: Observation) -> Decision: ...
    def reset(self) -> None: ...
    @staticmethod
    def defaults() -> Dict[str, Any]: ...

class FollowSession:
    started: bool
    particles: Optional[npt.NDArray[np.float64]]  # P x 2
    belief: Optional[npt.NDArray[np.float64]]
    step_seconds: float
    map: Map
    options: Dict[str, Any]
    def __init__(
        self, map: Map, policy: Optional[str] = ..., seed: int = ..., start: Optional[str] = ..., **options: Any
    ) -> None: ...
    def step(self, observation: Observation) -> Decision: ...
    def reset(self) -> None: ...
    def start(self, destination: str) -> None: ...
    def start_at(self, position: Sequence[float]) -> None: ...
    @staticmethod
    def defaults() -> Dict[str, Any]: ...

class AssistSession:
    mode: str
    belief: Optional[npt.NDArray[np.float64]]
    particles: Optional[npt.NDArray[np.float64]]
    step_seconds: float
    map: Map
    options: Dict[str, Any]
    def __init__(self, map: Map, policy: str, seed: int = ..., **options: Any) -> None: ...
    def step(self, observation: Observation) -> Decision: ...
    def reset(self) -> None: ...
    @staticmethod
    def defaults() -> Dict[str, Any]: ...

class TeamMethod:
    coordinated: "TeamMethod"
    shared: "TeamMethod"
    independent: "TeamMethod"
    name: str
    value: int

class TeamSession:
    robots: List[int]
    belief: npt.NDArray[np.float64]
    method: TeamMethod
    finished: bool
    step_seconds: float
    map: Map
    options: Dict[str, Any]
    def __init__(self, map: Map, method: Any = ..., robots: int = ..., **options: Any) -> None: ...
    def step(self, observations: Sequence[Observation]) -> List[Decision]: ...
    def add_robot(self) -> int: ...
    def remove_robot(self, id: int) -> None: ...
    def robot_belief(self, id: int) -> npt.NDArray[np.float64]: ...
    def last_decision(self, id: int) -> Decision: ...
    @staticmethod
    def defaults() -> Dict[str, Any]: ...

def find_bench(
    scenario: str,
    runs: Optional[int] = ...,
    seed: Optional[int] = ...,
    methods: Optional[Sequence[str]] = ...,
    threads: Optional[int] = ...,
    progress: bool = ...,
    **options: Any,
) -> Dict[str, Any]: ...
def follow_bench(
    scenario: str,
    policy: Optional[str] = ...,
    runs: Optional[int] = ...,
    seed: Optional[int] = ...,
    methods: Optional[Sequence[str]] = ...,
    threads: Optional[int] = ...,
    progress: bool = ...,
    **options: Any,
) -> Dict[str, Any]: ...
def assist_bench(
    scenario: str,
    policy: Optional[str] = ...,
    runs: Optional[int] = ...,
    seed: Optional[int] = ...,
    methods: Optional[Sequence[str]] = ...,
    threads: Optional[int] = ...,
    progress: bool = ...,
    **options: Any,
) -> Dict[str, Any]: ...
def known_bench(
    environment: str,
    runs_per_trajectory: Optional[int] = ...,
    seed: Optional[int] = ...,
    threads: Optional[int] = ...,
    progress: bool = ...,
    **options: Any,
) -> Dict[str, Any]: ...
