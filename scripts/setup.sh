#!/usr/bin/env bash
# Installs what bandlimit needs on Debian 12, only where it is missing:
# the Debian packages (as root) and a virtual environment at .venv with the pinned dependencies
# (the `test` extra brings pytest and the pinned linters .ci/run uses: ruff==0.17.5, mypy==2.4.1).
# BANDLIMIT_TARGETS=1 also installs what `compile --target spirv|hlsl|msl|wgsl` needs (README,
# "Other targets"): the Debian packages spirv-tools and spirv-cross, and naga-cli with cargo.
# BANDLIMIT_CLUSTER=1 also installs the `cluster` extra (Ray, for `tune DIR --ray`; docs/scale.md).
set -euo pipefail
cd "$(dirname "$0")/.."
debs=(libegl1 libegl-mesa0 libgl1-mesa-dri glslang-tools python3-venv chromium)
if [ "${BANDLIMIT_TARGETS:-0}" = 1 ]; then
  debs+=(spirv-tools spirv-cross)
fi
# npm installs three.js for the three.js check (docs/threejs.md); a Node.js that ships its own
# npm (NodeSource's) is kept as it is
command -v npm >/dev/null || debs+=(nodejs npm)
missing=()
for d in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$d" 2>/dev/null | grep -q "install ok installed" || missing+=("$d")
done
if ((${#missing[@]})); then
  if [ "$(id -u)" = 0 ]; then
    echo "setup: installing Debian packages: ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >/dev/null
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup: missing Debian packages: ${missing[*]}" >&2
    echo "setup: run as root, or: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi
if [ "${BANDLIMIT_TARGETS:-0}" = 1 ] && ! command -v naga >/dev/null; then
  if command -v cargo >/dev/null; then
    echo "setup: installing naga-cli with cargo (WGSL output)" >&2
    cargo install --locked --quiet naga-cli --version 30.0.1 || echo "setup: naga-cli did not install" >&2
  else
    echo "setup: --target wgsl needs naga: cargo install --locked naga-cli --version 30.0.1" >&2
  fi
fi
# three.js, exactly as clients/threejs/package-lock.json pins it; the page inlines it, so
# nothing is fetched when it runs
three=clients/threejs
if [ ! -f "$three/node_modules/three/build/three.module.js" ] \
   || [ "$three/package-lock.json" -nt "$three/node_modules/.package-lock.json" ]; then
  echo "setup: installing three.js (npm ci in $three)" >&2
  (cd "$three" && npm ci --no-audit --no-fund --loglevel=error)
fi
stamp=.venv/.bandlimit-installed
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ]; then
  echo "setup: creating the virtual environment .venv" >&2
  python3 -m venv .venv
  .venv/bin/python -m pip install -q --upgrade pip==24.0
  .venv/bin/python -m pip install -q -e ".[test]"
  touch "$stamp"
fi
if [ "${BANDLIMIT_CLUSTER:-0}" = 1 ] && ! .venv/bin/python -c "import ray" 2>/dev/null; then
  echo "setup: installing the cluster extra (Ray)" >&2
  .venv/bin/python -m pip install -q -e ".[test,cluster]"
fi
