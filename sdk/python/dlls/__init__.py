"""dlls: Python binding of the DLLS plugin's C ABI (ctypes; numpy optional).

    import dlls
    plugin = dlls.Plugin()                        # the search path, as dlls::findPluginModule
    scene = plugin.load_scene("scene.svg")
    light = plugin.default_light(texture_rect=scene.canvas, alpha_s=0.6, shadow_dir=(1, 0.3))
    image = plugin.render(scene, light, scale=2, quality="preview", composite=True)
    plugin.write_image("lit.png", image)

Failures raise dlls.Error carrying the result code, its name and the plugin's message; a bad
keyword value (quality="best") is a ValueError, a misspelt light field an AttributeError.
"""
import ctypes as C
import os
import shutil
import subprocess
import tempfile

from . import abi

__all__ = ["Error", "Plugin", "Scene", "Gel", "Image", "Accumulator", "find_plugin",
           "__version__"]
__version__ = "0.1.0"  # the project's (CMakeLists.txt, pyproject.toml: tested to agree)

PLUGIN_FILE = "libdlls.so"
# One render call's budget (dlls_render.h: DLLS_MAX_RENDER_SIDE, DLLS_MAX_RENDER_PIXELS).
MAX_RENDER_SIDE, MAX_RENDER_PIXELS = 16384, 1 << 26


class Error(Exception):
    """A failed plugin call: code (DLLS_ERR_*), name ("DLLS_ERR_IO") and the plugin's message."""

    def __init__(self, code, name, message):
        super().__init__(message)
        self.code, self.name, self.message = code, name, message

    def __repr__(self):
        return "dlls.Error(%s: %s)" % (self.name, self.message)


def _choice(value, choices, what):
    """choices[value], or a ValueError naming the choices."""
    if isinstance(value, str):
        if value not in choices:
            raise ValueError("%s must be one of %s, got %r" % (what, ", ".join(choices), value))
        return choices[value]
    return value


def _install_plugin_dirs():
    """The installed plugin folder: relative to this package (the tree as installed, moved or
    not), then as installed (this package pip-installed elsewhere from the installed tree)."""
    try:
        from . import _install  # written by `cmake --install`
    except ImportError:
        return []
    return [os.path.normpath(os.path.join(os.path.dirname(__file__), _install.PLUGIN_DIR)),
            getattr(_install, "PLUGIN_DIR_INSTALLED", None)]


def _pkg_config_plugin_dir():
    """The installed SDK's plugin folder as pkg-config reports it, or None."""
    tool = shutil.which("pkg-config")
    if not tool:
        return None
    try:
        out = subprocess.run([tool, "--variable=plugindir", "dlls"], capture_output=True,
                             text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    folder = out.stdout.strip() if out.returncode == 0 else ""
    return os.path.normpath(folder) if folder else None


def find_plugin(path=None):
    """The plugin module's path: `path`, else $DLLS_PLUGIN, else each folder of
    $DLLS_PLUGIN_PATH, else the installed plugin folder, else the source tree's build/bin,
    else the folder pkg-config's dlls package names."""
    if path:
        return os.fspath(path)
    if os.environ.get("DLLS_PLUGIN"):
        return os.environ["DLLS_PLUGIN"]
    folders = [f for f in os.environ.get("DLLS_PLUGIN_PATH", "").split(":") if f]
    folders += [f for f in _install_plugin_dirs() if f]
    here = os.path.dirname(os.path.abspath(__file__))
    folders.append(os.path.normpath(os.path.join(here, "..", "..", "..", "build", "bin")))
    pkg_config = _pkg_config_plugin_dir()
    if pkg_config:
        folders.append(pkg_config)
    for folder in folders:
        candidate = os.path.join(folder, PLUGIN_FILE)
        if os.access(candidate, os.R_OK):
            return candidate
    raise Error(9, "DLLS_ERR_IO", "no %s in %s (set DLLS_PLUGIN_PATH or DLLS_PLUGIN)"
                % (PLUGIN_FILE, ", ".join(folders)))


def _bytes(text):
    """UTF-8 bytes of a str or path (os.PathLike); bytes as they are."""
    if isinstance(text, os.PathLike):
        text = os.fspath(text)
    return text.encode("utf-8") if isinstance(text, str) else text


_FORMAT_NAMES = {abi.PIXEL_RGB_F32: "RGB float (linear)", abi.PIXEL_RGBA_F32:
                 "RGBA float (linear)", abi.PIXEL_RGBA8_SRGB: "RGBA 8-bit sRGB"}


class Image:
    """Pixels a render wrote: format abi.PIXEL_*, width x height, tightly packed rows.
    numpy.asarray(image) is its (height, width, channels) array; in a notebook it shows as
    a PNG."""

    def __init__(self, width, height, pixel_format, plugin=None):
        if not (0 < width <= MAX_RENDER_SIDE and 0 < height <= MAX_RENDER_SIDE and
                width * height <= MAX_RENDER_PIXELS):
            raise Error(11, "DLLS_ERR_LIMIT", "a %d x %d image is beyond one render call's "
                        "budget (%d per side, %d pixels; render it in windows)"
                        % (width, height, MAX_RENDER_SIDE, MAX_RENDER_PIXELS))
        self.width, self.height, self.format = width, height, pixel_format
        self.channels = 3 if pixel_format == abi.PIXEL_RGB_F32 else 4
        self.item = 1 if pixel_format == abi.PIXEL_RGBA8_SRGB else 4
        self.row_bytes = width * self.channels * self.item
        self.buffer = (C.c_uint8 * (self.row_bytes * height))()
        self._plugin = plugin  # (to encode _repr_png_)

    def __repr__(self):
        return "<dlls.Image %d x %d, %s>" % (self.width, self.height,
                                             _FORMAT_NAMES.get(self.format, self.format))

    def view(self):
        """The dlls_image_view over the pixels (for the C calls)."""
        return abi.dlls_image_view(C.cast(self.buffer, C.c_void_p), self.row_bytes, self.width,
                                   self.height, self.format, 0)

    @property
    def data(self):
        """The pixels' bytes, a copy."""
        return bytes(self.buffer)

    def array(self):
        """A numpy view (height, width, channels): float32, or uint8 for sRGB bytes."""
        import numpy
        dtype = numpy.uint8 if self.item == 1 else numpy.float32
        return numpy.frombuffer(self.buffer, dtype=dtype).reshape(
            self.height, self.width, self.channels)

    def __array__(self, dtype=None, copy=None):
        a = self.array()
        return a.astype(dtype) if dtype is not None else a

    def png(self, bits=8):
        """The image encoded as PNG bytes (float pixels are encoded to sRGB)."""
        if self._plugin is None:
            raise Error(13, "DLLS_ERR_UNSUPPORTED", "this image has no plugin to encode it")
        with tempfile.TemporaryDirectory() as work:
            path = os.path.join(work, "image.png")
            self._plugin.write_image(path, self, bits=bits)
            with open(path, "rb") as f:
                return f.read()

    def _repr_png_(self):
        return self.png() if self._plugin is not None else None


class _Handle:
    def __init__(self, plugin, handle, destroy):
        self._plugin, self._handle, self._destroy = plugin, handle, destroy

    def close(self):
        if self._handle:
            self._destroy(self._handle)
            self._handle = None

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class Scene(_Handle):
    """An SVG scene: canvas, px_per_unit, object_count, tallest_top, auto_gel_height."""

    def __repr__(self):
        x, y, w, h = self.canvas
        return "<dlls.Scene canvas %gx%g at (%g, %g), %d raised objects%s>" % (
            w, h, x, y, self.object_count, "" if self._handle else ", closed")

    def __init__(self, plugin, handle):
        super().__init__(plugin, handle, plugin._scene.destroy)
        info = abi.dlls_scene_info(struct_size=C.sizeof(abi.dlls_scene_info))
        plugin._check(plugin._scene.get_info(plugin._inst, handle, C.byref(info)))
        c = info.canvas
        self.canvas = (c.x, c.y, c.width, c.height)
        self.px_per_unit = info.px_per_unit or 1.0
        self.object_count = info.object_count
        self.tallest_top = info.tallest_top
        self.auto_gel_height = info.auto_gel_height

    def objects(self):
        """The raised objects: dicts of id, height, elevation, opacity, bounds, top (the
        highest point) and profile (data-profile's grammar)."""
        out = []
        for k in range(self.object_count):
            o = abi.dlls_object_info(struct_size=C.sizeof(abi.dlls_object_info))
            self._plugin._check(self._plugin._scene.get_object(
                self._plugin._inst, self._handle, k, C.byref(o)))
            b = o.bounds
            out.append({"id": o.id.decode("utf-8", "replace"), "height": o.height,
                        "elevation": o.elevation, "opacity": o.opacity,
                        "bounds": (b.x, b.y, b.width, b.height), "top": o.top,
                        "profile": o.profile.decode("utf-8", "replace")})
        return out


class Gel(_Handle):
    """A gel image loaded by the plugin (Plugin.load_gel and the like)."""

    def __init__(self, plugin, handle):
        super().__init__(plugin, handle, plugin._gel.destroy)

    def __repr__(self):
        return "<dlls.Gel%s>" % ("" if self._handle else " closed")


class Accumulator(_Handle):
    """Progressive refinement: each render_pass() improves the same view's estimate."""

    def __init__(self, plugin, handle):
        super().__init__(plugin, handle, plugin._progressive.accumulator_destroy)

    def __repr__(self):
        return "<dlls.Accumulator%s>" % ("" if self._handle else " closed")

    def render_pass(self, scene, light, gel=None, **request):
        """One bounded pass over the view; keywords and result as Plugin.render (pass
        stats={} to read "pass" and "converged")."""
        return self._plugin._render(scene, light, gel, self._handle, **request)

    def render_lights_pass(self, scene, lights, ambient=(0.2, 0.2, 0.2), **request):
        """One pass over several lights (dlls.progressive/2); see Plugin.render_lights."""
        return self._plugin._render(scene, None, None, self._handle,
                                    light_set=self._plugin._light_set(lights, ambient), **request)


def _optional_table(entry, id, struct):
    pointer = entry.get_interface(id)
    return C.cast(pointer, C.POINTER(struct)).contents if pointer else None


def _table(entry, id, struct):
    pointer = entry.get_interface(id)
    if not pointer:
        raise Error(13, "DLLS_ERR_UNSUPPORTED", "the plugin lacks the %s interface" % id.decode())
    return C.cast(pointer, C.POINTER(struct)).contents


class Plugin:
    """A loaded, initialized plugin module with one instance."""

    def __repr__(self):
        return "<dlls.Plugin %s %s (ABI %d.%d.%d) at %s>" % (
            getattr(self, "plugin_id", "?"), getattr(self, "plugin_version", "?"),
            *getattr(self, "abi_version", (0, 0, 0)), self.path)

    def __init__(self, path=None):
        self.path = find_plugin(path)
        try:
            self._module = C.CDLL(self.path, mode=os.RTLD_NOW | os.RTLD_LOCAL)
        except OSError as e:
            raise Error(9, "DLLS_ERR_IO", "cannot load plugin %s: %s" % (self.path, e)) from None
        try:
            entry = abi.dlls_plugin_entry.in_dll(self._module, abi.ENTRY_SYMBOL)
        except ValueError:
            raise Error(13, "DLLS_ERR_UNSUPPORTED",
                        "%s is not a DLLS plugin (no dlls_entry symbol)" % self.path) from None
        v = entry.abi_version
        self.abi_version = (v.major, v.minor, v.patch)
        if v.major != abi.ABI_MAJOR:
            raise Error(5, "DLLS_ERR_VERSION_MISMATCH", "plugin %s has ABI %d.%d.%d, this "
                        "binding speaks %d.x" % (self.path, v.major, v.minor, v.patch,
                                                 abi.ABI_MAJOR))
        self._entry = entry
        self.plugin_id = entry.plugin_id.decode()
        self.plugin_version = entry.plugin_version.decode()
        code = entry.init()
        if code != abi.OK:
            raise Error(code, "?", "plugin %s failed to initialize" % self.path)
        self._initialized = True
        self._core = _table(entry, abi.CORE_ID, abi.dlls_core_v1)
        self._light = _table(entry, abi.LIGHT_ID, abi.dlls_light_v1)
        self._scene = _table(entry, abi.SCENE_ID, abi.dlls_scene_v1)
        self._gel = _table(entry, abi.GEL_V3_ID, abi.dlls_gel_v3)
        self._renderer = _table(entry, abi.RENDER_ID, abi.dlls_render_v1)
        self._progressive = _table(entry, abi.PROGRESSIVE_ID, abi.dlls_progressive_v1)
        self._io = _table(entry, abi.IMAGE_IO_V2_ID, abi.dlls_image_io_v2)
        self._document = _table(entry, abi.DOCUMENT_ID, abi.dlls_document_v1)
        # Several lights (ABI 1.6): None with an older plugin.
        self._renderer2 = _optional_table(entry, abi.RENDER_V2_ID, abi.dlls_render_v2)
        self._progressive2 = _optional_table(entry, abi.PROGRESSIVE_V2_ID,
                                             abi.dlls_progressive_v2)
        self._document2 = _optional_table(entry, abi.DOCUMENT_V2_ID, abi.dlls_document_v2)
        # The light's parameters described (ABI 1.7): None with an older plugin.
        self._fields = _optional_table(entry, abi.LIGHT_FIELDS_ID, abi.dlls_light_fields_v1)
        inst = abi.instance()
        self._check(self._core.instance_create(None, C.byref(inst)))
        self._inst = inst

    def close(self):
        """Destroys the instance and deinitializes the module (scenes and gels first)."""
        if getattr(self, "_inst", None):
            self._core.instance_destroy(self._inst)
            self._inst = None
        if getattr(self, "_initialized", False):
            self._entry.deinit()
            self._initialized = False

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _check(self, code):
        if code == abi.OK:
            return
        buffer = C.create_string_buffer(4096)
        self._core.last_error(getattr(self, "_inst", None), buffer, len(buffer))
        raise Error(code, self._core.result_name(code).decode(),
                    buffer.value.decode("utf-8", "replace"))

    # The light.
    def default_light(self, **fields):
        """The default dlls_light_params, with `fields` set (texture_rect=(x, y, w, h),
        shadow_dir=(dx, dy), alpha_s=..., ...)."""
        light = abi.dlls_light_params(struct_size=C.sizeof(abi.dlls_light_params))
        self._check(self._light.params_default(self._inst, C.byref(light)))
        for name, value in fields.items():
            setattr(light, name, value)  # (an unknown name: AttributeError, the nearest named)
        return light

    def light_fields(self):
        """The light's parameters as the plugin describes them (dlls.light_fields/1): a list
        of dicts with name, unit, domain, summary, json_key, json_index, choices, minimum,
        maximum, default and flags (abi.FIELD_*). Raises Error with a plugin older than 1.7."""
        if self._fields is None:
            raise Error(13, "DLLS_ERR_UNSUPPORTED", "the plugin lacks dlls.light_fields/1")
        count = C.c_uint32()
        self._check(self._fields.count(self._inst, C.byref(count)))
        rows = []
        for k in range(count.value):
            info = abi.dlls_light_field_info(struct_size=C.sizeof(abi.dlls_light_field_info))
            self._check(self._fields.info(self._inst, k, C.byref(info)))
            row = {name: getattr(info, name) for name in
                   ("name", "unit", "domain", "summary", "json_key", "choices")}
            row = {k2: v.decode() for k2, v in row.items()}
            row.update(json_index=info.json_index, minimum=info.minimum, maximum=info.maximum,
                       default=info.default_value, flags=info.flags)
            rows.append(row)
        return rows

    def validate(self, light):
        """Raises Error (DLLS_ERR_INVALID_ARGUMENT, naming the field) for a light out of its
        domain."""
        self._check(self._light.validate(self._inst, C.byref(light)))

    def derive(self, light):
        """The derived 3-D light as a dict of the dlls_light_derived fields."""
        d = abi.dlls_light_derived(struct_size=C.sizeof(abi.dlls_light_derived))
        self._check(self._light.derive(self._inst, C.byref(light), C.byref(d)))
        return {name: (list(getattr(d, name)) if hasattr(getattr(d, name), "_length_")
                       else getattr(d, name)) for name, _ in d._fields_ if name != "struct_size"}

    # Scenes and gels.
    def load_scene(self, path=None, data=None, base_dir=None, allowed_dirs=(), heights=None,
                   profiles=None):
        """A scene from an SVG file (its folder is base_dir unless given) or bytes. heights:
        {element id: height or (height, elevation)} overriding data-height; profiles:
        {element id: "flat" | "bevel W" | "round W" | "dome" | "plane SLOPE ANGLE"} overriding
        data-profile (ABI 1.9)."""
        if data is None:
            path = os.fspath(path)
            with open(path, "rb") as f:
                data = f.read()
            if base_dir is None:
                base_dir = os.path.dirname(os.path.abspath(path))
        data = _bytes(data)
        overrides = list((heights or {}).items())
        table = (abi.dlls_height_override * max(1, len(overrides)))()
        for k, (id, h) in enumerate(overrides):
            height, elevation = (h, 0.0) if isinstance(h, (int, float)) else h
            table[k] = abi.dlls_height_override(_bytes(id), height, elevation)
        dirs = (C.c_char_p * max(1, len(allowed_dirs)))(*[_bytes(d) for d in allowed_dirs])
        desc = abi.dlls_scene_desc(struct_size=C.sizeof(abi.dlls_scene_desc))
        buffer = C.create_string_buffer(data, len(data))
        desc.svg_data = C.cast(buffer, C.c_void_p)
        desc.svg_size = len(data)
        desc.base_dir = _bytes(base_dir) if base_dir else None
        desc.override_count = len(overrides)
        desc.overrides = table if overrides else None
        desc.allowed_count = len(allowed_dirs)
        desc.allowed_dirs = dirs if allowed_dirs else None
        shapes = list((profiles or {}).items())
        shape_table = (abi.dlls_profile_override * max(1, len(shapes)))()
        for k, (id, shape) in enumerate(shapes):
            shape_table[k] = abi.dlls_profile_override(_bytes(id), _bytes(shape))
        desc.profile_count = len(shapes)
        desc.profiles = shape_table if shapes else None
        handle = abi.scene()
        self._check(self._scene.create(self._inst, C.byref(desc), C.byref(handle)))
        return Scene(self, handle)

    def load_gel(self, path):
        """A gel from an image file (PNG, JPEG, EXR or SVG)."""
        handle = abi.gel()
        self._check(self._gel.load_file(self._inst, _bytes(path), C.byref(handle)))
        return Gel(self, handle)

    def load_stored_gel(self, document_dir, reference, allowed_dirs=()):
        """The gel a document names, read only inside document_dir or allowed_dirs."""
        dirs = (C.c_char_p * max(1, len(allowed_dirs)))(*[_bytes(d) for d in allowed_dirs])
        handle = abi.gel()
        self._check(self._gel.load_stored(self._inst, _bytes(document_dir), _bytes(reference),
                                          dirs if allowed_dirs else None, len(allowed_dirs),
                                          C.byref(handle)))
        return Gel(self, handle)

    def load_embedded_gel(self, svg, id):
        """The gel a document embeds: the data: URL of its element `id` (a stored gel "#id")."""
        data = _bytes(svg)
        handle = abi.gel()
        self._check(self._gel.load_embedded(self._inst, data, len(data), _bytes(id),
                                            C.byref(handle)))
        return Gel(self, handle)

    def gel_from_pixels(self, width, height, rgba, srgb8=False):
        """A gel from straight-alpha RGBA: float32 linear (bytes or numpy) or sRGB bytes."""
        data = bytes(rgba) if not hasattr(rgba, "tobytes") else rgba.tobytes()
        fmt, item = (abi.PIXEL_RGBA8_SRGB, 1) if srgb8 else (abi.PIXEL_RGBA_F32, 4)
        if len(data) != width * height * 4 * item:
            raise Error(1, "DLLS_ERR_INVALID_ARGUMENT", "gel pixels: %d bytes for %d x %d"
                        % (len(data), width, height))
        buffer = C.create_string_buffer(data, len(data))
        view = abi.dlls_image_view(C.cast(buffer, C.c_void_p), width * 4 * item, width, height,
                                   fmt, 0)
        handle = abi.gel()
        self._check(self._gel.create(self._inst, C.byref(view), C.byref(handle)))
        return Gel(self, handle)

    # Rendering.
    def render(self, scene, light, gel=None, **request):
        """Renders a window of the pixel grid. Keywords: scale (pixels per canvas unit, 1),
        origin ((x, y), the canvas top-left), size ((w, h) pixels: the canvas at that scale),
        window ((x0, y0, x1, y1), instead of size), quality ("draft"|"preview"|"final"|
        "reference"), samples, seed, threads, light_art, light_map (the composite is then the
        light alone, to multiply over the design as a host draws it: ABI 1.8; "brighten":
        what a color-dodge over that adds where the light is above 1), irradiance
        (True), composite (False | "srgb8" | "float"), progress (f(fraction) -> True to
        cancel).
        Returns the irradiance Image, the composite, or (irradiance, composite) when both."""
        return self._render(scene, light, gel, None, **request)

    def render_lights(self, scene, lights, ambient=(0.2, 0.2, 0.2), **request):
        """Renders several lights (dlls.render/2): lights is a list of dicts with "light" (a
        dlls_light_params), and optionally "gel" (a Gel), "color" ((r, g, b), linear), "name"
        and "gel_rotation" (degrees); ambient is the set's (r, g, b). Keywords and result
        as render()."""
        return self._render(scene, None, None, None, light_set=self._light_set(lights, ambient),
                            **request)

    def _need(self, table, id):
        if table is None:
            raise Error(13, "DLLS_ERR_UNSUPPORTED", "the plugin lacks the %s interface"
                        % id.decode())
        return table

    def _light_set(self, lights, ambient):
        """The C set, with what it points to kept alive on it."""
        entries = (abi.dlls_set_light * max(1, len(lights)))()
        names = []
        for k, item in enumerate(lights):
            e = entries[k]
            e.struct_size = C.sizeof(abi.dlls_set_light)
            e.params = item["light"]
            e.params.struct_size = C.sizeof(abi.dlls_light_params)
            gel = item.get("gel")
            e.gel = gel._handle if gel else None
            e.color = tuple(item.get("color", (1.0, 1.0, 1.0)))
            e.gel_rotation_deg = item.get("gel_rotation", 0.0)
            names.append(_bytes(item["name"]) if item.get("name") else None)
            e.name = names[-1]
        s = abi.dlls_light_set(struct_size=C.sizeof(abi.dlls_light_set), count=len(lights))
        s.lights = entries
        s.ambient = tuple(ambient)
        s._keep = (entries, names)
        return s

    def accumulator(self):
        """A progressive accumulator (render_pass refines one view's estimate)."""
        handle = abi.accumulator()
        self._check(self._progressive.accumulator_create(self._inst, C.byref(handle)))
        return Accumulator(self, handle)

    def _render(self, scene, light, gel, accumulator, scale=1.0, origin=None, size=None,
                window=None, quality="final", samples=0, seed=0, threads=0, light_art=False,
                light_map=False, irradiance=None, composite=False, progress=None, stats=None,
                light_set=None):
        canvas = scene.canvas
        if origin is None:
            origin = (canvas[0], canvas[1])
        if window is None:
            if size is None:
                size = (max(1, int(-(-canvas[2] * scale // 1))),
                        max(1, int(-(-canvas[3] * scale // 1))))
            window = (0, 0, size[0], size[1])
        w, h = window[2] - window[0], window[3] - window[1]
        if light_map and not composite:
            composite = True
        if irradiance is None:
            irradiance = not composite
        r = abi.dlls_render_request(struct_size=C.sizeof(abi.dlls_render_request))
        r.quality = _choice(quality, abi.QUALITY, "quality")
        if composite not in (False, None, True, "srgb8", "float"):
            raise ValueError("composite must be False, True, \"srgb8\" or \"float\", got %r"
                             % (composite,))
        r.origin = tuple(origin)
        r.scale = scale
        r.window = abi.dlls_rect_i(*window)
        r.samples, r.seed, r.threads = samples, seed, threads
        r.composite_mode = (abi.COMPOSITE_LIGHT_BRIGHTEN if light_map == "brighten" else
                            abi.COMPOSITE_LIGHT_MAP if light_map else
                            abi.COMPOSITE_LIGHT_ART if light_art else abi.COMPOSITE_UNDER_ART)
        keep = []
        e = c = None
        if irradiance:
            e = Image(w, h, abi.PIXEL_RGB_F32, self)
            keep.append(e.view())
            r.irradiance = C.pointer(keep[-1])
        if composite:
            c = Image(w, h, abi.PIXEL_RGBA_F32 if composite == "float" else abi.PIXEL_RGBA8_SRGB,
                      self)
            keep.append(c.view())
            r.composite = C.pointer(keep[-1])
        raised = []  # an exception in `progress`: the render is cancelled, then it is re-raised
        if progress:
            def report(user, fraction):
                try:
                    return 1 if progress(fraction) else 0
                except BaseException as error:  # (not across the C boundary)
                    raised.append(error)
                    return 1
            callback = abi.progress_fn(report)
            r.progress = callback
        s = abi.dlls_render_stats(struct_size=C.sizeof(abi.dlls_render_stats))
        gel_handle = gel._handle if gel else None
        if light_set is not None and accumulator is None:
            code = self._need(self._renderer2, abi.RENDER_V2_ID).render(
                self._inst, scene._handle, C.byref(light_set), C.byref(r), C.byref(s))
        elif light_set is not None:
            code = self._need(self._progressive2, abi.PROGRESSIVE_V2_ID).render_pass(
                self._inst, accumulator, scene._handle, C.byref(light_set), C.byref(r),
                C.byref(s))
        elif accumulator is None:
            code = self._renderer.render(self._inst, scene._handle, C.byref(light), gel_handle,
                                         C.byref(r), C.byref(s))
        else:
            code = self._progressive.render_pass(self._inst, accumulator, scene._handle,
                                                 C.byref(light), gel_handle, C.byref(r),
                                                 C.byref(s))
        if raised:
            raise raised[0]
        self._check(code)
        if stats is not None:
            stats.update({"pass": getattr(s, "pass"), "converged": bool(s.converged),
                          "samples": s.samples, "pixels": s.pixels, "gel_height": s.gel_height,
                          "estimated_error": s.estimated_error,
                          "work": {name: getattr(s.work, name)
                                   for name, _ in abi.dlls_work_counters._fields_}})
        if e and c:
            return e, c
        return e or c

    def write_image(self, path, image, bits=0, dpi=0.0):
        """Writes an Image as .png (8- or 16-bit sRGB) or .exr (float), atomically; dpi > 0 is
        recorded in the file (PNG pHYs)."""
        view = image.view()
        options = abi.dlls_image_write_options(C.sizeof(abi.dlls_image_write_options), bits, dpi)
        self._check(self._io.write_with(self._inst, _bytes(path), C.byref(view),
                                        C.byref(options)))

    # Documents: the light as JSON and in an SVG's metadata.
    def _stored(self, light, gel):
        stored = abi.dlls_stored_light(struct_size=C.sizeof(abi.dlls_stored_light))
        stored.params = light
        stored.params.struct_size = C.sizeof(abi.dlls_light_params)
        stored.gel = _bytes(gel or "")
        return stored

    def _two_calls(self, call):
        n = C.c_size_t(0)
        code = call(None, 0, C.byref(n))
        if code not in (abi.OK, abi.ERR_LIMIT):
            self._check(code)
        buffer = C.create_string_buffer(n.value + 1)
        self._check(call(buffer, len(buffer), C.byref(n)))
        return buffer.raw[:n.value]

    def light_to_json(self, light, gel=""):
        """The light (and its gel path) as the stored-light JSON (dlls.light)."""
        stored = self._stored(light, gel)
        return self._two_calls(lambda b, cap, n: self._document.light_to_json(
            self._inst, C.byref(stored), b, cap, n)).decode("utf-8")

    def light_from_json(self, text):
        """(light, gel path) from the JSON light_to_json writes."""
        data = _bytes(text)
        stored = abi.dlls_stored_light(struct_size=C.sizeof(abi.dlls_stored_light))
        stored.params.struct_size = C.sizeof(abi.dlls_light_params)
        self._check(self._document.light_from_json(self._inst, data, len(data),
                                                   C.byref(stored)))
        return stored.params, stored.gel.decode("utf-8")

    def svg_read_light(self, svg):
        """(light, gel path) stored in the SVG, or None."""
        data = _bytes(svg)
        stored = abi.dlls_stored_light(struct_size=C.sizeof(abi.dlls_stored_light))
        stored.params.struct_size = C.sizeof(abi.dlls_light_params)
        found = abi.bool32(0)
        self._check(self._document.svg_read_light(self._inst, data, len(data), C.byref(stored),
                                                  C.byref(found)))
        return (stored.params, stored.gel.decode("utf-8")) if found.value else None

    def svg_write_light(self, svg, light, gel=""):
        """The SVG with the light stored in it (light None: with any stored light removed)."""
        data = _bytes(svg)
        stored = C.byref(self._stored(light, gel)) if light is not None else None
        return self._two_calls(lambda b, cap, n: self._document.svg_write_light(
            self._inst, data, len(data), stored, b, cap, n))

    # Documents with several lights (dlls.document/2).
    def _stored_set(self, lights, ambient):
        if len(lights) > abi.MAX_LIGHTS:
            raise Error(11, "DLLS_ERR_LIMIT", "a light set holds at most %d lights"
                        % abi.MAX_LIGHTS)
        stored = abi.dlls_stored_light_set(struct_size=C.sizeof(abi.dlls_stored_light_set),
                                           count=len(lights))
        stored.ambient = tuple(ambient)
        for k, item in enumerate(lights):
            e = stored.lights[k]
            e.struct_size = C.sizeof(abi.dlls_stored_set_light)
            e.params = item["light"]
            e.params.struct_size = C.sizeof(abi.dlls_light_params)
            e.color = tuple(item.get("color", (1.0, 1.0, 1.0)))
            e.gel_rotation_deg = item.get("gel_rotation", 0.0)
            e.name = _bytes(item.get("name") or "")
            e.gel = _bytes(item.get("gel") or "")
        return stored

    @staticmethod
    def _lights_of(stored):
        lights = [{"light": stored.lights[k].params, "gel": stored.lights[k].gel.decode("utf-8"),
                   "color": tuple(stored.lights[k].color),
                   "gel_rotation": stored.lights[k].gel_rotation_deg,
                   "name": stored.lights[k].name.decode("utf-8")} for k in range(stored.count)]
        return lights, tuple(stored.ambient)

    def svg_read_lights(self, svg):
        """(lights, ambient) stored in the SVG (either stored form), or None; each light a dict
        with "light", "gel" (the path as stored), "color" and "name"."""
        table = self._need(self._document2, abi.DOCUMENT_V2_ID)
        data = _bytes(svg)
        stored = abi.dlls_stored_light_set(struct_size=C.sizeof(abi.dlls_stored_light_set))
        found = abi.bool32(0)
        self._check(table.svg_read_lights(self._inst, data, len(data), C.byref(stored),
                                          C.byref(found)))
        return self._lights_of(stored) if found.value else None

    def lights_to_json(self, lights, ambient):
        """Several lights and the set's ambient as the stored-set JSON (dlls.lights)."""
        table = self._need(self._document2, abi.DOCUMENT_V2_ID)
        stored = self._stored_set(lights, ambient)
        return self._two_calls(lambda b, cap, n: table.light_set_to_json(
            self._inst, C.byref(stored), b, cap, n)).decode("utf-8")

    def svg_write_lights(self, svg, lights, ambient=(0.2, 0.2, 0.2)):
        """The SVG with the lights stored (lights None: with any removed); unchanged when it
        stores exactly these."""
        table = self._need(self._document2, abi.DOCUMENT_V2_ID)
        data = _bytes(svg)
        stored = C.byref(self._stored_set(lights, ambient)) if lights is not None else None
        return self._two_calls(lambda b, cap, n: table.svg_write_lights(
            self._inst, data, len(data), stored, b, cap, n))
