"""The ctypes structs of _ffi.py against the C compiler: for every struct the
binding declares, its size and alignment, and for every field its offset,
size and kind of type (int, unsigned, double, pointer, char array, nested
struct) must be what the C compiler makes of tendon.h.

A C probe is generated from the ctypes declarations themselves (offsetof and
sizeof of each `_fields_` entry, _Generic for the kind), compiled with the
system C compiler against the header and run; it prints JSON. So every field
of every struct is checked, a field the binding lacks shows up as a size
mismatch, a misspelt one as a compile error, and a struct tendon.h declares
without a binding is reported by name.
"""

from __future__ import annotations

import ctypes as C
import inspect
import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from tendon import _ffi

ROOT = Path(__file__).resolve().parents[2]
HEADER_DIR = ROOT / "libtendon" / "include"
HEADER = HEADER_DIR / "tendon" / "tendon.h"

STRUCTS = [obj for _, obj in inspect.getmembers(_ffi, inspect.isclass)
           if issubclass(obj, C.Structure) and obj.__module__ == _ffi.__name__]

# ctypes scalar types and the kind _Generic reports for them.
SCALARS = {C.c_int: "int", C.c_uint: "uint", C.c_double: "double", C.c_void_p: "pointer"}
# Pointer types the header uses in structs: each is a "pointer" (c_void_p in the binding).
C_POINTERS = ["void *", "const void *", "double *", "const double *", "int *", "const int *",
              "const tendon_kinematics *", "tendon_progress_fn"]


def ctypes_kind(t: type) -> str:
    if t in SCALARS:
        return SCALARS[t]
    if issubclass(t, C.Array) and t._type_ is C.c_char:
        return "char_array"
    if issubclass(t, C.Structure):
        return t._c_name_
    raise AssertionError(f"no C kind for ctypes type {t!r}: extend SCALARS in test_layout.py")


def probe_source() -> str:
    assoc = ['int: "int"', 'unsigned int: "uint"', 'double: "double"', 'char *: "char_array"']
    assoc += [f'{p}: "pointer"' for p in C_POINTERS]
    assoc += [f'{s._c_name_}: "{s._c_name_}"' for s in STRUCTS]
    generic = ", ".join(assoc)
    lines = ["#include <stddef.h>", "#include <stdio.h>", "#include <tendon/tendon.h>",
             f"#define KIND(x) _Generic((x), {generic}, default: \"unknown\")",
             "int main(void) {", '    printf("{");']
    for i, s in enumerate(STRUCTS):
        c = s._c_name_
        sep = "," if i else ""
        lines.append(f'    printf("{sep}\\"{c}\\": {{\\"size\\": %zu, \\"align\\": %zu, \\"fields\\": {{", '
                     f"sizeof({c}), _Alignof({c}));")
        for j, (name, _t) in enumerate(s._fields_):
            fsep = "," if j else ""
            lines.append(
                f'    printf("{fsep}\\"{name}\\": [%zu, %zu, \\"%s\\"]", offsetof({c}, {name}), '
                f"sizeof((({c} *)0)->{name}), KIND((({c} *)0)->{name}));")
        lines.append('    printf("}}");')
    lines += ['    printf("}\\n");', "    return 0;", "}"]
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def c_layout(tmp_path_factory) -> dict:
    cc = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if cc is None:
        pytest.skip("no C compiler (cc, gcc or clang) on PATH")
    d = tmp_path_factory.mktemp("layout")
    src, exe = d / "probe.c", d / "probe"
    src.write_text(probe_source())
    build = subprocess.run([cc, "-std=c11", "-Wall", "-Werror", "-I", str(HEADER_DIR), str(src),
                            "-o", str(exe)], capture_output=True, text=True)
    assert build.returncode == 0, f"the layout probe does not compile:\n{build.stderr}"
    run = subprocess.run([str(exe)], capture_output=True, text=True, check=True)
    return json.loads(run.stdout)


def test_every_struct_has_a_c_name():
    assert STRUCTS, "no ctypes structs found in tendon._ffi"
    for s in STRUCTS:
        assert isinstance(getattr(s, "_c_name_", None), str), f"{s.__name__} needs _c_name_"


def test_every_struct_of_the_header_is_bound():
    declared = set(re.findall(r"typedef\s+struct\s+(\w+)\s*\{", HEADER.read_text()))
    bound = {s._c_name_ for s in STRUCTS}
    assert declared - bound == set(), f"structs of tendon.h without a ctypes binding: {declared - bound}"
    assert bound - declared == set(), f"bindings of structs tendon.h does not declare: {bound - declared}"


@pytest.mark.parametrize("struct", STRUCTS, ids=lambda s: s.__name__)
def test_struct_layout_matches_c(c_layout, struct):
    c = c_layout[struct._c_name_]
    assert C.sizeof(struct) == c["size"], f"sizeof({struct._c_name_})"
    assert C.alignment(struct) == c["align"], f"_Alignof({struct._c_name_})"
    names = [name for name, _ in struct._fields_]
    assert len(set(names)) == len(names), f"{struct.__name__}: a field is declared twice"
    assert list(c["fields"]) == names  # the probe covers every _fields_ entry, in order
    for name, t in struct._fields_:
        offset, size, kind = c["fields"][name]
        where = f"{struct._c_name_}.{name}"
        assert getattr(struct, name).offset == offset, f"offsetof({where})"
        assert getattr(struct, name).size == size, f"sizeof({where})"
        assert ctypes_kind(t) == kind, f"type of {where}: ctypes {t.__name__}, C {kind}"
