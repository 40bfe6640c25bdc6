#!/bin/bash
# Copies this machine's TinyXML2 (Debian's libtinyxml2-dev) into DIR with the Debian layout, for a build machine
# that lacks it and has no network (the GPU machine: ../shared/reference/gpu-machine.md). Debian's CMake config
# finds its files relative to its own location, so `-Dtinyxml2_DIR=DIR/lib/x86_64-linux-gnu/cmake/tinyxml2`
# (what tools/device/gpu_batch.sh passes) makes the copy usable wherever DIR lands.
# usage: tools/device/pack_tinyxml2.sh [DIR]   (default .carry/tinyxml2; .carry/ is git-ignored)
set -euo pipefail
dir=${1:-.carry/tinyxml2}
lib=/usr/lib/x86_64-linux-gnu
for f in /usr/include/tinyxml2.h "$lib/libtinyxml2.so" "$lib/cmake/tinyxml2/tinyxml2-config.cmake"; do
  [[ -e $f ]] || { echo "pack_tinyxml2: $f is missing: install libtinyxml2-dev (make setup) first" >&2; exit 2; }
done
mkdir -p "$dir/include" "$dir/lib/x86_64-linux-gnu/cmake"
cp /usr/include/tinyxml2.h "$dir/include/"
cp -P "$lib"/libtinyxml2.so* "$dir/lib/x86_64-linux-gnu/"
cp -r "$lib/cmake/tinyxml2" "$dir/lib/x86_64-linux-gnu/cmake/"
echo "pack_tinyxml2: $(du -sh "$dir" | cut -f1) in $dir"
