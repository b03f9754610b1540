"""Every message and service of ros2/eyeplant_interfaces has the fields, in order and of the same types, of its
struct in idl/eyeplant.idl (the wire test exercises the plan, step and status types on the wire; this holds every one,
the robot's command, control and trajectory too). A nested type compares by its name without module and underscore;
a service's rmw_cyclonedds header (guid, seq) stands for the IDL's RequestHeader. Usage: interfaces_mirror_idl.py
IDL PACKAGE_DIR; exits 1 naming each difference."""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(__file__))
from rosidl_wire_idl import fields  # noqa: E402


def normalize(t):
    t = re.sub(r"\b\w+::(srv|msg)::dds_::", "", t)
    return re.sub(r"\b([A-Z]\w*?)_\b", r"\1", t)  # Vec3_ -> Vec3 (ROS message names carry no underscore)


def idl_structs(text):
    text = re.sub(r"//[^\n]*", "", text)
    out = {}
    for m in re.finditer(r"struct\s+(\w+)\s*\{(.*?)\};", text, re.S):
        members = []
        for decl in m.group(2).split(";"):
            decl = re.sub(r"@key\s+", "", decl).strip()
            if not decl:
                continue
            for part in decl.split(";"):
                mm = re.fullmatch(r"(.+?)\s+(\w+)(\[\d+\])?", part.strip(), re.S)
                members.append((normalize(" ".join(mm.group(1).split())), mm.group(2), mm.group(3) or ""))
        out[m.group(1)] = members
    return out


def main(idl_path, package_dir):
    ours = idl_structs(open(idl_path).read())
    package = os.path.basename(os.path.normpath(package_dir))
    header = ours.pop("RequestHeader")
    problems = []

    def compare(label, ros, idl):
        ros = [(normalize(t), n, s) for t, n, s in ros]
        if len(ros) != len(idl):
            problems.append(f"{label}: {len(ros)} fields in ROS 2, {len(idl)} in the IDL")
        for a, b in zip(ros, idl):
            if a != b:
                problems.append(f"{label}: ROS 2 has {a[0]} {a[1]}{a[2]}, the IDL {b[0]} {b[1]}{b[2]}")

    for f in sorted(os.listdir(os.path.join(package_dir, "msg"))):
        name = f[:-4]
        idl = ours.get(name + "_", ours.get(name))
        if idl is None:
            problems.append(f"msg/{f}: no struct {name}_ or {name} in the IDL")
            continue
        compare(f"msg/{f}", fields(open(os.path.join(package_dir, "msg", f)).read().splitlines(), package), idl)
    for f in sorted(os.listdir(os.path.join(package_dir, "srv"))):
        name = f[:-4]
        request, response = open(os.path.join(package_dir, "srv", f)).read().split("\n---\n")
        for part, text in (("Request", request), ("Response", response)):
            idl = ours.get(f"{name}_{part}_")
            if idl is None or idl[0][0] != "RequestHeader":
                problems.append(f"srv/{f}: no struct {name}_{part}_ starting with its RequestHeader in the IDL")
                continue
            header_types = [t for t, _, _ in header]
            if header_types != ["unsigned long long", "long long"]:
                problems.append(f"the IDL's RequestHeader is {header_types}, not rmw_cyclonedds' (uint64 guid, int64 seq)")
            compare(f"srv/{f} {part.lower()}", fields(text.splitlines(), package), idl[1:])
    for p in problems:
        print(p)
    if problems:
        sys.exit(1)
    print(f"{package}: every message and service mirrors {os.path.basename(idl_path)}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
