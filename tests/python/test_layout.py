"""The Python binding's struct declarations against the C headers: a C program generated from
the ctypes declarations prints every struct's size and every field's offset as the compiler
lays them out; each must equal ctypes'. A field missing from a declaration shows as a size
difference; a misplaced one as an offset difference.

Environment: DLLS_SDK_INCLUDE (sdk/include), CC (default cc), PYTHONPATH with the binding."""
import ctypes
import os
import subprocess
import sys
import tempfile
import unittest

from dlls import abi


class Layout(unittest.TestCase):
    def test_every_struct_matches_the_headers(self):
        lines = ["#include <dlls/dlls.h>", "#include <stddef.h>", "#include <stdio.h>",
                 "int main(void) {"]
        expected = []
        for struct in abi.STRUCTS:
            name = struct.__name__
            lines.append('printf("%s %%zu\\n", sizeof(%s));' % (name, name))
            expected.append("%s %d" % (name, ctypes.sizeof(struct)))
            for field, _ in struct._fields_:
                lines.append('printf("%s.%s %%zu\\n", offsetof(%s, %s));'
                             % (name, field, name, field))
                expected.append("%s.%s %d" % (name, field, getattr(struct, field).offset))
        lines += ["return 0;", "}"]
        with tempfile.TemporaryDirectory() as work:
            source, program = os.path.join(work, "layout.c"), os.path.join(work, "layout")
            with open(source, "w") as f:
                f.write("\n".join(lines) + "\n")
            subprocess.run([os.environ.get("CC", "cc"), "-std=c99", "-I",
                            os.environ["DLLS_SDK_INCLUDE"], source, "-o", program], check=True)
            actual = subprocess.run([program], check=True, capture_output=True,
                                    text=True).stdout.split("\n")[:-1]
        self.assertEqual(len(actual), len(expected))
        for a, e in zip(actual, expected):
            self.assertEqual(a, e, "C says %s, ctypes %s" % (a, e))
        print("%d structs, %d fields checked" % (len(abi.STRUCTS),
                                                 len(expected) - len(abi.STRUCTS)))


if __name__ == "__main__":
    sys.exit(unittest.main())
