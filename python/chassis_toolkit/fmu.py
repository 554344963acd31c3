"""The FMU as the toolkit sees it: a file, its model description, and names.

Everything goes through fmpy; variables are resolved by name from the model description,
Enumeration items by their names. The FMU is extracted and its model description parsed
once per `ChassisFMU`, and every run of a command reuses them (fmpy would otherwise unzip
and parse the archive again for each run)."""
from contextlib import contextmanager
from ctypes import byref
from dataclasses import dataclass, field
import shutil
import tempfile
import weakref
import sys
import zipfile
from pathlib import Path

import numpy as np
from fmpy import calloc, extract, free, read_model_description, simulate_fmu
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE)
from fmpy.logging import addLoggerProxy


# fmi2Status values (FMI 2.0 standard, section 2.1.3).
FMI2_WARNING = 1


class ToolkitError(Exception):
    """A user error with a message that says what to do."""


def default_fmu_path():
    """fmu/Chassis.fmu of the project this package is installed from."""
    return Path(__file__).resolve().parents[2] / "fmu" / "Chassis.fmu"


@dataclass
class Run:
    """What the FMU said during a run: its log messages (status, text), and the time at
    which it ended the run early with fmi2Discard (None if it reached the stop time)."""
    messages: list = field(default_factory=list)
    ended_at: float = None
    at_end: dict = field(default_factory=dict)  # variables read once at the end ({name: value})

    def reason(self):
        """The FMU's last warning or error message: why it ended the run."""
        bad = [m for status, m in self.messages if status >= FMI2_WARNING]
        return bad[-1] if bad else None


# The FMU's log. fmpy formats the variadic messages of fmi2CallbackLogger in a native proxy
# that keeps one target logger per process (a static in its logging library), so every
# instance logs through one callback that lives as long as the process; it hands each
# message to the run in progress. (A logger per run, freed with its instance, would leave
# a longer-lived instance calling freed code.)
_current_run = []


def _log(env, instance, status, category, message):
    if _current_run:
        text = message.decode(errors="replace") if isinstance(message, bytes) else str(message)
        _current_run[-1].messages.append((int(status), text))
        if status == FMI2_WARNING:  # e.g. a solver step outside the stability region
            print(f"chassis: warning: {text}", file=sys.stderr)


_LOGGER = fmi2CallbackLoggerTYPE(_log)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)


def callbacks():
    """fmi2CallbackFunctions for an instance, through fmpy's proxy to the process's logger.
    Called before every run too: it makes the proxy point at that logger again, whatever
    other fmpy code in the process instantiated in between."""
    cb = fmi2CallbackFunctions()
    cb.logger, cb.allocateMemory, cb.freeMemory = _LOGGER, _ALLOCATE, _FREE
    addLoggerProxy(byref(cb))
    return cb


@contextmanager
def logging_to(run):
    """The FMU's messages during the block go to `run`."""
    callbacks()
    _current_run.append(run)
    try:
        yield
    finally:
        _current_run.pop()


class ChassisFMU:
    """Chassis.fmu with its variables by name."""

    def __init__(self, path=None):
        self.path = Path(path) if path else default_fmu_path()
        if not self.path.exists():
            raise ToolkitError(f"{self.path} not found: build it with tools/build-fmu")
        if not self.path.is_file() or not zipfile.is_zipfile(self.path):
            raise ToolkitError(f"{self.path} is not an FMU (an FMU is a zip archive with a modelDescription.xml)")
        try:
            self.md = read_model_description(str(self.path))
        except Exception as e:  # fmpy raises plain exceptions for a malformed archive
            raise ToolkitError(f"{self.path} is not a readable FMU: {e}") from None
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.dir = Path(extract(str(self.path), tempfile.mkdtemp(prefix="chassis-fmu-")))
        self._cleanup = weakref.finalize(self, shutil.rmtree, str(self.dir), True)
        self.last_run = None

    def var(self, name):
        try:
            return self.variables[name]
        except KeyError:
            key = name.split(".")[-1].lower()
            close = [n for n in self.variables if key in n.lower()][:5]
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            raise ToolkitError(f"unknown variable '{name}'{hint}; `chassis info` lists them") from None

    def names(self, causality):
        return [v.name for v in self.md.modelVariables if v.causality == causality]

    def items(self, name):
        """Enumeration items of variable `name` as {item name: value}."""
        v = self.var(name)
        if v.type != "Enumeration":
            raise ToolkitError(f"'{name}' is not an Enumeration")
        return {i.name: int(i.value) for i in v.declaredType.items}

    def item(self, name, item):
        items = self.items(name)
        if item not in items:
            raise ToolkitError(f"{name}: '{item}' is not one of {', '.join(items)}")
        return items[item]

    def item_name(self, name, value):
        """Name of the Enumeration item with `value`."""
        return {v: k for k, v in self.items(name).items()}[int(value)]

    def start(self, name):
        """Start value of a variable as a number."""
        v = self.var(name)
        return float(v.start) if v.type == "Real" else v.start

    def resource(self, relative):
        """Path of a file inside the FMU's resources/ folder, None if there is none."""
        p = self.dir / "resources" / relative
        return p if p.is_file() else None

    def check_value(self, name, value):
        """Convert a user value for parameter or input `name`, checking type and range."""
        v = self.var(name)
        if v.causality not in ("parameter", "input"):
            raise ToolkitError(f"'{name}' is a {v.causality}, not a parameter or input")
        if v.type == "Boolean":
            return str(value).lower() in ("1", "true", "yes", "on") if isinstance(value, str) else bool(value)
        if v.type == "String":
            return str(value)
        if v.type == "Enumeration":
            items = self.items(name)
            if isinstance(value, str) and value in items:
                return items[value]
            try:
                x = int(value)
            except (TypeError, ValueError):
                raise ToolkitError(f"{name}: '{value}' is not one of {', '.join(items)}") from None
            if x not in items.values():
                raise ToolkitError(f"{name}: {x} is not one of {items}")
            return x
        try:
            x = float(value) if v.type == "Real" else int(value)
        except (TypeError, ValueError):
            raise ToolkitError(f"{name}: '{value}' is not a number") from None
        lo = float(v.min) if v.min is not None else None
        hi = float(v.max) if v.max is not None else None
        if (lo is not None and x < lo) or (hi is not None and x > hi):
            unit = f" {v.unit}" if v.unit else ""
            raise ToolkitError(f"{name} = {x}{unit} is out of range [{lo}, {hi}]{unit}")
        return x

    def run(self, start_values, stop_time, output, output_interval=1e-2, at_end=(), input=None):
        """One simulation through fmpy; returns the fmpy result (structured array). What the
        FMU logged and whether it ended the run early are in `self.last_run`. `at_end`:
        variables read once, where the run ended, into `self.last_run.at_end` instead of at
        every output interval (a summary of a short run needs only the monitors' last values;
        each recorded type costs fmpy a call per sample). `input`: fmpy's input signals, a
        structured array of `time` and input names (a repeated time is a step)."""
        for name in [*output, *at_end, *(input.dtype.names[1:] if input is not None else ())]:
            self.var(name)
        checked = {k: self.check_value(k, v) for k, v in start_values.items()}
        run = Run()
        try:
            res = self._simulate(run, at_end=tuple(at_end), start_values=checked, stop_time=stop_time,
                                 output=list(output), output_interval=output_interval,
                                 **({"input": input} if input is not None else {}))
        except Exception as e:  # fmpy raises a plain Exception with the FMU's status
            why = run.reason()
            raise ToolkitError(f"the FMU stopped: {why or e}") from None
        t_end = float(res["time"][-1]) if len(res) else 0.0
        if t_end < stop_time - 1e-9 * max(1.0, stop_time):
            run.ended_at = t_end
        self.last_run = run
        return res

    def _instantiate(self):
        """A new FMU2Slave of the extracted FMU, logging through the process's logger."""
        slave = FMU2Slave(guid=self.md.guid, unzipDirectory=str(self.dir),
                          modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="chassis")
        slave.instantiate(callbacks=callbacks(), loggingOn=True)
        return slave

    def _simulate(self, run, at_end=(), **kwargs):
        """fmpy's simulate_fmu on a new instance whose log goes to `run` (`runner.ReusedFMU`
        reuses one instance instead)."""
        slave = self._instantiate()
        try:
            with logging_to(run):
                res = simulate_fmu(str(self.dir), validate=False, model_description=self.md, fmu_instance=slave,
                                   **kwargs)
            run.at_end = self.read(slave, at_end)
            return res
        finally:
            slave.freeInstance()

    def read(self, slave, names):
        """{name: value} of `names` read from instance `slave` (fmi2Get* is allowed after
        fmi2Terminate), one call per type; Enumerations as their integer, as fmpy records them."""
        by_type = {}
        for n in names:
            v = self.variables[n]
            by_type.setdefault("Integer" if v.type == "Enumeration" else v.type, []).append(v)
        out = {}
        for t, vs in by_type.items():
            for v, x in zip(vs, getattr(slave, "get" + t)([v.valueReference for v in vs])):
                out[v.name] = x.decode() if isinstance(x, bytes) else x
        return {n: out[n] for n in names}

    def values(self, start_values, names):
        """Values of variables after the FMU applied preset, file and start values, read at
        initialisation (calculated parameters included)."""
        res = self.run(start_values, 0.0, names, 1e-3)
        return {n: res[n][0].item() for n in names}


def refuse_set_by_analysis(params, names, analysis):
    """An analysis that sets these parameters itself refuses them from the user rather than
    overriding them silently. `names`: exact names or prefixes ending in '.'."""
    clash = sorted(k for k in (params or {}) if any(k == n or (n.endswith(".") and k.startswith(n)) for n in names))
    if clash:
        raise ToolkitError(f"{', '.join(clash)}: set by the {analysis} itself, which takes none of "
                           f"{', '.join(n + '*' if n.endswith('.') else n for n in names)} from --param; "
                           "run `chassis simulate` for a manoeuvre of your own")


def final(res, name):
    """Last value of an output."""
    return float(np.asarray(res[name])[-1])
