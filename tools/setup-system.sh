#!/usr/bin/env bash
# System packages the tests need: Debian's Chromium (the browser test drives it with
# Playwright; no browser is ever downloaded) and fonts.  Idempotent; needs root to install.
set -euo pipefail
if command -v chromium >/dev/null 2>&1; then
  exit 0
fi
if [ "$(id -u)" != "0" ]; then
  echo "setup-system: chromium is missing and this is not root; install Debian's 'chromium' package" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends chromium fonts-dejavu-core
