"""The Python binding over the real plugin: scenes from files and bytes, lights, renders into
numpy and bytes, progressive passes, documents, and errors as exceptions with the code.

Environment: DLLS_PLUGIN (the module), DLLS_SAMPLES (samples/), PYTHONPATH with the binding."""
import os
import pathlib
import re
import struct
import tempfile
import unittest

import numpy

import dlls

SAMPLES = os.environ.get("DLLS_SAMPLES", "samples")
SCENE = ("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
         "<rect width='40' height='30' fill='#fff'/>"
         "<rect id='block' x='10' y='10' width='8' height='8' data-height='6'/></svg>")


class DocSnippet(unittest.TestCase):
    def test_the_docs_python_example_runs_as_written(self):
        """docs/python.md's example, unchanged, in a folder holding the samples (its paths are
        relative to the source tree), writes its lit PNG."""
        page = pathlib.Path(SAMPLES).resolve().parent / "docs" / "python.md"
        text = page.read_text(encoding="utf-8")
        section = text[text.index("<!-- doc-python:"):]
        block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
        with tempfile.TemporaryDirectory() as work:
            os.symlink(os.path.abspath(SAMPLES), os.path.join(work, "samples"))
            cwd = os.getcwd()
            os.chdir(work)
            try:
                exec(compile(block, "docs/python.md", "exec"), {})
            finally:
                os.chdir(cwd)
            with open(os.path.join(work, "lit.png"), "rb") as f:
                png = f.read()
        self.assertEqual(png[:8], b"\x89PNG\r\n\x1a\n")
        self.assertEqual(struct.unpack(">II", png[16:24]), (400, 250))  # the still life at 0.5


class Binding(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.plugin = dlls.Plugin()

    def test_a_long_id_is_cut_between_characters(self):
        """An id longer than the plugin's 255 bytes comes back cut before the character that
        would not fit (a cut inside it had raised UnicodeDecodeError)."""
        long_id = "a" * 254 + "\u20ac" + "tail"
        svg = ("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'><rect id='%s' "
               "width='4' height='4' data-height='2'/></svg>" % long_id).encode("utf-8")
        (obj,) = self.plugin.load_scene(data=svg).objects()
        self.assertEqual(obj["id"], "a" * 254)

    def test_identity_and_search_path(self):
        self.assertEqual(self.plugin.abi_version[0], 1)
        self.assertGreaterEqual(self.plugin.abi_version[1], 5)
        self.assertEqual(self.plugin.plugin_id, "org.dlls.reference")
        saved = os.environ.pop("DLLS_PLUGIN")
        try:
            os.environ["DLLS_PLUGIN_PATH"] = "/nonexistent:" + os.path.dirname(saved)
            self.assertEqual(dlls.find_plugin(), os.path.join(os.path.dirname(saved),
                                                              "libdlls.so"))
        finally:
            os.environ["DLLS_PLUGIN"] = saved
            os.environ.pop("DLLS_PLUGIN_PATH", None)
        with self.assertRaises(dlls.Error) as e:
            dlls.Plugin("/nonexistent/libdlls.so")
        self.assertEqual(e.exception.name, "DLLS_ERR_IO")

    def test_light_fields_describe_what_validate_accepts(self):
        rows = {row["name"]: row for row in self.plugin.light_fields()}
        light = self.plugin.default_light()
        self.assertEqual(rows["alpha_s"]["default"], light.alpha_s)
        self.assertEqual(rows["blur_b"]["json_key"], "blur")
        self.assertEqual(rows["blur_b"]["json_index"], 1)
        self.assertEqual(rows["normalization"]["choices"], "exact|paper")
        self.assertFalse(rows["gel_rotation_deg"]["flags"] & dlls.abi.FIELD_IN_PARAMS)
        # alpha_e's maximum is exclusive: the bound itself is refused, just below it accepted.
        self.assertTrue(rows["alpha_e"]["flags"] & dlls.abi.FIELD_MAX_EXCLUSIVE)
        self.plugin.validate(self.plugin.default_light(alpha_e=0.999))
        with self.assertRaises(dlls.Error) as e:
            self.plugin.validate(self.plugin.default_light(alpha_e=rows["alpha_e"]["maximum"]))
        self.assertIn("alpha_e", str(e.exception))

    def test_an_overhead_sun_shadows_exactly_the_footprint(self):
        scene = self.plugin.load_scene(data=SCENE)
        self.assertEqual(scene.canvas, (0.0, 0.0, 40.0, 30.0))
        self.assertEqual(scene.object_count, 1)
        self.assertEqual(scene.objects()[0]["id"], "block")
        light = self.plugin.default_light(texture_rect=scene.canvas, alpha_s=1.0)
        e = self.plugin.render(scene, light, quality="draft").array()
        self.assertEqual(e.shape, (30, 40, 3))
        self.assertEqual(e.dtype, numpy.float32)
        self.assertEqual(e[14, 14, 0], 0.0)            # under the block
        self.assertAlmostEqual(float(e[25, 30, 0]), 1.0, delta=1e-3)  # open canvas
        # A height override flattens the block: no shadow.
        flat = self.plugin.load_scene(data=SCENE, heights={"block": 0})
        self.assertEqual(flat.object_count, 0)
        e = self.plugin.render(flat, light, quality="draft").array()
        self.assertAlmostEqual(float(e[14, 14, 0]), 1.0, delta=1e-3)

    def test_a_profile_shapes_the_top_its_light_and_its_shadow(self):
        # A tilted plane rising away from the sun (toward +x, where shadows fall) faces it: its
        # top gets more than the canvas, by the cosine against its normal; a profile override
        # by id reshapes it.
        svg = ("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 60 40'>"
               "<rect id='roof' x='10' y='10' width='20' height='20' fill='#fff'"
               " data-height='6' data-profile='plane 0.5 0'/></svg>")
        scene = self.plugin.load_scene(data=svg)
        roof = scene.objects()[0]
        self.assertEqual(roof["profile"], "plane 0.5 0")
        self.assertAlmostEqual(roof["top"], 6 + 0.5 * 10)
        light = self.plugin.default_light(texture_rect=(-100, -100, 260, 240), shadow_dir=(1, 0),
                                          alpha_s=0.8, ambient=0.0)
        lit = self.plugin.render(scene, light, quality="preview", light_art=True,
                                 composite="float").array()
        tau = 0.6 / 0.8   # gradient (0.5, 0), sigma (-tau, 0): (1 + 0.5 tau) / sqrt(1.25)
        expected = (1 + 0.5 * tau) / 1.25 ** 0.5
        self.assertAlmostEqual(float(lit[20, 20, 0]), expected, delta=1e-4)
        dome = self.plugin.load_scene(data=svg, profiles={"roof": "dome"})
        self.assertEqual(dome.objects()[0]["profile"], "dome")
        self.assertAlmostEqual(dome.objects()[0]["top"], 6)
        # Its peak's shadow (6 x 0.75 beyond the centre) stays on its own base; a flat block
        # of that height shadows 4.5 units of canvas beside it.
        e = self.plugin.render(dome, light, quality="preview").array()
        self.assertAlmostEqual(float(e[20, 32, 0]), 1.0, delta=1e-3)
        flat = self.plugin.load_scene(data=svg, profiles={"roof": "flat"})
        e = self.plugin.render(flat, light, quality="preview").array()
        self.assertEqual(float(e[20, 32, 0]), 0.0)
        with self.assertRaises(dlls.Error) as caught:
            self.plugin.load_scene(data=svg, profiles={"roof": "bevel -1"})
        self.assertEqual(caught.exception.name, "DLLS_ERR_INVALID_ARGUMENT")

    def test_a_pythonic_surface(self):
        root = pathlib.Path(__file__).resolve().parents[2]
        pyproject = (root / "sdk" / "python" / "pyproject.toml").read_text()
        cmake = (root / "CMakeLists.txt").read_text()
        self.assertEqual(dlls.__version__, re.search(r'^version = "([^"]+)"', pyproject, re.M)[1])
        self.assertEqual(dlls.__version__, re.search(r"project\(dlls VERSION (\S+)", cmake)[1])
        self.assertIn("org.dlls.reference", repr(self.plugin))
        light = self.plugin.default_light(alpha_s=0.5)
        self.assertIn("alpha_s=0.5", repr(light))
        self.assertIn("texture_rect=(0.0, 0.0, 100.0, 100.0)", repr(light))
        with self.assertRaisesRegex(AttributeError, "no field 'alpah_s' .*'alpha_s'"):
            light.alpah_s = 0.3
        with self.assertRaises(AttributeError):
            self.plugin.default_light(alpah_s=0.3)
        with tempfile.TemporaryDirectory() as work:
            path = pathlib.Path(work) / "scene.svg"
            path.write_text(SCENE)
            scene = self.plugin.load_scene(path)  # os.PathLike wherever a path is taken
            self.assertIn("1 raised objects", repr(scene))
            light = self.plugin.default_light(texture_rect=scene.canvas)
            with self.assertRaisesRegex(ValueError, "quality must be one of draft, preview, "
                                                    "final, reference, got 'best'"):
                self.plugin.render(scene, light, quality="best")
            with self.assertRaises(ValueError):
                self.plugin.render(scene, light, composite="png")
            image = self.plugin.render(scene, light, quality="draft")
            self.assertEqual(repr(image), "<dlls.Image 40 x 30, RGB float (linear)>")
            a = numpy.asarray(image)
            self.assertEqual((a.dtype, a.shape), (numpy.float32, (30, 40, 3)))
            self.assertEqual(image._repr_png_()[:8], b"\x89PNG\r\n\x1a\n")
            self.plugin.write_image(pathlib.Path(work) / "e.png", image)
            self.assertTrue((pathlib.Path(work) / "e.png").exists())

            # A callback's exception reaches the caller (the render cancelled underneath).
            class Stop(Exception):
                pass

            def progress(fraction):
                raise Stop("from the callback")
            with self.assertRaisesRegex(Stop, "from the callback"):
                self.plugin.render(scene, light, quality="final", progress=progress)
            # Too large for one call: the plugin's limit, before any allocation.
            with self.assertRaises(dlls.Error) as e:
                self.plugin.render(scene, light, scale=1000)
            self.assertEqual(e.exception.name, "DLLS_ERR_LIMIT")
        # Every public method says what it does.
        for cls in (dlls.Plugin, dlls.Scene, dlls.Image, dlls.Gel, dlls.Accumulator):
            self.assertTrue(cls.__doc__, cls)
            for name, member in vars(cls).items():
                if callable(member) and not name.startswith("_"):
                    self.assertTrue(member.__doc__, "%s.%s" % (cls.__name__, name))

    def test_a_saved_renders_output_is_not_lit_again(self):
        # What a host added from a render (data-dlls-output) is not part of the scene.
        saved = SCENE.replace("</svg>", "<g data-dlls-output='light-layer'><rect width='40' "
                              "height='30' fill='#000'/><rect x='30' y='2' width='4' height='4' "
                              "data-height='9'/></g></svg>")
        plain, marked = (self.plugin.load_scene(data=d) for d in (SCENE, saved))
        self.assertEqual(marked.object_count, 1)
        light = self.plugin.default_light(texture_rect=plain.canvas, alpha_s=0.7)
        a, b = (self.plugin.render(s, light, quality="draft", composite=True).array()
                for s in (plain, marked))
        self.assertTrue(numpy.array_equal(a, b))

    def test_the_flagship_sample_with_its_stored_light_and_gel(self):
        path = os.path.join(SAMPLES, "still-life", "scene.svg")
        with open(path, "rb") as f:
            svg = f.read()
        light, gel_path = self.plugin.svg_read_light(svg)
        self.assertEqual(gel_path, "blinds.svg")
        gel = self.plugin.load_stored_gel(os.path.dirname(path), gel_path)
        scene = self.plugin.load_scene(path)
        e, c = self.plugin.render(scene, light, gel, scale=0.25, quality="preview",
                                  irradiance=True, composite=True)
        self.assertEqual((c.width, c.height), (200, 125))
        self.assertEqual(len(c.data), 200 * 125 * 4)
        lit = e.array()[..., 0]
        self.assertGreater(float(lit.max()), 0.5)       # the blinds' open slats
        self.assertLess(float(lit.min()), 0.05)         # their slats and the shadows
        with tempfile.TemporaryDirectory() as work:
            out = os.path.join(work, "lit.png")
            self.plugin.write_image(out, c)
            with open(out, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            deep = os.path.join(work, "deep.png")
            self.plugin.write_image(deep, c, bits=16, dpi=300)
            with open(deep, "rb") as f:
                png = f.read()
            self.assertEqual(png[24], 16)  # IHDR bit depth
            self.assertIn(b"pHYs\x00\x00\x2e\x23\x00\x00\x2e\x23\x01", png)  # 11811 px/m
            with self.assertRaises(dlls.Error) as e:
                self.plugin.write_image(deep, c, bits=12)
            self.assertIn("bits_per_channel", e.exception.message)
        with self.assertRaises(dlls.Error) as outside:
            self.plugin.load_stored_gel(os.path.join(SAMPLES, "poster"), "../still-life/blinds.svg")
        self.assertIn("outside the document's folder", str(outside.exception))

    def test_progressive_passes_converge_to_one_image(self):
        scene = self.plugin.load_scene(data=SCENE)
        light = self.plugin.default_light(texture_rect=scene.canvas, alpha_s=0.7,
                                          shadow_dir=(1, 0.4), blur_a=2, blur_b=1)
        accumulator = self.plugin.accumulator()
        stats = {}
        for _ in range(200):
            e = accumulator.render_pass(scene, light, stats=stats)
            if stats["converged"]:
                break
        self.assertTrue(stats["converged"])
        self.assertGreaterEqual(stats["pass"], 1)
        # Once converged, a further pass changes nothing.
        again = accumulator.render_pass(scene, light, stats=stats)
        self.assertTrue(numpy.array_equal(e.array(), again.array()))
        self.assertEqual(e.array().shape, (30, 40, 3))

    def test_documents_round_trip(self):
        light = self.plugin.default_light(texture_rect=(1, 2, 30, 20), alpha_s=0.5,
                                          shadow_dir=(0, 1), blur_a=3)
        text = self.plugin.light_to_json(light, "gel.png")
        back, gel = self.plugin.light_from_json(text)
        self.assertEqual(gel, "gel.png")
        self.assertEqual((back.alpha_s, back.blur_a, tuple(back.shadow_dir)), (0.5, 3.0, (0, 1)))
        stored = self.plugin.svg_write_light(SCENE, light, "gel.png")
        self.assertIn(b"dlls", stored)
        back, gel = self.plugin.svg_read_light(stored)
        self.assertEqual((gel, back.texture_rect.width), ("gel.png", 30.0))
        removed = self.plugin.svg_write_light(stored, None)
        self.assertIsNone(self.plugin.svg_read_light(removed))

    def test_several_lights_render_sum_and_store(self):
        scene = self.plugin.load_scene(data=SCENE)
        left = self.plugin.default_light(texture_rect=(0, 0, 20, 30), alpha_s=1.0)
        right = self.plugin.default_light(texture_rect=(20, 0, 20, 30), alpha_s=1.0)
        lights = [{"light": left, "name": "left"},
                  {"light": right, "color": (0.25, 0.5, 1.0), "name": "right"}]
        e = self.plugin.render_lights(scene, lights, quality="draft").array()
        self.assertAlmostEqual(float(e[25, 5, 0]), 1.0, delta=1e-3)
        self.assertAlmostEqual(float(e[25, 35, 0]), 0.25, delta=1e-3)
        self.assertAlmostEqual(float(e[25, 35, 2]), 1.0, delta=1e-3)
        # The set is its lights rendered alone, tinted and summed.
        alone = self.plugin.render(scene, right, quality="draft").array()
        self.assertTrue(numpy.array_equal(e[..., 1], numpy.float32(0.5) * alone[..., 1] +
                                          self.plugin.render(scene, left, quality="draft")
                                          .array()[..., 1]))
        accumulator = self.plugin.accumulator()
        stats = {}
        for _ in range(200):
            p = accumulator.render_lights_pass(scene, lights, quality="final", stats=stats)
            if stats["converged"]:
                break
        self.assertTrue(stats["converged"])
        self.assertEqual(p.array().shape, (30, 40, 3))
        stored = self.plugin.svg_write_lights(SCENE, [{"light": left, "gel": "g.png",
                                                       "name": "left"},
                                                      {"light": right, "color": (1, 0, 0)}],
                                              ambient=(0.1, 0.2, 0.3))
        back, ambient = self.plugin.svg_read_lights(stored)
        self.assertEqual(ambient, (0.1, 0.2, 0.3))
        self.assertEqual([(l["name"], l["gel"], l["color"]) for l in back],
                         [("left", "g.png", (1.0, 1.0, 1.0)), ("", "", (1.0, 0.0, 0.0))])
        self.assertIn("dlls.lights", self.plugin.lights_to_json(back, ambient))
        self.assertEqual(self.plugin.svg_write_lights(stored, back, ambient), stored)
        with self.assertRaises(dlls.Error) as e:
            self.plugin.render_lights(scene, [{"light": left, "name": "x"},
                                              {"light": right, "name": "x"}])
        self.assertEqual(e.exception.name, "DLLS_ERR_INVALID_ARGUMENT")
        self.assertIn("lights[1]", e.exception.message)

    def test_a_gel_the_document_embeds(self):
        svg = ("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 4 3'><defs><image id='g' "
               "width='1' height='1' href='data:image/svg+xml,%3Csvg xmlns=%22http://www.w3.org/"
               "2000/svg%22 viewBox=%220 0 1 1%22%3E%3Crect width=%221%22 height=%221%22 "
               "fill=%22%2300ff00%22/%3E%3C/svg%3E'/></defs></svg>")
        gel = self.plugin.load_embedded_gel(svg, "g")
        scene = self.plugin.load_scene(data=svg)
        light = self.plugin.default_light(texture_rect=scene.canvas, alpha_s=1.0)
        e = self.plugin.render(scene, light, gel, quality="draft").array()
        self.assertLess(float(e[1, 2, 0]), 0.01)
        self.assertGreater(float(e[1, 2, 1]), 0.99)
        with self.assertRaises(dlls.Error) as missing:
            self.plugin.load_embedded_gel(svg, "nothing")
        self.assertEqual(missing.exception.name, "DLLS_ERR_PARSE")

    def test_errors_carry_the_code_name_and_message(self):
        light = self.plugin.default_light(alpha_s=1.5)
        with self.assertRaises(dlls.Error) as e:
            self.plugin.validate(light)
        self.assertEqual((e.exception.code, e.exception.name), (1, "DLLS_ERR_INVALID_ARGUMENT"))
        self.assertIn("alpha_s", e.exception.message)
        with self.assertRaises(dlls.Error) as e:
            self.plugin.load_scene(data=b"<svg")
        self.assertEqual(e.exception.name, "DLLS_ERR_PARSE")
        with self.assertRaises(dlls.Error) as e:
            self.plugin.light_from_json('{"format":"dlls.light","version":1,"alpha_s":"x"}')
        self.assertIn("alpha_s", e.exception.message)
        scene = self.plugin.load_scene(data=SCENE)
        with self.assertRaises(dlls.Error) as e:
            self.plugin.render(scene, self.plugin.default_light(), quality="draft",
                               progress=lambda f: True)
        self.assertEqual(e.exception.name, "DLLS_ERR_CANCELLED")


if __name__ == "__main__":
    unittest.main()
