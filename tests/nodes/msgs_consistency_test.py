#!/usr/bin/env python3
"""Checks that msgs/ros, msgs/lcm and msgs/dds describe the same messages.

Parses the three definition sets (ROS 1 .msg, LCM .lcm, Fast DDS .idl) into one model
{type: {fields: [(name, base type, array)], consts: {name: value}, units: {field: tag}}} and
requires, for every message type reachable from the topic table of system.md:
  * the same set of types;
  * the same fields in the same order with the same canonical types and array shapes;
  * the same constants (name and value);
  * a unit tag "[...]" in the comment of every field of the LCM and DDS sets and of the custom
    ROS messages, and the same tag for the same field in every set that has one (the standard
    ROS messages from Debian are not ours to annotate).
Type rules: ROS `byte` = int8, `char` = uint8, the built-in `time` = struct Time {uint32 sec,
uint32 nsec}; LCM has no unsigned types, so uint16/32/64 are carried as int16/32/64_t (uint8 as
`byte`) and LCM's array length fields are not fields of the message. Pure Python, no ROS modules:
any python3 will do.

Usage: msgs_consistency_test.py <msgs dir> [<ros share dir>]   (exit 0 = consistent)
       msgs_consistency_test.py --self-test <msgs dir> [<ros share dir>]
"""
import copy
import os
import re
import sys

UNIT_RE = re.compile(r"\[([^\]]*)\]")

# Entry points: the types named in the topic table of system.md.
ROS_ROOTS = ["sensor_msgs/Imu", "sensor_msgs/FluidPressure", "diagnostic_msgs/DiagnosticArray",
             "rosgraph_msgs/Clock"]
ROS_PRIMITIVES = {
    "bool": "bool", "int8": "int8", "uint8": "uint8", "int16": "int16", "uint16": "uint16",
    "int32": "int32", "uint32": "uint32", "int64": "int64", "uint64": "uint64",
    "float32": "float32", "float64": "float64", "string": "string", "byte": "int8",
    "char": "uint8",
}
LCM_PRIMITIVES = {
    "int8_t": "int8", "int16_t": "int16", "int32_t": "int32", "int64_t": "int64",
    "float": "float32", "double": "float64", "string": "string", "boolean": "bool",
    "byte": "uint8",
}
IDL_PRIMITIVES = {
    "boolean": "bool", "octet": "uint8", "int8": "int8", "uint8": "uint8", "short": "int16",
    "unsigned short": "uint16", "long": "int32", "unsigned long": "uint32",
    "long long": "int64", "unsigned long long": "uint64", "int16": "int16", "uint16": "uint16",
    "int32": "int32", "uint32": "uint32", "int64": "int64", "uint64": "uint64",
    "float": "float32", "double": "float64", "string": "string",
}
# Messages built into ROS 1 that have no .msg file on this machine.
ROS_BUILTIN_MSGS = {
    "Time": "uint32 sec  # [s]\nuint32 nsec  # [ns]\n",
    "rosgraph_msgs/Clock": "time clock\n",
}


def new_type():
    return {"fields": [], "consts": {}, "units": {}}


def unit_of(comment):
    m = UNIT_RE.search(comment or "")
    return m.group(1).strip() if m else None


def parse_int(text):
    return int(text.strip().rstrip("uUlL"), 0)


# ---------------------------------------------------------------- ROS 1
def ros_text(full, msgs_dir, share_dir):
    if full in ROS_BUILTIN_MSGS:
        return ROS_BUILTIN_MSGS[full], False
    pkg, name = full.split("/")
    if pkg == "holdwatch_msgs":
        return open(os.path.join(msgs_dir, "ros", "msg", name + ".msg")).read(), True
    path = os.path.join(share_dir, pkg, "msg", name + ".msg")
    if os.path.exists(path):
        return open(path).read(), False
    if full in ROS_BUILTIN_MSGS:
        return ROS_BUILTIN_MSGS[full], False
    raise SystemExit(f"ROS message {full} not found at {path}")


def parse_ros(msgs_dir, share_dir):
    custom = sorted(f[:-4] for f in os.listdir(os.path.join(msgs_dir, "ros", "msg"))
                    if f.endswith(".msg"))
    todo = ["holdwatch_msgs/" + c for c in custom] + ROS_ROOTS
    model, ours, seen = {}, set(), set()
    while todo:
        full = todo.pop(0)
        if full in seen:
            continue
        seen.add(full)
        short = full.split("/")[-1]
        pkg = full.split("/")[0] if "/" in full else ""
        text, is_ours = ros_text(full, msgs_dir, share_dir)
        if is_ours:
            ours.add(short)
        t = new_type()
        for raw in text.splitlines():
            line, _, comment = raw.partition("#")
            line = line.strip()
            if not line:
                continue
            m = re.match(r"^(\S+)\s+(\w+)\s*=\s*(.+)$", line)
            if m:
                t["consts"][m.group(2)] = parse_int(m.group(3))
                continue
            typ, fname = line.split()
            array = None
            am = re.match(r"^(.*)\[(\d*)\]$", typ)
            if am:
                typ, array = am.group(1), "[" + am.group(2) + "]"
            if typ in ROS_PRIMITIVES:
                base = ROS_PRIMITIVES[typ]
            elif typ in ("time", "duration"):
                base = "Time" if typ == "time" else "Duration"
                todo.append("Time")
            else:
                if typ == "Header":
                    dep = "std_msgs/Header"
                elif "/" in typ:
                    dep = typ
                else:
                    dep = pkg + "/" + typ
                base = dep.split("/")[-1]
                todo.append(dep)
            t["fields"].append((fname, base, array))
            t["units"][fname] = unit_of(comment)
        model[short] = t
    return model, ours


# ---------------------------------------------------------------- LCM
def parse_lcm(msgs_dir):
    model = {}
    lcm_dir = os.path.join(msgs_dir, "lcm")
    for fn in sorted(os.listdir(lcm_dir)):
        if not fn.endswith(".lcm"):
            continue
        current, lengths = None, set()
        for raw in open(os.path.join(lcm_dir, fn)):
            line, _, comment = raw.partition("//")
            line = line.strip()
            m = re.match(r"^struct\s+(\w+)", line)
            if m:
                current = model.setdefault(m.group(1), new_type())
                lengths = set()
                continue
            if current is None or not line.endswith(";"):
                if line.startswith("}") and current is not None:
                    current["fields"] = [f for f in current["fields"] if f[0] not in lengths]
                    for name in lengths:
                        current["units"].pop(name, None)
                    current = None
                continue
            line = line[:-1].strip()
            m = re.match(r"^const\s+\S+\s+(\w+)\s*=\s*(.+)$", line)
            if m:
                current["consts"][m.group(1)] = parse_int(m.group(2))
                continue
            m = re.match(r"^([\w.]+)\s+(\w+)\s*(?:\[\s*(\w+)\s*\])?$", line)
            if not m:
                raise SystemExit(f"{fn}: cannot parse '{raw.strip()}'")
            typ, fname, dim = m.groups()
            array = None
            if dim is not None:
                if dim.isdigit():
                    array = "[" + dim + "]"
                else:
                    array = "[]"
                    lengths.add(dim)
            base = LCM_PRIMITIVES.get(typ, typ.split(".")[-1])
            current["fields"].append((fname, base, array))
            current["units"][fname] = unit_of(comment)
    return model


# ---------------------------------------------------------------- IDL
def parse_idl(msgs_dir):
    model, stack, current = {}, [], None
    for fn in sorted(os.listdir(os.path.join(msgs_dir, "dds"))):
        if not fn.endswith(".idl"):
            continue
        for raw in open(os.path.join(msgs_dir, "dds", fn)):
            line, _, comment = raw.partition("//")
            line = line.strip()
            if not line:
                continue
            m = re.match(r"^module\s+(\w+)\s*\{$", line)
            if m:
                stack.append(("module", m.group(1)))
                continue
            m = re.match(r"^struct\s+(\w+)\s*\{$", line)
            if m:
                current = model.setdefault(m.group(1), new_type())
                stack.append(("struct", m.group(1)))
                continue
            if line == "};":
                kind, _ = stack.pop()
                if kind == "struct":
                    current = None
                continue
            m = re.match(r"^const\s+.+?\s+(\w+)\s*=\s*(.+);$", line)
            if m:
                mod = stack[-1][1]
                if not mod.endswith("_Constants"):
                    raise SystemExit(f"{fn}: constant outside a <Type>_Constants module: {line}")
                owner = model.setdefault(mod[: -len("_Constants")], new_type())
                owner["consts"][m.group(1)] = parse_int(m.group(2))
                continue
            if current is None:
                raise SystemExit(f"{fn}: cannot parse '{raw.strip()}'")
            m = re.match(r"^sequence\s*<\s*([\w:]+)\s*>\s+(\w+);$", line)
            if m:
                typ, fname, array = m.group(1), m.group(2), "[]"
            else:
                m = re.match(r"^([\w: ]+?)\s+(\w+)\s*(?:\[\s*(\d+)\s*\])?;$", line)
                if not m:
                    raise SystemExit(f"{fn}: cannot parse '{raw.strip()}'")
                typ, fname, dim = m.groups()
                array = "[" + dim + "]" if dim else None
            base = IDL_PRIMITIVES.get(typ, typ.split("::")[-1])
            current["fields"].append((fname, base, array))
            current["units"][fname] = unit_of(comment)
    return model


# ---------------------------------------------------------------- comparison
def lcm_view(base):
    return {"uint16": "int16", "uint32": "int32", "uint64": "int64"}.get(base, base)


def compare(ros, ours, lcm, idl):
    errors = []
    sets = {"ros": set(ros), "lcm": set(lcm), "dds": set(idl)}
    for name, s in sets.items():
        for other, o in sets.items():
            for missing in sorted(o - s):
                errors.append(f"type {missing}: defined for {other} but not for {name}")
    for tname in sorted(sets["ros"] & sets["lcm"] & sets["dds"]):
        r, l, d = ros[tname], lcm[tname], idl[tname]
        rf = [(n, b, a) for n, b, a in r["fields"]]
        lf_expected = [(n, lcm_view(b), a) for n, b, a in rf]
        if rf != d["fields"]:
            errors.append(f"{tname}: fields differ ros {rf} vs dds {d['fields']}")
        if lf_expected != l["fields"]:
            errors.append(f"{tname}: fields differ ros {lf_expected} (LCM view) vs lcm {l['fields']}")
        for src, t in (("lcm", l), ("dds", d)):
            if t["consts"] != r["consts"]:
                errors.append(f"{tname}: constants differ ros {r['consts']} vs {src} {t['consts']}")
        annotated = [("lcm", l), ("dds", d)] + ([("ros", r)] if tname in ours else [])
        for src, t in annotated:
            for fname, unit in t["units"].items():
                if unit is None:
                    errors.append(f"{tname}.{fname}: no unit tag [..] in the {src} definition")
        for fname, _, _ in rf:
            tags = {src: t["units"].get(fname) for src, t in annotated}
            if len(set(tags.values())) > 1:
                errors.append(f"{tname}.{fname}: unit tags differ {tags}")
    return errors


def load(msgs_dir, share_dir):
    ros, ours = parse_ros(msgs_dir, share_dir)
    return ros, ours, parse_lcm(msgs_dir), parse_idl(msgs_dir)


def self_test(msgs_dir, share_dir):
    ros, ours, lcm, idl = load(msgs_dir, share_dir)
    assert not compare(ros, ours, lcm, idl), "the shipped definitions must be consistent"

    def mutated(fn):
        l2, d2 = copy.deepcopy(lcm), copy.deepcopy(idl)
        fn(l2, d2)
        return compare(ros, ours, l2, d2)

    def set_field(t, i, **kw):
        n, b, a = t["fields"][i]
        t["fields"][i] = (kw.get("n", n), kw.get("b", b), kw.get("a", a))

    cases = {
        "wrong type": lambda l, d: set_field(d["CargoState"], 1, b="float64"),
        "renamed field": lambda l, d: set_field(l["Truth"], 1, n="roll_rad"),
        "dropped field": lambda l, d: d["StabilityWarning"]["fields"].pop(),
        "array shape": lambda l, d: set_field(l["Imu"], 2, a="[]"),
        "missing type": lambda l, d: d.pop("HoldTruth"),
        "constant value": lambda l, d: l["StabilityAck"]["consts"].update(COMMAND_SILENCE=7),
        "unit tag": lambda l, d: d["CargoForecast"]["units"].update(horizon="ms"),
        "missing unit": lambda l, d: l["FluidPressure"]["units"].update(variance=None),
    }
    for label, fn in cases.items():
        errs = mutated(fn)
        assert errs, f"self-test: a '{label}' mismatch was not detected"
        print(f"self-test: '{label}' detected: {errs[0]}")
    print(f"self-test: all {len(cases)} mismatch kinds detected")


def main(argv):
    selftest = "--self-test" in argv
    args = [a for a in argv[1:] if a != "--self-test"]
    if not args:
        print(__doc__)
        return 2
    msgs_dir = args[0]
    share_dir = args[1] if len(args) > 1 else "/usr/share"
    if selftest:
        self_test(msgs_dir, share_dir)
        return 0
    ros, ours, lcm, idl = load(msgs_dir, share_dir)
    errors = compare(ros, ours, lcm, idl)
    for e in errors:
        print("MISMATCH:", e)
    if errors:
        return 1
    nfields = sum(len(t["fields"]) for t in ros.values())
    print(f"msgs consistent: {len(ros)} types, {nfields} fields, ros/lcm/dds agree "
          f"(custom: {', '.join(sorted(ours))})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
