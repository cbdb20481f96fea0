#!/usr/bin/env bash
# Installs what sgltc needs on a fresh Debian/Ubuntu machine; safe to run again.
# - lavapipe (software Vulkan) and EGL/GLES for llvmpipe: the adapter the tests run on;
# - Xvfb for the native viewer test.
set -euo pipefail

need=()
for pkg in mesa-vulkan-drivers libvulkan1 libegl1 libgles2 libegl-mesa0 xvfb xauth; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing ${need[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi

command -v cargo >/dev/null || { echo "setup: cargo not found; install Rust from https://rustup.rs" >&2; exit 1; }
echo "setup: done"
