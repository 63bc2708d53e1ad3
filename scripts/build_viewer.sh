#!/usr/bin/env bash
# Rebuild the vendored viewer bundle (vendor/viewer/viewer.bundle.js) from
# recon/viewer/src/viewer.js and three.js from npm. Only needed after editing the
# viewer source or moving to another three.js release: the bundle is committed,
# so users and CI never run npm.
set -euo pipefail
cd "$(dirname "$0")/.."
THREE_VERSION=${THREE_VERSION:-0.187.0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp recon/viewer/src/viewer.js "$work/"
(cd "$work" && npm init -y >/dev/null && npm install --silent "three@$THREE_VERSION" esbuild@0.25 >/dev/null \
  && ./node_modules/.bin/esbuild viewer.js --bundle --minify --format=iife --target=es2020 \
       --legal-comments=none --outfile=viewer.bundle.js)
{ echo "/* pc4novis viewer (recon/viewer/src/viewer.js) bundled with three.js $THREE_VERSION (MIT, see THREE_LICENSE) */"
  cat "$work/viewer.bundle.js"; } > vendor/viewer/viewer.bundle.js
cp "$work/node_modules/three/LICENSE" vendor/viewer/THREE_LICENSE
echo "wrote vendor/viewer/viewer.bundle.js ($(wc -c < vendor/viewer/viewer.bundle.js) bytes)"
