#!/usr/bin/env bash
# Installs the DLLS extension (Extensions > DLLS > Light..., Set height...) into Inkscape's
# user extensions folder, with the Python binding and the plugin's location.
# Usage: install.sh [PATH/TO/libdlls.so]
#   default plugin: $DLLS_PLUGIN, else the source tree's build/bin/libdlls.so, else the
#   installed tree's lib/dlls/libdlls.so. Destination: $INKSCAPE_EXTENSIONS_DIR, else
#   ~/.config/inkscape/extensions (a dlls/ folder there, replaced on each install).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
plugin=${1:-${DLLS_PLUGIN:-}}
for candidate in "$here/../../build/bin/libdlls.so" "$here/../../../lib/dlls/libdlls.so"; do
    [ -n "$plugin" ] || { [ -f "$candidate" ] && plugin=$candidate; } || true
done
[ -n "$plugin" ] && [ -f "$plugin" ] || { echo "install.sh: no libdlls.so found (build first, or pass its path)" >&2; exit 1; }
binding=""
for candidate in "$here/../../sdk/python/dlls" "$here/../python/dlls"; do
    [ -z "$binding" ] && [ -f "$candidate/__init__.py" ] && binding=$candidate
done
[ -n "$binding" ] || { echo "install.sh: the dlls Python binding is missing" >&2; exit 1; }
dest=${INKSCAPE_EXTENSIONS_DIR:-$HOME/.config/inkscape/extensions}/dlls
rm -rf "$dest"
mkdir -p "$dest/python"
cp "$here"/dlls_light.inx "$here"/dlls_light.py "$here"/dlls_progress.py "$here"/dlls_height.inx "$here"/dlls_height.py "$dest/"
cp -r "$binding" "$dest/python/dlls"
rm -rf "$dest/python/dlls/__pycache__"
plugin_dir=$(cd "$(dirname "$plugin")" && pwd)
printf '# Written by install.sh: the plugin folder.\nPLUGIN_DIR = "%s"\n' "$plugin_dir" \
    > "$dest/python/dlls/_install.py"
echo "installed the DLLS extension in $dest (plugin $plugin_dir/libdlls.so)"
