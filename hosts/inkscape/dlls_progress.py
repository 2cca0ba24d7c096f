"""A progress window for long renders: Inkscape shows an effect no progress of its own (only a
"working" note), and a print page at final takes tens of seconds.

The window opens only once a render has run for DLLS_INKSCAPE_PROGRESS_AFTER seconds (1 by
default: quick renders and live preview never show it), only with a display and GTK 3 (PyGObject,
which Inkscape's own extensions use); without them it is silent. Its Cancel button stops the
render, and the document is left as it was."""
import os
import time
import warnings

PROGRESS_AFTER = float(os.environ.get("DLLS_INKSCAPE_PROGRESS_AFTER", "1"))
TITLE = "DLLS: rendering the light"


def _gtk():
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return None
    # Nothing may reach stderr: Inkscape shows an effect's stderr in a dialog (and, running in
    # batch, waits on it), and importing gi under inkex's warning filters prints an
    # ImportWarning. GTK's own messages go the same way, so they are silenced too.
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import gi
            gi.require_version("Gtk", "3.0")
            from gi.repository import GLib, Gtk
    except (ImportError, ValueError):
        return None
    GLib.log_set_writer_func(lambda *_: GLib.LogWriterOutput.HANDLED, None)
    return Gtk if Gtk.init_check(None)[0] else None


class Progress:
    """progress(fraction) -> True once the user cancelled; close() when done."""

    def __init__(self, what):
        self.what = what
        self.start = time.monotonic()
        self.window = self.bar = None
        self.cancelled = False
        self.gtk = False  # unknown until the first late call

    def __call__(self, fraction):
        if self.window is None and time.monotonic() - self.start >= PROGRESS_AFTER:
            self.open()
        if self.window is not None:
            self.bar.set_fraction(max(0.0, min(1.0, fraction)))
            self.bar.set_text("%s: %d %%" % (self.what, int(100 * fraction)))
            self.pump()
        return self.cancelled

    def open(self):
        if self.gtk is False:
            self.gtk = _gtk()
        if self.gtk is None:
            return
        Gtk = self.gtk
        self.window = Gtk.Window(title=TITLE)
        self.window.set_default_size(360, -1)
        self.window.set_keep_above(True)
        box = Gtk.Box(orientation=Gtk.Orientation.VERTICAL, spacing=8, margin=12)
        self.bar = Gtk.ProgressBar(show_text=True)
        cancel = Gtk.Button(label="Cancel")
        cancel.connect("clicked", self.cancel)
        self.window.connect("delete-event", lambda *_: self.cancel() or True)
        box.pack_start(self.bar, False, False, 0)
        box.pack_end(cancel, False, False, 0)
        self.window.add(box)
        self.window.show_all()
        self.pump()

    def cancel(self, *_):
        self.cancelled = True

    def pump(self):
        Gtk = self.gtk
        while Gtk.events_pending():
            Gtk.main_iteration_do(False)

    def close(self):
        if self.window is not None:
            self.window.destroy()
            self.pump()
            self.window = None
