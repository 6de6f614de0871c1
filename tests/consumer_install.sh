#!/usr/bin/env bash
# `cmake --install` of this build into a fresh prefix, then an outside
# project (tests/consumer) found through find_package(hexgap), built and run:
# it meshes the built-in part and validates the result; the installed Python
# module reads and validates it again.
#   consumer_install.sh BUILD_DIR SOURCE_DIR
set -eu
build="$1"; src="$2"
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
cmake --install "$build" --prefix "$dir/prefix" > "$dir/install.log"
test -x "$dir/prefix/bin/hexgap" && test -f "$dir/prefix/lib/cmake/hexgap/hexgapConfig.cmake"
generator=(); command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$src/tests/consumer" -B "$dir/consumer" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$dir/prefix" > "$dir/configure.log" || { cat "$dir/configure.log"; exit 1; }
cmake --build "$dir/consumer" > "$dir/build.log" || { cat "$dir/build.log"; exit 1; }
"$dir/consumer/consumer" "$dir/out.mesh"
"$dir/prefix/bin/hexgap" validate -q --allow-hybrid "$dir/out.mesh"
# The Python module, when this build made it, imports from the prefix alone.
if [ -f "$dir/prefix/lib/python3/dist-packages/hexgap/__init__.py" ]; then
  (cd "$dir" && PYTHONPATH="$dir/prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
    "import hexgap; r = hexgap.read('$dir/out.mesh'); assert hexgap.validate(r, allow_hybrid=True)['valid']")
fi
echo "consumer_install: 1 passed, 0 failed"
