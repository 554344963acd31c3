"""Parsing quantities with units given on the command line ("80 km/h", "50mph", "6.5deg")."""
import math
import re

from .fmu import ToolkitError

SPEED = {"m/s": 1.0, "km/h": 1.0 / 3.6, "kph": 1.0 / 3.6, "mph": 0.44704}
ANGLE = {"rad": 1.0, "deg": math.pi / 180.0}

_NUM = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([^\s]*)\s*$")


def parse(text, table, default_unit, what):
    """Value in SI of `text` ("50 mph"); a bare number is in `default_unit`."""
    m = _NUM.match(str(text))
    if not m:
        raise ToolkitError(f"{what}: cannot read '{text}' as a number with a unit ({', '.join(table)})")
    value, unit = float(m.group(1)), m.group(2) or default_unit
    if unit not in table:
        raise ToolkitError(f"{what}: unknown unit '{unit}' (accepted: {', '.join(table)})")
    return value * table[unit]


def speed(text):
    return parse(text, SPEED, "m/s", "speed")


def angle(text):
    return parse(text, ANGLE, "deg", "angle")
