#!/usr/bin/env bash
# Installs the Debian 12 packages illum builds with, if any is missing (needs root or sudo).
# assimp-testmodels: the real models the tests render (BoxTextured, the spider, Wuson, ...) and
# the fuzzers' seeds.
set -euo pipefail
packages=(cmake g++ make pkg-config libglm-dev nlohmann-json3-dev libpng-dev
          libjpeg62-turbo-dev libopenexr-dev
          libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libfreetype-dev fonts-dejavu-core
          clang-14 libclang-rt-14-dev libtinygltf-dev libstb-dev assimp-testmodels)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    echo "installing: ${missing[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
