#!/usr/bin/env python3
"""Print the FMU's variables as a Markdown table (the README's table is this output), from
modelDescription/modelDescription.xml. Arrays are folded: lp.node[1..14].ux."""
import os
import re
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    tree = ET.parse(os.path.join(ROOT, "modelDescription", "modelDescription.xml"))
    groups = {}
    order = []
    for sv in tree.getroot().find("ModelVariables"):
        name = sv.get("name")
        ty = sv[0]
        m = re.match(r"^(.*?)\[(\d+)\](.*)$", name)
        key = (m.group(1), m.group(3)) if m else (name, None)
        idx = int(m.group(2)) if m else None
        if key not in groups:
            order.append(key)
            desc = sv.get("description", "")
            if m:
                desc = re.sub(r"\b(node|disc|bearing) \d+\b", r"\1 i", desc)
                desc = re.sub(r" \([^)]*\)", "", desc)
            groups[key] = dict(idx=[], causality=sv.get("causality"), variability=sv.get("variability", ""),
                               type=ty.tag, unit=ty.get("unit", ""), display=ty.get("displayUnit", ""),
                               start=ty.get("start", ""), desc=desc)
        if idx is not None:
            groups[key]["idx"].append(idx)
    print("| variable | causality | type | unit (display) | start | description |")
    print("|---|---|---|---|---|---|")
    for key in order:
        g = groups[key]
        base, rest = key
        name = base if rest is None else f"{base}[{min(g['idx'])}..{max(g['idx'])}]{rest}"
        if rest is not None and len(g["idx"]) == 1:
            name = f"{base}[{g['idx'][0]}]{rest}"
        unit = g["unit"] + (f" ({g['display']})" if g["display"] else "")
        caus = g["causality"] + (f", {g['variability']}" if g["causality"] == "parameter" else "")
        start = g["start"] if rest is None or len(g["idx"]) == 1 else ("per item" if g["start"] else "")
        print(f"| `{name}` | {caus} | {g['type']} | {unit} | {start} | {g['desc']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
