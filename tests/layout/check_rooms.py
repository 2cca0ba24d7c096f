#!/usr/bin/env python3
"""The plugin's rooms point down: every `#include "room/..."` in plugin/src names the file's own
room or one below it, in the order docs/layout.md's `rooms:` line gives (bottom first), and
inside render/ the same for its sub-rooms (`rooms render:`); a room the order does not name, or
an include upward, fails naming the file and line."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1]).resolve()
line = re.search(r"<!-- rooms: ([^>]*) -->", (root / "docs" / "layout.md").read_text())
order = line.group(1).split()
rank = {room: k for k, room in enumerate(order)}
rank["codecs"] = rank["image"] + 0.5  # a module of its own, above image
src = root / "plugin" / "src"
problems = []
rooms = sorted(p.name for p in src.iterdir() if p.is_dir())
for room in rooms:
    if room not in rank:
        problems.append(f"plugin/src/{room}/ is not in docs/layout.md's order")
for path in sorted(src.rglob("*")):
    if path.suffix not in (".h", ".cpp", ".c", ".def") or not path.is_file():
        continue
    room = path.relative_to(src).parts[0]
    for n, text in enumerate(path.read_text(encoding="utf-8").split("\n"), 1):
        m = re.match(r'\s*#\s*include\s+"([a-z_]+)/', text)
        if not m:
            continue
        target = m.group(1)
        if target not in rank:
            problems.append(f"{path.relative_to(root)}:{n}: includes from unknown room {target}/")
        elif room in rank and rank[target] > rank[room]:
            problems.append(f"{path.relative_to(root)}:{n}: {room}/ includes {target}/, above it")
# Inside render/: its sub-rooms in the order of the `rooms render:` line ("." for the files of
# render/ itself, which sit on top).
inner = re.search(r"<!-- rooms render: ([^>]*) -->", (root / "docs" / "layout.md").read_text())
inner_order = inner.group(1).split()
inner_rank = {room: k for k, room in enumerate(inner_order)}
render = src / "render"
for sub in sorted(p.name for p in render.iterdir() if p.is_dir()):
    if sub not in inner_rank:
        problems.append(f"plugin/src/render/{sub}/ is not in docs/layout.md's render order")
for path in sorted(render.rglob("*")):
    if path.suffix not in (".h", ".cpp") or not path.is_file():
        continue
    parts = path.relative_to(render).parts
    here = parts[0] if len(parts) > 1 else "."
    for n, text in enumerate(path.read_text(encoding="utf-8").split("\n"), 1):
        m = re.match(r'\s*#\s*include\s+"render/([a-z_]+\.h|[a-z_]+)/?', text)
        if not m:
            continue
        target = "." if m.group(1).endswith(".h") else m.group(1)
        if target in inner_rank and here in inner_rank and inner_rank[target] > inner_rank[here]:
            problems.append(f"{path.relative_to(root)}:{n}: render/{here}/ includes "
                            f"render/{target}/, above it")
if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"{len(rooms)} rooms, every include pointing down: " + " < ".join(order))
print("render/: " + " < ".join(inner_order))
