import os
import subprocess
import sys

import pytest

ROOT = os.environ.get("DUET_SOURCE_DIR") or os.path.abspath(os.path.join(__file__, "../../.."))
BUILD = os.path.join(ROOT, "build")
if "PYTHONPATH" not in os.environ:  # run by hand: the default build tree
    sys.path.insert(0, os.path.join(BUILD, "python"))
    os.environ["PYTHONPATH"] = os.path.join(BUILD, "python")
DUET = os.environ.get("DUET_BIN") or os.path.join(BUILD, "bin", "duet")
# Set in sanitizer trees (tests/python/CMakeLists.txt): the tests that plan many scenes plan fewer.
LIGHT = os.environ.get("DUET_E2E_LIGHT") == "1"
SCENES = sorted(os.path.join(ROOT, "data", "scenes", f)
                for f in os.listdir(os.path.join(ROOT, "data", "scenes")) if f.endswith(".yaml"))


def cli(*args, check=None):
    """Runs the duet binary; returns (exit code, stdout, stderr)."""
    r = subprocess.run([DUET, *args], capture_output=True, text=True, timeout=300)
    if check is not None:
        assert r.returncode == check, r.stderr
    return r.returncode, r.stdout, r.stderr


@pytest.fixture(scope="session")
def experiment1():
    import duet
    return duet.load_scene(os.path.join(ROOT, "data", "scenes", "experiment1.yaml"))
