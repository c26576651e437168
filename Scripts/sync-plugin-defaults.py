#!/usr/bin/env python3
"""Writes the C++ defaults into Plugin/MeshSeg.xml's default_values.

The defaults of the MeshSeg filters live in the C++ core (and the filters read
them from there). This rewrites every single-valued property's
default_values in the plugin's server-manager XML from a freshly constructed
filter's Get<Name>(), so that the GUI shows the C++ defaults. The test
MeshSegParaView-ProxyDefaults fails when the two differ.

  PYTHONPATH=build/lib/python3/dist-packages python3 Scripts/sync-plugin-defaults.py
"""
import os
import re
import sys

import meshseg

path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin", "MeshSeg.xml")
text = open(path).read()
out = []
pos = 0
changed = 0
for proxy in re.finditer(r'<SourceProxy name="[^"]*"[^>]*?\sclass="(vtkMeshSeg\w+)".*?</SourceProxy>', text, re.S):
    cls = getattr(meshseg, proxy.group(1), None)
    if cls is None:
        continue
    obj = cls()
    body = proxy.group(0)

    def fix(m):
        global changed
        tag = m.group(0)
        command = re.search(r'command="Set(\w+)"', tag)
        if not command or 'number_of_elements="1"' not in tag or "repeat_command" in tag:
            return tag
        getter = getattr(obj, "Get" + command.group(1), None)
        if getter is None:
            return tag
        value = getter()
        if isinstance(value, bool):
            value = int(value)
        text_value = repr(value) if isinstance(value, float) else str(value)
        new = re.sub(r'default_values="[^"]*"', 'default_values="%s"' % text_value, tag)
        changed += new != tag
        return new

    body = re.sub(r"<(Int|Double|String)VectorProperty\b[^>]*>", fix, body)
    out.append(text[pos:proxy.start()])
    out.append(body)
    pos = proxy.end()
out.append(text[pos:])
open(path, "w").write("".join(out))
print("%s: %d default(s) updated" % (os.path.relpath(path), changed), file=sys.stderr)
