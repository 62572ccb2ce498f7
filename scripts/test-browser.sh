#!/usr/bin/env bash
# Browser end-to-end tests: headless Debian Chromium driven by playwright-core (npm), against
# the page served by scripts/serve.py (python3's http.server with gzip) on a free port. Screenshots of every view and the
# exported files go to artifacts/ (gitignored); measured numbers to artifacts/metrics.json.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"

chromium_bin="${CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$chromium_bin" ]; then
  echo "test-browser: installing Debian's chromium"
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y chromium || { apt-get update && apt-get install -y chromium; }
fi

npm ci --no-audit --no-fund
node scripts/www-vendor.mjs
if [ "${SKIP_WASM_BUILD:-0}" != "1" ]; then
  bash scripts/setup.sh
  bash scripts/wasm-build.sh --release --target web --out-dir www/pkg
fi

port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')"
mkdir -p artifacts
python3 scripts/serve.py "$port" --bind 127.0.0.1 --directory www > artifacts/http-server.log 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
for _ in $(seq 1 50); do
  if python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:${port}/index.html')" 2>/dev/null; then break; fi
  sleep 0.1
done

export BASE_URL="http://127.0.0.1:${port}/"
export CHROMIUM="$chromium_bin"
node --test --test-concurrency=1 --test-reporter=spec e2e/
