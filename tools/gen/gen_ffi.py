#!/usr/bin/env python3
"""Writes the Python bindings' ctypes declarations from the public header.

    python3 tools/gen/gen_ffi.py           writes bindings/python/libhair/_ffi.py
    python3 tools/gen/gen_ffi.py --check   exit status 1, and a diff, when that
                                           file is not what hair.h makes

hair.h is the one declaration of libhair's interface: its #define constants,
its result codes, its structs (ctypes.Structure with the same fields in the
same order), its opaque objects and its function prototypes become _ffi.py,
with the table of struct ids the import-time ABI check walks and the calls
that leave a message in the context. Nothing in _ffi.py is written by hand;
the loading and the ABI check it calls live in libhair/_library.py.

The parser reads the header as it is written (one declaration per statement,
sections under "N. name" banners) and stops with the line of anything it does
not understand, so a header change the bindings cannot follow fails here, not
at run time. parse_header() is also what the header's own tests use.
"""

from __future__ import annotations

import ast
import difflib
import os
import re
import sys
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
HEADER = os.path.join(ROOT, "libhair", "include", "hair", "hair.h")
OUTPUT = os.path.join(ROOT, "bindings", "python", "libhair", "_ffi.py")

SCALARS = {
    "uint8_t": "c_uint8",
    "int8_t": "c_int8",
    "uint16_t": "c_uint16",
    "int16_t": "c_int16",
    "uint32_t": "c_uint32",
    "int32_t": "c_int32",
    "uint64_t": "c_uint64",
    "int64_t": "c_int64",
    "float": "c_float",
    "double": "c_double",
    "size_t": "c_size_t",
    "char": "c_char",
}

# Macros that are not values: the include guard, the export attribute, the
# result list (read separately) and the library's private ones (hair__).
NOT_VALUES = {"HAIR_HAIR_H", "HAIR_API", "HAIR_RESULTS"}

# hair_update_range runs on many threads at once and so leaves no message in
# the context although it takes it non-const (hair.h, strands).
NO_MESSAGE = {"hair_update_range"}


class HeaderError(Exception):
    pass


@dataclass
class Decl:
    """A C declarator: base type, pointer depth, array dimensions, name."""

    base: str
    stars: int
    dims: List[str]
    name: str
    const: bool
    text: str


@dataclass
class Struct:
    name: str
    fields: List[Decl]
    section: str
    line: int


@dataclass
class Function:
    name: str
    ret: Decl
    params: List[Decl]
    section: str
    line: int
    comment: str  # the comment block just above the prototype (shared by a group)


@dataclass
class Constant:
    name: str  # the C name
    value: object
    section: str


@dataclass
class Header:
    sections: List[Tuple[int, str]] = field(default_factory=list)  # banners: (number, name)
    contents: List[Tuple[int, str]] = field(default_factory=list)  # the table of contents
    constants: List[Constant] = field(default_factory=list)
    results: List[Tuple[str, int, str]] = field(default_factory=list)
    opaque: List[str] = field(default_factory=list)
    aliases: Dict[str, str] = field(default_factory=dict)  # typedef scalar: hair_result -> int32_t
    callbacks: Dict[str, Tuple[Decl, List[Decl]]] = field(default_factory=dict)
    structs: List[Struct] = field(default_factory=list)
    functions: List[Function] = field(default_factory=list)


# ---- reading the header ------------------------------------------------------


def _blank_comments(text: str) -> str:
    """The text with every comment replaced by spaces (newlines kept), so
    positions and line numbers stay those of the header."""
    return re.sub(r"/\*.*?\*/|//[^\n]*", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.S)


def _line_of(text: str, pos: int) -> int:
    return text.count("\n", 0, pos) + 1


def _c_number(tok: str) -> str:
    """A C integer or floating literal as Python source (suffixes dropped)."""
    if re.fullmatch(r"0[xX][0-9a-fA-F]+[uUlL]*", tok):
        return tok.rstrip("uUlL")
    m = re.fullmatch(r"(\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)([uUlLfF]*)", tok)
    if not m:
        raise ValueError(tok)
    return m.group(1)


def _evaluate(expr: str, known: Dict[str, object]) -> object:
    """A constant C expression of literals, earlier HAIR_ constants and
    + - * << >> | & ( ), as Python would compute it."""
    pieces = []
    for tok in re.findall(r"0[xX][0-9a-fA-F]+[uUlL]*|\d+\.?\d*(?:[eE][-+]?\d+)?[uUlLfF]*|\.\d+[eE0-9+-]*[fF]?|\w+|<<|>>|\S", expr):
        if re.match(r"[0-9.]", tok):
            pieces.append(_c_number(tok))
        elif re.match(r"[A-Za-z_]", tok):
            if tok not in known:
                raise ValueError(f"unknown name {tok}")
            pieces.append(repr(known[tok]))
        elif tok in ("+", "-", "*", "<<", ">>", "|", "&", "(", ")"):
            pieces.append(tok)
        else:
            raise ValueError(f"unexpected {tok!r}")
    tree = ast.parse(" ".join(pieces), mode="eval")
    for node in ast.walk(tree):
        if not isinstance(node, (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Constant, ast.operator, ast.unaryop)):
            raise ValueError(f"not a constant expression: {expr}")
    return eval(compile(tree, "hair.h", "eval"), {"__builtins__": {}})  # only literals and operators, checked above


def _declarator(text: str) -> Decl:
    """One declarator with its type: `const float *positions`,
    `float points[16][3]`, `hair_ctx **out`, `void`, `const struct
    hair_camera *camera` (a struct defined further down the header)."""
    t = " ".join(text.split())
    m = re.fullmatch(r"(const\s+)?(?:struct\s+)?(\w+)((?:\s*\*\s*(?:const\b\s*)?)*)\s*(\w*)\s*((?:\[\s*\w+\s*\])*)", t)
    if not m:
        raise HeaderError(f"cannot read the declaration '{t}'")
    const, base, stars, name, dims = m.groups()
    return Decl(base, stars.count("*"), re.findall(r"\[\s*(\w+)\s*\]", dims), name, bool(const), t)


def _split_top(text: str, sep: str = ",") -> List[str]:
    out, depth, cur = [], 0, ""
    for ch in text:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == sep and depth == 0:
            out.append(cur)
            cur = ""
        else:
            cur += ch
    if cur.strip():
        out.append(cur)
    return out


def _fields(body: str, where: str) -> List[Decl]:
    decls = []
    for stmt in body.split(";"):
        stmt = " ".join(stmt.split())
        if not stmt:
            continue
        parts = _split_top(stmt)
        first = _declarator(parts[0])
        if not first.name:
            raise HeaderError(f"{where}: field without a name: '{stmt}'")
        decls.append(first)
        for more in parts[1:]:
            m = re.fullmatch(r"\s*(\**)\s*(\w+)\s*((?:\[\s*\w+\s*\])*)\s*", more)
            if not m:
                raise HeaderError(f"{where}: cannot read '{more}' in '{stmt}'")
            decls.append(Decl(first.base, len(m.group(1)), re.findall(r"\[\s*(\w+)\s*\]", m.group(3)), m.group(2), first.const,
                              f"{'const ' if first.const else ''}{first.base} {m.group(1)}{m.group(2)}{m.group(3)}"))
    return decls


def _params(text: str, where: str) -> List[Decl]:
    text = " ".join(text.split())
    if text in ("", "void"):
        return []
    out = []
    for p in _split_top(text):
        d = _declarator(p)
        if not d.name:
            raise HeaderError(f"{where}: parameter without a name: '{p.strip()}' (name every parameter)")
        out.append(d)
    return out


def _comment_before(text: str, pos: int, comments: List[Tuple[int, int]]) -> str:
    """The comment a declaration at pos belongs to: the nearest comment above
    it with nothing in between but the prototypes of its group and #defines
    (no blank line), as in
        /* Shorthands ... */
        HAIR_API hair_result hair_edit_move(...);
        HAIR_API hair_result hair_edit_scale(...);   <- this comment too
    comments: (start, end) of every comment, in order."""
    for start, end in reversed([c for c in comments if c[1] <= pos]):
        line_start = text.rfind("\n", 0, start) + 1
        if text[line_start:start].strip():  # trailing a #define or a field: look further up
            if text[line_start:start].lstrip().startswith("#define"):
                continue
            return ""
        between = text[end:pos].split("\n")
        if between[0].strip() or len(between) < 2 or between[-1].strip():
            return ""
        if all(ln.strip() and re.match(r"HAIR_API\b|#define\b|\s+\S", ln) for ln in between[1:-1]):
            return " ".join(text[start:end].split())
        return ""
    return ""


def _sections(h: Header, text: str):
    """Reads the banners and the table of contents; returns section_at(pos),
    the name of the section a header position lies in."""
    banners = list(re.finditer(r"^/\* (\d+)\. ([a-z]+)\b", text, re.M))
    h.sections = [(int(m.group(1)), m.group(2)) for m in banners]
    toc = re.search(r"Contents[^\n]*\n((?: \*[^\n]*\n)+?) \*\n", text)
    if toc:
        h.contents = [(int(m.group(1)), m.group(2)) for m in re.finditer(r"^ \*\s+(\d+)\. ([a-z]+)\b", toc.group(1), re.M)]

    def section_at(pos: int) -> str:
        name = ""
        for m in banners:
            if m.start() <= pos:
                name = m.group(2)
        return name

    return section_at


def _preprocess(h: Header, code: str, section_at) -> str:
    """Reads the #define values (and the result list) of the comment-free
    code; returns the code without preprocessor lines and C++ guards, every
    line kept (blanked) so positions stay the header's."""
    known: Dict[str, object] = {}
    lines = code.split("\n")
    kept = list(lines)
    skip_depth = 0
    i = 0
    while i < len(lines):
        first = i
        full = lines[i]
        while full.rstrip().endswith("\\") and i + 1 < len(lines):
            i += 1
            full = full.rstrip()[:-1] + " " + lines[i]
        i += 1
        s = full.strip()
        if not s.startswith("#"):
            if skip_depth:
                kept[first] = " " * len(lines[first])
            continue
        for k in range(first, i):
            kept[k] = " " * len(lines[k])
        if re.match(r"#\s*ifdef\s+__cplusplus", s):
            skip_depth += 1
        elif skip_depth and re.match(r"#\s*endif", s):
            skip_depth -= 1
        m = re.match(r"#\s*define\s+(\w+)(\(.*?\))?\s*(.*)", s)
        if not m or skip_depth:
            continue
        name, args, value = m.group(1), m.group(2), m.group(3).strip()
        if name == "HAIR_RESULTS":
            h.results = [(r.group(1), int(r.group(2)), r.group(3)) for r in re.finditer(r'X\((HAIR_\w+),\s*(-?\d+),\s*"([^"]*)"\)', value)]
        if name.startswith("HAIR__") or name in NOT_VALUES:
            continue
        if args:
            raise HeaderError(f"hair.h:{first + 1}: function-like macro {name} is not a value")
        try:
            known[name] = _evaluate(value, known)
        except (ValueError, SyntaxError) as e:
            raise HeaderError(f"hair.h:{first + 1}: #define {name} {value}: {e}") from None
        h.constants.append(Constant(name, known[name], section_at(sum(len(ln) + 1 for ln in lines[:first]))))
    return "\n".join(kept)


def parse_header(text: str) -> Header:
    """The header's sections, constants, result codes, types and functions."""
    h = Header()
    section_at = _sections(h, text)
    body = _preprocess(h, _blank_comments(text), section_at)
    comments = [(m.start(), m.end()) for m in re.finditer(r"/\*.*?\*/", text, re.S)]
    depth = 0
    start: Optional[int] = None
    for j, ch in enumerate(body):  # statements end with ';' outside braces
        if start is None and not ch.isspace():
            start = j
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        elif ch == ";" and depth == 0 and start is not None:
            _statement(h, body[start : j + 1], start, text, section_at, comments)
            start = None
    if start is not None:
        raise HeaderError(f"hair.h:{_line_of(text, start)}: unterminated statement")
    return h


def _statement(h: Header, stmt: str, at: int, text: str, section_at, comments: List[Tuple[int, int]]) -> None:
    line = _line_of(text, at)
    s = " ".join(stmt.split())
    where = f"hair.h:{line}"
    m = re.fullmatch(r"typedef struct (\w+) (\w+);", s)
    if m:
        if m.group(1) != m.group(2):
            raise HeaderError(f"{where}: typedef struct {m.group(1)} {m.group(2)}: the names must agree")
        h.opaque.append(m.group(1))
        return
    m = re.fullmatch(r"typedef struct (\w+) \{(.*)\} (\w+);", s)
    if m:
        if m.group(1) != m.group(3):
            raise HeaderError(f"{where}: struct {m.group(1)} typedef'd as {m.group(3)}")
        h.structs.append(Struct(m.group(1), _fields(m.group(2), f"{where}: struct {m.group(1)}"), section_at(at), line))
        return
    m = re.fullmatch(r"typedef (\w+) \(\*(\w+)\)\((.*)\);", s)
    if m:
        h.callbacks[m.group(2)] = (_declarator(m.group(1)), _params(m.group(3), where))
        return
    m = re.fullmatch(r"typedef (\w+) (\w+);", s)
    if m:
        h.aliases[m.group(2)] = m.group(1)
        return
    if re.fullmatch(r"enum \{.*\};", s):
        return  # the result codes' enum: read from HAIR_RESULTS
    m = re.fullmatch(r"HAIR_API (.+?)\b(hair_\w+)\s*\((.*)\);", s)
    if m:
        ret = _declarator(m.group(1) + " r")
        name = m.group(2)
        h.functions.append(Function(name, ret, _params(m.group(3), f"{where}: {name}"), section_at(at), line, _comment_before(text, at, comments)))
        return
    raise HeaderError(f"{where}: cannot read '{s[:80]}'")


# ---- writing _ffi.py ----------------------------------------------------------


def py_name(c_name: str) -> str:
    """HAIR_CONTOUR_SAMPLES -> CONTOUR_SAMPLES; result codes and struct ids keep
    their C names (HAIR_E_CAPACITY, HAIR_STRUCT_GC)."""
    if c_name == "HAIR_OK" or c_name.startswith(("HAIR_E_", "HAIR_STRUCT_")):
        return c_name
    return c_name[len("HAIR_"):] if c_name.startswith("HAIR_") else c_name


class Types:
    def __init__(self, h: Header):
        self.structs = {s.name for s in h.structs}
        self.opaque = set(h.opaque)
        self.aliases = h.aliases
        self.callbacks = set(h.callbacks)
        self.constants = {c.name for c in h.constants}

    def base(self, d: Decl, where: str) -> str:
        b = self.aliases.get(d.base, d.base)
        if b in SCALARS:
            return SCALARS[b]
        if b in self.structs or b in self.callbacks:
            return b
        raise HeaderError(f"{where}: no ctypes type for '{d.text}'")

    def dim(self, d: str) -> str:
        return py_name(d) if d in self.constants else d

    def field(self, d: Decl, where: str) -> str:
        if d.stars:
            return "c_char_p" if d.base == "char" and d.stars == 1 else "c_void_p"
        t = self.base(d, where)
        for n in reversed(d.dims):
            t = f"({t}) * {self.dim(n)}" if " " in t else f"{t} * {self.dim(n)}"
        return t

    def param(self, d: Decl, where: str, sized: bool = False) -> str:
        """sized: a byte buffer, the pointer followed by its size_t length
        (bytes of any content, not a C string)."""
        stars = d.stars + (1 if d.dims else 0)
        if stars == 0:
            return self.base(d, where)
        if d.base == "char" and stars == 1:
            return "c_void_p" if sized else "c_char_p"
        if d.base == "void" and stars == 1:
            return "c_void_p"
        if d.base in self.opaque:
            return "c_void_p" if stars == 1 else "POINTER(c_void_p)"
        inner = self.base(d, where)
        for _ in range(stars):
            inner = f"POINTER({inner})"
        return inner

    def ret(self, d: Decl, where: str) -> str:
        if d.base == "void" and not d.stars:
            return "None"
        if d.stars:
            return "c_char_p" if d.base == "char" else "c_void_p"
        return self.base(d, where)


def check_header(h: Header) -> List[str]:
    """What the generator needs of the header, as problems (empty when fine)."""
    problems = []
    if [n for _k, n in h.contents] != [n for _k, n in h.sections]:
        problems.append(f"the table of contents {h.contents} does not match the section banners {h.sections}")
    numbers = [k for k, _n in h.sections]
    if numbers != list(range(1, len(numbers) + 1)):
        problems.append(f"the sections are not numbered 1..{len(numbers)}: {numbers}")
    ids = {c.name: c.value for c in h.constants if c.name.startswith("HAIR_STRUCT_")}
    if len(set(ids.values())) != len(ids):
        problems.append("two HAIR_STRUCT_ ids share a value")
    structs = {s.name for s in h.structs}
    for cname in ids:
        if "hair_" + cname[len("HAIR_STRUCT_"):].lower() not in structs:
            problems.append(f"{cname} names no struct (hair_{cname[len('HAIR_STRUCT_'):].lower()})")
    for s in h.structs:
        if s.fields and s.fields[0].name == "struct_size" and "HAIR_STRUCT_" + s.name[len("hair_"):].upper() not in ids:
            problems.append(f"struct {s.name} (hair.h:{s.line}) is versioned but has no HAIR_STRUCT_ id")
    return problems


def _fmt_value(v: object) -> str:
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, int) and v > 0xFFFF and v & (v - 1) == 0:
        return f"1 << {v.bit_length() - 1}"
    if isinstance(v, int) and v >= 0xFFFF0000:
        return hex(v).upper().replace("0X", "0x")
    return repr(v)


def _wrap_call(head: str, items: List[str], indent: str = "    ", width: int = 132) -> str:
    one = f"{head}[{', '.join(items)}]),"
    if len(indent + one) <= width:
        return indent + one
    return indent + head + "[\n" + "".join(f"{indent}    {x},\n" for x in items) + indent + "]),"


PROLOGUE = '''"""ctypes declarations of libhair's public header (hair.h), private to the package.

GENERATED by tools/gen/gen_ffi.py from libhair/include/hair/hair.h: do not edit.
Change the header and run `python3 tools/gen/gen_ffi.py`; `make test` fails while
this file is not what the header makes.

The constants (HAIR_ dropped, except the result codes and struct ids), every
public struct as a ctypes.Structure, the struct id table (STRUCTS) and every
function with its argtypes and restype (FUNCTIONS), in the header's order. At
import the library is loaded and checked against them (_library.py).
"""

from __future__ import annotations

import ctypes
@@CTYPES@@
from typing import Dict, FrozenSet, List, Mapping, Optional, Sequence, Tuple, Type

from . import _library

# The ABI version of hair.h these declarations were made from.
ABI_VERSION = @@ABI@@
'''

EPILOGUE = '''
# ---- loading and the ABI check (_library.py) ----------------------------------

library_candidates = _library.library_candidates
struct_fields = _library.struct_fields
UINT32_MAX = _library.UINT32_MAX


def load_library(environ: Optional[Mapping[str, str]] = None) -> ctypes.CDLL:
    """Loads libhair and declares every function of FUNCTIONS (see _library)."""
    return _library.load_library(FUNCTIONS, environ)


def declare(lib: ctypes.CDLL, path: str = "libhair") -> None:
    """Sets argtypes/restype of every function; ImportError if one is missing."""
    _library.declare(lib, FUNCTIONS, path)


def abi_mismatches(lib: ctypes.CDLL, structs: Optional[Mapping[str, Tuple[int, Type[Structure]]]] = None,
                   abi_version: int = ABI_VERSION) -> List[str]:
    """Every difference between these declarations (or structs) and the loaded library."""
    return _library.abi_mismatches(lib, STRUCTS if structs is None else structs, abi_version)


def check_abi(lib: ctypes.CDLL, structs: Optional[Mapping[str, Tuple[int, Type[Structure]]]] = None,
              abi_version: int = ABI_VERSION) -> None:
    """Raises ImportError naming every struct and field that does not match the library."""
    _library.check_abi(lib, STRUCTS if structs is None else structs, abi_version)


lib = load_library()
check_abi(lib)

# "hair_update" -> the function object, for code that wants the raw calls.
functions = {name: getattr(lib, name) for name, _r, _a in FUNCTIONS}


def result_str(code: int) -> str:
    """hair_result_str: "capacity exceeded"."""
    return lib.hair_result_str(code).decode("utf-8", "replace")
'''


def _rule(title: str) -> str:
    return f"# ---- {title} " + "-" * (78 - len(title))


def _constants(h: Header) -> List[str]:
    out = ["", _rule("constants, by section")]
    section = None
    for c in h.constants:
        if c.name == "HAIR_ABI_VERSION":
            continue
        if c.section != section:
            section = c.section
            out += ["", f"# {section}"]
        out.append(f"{py_name(c.name)} = {_fmt_value(c.value)}")
    out += ["", _rule("result codes"), ""]
    out += [f"{name} = {value}" for name, value, _t in h.results]
    out += ["", "RESULT_NAMES = {"] + [f'    {name}: "{name}",' for name, _v, _t in h.results] + ["}"]
    return out


def _callbacks(h: Header, t: Types) -> List[str]:
    out = ["", _rule("callbacks"), ""]
    for name, (ret, params) in h.callbacks.items():
        args = ", ".join([t.ret(ret, name)] + [t.param(p, name) for p in params])
        out += [f"# {ret.text} (*{name})({', '.join(p.text for p in params)})", f"{name} = ctypes.CFUNCTYPE({args})"]
    return out


def _structs(h: Header, t: Types) -> List[str]:
    out = ["", _rule("structs, by section")]
    section = None
    for s in h.structs:
        out += ["", ""]
        if s.section != section:
            section = s.section
            out.append(f"# {section}")
        out += [f"class {s.name}(Structure):", "    _fields_ = ["]
        for f in s.fields:
            note = f"  # {f.text}" if f.stars else ""
            out.append(f'        ("{f.name}", {t.field(f, f"struct {s.name}")}),{note}')
        out.append("    ]")
    ids = {c.name for c in h.constants if c.name.startswith("HAIR_STRUCT_")}
    out += ["", "", "# The struct table the ABI check walks: C name -> (HAIR_STRUCT_* id, class).",
            "STRUCTS: Dict[str, Tuple[int, Type[Structure]]] = {"]
    for s in h.structs:
        cid = "HAIR_STRUCT_" + s.name[len("hair_"):].upper()
        if cid in ids:
            out.append(f'    "{s.name}": ({cid}, {s.name}),')
    return out + ["}"]


def _sized(f: Function, k: int) -> bool:
    """Parameter k is a const pointer followed by its size_t length."""
    nxt = f.params[k + 1] if k + 1 < len(f.params) else None
    return f.params[k].const and nxt is not None and nxt.base == "size_t" and not nxt.stars


def _functions(h: Header, t: Types) -> List[str]:
    out = ["", _rule("functions"), "", "# (name, restype, argtypes) of every HAIR_API function, in the order of hair.h.",
           "FUNCTIONS: List[Tuple[str, object, Sequence[object]]] = ["]
    section = None
    for f in h.functions:
        if f.section != section:
            section = f.section
            out.append(f"    # {section}")
        args = [t.param(p, f.name, sized=_sized(f, k)) for k, p in enumerate(f.params)]
        out.append(_wrap_call(f'("{f.name}", {t.ret(f.ret, f.name)}, ', args))
    out += ["]", "", "# The object whose message a fallible call leaves on failure: its first",
            "# parameter when that is a non-const object (hair_update_range excepted: it",
            "# runs on many threads and writes none). Calls missing here return a bare",
            "# code, or write into a message buffer they take.", "MESSAGE_IN: Dict[str, str] = {"]
    for f in h.functions:
        first = f.params[0] if f.params else None
        if f.ret.base == "hair_result" and first and first.base in t.opaque and first.stars == 1 and not first.const and f.name not in NO_MESSAGE:
            out.append(f'    "{f.name}": "{first.base}",')
    out += ["}", "", "# The calls that leave their message in the context (hair_ctx_message).",
            'WRITES_MESSAGE: FrozenSet[str] = frozenset(k for k, v in MESSAGE_IN.items() if v == "hair_ctx")']
    return out


def generate(text: str) -> str:
    """_ffi.py for the header text."""
    h = parse_header(text)
    problems = check_header(h)
    if problems:
        raise HeaderError("hair.h: " + "; ".join(problems))
    t = Types(h)
    body = "\n".join(_constants(h) + _callbacks(h, t) + _structs(h, t) + _functions(h, t)) + "\n"
    used = sorted(set(re.findall(r"\b(c_\w+|POINTER)\b", body)))
    names = ["POINTER"] * ("POINTER" in used) + ["Structure"] + [n for n in used if n != "POINTER"]
    abi = next(c.value for c in h.constants if c.name == "HAIR_ABI_VERSION")
    prologue = PROLOGUE.replace("@@CTYPES@@", "from ctypes import (\n" + "".join(f"    {n},\n" for n in names) + ")")
    return prologue.replace("@@ABI@@", str(abi)) + body + EPILOGUE


def main(argv: List[str]) -> int:
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    header = args[0] if args else HEADER
    output = args[1] if len(args) > 1 else OUTPUT
    with open(header, encoding="utf-8") as f:
        text = f.read()
    try:
        new = generate(text)
    except HeaderError as e:
        print(f"gen_ffi: {e}", file=sys.stderr)
        return 2
    old = open(output, encoding="utf-8").read() if os.path.exists(output) else ""
    if check:
        if old == new:
            return 0
        rel = os.path.relpath(output, ROOT)
        sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True), rel, rel + " (from hair.h)"))
        print(f"gen_ffi: {rel} is not what hair.h makes: run python3 tools/gen/gen_ffi.py", file=sys.stderr)
        return 1
    if old != new:
        tmp = output + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(new)
        os.replace(tmp, output)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
