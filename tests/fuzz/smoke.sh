#!/usr/bin/env bash
# The fuzzing smoke of CI (issue 12): every libFuzzer harness of BUILD_DIR (the asan
# preset's build) first runs each input that ever crashed it (tests/fuzz/regressions/),
# then fuzzes from its seed corpus (datasets/ and tests/) for a bounded number of
# executions, and prints the executions and the coverage reached. Exit non-zero on any
# crash, leak, sanitizer report or timeout.
#   tests/fuzz/smoke.sh build/asan [SCALE]   (SCALE multiplies the executions; default 1)
set -euo pipefail
build=$(cd "$1" && pwd)
scale=${2:-1}
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/vtp_fuzz.XXXXXX)
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

seed() {  # seed HARNESS FILES...: copy into the harness's corpus
  local h=$1; shift
  mkdir -p "$work/$h"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$work/$h/"; done
}
seed scenario "$src"/datasets/scenarios/*.json
seed predicate "$src"/datasets/predicate/*.json "$src"/tests/cli/fixtures/*.json
seed png "$src"/tests/cli/fixtures/hostile/*.png "$src"/tests/baselines/tangent_ball_small.png
seed screenshot_text "$src"/tests/baselines/*.text.json
mkdir -p "$work/roadmap" "$work/mesh"
"$build/app/vtp" build gen:rooms:1 --r-min 0.6 --coverage 0.5 --visibility-rays 2 \
  --out "$work/roadmap/rooms.vtpmap" >/dev/null
"$build/app/vtp" build gen:pillars:1 --r-min 0.8 --coverage 0.3 --visibility-rays 0 \
  --out "$work/roadmap/pillars.vtpmap" >/dev/null
i=0
for f in "$src"/tests/cli/fixtures/hostile/*.dae "$src"/tests/cli/fixtures/hostile/*.obj; do
  case "$f" in *.obj) p='\x00';; *.dae) p='\x04';; esac
  { printf "$p"; cat "$f"; } > "$work/mesh/seed$i"; i=$((i + 1))
done
printf '\x00v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' \
  > "$work/mesh/tetra.obj"
printf '\x03OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' \
  > "$work/mesh/tetra.off"
# The in-process checks (fuzz_mesh_checks): every hostile mesh fixture, its first byte
# picking the extension as the harness does (.obj .ply .stl .off .dae .gltf .glb).
mkdir -p "$work/mesh_checks"
i=0
for f in "$src"/tests/cli/fixtures/hostile/*.{obj,ply,stl,off,dae,gltf,glb}; do
  [ -f "$f" ] || continue
  case "$f" in *.obj) p='\x00';; *.ply) p='\x01';; *.stl) p='\x02';; *.off) p='\x03';;
    *.dae) p='\x04';; *.gltf) p='\x05';; *.glb) p='\x06';; esac
  { printf "$p"; cat "$f"; } > "$work/mesh_checks/seed$i"; i=$((i + 1))
done
cp "$work"/mesh/* "$work/mesh_checks/"

status=0
run() {  # run HARNESS RUNS MAX_LEN
  local h=$1 runs=$(($2 * scale)) len=$3 bin="$build/tests/fuzz/vtp_fuzz_$1"
  local reg="$src/tests/fuzz/regressions/$h"
  if [ -n "$(ls -A "$reg" 2>/dev/null)" ]; then
    if ! "$bin" "$reg"/* >"$work/$h.regressions.log" 2>&1; then
      echo "fuzz $h: a regression input fails"; tail -30 "$work/$h.regressions.log"; status=1
    fi
  fi
  mkdir -p "$work/$h.new"
  if "$bin" -runs="$runs" -max_len="$len" -timeout=30 -rss_limit_mb=4096 -max_total_time=240 \
      -artifact_prefix="$work/$h-" "$work/$h.new" "$work/$h" >"$work/$h.log" 2>&1; then
    local done_line
    done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$work/$h.log" | tail -1 || true)
    echo "fuzz $h: $(echo "$done_line" | sed -E 's/^#([0-9]+)[[:space:]]+DONE[[:space:]]+cov: ([0-9]+) ft: ([0-9]+) corp: ([0-9]+).*exec\/s: ([0-9]+).*/\1 executions, coverage \2 edges, \3 features, corpus \4, \5 exec\/s/')"
  else
    echo "fuzz $h: FAILED"; tail -40 "$work/$h.log"
    ls "$work"/"$h"-* 2>/dev/null && cp "$work"/"$h"-* "$src/tests/fuzz/" 2>/dev/null || true
    status=1
  fi
}
run roadmap 20000 65536
run scenario 20000 4096
run predicate 20000 4096
run png 3000 65536
run mesh 300 4096
run mesh_checks 20000 8192
run screenshot_text 20000 8192
exit $status
