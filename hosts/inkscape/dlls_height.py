#!/usr/bin/env python3
"""Inkscape effect: raises the selected objects (data-height, data-elevation), so a designer
never edits XML. Height 0 makes them flat again (both attributes removed)."""
import inkex


class SetHeight(inkex.EffectExtension):
    def add_arguments(self, pars):
        pars.add_argument("--height", type=float, default=10.0)
        pars.add_argument("--elevation", type=float, default=0.0)

    def effect(self):
        if not self.svg.selection:
            raise inkex.AbortExtension("Select the objects to raise first.")
        for element in self.svg.selection.values():
            if self.options.height > 0:
                element.set("data-height", "%g" % self.options.height)
                if self.options.elevation > 0:
                    element.set("data-elevation", "%g" % self.options.elevation)
                else:
                    element.attrib.pop("data-elevation", None)
            else:
                element.attrib.pop("data-height", None)
                element.attrib.pop("data-elevation", None)


if __name__ == "__main__":
    SetHeight().run()
