#!/bin/sh
# Runs a command inside a fresh network namespace that holds only the loopback interface; the
# namespace disappears when the command and its children exit. Used for every test that starts
# a Signal K server (it listens on all interfaces and has no bind-address option).
# As root: unshare -n; otherwise an unprivileged user namespace (unshare -rn) if the kernel allows.
if [ "$(id -u)" -eq 0 ]; then
  exec unshare -n -- sh -c 'ip link set lo up && exec "$@"' sh "$@"
fi
exec unshare -rn -- sh -c 'ip link set lo up && exec "$@"' sh "$@"
