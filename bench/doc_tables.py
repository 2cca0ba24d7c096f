#!/usr/bin/env python3
"""The docs' benchmark tables (Markdown), generated from dlls-bench's CSV files.
Usage: bench/doc_tables.py --update   regenerates every table marked in README.md and docs/*.md
       bench/doc_tables.py --check    fails when a marked table differs from its CSVs
       bench/doc_tables.py --NAME CSV...   prints one table (NAME: levels bench.csv regions.csv;
                                           gestures, drags bench.csv; process, lights, glass,
                                           scaling, objects, objects-memory, relief,
                                           relief-error: their CSV)
A marked table in a page:  <!-- table: NAME docs/a.csv [docs/b.csv] -->...<!-- /table -->"""
import contextlib
import csv
import io
import pathlib
import re
import sys


def load(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fmt_ms(v):
    v = float(v)
    return f"{v:.0f}" if v >= 100 else f"{v:.1f}" if v >= 10 else f"{v:.2f}"


def num(v):
    return "—" if v in ("", None) else f"{float(v):.4f}"


def pct(v):
    return "—" if v in ("", None) else f"{100 * float(v):.2f} %"


def objects_table(table):
    """One row per document and object count: each level's time (and its ratio to one object),
    the drag frame, and the whole process at final beside rsvg-convert of the same SVG."""
    print("| document | light | objects | draft ms | preview ms | final ms | drag ms (preview) "
          "| process final ms | peak MiB | rsvg-convert ms |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    keys = list(dict.fromkeys((r["kind"], r["light"], r["objects"]) for r in table))
    for kind, light, n in keys:
        mine = {r["quality"]: r for r in table
                if (r["kind"], r["light"], r["objects"]) == (kind, light, n)}

        def cell(q):
            r = mine.get(q)
            if not r:
                return "—"
            return f"{fmt_ms(r['ms_median'])} (×{float(r['ratio_to_one']):.2f})"
        final = mine.get("final", {})
        print(f"| {kind} | {light} | {int(n):,} | {cell('draft')} | {cell('preview')} | "
              f"{cell('final')} | {cell('drag-preview')} | "
              f"{fmt_ms(final['process_ms']) if final else '—'} | "
              f"{float(final['process_peak_mib']):.0f} | {fmt_ms(final['rsvg_ms'])} |")


def objects_memory_table(table):
    """Peak RSS of the whole dlls-demo process per level, and per output pixel."""
    print()
    print("| document | light | objects | draft MiB (B/px) | preview MiB (B/px) | final MiB (B/px) |")
    print("|---|---|---|---|---|---|")
    keys = list(dict.fromkeys((r["kind"], r["light"], r["objects"]) for r in table))
    for kind, light, n in keys:
        mine = {r["quality"]: r for r in table
                if (r["kind"], r["light"], r["objects"]) == (kind, light, n)}
        cells = []
        for q in ("draft", "preview", "final"):
            r = mine.get(q)
            if not r or not r["process_peak_mib"]:
                cells.append("—")
                continue
            mib = float(r["process_peak_mib"])
            per = mib * 1048576 / (int(r["width"]) * int(r["height"]))
            cells.append(f"{mib:.0f} ({per:.0f})")
        print(f"| {kind} | {light} | {int(n):,} | " + " | ".join(cells) + " |")


def levels_table(rows, regions):
    """Each level's time and error per scene, the progressive curve's first pass, the first
    at or below 1 % penumbra error and its last."""
    regions = {(r["scene"], r["method"], r["quality"], r["samples"]): r for r in regions}
    scenes = list(dict.fromkeys(r["scene"] for r in rows if r["scene"] != "-"))
    print("| scene | method | quality | spp | ms (median) | rel. RMSE | p99 abs | penumbra rel. RMSE | p99 lit | p99 umbra |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for scene in scenes:
        mine = [r for r in rows if r["scene"] == scene]
        pick = []
        for r in mine:
            m, q = r["method"], r["quality"]
            if m in ("dlls", "dlls-drag", "librsvg-art", "librsvg-fespotlight"):
                pick.append(r)
            elif m == "dlls-reference-spp" and r["samples"] == "256":
                pick.append(r)
        # The progressive curve: first pass, and the first pass at or below 1 % penumbra error.
        prog = [r for r in mine if r["method"] == "dlls-progressive"]
        if prog:
            pick.append(prog[0])
            for r in prog:
                reg = regions.get((scene, r["method"], r["quality"], r["samples"]))
                if reg and float(reg["penumbra_rel_rmse"]) <= 0.01:
                    pick.append(r)
                    break
            pick.append(prog[-1])
        seen = set()
        for r in pick:
            key = (r["method"], r["quality"], r["samples"])
            if key in seen:
                continue
            seen.add(key)
            reg = regions.get((scene, r["method"], r["quality"], r["samples"]), {})
            cells = [scene, r["method"], r["quality"], r["samples"], fmt_ms(r["ms_median"]),
                     pct(r["rel_rmse"]), num(r["p99_err"]), pct(reg.get("penumbra_rel_rmse", "")),
                     num(reg.get("p99_err_lit", "")), num(reg.get("p99_err_umbra", ""))]
            print("| " + " | ".join(cells) + " |")


def glance_table(rows):
    """The front page's: each sample's levels, time and error against the converged
    reference, 1920 x 1080."""
    print("| sample | draft | preview | final |")
    print("|---|---|---|---|")
    scenes = list(dict.fromkeys(r["scene"] for r in rows if r["scene"] != "-"))
    for scene in scenes:
        cells = []
        for q in ("draft", "preview", "final"):
            r = next((r for r in rows if r["scene"] == scene and r["method"] == "dlls"
                      and r["quality"] == q), None)
            cells.append(f"{fmt_ms(r['ms_median'])} ms, {pct(r['rel_rmse'])}" if r else "—")
        print(f"| {scene} | " + " | ".join(cells) + " |")


def gestures_table(rows):
    """A gesture's frame per scene and kind of gesture."""
    scenes = list(dict.fromkeys(r["scene"] for r in rows if r["scene"] != "-"))
    gestures = [r for r in rows if r["method"] == "dlls-gesture"]
    kinds = list(dict.fromkeys(r["quality"] for r in gestures))
    print("| scene | " + " | ".join(kinds) + " |")
    print("|---|" + "---|" * len(kinds))
    for scene in scenes:
        cells = [next((fmt_ms(r["ms_median"]) for r in gestures
                       if r["scene"] == scene and r["quality"] == k), "—") for k in kinds]
        print(f"| {scene} | " + " | ".join(cells) + " |")


def drags_table(rows):
    drags(rows, list(dict.fromkeys(r["scene"] for r in rows if r["scene"] != "-")))


# Each table the docs show: its name in a docs marker, what it prints, from which CSVs.
TABLES = {
    "levels": (levels_table, 2),
    "glance": (glance_table, 1),
    "gestures": (gestures_table, 1),
    "drags": (drags_table, 1),
    "process": (lambda t: processes(t), 1),
    "lights": (lambda t: lights_table(t), 1),
    "glass": (lambda t: glass_table(t), 1),
    "scaling": (lambda t: scaling_table(t), 1),
    "objects": (lambda t: objects_table(t), 1),
    "objects-memory": (lambda t: objects_memory_table(t), 1),
    "relief": (lambda t: relief_table(t), 1),
    "relief-error": (lambda t: relief_error_table(t), 1),
}


def render(name, paths):
    """The Markdown of table `name` from the CSVs at `paths`."""
    function, count = TABLES[name]
    if len(paths) != count:
        raise SystemExit(f"table {name} takes {count} CSV file(s), got {paths}")
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        function(*[load(p) for p in paths])
    return out.getvalue().strip("\n") + "\n"


MARKER = re.compile(r"<!-- table: ([\w-]+) ([^>]*?) -->\n(.*?)<!-- /table -->", re.S)


def refresh(page, root):
    """The page with every marked table generated afresh from its CSVs (paths relative to the
    repository root)."""
    def one(m):
        name, paths = m.group(1), m.group(2).split()
        return (f"<!-- table: {name} {m.group(2)} -->\n" +
                render(name, [str(root / p) for p in paths]) + "<!-- /table -->")
    return MARKER.sub(one, page)


def main():
    args = sys.argv[1:]
    if args and args[0] in ("--update", "--check"):
        # Every marked table in the docs, regenerated (--update) or compared (--check: fails
        # naming the pages whose tables differ from what their CSVs give).
        root = pathlib.Path(__file__).resolve().parent.parent
        stale = []
        for page in [root / "README.md"] + sorted((root / "docs").glob("*.md")):
            text = page.read_text(encoding="utf-8")
            fresh = refresh(text, root)
            if fresh != text:
                stale.append(page.name)
                if args[0] == "--update":
                    page.write_text(fresh, encoding="utf-8")
        if args[0] == "--check" and stale:
            raise SystemExit("tables differ from their CSVs in " + ", ".join(stale) +
                             " (bench/doc_tables.py --update regenerates them)")
        return
    if len(args) >= 2 and args[0].lstrip("-") in TABLES:
        print(render(args[0].lstrip("-"), args[1:]), end="")
        return
    raise SystemExit(__doc__)


GLASS_ROWS = {
    "two-lights": ("stained-glass sample, 1920 × 1080, 2 lights", "tinted panes", "grey panes"),
    "many-lights-tinted": ("16 lamps, 256 × 192", "tinted squares", "opaque squares"),
    "many-lights-grey-glass": ("16 lamps, 256 × 192", "glass of one grey", "opaque squares"),
    "many-lights-tinted-vs-grey-glass": ("16 lamps, 256 × 192", "tinted squares",
                                         "glass of one grey"),
    "many-lights-regions": ("16 lamps, 256 × 192", "data-receives regions", "flat squares"),
}


def glass_table(table):
    """Coloured glass and per-light regions against their plain twins (dlls-bench --parts
    glass): each row's document, what it measures against what, and the ratio."""
    print()
    print("| scene | quality | measured | against | ms | ms | × |")
    print("|---|---|---|---|---|---|---|")
    for r in table:
        name = r["scene"].rsplit("-", 1)[0] if r["scene"][-1].isdigit() else r["scene"]
        count = r["scene"].rsplit("-", 1)[1] if name != r["scene"] else ""
        scene, measured, against = GLASS_ROWS.get(name, (name, "with", "without"))
        if count:
            measured, against = f"{count} {measured}", f"{count} {against}"
        quality = "drag frame (preview)" if r["quality"] == "drag-preview" else r["quality"]
        print(f"| {scene} | {quality} | {measured} | {against} | {fmt_ms(r['ms_tinted'])} | "
              f"{fmt_ms(r['ms_grey'])} | {float(r['ratio']):.2f} |")


RELIEF_PROFILES = {"round": "rounded bevel (round 4)", "dome": "dome",
                   "plane": "tilted plane (plane 0.2 30)"}


def relief_table(table):
    """Shaped tops against the same blocks flat (dlls-bench --parts relief): per profile, level
    and what is measured (the canvas, or the art lit at its tops), both times and the ratio."""
    print()
    print("| document | profile | quality | measured | shaped ms | flat ms | × |")
    print("|---|---|---|---|---|---|---|")
    for r in table:
        _, count, kind = r["scene"].split("-", 2)
        measured = "art lit at its tops" if r["composite"] == "light-art" else "canvas E"
        print(f"| {int(count):,} blocks, {r['width']} × {r['height']} | "
              f"{RELIEF_PROFILES.get(kind, kind)} | {r['quality']} | {measured} | "
              f"{fmt_ms(r['ms_profiled'])} | {fmt_ms(r['ms_flat'])} | {float(r['ratio']):.2f} |")


def relief_error_table(table):
    """Each level's error against the closed forms and exact solids (dlls-bench --parts
    relief): the worst over the case's measured points, in the units the case states."""
    cases = list(dict.fromkeys(r["case"] for r in table))
    levels = list(dict.fromkeys(r["quality"] for r in table))
    print("| case (yardstick) | " + " | ".join(levels) + " |")
    print("|---|" + "---|" * len(levels))
    for case in cases:
        rows = {r["quality"]: r for r in table if r["case"] == case}
        what = rows[levels[0]]["measure"]
        cells = []
        for q in levels:
            r = rows[q]
            cells.append(f"{float(r['error']):.2g} ({fmt_ms(r['ms'])} ms)")
        print(f"| {case}: {what} | " + " | ".join(cells) + " |")


def lights_table(table):
    print()
    print("| scene | quality | lights | ms (median) | × one light | × the lights rendered alone |")
    print("|---|---|---|---|---|---|")
    for r in table:
        alone = f"{float(r['ratio_to_alone']):.2f}" if r["ratio_to_alone"] else "—"
        quality = "drag frame (preview, one light moving)" if r["quality"] == "drag-preview" \
            else r["quality"]
        print(f"| {r['scene']} | {quality} | {r['lights']} | {fmt_ms(r['ms_median'])} | "
              f"{float(r['ratio_to_one']):.2f} | {alone} |")


def drags(rows, scenes):
    """Interactive frames at the view size, and the memory-bound floor measured alongside."""
    def ms(scene, method, quality):
        return next((float(r["ms_median"]) for r in rows if r["scene"] == scene
                     and r["method"] == method and r["quality"] == quality), None)
    if not any(r["method"] == "write-limit" for r in rows):
        return
    print()
    print("| scene | shadow drag, preview | shadow drag, draft | rect drag, draft | blur drag, draft | "
          "write limit | preview / write limit |")
    print("|---|---|---|---|---|---|---|")
    for scene in scenes:
        values = [ms(scene, "dlls-drag", "preview"), ms(scene, "dlls-drag", "draft"),
                  ms(scene, "dlls-drag-rect", "draft"), ms(scene, "dlls-drag-blur", "draft"),
                  ms(scene, "write-limit", "-")]
        if values[0] is None or values[4] is None:
            continue
        cells = [fmt_ms(v) if v is not None else "—" for v in values]
        print(f"| {scene} | " + " | ".join(cells) + f" | {values[0] / values[4]:.1f} |")


def processes(table):
    """Whole processes: dlls-demo render against rsvg-convert of the same SVG and crop."""
    load_row = next((r for r in table if r["quality"] == "load"), None)
    if load_row:
        print()
        print(f"Plugin load (dlopen + dlls_entry + instance, fresh process, median): "
              f"{float(load_row['dlls_ms']):.1f} ms")
    print()
    print("| scene | level | size | dlls-demo ms | rsvg-convert ms | ratio | dlls-demo peak MiB | "
          "bytes / pixel | rsvg-convert peak MiB |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in table:
        if r["quality"] == "load":
            continue
        rsvg = fmt_ms(r["rsvg_ms"]) if r["rsvg_ms"] else "—"
        ratio = f"{float(r['ratio']):.2f}" if r["ratio"] else "—"
        rsvg_mib = f"{float(r['rsvg_peak_mib']):.0f}" if r["rsvg_peak_mib"] else "—"
        print(f"| {r['scene']} | {r['quality']} | {r['width']} × {r['height']} | {fmt_ms(r['dlls_ms'])} | "
              f"{rsvg} | {ratio} | {float(r['dlls_peak_mib']):.0f} | {float(r['bytes_per_pixel']):.0f} | "
              f"{rsvg_mib} |")


def scaling_table(scaling):
    print()
    print("| view | Mpx | preview ms | preview ns/px | final ms | final ns/px |")
    print("|---|---|---|---|---|---|")
    sizes = list(dict.fromkeys((r["width"], r["height"]) for r in scaling))
    for w, h in sizes:
        p = next(r for r in scaling if (r["width"], r["height"]) == (w, h) and r["quality"] == "preview")
        f = next(r for r in scaling if (r["width"], r["height"]) == (w, h) and r["quality"] == "final")
        print(f"| {w} × {h} | {float(p['mpx']):.1f} | {fmt_ms(p['ms_median'])} | {float(p['ns_per_pixel']):.0f} | "
              f"{fmt_ms(f['ms_median'])} | {float(f['ns_per_pixel']):.0f} |")


if __name__ == "__main__":
    main()
