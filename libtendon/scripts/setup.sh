#!/usr/bin/env bash
# Idempotent set-up on Debian 12: system packages, the .venv, and libtendon
# built and installed into it. Every make target runs this first; it does
# only what is still missing (a stamp records the last good install).
set -euo pipefail
cd "$(dirname "$0")/../.."

APT_PACKAGES=(
  build-essential cmake ninja-build pkg-config libgtest-dev
  libeigen3-dev libnlopt-dev libnlopt-cxx-dev coinor-libipopt-dev libblas-dev liblapack-dev
  python3-venv python3-dev
  chromium libjs-mathjax poppler-utils fonts-dejavu-core
  valgrind clang libclang-rt-14-dev  # libFuzzer + sanitizer runtimes: only a Recommends of clang
)

missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv"
  "$PY" -m venv .venv
fi

# Re-install when the sources or pins changed since the last good install.
stamp=.venv/.tendon-installed
hash=$( (cat pyproject.toml CMakeLists.txt; find libtendon -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.in' -o -name '*.py' \) -print0 | sort -z | xargs -0 cat) | sha256sum | cut -d' ' -f1)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$hash" ]; then
  echo "setup: building libtendon into .venv"
  .venv/bin/pip install -q --upgrade pip >/dev/null
  .venv/bin/pip install -q ".[reports,test,sweep]"
  echo "$hash" > "$stamp"
fi
