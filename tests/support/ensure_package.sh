#!/usr/bin/env bash
# Runs a test that needs a Debian package, installing it first if it is missing and we may
# (root). Usage: ensure_package.sh PACKAGE TEST_COMMAND [args...]
set -euo pipefail
pkg=$1; shift
if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "ensure_package: installing Debian package $pkg"
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -q --no-install-recommends "$pkg" >/dev/null ||
      { apt-get update -q >/dev/null && apt-get install -y -q --no-install-recommends "$pkg" >/dev/null; }
  else
    echo "ensure_package: $pkg is not installed and we are not root: sudo apt-get install $pkg" >&2
    exit 1
  fi
fi
exec "$@"
