#!/usr/bin/env bash
# System packages the project needs: libusb-1.0 + libgomp (open3d), Mesa EGL (PyBullet's
# headless renderer), prometheus (promtool + a real Prometheus for the scrape test), postgresql
# (the outcome-store tests start their own server with its initdb/pg_ctl, as the postgres user).
# chromium + chromium-driver: the page tests (tests/service/test_ui.py) drive Debian's browser through Selenium.
# buildah + debootstrap: `make image` / `make image-test` without a Docker daemon (scripts/build-image.sh).
# wrk: the overload benchmark's load generator (bench/load.py).
# haproxy: the fleet's load balancer, run for real in front of replicas by tests/deploy/test_fleet.py.
# Installs only what is missing; needs root or sudo.
set -euo pipefail
need=()
for pkg in libusb-1.0-0 libgomp1 libegl1 libgl1 prometheus postgresql chromium chromium-driver \
           buildah debootstrap wrk haproxy; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need+=("$pkg")
done
[ ${#need[@]} -eq 0 ] && exit 0
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "installing system packages: ${need[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
