#!/usr/bin/env bash
# fastrt-mpi across two "hosts" made of network namespaces on this machine, joined by a veth
# pair with private addresses (10.200.7.1 and .2, only inside the namespaces made here).
# mpirun runs in host A and starts host B's daemon through tests/multihost/netns_rsh.sh;
# 3 ranks: the master and one worker on A, one worker on B, every byte over TCP (btl tcp,self
# on the veth subnet). The image must be bit-identical to fastrt's.
#   usage: netns_mpi.sh BUILD_DIR      exit 0 ok, 1 failure, 77 skipped (no namespaces here)
# The namespaces (and anything left running in them) are removed at exit, even on failure.
set -uo pipefail
build=$(cd "${1:?usage: netns_mpi.sh BUILD_DIR}" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
agent=$here/netns_rsh.sh
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "network namespaces need root"
command -v ip >/dev/null || skip "no ip command (apt-get install iproute2)"
command -v mpirun >/dev/null || skip "no mpirun"
command -v unshare >/dev/null || skip "no unshare (util-linux)"
[ -x "$build/fastrt-mpi" ] || skip "no $build/fastrt-mpi (built without MPI)"

tag=$$
nsa=fastrt-a-$tag
nsb=fastrt-b-$tag
work=$build/multihost-test
net=10.200.7
cleanup() {
  local ns pid
  for ns in "$nsa" "$nsb"; do
    ip netns list 2>/dev/null | grep -qw "$ns" || continue
    for pid in $(ip netns pids "$ns" 2>/dev/null); do kill -KILL "$pid" 2>/dev/null; done
    ip netns del "$ns" 2>/dev/null
  done
}
trap cleanup EXIT
trap 'exit 1' INT TERM

ip netns add "$nsa" 2>/dev/null || skip "cannot create network namespaces here (ip netns add failed)"
ip netns add "$nsb" || fail "ip netns add $nsb"
ip link add "fra$tag" netns "$nsa" type veth peer name "frb$tag" netns "$nsb" ||
  skip "cannot create a veth pair between namespaces"
if ! { ip -n "$nsa" addr add "$net.1/24" dev "fra$tag" && ip -n "$nsb" addr add "$net.2/24" dev "frb$tag" &&
  ip -n "$nsa" link set "fra$tag" up && ip -n "$nsb" link set "frb$tag" up &&
  ip -n "$nsa" link set lo up && ip -n "$nsb" link set lo up; }; then
  fail "configuring the veth pair"
fi

rm -rf "$work" && mkdir -p "$work"
opts=(--width 320 --height 240 -q)
"$build/fastrt" "${opts[@]}" -o "$work/ref.png" --exr "$work/ref.exr" || fail "fastrt failed"
printf '%s slots=2\n%s slots=1\n' "$net.1" "$net.2" >"$work/hostfile"

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export FASTRT_NETNS_HOSTS="$net.1=$nsa $net.2=$nsb"
t0=$(date +%s.%N)
# shellcheck disable=SC2016  # $1 and $@ belong to the inner sh
timeout 120 ip netns exec "$nsa" unshare --uts sh -c 'hostname "$1"; shift; exec "$@"' sh "$nsa" \
  mpirun --hostfile "$work/hostfile" -np 3 --bind-to none \
  --mca plm_rsh_agent "$agent" \
  --mca btl tcp,self --mca btl_tcp_if_include "$net.0/24" --mca oob_tcp_if_include "$net.0/24" \
  "$build/fastrt-mpi" "${opts[@]}" -o "$work/mpi.png" --exr "$work/mpi.exr" --stats "$work/stats.json" \
  >"$work/mpirun.log" 2>&1
rc=$?
t1=$(date +%s.%N)
# What left host B through its veth end: the worker's tiles must be in it.
tx_b=$(ip netns exec "$nsb" cat "/sys/class/net/frb$tag/statistics/tx_bytes" 2>/dev/null || echo 0)
[ $rc -eq 0 ] || { cat "$work/mpirun.log"; fail "mpirun across the namespaces: exit $rc"; }
cmp -s "$work/mpi.exr" "$work/ref.exr" || fail "the image differs from fastrt's"
python3 - "$work/stats.json" "$nsa" "$nsb" "$t0" "$t1" "$tx_b" <<'PY' || fail "the stats do not show a worker on each host"
import json, sys
stats, nsa, nsb = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3]
t0, t1, tx_b = float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6])
hosts = {w["rank"]: w["host"] for w in stats["workers"]}
assert hosts == {1: nsa, 2: nsb}, hosts
b = stats["workers"][1]
assert b["tiles"] > 0 and b["bytes_sent"] > 0, b
assert tx_b >= b["bytes_sent"], f"host B's veth sent {tx_b} bytes, its worker {b['bytes_sent']}"
for w in stats["workers"]:
    print(f"  rank {w['rank']} on {w['host']}: {w['tiles']} tiles, {w['bytes_sent']} bytes sent, "
          f"busy {w['busy_seconds']:.3f} s, idle {w['idle_seconds']:.3f} s, {w['threads']} threads")
print(f"MEASURE multihost: mpirun -np 3 over 2 namespace hosts, 320x240: {t1 - t0:.2f} s wall "
      f"(render {stats['render_seconds']:.3f} s), load imbalance {stats['load_imbalance']:.3f}, "
      f"host B's veth sent {tx_b} bytes")
PY
echo ok
