"""The extension inside Inkscape itself: installed by hosts/inkscape/install.sh into a fresh
home's extensions folder, run by `inkscape --batch-process --actions=org.dlls.light.noprefs`
under Xvfb on a copy of the flagship sample, the result exported as SVG and PNG.

Environment: DLLS_PLUGIN, DLLS_SOURCE_DIR."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

from lxml import etree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_pixels import read_png  # noqa: E402

SOURCE = os.environ["DLLS_SOURCE_DIR"]


class InsideInkscape(unittest.TestCase):
    def test_light_from_the_effects_menu_action(self):
        with tempfile.TemporaryDirectory() as home:
            # Debian's python3 for the extension (not a pyenv shim earlier on PATH).
            env = dict(os.environ, HOME=home, PATH="/usr/bin:/bin")
            env.pop("DOCUMENT_PATH", None)
            subprocess.run(["bash", os.path.join(SOURCE, "hosts", "inkscape", "install.sh"),
                            os.environ["DLLS_PLUGIN"]], check=True, env=env)
            for name in ("scene.svg", "blinds.svg"):
                shutil.copy(os.path.join(SOURCE, "samples", "still-life", name), home)
            out_svg, out_png = os.path.join(home, "lit.svg"), os.path.join(home, "lit.png")
            actions = ("org.dlls.light.noprefs;export-filename:%s;export-do;"
                       "export-filename:%s;export-dpi:48;export-do" % (out_svg, out_png))
            p = subprocess.run(["xvfb-run", "-a", "inkscape", "--batch-process",
                                "--actions=" + actions, os.path.join(home, "scene.svg")],
                               env=env, capture_output=True, timeout=240)
            self.assertTrue(os.path.exists(out_svg), p.stderr.decode("utf-8", "replace"))
            tree = etree.parse(out_svg)
            ns = {"svg": "http://www.w3.org/2000/svg"}
            layer = tree.xpath("//svg:g[@id='dlls-light-layer']", namespaces=ns)
            self.assertEqual(len(layer), 1)
            self.assertEqual(len(layer[0].xpath("svg:image", namespaces=ns)), 1)
            with open(out_png, "rb") as f:
                width, height, channels, rows = read_png(f.read())
            self.assertEqual((width, height), (400, 250))
            # The lit design: down one column, the blinds' light and their slats' shadows
            # alternate (bright above 200, dark below 140, several times each).
            column = [rows[y][150 * channels] for y in range(0, 125)]
            changes = sum(1 for a, b in zip(column, column[1:]) if (a > 200) != (b > 200))
            self.assertGreaterEqual(changes, 6, column)
            self.assertLess(min(column), 140)


if __name__ == "__main__":
    unittest.main()
