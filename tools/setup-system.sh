#!/usr/bin/env bash
# System packages the tests need: Debian's Chromium at /usr/bin/chromium (tests/test_book_browser.py
# drives it with Playwright; no browser is ever downloaded, `playwright install` is never run) and a
# font for the pages' text (MathJax brings its own).  Idempotent; installing needs root and apt.
set -euo pipefail
CHROMIUM=/usr/bin/chromium
if [ -x "$CHROMIUM" ]; then
  exit 0
fi
if [ "$(id -u)" != "0" ]; then
  echo "setup-system: $CHROMIUM is missing and this is not root; install Debian's 'chromium' package" >&2
  exit 1
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup-system: $CHROMIUM is missing and there is no apt-get; install Chromium at $CHROMIUM" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends chromium fonts-dejavu-core
test -x "$CHROMIUM"
