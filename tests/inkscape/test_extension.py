"""The Inkscape extension, headless through inkex (Debian's inkscape ships it), as Inkscape
runs it: the document on stdin or as a temporary copy, DOCUMENT_PATH naming the real one.

Environment: DLLS_PLUGIN, DLLS_SOURCE_DIR, PYTHONPATH with /usr/share/inkscape/extensions."""
import base64
import os
import re
import subprocess
import sys
import tempfile
import unittest

from lxml import etree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_pixels import read_png  # noqa: E402

SOURCE = os.environ.get("DLLS_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "sdk", "python"))
import dlls  # noqa: E402
EXTENSION = os.path.join(SOURCE, "hosts", "inkscape")
SAMPLE = os.path.join(SOURCE, "samples", "still-life", "scene.svg")
NS = {"svg": "http://www.w3.org/2000/svg", "dlls": "urn:dlls:light:1",
      "inkscape": "http://www.inkscape.org/namespaces/inkscape",
      "sodipodi": "http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd",
      "xlink": "http://www.w3.org/1999/xlink"}
MM_DOCUMENT = ("<svg xmlns='http://www.w3.org/2000/svg' width='100mm' height='60mm' "
               "viewBox='0 0 100 60'><rect width='100' height='60' fill='#ffffff'/>"
               "<g transform='translate(30 20)'><rect id='post' width='10' height='10' "
               "fill='#3060a0' data-height='8'/></g></svg>")
# A red light on the left half, a blue one on the right, stored as a set.
RED_AND_BLUE = ("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
                "<metadata id=\"dlls-light\"><dlls:light xmlns:dlls=\"urn:dlls:light:1\">"
                "{\"format\":\"dlls.lights\",\"version\":1,\"ambient\":[0,0,0],"
                "\"lights\":[{\"name\":\"red\",\"color\":[1,0,0],\"alpha_s\":1,"
                "\"texture_rect\":[0,0,20,30]},{\"name\":\"blue\",\"color\":[0,0,1],"
                "\"alpha_s\":1,\"texture_rect\":[20,0,20,30]}]}</dlls:light></metadata>"
                "<rect width='40' height='30' fill='#ffffff'/></svg>")


def run(script, document, args=(), document_path=None):
    """(exit status, output document bytes, stderr) of one extension run on `document`."""
    with tempfile.TemporaryDirectory() as work:
        copy = os.path.join(work, "copy.svg")  # Inkscape hands effects a temporary copy
        with open(copy, "wb") as f:
            f.write(document)
        env = dict(os.environ, DOCUMENT_PATH=document_path or copy)
        p = subprocess.run([sys.executable, os.path.join(EXTENSION, script), *args, copy],
                           capture_output=True, env=env, timeout=300)
        return p.returncode, p.stdout, p.stderr.decode("utf-8", "replace")


def write_gel(folder, fill):
    """A one-colour SVG gel in folder; returns its path."""
    path = os.path.join(folder, "gel.svg")
    with open(path, "w") as f:
        f.write("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 2 2'>"
                "<rect width='2' height='2' fill='%s'/></svg>" % fill)
    return path


def layers(tree):
    return tree.xpath("//svg:g[@id='dlls-light-layer']", namespaces=NS)


def layer_png(tree):
    (layer,) = layers(tree)
    (image,) = layer.xpath("svg:image", namespaces=NS)
    href = image.get("{http://www.w3.org/1999/xlink}href") or image.get("href")
    assert href.startswith("data:image/png;base64,")
    return layer, image, base64.b64decode(href.split(",", 1)[1])


class LightEffect(unittest.TestCase):
    def test_the_stored_light_of_a_copy_resolves_against_the_real_document(self):
        with open(SAMPLE, "rb") as f:
            sample = f.read()
        status, out, err = run("dlls_light.py", sample, ["--quality=draft", "--dpi=24"],
                               document_path=SAMPLE)
        self.assertEqual(status, 0, err)
        tree = etree.fromstring(out)
        layer, image, png = layer_png(tree)
        self.assertEqual(layer.get("{%s}groupmode" % NS["inkscape"]), "layer")
        self.assertEqual(layer.get("{%s}insensitive" % NS["sodipodi"]), "true")
        self.assertEqual([image.get(k) for k in ("x", "y", "width", "height")],
                         ["0", "0", "800", "500"])
        width, height, _, _ = read_png(png)
        self.assertEqual((width, height), (200, 125))  # 800 x 500 px at 24 dpi
        self.assertEqual(len(tree.xpath("//dlls:light", namespaces=NS)), 1)
        # A second run replaces its own layer (inkex writes nothing when that leaves the
        # document as it was).
        status, again, err = run("dlls_light.py", out, ["--quality=draft", "--dpi=24"],
                                 document_path=SAMPLE)
        self.assertEqual(status, 0, err)
        self.assertEqual(len(layers(etree.fromstring(again or out))), 1)
        status, again, err = run("dlls_light.py", out, ["--quality=draft", "--dpi=48"],
                                 document_path=SAMPLE)
        self.assertEqual(status, 0, err)
        self.assertEqual(len(layers(etree.fromstring(again))), 1)
        self.assertEqual(read_png(layer_png(etree.fromstring(again))[2])[:2], (400, 250))
        # The copy's own folder holds no gel: refused with the plugin's message, no layer.
        status, out, err = run("dlls_light.py", sample, ["--quality=draft", "--dpi=24"])
        self.assertNotEqual(status, 0)
        self.assertIn("DLLS: cannot read gel", err)

    def test_an_mm_document_under_a_dialog_light_as_a_light_map(self):
        args = ["--source=dialog", "--alpha_s=0.6", "--shadow_dx=1", "--shadow_dy=0",
                "--ambient=0.25", "--mode=lightmap", "--quality=preview", "--dpi=96"]
        status, out, err = run("dlls_light.py", MM_DOCUMENT.encode(), args)
        self.assertEqual(status, 0, err)
        tree = etree.fromstring(out)
        layer, image, png = layer_png(tree)
        self.assertIn("mix-blend-mode:multiply", layer.get("style").replace(" ", ""))
        self.assertEqual([image.get(k) for k in ("width", "height")], ["100", "60"])
        width, height, channels, rows = read_png(png)
        self.assertEqual((width, height), (378, 227))  # 100 x 60 mm at 96 dpi
        px = 96 / 25.4  # pixels per mm
        def grey(x_mm, y_mm):
            return rows[int(y_mm * px)][int(x_mm * px) * channels]
        # Lit canvas: the full light map; the post's shadow (to +x, 8 mm x 4/3 long) down
        # toward the ambient's level (0.25 -> sRGB 137); the post's own top is raised.
        self.assertGreater(grey(10, 50), 250)
        self.assertLess(grey(45, 25), 150)
        self.assertGreater(grey(45, 25), 120)
        stored = tree.xpath("//dlls:light", namespaces=NS)[0].text
        self.assertIn('"texture_rect":[0.0,0.0,100.0,60.0]', stored)
        self.assertIn('"alpha_s":0.6', stored)

    def test_the_dialog_edits_the_stored_light_and_speaks_its_own_labels(self):
        with open(SAMPLE, "rb") as f:
            document = f.read()
        folder = os.path.dirname(SAMPLE)
        # Only the shadow length changed: the stored gel, blur and rectangle stay.
        status, out, err = run("dlls_light.py", document,
                               ["--source=dialog", "--alpha_s=0.5", "--quality=draft",
                                "--dpi=24"], document_path=SAMPLE)
        self.assertEqual(status, 0, err)
        stored = etree.fromstring(out).xpath("//dlls:light", namespaces=NS)[0].text
        self.assertIn('"alpha_s":0.5', stored)
        self.assertIn('"blur":[3.0,1.5,20.0]', stored)
        self.assertIn('"gel":"blinds.svg"', stored)
        self.assertIn('"texture_rect":[60.0,20.0,680.0,460.0]', stored)
        # A bad rectangle, a light the plugin refuses: one message in the dialog's words.
        for args, words in ((["--rect=abc"], "Texture rectangle: four numbers"),
                            (["--gel_height=1"], "\u201cGel height\u201d")):
            status, out, err = run("dlls_light.py", document, ["--source=dialog"] + args,
                                   document_path=os.path.join(folder, "scene.svg"))
            self.assertNotEqual(status, 0)
            self.assertIn(words, err)
            self.assertNotIn("Traceback", err)
            self.assertNotIn("gel_height", err)

    def test_lengths_in_the_units_the_dialog_says_and_pages_that_fit(self):
        # The mm document: 1 user unit = 1 mm; a blur of 0.5 cm is 5 user units.
        base = ["--source=dialog", "--quality=draft", "--dpi=24"]
        stored = {}
        for units, blur in (("document", "5"), ("cm", "0.5"), ("in", "%r" % (5 / 25.4))):
            status, out, err = run("dlls_light.py", MM_DOCUMENT.encode(),
                                   base + ["--units=" + units, "--blur_a=" + blur,
                                           "--blur_b=" + blur, "--rect=0,0,10,6"])
            self.assertEqual(status, 0, err)
            text = etree.fromstring(out).xpath("//dlls:light", namespaces=NS)[0].text
            stored[units] = (re.search(r'"blur":\[([0-9.]+)', text).group(1),
                             re.search(r'"texture_rect":\[([^\]]+)\]', text).group(1))
        self.assertEqual(float(stored["document"][0]), 5.0)
        self.assertAlmostEqual(float(stored["cm"][0]), 5.0, places=9)
        self.assertAlmostEqual(float(stored["in"][0]), 5.0, places=9)
        self.assertAlmostEqual(float(stored["cm"][1].split(",")[2]), 100.0, places=9)  # 10 cm
        # Each page of the dialog holds at most ten fields (about 40 px a row: the dialog
        # with its preview and buttons fits 800 px of height).
        with open(os.path.join(EXTENSION, "dlls_light.inx")) as f:
            inx = f.read()
        pages = re.findall(r'<page name="(\w+)"(.*?)</page>', inx, re.S)
        self.assertGreaterEqual(len(pages), 3)
        for name, body in pages:
            self.assertLessEqual(len(re.findall(r"<param ", body)), 10, name)
        self.assertIn("<name>Light</name>", inx)

    def test_large_renders_go_band_by_band_with_the_same_pixels(self):
        args = ["--source=dialog", "--alpha_s=0.6", "--blur_a=2", "--blur_b=1", "--alpha_e=0.3",
                "--quality=preview", "--dpi=96"]
        layers = {}
        for bands in ("%d" % (1 << 20), "7000"):  # one band; bands of 18 rows of 378 pixels
            os.environ["DLLS_INKSCAPE_BAND_PIXELS"] = bands
            try:
                status, out, err = run("dlls_light.py", MM_DOCUMENT.encode(), args)
            finally:
                del os.environ["DLLS_INKSCAPE_BAND_PIXELS"]
            self.assertEqual(status, 0, err)
            tree = etree.fromstring(out)
            layers[bands] = [read_png(base64.b64decode(
                (i.get("{http://www.w3.org/1999/xlink}href") or i.get("href")).split(",", 1)[1]))
                for i in tree.xpath("//*[@data-dlls-output]//svg:image", namespaces=NS)]
        whole, banded = layers.values()
        self.assertEqual(len(whole), len(banded))
        self.assertEqual(whole, banded)

    def test_a_saved_result_is_replaced_and_never_lit_again(self):
        args = ["--source=dialog", "--alpha_s=0.6", "--quality=draft", "--dpi=48"]
        status, first, err = run("dlls_light.py", MM_DOCUMENT.encode(), args)
        self.assertEqual(status, 0, err)
        # (Another light: inkex writes nothing for a document that did not change.)
        status, second, err = run("dlls_light.py", first, args + ["--alpha_s=0.5"])
        self.assertEqual(status, 0, err)
        tree = etree.fromstring(second)
        (layer,) = layers(tree)  # one layer: the first run's was replaced
        self.assertEqual(layer.get("data-dlls-output"), "light-layer")
        # The same light map as a first run at 0.5 on the design alone: the old layer was not
        # part of the scene.
        status, alone, err = run("dlls_light.py", MM_DOCUMENT.encode(), args + ["--alpha_s=0.5"])
        self.assertEqual(layer_png(etree.fromstring(alone))[2], layer_png(tree)[2])
        # Another host (the CLI) rendering the saved document lights the design once: as if
        # the layer were not there (the stored light is the same in both).
        layer.getparent().remove(layer)
        without = etree.tostring(tree)
        with tempfile.TemporaryDirectory() as work:
            outputs = []
            for name, document in (("plain", without), ("saved", second)):
                svg, png = os.path.join(work, name + ".svg"), os.path.join(work, name + ".png")
                with open(svg, "wb") as f:
                    f.write(document)
                subprocess.run([os.environ["DLLS_DEMO"], "render", svg, "-o", png, "--quality",
                                "draft", "--dpi", "48"], check=True, timeout=120)
                outputs.append(read_png(open(png, "rb").read()))
            self.assertEqual(outputs[0], outputs[1])

    def test_a_document_with_several_lights_renders_them_all(self):
        document = RED_AND_BLUE
        status, out, err = run("dlls_light.py", document.encode(),
                               ["--quality=draft", "--dpi=96"])
        self.assertEqual(status, 0, err)
        tree = etree.fromstring(out)
        width, height, channels, rows = read_png(layer_png(tree)[2])
        left = rows[15][5 * channels:5 * channels + 3]
        right = rows[15][35 * channels:35 * channels + 3]
        self.assertEqual(list(left), [255, 0, 0])
        self.assertEqual(list(right), [0, 0, 255])
        # The stored set is left as it was (both lights).
        stored = tree.xpath("//dlls:light", namespaces=NS)[0].text
        self.assertIn("dlls.lights", stored)
        self.assertIn("blue", stored)

    def test_the_dialog_sets_the_chosen_light_its_name_and_colour_and_keeps_the_others(self):
        document = RED_AND_BLUE
        # The second light becomes a green one on the right half, named "green" (Inkscape
        # passes a colour as its RGBA integer: 0x00ff00ff).
        args = ["--source=dialog", "--light_index=2", "--name=green", "--color=16711935",
                "--rect=20,0,20,30", "--alpha_s=1", "--ambient=0", "--quality=draft",
                "--dpi=96"]
        status, out, err = run("dlls_light.py", document.encode(), args)
        self.assertEqual(status, 0, err)
        tree = etree.fromstring(out)
        width, height, channels, rows = read_png(layer_png(tree)[2])
        self.assertEqual(list(rows[15][5 * channels:5 * channels + 3]), [255, 0, 0])  # kept
        self.assertEqual(list(rows[15][35 * channels:35 * channels + 3]), [0, 255, 0])
        stored = tree.xpath("//dlls:light", namespaces=NS)[0].text
        self.assertIn('"name":"red"', stored)
        self.assertIn('"name":"green"', stored)
        self.assertIn('"color":[0.0,1.0,0.0]', stored)
        self.assertNotIn("blue", stored)

        # One past the last adds a light (named as the dialog says); further is an error.
        status, again, err = run("dlls_light.py", out, ["--source=dialog", "--light_index=3",
                                                        "--name=white", "--quality=draft"])
        self.assertEqual(status, 0, err)
        stored = etree.fromstring(again).xpath("//dlls:light", namespaces=NS)[0].text
        for name in ("red", "green", "white"):
            self.assertIn('"name":"%s"' % name, stored)
        status, _, err = run("dlls_light.py", out, ["--source=dialog", "--light_index=4"])
        self.assertNotEqual(status, 0)
        self.assertIn("stores 2 light(s); 3 adds one", err)
        # A name another light has is the plugin's clear error, not a broken document.
        status, _, err = run("dlls_light.py", out, ["--source=dialog", "--light_index=2",
                                                    "--name=red"])
        self.assertNotEqual(status, 0)
        self.assertIn("red", err)

    def test_a_dialog_light_with_a_turned_gel(self):
        # A 20 x 10 rectangle centred at (20, 20), turned by 90 degrees: 10 wide, 20 high.
        document = ("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 40'>"
                    "<rect width='40' height='40' fill='#ffffff'/></svg>")
        args = ["--source=dialog", "--rect=10,15,20,10", "--gel_rotation=90", "--alpha_s=1",
                "--ambient=0", "--mode=lightmap", "--quality=draft", "--dpi=96"]
        status, out, err = run("dlls_light.py", document.encode(), args)
        self.assertEqual(status, 0, err)
        tree = etree.fromstring(out)
        width, height, channels, rows = read_png(layer_png(tree)[2])
        self.assertEqual(rows[12][20 * channels], 255)  # inside the turned rectangle only
        self.assertEqual(rows[20][12 * channels], 0)    # inside the upright one only
        stored = tree.xpath("//dlls:light", namespaces=NS)[0].text
        self.assertIn('"gel_rotation":90.0', stored)

    def test_a_gel_outside_the_documents_folder_is_used_but_not_stored(self):
        with tempfile.TemporaryDirectory() as work:
            gel = write_gel(work, "#f80")
            status, out, err = run("dlls_light.py", MM_DOCUMENT.encode(),
                                   ["--source=dialog", "--gel=" + gel, "--quality=draft"])
        self.assertEqual(status, 0, err)
        self.assertIn("outside the document's folder", err)
        stored = etree.fromstring(out).xpath("//dlls:light", namespaces=NS)[0].text
        self.assertNotIn('"gel"', stored)

    def test_an_embedded_gel_travels_with_the_document(self):
        with tempfile.TemporaryDirectory() as work:
            gel = write_gel(work, "#ff0000")
            status, out, err = run("dlls_light.py", MM_DOCUMENT.encode(),
                                   ["--source=dialog", "--gel=" + gel, "--embed_gel=true",
                                    "--alpha_s=1", "--mode=lightmap", "--quality=draft"])
        self.assertEqual(status, 0, err)
        tree = etree.fromstring(out)
        stored = tree.xpath("//dlls:light", namespaces=NS)[0].text
        self.assertIn('"gel":"#dlls-gel"', stored)
        (image,) = tree.xpath("//svg:defs/svg:image[@id='dlls-gel']", namespaces=NS)
        self.assertTrue(image.get("{%s}href" % NS["xlink"]).startswith("data:image/svg+xml;"))
        # The gel file is gone; the stored light still finds its gel, in the document.
        status, again, err = run("dlls_light.py", out, ["--mode=lightmap", "--dpi=24"])
        self.assertEqual(status, 0, err)
        width, height, channels, rows = read_png(layer_png(etree.fromstring(again))[2])
        r, g = rows[height // 2][(width // 8) * channels], rows[height // 2][(width // 8) * channels + 1]
        self.assertGreater(r, 250)  # red light: red passes, green falls to the ambient
        self.assertLess(g, 150)


class DialogDefaults(unittest.TestCase):
    """What Inkscape's dialog starts from is what the script assumes when an option is absent
    (a default field keeps the stored light's value only if the two agree)."""

    def inx_defaults(self, inx):
        ns = {"i": "http://www.inkscape.org/namespace/inkscape/extension"}
        defaults = {}
        for param in etree.parse(os.path.join(EXTENSION, inx)).iterfind(".//i:param", ns):
            kind, text = param.get("type"), (param.text or "").strip()
            if kind == "notebook":
                continue
            if kind == "optiongroup":  # Inkscape starts from the first option
                text = param.find("i:option", ns).get("value")
            defaults[param.get("name")] = (kind, text)
        return defaults

    def script_defaults(self, module):
        sys.path.insert(0, EXTENSION)
        try:
            script = __import__(module)
        finally:
            sys.path.remove(EXTENSION)
        effect = next(v for v in vars(script).values()
                      if isinstance(v, type) and v.__module__ == module and
                      hasattr(v, "add_arguments"))()
        return vars(effect.arg_parser.parse_args([]))

    def test_every_field_starts_where_the_script_does(self):
        for inx, module in (("dlls_light.inx", "dlls_light"), ("dlls_height.inx", "dlls_height")):
            script = self.script_defaults(module)
            for name, (kind, text) in self.inx_defaults(inx).items():
                self.assertIn(name, script, inx)
                value = script[name]
                if kind in ("float", "int"):
                    self.assertEqual(float(text), float(value), (inx, name))
                elif kind == "bool":
                    self.assertEqual(text == "true", bool(value), (inx, name))
                elif kind == "color":
                    rgba = int(text, 16)
                    self.assertEqual([rgba >> 24, rgba >> 16 & 255, rgba >> 8 & 255],
                                     list(value), (inx, name))
                else:
                    self.assertEqual(text, value, (inx, name))
        # Apply renders at final: live preview keeps what it shows (so the dialog says so).
        self.assertEqual(self.script_defaults("dlls_light")["quality"], "final")


class SetHeight(unittest.TestCase):
    def test_raises_and_flattens_the_selection_only(self):
        doc = ("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
               "<rect id='a' width='4' height='4'/><rect id='b' width='4' height='4'/></svg>")
        status, out, err = run("dlls_height.py", doc.encode(),
                               ["--id=a", "--height=12", "--elevation=3"])
        self.assertEqual(status, 0, err)
        tree = etree.fromstring(out)
        a, b = (tree.xpath("//svg:rect[@id='%s']" % k, namespaces=NS)[0] for k in "ab")
        self.assertEqual((a.get("data-height"), a.get("data-elevation")), ("12", "3"))
        self.assertIsNone(b.get("data-height"))
        status, out, err = run("dlls_height.py", out, ["--id=a", "--height=0"])
        self.assertEqual(status, 0, err)
        a = etree.fromstring(out).xpath("//svg:rect[@id='a']", namespaces=NS)[0]
        self.assertIsNone(a.get("data-height"))
        self.assertIsNone(a.get("data-elevation"))
        status, out, err = run("dlls_height.py", doc.encode(), ["--height=5"])
        self.assertNotEqual(status, 0)
        self.assertIn("Select the objects", err)

    def test_shapes_the_tops_and_the_plugin_reads_them(self):
        doc = ("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
               "<rect id='a' width='20' height='20'/><rect id='b' x='22' width='8' "
               "height='8'/></svg>")
        cases = ((["--profile=bevel", "--width=3"], "bevel 3"),
                 (["--profile=round", "--width=2.5"], "round 2.5"),
                 (["--profile=dome"], "dome"),
                 (["--profile=plane", "--slope=0.25", "--angle=90"], "plane 0.25 90"))
        plugin = dlls.Plugin()
        for args, expected in cases:
            status, out, err = run("dlls_height.py", doc.encode(),
                                   ["--id=a", "--height=6", *args])
            self.assertEqual(status, 0, err)
            a = etree.fromstring(out).xpath("//svg:rect[@id='a']", namespaces=NS)[0]
            self.assertEqual(a.get("data-profile"), expected)
            # The plugin reads what the dialog wrote.
            self.assertEqual(plugin.load_scene(data=out).objects()[0]["profile"], expected)
        # Flat again removes the attribute; height 0 removes all three.
        status, out, err = run("dlls_height.py", out, ["--id=a", "--height=6", "--profile=flat"])
        self.assertEqual(status, 0, err)
        a = etree.fromstring(out).xpath("//svg:rect[@id='a']", namespaces=NS)[0]
        self.assertIsNone(a.get("data-profile"))
        status, out, err = run("dlls_height.py", doc.encode(),
                               ["--id=a", "--height=6", "--profile=dome"])
        status, out, err = run("dlls_height.py", out, ["--id=a", "--height=0"])
        a = etree.fromstring(out).xpath("//svg:rect[@id='a']", namespaces=NS)[0]
        self.assertIsNone(a.get("data-profile"))
        status, out, err = run("dlls_height.py", doc.encode(),
                               ["--id=a", "--profile=bevel", "--width=0"])
        self.assertNotEqual(status, 0)
        self.assertIn("width above 0", err)


if __name__ == "__main__":
    unittest.main()
