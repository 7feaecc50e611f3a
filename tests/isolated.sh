#!/usr/bin/env bash
# Runs a command with nothing visible beside the repository: in a private
# mount namespace, the repository's parent folder is replaced by an empty
# tmpfs holding only the repository (bind-mounted back at the same path, so
# .venv and build trees keep working). A test that reads a file next to the
# checkout then fails here as it would in a user's fresh clone.
#   tests/isolated.sh make test
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd -P)
parent=$(dirname "$repo")
if [ "$parent" = "/" ]; then
  echo "isolated: the repository sits at the file-system root; nothing to hide" >&2
  exec "$@"
fi
if ! unshare -m true 2>/dev/null; then
  echo "isolated: cannot create a mount namespace (needs root or user namespaces)" >&2
  exit 2
fi
exec unshare -m bash -c '
  set -euo pipefail
  repo=$1 parent=$2; shift 2
  mount --make-rprivate /
  hold=$(mktemp -d /dev/shm/tendon-repo.XXXXXX 2>/dev/null || mktemp -d)
  mount --bind "$repo" "$hold"
  mount -t tmpfs tmpfs "$parent"
  mkdir -p "$repo"
  mount --move "$hold" "$repo"
  rmdir "$hold"
  cd "$repo"
  echo "isolated: only $repo is visible in $parent" >&2
  exec "$@"' isolated "$repo" "$parent" "$@"
