#!/usr/bin/env bash
# The README's picture of the twin's page: a 30 s demo (the shipped KC-TD3 actor, 50 ms each way,
# 1 % loss) serving the page, opened 20 s in by Debian's chromium through playwright-core
# (bridge/web/test/follow.mjs), screenshot after 5 s of watching.
# Needs: the release build, chromium, and `npm ci` in bridge/web.
set -euo pipefail
cd "$(dirname "$0")/../.."
addr="${1:-127.0.0.1:8080}"
out="${2:-docs/images/twin-page.png}"
./target/release/twinsync demo --duration 30s --http "$addr" --out-dir out/page-screenshot > out/page-screenshot.log 2>&1 &
demo=$!
sleep 20
(cd bridge/web && node test/follow.mjs "http://$addr/" 5 ../../out/page-screenshot.json "../../$out")
wait "$demo"
echo "wrote $out"
