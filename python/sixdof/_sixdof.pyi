"""Type stubs of the extension module (SI units, radians)."""

from typing import Any, Literal, Optional, Sequence, Union

from ._results import Handling, History, Linearization, Modes, Report

BUILTIN: list[str]

class SixdofError(Exception): ...
class FileError(SixdofError): ...
class InputError(SixdofError): ...
class TrimError(SixdofError): ...
class ModesError(SixdofError): ...
class SimulationError(SixdofError): ...

class Aircraft:
    @staticmethod
    def builtin(name: str, atmosphere: Optional[str] = None,
                settings: Optional[dict[str, float]] = None) -> "Aircraft": ...
    @staticmethod
    def load(path: str, atmosphere: Optional[str] = None,
             settings: Optional[dict[str, float]] = None) -> "Aircraft": ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def mass(self) -> float: ...
    @property
    def controls(self) -> list[str]: ...
    @property
    def control_units(self) -> list[tuple[str, str]]: ...
    @property
    def states(self) -> list[str]: ...
    @property
    def reference(self) -> tuple[float, float]: ...
    def trim(self, altitude: Optional[float] = None, speed: Optional[float] = None, *,
             mach: Optional[float] = None, gamma: float = 0.0, bank: Optional[float] = None,
             turn_rate: Optional[float] = None, load_factor: Optional[float] = None,
             sideslip: Union[None, Literal["zero", "ball"], float] = None,
             pull_up_rate: Optional[float] = None, pull_up: bool = False,
             roll_rate: Optional[float] = None,
             throttle: Optional[float] = None) -> "TrimPoint": ...
    def simulate(self, duration: float, dt: float = 0.01, trim: Optional["TrimPoint"] = None,
                 inputs: Sequence[str] = (), method: Literal["rk4", "dp45"] = "rk4") -> History: ...

class TrimPoint:
    aircraft: Aircraft
    alpha: float
    beta: float
    airspeed: float
    mach: float
    dynamic_pressure: float
    altitude: float
    flight_path_angle: float
    bank_angle: float
    turn_rate: float
    load_factor: float
    lateral_load_factor: float
    residual: float
    iterations: int
    instantaneous: bool
    fixed_throttle: Optional[float]
    notes: list[str]
    condition: dict[str, Any]
    state: dict[str, float]
    controls: dict[str, float]
    def linearize(self, axes: Literal["stability", "body"] = "stability") -> Linearization: ...
    def modes(self, model: Optional[str] = None) -> Modes: ...
    def handling(self, aircraft_class: Optional[str] = None, category: str = "B") -> Handling: ...
    def analyze(self, aircraft_class: Optional[str] = None, category: str = "B") -> Report: ...
    def _repr_html_(self) -> str: ...

def sweep(aircraft: Aircraft, axes: Sequence[tuple[str, float, float, int]],
          fixed: Sequence[tuple[str, float]], aircraft_class: Optional[str] = None,
          category: str = "B", lines: Optional[tuple[int, int]] = None) -> dict[str, Any]: ...
def sweep_size(aircraft: Aircraft, axes: Sequence[tuple[str, float, float, int]],
               fixed: Sequence[tuple[str, float]]) -> tuple[int, int]: ...
def rust_trim_seconds(aircraft: Aircraft, altitude: float, speed: float, repeat: int) -> float: ...
def montecarlo(aircraft: Aircraft, runs: int, seed: int, disperse: Sequence[str],
               altitude: Optional[float] = None, speed: Optional[float] = None,
               mach: Optional[float] = None, gamma: float = 0.0,
               aircraft_class: Optional[str] = None, category: str = "B",
               duration: Optional[float] = None, dt: float = 0.01, inputs: Sequence[str] = (),
               turbulence: Union[None, Literal["light", "moderate", "severe"], float] = None,
               turbulence_model: Literal["dryden", "von-karman"] = "dryden",
               range: Optional[tuple[int, int]] = None) -> dict[str, Any]: ...
