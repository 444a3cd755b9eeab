#!/usr/bin/env bash
# Runs a test that needs Debian's LAMMPS (`lmp`, with the GRANULAR package), installing the
# package first if it is missing and we may (root). Usage: ensure_lammps.sh TEST_BINARY [args]
exec "$(dirname "$0")/../support/ensure_package.sh" lammps "$@"
