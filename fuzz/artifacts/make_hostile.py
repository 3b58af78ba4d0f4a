#!/usr/bin/env python3
"""Writes the hand-built hostile inputs of fuzz/README.md ("Findings") into
fuzz/artifacts/<target>/generated/: inputs too large to keep in the repo (deep nesting,
quadratic-time scenes). Usage: python3 fuzz/artifacts/make_hostile.py [DEPTH]

Replay one with the fuzz binary, e.g. (in fuzz/)
  target/x86_64-unknown-linux-gnu/release/pov -rss_limit_mb=2048 -timeout=10 FILE
or with the CLI: `spektral info FILE`.
"""
import os
import random
import sys

here = os.path.dirname(os.path.abspath(__file__))
depth = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
cam = "camera { location <0,0,-5> look_at 0 }\n"


def write(target, name, text):
    d = os.path.join(here, target, "generated")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "w") as f:
        f.write(text)


# F2: Mitsuba element nesting -> stack overflow in xml::Ctx::process (release CLI: ~7000).
write("mitsuba_xml", "stack-overflow-nesting.xml",
      '<scene version="3.0.0">' + "<a>" * depth + "</a>" * depth + "</scene>")

# F4: Span::from_offset rescans the text from byte 0 for every element and attribute:
# 20000 shapes take ~30 s, 60000 ~280 s in the release CLI (quadratic).
write("mitsuba_xml", "quadratic-spans-20000.xml",
      '<scene version="3.0.0">\n' + '<shape type="sphere"/>\n' * 20000 + "</scene>\n")
random.seed(1)
write("mitsuba_xml", "quadratic-spans-spread-20000.xml",
      '<scene version="3.0.0">\n' + "".join(
          '<shape type="sphere"><point name="center" x="%.3f" y="%.3f" z="%.3f"/></shape>\n'
          % tuple(random.uniform(-100, 100) for _ in range(3)) for _ in range(20000))
      + "</scene>\n")

# F6: POV grammar recursion without a depth limit -> stack overflow
# (release CLI: parentheses between 2000 and 5000 deep).
write("pov", "stack-overflow-parens.pov", cam + "#declare X = " + "(" * depth + "1" + ")" * depth + ";\n")
write("pov", "stack-overflow-unary.pov", cam + "#declare X = " + "-" * (5 * depth) + "1;\n")
write("pov", "stack-overflow-vectors.pov", cam + "#declare X = " + "<" * depth + "1" + ">" * depth + ";\n")
write("pov", "stack-overflow-unions.pov", cam + "union { " * depth + "sphere { 0, 1 }" + " }" * depth + "\n")
