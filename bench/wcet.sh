#!/usr/bin/env bash
# The worst cycle, measured (issue 43): every cycle of every run of the given sets recorded by
# `rtplan sim --record-every-cycle`, replayed on the Cortex-R52 in QEMU (-icount shift=0: the
# PMU counts executed instructions) and on the host, compared bit for bit, then the
# distribution, the ten worst cycles and the plot (bench/wcet_report.py).
#   bench/wcet.sh OUT JOBS POOL_DIR SET...   (SET: scenarios, scenarios-large, scenarios-pool)
# WCET_CONFIG=FILE: the planner configuration the runs plan with (e.g. a work budget).
set -euo pipefail
out=$1; jobs=$2; pool=$3; shift 3
bin=${RTPLAN_BIN_DIR:-build/bin}
elf=${RTPLAN_REPLAY_ELF:-build-arm-r52/bin/rtplan_replay.elf}
for f in "$bin/rtplan" "$bin/rtplan_replay_host" "$elf"; do [ -x "$f" ] || { echo "missing $f (make build; cmake --build --preset arm-r52)" >&2; exit 2; }; done
mkdir -p "$out"
for s in "$@"; do
  src=../shared/$s
  if [ "$s" = scenarios-pool ]; then
    if [ ! -f "$pool/.unpacked" ]; then mkdir -p "$pool" && tar -xJf ../shared/scenarios-pool/scenarios-pool.tar.xz -C "$pool" && touch "$pool/.unpacked"; fi
    src=$pool
  fi
  echo "== $s: recording every cycle"
  rm -rf "$out/sim/$s" "$out/replay/$s"
  config=(); [ -n "${WCET_CONFIG:-}" ] && config=(--config "$WCET_CONFIG")
  "$bin/rtplan" sim --jobs "$jobs" --quiet --record-every-cycle "${config[@]}" --out "$out/sim/$s" "$src"/*.xml > "$out/sim-$s.log" 2>&1 || true
  tail -1 "$out/sim-$s.log"
  mkdir -p "$out/replay/$s"
  # One QEMU per recorded run (the replay image reads it through semihosting), JOBS at once.
  find "$out/sim/$s" -name cycles.bin | sort > "$out/replay/$s/files.txt"
  echo "   $(wc -l < "$out/replay/$s/files.txt") runs, $(cat $(cat "$out/replay/$s/files.txt") | wc -c) bytes recorded; replaying on the host and the R52"
  replay_one() {
    local f=$1 dir=$2 elf=$3 bin=$4
    local id; id=$(echo "$f" | sha1sum | cut -c1-12)
    "$bin/rtplan_replay_host" "$f" > "$dir/$id.host" || true
    timeout 3600 qemu-system-arm -M virt -cpu max -kernel "$elf" -append "-- $(realpath "$f")" \
      -icount shift=0,align=off,sleep=off -nographic -monitor none -nodefaults \
      -semihosting-config enable=on,target=native,chardev=sh0 -chardev "file,id=sh0,path=$dir/$id.r52" || true
    echo "$f" > "$dir/$id.file"
  }
  export -f replay_one
  xargs -P "$jobs" -I{} bash -c 'replay_one "$@"' _ {} "$out/replay/$s" "$elf" "$bin" < "$out/replay/$s/files.txt"
done
/usr/bin/python3 bench/wcet_report.py "$out" "$@"
