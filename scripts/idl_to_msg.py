#!/usr/bin/env python3
"""ROS 2 .msg texts generated from our IDL (idl/), the one source of truth.

Reads the IDL subset of idl/ (modules, @annotations, structs of fields,
`module <Type>_Constants { const T NAME = V; }`, sequence<T>, sequence<T, N>,
string<N>, arrays `T name[N]`, `@default (value=V)` on the line before a field (the
.msg default), // comments) and writes:

  --msg-dir DIR   DIR/<pkg>/msg/<Type>.msg, one per struct (a ROS package's msg/);
  --cpp FILE      a C++ source defining pasillo::dds::msg_definitions(): per ROS type
                  name ("sensor_msgs/msg/LaserScan") its own .msg text and the full
                  definition with every dependency after a line of 80 '=' and
                  "MSG: pkg/Type", as rosbag2 stores it in a bag's schema.

Usage: idl_to_msg.py --idl-root idl [--msg-dir DIR] [--cpp FILE] FILE.idl...
"""
import argparse
import os
import re
import sys

# IDL primitive -> ROS 2 .msg primitive (rosidl's mapping, in reverse).
PRIMITIVES = {
    "boolean": "bool", "octet": "byte", "char": "char",
    "int8": "int8", "uint8": "uint8", "int16": "int16", "uint16": "uint16",
    "int32": "int32", "uint32": "uint32", "int64": "int64", "uint64": "uint64",
    "short": "int16", "unsigned short": "uint16", "long": "int32",
    "unsigned long": "uint32", "long long": "int64", "unsigned long long": "uint64",
    "float": "float32", "double": "float64", "string": "string", "wstring": "wstring",
}


class IdlError(Exception):
    pass


class Struct:
    def __init__(self, package, name):
        self.package = package
        self.name = name
        self.lines = []         # .msg lines: constants first, then fields
        self.dependencies = []  # "pkg/Type" in order of first use

    @property
    def ros_name(self):
        return f"{self.package}/msg/{self.name}"


def strip_comment(line):
    code, _, comment = line.partition("//")
    return code.strip(), comment.strip()


def msg_type(idl_type, struct):
    """The .msg spelling of an IDL field type (without array suffix)."""
    idl_type = " ".join(idl_type.split())
    if idl_type in PRIMITIVES:
        return PRIMITIVES[idl_type]
    bounded = re.fullmatch(r"(w?string)\s*<\s*(\d+)\s*>", idl_type)
    if bounded:
        return f"{bounded.group(1)}<={bounded.group(2)}"
    parts = idl_type.split("::")
    if len(parts) == 3 and parts[1] == "msg":
        dep = f"{parts[0]}/{parts[2]}"
        if dep not in struct.dependencies:
            struct.dependencies.append(dep)
        return dep
    raise IdlError(f"type '{idl_type}' has no .msg form")


def msg_default(value):
    """The .msg spelling of an IDL default: 0.0 -> 0, 1.0 -> 1 (as ROS's own .msg files)."""
    if re.fullmatch(r"-?\d+\.0+", value):
        return value.split(".")[0]
    return value


def field_line(code, struct):
    """`T name;` / `sequence<T[, N]> name;` / `T name[N];` -> '.msg type name'."""
    m = re.fullmatch(r"sequence\s*<\s*(.+?)\s*(?:,\s*(\d+)\s*)?>\s+(\w+)\s*;", code)
    if m:
        inner = msg_type(m.group(1), struct)
        suffix = f"[<={m.group(2)}]" if m.group(2) else "[]"
        return f"{inner}{suffix} {m.group(3)}"
    m = re.fullmatch(r"(.+?)\s+(\w+)\s*\[\s*(\d+)\s*\]\s*;", code)
    if m:
        return f"{msg_type(m.group(1), struct)}[{m.group(3)}] {m.group(2)}"
    m = re.fullmatch(r"(.+?)\s+(\w+)\s*;", code)
    if m:
        return f"{msg_type(m.group(1), struct)} {m.group(2)}"
    raise IdlError(f"cannot read field '{code}'")


def parse(path, rel):
    """The structs of one .idl file, in order."""
    structs = []
    constants = {}  # struct name -> .msg constant lines
    modules = []    # open module names
    current = None  # Struct being read
    constants_of = None
    default = None  # the value of an `@default (value=V)` line, for the next field
    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, 1):
            where = f"{rel}:{number}"
            code, comment = strip_comment(raw)
            try:
                if not code:
                    if current is not None and comment and current.lines:
                        current.lines.append(f"# {comment}")
                    continue
                m = re.fullmatch(r"@default\s*\(\s*value\s*=\s*(.+?)\s*\)", code)
                if m and current is not None:
                    default = msg_default(m.group(1))
                    continue
                if code.startswith("#") or code.startswith("@"):
                    continue
                m = re.fullmatch(r"module\s+(\w+)\s*\{", code)
                if m:
                    if m.group(1).endswith("_Constants"):
                        constants_of = m.group(1)[: -len("_Constants")]
                        constants.setdefault(constants_of, [])
                    modules.append(m.group(1))
                    continue
                m = re.fullmatch(r"struct\s+(\w+)\s*\{", code)
                if m:
                    if len(modules) != 2 or modules[1] != "msg":
                        raise IdlError("a struct outside module <pkg>::msg")
                    current = Struct(modules[0], m.group(1))
                    current.lines = list(constants.get(current.name, []))
                    continue
                if code in ("};", "}"):
                    if current is not None:
                        structs.append(current)
                        current = None
                    elif modules:
                        if modules.pop().endswith("_Constants"):
                            constants_of = None
                    continue
                m = re.fullmatch(r"const\s+(.+?)\s+(\w+)\s*=\s*(.+?)\s*;", code)
                if m and constants_of is not None:
                    line = f"{msg_type(m.group(1), Struct('', ''))} {m.group(2)}={m.group(3)}"
                    constants[constants_of].append(line + (f"  # {comment}" if comment else ""))
                    continue
                if current is not None:
                    line = field_line(code, current)
                    if default is not None:
                        line += f" {default}"
                        default = None
                    current.lines.append(line + (f"  # {comment}" if comment else ""))
                    continue
                raise IdlError(f"cannot read '{code}'")
            except IdlError as e:
                raise IdlError(f"{where}: {e}") from None
    if current is not None or modules:
        raise IdlError(f"{rel}: unterminated module or struct")
    return structs


def own_text(struct):
    return "".join(line + "\n" for line in struct.lines)


def full_text(struct, by_name):
    """rosbag2's layout: the type's text, then each dependency (depth first, once)."""
    seen = set()
    parts = [own_text(struct)]

    def append(dep):
        for name in by_name[dep].dependencies:
            if name in seen:
                continue
            if name not in by_name:
                raise IdlError(f"{struct.ros_name}: dependency {name} has no IDL")
            seen.add(name)
            parts.append("\n" + "=" * 80 + f"\nMSG: {name}\n" + own_text(by_name[name]))
            append(name)

    append(f"{struct.package}/{struct.name}")
    return "".join(parts)


def cpp_string(text):
    out = []
    for line in text.splitlines(keepends=True):
        escaped = line.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
        out.append(f'      "{escaped}"')
    return "\n".join(out) if out else '      ""'


def write_cpp(path, structs, by_name):
    rows = []
    for s in structs:
        rows.append(f'  {{"{s.ros_name}",\n{cpp_string(own_text(s))},\n'
                    f'{cpp_string(full_text(s, by_name))}}},')
    body = "\n".join(rows)
    source = f"""// Generated by scripts/idl_to_msg.py from idl/: do not edit.
#include "components/common/dds/msg_definitions.hpp"

namespace pasillo {{
namespace dds {{

const std::vector<MsgDefinition>& msg_definitions() {{
  static const std::vector<MsgDefinition> table = {{
{body}
  }};
  return table;
}}

}}  // namespace dds
}}  // namespace pasillo
"""
    write_if_changed(path, source)


def write_if_changed(path, text):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    except FileNotFoundError:
        pass
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--idl-root", required=True)
    parser.add_argument("--msg-dir")
    parser.add_argument("--cpp")
    parser.add_argument("files", nargs="+", help="IDL files relative to --idl-root")
    args = parser.parse_args()
    try:
        structs = []
        for rel in args.files:
            structs += parse(os.path.join(args.idl_root, rel), rel)
        by_name = {f"{s.package}/{s.name}": s for s in structs}
        if args.msg_dir:
            for s in structs:
                write_if_changed(os.path.join(args.msg_dir, s.package, "msg", s.name + ".msg"),
                                 own_text(s))
        if args.cpp:
            write_cpp(args.cpp, structs, by_name)
    except (IdlError, OSError) as e:
        print(f"idl_to_msg: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
