#!/usr/bin/env bash
# System packages the project needs: libusb-1.0 + libgomp (open3d), Mesa EGL (PyBullet's
# headless renderer), prometheus (promtool + a real Prometheus for the scrape test).
# Installs only what is missing; needs root or sudo.
set -euo pipefail
need=()
for pkg in libusb-1.0-0 libgomp1 libegl1 libgl1 prometheus; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need+=("$pkg")
done
[ ${#need[@]} -eq 0 ] && exit 0
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "installing system packages: ${need[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
