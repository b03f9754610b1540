#!/usr/bin/env bash
# The installed tree, as a user gets it: `cmake --install` into a prefix, then a project outside the source tree
# built against it with find_package(eyeplant), the installed programs finding their DDS configuration beside
# them (no source-tree path), the installed Python module importing from the prefix, and `cpack` making a .deb
# whose files lie in their Debian places; every program states the instruction set it was built for and is marked
# with it, so that a weaker machine's loader refuses it (README "The instruction set").
# Usage: installed_tree.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

cmake -S "$source/tests/package/outside" -B "$work/outside" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > "$work/outside.log"
cmake --build "$work/outside" -j2 >> "$work/outside.log"
"$work/outside/outside"
EYEPLANT_DDS_CONFIG=$source/deploy/dds/loopback.xml "$work/outside/outside_client" 228

# the default --dds-config of the installed programs is the installed loopback configuration
unset EYEPLANT_DDS_CONFIG
for p in eyeplant-server eyeplant-bridge; do
  "$prefix/bin/$p" --help | grep -q "$prefix/share/eyeplant/dds/loopback.xml" || { echo "$p does not default to the installed DDS configuration"; exit 1; }
done
"$prefix/bin/eyeplant" status --help | grep -q "$prefix/share/eyeplant/dds/loopback.xml" || { echo "eyeplant does not default to the installed DDS configuration"; exit 1; }
if strings "$prefix/bin/eyeplant" "$prefix/bin/eyeplant-server" "$prefix/bin/eyeplant-bridge" | grep -q "$source/deploy"; then echo "a source-tree path is compiled into the programs"; exit 1; fi

# the installed view serves its page (from share/eyeplant/view) and Debian's three.js
"$prefix/bin/eyeplant" simulate --commands "$source/examples/pulse-step.csv" --out "$work/pulse-step-out.csv" > /dev/null
"$prefix/bin/eyeplant" view --trajectory "$work/pulse-step-out.csv" --port 0 > "$work/view.log" 2>&1 &
view=$!
for _ in $(seq 100); do grep -q "http://127.0.0.1:" "$work/view.log" && break; sleep 0.1; done
url=$(grep -o "http://127.0.0.1:[0-9]*/" "$work/view.log") || { cat "$work/view.log"; exit 1; }
/usr/bin/python3 -c "import sys, urllib.request as u; [u.urlopen(sys.argv[1] + p).read() for p in ('', 'view.js', 'three.min.js')]" "$url" ||
  { echo "the installed view does not serve its page"; exit 1; }
kill -TERM $view && wait $view

PYTHONPATH=$prefix/lib/python3/dist-packages /usr/bin/python3 -c "import eyeplant, sys; s = eyeplant.plan(goal_deg=(5, 0)); sys.exit(s['status'] != 'ok')"
# the installed module finds the installed DDS configuration from where it lies, as the programs do (the .deb's /usr alike)
found=$(cd / && PYTHONPATH=$prefix/lib/python3/dist-packages /usr/bin/python3 -c "import eyeplant; print(eyeplant.remote.default_dds_config())")
[ "$found" = "$(realpath "$prefix")/share/eyeplant/dds/loopback.xml" ] || { echo "the installed Python module uses '$found', not the installed loopback configuration"; exit 1; }

# the level --version states is the one the programs, the outside project and the Python module are marked with
level=$("$prefix/bin/eyeplant" --version | sed -n 's/^eyeplant [0-9.]* (\(.*\))$/\1/p')
[ -n "$level" ] || { echo "eyeplant --version does not state the instruction set: $("$prefix/bin/eyeplant" --version)"; exit 1; }
for p in eyeplant-server eyeplant-bridge; do
  "$prefix/bin/$p" --version | grep -qx "$p [0-9.]* ($level)" || { echo "$p --version does not state $level"; exit 1; }
done
PYTHONPATH=$prefix/lib/python3/dist-packages /usr/bin/python3 -c "import eyeplant, sys; sys.exit(eyeplant.__isa__ != sys.argv[1])" "$level" ||
  { echo "eyeplant.__isa__ is not $level"; exit 1; }
if [ "$(uname -m)" = x86_64 ]; then
  for f in "$prefix/bin/eyeplant" "$prefix/bin/eyeplant-server" "$prefix/bin/eyeplant-bridge" "$work/outside/outside" "$prefix"/lib/python3/dist-packages/eyeplant/_eyeplant*.so; do
    needed=$(readelf -n "$f" | sed -n 's/.*x86 ISA needed: //p' | tr -d ' ' | tr , '\n' | tail -1 | sed 's/x86-64-baseline/x86-64/')
    [ "$needed" = "$level" ] || { echo "$f is marked as needing '${needed:-nothing}', and the build is for $level"; exit 1; }
  done
fi

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/deb" > "$work/cpack.log")
deb=$(ls "$work"/deb/eyeplant_*.deb)
dpkg-deb -c "$deb" > "$work/deb-contents.txt"
for f in ./usr/bin/eyeplant ./usr/bin/eyeplant-server ./usr/bin/eyeplant-bridge ./usr/share/eyeplant/dds/loopback.xml ./usr/share/eyeplant/view/index.html ./usr/lib/systemd/system/eyeplant-server.service \
         ./usr/lib/python3/dist-packages/eyeplant/__init__.py ./usr/lib/cmake/eyeplant/eyeplantConfig.cmake ./usr/include/eyeplant/sim/simulation.hpp ./usr/include/eyeplant/remote/remote_client.hpp ./usr/include/eyeplant/eyeplant.h; do
  grep -q " $f\$" "$work/deb-contents.txt" || { echo "the package lacks $f"; exit 1; }
done
dpkg-deb -f "$deb" Depends | grep -q libddsc || { echo "the package does not depend on Cyclone DDS"; exit 1; }
dpkg-deb -f "$deb" Depends | grep -q libjs-three || { echo "the package does not depend on libjs-three (the view's three.js)"; exit 1; }
dpkg-deb -f "$deb" Description | grep -q "built for $level" || { echo "the package's description does not state $level"; exit 1; }
echo "installed tree, outside project, Python module and $(basename "$deb"): ok"
