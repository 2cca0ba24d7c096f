"""The extension inside Inkscape itself: installed by hosts/inkscape/install.sh into a fresh
home's extensions folder, run by `inkscape --batch-process --actions=org.dlls.light.noprefs`
under Xvfb on a copy of the flagship sample, the result exported as SVG and PNG.

Environment: DLLS_PLUGIN, DLLS_DEMO, DLLS_SOURCE_DIR."""
import os
import random
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import unittest

from lxml import etree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_pixels import read_png  # noqa: E402

SOURCE = os.environ["DLLS_SOURCE_DIR"]
DEMO = os.environ["DLLS_DEMO"]
# A card with text, a path and a raised tile (mm, Inkscape's default document units).
CARD = ("<svg xmlns='http://www.w3.org/2000/svg' width='90mm' height='50mm' viewBox='0 0 90 50'>"
        "<rect width='90' height='50' fill='#f2ede4'/>"
        "<path d='M5 40 C 20 30, 40 48, 60 38' stroke='#335' stroke-width='1.5' fill='none'/>"
        "<text x='8' y='14' font-family='sans-serif' font-size='8' fill='#222'>Lit card</text>"
        "<rect id='tile' x='55' y='12' width='20' height='14' fill='#c04030' data-height='6'/>"
        "</svg>")


def install(home, env):
    subprocess.run(["bash", os.path.join(SOURCE, "hosts", "inkscape", "install.sh"),
                    os.environ["DLLS_PLUGIN"]], check=True, env=env)


def with_display(command, env):
    """command run under an X server of its own (private_display: xvfb-run -a races other
    tests for a display number, and loses under a parallel ctest)."""
    server, display = private_display()
    try:
        return subprocess.run(command, env=dict(env, DISPLAY=display), capture_output=True,
                              timeout=240)
    finally:
        server.terminate()
        server.wait()


def inkscape(env, document, actions):
    return with_display(["inkscape", "--batch-process", "--actions=" + actions, document], env)


class InsideInkscape(unittest.TestCase):
    def test_the_light_stays_vector_and_matches_the_demo(self):
        """The default output multiplies the light over the design: Inkscape's own rendering
        of the result matches dlls-demo render --light-art at the same dpi, and its PDF keeps
        the text as text and the art as paths (the light map is the one image)."""
        with tempfile.TemporaryDirectory() as home:
            env = dict(os.environ, HOME=home, PATH="/usr/bin:/bin")
            env.pop("DOCUMENT_PATH", None)
            install(home, env)
            for name in ("scene.svg", "blinds.svg"):
                shutil.copy(os.path.join(SOURCE, "samples", "still-life", name), home)
            lit_svg = os.path.join(home, "lit.svg")
            ours, theirs = os.path.join(home, "inkscape.png"), os.path.join(home, "demo.png")
            p = inkscape(env, os.path.join(home, "scene.svg"),
                         "org.dlls.light.noprefs;export-filename:%s;export-do;"
                         "export-filename:%s;export-dpi:96;export-do" % (lit_svg, ours))
            self.assertTrue(os.path.exists(ours), p.stderr.decode("utf-8", "replace"))
            subprocess.run([DEMO, "render", os.path.join(home, "scene.svg"), "-o", theirs,
                            "--light-art", "--quality", "preview", "--dpi", "96"], check=True,
                           env=env)
            with open(ours, "rb") as f:
                w, h, ch, a = read_png(f.read())
            with open(theirs, "rb") as f:
                w2, h2, ch2, b = read_png(f.read())
            self.assertEqual((w, h), (w2, h2))
            close = total = 0
            for y in range(h):
                for x in range(w):
                    total += 1
                    close += all(abs(a[y][x * ch + c] - b[y][x * ch2 + c]) <= 3 for c in range(3))
            print("within 3/255: %.2f %% of %d pixels" % (100.0 * close / total, total))
            self.assertGreaterEqual(close / total, 0.98)
            # The design's elements are all still there; what was added is the light's layers
            # (a multiply, and a color-dodge where the light is above 1), marked as output.
            tree = etree.parse(lit_svg)
            ns = {"svg": "http://www.w3.org/2000/svg"}
            original = etree.parse(os.path.join(home, "scene.svg"))
            added = tree.xpath("//*[@data-dlls-output]//svg:image", namespaces=ns)
            self.assertIn(len(added), (1, 2))
            self.assertEqual(len(tree.xpath("//svg:image", namespaces=ns)),
                             len(original.xpath("//svg:image", namespaces=ns)) + len(added))
            blends = [g.get("style") for g in tree.xpath("//*[@data-dlls-output]")]
            self.assertIn("mix-blend-mode:multiply", blends[0].replace(" ", ""))

            # PDF: text stays text, paths stay paths; the light's layers are the only images.
            card = os.path.join(home, "card.svg")
            with open(card, "w") as f:
                f.write(CARD)
            pdf = os.path.join(home, "card.pdf")
            p = inkscape(env, card, "org.dlls.light.noprefs;export-filename:%s;export-do" % pdf)
            self.assertTrue(os.path.exists(pdf), p.stderr.decode("utf-8", "replace"))
            text = subprocess.run(["pdftotext", pdf, "-"], capture_output=True, text=True,
                                  check=True).stdout
            self.assertIn("Lit card", text)
            images = subprocess.run(["pdfimages", "-list", pdf], capture_output=True, text=True,
                                    check=True).stdout.strip().splitlines()[2:]
            self.assertIn(len(images), (1, 2), images)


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
            # The progress window opens at once, inside Inkscape (it must not stop it).
            p = with_display(["inkscape", "--batch-process", "--actions=" + actions,
                              os.path.join(home, "scene.svg")],
                             dict(env, DLLS_INKSCAPE_PROGRESS_AFTER="0"))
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


def private_display():
    """(Xvfb process, DISPLAY) of a fresh X server of our own, once it accepts clients. The
    number is drawn at random and a server that cannot have it (another holds its lock) or
    accepts no client within 20 s is replaced: xvfb-run -a and -displayfd both lost races to
    servers other tests start at the same time (-displayfd's server wrote its number again
    while probing, and died of the closed pipe). What the last one said is in the error."""
    said = ""
    chooser = random.Random()
    for attempt in range(12):
        display = ":%d" % chooser.randrange(1000, 60000)
        with tempfile.TemporaryFile() as log:
            server = subprocess.Popen(["Xvfb", display, "-noreset", "-screen", "0",
                                       "1024x768x24", "-nolisten", "tcp"], stderr=log)
            env = dict(os.environ, DISPLAY=display)
            deadline = time.monotonic() + 20
            while server.poll() is None and time.monotonic() < deadline:
                if subprocess.run(["xdotool", "getdisplaygeometry"], env=env,
                                  capture_output=True).returncode == 0:
                    time.sleep(0.2)  # (the answer was ours only if our server still runs)
                    if server.poll() is None:
                        return server, display
                time.sleep(0.1)
            server.terminate()
            server.wait()
            log.seek(0)
            said = log.read().decode(errors="replace").strip()[-400:]
    raise RuntimeError("no Xvfb server accepted a client (the last said: %r)" % said)


class ProgressWindow(unittest.TestCase):
    """A long render shows a progress window with a working Cancel (Inkscape shows an effect
    none); headless, or quick, it shows nothing and renders the same document."""

    def run_extension(self, display, cancel):
        sample = os.path.join(SOURCE, "samples", "still-life", "scene.svg")
        env = dict(os.environ, DLLS_INKSCAPE_PROGRESS_AFTER="0", DOCUMENT_PATH=sample,
                   DLLS_INKSCAPE_BAND_PIXELS="8000",
                   PYTHONPATH="/usr/share/inkscape/extensions")
        env.pop("DISPLAY", None)
        if display:
            env["DISPLAY"] = display
        script = os.path.join(SOURCE, "hosts", "inkscape", "dlls_light.py")
        # (Long enough, 1.6 Mpx at final in 200 bands, that a loaded machine still sees it.)
        p = subprocess.Popen(["/usr/bin/python3", script, "--quality=final", "--dpi=192", sample],
                             env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        # Its output is read meanwhile (a full pipe would stop it before it ends).
        output = {}
        reader = threading.Thread(target=lambda: output.update(
            zip(("out", "err"), p.communicate(timeout=240))))
        reader.start()
        seen = []
        while display and p.poll() is None and not seen:
            seen = subprocess.run(["xdotool", "search", "--name", "DLLS: rendering"], env=env,
                                  capture_output=True, text=True).stdout.split()
            time.sleep(0.05)
        if seen and cancel:
            geometry = subprocess.run(["xdotool", "getwindowgeometry", seen[0]], env=env,
                                      capture_output=True, text=True, check=True).stdout
            w, h = (int(v) for v in geometry.split("Geometry:")[1].split()[0].split("x"))
            subprocess.run(["xdotool", "mousemove", "--window", seen[0], str(w // 2),
                            str(h - 20), "click", "1"], env=env, check=True)
        reader.join()
        return p.returncode, output["out"], output["err"].decode("utf-8", "replace"), bool(seen)

    def test_a_long_render_shows_its_progress_and_can_be_cancelled(self):
        server, display = private_display()
        try:
            status, shown, err, seen = self.run_extension(display, cancel=False)
            self.assertEqual(status, 0, err)
            self.assertTrue(seen)
            # Nothing on stderr: Inkscape shows it in a dialog, and in batch waits on it (the
            # gi import's ImportWarning had hung the menu action below).
            self.assertEqual(err, "")
            status, _, err, seen = self.run_extension(display, cancel=True)
            self.assertTrue(seen)
            self.assertNotEqual(status, 0)
            self.assertIn("DLLS: cancelled; the document is unchanged.", err)
            self.assertNotIn("Traceback", err)
        finally:
            server.terminate()
            server.wait()
        status, headless, err, seen = self.run_extension(None, cancel=False)
        self.assertEqual(status, 0, err)
        self.assertEqual(shown, headless)  # the window changes nothing in the document


if __name__ == "__main__":
    unittest.main()
