"""The light's parameter table crosses the boundary: what the plugin says of each parameter
(dlls.light_fields/1) is what every front end does with it. The Python binding's structs hold
every row with its default; dlls-demo has an option for every row, accepts its domain's ends and
refuses a value beyond them, naming the option; the Inkscape dialog starts every field it shows
at the table's default and offers no value the table refuses.

Environment: DLLS_PLUGIN, DLLS_DEMO, DLLS_SOURCE_DIR, PYTHONPATH with sdk/python."""
import math
import os
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ElementTree

import dlls

SOURCE = os.environ["DLLS_SOURCE_DIR"]
DEMO = os.environ["DLLS_DEMO"]
PLUGIN = dlls.Plugin()
ROWS = PLUGIN.light_fields()
# Flat: any gel height the table accepts is above every object.
SCENE = ("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
         "<rect width='40' height='30' fill='#fff'/><rect x='10' y='10' width='8' height='8'/>"
         "</svg>")

# The C struct member of a row: "texture_rect.width" is light.texture_rect.width, "shadow_dir.x"
# light.shadow_dir[0]; rows beside dlls_light_params live in the set light (dlls_set_light).
def member(light, name):
    head, _, tail = name.partition(".")
    value = getattr(light, head)
    if not tail:
        return value
    return value[{"x": 0, "y": 1}[tail]] if head == "shadow_dir" else getattr(value, tail)


def option_of(row):
    """dlls-demo's option for a row, and the row's place in its comma-separated list."""
    key = row["json_key"]
    name = {"texture_rect": "rect"}.get(key, key).replace("_", "-")
    return "--" + name, max(row["json_index"], 0)


class Binding(unittest.TestCase):
    def test_every_row_is_a_struct_member_with_its_default(self):
        light = PLUGIN.default_light()
        beside = dlls.abi.dlls_set_light
        for row in ROWS:
            with self.subTest(row["name"]):
                if row["flags"] & dlls.abi.FIELD_IN_PARAMS:
                    self.assertEqual(float(member(light, row["name"])), row["default"])
                else:
                    self.assertIn(row["name"], [f for f, _ in beside._fields_])


class CommandLine(unittest.TestCase):
    def run_demo(self, option, value):
        with tempfile.TemporaryDirectory() as work:
            scene = os.path.join(work, "scene.svg")
            with open(scene, "w") as f:
                f.write(SCENE)
            p = subprocess.run([DEMO, "render", scene, "-o", os.path.join(work, "out.png"),
                                "--quality", "draft", "--ignore-stored-light", option, value],
                               capture_output=True, text=True, timeout=60)
            return p.returncode, p.stderr

    def value_list(self, row, value):
        """The option's list with the row's place set to `value`, the others at their
        defaults (a rect or a blur is given whole)."""
        option, place = option_of(row)
        mates = sorted((r for r in ROWS if r["json_key"] == row["json_key"]),
                       key=lambda r: r["json_index"])
        values = [r["default"] for r in mates]
        values[place] = value
        if row["json_key"] == "texture_rect":
            values[2] = values[2] if place == 2 else 40
            values[3] = values[3] if place == 3 else 30
        if row["choices"]:
            return option, row["choices"].split("|")[int(value)]
        return option, ",".join(repr(float(v)) for v in values)

    def test_every_row_has_an_option_that_holds_its_domain(self):
        for row in ROWS:
            with self.subTest(row["name"]):
                lo, hi = row["minimum"], row["maximum"]
                inside = [row["default"]]
                outside = []
                if row["choices"]:
                    inside = [0, len(row["choices"].split("|")) - 1]
                else:
                    if math.isfinite(lo):
                        if row["flags"] & dlls.abi.FIELD_MIN_EXCLUSIVE:
                            outside.append(lo)
                        else:
                            inside.append(lo)
                            outside.append(lo - max(abs(lo), 1e-6) * 0.5 if lo != 0 else -1e-3)
                    if math.isfinite(hi):
                        if row["flags"] & dlls.abi.FIELD_MAX_EXCLUSIVE:
                            outside.append(hi)
                        else:
                            inside.append(hi)
                            outside.append(hi * 2 if hi > 0 else hi + 1)
                    if not (math.isfinite(lo) or math.isfinite(hi)):
                        outside.append(math.inf)
                for value in inside:
                    option, text = self.value_list(row, value)
                    status, err = self.run_demo(option, text)
                    self.assertEqual(status, 0, f"{option} {text}: {err}")
                for value in outside:
                    option, text = self.value_list(row, value)
                    status, err = self.run_demo(option, text)
                    self.assertNotEqual(status, 0, f"{option} {text} was accepted")
                    self.assertEqual(len(err.strip().split("\n")), 1, err)
                    self.assertTrue(option in err or row["name"] in err or
                                    row["json_key"] in err, err)


class InkscapeDialog(unittest.TestCase):
    # The dialog's parameter for each row it shows (the rect is a text field of four lengths,
    # and the normalization is the exact one).
    SHOWN = {"shadow_dir.x": "shadow_dx", "shadow_dir.y": "shadow_dy", "alpha_s": "alpha_s",
             "blur_a": "blur_a", "blur_b": "blur_b", "blur_angle_deg": "blur_angle",
             "alpha_e": "alpha_e", "gel_height": "gel_height", "intensity": "intensity",
             "ambient": "ambient", "gel_rotation_deg": "gel_rotation"}
    NOT_SHOWN = {"texture_rect.x", "texture_rect.y", "texture_rect.width",
                 "texture_rect.height", "normalization"}

    def test_every_field_starts_at_the_table_default_within_its_domain(self):
        inx = os.path.join(SOURCE, "hosts", "inkscape", "dlls_light.inx")
        ns = "{http://www.inkscape.org/namespace/inkscape/extension}"
        params = {p.get("name"): p for p in ElementTree.parse(inx).iter(ns + "param")}
        self.assertEqual(set(self.SHOWN) | self.NOT_SHOWN, {r["name"] for r in ROWS},
                         "a row the dialog neither shows nor says it leaves out")
        for row in ROWS:
            if row["name"] not in self.SHOWN:
                continue
            with self.subTest(row["name"]):
                param = params[self.SHOWN[row["name"]]]
                self.assertEqual(float(param.text), row["default"])
                for end in ("min", "max"):
                    light = PLUGIN.default_light()
                    value = float(param.get(end))
                    if row["flags"] & dlls.abi.FIELD_IN_PARAMS:
                        head, _, tail = row["name"].partition(".")
                        if head == "shadow_dir":
                            light.shadow_dir[{"x": 0, "y": 1}[tail]] = value
                        else:
                            setattr(light, head, value)
                        PLUGIN.validate(light)  # raises naming the field when refused
                    else:
                        lo, hi = row["minimum"], row["maximum"]
                        self.assertTrue(lo <= value <= hi, f"{end} {value}")


if __name__ == "__main__":
    unittest.main()
