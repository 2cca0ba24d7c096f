#!/usr/bin/env python3
"""Inkscape effect: raises the selected objects (data-height, data-elevation) and shapes their
tops (data-profile: a bevel or rounded bevel of a width, a dome, a tilted plane), so a designer
never edits XML. Height 0 makes them flat again (the three attributes removed)."""
import inkex

PROFILES = ("flat", "bevel", "round", "dome", "plane")


def profile_text(kind, width, slope, angle):
    """data-profile's grammar for the dialog's fields; None for a flat top."""
    if kind in ("bevel", "round"):
        return "%s %g" % (kind, width)
    if kind == "plane":
        return "plane %g %g" % (slope, angle)
    return "dome" if kind == "dome" else None


class SetHeight(inkex.EffectExtension):
    def add_arguments(self, pars):
        pars.add_argument("--height", type=float, default=10.0)
        pars.add_argument("--elevation", type=float, default=0.0)
        pars.add_argument("--profile", choices=PROFILES, default="flat")
        pars.add_argument("--width", type=float, default=4.0)
        pars.add_argument("--slope", type=float, default=0.2)
        pars.add_argument("--angle", type=float, default=0.0)

    def effect(self):
        if not self.svg.selection:
            raise inkex.AbortExtension("Select the objects to raise first.")
        o = self.options
        if o.profile in ("bevel", "round") and not o.width > 0:
            raise inkex.AbortExtension("A bevel needs a width above 0.")
        if o.profile == "plane" and not o.slope >= 0:
            raise inkex.AbortExtension("A plane's slope must be 0 or more.")
        profile = profile_text(o.profile, o.width, o.slope, o.angle)
        for element in self.svg.selection.values():
            if o.height > 0:
                element.set("data-height", "%g" % o.height)
                if o.elevation > 0:
                    element.set("data-elevation", "%g" % o.elevation)
                else:
                    element.attrib.pop("data-elevation", None)
                if profile:
                    element.set("data-profile", profile)
                else:
                    element.attrib.pop("data-profile", None)
            else:
                for name in ("data-height", "data-elevation", "data-profile"):
                    element.attrib.pop(name, None)


if __name__ == "__main__":
    SetHeight().run()
