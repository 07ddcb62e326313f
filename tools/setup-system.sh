#!/usr/bin/env bash
# System packages the tests need: Debian's Chromium at /usr/bin/chromium and its headless shell at
# /usr/bin/chromium-headless-shell (tests/book_site.py drives both with Playwright; no browser is ever downloaded,
# `playwright install` is never run) and a font for the pages' text (MathJax brings its own).  Idempotent;
# installing needs root and apt.
set -euo pipefail
BROWSERS=(/usr/bin/chromium /usr/bin/chromium-headless-shell)
missing=()
for browser in "${BROWSERS[@]}"; do
  [ -x "$browser" ] || missing+=("$browser")
done
if [ "${#missing[@]}" = 0 ]; then
  exit 0
fi
if [ "$(id -u)" != "0" ]; then
  echo "setup-system: ${missing[*]} missing and this is not root; install Debian's 'chromium' and 'chromium-headless-shell' packages" >&2
  exit 1
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup-system: ${missing[*]} missing and there is no apt-get; install Chromium and its headless shell there" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends chromium chromium-headless-shell fonts-dejavu-core
for browser in "${BROWSERS[@]}"; do
  test -x "$browser"
done
