"""A scene dict as YAML text: block mappings one key per line, lists of numbers in flow style.
Numbers are written exactly (repr), NaN and infinities as YAML's .nan / .inf, so the scene
reader sees what the dict holds and reports bad values with their key path and line."""

import json
import math
import numbers
import re

from ._core import Error

_PLAIN = re.compile(r"[A-Za-z_][A-Za-z0-9_.\-/]*\Z")
_RESERVED = {"true", "false", "yes", "no", "on", "off", "y", "n", "null", "nan", "inf"}


def _scalar(value, path):
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            return ".nan"
        if math.isinf(x):
            return ".inf" if x > 0 else "-.inf"
        return repr(x)
    if isinstance(value, str):
        if _PLAIN.match(value) and value.lower() not in _RESERVED:
            return value
        return json.dumps(value)  # a YAML double-quoted scalar
    raise Error("scene dict: key '%s': expected a number, string, list or dict, got %s"
                % (path, type(value).__name__))


def _flow(value, path):
    if isinstance(value, dict):
        return "{" + ", ".join("%s: %s" % (_scalar(str(k), path), _flow(v, "%s.%s" % (path, k)))
                               for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)) or _is_array(value):
        return "[" + ", ".join(_flow(v, "%s[%d]" % (path, i)) for i, v in enumerate(value)) + "]"
    return _scalar(value, path)


def _is_array(value):
    return hasattr(value, "tolist") and hasattr(value, "shape")


def _simple(value):
    """True when the list holds no dict (then it goes on one line)."""
    return not any(isinstance(v, dict) for v in value)


def _block(value, indent, path, out):
    pad = "  " * indent
    for key, v in value.items():
        key_path = "%s.%s" % (path, key) if path else str(key)
        head = pad + _scalar(str(key), key_path) + ":"
        if isinstance(v, dict) and v:
            out.append(head)
            _block(v, indent + 1, key_path, out)
        elif isinstance(v, (list, tuple)) and v and not _simple(v):
            out.append(head)
            for i, item in enumerate(v):
                item_path = "%s[%d]" % (key_path, i)
                if isinstance(item, dict) and item:
                    lines = []
                    _block(item, indent + 2, item_path, lines)
                    lines[0] = pad + "  - " + lines[0].lstrip()
                    out.extend(lines)
                else:
                    out.append(pad + "  - " + _flow(item, item_path))
        else:
            out.append(head + " " + _flow(v, key_path))


def to_yaml(scene):
    lines = []
    _block(scene, 0, "", lines)
    return "\n".join(lines) + "\n"
