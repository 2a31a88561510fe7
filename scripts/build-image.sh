#!/usr/bin/env bash
# Build the multigrasp serving image from this repository.
#
#   scripts/build-image.sh [TAG]          (default multigrasp:0.1.0; `make image`)
#
# With a Docker engine that answers, this is `docker build`. Without one (these development
# machines have a docker CLI but no daemon), buildah builds the same Dockerfile with no daemon
# and no root-only kernel features: vfs storage, chroot isolation, the host's network. No
# registry serves python:3.11-slim here, so a stand-in of that name is made once with
# debootstrap (Debian 12's Python is 3.11) and kept in buildah's storage as the cache.
#
# Environment:
#   ENGINE=docker|buildah     force an engine (default: docker if `docker info` works)
#   TORCH_WHEELS=DIR          a folder holding torch-2.13.0+cpu*.whl to install torch from
#                             (default: pip's find-links, e.g. /opt/wheels; without one the
#                             Dockerfile's default, PyTorch's CPU index, is used)
#   BUILDAH_STORAGE_DRIVER    default vfs (works everywhere; copies every layer, see `make image-clean`)
#
# Exit codes: 0 built, 3 no usable engine, 1 a step failed (its name is printed).
set -euo pipefail
cd "$(dirname "$0")/.."

TAG="${1:-multigrasp:0.1.0}"
BASE="docker.io/library/python:3.11-slim"
BASE_RECIPE=2  # bump when make_base changes, so a cached stand-in is made again
STEP="start"
say() { echo "build-image: $*" >&2; }
step() { STEP="$*"; say "$STEP"; }
cleanup() { :; }
trap 'rc=$?; cleanup; [ $rc -ne 0 ] && [ $rc -ne 3 ] && say "FAILED at step: $STEP (exit $rc)"; exit $rc' EXIT

engine="${ENGINE:-}"
if [ -z "$engine" ]; then
  if command -v docker >/dev/null 2>&1 && timeout 10 docker info >/dev/null 2>&1; then
    engine=docker
  else
    engine=buildah
  fi
fi

if [ "$engine" = docker ]; then
  step "docker build -t $TAG ."
  docker build -t "$TAG" .
  docker image inspect --format '{{.Size}}' "$TAG" | awk '{printf "build-image: %s is %.0f MB\n", "'"$TAG"'", $1/1e6}'
  exit 0
fi

if ! command -v buildah >/dev/null 2>&1; then
  say "no Docker engine answers and buildah is not installed."
  say "install one: apt-get install -y buildah debootstrap   (or a Docker engine)"
  exit 3
fi
export STORAGE_DRIVER="${BUILDAH_STORAGE_DRIVER:-vfs}" BUILDAH_ISOLATION=chroot
bah() { buildah --storage-driver "$STORAGE_DRIVER" "$@"; }

make_base() {
  # The stand-in for python:3.11-slim: Debian 12 minbase + python3 (3.11) + venv/pip, with
  # `python` on PATH and the official image's PATH (its sbin directories hold useradd).
  command -v debootstrap >/dev/null 2>&1 || { say "debootstrap is needed once for the base: apt-get install -y debootstrap"; exit 3; }
  local root ctr mnt
  root="$(mktemp -d /var/tmp/multigrasp-base.XXXXXX)"
  case "$root" in /var/tmp/multigrasp-base.?*) ;; *) say "mktemp gave '$root'"; exit 1 ;; esac
  cleanup() {  # never delete through a mount debootstrap left behind
    for m in proc sys dev/pts dev; do if mountpoint -q "$root/$m"; then umount -l "$root/$m"; fi; done
    rm -rf --one-file-system "$root"
  }
  step "debootstrap bookworm into $root (once; cached as $BASE)"
  debootstrap --variant=minbase --include=python3,python3-venv,python3-pip,ca-certificates,passwd \
    bookworm "$root" http://deb.debian.org/debian >/dev/null
  for m in proc sys dev/pts dev; do if mountpoint -q "$root/$m"; then umount "$root/$m"; fi; done
  chroot "$root" apt-get clean
  # as debian:bookworm-slim (under the official image) does: no docs but the copyrights, no
  # man pages or translations, now and for every package installed later
  printf 'path-exclude /usr/share/%s\n' 'doc/*' 'man/*' 'groff/*' 'info/*' 'lintian/*' 'linda/*' 'locale/*' \
    >"$root/etc/dpkg/dpkg.cfg.d/docker-slim"
  echo 'path-include /usr/share/doc/*/copyright' >>"$root/etc/dpkg/dpkg.cfg.d/docker-slim"
  find "$root/usr/share/doc" -type f ! -name copyright -delete
  rm -rf "$root"/var/lib/apt/lists/* "$root"/var/cache/apt/*.bin "$root"/usr/share/man/* \
    "$root"/usr/share/info/* "$root"/usr/share/locale/* "$root"/var/log/*.log
  ln -sf /usr/bin/python3 "$root/usr/local/bin/python"
  step "commit $BASE"
  ctr="$(bah from scratch)"
  mnt="$(bah mount "$ctr")"
  cp -a "$root"/. "$mnt"/
  bah umount "$ctr" >/dev/null
  bah config --env PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin --env LANG=C.UTF-8 \
    --cmd python3 --label org.opencontainers.image.description="stand-in for python:3.11-slim (debootstrap bookworm)" \
    --label multigrasp.base-recipe="$BASE_RECIPE" "$ctr"
  bah commit --quiet "$ctr" "$BASE" >/dev/null
  bah rm "$ctr" >/dev/null
  cleanup
  cleanup() { :; }
}

step "base image $BASE"
if [ -z "$(bah images --quiet --filter reference="$BASE" 2>/dev/null)" ]; then
  make_base
elif [ "$(bah inspect --type image --format '{{index .OCIv1.Config.Labels "multigrasp.base-recipe"}}' "$BASE")" \
       != "$BASE_RECIPE" ]; then
  say "the cached $BASE was made by an older recipe: making it again"
  bah rmi "$BASE" >/dev/null
  make_base
else
  say "using the cached $BASE"
fi

# pip inside the build needs what pip needs on this machine: its CA bundle, and the local
# torch wheel folder (the PyTorch index may be unreachable). Both are mounted only while the
# RUN steps run (they are not in the image), with a pip.conf naming them.
pipconf="$(mktemp -d /tmp/multigrasp-pipconf.XXXXXX)"
cleanup() { rm -rf "$pipconf"; }
cert="$(pip config get global.cert 2>/dev/null || true)"
cert="${PIP_CERT:-${cert:-/etc/ssl/certs/ca-certificates.crt}}"
wheels="${TORCH_WHEELS:-}"
if [ -z "$wheels" ]; then
  wheels="$(pip config list 2>/dev/null | sed -n "s/^[^=]*find-links='\(.*\)'$/\1/p" | head -n1)"
fi
args=()
vols=()
{
  echo "[global]"
  if [ -f "$cert" ]; then echo "cert = /run/multigrasp-build/ca.crt"; vols+=(--volume "$cert:/run/multigrasp-build/ca.crt:ro"); fi
  index="$(pip config get global.index-url 2>/dev/null || true)"
  [ -n "$index" ] && echo "index-url = $index"
} >"$pipconf/pip.conf"
vols+=(--volume "$pipconf/pip.conf:/etc/pip.conf:ro")
if [ -n "$wheels" ] && compgen -G "$wheels/torch-2.13.0+cpu*.whl" >/dev/null; then
  say "torch from the local wheel folder $wheels"
  vols+=(--volume "$wheels:/run/multigrasp-build/wheels:ro")
  args+=(--build-arg "TORCH_PIP_ARGS=--find-links /run/multigrasp-build/wheels")
else
  say "torch from the Dockerfile's default index (no local torch-2.13.0+cpu wheel found)"
fi

step "buildah build -t $TAG (vfs storage, chroot isolation, host network)"
t0=$(date +%s)
bah build --pull=never --isolation chroot --network host --format docker --layers=false \
  "${vols[@]}" "${args[@]}" -t "$TAG" .
say "built $TAG in $(( $(date +%s) - t0 )) s"
bah images --format '{{.Name}}:{{.Tag}} {{.Size}}' --filter reference="$TAG" | sed 's/^/build-image: /' >&2
