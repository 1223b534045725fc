#!/usr/bin/env bash
# Installs the Debian 12 packages Brume's build, tests and benchmarks need; does nothing when all are present.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config python3-glad glslang-tools
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libdraco-dev
  catch2 libbenchmark-dev libimgui-dev libfmt-dev
  libegl-dev libgl1-mesa-dri libegl-mesa0 libgles-dev
  xvfb xauth
)

# --fuzzer: also what the libFuzzer target needs (CI runs it; users do not have to).
if [ "${1:-}" = "--fuzzer" ]; then
  packages+=(clang libclang-rt-14-dev)
fi

# Node.js runs the Khronos glTF Validator (ctest assets/gltf-validator). Any node and npm on PATH
# will do (a NodeSource install ships npm inside its nodejs package, which conflicts with Debian's npm).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  # dpkg-query's status is the only reliable "is it installed" check (a removed package keeps its record).
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "brume setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "brume setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo_cmd=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The validator at the version package-lock.json pins, into tools/gltf-validator/node_modules (not
# committed). Skipped when that version is already there, so a second run does nothing.
validator_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/gltf-validator"
wanted=$(node -p "require('$validator_dir/package-lock.json').packages['node_modules/gltf-validator'].version")
have=$(node -p "try { require('$validator_dir/node_modules/gltf-validator/package.json').version } catch (e) { '' }")
if [ "$wanted" != "$have" ]; then
  echo "brume setup: npm ci in $validator_dir (gltf-validator $wanted)" >&2
  (cd "$validator_dir" && npm ci --no-audit --no-fund --loglevel=error)
fi
