#!/usr/bin/env bash
# Runs a test that needs Debian's LAMMPS (`lmp`, with the GRANULAR package), installing the
# package first if it is missing and we may (root). Usage: ensure_lammps.sh TEST_BINARY [args]
set -euo pipefail
if ! command -v lmp >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "ensure_lammps: installing Debian package lammps"
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -q --no-install-recommends lammps >/dev/null || { apt-get update -q >/dev/null && apt-get install -y -q --no-install-recommends lammps >/dev/null; }
  else
    echo "ensure_lammps: lmp not found and not root: install it with 'sudo apt-get install lammps'" >&2
    exit 1
  fi
fi
exec "$@"
