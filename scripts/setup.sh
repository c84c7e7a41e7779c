#!/usr/bin/env bash
# Installs everything the build, the tests and the demo need, idempotently.
# Fast when all is present: one dpkg-query and one directory check.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)

mapfile -t pkgs < <(grep -v '^\s*#' "$here/packages.txt" | grep -v '^\s*$')
missing=()
while read -r pkg status; do
  [[ $status == "install ok installed" ]] || missing+=("$pkg")
done < <(dpkg-query -W -f='${Package} ${Status}\n' "${pkgs[@]}" 2>/dev/null || true)
# dpkg-query prints nothing for packages it has never heard of.
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || {
    [[ " ${missing[*]-} " == *" $p "* ]] || missing+=("$p")
  }
done

# Node.js and npm may come from elsewhere than Debian (the base image has its own); only install
# Debian's when there is no npm at all.
command -v npm >/dev/null || missing+=(nodejs npm)

if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian package(s): ${missing[*]}"
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 2; }
    sudo="sudo"
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# npm checkers (SARIF and glTF validators), pinned, kept out of the repository: installed once
# per machine into a cache folder that every clone links to as .tcc-tools.
tools="${TCC_TOOLS_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/tcc/tools-v1}"
if [[ ! -f "$tools/.installed" ]]; then
  echo "setup: installing npm checkers into $tools"
  mkdir -p "$tools"
  log="$tools/npm-install.log"
  if ! (cd "$tools" && npm install --no-audit --no-fund \
      gltf-validator@2.0.0-dev.3.10 @microsoft/sarif-multitool@5.7.0 >"$log" 2>&1); then
    echo "setup: npm install failed (the whole log: $log):" >&2
    grep -i "err" "$log" | head -20 >&2
    exit 1
  fi
  # npm 11 skips the package's postinstall chmod (see ecosystem.md 4)
  chmod u+x "$tools"/node_modules/@microsoft/sarif-multitool-linux/Sarif.Multitool 2>/dev/null || true
  touch "$tools/.installed"
fi
if [[ ! -e "$root/.tcc-tools" ]]; then
  ln -s "$tools" "$root/.tcc-tools"
fi
