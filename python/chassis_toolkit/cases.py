"""A case: one vehicle through one manoeuvre on one road with its parameters, everything a
run depends on. `compare`, `sweep` and `batch` are lists of cases; each result folder is
named from its case and records it in full.

Case files (`chassis batch cases.csv|cases.toml`): one case per CSV row or TOML `[[case]]`
table. Columns/keys `vehicle`, `manoeuvre`, `speed` (with unit: "80 km/h"), `amplitude`
(deg or rad: "120 deg"), `surface`, `road`, `friction`, `stop_time` ("8 s"), `gvwr`
("2000 kg"), `name`; any other column whose name
is an FMU parameter (it contains a dot, e.g. `susp.front.antiRollBar`) sets that parameter in
the FMU's units, Enumeration items by name. A TOML file may have a `[defaults]` table
applied to every case, and a `params` table per case (nested tables are joined with dots)."""
from __future__ import annotations

import csv
import dataclasses
import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from . import units
from .fmu import ChassisFMU, ToolkitError

# Case fields a case file, a sweep or a compare may set besides FMU parameters.
FIELDS = ("vehicle", "manoeuvre", "speed", "amplitude", "surface", "road", "friction", "stop_time", "gvwr", "name")


@dataclass(frozen=True)
class Case:
    """One run. `speed` in m/s, `amplitude` in rad (None: the manoeuvre's default),
    `params` any FMU parameters {name: value} in the FMU's units (Enumeration items by name
    or value), `stop_time` in s (None: the FMU's manoeuvre.endTime), `gvwr` in kg for the
    FMVSS 126 limits (None: the mass); `name` labels the case (default: built from the rest)."""
    vehicle: str = "smallSuv"
    manoeuvre: str = "fishhook"
    speed: float = 50 * 0.44704
    amplitude: float | None = None
    params: Mapping[str, Any] = field(default_factory=dict)
    surface: str | None = None
    road: str | None = None
    friction: float | None = None
    stop_time: float | None = None
    gvwr: float | None = None
    name: str | None = None

    def replace(self, **changes: Any) -> "Case":
        """A copy with `changes`; keys with a dot are FMU parameters, added to `params`."""
        fields = {k: v for k, v in changes.items() if "." not in k}
        params = {k: v for k, v in changes.items() if "." in k}
        unknown = [k for k in fields if k not in FIELDS]
        if unknown:
            raise ToolkitError(f"'{unknown[0]}' is neither a case field ({', '.join(FIELDS)}) nor an FMU parameter")
        if params:
            fields["params"] = {**self.params, **params}
        return dataclasses.replace(self, **fields)

    def simulate_kwargs(self) -> dict[str, Any]:
        """Keyword arguments of `simulate` for this case."""
        return {"vehicle": self.vehicle, "manoeuvre": self.manoeuvre, "speed": self.speed,
                "amplitude": self.amplitude, "params": dict(self.params), "surface": self.surface,
                "road": self.road, "friction": self.friction, "stop_time": self.stop_time, "gvwr": self.gvwr}

    def label(self) -> str:
        """Human-readable label: the name, or vehicle, manoeuvre, speed and what is set."""
        if self.name:
            return self.name
        parts = [Path(self.vehicle).name, self.manoeuvre, f"{self.speed * 3.6:g}kmh"]  # a file as truck.json
        if self.amplitude is not None:
            parts.append(f"{math.degrees(self.amplitude):g}deg")
        parts += [x for x in (self.surface, self.road) if x]
        if self.friction is not None:
            parts.append(f"mu{self.friction:g}")
        if self.stop_time is not None:
            parts.append(f"to{self.stop_time:g}s")
        if self.gvwr is not None:
            parts.append(f"gvwr{self.gvwr:g}kg")
        parts += [f"{k}={_text(v)}" for k, v in sorted(self.params.items())]
        return " ".join(parts)

    def slug(self) -> str:
        """Folder name from the label: file-system safe, at most 100 characters (a long
        label is cut and made unique by a hash of the whole case)."""
        s = re.sub(r"[^A-Za-z0-9._=+-]+", "_", self.label()).strip("_")
        if len(s) > 100:
            s = s[:91] + "_" + hashlib.sha256(json.dumps(self.as_dict(), sort_keys=True, default=str).encode()).hexdigest()[:8]
        return s

    def as_dict(self) -> dict[str, Any]:
        """The case as given, JSON-ready: speed and amplitude also in display units."""
        d = {"name": self.label(), "vehicle": self.vehicle, "manoeuvre": self.manoeuvre,
             "speed_m_s": self.speed, "speed_kmh": self.speed * 3.6,
             "amplitude_rad": self.amplitude,
             "amplitude_deg": None if self.amplitude is None else math.degrees(self.amplitude),
             "surface": self.surface, "road": self.road, "friction": self.friction,
             "stop_time_s": self.stop_time, "gvwr_kg": self.gvwr,
             "params": {k: _plain(v) for k, v in self.params.items()}}
        path = Path(self.vehicle)
        if path.suffix == ".json" and path.exists():
            # The file's content, so the record stays complete when the file changes.
            d["vehicle_file"] = {"path": str(path.resolve()), "content": json.loads(path.read_text())}
        return d

    def columns(self) -> dict[str, Any]:
        """The case as flat table columns (FMU parameters by their names)."""
        return {"case": self.label(), "vehicle": self.vehicle, "manoeuvre": self.manoeuvre,
                "speed_kmh": self.speed * 3.6,
                "amplitude_deg": math.nan if self.amplitude is None else math.degrees(self.amplitude),
                "surface": self.surface or "", "road": self.road or "",
                "friction": math.nan if self.friction is None else self.friction,
                "stop_time_s": math.nan if self.stop_time is None else self.stop_time,
                "gvwr_kg": math.nan if self.gvwr is None else self.gvwr,
                **{k: _plain(v) for k, v in self.params.items()}}

    def validate(self, fmu: ChassisFMU) -> "Case":
        """Check every field against the FMU before anything runs (the run checks again);
        returns the case. Raises ToolkitError naming the case and the field."""
        from .scenario import conditions, vehicle_values
        from .simulate import MANOEUVRES
        try:
            if self.manoeuvre not in MANOEUVRES:
                raise ToolkitError(f"unknown manoeuvre '{self.manoeuvre}' (available: {', '.join(MANOEUVRES)})")
            vehicle_values(fmu, self.vehicle)
            conditions(fmu, self.surface, self.road, self.friction)
            fmu.check_value("vehicle.initialSpeed", self.speed)
            for what, x in (("stop time", self.stop_time), ("GVWR", self.gvwr)):
                if x is not None and not (x > 0 and math.isfinite(x)):
                    raise ToolkitError(f"{what} {x}: must be > 0")
            for k, v in self.params.items():
                fmu.check_value(k, v)
        except ToolkitError as e:
            raise ToolkitError(f"case '{self.label()}': {e}") from None
        return self


def folder_name(prefix: str, cases: Sequence[Case], *parts: str) -> str:
    """A results folder for a group of cases: the prefix, the given parts and a hash of
    all the cases, so two different groups never share a folder and the same group always
    gets the same one."""
    digest = hashlib.sha256(json.dumps([c.as_dict() for c in cases], sort_keys=True, default=str).encode()).hexdigest()
    text = re.sub(r"[^A-Za-z0-9._=+-]+", "_", "_".join((prefix,) + parts)).strip("_")
    return f"{text[:90]}_{digest[:8]}"


def _plain(v: Any) -> Any:
    return v.item() if isinstance(v, np.generic) else v


def _text(v: Any) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


def field_value(name: str, value: Any) -> Any:
    """A case field from text or a number (SI). Text speeds need a unit ("80 km/h"); text
    amplitudes, stop times and GVWRs without one are in deg, s and kg, as on the command line."""
    if value is None or (isinstance(value, str) and value.strip() == ""):
        return None
    parse = {"speed": units.speed, "amplitude": units.angle, "stop_time": units.time, "gvwr": units.mass}
    if name in parse:
        return parse[name](value) if isinstance(value, str) else float(value)  # from Python: SI
    if name == "friction":
        try:
            return float(value)
        except ValueError:
            raise ToolkitError(f"friction: '{value}' is not a number") from None
    return str(value)


def parse_value(text: str) -> Any:
    """A parameter value from text: a number where it reads as one, else the text (an
    Enumeration item, a Boolean, a file path); the FMU's check converts and range-checks it."""
    try:
        x = float(text)
    except ValueError:
        return text.strip()
    return int(x) if re.fullmatch(r"\s*[-+]?\d+\s*", text) else x


def from_mapping(row: Mapping[str, Any], base: Case | None = None) -> Case:
    """A case from a CSV row or TOML table over `base` (defaults)."""
    base = base or Case()
    changes: dict[str, Any] = {}
    for key, value in row.items():
        key = key.strip()
        if key == "params":
            changes.update(_flatten(value))
        elif key in FIELDS:
            v = field_value(key, value)
            if v is not None:
                changes[key] = v
        elif "." in key:
            if value is None or (isinstance(value, str) and value.strip() == ""):
                continue
            changes[key] = parse_value(value) if isinstance(value, str) else value
        else:
            raise ToolkitError(f"unknown column '{key}': a case field ({', '.join(FIELDS)}) or an FMU parameter name")
    return base.replace(**changes)


def _flatten(d: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        name = f"{prefix}{k}"
        if isinstance(v, Mapping):
            out.update(_flatten(v, name + "."))
        else:
            out[name] = v
    return out


def read_cases(path: str | Path, base: Case | None = None) -> list[Case]:
    """The cases of a .csv or .toml case file (see the module's docstring)."""
    path = Path(path)
    if not path.is_file():
        raise ToolkitError(f"case file {path} not found")
    if path.suffix.lower() == ".csv":
        with open(path, newline="") as f:
            rows = [r for r in csv.DictReader(f) if any((v or "").strip() for v in r.values())]
        cases = [from_mapping(r, base) for r in rows]
    elif path.suffix.lower() == ".toml":
        import tomllib
        try:
            doc = tomllib.loads(path.read_text())
        except tomllib.TOMLDecodeError as e:
            raise ToolkitError(f"{path}: {e}") from None
        unknown = [k for k in doc if k not in ("defaults", "case")]
        if unknown:
            raise ToolkitError(f"{path}: unknown table '{unknown[0]}' (expected [defaults] and [[case]])")
        defaults = from_mapping(doc.get("defaults", {}), base)
        cases = [from_mapping(t, defaults) for t in doc.get("case", [])]
    else:
        raise ToolkitError(f"case file {path}: expected a .csv or .toml file")
    if not cases:
        raise ToolkitError(f"case file {path} has no cases")
    return cases


_RANGE = re.compile(r"^\s*([^:,\s]+)\s*:\s*([^:,\s]+)\s*:\s*(\d+)\s*(.*)$")


def sweep_values(spec: str) -> tuple[str, list[Any]]:
    """`NAME=a:b:n` (n values from a to b, ends included) or `NAME=v1,v2,...`. For `speed`
    and `amplitude` a unit follows the values (`speed=40:120:5 km/h`, `speed=40,80 km/h`);
    FMU parameters are in the FMU's units, Enumeration items by name."""
    if "=" not in spec:
        raise ToolkitError(f"sweep '{spec}' must be NAME=a:b:n or NAME=v1,v2,...")
    name, text = (s.strip() for s in spec.split("=", 1))
    if name not in FIELDS and "." not in name:
        raise ToolkitError(f"sweep: '{name}' is neither a case field ({', '.join(FIELDS)}) nor an FMU parameter")
    unit = ""
    m = _RANGE.match(text)
    if m:
        a, b, n, unit = m.group(1), m.group(2), int(m.group(3)), m.group(4).strip()
        if n < 2:
            raise ToolkitError(f"sweep {name}: {n} points; a:b:n needs n >= 2")
        try:
            lo, hi = float(a), float(b)
        except ValueError:
            raise ToolkitError(f"sweep {name}: '{a}:{b}' are not numbers") from None
        raw: list[Any] = [float(x) for x in np.linspace(lo, hi, n)]
    else:
        items = [s.strip() for s in text.split(",")]
        if name in ("speed", "amplitude"):
            last = re.match(r"^([-+.\deE]+)\s*(\D.*)$", items[-1])
            if last:
                items[-1], unit = last.group(1), last.group(2).strip()
        if not all(items):
            raise ToolkitError(f"sweep {name}: empty value in '{text}'")
        raw = [parse_value(s) for s in items]
    if name in ("speed", "amplitude"):
        if not unit:
            raise ToolkitError(f"sweep {name}: give a unit after the values ({name}="
                               f"{'40:120:5 km/h' if name == 'speed' else '60:180:5 deg'})")
        values = [field_value(name, f"{x} {unit}") for x in raw]
    elif unit:
        raise ToolkitError(f"sweep {name}: '{unit}' after the values; {name} takes no unit")
    else:
        values = [field_value(name, x) if name in FIELDS else x for x in raw]
    return name, values


def sweep_cases(base: Case, name: str, values: Iterable[Any]) -> list[Case]:
    return [base.replace(**{name: v}) for v in values]
