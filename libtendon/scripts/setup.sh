#!/usr/bin/env bash
# Idempotent set-up on Debian 12: system packages, the .venv, and libtendon
# built and installed into it. Every make target runs this first; it does
# only what is still missing (a stamp records the last good install).
set -euo pipefail
cd "$(dirname "$0")/../.."

APT_PACKAGES=(
  build-essential cmake ninja-build pkg-config libgtest-dev
  libeigen3-dev libnlopt-dev libnlopt-cxx-dev coinor-libipopt-dev libblas-dev liblapack-dev
  libqhull-dev
  python3-venv python3-dev
  chromium libjs-mathjax poppler-utils fonts-dejavu-core
  valgrind clang libclang-rt-14-dev  # libFuzzer + sanitizer runtimes: only a Recommends of clang
)
# make bench-kernels only (TENDON_SETUP_BENCH=1): the LP libraries its
# comparison links; the library, its tests and CI never use them.
if [ "${TENDON_SETUP_BENCH:-0}" = 1 ]; then APT_PACKAGES+=(coinor-libclp-dev libglpk-dev); fi

missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages (a few minutes on a fresh machine): ${missing[*]}"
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
  echo "setup: building libtendon into .venv (compiles the C++ core: 1-3 min)"
  .venv/bin/pip install -q --upgrade pip >/dev/null
  # pip's own lines, one per package fetched or built, are the progress; the
  # whole output stays in .venv/pip-install.log for when it fails.
  set +e
  .venv/bin/pip install --progress-bar off ".[reports,test,sweep,mujoco,views]" 2>&1 | tee .venv/pip-install.log \
    | { grep -E --line-buffered '^ *(Collecting|Building wheel for|Successfully installed)' || true; } | sed -u 's/^ */setup:   /'
  rc=${PIPESTATUS[0]}
  set -e
  if [ "$rc" -ne 0 ]; then
    echo "setup: pip install failed; its last lines (all of it in .venv/pip-install.log):" >&2
    tail -n 30 .venv/pip-install.log >&2
    exit 1
  fi
  echo "$hash" > "$stamp"
fi

if [ "${TENDON_SETUP_BENCH:-0}" = 1 ] && ! .venv/bin/python -c "import highspy" 2>/dev/null; then
  echo "setup: installing highspy for make bench-kernels"
  .venv/bin/pip install -q highspy==1.15.1
fi
