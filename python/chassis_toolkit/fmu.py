"""The FMU as the toolkit sees it: a file, its model description, and names."""
from pathlib import Path

from fmpy import read_model_description


class ToolkitError(Exception):
    """A user error with a message that says what to do."""


def default_fmu_path():
    """fmu/Chassis.fmu of the project this package is installed from."""
    return Path(__file__).resolve().parents[2] / "fmu" / "Chassis.fmu"


class ChassisFMU:
    """Chassis.fmu with its variables by name."""

    def __init__(self, path=None):
        self.path = Path(path) if path else default_fmu_path()
        if not self.path.exists():
            raise ToolkitError(f"{self.path} not found: build it with tools/build-fmu")
        self.md = read_model_description(str(self.path))
        self.variables = {v.name: v for v in self.md.modelVariables}

    def var(self, name):
        try:
            return self.variables[name]
        except KeyError:
            close = [n for n in self.variables if name.split(".")[-1].lower() in n.lower()][:5]
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            raise ToolkitError(f"unknown variable '{name}'{hint}; `chassis info` lists them") from None

    def names(self, causality):
        return [v.name for v in self.md.modelVariables if v.causality == causality]

    def check_value(self, name, value):
        """Convert a user value for parameter or input `name`, checking type and range."""
        v = self.var(name)
        if v.causality not in ("parameter", "input"):
            raise ToolkitError(f"'{name}' is a {v.causality}, not a parameter or input")
        if v.type == "Real":
            x = float(value)
        elif v.type in ("Integer", "Enumeration"):
            x = _enum_value(v, value) if v.type == "Enumeration" else int(value)
        elif v.type == "Boolean":
            x = str(value).lower() in ("1", "true", "yes", "on") if isinstance(value, str) else bool(value)
            return x
        else:
            return str(value)
        lo = float(v.min) if v.min is not None else None
        hi = float(v.max) if v.max is not None else None
        if (lo is not None and x < lo) or (hi is not None and x > hi):
            unit = f" {v.unit}" if v.unit else ""
            raise ToolkitError(f"{name} = {x}{unit} is out of range [{lo}, {hi}]{unit}")
        return x


def _enum_value(v, value):
    items = {i.name: int(i.value) for i in v.declaredType.items}
    if isinstance(value, str) and value in items:
        return items[value]
    try:
        x = int(value)
    except (TypeError, ValueError):
        raise ToolkitError(f"{v.name}: '{value}' is not one of {', '.join(items)}") from None
    if x not in items.values():
        raise ToolkitError(f"{v.name}: {x} is not one of {items}")
    return x
