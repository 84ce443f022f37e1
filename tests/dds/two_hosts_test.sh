#!/bin/bash
# rtplan node and rtplan sim --dds as two machines would run them: each in its own network
# namespace (ip netns), joined by a veth pair with addresses of their own, discovering each
# other by unicast with host/dds/cyclonedds_two_hosts.xml; the simulation reaches the goal.
# Needs root (network namespaces); exits 77 (skipped) without it.
# Usage: two_hosts_test.sh RTPLAN SCENARIO WORKDIR
set -euo pipefail
rtplan=$1 scenario=$2 work=$3
source "$(dirname "$0")/loopback_env.sh"
if [ "$(id -u)" != 0 ] || ! command -v ip >/dev/null; then echo "SKIP: network namespaces need root and iproute2"; exit 77; fi
tag=$(( $$ % 10000 ))
ns_a=rtplan_a_$tag ns_b=rtplan_b_$tag net=10.213.$(( $$ % 250 ))
node_pid=""
cleanup() {
  [ -n "$node_pid" ] && kill -9 "$node_pid" 2>/dev/null || true
  ip netns del "$ns_a" 2>/dev/null || true
  ip netns del "$ns_b" 2>/dev/null || true
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; tail -20 "$work/node.log" || true; exit 1; }
ip netns add "$ns_a"
ip netns add "$ns_b"
ip link add "veth_a$tag" type veth peer name "veth_b$tag"
ip link set "veth_a$tag" netns "$ns_a"
ip link set "veth_b$tag" netns "$ns_b"
ip -n "$ns_a" addr add "$net.1/24" dev "veth_a$tag"
ip -n "$ns_b" addr add "$net.2/24" dev "veth_b$tag"
for ns in "$ns_a" "$ns_b"; do ip -n "$ns" link set lo up; done
ip -n "$ns_a" link set "veth_a$tag" up
ip -n "$ns_b" link set "veth_b$tag" up
config="file://$here/host/dds/cyclonedds_two_hosts.xml"
# The ECU with the planner ...
ip netns exec "$ns_a" env CYCLONEDDS_URI="$config" RTPLAN_DDS_ADDRESS="$net.1" RTPLAN_DDS_PEER="$net.2" \
  "$rtplan" node --sync-wait-ms 200 --verbose >"$work/node.log" 2>&1 &
node_pid=$!
# The namespaces are apart: on loopback the simulation finds no node.
if ip netns exec "$ns_b" "$rtplan" sim --dds --node-wait 2 --out "$work/apart" "$scenario" >"$work/apart.txt" 2>&1; then
  fail "the simulation found a node on its own loopback: the namespaces are not apart"
fi
grep -q "no rtplan node answered" "$work/apart.txt" || fail "unexpected failure on loopback: $(cat "$work/apart.txt")"
# ... and the one with the simulation, which reaches the node over the veth pair only.
ip netns exec "$ns_b" env CYCLONEDDS_URI="$config" RTPLAN_DDS_ADDRESS="$net.2" RTPLAN_DDS_PEER="$net.1" \
  "$rtplan" sim --dds --out "$work/sim" "$scenario" >"$work/sim.txt" || fail "sim --dds exited $?: $(cat "$work/sim.txt")"
kill -INT "$node_pid"; wait "$node_pid" || fail "node exit code $?"; node_pid=""
grep -q '"outcome": "goal_reached"' "$work/sim/summary.json" || fail "no goal across the two namespaces: $(cat "$work/sim.txt")"
grep -q 'initialised on a new reference path' "$work/node.log" || fail "the node got no path"
echo "two hosts ($net.1 node, $net.2 simulation, unicast discovery): goal reached"
echo PASS
