"""tillsim: a discrete-event simulator of tractor tillage.

Load a scenario (a YAML file or a dict of the same keys), run it, and read the result as the
command line writes it: ``summary`` is summary.json's dict, ``events`` events.csv's rows.
"""

import os
from typing import Any, Optional, Union

import numpy

__version__: str

class InputError(ValueError):
    """Every problem of a scenario or sweep at once.

    The attributes are the first problem's: ``file``, ``line`` and ``column`` (1-based; None when
    unknown, as for a dict), ``key`` (the dotted key, such as "field.width_m"; "" when the problem
    is not one key's) and ``message``. ``problems`` holds every problem, each a dict of those five.
    ``str(error)`` is the command line's lines, FILE:LINE:COL: key: message.
    """
    file: str
    line: Optional[int]
    column: Optional[int]
    key: str
    message: str
    problems: list[dict[str, Any]]

class Scenario:
    """A scenario as loaded and checked (defaults applied, derived values set)."""
    @property
    def source(self) -> str:
        """The file it was read from, or the name given to the dict."""
    @property
    def name(self) -> str: ...
    @property
    def hash(self) -> str:
        """FNV-1a 64 (hex) of the resolved scenario: summary.json's scenario_hash."""
    def to_dict(self) -> dict[str, Any]:
        """Every key with its value, defaults applied, nested as in the YAML file."""

class Method:
    """One peripheral method as simulated."""
    @property
    def method(self) -> str: ...
    @property
    def total_s(self) -> float:
        """When its last operation ended, s (a fleet's makespan)."""
    @property
    def breakdown_s(self) -> dict[str, float]:
        """Its time by kind of operation (work, turn, corner, reverse, arc, transfer, ...), s."""
    @property
    def field_efficiency(self) -> float: ...
    @property
    def events(self) -> numpy.ndarray:
        """events.csv's rows and columns as a structured array, numbers in full precision
        (clearance_m is NaN where the CSV leaves it empty)."""
    def events_frame(self) -> Any:
        """``events`` as a pandas DataFrame (needs pandas)."""

class Result:
    """What a run came to."""
    @property
    def method(self) -> str:
        """The method chosen (the one asked for, or the fastest for plan.peripheral: best)."""
    @property
    def total_s(self) -> float: ...
    @property
    def breakdown_s(self) -> dict[str, float]: ...
    @property
    def methods(self) -> dict[str, Method]:
        """Every method simulated, by name."""
    @property
    def summary(self) -> dict[str, Any]:
        """summary.json of the run, as a dict."""
    @property
    def events(self) -> numpy.ndarray:
        """The chosen method's events (see Method.events)."""
    def events_frame(self) -> Any:
        """``events`` as a pandas DataFrame (needs pandas)."""

class World:
    """A scenario's world, stepped event by event or run to its end; equal to ``run``.

    Its calls are serialised by a lock of its own (the GIL released while a call waits for it):
    threads stepping one world each fire one event a call, in turn, and together every event once;
    ``now_s``, ``done`` and ``result()`` asked while another thread steps wait for that step."""
    def __init__(self, scenario: Scenario, jobs: int = 1) -> None:
        """``jobs``: threads for the driving-angle search and the replications, 1 to 1024 as the
        command line's -j (ValueError outside, TypeError for another type than int)."""
    def step(self) -> bool:
        """Fires the next event; False when the run is over."""
    def run(self) -> None:
        """Runs to the end (the GIL released)."""
    @property
    def now_s(self) -> float:
        """The simulation clock, s. With plan.peripheral: best the world runs each method in
        turn, and the clock starts again at 0 for each."""
    @property
    def done(self) -> bool: ...
    def result(self) -> Result:
        """The result, once done (ValueError before)."""

PathLike = Union[str, bytes, os.PathLike[str], os.PathLike[bytes]]

def load_scenario(path: PathLike, set: Optional[dict[str, Any]] = None) -> Scenario:
    """Reads and checks a scenario file; ``set`` maps key paths to values, as ``--set`` does
    (``{"field.width_m": 35}``). ``path`` is what open() takes: bytes name the file os.fsdecode of
    them names, and messages show that str. Raises InputError for the file's problems (one that
    cannot be read too, and a name that is not UTF-8 or holds a NUL, before it is read), ValueError
    for a bad ``set`` value, TypeError for a path of another type."""

def scenario_from_dict(d: dict[str, Any], set: Optional[dict[str, Any]] = None, name: str = "<dict>") -> Scenario:
    """A scenario from a dict of the YAML file's keys, with the same schema and checks. Each value
    must be of its key's type: a number key takes an int or float, an integer key an int, a list
    key a list, a name a str (a str "35" is refused for a number). A NumPy array is a list of its
    elements, a NumPy scalar or 0-d array its Python value. A value no key can take (an object, a
    complex number, bytes) is a TypeError naming where it is and its type; a str UTF-8 cannot hold
    (a lone surrogate) a ValueError naming where it is. ``name`` (a str) stands for the file in
    messages; a relative file a key names (field.boundary_file) is read from the working folder."""

def run(scenario: Scenario, jobs: int = 1) -> Result:
    """Simulates the scenario (the GIL released; a stochastic run's replications on ``jobs``
    threads, 1 to 1024 as the command line's -j: ValueError outside, TypeError for another type)."""

def sweep(sweep: Union[PathLike, dict[str, Any]], jobs: int = 1, frame: bool = False) -> Any:
    """Runs a sweep file (or a dict of its keys) on ``jobs`` threads of the C++ pool (1 to 1024, as
    for ``run``); a file as ``load_scenario`` takes it. Its rows as a
    structured array with the sweep CSV's columns and values as the CSV prints them (12
    significant digits): int64 columns where every value is whole, float64 where every value is a
    number (NaN where empty), text otherwise; a pandas DataFrame with ``frame=True``."""

def closed_form(width_m: float = 50.0, length_m: float = 200.0, headland_m: float = 7.0, section_m: float = 7.0) -> dict[str, Any]:
    """The paper's closed-form totals for a rectangular field with the paper's coefficients:
    ``published`` (mixed and semi-continuous, None where the printed formulas do not apply, with
    ``published_note`` saying why), ``exact`` and ``repaired`` (each method's ``METHOD_s`` and
    ``best``). The arguments are numbers (int, float, a NumPy number; not a bool): TypeError for
    another type, ValueError for a layout the model cannot take."""

def turn(type: str, radius_m: float = 2.65, interval_m: float = 0.7, step_m: float = 0.05) -> dict[str, Any]:
    """One 180° turn (u, omega, figure8, v, ...) or 90° corner turn in its own frame: ``length_m``,
    ``forward_m``, ``reverse_m``, ``cusps``, ``depth_m`` (the headland it needs), ``bulge_m``, and
    the path sampled every ``step_m`` as arrays ``s_m``, ``x_m``, ``y_m``, ``heading_rad`` (at most
    10**7 samples: ValueError beyond). ``type`` is a str, the others numbers as for closed_form."""

def headland(scenario: Scenario, method: Optional[str] = None) -> dict[str, Any]:
    """The narrowest headland at which each method's plan keeps the machine in the field
    (``tillsim headland``): ``methods``, each with ``min_headland_m`` (None when none fits) and
    ``reason``; ``from_m``, ``to_m`` and ``widths`` of the search. ``method`` is one method's name
    (a str): an unknown one is a ValueError, as ``--method`` refuses it."""
