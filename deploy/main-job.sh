#!/usr/bin/env bash
# Sets up a fresh machine and runs the main job on the embedded default: an eyeplant server on the
# loopback DDS configuration (the seeds' plant; its surrogate trained and cached on the first run,
# about two minutes on two cores), a batch of the 24-target set planned through it with the nonlinear
# planner and executed on the physics, per-saccade results and a summary; then the server is stopped.
set -euo pipefail
# Only what the job needs is installed (deploy/install-deps.sh without --tests) and built (the two programs); the
# tests stay off unless an earlier deploy/test.sh turned them on in build/.
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
. deploy/cmake-configure.sh
if grep -qs "^EYEPLANT_BUILD_TESTS:BOOL=ON" build/CMakeCache.txt; then eyeplant_configure; else eyeplant_configure -DEYEPLANT_BUILD_TESTS=OFF; fi
cmake --build build -j"$(nproc)" --target eyeplant eyeplant-server

domain=${EYEPLANT_DOMAIN:-42}
out=${EYEPLANT_OUT:-build/main-job}
log=build/main-job-server.log
build/bin/eyeplant-server --dds-config deploy/dds/loopback.xml --domain "$domain" --id main-job > "$log" 2>&1 &
server=$!
trap 'kill -TERM $server 2>/dev/null || true; wait $server 2>/dev/null || true' EXIT
echo "started eyeplant-server (pid $server, domain $domain); its log: $log"
shown=0
until grep -q "ready in domain" "$log"; do
  if ! kill -0 "$server" 2>/dev/null; then cat "$log"; echo "eyeplant-server exited before it was ready" >&2; exit 1; fi
  lines=$(wc -l < "$log")
  if [ "$lines" -gt "$shown" ]; then tail -n +"$((shown + 1))" "$log"; shown=$lines; fi
  sleep 1
done
grep "ready in domain" "$log"
rm -rf "$out"
build/bin/eyeplant batch --experiment targets-24 --out "$out" --domain "$domain" --dds-config deploy/dds/loopback.xml
kill -TERM "$server"
wait "$server"
trap - EXIT
tail -n 2 "$log"
