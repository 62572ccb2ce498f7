#!/usr/bin/env bash
# Idempotent toolchain setup for a fresh machine that already has Rust (rustup) and Node:
#   - the wasm32-unknown-unknown target,
#   - wasm-pack (built with cargo if missing),
# (wasm-opt comes from the npm package binaryen, installed by `npm ci`; scripts/wasm-build.sh runs it.)
# wasm-pack builds the matching wasm-bindgen-cli itself on first use (about 3-7 minutes once)
# when its download fails.
set -euo pipefail

export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"

log() { printf '[setup] %s\n' "$*" >&2; }

if ! command -v cargo >/dev/null 2>&1; then
  log "cargo not found: install Rust first (https://rustup.rs)"
  exit 1
fi

if command -v rustup >/dev/null 2>&1; then
  rustup target add wasm32-unknown-unknown
elif ! rustc --print target-libdir --target wasm32-unknown-unknown >/dev/null 2>&1; then
  log "rustup not found and the wasm32-unknown-unknown target is not installed"
  exit 1
fi

if command -v wasm-pack >/dev/null 2>&1; then
  log "wasm-pack present: $(wasm-pack --version)"
else
  log "installing wasm-pack with cargo (a few minutes, once)"
  cargo install wasm-pack --locked
fi

if ! command -v node >/dev/null 2>&1; then
  log "node not found: the wasm tests (wasm-pack test --node) and the bench need Node.js"
  exit 1
fi
log "node $(node --version)"
