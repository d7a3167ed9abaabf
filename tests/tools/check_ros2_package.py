#!/usr/bin/env python3
"""The generated ROS 2 package of pasillo's types against the IDL, without a ROS 2 install.

Both sides are read by ROS's own parsers (Debian's python3-rosidl), not by our generator:
the IDL with rosidl_parser (ROS's IDL grammar), each .msg with rosidl_adapter (the reader
that rosidl_generate_interfaces runs, with ROS's naming rules). Checks:
  - every struct of module PACKAGE has a .msg in PACKAGE_DIR/msg and no other .msg is
    there; every other struct of idl/ has its .msg in MSG_DIR (the recorder's schemas);
  - each .msg agrees with its IDL struct field by field: names, order, types, array and
    sequence bounds, string bounds, defaults, constants (name, type, value);
  - ROS's naming rules: type names CamelCase, field names lower snake case, constants
    UPPER snake case, the package name lower snake case;
  - package.xml is well-formed XML (xml.etree; xmllint too when installed), format 3, named
    PACKAGE, with the build tool and runtime depends, member of rosidl_interface_packages,
    and one <depend> per package the .msg files use;
  - CMakeLists.txt finds rosidl_default_generators and every depend, and
    rosidl_generate_interfaces lists exactly the .msg files, with DEPENDENCIES.
Usage: check_ros2_package.py --idl-root idl --package-dir DIR --msg-dir DIR [--package P]
       FILE.idl...
Exit 0 when all hold, 1 with one line per failure.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    from rosidl_adapter.parser import parse_message_string
    from rosidl_parser import definition as d
    from rosidl_parser import parser as idl
except ImportError as e:
    print(f"check_ros2_package: {e}: install python3-rosidl (scripts/setup.sh)", file=sys.stderr)
    sys.exit(1)

FIELD_NAME = re.compile(r"^[a-z][a-z0-9]*(_[a-z0-9]+)*$")
TYPE_NAME = re.compile(r"^[A-Z][A-Za-z0-9]*$")
CONSTANT_NAME = re.compile(r"^[A-Z][A-Z0-9]*(_[A-Z0-9]+)*$")
PACKAGE_NAME = re.compile(r"^[a-z][a-z0-9]*(_[a-z0-9]+)*$")
# rosidl IDL basic type -> .msg primitive
BASIC = {"boolean": "bool", "octet": "byte", "float": "float32", "double": "float64",
         "int8": "int8", "uint8": "uint8", "int16": "int16", "uint16": "uint16",
         "int32": "int32", "uint32": "uint32", "int64": "int64", "uint64": "uint64"}

failures = []


def fail(where, what):
    failures.append(f"{where}: {what}")


def idl_structs(path):
    """(pkg, name) -> (members, constants) for every struct of one IDL file, by rosidl_parser.

    rosidl_parser takes one struct per file as a message (two: a service, three: an action),
    so its helpers are applied to each struct_def here; preprocessor lines are dropped (our
    files have include guards, which its grammar does not take)."""
    with open(path, encoding="utf-8") as f:
        text = "\n".join(line for line in f.read().splitlines()
                         if not line.lstrip().startswith("#"))
    tree = idl.get_ast_from_idl_string(text)
    constants = {}
    for const_dcl in tree.find_data("const_dcl"):
        module = idl.get_module_identifier_values(tree, const_dcl)[-1]
        value = idl.get_const_expr_value(const_dcl.children[-1])
        const_type = next(const_dcl.find_data("const_type"))
        constants.setdefault(module, []).append(d.Constant(
            idl.get_child_identifier_value(const_dcl),
            idl.get_abstract_type_from_const_expr(const_type, value), value))
    out = {}
    for struct_def in tree.find_data("struct_def"):
        namespaces = idl.get_module_identifier_values(tree, struct_def)
        msg = d.Message(d.Structure(d.NamespacedType(
            namespaces=namespaces, name=idl.get_child_identifier_value(struct_def))))
        idl.add_message_members(msg, struct_def)
        name = msg.structure.namespaced_type.name
        out[(namespaces[0], name)] = (msg.structure.members,
                                      constants.get(name + idl.CONSTANT_MODULE_SUFFIX, []))
    return out


def msg_type_of(t):
    """The .msg spelling of a rosidl_parser type (with array suffix)."""
    if isinstance(t, d.Array):
        return f"{msg_type_of(t.value_type)}[{t.size}]"
    if isinstance(t, d.BoundedSequence):
        return f"{msg_type_of(t.value_type)}[<={t.maximum_size}]"
    if isinstance(t, d.UnboundedSequence):
        return f"{msg_type_of(t.value_type)}[]"
    if isinstance(t, d.BoundedString):
        return f"string<={t.maximum_size}"
    if isinstance(t, d.UnboundedString):
        return "string"
    if isinstance(t, d.BoundedWString):
        return f"wstring<={t.maximum_size}"
    if isinstance(t, d.UnboundedWString):
        return "wstring"
    if isinstance(t, d.NamespacedType):
        return f"{t.namespaces[0]}/{t.name}"
    if isinstance(t, d.BasicType):
        return BASIC[t.typename]
    raise ValueError(f"no .msg form for {t}")


def msg_field_type(field):
    """The .msg spelling of a rosidl_adapter field type, normalised (pkg/Type always)."""
    t = field.type
    base = f"{t.pkg_name}/{t.type}" if t.pkg_name else t.type
    if t.string_upper_bound is not None:
        base += f"<={t.string_upper_bound}"
    if t.is_array:
        if t.array_size is None:
            base += "[]"
        elif t.is_upper_bound:
            base += f"[<={t.array_size}]"
        else:
            base += f"[{t.array_size}]"
    return base


def same_value(a, b):
    try:
        return float(a) == float(b)
    except (TypeError, ValueError):
        return str(a) == str(b)


def check_struct(where, pkg, name, members, constants, msg_path):
    if not TYPE_NAME.match(name):
        fail(where, f"type name {name} is not CamelCase")
    if not os.path.isfile(msg_path):
        fail(where, f"no .msg at {msg_path}")
        return
    with open(msg_path, encoding="utf-8") as f:
        text = f.read()
    try:
        spec = parse_message_string(pkg, name, text)  # ROS's reader and naming rules
    except Exception as e:  # rosidl_adapter raises several exception types
        fail(msg_path, f"rosidl_adapter refuses it: {e}")
        return
    got = [(f.name, msg_field_type(f)) for f in spec.fields]
    want = [(m.name, msg_type_of(m.type)) for m in members]
    if got != want:
        fail(msg_path, f"fields {got} differ from the IDL's {want}")
    for f in spec.fields:
        if not FIELD_NAME.match(f.name):
            fail(msg_path, f"field name {f.name} is not lower snake case")
    for f, m in zip(spec.fields, members):
        idl_default = (m.get_annotation_value("default")["value"]
                       if m.has_annotation("default") else None)
        if (f.default_value is None) != (idl_default is None) or (
                idl_default is not None and not same_value(f.default_value, idl_default)):
            fail(msg_path, f"{f.name}: default {f.default_value} vs the IDL's {idl_default}")
    got_c = [(c.name, c.type, c.value) for c in spec.constants]
    want_c = [(c.name, BASIC.get(c.type.typename, c.type.typename), c.value) for c in constants]
    if len(got_c) != len(want_c) or any(
            g[0] != w[0] or g[1] != w[1] or not same_value(g[2], w[2])
            for g, w in zip(got_c, want_c)):
        fail(msg_path, f"constants {got_c} differ from the IDL's {want_c}")
    for c in spec.constants:
        if not CONSTANT_NAME.match(c.name):
            fail(msg_path, f"constant {c.name} is not UPPER snake case")
    return {f.type.pkg_name for f in spec.fields if f.type.pkg_name}


def check_package_xml(path, package, depends):
    if shutil.which("xmllint"):
        r = subprocess.run(["xmllint", "--noout", path], capture_output=True, text=True)
        if r.returncode != 0:
            fail(path, f"xmllint: {r.stderr.strip()}")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        fail(path, f"not XML: {e}")
        return
    if root.tag != "package" or root.get("format") != "3":
        fail(path, "root is not <package format=\"3\">")
    texts = lambda tag: sorted(e.text for e in root.findall(tag))  # noqa: E731
    if texts("name") != [package]:
        fail(path, f"name {texts('name')} is not [{package}]")
    for tag in ("version", "description", "maintainer", "license"):
        if not texts(tag) or not all(t and t.strip() for t in texts(tag)):
            fail(path, f"no <{tag}>")
    if root.find("maintainer") is not None and not root.find("maintainer").get("email"):
        fail(path, "<maintainer> has no email")
    if texts("buildtool_depend") != ["ament_cmake", "rosidl_default_generators"]:
        fail(path, f"buildtool_depend {texts('buildtool_depend')}")
    if "rosidl_default_runtime" not in texts("exec_depend"):
        fail(path, "no exec_depend rosidl_default_runtime")
    if texts("member_of_group") != ["rosidl_interface_packages"]:
        fail(path, "not a member_of_group rosidl_interface_packages")
    if root.findtext("export/build_type") != "ament_cmake":
        fail(path, "export build_type is not ament_cmake")
    declared = set(texts("depend")) | (set(texts("build_depend")) & set(texts("exec_depend")))
    if declared != depends:
        fail(path, f"depends {sorted(declared)} are not the packages the .msg use "
                   f"{sorted(depends)}")


def check_cmake(path, package, msgs, depends):
    with open(path, encoding="utf-8") as f:
        text = re.sub(r"#.*", "", f.read())
    if not re.search(rf"\bproject\(\s*{package}\s*\)", text):
        fail(path, f"no project({package})")
    for dep in ["ament_cmake", "rosidl_default_generators"] + sorted(depends):
        if not re.search(rf"\bfind_package\(\s*{dep}\s+REQUIRED\s*\)", text):
            fail(path, f"no find_package({dep} REQUIRED)")
    m = re.search(r"rosidl_generate_interfaces\(\s*\$\{PROJECT_NAME\}(.*?)\)", text, re.S)
    if not m:
        fail(path, "no rosidl_generate_interfaces(${PROJECT_NAME} ...)")
        return
    args = m.group(1).split()
    listed = [a.strip('"') for a in args if a.strip('"').startswith("msg/")]
    if sorted(listed) != sorted(f"msg/{n}.msg" for n in msgs):
        fail(path, f"rosidl_generate_interfaces lists {listed}, the package has {sorted(msgs)}")
    deps = args[args.index("DEPENDENCIES") + 1:] if "DEPENDENCIES" in args else []
    if set(deps) != depends:
        fail(path, f"DEPENDENCIES {deps} are not {sorted(depends)}")
    if "ament_package()" not in text:
        fail(path, "no ament_package()")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--idl-root", required=True)
    parser.add_argument("--package-dir", required=True)
    parser.add_argument("--msg-dir", required=True)
    parser.add_argument("--package", default="pasillo")
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    if not PACKAGE_NAME.match(args.package):
        fail(args.package, "package name is not lower snake case")
    own, used = [], set()
    for rel in args.files:
        for (pkg, name), (members, constants) in idl_structs(
                os.path.join(args.idl_root, rel)).items():
            where = f"{rel}: {pkg}/{name}"
            if pkg == args.package:
                own.append(name)
                msg = os.path.join(args.package_dir, "msg", name + ".msg")
            else:
                msg = os.path.join(args.msg_dir, pkg, "msg", name + ".msg")
            deps = check_struct(where, pkg, name, members, constants, msg)
            if pkg == args.package and deps:
                used |= deps
    present = sorted(f[:-4] for f in os.listdir(os.path.join(args.package_dir, "msg"))
                     if f.endswith(".msg"))
    if present != sorted(own):
        fail(args.package_dir, f"msg/ holds {present}, the IDL's {args.package} types are "
                               f"{sorted(own)}")
    depends = used - {args.package}
    check_package_xml(os.path.join(args.package_dir, "package.xml"), args.package, depends)
    check_cmake(os.path.join(args.package_dir, "CMakeLists.txt"), args.package, own, depends)
    for line in failures:
        print(line)
    print(f"check_ros2_package: {len(own)} {args.package} types, depends {sorted(depends)}, "
          f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
