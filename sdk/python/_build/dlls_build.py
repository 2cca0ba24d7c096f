"""A PEP 517 build backend for the binding, from the standard library alone.

The package is pure Python (ctypes), so a wheel is a zip of dlls/ plus its metadata. A fresh
virtual environment without network (build machines, CI) has neither setuptools>=61 nor wheel
to build with; this backend needs nothing, so `pip install sdk/python` works as written.
"""
import base64
import hashlib
import os
import re
import tarfile
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _project():
    with open(os.path.join(ROOT, "pyproject.toml"), encoding="utf-8") as f:
        text = f.read()
    section = text.split("[project]", 1)[1].split("\n[", 1)[0]
    fields = dict(re.findall(r'^(name|version|description|requires-python)\s*=\s*"([^"]*)"',
                             section, re.M))
    return fields


def _metadata(p):
    lines = ["Metadata-Version: 2.1", "Name: " + p["name"], "Version: " + p["version"],
             "Summary: " + p.get("description", ""),
             "Requires-Python: " + p.get("requires-python", ">=3.9"),
             "Provides-Extra: numpy", "Requires-Dist: numpy; extra == \"numpy\""]
    return "\n".join(lines) + "\n"


def _files():
    package = os.path.join(ROOT, "dlls")
    for name in sorted(os.listdir(package)):
        if name.endswith(".py"):
            yield os.path.join(package, name), "dlls/" + name


def _record_line(arcname, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (arcname, digest, len(data))


def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_sdist(config_settings=None):
    return []


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    p = _project()
    dist = "%s-%s" % (p["name"], p["version"])
    wheel_name = dist + "-py3-none-any.whl"
    info = dist + ".dist-info/"
    entries = [(arcname, open(path, "rb").read()) for path, arcname in _files()]
    entries.append((info + "METADATA", _metadata(p).encode()))
    entries.append((info + "WHEEL", b"Wheel-Version: 1.0\nGenerator: dlls_build\n"
                    b"Root-Is-Purelib: true\nTag: py3-none-any\n"))
    entries.append((info + "top_level.txt", b"dlls\n"))
    record = [_record_line(a, d) for a, d in entries] + [info + "RECORD,,"]
    with zipfile.ZipFile(os.path.join(wheel_directory, wheel_name), "w",
                         zipfile.ZIP_DEFLATED) as z:
        for arcname, data in entries:
            z.writestr(arcname, data)
        z.writestr(info + "RECORD", "\n".join(record) + "\n")
    return wheel_name


def build_sdist(sdist_directory, config_settings=None):
    p = _project()
    dist = "%s-%s" % (p["name"], p["version"])
    name = dist + ".tar.gz"
    with tarfile.open(os.path.join(sdist_directory, name), "w:gz") as t:
        for path, arcname in list(_files()) + [
                (os.path.join(ROOT, "pyproject.toml"), "pyproject.toml"),
                (os.path.abspath(__file__), "_build/dlls_build.py")]:
            t.add(path, dist + "/" + arcname)
        pkg_info = os.path.join(sdist_directory, ".PKG-INFO")
        with open(pkg_info, "w") as f:
            f.write(_metadata(p))
        t.add(pkg_info, dist + "/PKG-INFO")
        os.remove(pkg_info)
    return name
