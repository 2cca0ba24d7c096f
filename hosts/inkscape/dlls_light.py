#!/usr/bin/env python3
"""Inkscape effect: lights the document with a DLLS light, rendered through the plugin's C ABI
(the dlls Python binding), and inserts the result as a locked layer of its own.

The light comes from the document's stored lights (all of them: a stored set renders every
light, each with its colour, under the set's ambient) or from the dialog; the document's own
folder (DOCUMENT_PATH, not the temporary copy Inkscape hands us) is where its images and stored
gels resolve. A second run replaces its layer. With "store", the light is written back into the
document's metadata (a gel is stored relative to the document's folder). A dialog light
replaces the stored light the dialog chooses (or is added after the last) and keeps the others;
the layer then shows the set as stored."""
import base64
import os
import re
import struct
import zlib
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
for candidate in (os.path.join(HERE, "python"), os.path.join(HERE, "..", "..", "sdk", "python")):
    if os.path.isdir(os.path.join(candidate, "dlls")):
        sys.path.insert(0, candidate)
        break

import inkex  # noqa: E402
from lxml import etree  # noqa: E402

import dlls  # noqa: E402
from dlls_progress import Progress  # noqa: E402

LAYER_ID = "dlls-light-layer"
# What this extension adds from a render carries this attribute: every host's scene loading
# (the plugin's) skips it, so a saved document is lit once, and the next run replaces it.
OUTPUT_MARKER = "data-dlls-output"
GEL_ID = "dlls-gel"
METADATA_ID = "dlls-light"
LIGHT_NS = "urn:dlls:light:1"


def linear_from_srgb(color):
    """A light's colour (linear RGB) from the dialog's sRGB colour."""
    def channel(v):
        c = v / 255.0
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4
    return tuple(channel(v) for v in list(color)[:3])


# The plugin's names for the light's fields, as the dialog labels them (its messages name them).
LABELS = {"texture_rect": "Texture rectangle", "shadow_dir": "Shadow direction",
          "alpha_s": "Shadow length α_s", "blur_a": "Blur semi-axis a",
          "blur_b": "Blur semi-axis b", "blur_angle_deg": "Blur angle",
          "alpha_e": "Emitter ratio α_e", "gel_height": "Gel height", "intensity": "Intensity",
          "ambient": "Ambient", "gel_rotation_deg": "Gel rotation", "gel_rotation": "Gel rotation"}


def in_dialog_terms(message):
    """A plugin message with the light's field names replaced by the dialog's labels."""
    for name in sorted(LABELS, key=len, reverse=True):
        message = re.sub(r"\b%s\b" % name, "\u201c%s\u201d" % LABELS[name], message)
    return message


# Renders above this many pixels go band by band (print sizes: an A4 page at 600 dpi is 35 Mpx),
# each band's rows encoded into the PNG as it comes, so memory follows a band, not the page
# (a quarter of a megapixel: the A4 page at final peaks at 274 MiB, against 412 with 1 Mpx bands,
# in the same time).
BAND_PIXELS = int(os.environ.get("DLLS_INKSCAPE_BAND_PIXELS", str(1 << 18)))


class Cancelled(Exception):
    """The progress window's Cancel."""


class PngStream:
    """An RGBA 8-bit PNG written row band by row band (zlib's stream: no whole image)."""

    def __init__(self, width, height):
        self.width, self.parts = width, [b"\x89PNG\r\n\x1a\n"]
        self.chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
        self.deflate = zlib.compressobj(6)

    def chunk(self, kind, data):
        self.parts.append(struct.pack(">I", len(data)) + kind + data +
                          struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))

    def add(self, rgba):
        """Rows of RGBA bytes, width * 4 each."""
        stride = self.width * 4
        rows = b"".join(b"\x00" + rgba[k:k + stride] for k in range(0, len(rgba), stride))
        out = self.deflate.compress(rows)
        if out:
            self.chunk(b"IDAT", out)

    def finish(self):
        self.chunk(b"IDAT", self.deflate.flush())
        self.chunk(b"IEND", b"")
        return b"".join(self.parts)


def parse_rect(text):
    try:
        values = [float(v) for v in text.replace(" ", ",").split(",") if v]
    except ValueError:
        values = []
    if len(values) != 4 or not (values[2] > 0 and values[3] > 0):
        raise inkex.AbortExtension("Texture rectangle: four numbers x,y,w,h with w and h above "
                                   "0, got '%s'." % text)
    return tuple(values)


class DllsLight(inkex.EffectExtension):
    def add_arguments(self, pars):
        pars.add_argument("--tab", default="light")
        pars.add_argument("--source", default="document", choices=["document", "dialog"])
        pars.add_argument("--gel", default="")
        pars.add_argument("--rect", default="")
        pars.add_argument("--units", default="document",
                          choices=["document", "mm", "px", "in", "pt", "cm"])
        for name, default in (("shadow_dx", 1.0), ("shadow_dy", 1.0), ("alpha_s", 0.8),
                              ("blur_a", 0.0), ("blur_b", 0.0), ("blur_angle", 0.0),
                              ("alpha_e", 0.0), ("gel_height", 0.0), ("intensity", 1.0),
                              ("gel_rotation", 0.0),
                              ("ambient", 0.2), ("dpi", 96.0)):
            pars.add_argument("--" + name, type=float, default=default)
        pars.add_argument("--mode", default="lightmap", choices=["lit", "lightmap"])
        pars.add_argument("--quality", default="final", choices=["final", "preview", "draft"])
        pars.add_argument("--store", type=inkex.Boolean, default=True)
        pars.add_argument("--embed_gel", type=inkex.Boolean, default=False)
        pars.add_argument("--light_index", type=int, default=1)
        pars.add_argument("--name", default="")
        pars.add_argument("--color", type=inkex.Color, default=inkex.Color("white"))

    def effect(self):
        svg = self.svg
        # Our last result is not part of the scene (the plugin skips it too; removed here so
        # that this run's replaces it).
        for old in svg.xpath("//*[@%s or @id='%s']" % (OUTPUT_MARKER, LAYER_ID)):
            if old.getparent() is not None:
                old.getparent().remove(old)
        path = self.document_path() or ""
        folder = os.path.dirname(os.path.abspath(path)) if path else None
        data = svg.tostring()
        try:
            plugin = dlls.Plugin()
            scene = plugin.load_scene(data=data, base_dir=folder)
            stored = self.stored_lights(plugin, data)
            if stored and self.options.source == "document":
                lights, ambient = stored
                gels = [self.stored_gel(plugin, data, folder, l["gel"]) for l in lights]
                png = self.render_set(plugin, scene, lights, gels, ambient)
            else:
                light, gel, reference = self.light(plugin, scene, data, folder, stored)
                lights, gels = self.with_dialog_light(plugin, data, folder, stored, light, gel,
                                                      reference)
                ambient = (light.ambient,) * 3
                if self.is_plain(lights):  # one light the one-light form says (any plugin)
                    png = self.render(plugin, scene, light, gel)
                else:  # several, coloured, named or turned: the light-set path (ABI 1.6)
                    png = self.render_set(plugin, scene, lights, gels, ambient)
                if self.options.store:
                    self.store(plugin, lights, ambient)
        except dlls.Error as e:
            raise inkex.AbortExtension("DLLS: %s" % in_dialog_terms(e.message))
        self.insert_layers(png, scene.canvas)

    def with_dialog_light(self, plugin, data, folder, stored, light, gel, reference):
        """(lights, gels): the stored set with the dialog's light in the chosen place."""
        o = self.options
        lights = list(stored[0]) if stored else []
        index = o.light_index - 1
        if not 0 <= index <= len(lights):
            raise inkex.AbortExtension("Light %d: the document stores %d light(s); %d adds one."
                                       % (o.light_index, len(lights), len(lights) + 1))
        gels = [self.stored_gel(plugin, data, folder, l["gel"]) if k != index else None
                for k, l in enumerate(lights)]
        old = lights[index] if index < len(lights) else {}
        name = o.name or old.get("name", "")
        # Unchanged, the stored light's turn and colour stay.
        rotation = o.gel_rotation if self.changed("gel_rotation") or not old else \
            old.get("gel_rotation", 0.0)
        white = list(o.color)[:3] == [255, 255, 255]
        color = old.get("color", (1.0, 1.0, 1.0)) if old and white else linear_from_srgb(o.color)
        entry = {"light": light, "gel": reference, "gel_rotation": rotation, "color": color,
                 "name": name}
        if index == len(lights):
            lights.append(entry)
            gels.append(gel)
        else:
            lights[index] = entry
            gels[index] = gel
        return lights, gels

    @staticmethod
    def is_plain(lights):
        (one,) = lights if len(lights) == 1 else (None,)
        return bool(one) and not one.get("name") and not one.get("gel_rotation") and \
            tuple(one.get("color", (1.0, 1.0, 1.0))) == (1.0, 1.0, 1.0)

    @staticmethod
    def stored_lights(plugin, data):
        """(lights, ambient) the document stores, or None (an older plugin: its one light)."""
        try:
            return plugin.svg_read_lights(data)
        except dlls.Error as e:
            if e.name != "DLLS_ERR_UNSUPPORTED":
                raise
        one = plugin.svg_read_light(data)
        if not one:
            return None
        light, reference = one
        return [{"light": light, "gel": reference, "color": (1.0, 1.0, 1.0), "name": ""}], \
            (light.ambient,) * 3

    @staticmethod
    def stored_gel(plugin, data, folder, reference):
        if reference.startswith("#"):  # embedded in the document itself
            return plugin.load_embedded_gel(data, reference[1:])
        if reference and not folder:
            raise inkex.AbortExtension("Save the document first: its light's gel %s is "
                                       "relative to the document's folder." % reference)
        return plugin.load_stored_gel(folder, reference) if reference else None

    def length(self, value):
        """A dialog length in the document's user units (from the unit the dialog says)."""
        unit = self.options.units
        return value if unit == "document" else self.svg.unittouu("%r%s" % (value, unit))

    def changed(self, name):
        """Whether the dialog's field differs from its default (an unchanged field keeps the
        stored light's value, as dlls-demo store's options do)."""
        return getattr(self.options, name) != self.arg_parser.get_default(name)

    def light(self, plugin, scene, data, folder, stored=None):
        """(light params, gel handle or None, the gel reference to store): the stored light
        being set (the chosen one), with the fields the dialog changes; else the defaults over
        the page, with the dialog's."""
        o = self.options
        index = o.light_index - 1
        base = stored[0][index] if stored and 0 <= index < len(stored[0]) else None
        light = plugin.default_light(texture_rect=scene.canvas)
        if base:
            light = base["light"]
            light.ambient = stored[1][0]
        fields = {"shadow_dx": None, "shadow_dy": None, "alpha_s": "alpha_s",
                  "blur_a": "blur_a", "blur_b": "blur_b", "blur_angle": "blur_angle_deg",
                  "alpha_e": "alpha_e", "gel_height": "gel_height", "intensity": "intensity",
                  "ambient": "ambient"}
        lengths = ("blur_a", "blur_b", "gel_height")
        for option, field in fields.items():
            if field and (not base or self.changed(option)):
                value = getattr(o, option)
                setattr(light, field, self.length(value) if option in lengths else value)
        if not base or self.changed("shadow_dx") or self.changed("shadow_dy"):
            light.shadow_dir = (o.shadow_dx, o.shadow_dy)
        if o.rect:
            light.texture_rect = tuple(self.length(v) for v in parse_rect(o.rect))
        plugin.validate(light)
        if not o.gel:
            if base and base.get("gel"):  # the stored gel stays
                return light, self.stored_gel(plugin, data, folder, base["gel"]), base["gel"]
            return light, None, ""
        gel_path = os.path.abspath(o.gel)
        reference = ""
        if o.embed_gel:
            return light, plugin.load_gel(gel_path), self.embed(gel_path)
        if folder and os.path.commonpath([folder, gel_path]) == folder:
            reference = os.path.relpath(gel_path, folder)
        elif o.store:
            inkex.errormsg("The gel %s is outside the document's folder: the stored light names "
                           "no gel (copy the gel beside the document to keep it)." % o.gel)
        return light, plugin.load_gel(gel_path), reference

    def embed(self, path):
        """Puts the gel file into <defs> as a data: URL; returns the stored light's reference."""
        with open(path, "rb") as f:
            data = f.read()
        if data[:8] == b"\x89PNG\r\n\x1a\n":
            media = "image/png"
        elif data[:3] == b"\xff\xd8\xff":
            media = "image/jpeg"
        elif b"<svg" in data[:4096]:
            media = "image/svg+xml"
        else:
            raise inkex.AbortExtension("Only PNG, JPEG and SVG gels can be embedded (an SVG "
                                       "document cannot show an EXR); %s is neither." % path)
        old = self.svg.getElementById(GEL_ID)
        if old is not None:
            old.getparent().remove(old)
        image = etree.SubElement(self.svg.defs, "{http://www.w3.org/2000/svg}image", id=GEL_ID)
        image.set("width", "1")
        image.set("height", "1")
        image.set("{http://www.w3.org/1999/xlink}href",
                  "data:%s;base64,%s" % (media, base64.b64encode(data).decode()))
        return "#" + GEL_ID

    def render(self, plugin, scene, light, gel):
        """The layer's PNG bytes under the dialog's light (see rendered)."""
        return self.rendered(lambda **request: plugin.render(scene, light, gel, **request),
                             plugin, scene, (light.ambient,) * 3)

    def render_set(self, plugin, scene, lights, gels, ambient):
        """As render(), for the document's stored lights."""
        items = [dict(l, gel=g) for l, g in zip(lights, gels)]
        return self.rendered(
            lambda **request: plugin.render_lights(scene, items, ambient, **request), plugin,
            scene, ambient)

    def rendered(self, render, plugin, scene, ambient):
        """The layers' PNG bytes, as [(png, blend mode)]: the light map (the default: the
        light alone, on the canvas and on each raised object at its own top, as the factor a
        multiply of the design needs; the design stays as it is) and, where the light is
        brighter than the design, what a color-dodge over it adds; or a picture of the lit
        design."""
        o = self.options
        scale = scene.px_per_unit * o.dpi / 96.0
        width = max(1, int(-(-scene.canvas[2] * scale // 1)))
        height = max(1, int(-(-scene.canvas[3] * scale // 1)))
        kinds = [dict(composite="srgb8")] if o.mode == "lit" else \
            [dict(light_map=True, composite="srgb8"),
             dict(light_map="brighten", composite="srgb8")]
        streams = [PngStream(width, height) for _ in kinds]
        brightens = False
        rows = max(1, min(height, BAND_PIXELS // width))
        calls = len(kinds) * -(-height // rows)
        progress = Progress("%d x %d px at %s" % (width, height, o.quality))
        try:
            for y0 in range(0, height, rows):
                window = (0, y0, width, min(height, y0 + rows))
                for k, (kind, stream) in enumerate(zip(kinds, streams)):
                    done = (y0 // rows) * len(kinds) + k

                    def report(fraction, done=done):
                        if progress((done + fraction) / calls):
                            raise Cancelled()
                    band = render(scale=scale, quality=o.quality, window=window,
                                  progress=report, **kind).data
                    if k == 1:  # (alpha is 255 throughout: another non-zero byte brightens)
                        brightens |= len(band) - band.count(0) > len(band) // 4
                    stream.add(band)
        except Cancelled:
            raise inkex.AbortExtension("DLLS: cancelled; the document is unchanged.")
        finally:
            progress.close()
        if o.mode == "lit":
            return [(streams[0].finish(), None)]
        layers = [(streams[0].finish(), "multiply")]
        if brightens:
            layers.append((streams[1].finish(), "color-dodge"))
        return layers

    def store(self, plugin, lights, ambient):
        # In the document tree (Inkscape re-serializes it: the namespace moves to the root,
        # quotes become entities), with the plugin's JSON: the one-light form when it says
        # the light, else the set's.
        if self.is_plain(lights):
            text = plugin.light_to_json(lights[0]["light"], lights[0]["gel"])
        else:
            text = plugin.lights_to_json(lights, ambient)
        elements = self.svg.xpath("//*[local-name()='light' and namespace-uri()='%s']"
                                  % LIGHT_NS)
        for extra in elements[1:]:
            extra.getparent().remove(extra)
        if elements:
            elements[0].text = text
            return
        metadata = etree.Element("{http://www.w3.org/2000/svg}metadata", id=METADATA_ID)
        etree.SubElement(metadata, "{%s}light" % LIGHT_NS, nsmap={"dlls": LIGHT_NS}).text = text
        self.svg.insert(0, metadata)

    def insert_layers(self, layers, canvas):
        for k, (png, blend) in enumerate(layers):
            self.insert_layer(png, canvas, blend, LAYER_ID if k == 0 else LAYER_ID + "-brighten")

    def insert_layer(self, png, canvas, blend, layer_id):
        layer = inkex.Layer.new("DLLS light" if layer_id == LAYER_ID else "DLLS light (brighter)")
        layer.set("id", layer_id)
        layer.set(OUTPUT_MARKER, "light-layer")
        layer.set("sodipodi:insensitive", "true")
        if blend:
            # Blended with everything beneath: the design's own elements stay vectors, lit as
            # the plugin's factors say for an sRGB blend (SVG's).
            layer.style["mix-blend-mode"] = blend
        image = inkex.Image()
        x, y, w, h = canvas
        image.set("x", "%.10g" % x)
        image.set("y", "%.10g" % y)
        image.set("width", "%.10g" % w)
        image.set("height", "%.10g" % h)
        image.set("preserveAspectRatio", "none")
        image.set("xlink:href", "data:image/png;base64," + base64.b64encode(png).decode())
        layer.append(image)
        self.svg.append(layer)


if __name__ == "__main__":
    DllsLight().run()
