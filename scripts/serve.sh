#!/usr/bin/env bash
# Build the wasm package for the web and serve www/ on the built-in case study.
#   PORT (default 8080), HOST (default 127.0.0.1; HOST=0.0.0.0 to serve on all interfaces).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"

bash scripts/setup.sh
bash scripts/wasm-build.sh --release --target web --out-dir www/pkg
# The plotting library comes from the npm registry (package-lock.json) and is served from www/vendor/.
if [ ! -f node_modules/plotly.js-basic-dist-min/plotly-basic.min.js ]; then
  npm ci --no-audit --no-fund
fi
node scripts/www-vendor.mjs

port="${PORT:-8080}"
host="${HOST:-127.0.0.1}"
echo
echo "Serving www/ at http://localhost:${port}/  (Ctrl-C to stop)"
exec python3 scripts/serve.py "$port" --bind "$host" --directory www
