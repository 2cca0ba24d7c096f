#!/usr/bin/env python3
"""The documentation as a reader meets it: every relative link in README.md and docs/*.md
leads to a file of the repository (and, with #anchor, to a heading of that page); nothing in
the repository points outside it (no ../ beyond its root, no design notes it does not hold);
the README stays a front page; every test a page names exists."""
import pathlib
import re
import sys
import unittest

ROOT = pathlib.Path(sys.argv.pop(1) if len(sys.argv) > 1 else ".").resolve()
PAGES = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def anchors(page):
    """GitHub's anchors of a page's headings: lower case, punctuation dropped, spaces to -."""
    found = set()
    fenced = False
    for line in page.read_text(encoding="utf-8").split("\n"):
        if line.startswith("```"):
            fenced = not fenced
        if fenced or not line.startswith("#"):
            continue
        title = line.lstrip("#").strip().lower()
        found.add(re.sub(r"[^\w\- ]", "", title).replace(" ", "-"))
    return found


class Links(unittest.TestCase):
    def test_every_relative_link_leads_somewhere(self):
        broken = []
        for page in PAGES:
            text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)
            for target in LINK.findall(text):
                if re.match(r"[a-z]+:", target):
                    continue
                path, _, anchor = target.partition("#")
                file = (page.parent / path).resolve() if path else page
                if not file.exists() or ROOT not in (file, *file.parents):
                    broken.append(f"{page.name}: {target}")
                elif anchor and file.suffix == ".md" and anchor not in anchors(file):
                    broken.append(f"{page.name}: {target} (no such heading)")
        self.assertEqual(broken, [])

    def test_the_readme_is_a_front_page(self):
        readme = (ROOT / "README.md").read_text(encoding="utf-8").split("\n")
        self.assertLessEqual(len(readme), 200)
        commands = [k for k, line in enumerate(readme[:12]) if line == "```sh"]
        self.assertEqual(len(commands), 2, "the README starts with its two commands")


class TestNames(unittest.TestCase):
    def test_every_test_the_docs_name_exists(self):
        # `Suite.Name` (or `Suite.*`) in a page, for a suite the tests define: a TEST of that
        # name (or prefix) exists, so a renamed or removed test cannot stay cited.
        names = set()
        for path in (ROOT / "tests").rglob("*.cpp"):
            for m in re.finditer(r"TEST(?:_F|_P)?\(\s*(\w+)\s*,\s*(\w+)\s*\)",
                                 path.read_text(encoding="utf-8")):
                names.add(m.group(1) + "." + m.group(2))
        suites = {n.split(".")[0] for n in names}
        self.assertGreater(len(names), 100)
        cited, missing = 0, []
        for page in PAGES:
            for m in re.finditer(r"`([A-Z]\w+)\.([A-Z]\w*)", page.read_text(encoding="utf-8")):
                if m.group(1) not in suites:
                    continue
                cited += 1
                full = m.group(1) + "." + m.group(2)
                if not any(n.startswith(full) for n in names):
                    missing.append(f"{page.name}: {full}")
        self.assertGreater(cited, 30)
        self.assertEqual(missing, [])


class Paths(unittest.TestCase):
    def test_every_source_path_a_page_names_exists(self):
        # `room/file.cpp` and the like: in the repository (at its root, plugin/src, sdk/include,
        # sdk/python), or in the installed tree (include/, share/, lib/), or generated at build
        # time (dlls_plugin_dir.h). A file moved without its mention fails here.
        path = re.compile(r"`([\w./-]+/[\w.-]+\.(?:h|hpp|c|cpp|py|cmake|def|sh|inx|json|svg|csv|png))`")
        bases = [ROOT, ROOT / "plugin" / "src", ROOT / "sdk" / "include", ROOT / "sdk" / "python"]
        missing = []
        for page in PAGES:
            for m in path.finditer(page.read_text(encoding="utf-8")):
                name = m.group(1)
                if name.startswith(("include/", "share/", "lib/")) or name.endswith(
                        "dlls_plugin_dir.h"):
                    continue
                if not any((base / name).exists() for base in bases):
                    missing.append(f"{page.name}: {name}")
        self.assertEqual(missing, [])


class SelfContained(unittest.TestCase):
    def test_nothing_points_outside_the_repository(self):
        # Design notes the project started from live outside it; the docs say it in their own
        # words (docs/design.md).
        outside = re.compile(r"\.\./shared|DESIGN\.md|\.library/")
        found = []
        for folder in ("plugin", "sdk", "host-demo", "hosts", "tests", "bench", "fuzz", "docs",
                       "samples", "tools", "packaging", ".ci"):
            for path in (ROOT / folder).rglob("*"):
                if not path.is_file() or path.suffix in (".png", ".exr", ".jpg", ".so"):
                    continue
                if "_build" in path.parts or "__pycache__" in path.parts:
                    continue
                try:
                    text = path.read_text(encoding="utf-8")
                except (UnicodeDecodeError, OSError):
                    continue
                for n, line in enumerate(text.split("\n"), 1):
                    if outside.search(line) and path.name != "check_docs.py":
                        found.append(f"{path.relative_to(ROOT)}:{n}")
        for name in ("README.md", "CMakeLists.txt"):
            if outside.search((ROOT / name).read_text(encoding="utf-8")):
                found.append(name)
        self.assertEqual(found, [])


if __name__ == "__main__":
    unittest.main()
