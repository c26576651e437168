"""Every default and range the documentation's property tables state is the
C++ one.

Reads the tables of Documentation/Filters.md (a section per class, headed
"## ... (`vtkMeshSegX`)"; rows "| `Property` | default | range | ...") and
compares each row with a newly constructed filter: Get<Property>() for the
default (on/off, an enumeration name such as `HEAT`, a number or a quoted
string) and Get<Property>MinValue/MaxValue() for a range "a–b" or "≥ a". The
section of the abstract vtkMeshSegMeshAlgorithm is checked on every filter.

Then the headers: each property a step filter declares with a macro of
vtkMeshSegPropertyMacros.h, documented with "Default X." in the comment
before it, has X as its default (on/off, an enumeration name or a number).
"""
import math
import os
import re
import sys

import meshseg

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
page = os.path.join(root, "Documentation", "Filters.md")
filters = ["vtkMeshSegGeodesicDistance", "vtkMeshSegCurvatures", "vtkMeshSegFeaturePoints",
           "vtkMeshSegSeedSelection", "vtkMeshSegSegmentation", "vtkMeshSegPointGuidedSegmentation"]

failures = []
checked = 0
tables = 0


def same(a, b):
    return abs(float(a) - float(b)) <= 1e-12 * max(1.0, abs(float(a)))


def check_row(cls_name, obj, prop, default, limits):
    global checked
    getter = getattr(obj, "Get" + prop, None)
    if getter is None:
        failures.append("%s has no Get%s (documented)" % (cls_name, prop))
        return
    value = getter()
    if default in ("on", "off"):
        ok = bool(value) == (default == "on")
    elif re.fullmatch(r"`[A-Z_]+`", default):
        ok = value == getattr(obj, default.strip("`"))
    elif default.startswith('"'):
        ok = value == default.strip('"')
    else:
        ok = same(value, default)
    if not ok:
        failures.append("%s.%s: documented default %s, C++ %r" % (cls_name, prop, default, value))
    checked += 1
    if limits:
        lo = getattr(obj, "Get%sMinValue" % prop, None)
        hi = getattr(obj, "Get%sMaxValue" % prop, None)
        if lo is None or hi is None:
            failures.append("%s.%s: documented range %s, no clamp in C++" % (cls_name, prop, limits))
            return
        m = re.fullmatch(r"(-?[\d.e+]+)–(-?[\d.e+]+)", limits)
        if m:
            ok = same(lo(), m.group(1)) and same(hi(), m.group(2))
        else:
            m = re.fullmatch(r"≥ (-?[\d.e+]+)", limits)
            # No upper bound: VTK_DOUBLE_MAX, or VTK_INT_MAX for an integer.
            ok = bool(m) and same(lo(), m.group(1)) and (hi() > 1e100 or hi() == 2**31 - 1)
        if not ok:
            failures.append("%s.%s: documented range %s, C++ %r to %r" % (cls_name, prop, limits, lo(), hi()))
        checked += 1


section = None
columns = None
with open(page, encoding="utf-8") as f:
    for line in f:
        heading = re.match(r"## .*`(vtkMeshSeg\w+)`\)", line)
        if heading:
            section = heading.group(1)
            continue
        if section is None or not line.startswith("|"):
            columns = None if not line.startswith("|") else columns
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0] == "property":
            columns = cells
            tables += 1
            continue
        if columns is None or not re.fullmatch(r"`\w+`", cells[0]):
            continue
        prop = cells[0].strip("`")
        default = cells[columns.index("default")]
        limits = cells[columns.index("range")] if "range" in columns else ""
        targets = filters if section == "vtkMeshSegMeshAlgorithm" else [section]
        for name in targets:
            check_row(name, getattr(meshseg, name)(), prop, default, limits)

print("checked %d documented defaults and ranges in %d tables" % (checked, tables))
assert tables >= 8, tables
assert checked >= 110, checked

# The defaults the headers state.
header_checks = 0
declaration = re.compile(r"/\*\*((?:(?!\*/).)*)\*/\s*vtkMeshSeg(\w+?)Property\((\w*)\);", re.S)
for name in filters:
    with open(os.path.join(root, "Filters", name + ".h"), encoding="utf-8") as f:
        text = f.read()
    for comment, macro, argument in declaration.findall(text):
        stated = re.findall(r"Default (on|off|[A-Z_]{3,}|-?[\d.]+(?:e[+-]?\d+)?)[.,;)]", " ".join(comment.split()))
        if len(stated) != 1:
            continue
        check_row(name, getattr(meshseg, name)(), argument or macro, stated[0].rstrip(".") if stated[0][0].isdigit()
                  else ("`%s`" % stated[0] if stated[0].isupper() else stated[0]), "")
        header_checks += 1
print("checked %d defaults stated in the headers" % header_checks)
assert header_checks >= 20, header_checks
if failures:
    print("\n".join(failures))
    sys.exit(1)
