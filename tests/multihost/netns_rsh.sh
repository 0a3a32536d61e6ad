#!/bin/sh
# An Open MPI rsh agent (--mca plm_rsh_agent) for "hosts" that are network namespaces on this
# machine: called as   netns_rsh.sh [options] HOST COMMAND...   it runs COMMAND with sh inside
# the namespace that FASTRT_NETNS_HOSTS ("HOST=NAMESPACE HOST=NAMESPACE ...") maps HOST to,
# in a UTS namespace of its own whose hostname is the namespace's name.
while [ $# -gt 0 ]; do
  case $1 in
    -*) shift ;;
    *) break ;;
  esac
done
[ $# -ge 2 ] || { echo "netns_rsh.sh: usage: netns_rsh.sh HOST COMMAND..." >&2; exit 255; }
host=$1
shift
ns=
for pair in ${FASTRT_NETNS_HOSTS:-}; do
  [ "${pair%%=*}" = "$host" ] && ns=${pair#*=}
done
[ -n "$ns" ] || { echo "netns_rsh.sh: unknown host $host (FASTRT_NETNS_HOSTS=${FASTRT_NETNS_HOSTS:-})" >&2; exit 255; }
# shellcheck disable=SC2016  # $1 and $* belong to the inner sh
exec ip netns exec "$ns" unshare --uts sh -c 'hostname "$1"; shift; eval "$*"' sh "$ns" "$@"
