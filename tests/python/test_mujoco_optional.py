"""MuJoCo is optional: without it the C library and ``import tendon`` work,
and tendon.from_mujoco says how to install it. Runs whether or not mujoco is
installed: a child process blocks the module with a meta-path finder."""

from __future__ import annotations

import subprocess
import sys

BLOCKED = '''
import sys

class NoMujoco:
    """Refuses every import of mujoco, as on a machine without it."""

    def find_spec(self, name, path=None, target=None):
        if name == "mujoco" or name.startswith("mujoco."):
            raise ModuleNotFoundError(f"No module named {name!r}")
        return None

sys.meta_path.insert(0, NoMujoco())

import numpy as np
import tendon

d = tendon.load_design("paper_example2")
print("v_a", round(tendon.dexterous_velocity(d.A, d.J, d.s_max), 6))
print("models", sorted(tendon.mujoco_models()))
try:
    tendon.from_mujoco(tendon.mujoco_models()["muscle_finger"], "fingertip", ["mcp_flexion"])
except tendon.TendonError as exc:
    print("error", exc)
print("loaded", "mujoco" in sys.modules)
'''


def test_without_mujoco_the_core_works_and_from_mujoco_says_how_to_install():
    out = subprocess.run([sys.executable, "-c", BLOCKED], capture_output=True, text=True, check=True)
    lines = dict(line.split(" ", 1) for line in out.stdout.splitlines())
    assert lines["v_a"] == f"{40 / (3 * 3 ** 0.5):.6f}"
    assert lines["models"] == "['muscle_finger', 'paper_example2_fixed', 'paper_example2_spatial']"
    assert lines["error"].startswith("tendon.from_mujoco needs the MuJoCo Python bindings, which are "
                                     "not installed (No module named 'mujoco'): pip install "
                                     "'tendon[mujoco]'")
    assert lines["loaded"] == "False"


def test_import_tendon_does_not_import_mujoco():
    code = ("import sys, tendon; tendon.from_mujoco; "
            "print('mujoco' in sys.modules, 'tendon.mujoco_model' in sys.modules)")
    plain = subprocess.run([sys.executable, "-c", "import sys, tendon; print('mujoco' in sys.modules)"],
                           capture_output=True, text=True, check=True)
    assert plain.stdout.split() == ["False"]
    touched = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert touched.stdout.split() == ["False", "True"]  # the importer loads, MuJoCo only when called
