#!/usr/bin/env bash
# The browser build of yawlab, and its headless-browser test.
#
#   scripts/web.sh toolchain     fetch what the web build needs (cached in .web-toolchain/), print versions
#   scripts/web.sh build         build dist/: index.html + wasm-bindgen output (+ wasm-opt)
#   scripts/web.sh serve [PORT]  serve dist/ on http://127.0.0.1:PORT/ (default 8080)
#   scripts/web.sh test          build, then drive dist/ in headless Chromium (WebGPU and WebGL2 modes)
#   scripts/web.sh clippy        cargo clippy of the library for wasm32 (-D warnings), with the same toolchain
#
# How the wasm is built: there is no wasm32 standard library for the machine's Rust and none can be
# downloaded, so the image's nightly rebuilds std itself (-Zbuild-std). Its sysroot has no rust-src,
# so the library sources come from Debian's rust-src package (suite sid by default), downloaded with
# a private apt configuration under .web-toolchain/apt/ and unpacked with dpkg -x, never installed.
# cargo is pointed at them with __CARGO_TESTS_ONLY_SRC_ROOT, which only works as a real environment
# variable (not in .cargo/config's [env]).
#
# Settings (environment):
#   WEB_NIGHTLY=nightly               rustup toolchain that builds the wasm
#   WEB_RUST_SRC_SUITE=sid            Debian suite(s) to take rust-src from, space-separated
#   WEB_RUST_SRC_VERSION=             pin a rust-src package version (default: the suite's candidate);
#                                     'auto': the newest one in the suites of the nightly's Rust x.y
#   WEB_DEBIAN_MIRROR=                Debian mirror (default: the one in this machine's apt sources)
#   WEB_PROFILE=web                   cargo profile of the wasm build: `web` (Cargo.toml: opt-level z but 3
#                                     for egui and its font rasteriser, fat LTO, one codegen unit, no debug
#                                     info) gave 6.41 MiB after wasm-opt -Oz (2.57 gzipped) where `release`
#                                     with -O1 gave 8.66 (3.12), the same sources one after the other;
#                                     `release` builds several minutes faster
#   WEB_RUSTFLAGS=-Zlocation-detail=none
#                                     RUSTFLAGS of the wasm build (the caller's RUSTFLAGS are not used:
#                                     flags meant for the host, like -Ctarget-cpu=native, break wasm;
#                                     wgpu 30 needs no --cfg=web_sys_unstable_apis). The default leaves
#                                     file and line out of panic messages (the page's panics then say
#                                     what, not where; natively they say both): with the web profile's
#                                     opt-level z, 6.10 -> 5.50 MiB after wasm-opt (README "A small page")
#   WEB_JOBS=1                        cargo -j for the wasm build (1 on a shared dev machine;
#                                     when CI=true the default is all cores)
#   WEB_WASM_OPT=1                    run wasm-opt (npm binaryen) on the wasm; 0 skips it
#   WEB_WASM_OPT_LEVEL=-Oz            wasm-opt flag. Measured on the hello-world probe (8.92 MB after
#                                     wasm-bindgen, 2.71 MB gzipped): -O1 27 s 6.71 MB (2.43 gz),
#                                     -Os 94 s 6.40 MB (2.45), -Oz 137 s 6.27 MB (2.44)
#   WEB_TEST_MODES=webgpu,webgl2      browser modes scripts/web.sh test runs
#   WEB_TOOLCHAIN_DIR=.web-toolchain  cache; CARGO_TARGET_DIR (default target/web) the build's
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TOOLS="${WEB_TOOLCHAIN_DIR:-$ROOT/.web-toolchain}"
DIST="$ROOT/dist"
WEBDIR="$ROOT/web"
NIGHTLY="${WEB_NIGHTLY:-nightly}"
PROFILE="${WEB_PROFILE:-web}"
if [ "${CI:-}" = true ]; then JOBS="${WEB_JOBS:-$(nproc)}"; else JOBS="${WEB_JOBS:-1}"; fi
TARGET=wasm32-unknown-unknown
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target/web}"

# ------------------------------------------------------------------ helpers
say() { printf 'web.sh: %s\n' "$*" >&2; }
die() { printf 'web.sh: error: %s\n' "$*" >&2; exit 1; }
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
# phase NAME CMD...: runs CMD, saying how long it took.
phase() {
  local name="$1" t0 rc=0
  shift
  say "==> $name"
  t0="$(now)"
  "$@" || rc=$?
  if [ "$rc" -eq 0 ]; then say "<== $name: done in $(since "$t0") s"; else say "<== $name: FAILED after $(since "$t0") s"; fi
  return "$rc"
}
need() { command -v "$1" >/dev/null 2>&1 || die "$1 not found${2:+: $2}"; }
filesize() { stat -c %s "$1"; }
human() { awk -v n="$1" 'BEGIN { printf "%.2f MiB (%d bytes)", n / 1048576, n }'; }

nightly_version() { rustc "+$NIGHTLY" -V 2>/dev/null; }

check_nightly() {
  need rustup "the web build needs the image's rustup toolchains"
  nightly_version >/dev/null || die "rustup toolchain '$NIGHTLY' is missing (rustup toolchain list); set WEB_NIGHTLY to the image's nightly"
  case "$(nightly_version)" in *-nightly*) ;; *) die "'$NIGHTLY' is $(nightly_version), not a nightly: -Zbuild-std needs one" ;; esac
}

# ------------------------------------------------------------------ rust-src from Debian
APT="$TOOLS/apt"
SRC_STORE="$TOOLS/rust-src"

debian_mirror() {
  if [ -n "${WEB_DEBIAN_MIRROR:-}" ]; then echo "$WEB_DEBIAN_MIRROR"; return; fi
  # The machine's own Debian mirror: the first archive URI (…/debian, not …/debian-security).
  local uri
  uri="$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources 2>/dev/null |
    grep -v '^[[:space:]]*#' | grep -oE '(https?|file)://[^][ ]*/debian/?([[:space:]]|$)' | head -n1 | tr -d '[:space:]' || true)"
  echo "${uri:-http://deb.debian.org/debian}"
}

# apt-get / apt-cache with a private configuration: our own sources list, state and cache, and no
# preferences of the machine's; nothing is ever installed with it.
papt() {
  local tool="$1"
  shift
  "$tool" \
    -o Dir::Etc::SourceList="$APT/sources.list" \
    -o Dir::Etc::SourceParts="$APT/sources.list.d" \
    -o Dir::Etc::Preferences="$APT/preferences" \
    -o Dir::Etc::PreferencesParts="$APT/preferences.d" \
    -o Dir::State="$APT/state" \
    -o Dir::State::status="$APT/state/status" \
    -o Dir::Cache="$APT/cache" \
    -o Acquire::Languages=none \
    -o Acquire::IndexTargets::deb::DEP-11::DefaultEnabled=false \
    -o Acquire::IndexTargets::deb::DEP-11-icons::DefaultEnabled=false \
    -o Acquire::IndexTargets::deb::DEP-11-icons-small::DefaultEnabled=false \
    -o APT::Sandbox::User=root \
    "$@"
}

apt_setup() {
  local mirror suite keyring=/usr/share/keyrings/debian-archive-keyring.gpg
  mirror="$(debian_mirror)"
  [ -r "$keyring" ] || die "$keyring not found (Debian's debian-archive-keyring package): cannot check the $mirror signatures"
  mkdir -p "$APT/sources.list.d" "$APT/preferences.d" "$APT/state/lists/partial" "$APT/cache/archives/partial"
  : >"$APT/preferences"
  [ -e "$APT/state/status" ] || : >"$APT/state/status"
  {
    for suite in ${WEB_RUST_SRC_SUITE:-sid}; do
      echo "deb [signed-by=$keyring] $mirror $suite main"
    done
  } >"$APT/sources.list.new"
  if ! cmp -s "$APT/sources.list.new" "$APT/sources.list" 2>/dev/null; then
    mv "$APT/sources.list.new" "$APT/sources.list"
    rm -f "$APT/state/updated"
  else
    rm -f "$APT/sources.list.new"
  fi
  say "private apt: $(tr '\n' ';' <"$APT/sources.list")"
}

apt_update() {
  papt apt-get -q update >"$APT/update.log" 2>&1 || {
    tail -n 20 "$APT/update.log" >&2
    die "apt-get update of the private rust-src sources failed (log: $APT/update.log)"
  }
  touch "$APT/state/updated"
}

nightly_minor() { nightly_version | awk '{ print $2 }' | cut -d- -f1 | cut -d. -f1,2; }

# The rust-src version to use: the pin; with 'auto' the newest on offer whose Rust release is the
# nightly's x.y; else the private suites' candidate.
rust_src_wanted() {
  case "${WEB_RUST_SRC_VERSION:-}" in
    "") papt apt-cache policy rust-src 2>/dev/null | awk '/Candidate:/ { print $2 }' ;;
    auto) papt apt-cache madison rust-src 2>/dev/null | awk -F'|' -v w="$(nightly_minor)." '{ gsub(/ /, "", $2); if (index($2, w) == 1) print $2 }' |
      sort -u | sort_debian_versions | tail -n1 ;;
    *) echo "$WEB_RUST_SRC_VERSION" ;;
  esac
}

# Sorts Debian versions, lowest first (dpkg's own ordering).
sort_debian_versions() {
  local versions=() v i j tmp
  while read -r v; do versions+=("$v"); done
  for ((i = 1; i < ${#versions[@]}; i++)); do
    for ((j = i; j > 0; j--)); do
      if dpkg --compare-versions "${versions[j - 1]}" gt "${versions[j]}"; then
        tmp="${versions[j]}"; versions[j]="${versions[j - 1]}"; versions[j - 1]="$tmp"
      else break; fi
    done
  done
  [ "${#versions[@]}" -eq 0 ] || printf '%s\n' "${versions[@]}"
}

# Finds or fetches the library sources; sets SRC_ROOT and SRC_PKG_VERSION.
ensure_rust_src() {
  need dpkg-deb "Debian's dpkg"
  need apt-get "Debian's apt"
  local pinned="${WEB_RUST_SRC_VERSION:-}" ver
  mkdir -p "$SRC_STORE"
  # A pinned version already unpacked: no network at all.
  if [ -n "$pinned" ] && [ "$pinned" != auto ] && [ -f "$SRC_STORE/$pinned/library/Cargo.lock" ]; then
    SRC_PKG_VERSION="$pinned"
  else
    apt_setup
    # Refresh the index once a day at most; the unpacked sources are kept whatever the suite does.
    if [ ! -e "$APT/state/updated" ] || [ -n "$(find "$APT/state/updated" -mmin +1440 2>/dev/null)" ]; then
      phase "apt-get update (private, ${WEB_RUST_SRC_SUITE:-sid})" apt_update
    fi
    ver="$(rust_src_wanted)"
    if [ -z "$ver" ] || [ "$ver" = "(none)" ]; then
      die "no rust-src${pinned:+ matching '$pinned' (nightly: $(nightly_version))} in suite(s) '${WEB_RUST_SRC_SUITE:-sid}' of $(debian_mirror); on offer: $(papt apt-cache madison rust-src | awk -F'|' '{ gsub(/ /, "", $2); printf "%s ", $2 }')"
    fi
    SRC_PKG_VERSION="$ver"
    if [ ! -f "$SRC_STORE/$ver/library/Cargo.lock" ]; then
      phase "rust-src $ver: download and unpack" fetch_rust_src "$ver"
    fi
  fi
  SRC_ROOT="$SRC_STORE/$SRC_PKG_VERSION/library"
  ln -sfn "$SRC_PKG_VERSION" "$SRC_STORE/current"
  say "rust-src $SRC_PKG_VERSION: $SRC_ROOT"
}

fetch_rust_src() {
  local ver="$1" tmp deb lib
  tmp="$(mktemp -d "$SRC_STORE/.fetch.XXXXXX")"
  (cd "$tmp" && papt apt-get -q download "rust-src=$ver") >"$tmp/download.log" 2>&1 || {
    cat "$tmp/download.log" >&2
    rm -rf "$tmp"
    die "apt-get download rust-src=$ver failed; versions on offer: $(papt apt-cache madison rust-src | awk -F'|' '{ gsub(/ /, "", $2); printf "%s ", $2 }')"
  }
  deb="$(ls "$tmp"/rust-src_*.deb)"
  say "downloaded $(basename "$deb"), $(human "$(filesize "$deb")"); unpacking (dpkg -x, not installed)"
  dpkg -x "$deb" "$tmp/x"
  lib="$(find "$tmp/x/usr/src" -mindepth 2 -maxdepth 2 -type d -name library | head -n1)"
  if [ -z "$lib" ] || [ ! -f "$lib/Cargo.lock" ]; then
    rm -rf "$tmp"
    die "rust-src $ver has no usr/src/rustc-*/library/Cargo.lock"
  fi
  # Only library/ is needed (80 MB of the 450 MB unpacked): keep that, drop the rest.
  rm -rf "${SRC_STORE:?}/$ver"
  mkdir -p "$SRC_STORE/$ver"
  mv "$lib" "$SRC_STORE/$ver/library"
  basename "$(dirname "$lib")" >"$SRC_STORE/$ver/upstream" # e.g. rustc-1.97.1
  rm -rf "$tmp"
}

# upstream Rust version of the sources, e.g. 1.97.1
rust_src_upstream() { sed 's/^rustc-//' "$SRC_STORE/$SRC_PKG_VERSION/upstream" 2>/dev/null || echo "${SRC_PKG_VERSION%%+*}"; }

# Warn (do not stop) when the sources are not of the nightly's minor release: such pairs rarely build.
compare_versions() {
  local nv sv
  nv="$(nightly_minor)"
  sv="$(rust_src_upstream | cut -d. -f1,2)"
  if [ "$nv" != "$sv" ]; then
    say "warning: rust-src $SRC_PKG_VERSION holds the library of Rust $(rust_src_upstream), the nightly is $(nightly_version);"
    say "         -Zbuild-std only builds when the two are close (this pair is untested). Pin one of Rust $nv:"
    say "         WEB_RUST_SRC_SUITE='sid trixie-backports' WEB_RUST_SRC_VERSION=auto picks one"
  fi
}

# ------------------------------------------------------------------ wasm-bindgen-cli
lock_version() {
  awk -v want="$1" '$1 == "name" && $3 == "\"" want "\"" { getline; gsub(/"/, "", $3); print $3; exit }' "$ROOT/Cargo.lock"
}

ensure_wasm_bindgen() {
  [ -f "$ROOT/Cargo.lock" ] || die "no Cargo.lock in $ROOT"
  WB_VERSION="$(lock_version wasm-bindgen)"
  [ -n "$WB_VERSION" ] || die "Cargo.lock has no wasm-bindgen package: add the wasm32 dependencies to Cargo.toml (see src/web.rs)"
  WASM_BINDGEN="$TOOLS/wasm-bindgen-$WB_VERSION/bin/wasm-bindgen"
  if [ -x "$WASM_BINDGEN" ] && [ "$("$WASM_BINDGEN" --version 2>/dev/null)" = "wasm-bindgen $WB_VERSION" ]; then
    say "wasm-bindgen-cli $WB_VERSION: cached at $WASM_BINDGEN"
    return
  fi
  phase "cargo install wasm-bindgen-cli $WB_VERSION (from crates.io, into $TOOLS)" install_wasm_bindgen
  [ "$("$WASM_BINDGEN" --version)" = "wasm-bindgen $WB_VERSION" ] || die "installed $WASM_BINDGEN reports '$("$WASM_BINDGEN" --version)', not $WB_VERSION"
}

install_wasm_bindgen() {
  # Stable builds the host tool; a target dir of its own, kept until the install succeeds, so a
  # retry after a failure does not start over. A debug build: on this machine, one after the other, it installs
  # in 101 s against the release build's 205 s and runs in 3.8 s against 1.1 s on yawlab's wasm, with
  # byte-identical output (CI installs it every run).
  env -u CARGO_TARGET_DIR -u RUSTFLAGS cargo +stable install wasm-bindgen-cli --version "$WB_VERSION" --debug \
    --root "$TOOLS/wasm-bindgen-$WB_VERSION" --target-dir "$TOOLS/build-wasm-bindgen" -j "$JOBS" --quiet
  rm -rf "$TOOLS/build-wasm-bindgen"
}

# ------------------------------------------------------------------ npm (wasm-opt, playwright-core)
ensure_npm() {
  need node "Node.js (the image's)"
  need npm "npm (the image's)"
  [ -f "$WEBDIR/package-lock.json" ] || die "$WEBDIR/package-lock.json missing"
  if [ -f "$WEBDIR/node_modules/.package-lock.json" ] && [ "$WEBDIR/node_modules/.package-lock.json" -nt "$WEBDIR/package-lock.json" ] \
    && [ -x "$WEBDIR/node_modules/.bin/wasm-opt" ]; then
    say "npm packages of web/: installed"
    return
  fi
  # playwright-core never downloads a browser; we use Debian's chromium.
  phase "npm ci (web/: binaryen, playwright-core)" npm_ci
}

npm_ci() {
  (cd "$WEBDIR" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error >"$TOOLS/npm-ci.log" 2>&1) || {
    head -n 20 "$TOOLS/npm-ci.log" >&2
    die "npm ci in web/ failed (log: $TOOLS/npm-ci.log)"
  }
}

# ------------------------------------------------------------------ chromium
ensure_chromium() {
  if [ -x /usr/bin/chromium ]; then
    say "chromium: $(/usr/bin/chromium --version 2>/dev/null | head -n1)"
    return
  fi
  [ "$(id -u)" -eq 0 ] || die "/usr/bin/chromium is missing and we are not root: apt-get install chromium"
  phase "apt-get install chromium (Debian)" install_chromium
}

install_chromium() {
  apt-get -q update >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get -q install -y --no-install-recommends chromium >/dev/null
}

# ------------------------------------------------------------------ build
crate_lib_name() {
  (
    cd "$ROOT"
    cargo +stable metadata --no-deps --format-version 1 --offline 2>/dev/null || cargo +stable metadata --no-deps --format-version 1
  ) | python3 -c 'import json, sys
m = json.load(sys.stdin)
libs = [t["name"] for p in m["packages"] for t in p["targets"] if "lib" in t["kind"] or "rlib" in t["kind"]]
print(libs[0] if libs else "")'
}

cargo_wasm() {
  local log="$CARGO_TARGET_DIR/web-build.log"
  mkdir -p "$CARGO_TARGET_DIR"
  say "cargo +$NIGHTLY rustc --lib --crate-type cdylib --no-default-features --features gui --target $TARGET -Zbuild-std=std,panic_abort --profile $PROFILE -j $JOBS"
  say "  with __CARGO_TESTS_ONLY_SRC_ROOT=$SRC_ROOT, CARGO_TARGET_DIR=$CARGO_TARGET_DIR (log: $log)"
  local rc
  set +e
  # The caller's RUSTFLAGS are dropped (a .cargo/config.toml [target.wasm32-unknown-unknown]
  # rustflags then still applies); WEB_RUSTFLAGS replaces them.
  local envs=(-u RUSTFLAGS)
  local flags="${WEB_RUSTFLAGS--Zlocation-detail=none}"
  [ -z "$flags" ] || envs+=("RUSTFLAGS=$flags")
  # The page needs the visualiser, not the command line: no clap, rayon or anyhow in the bundle.
  (cd "$ROOT" && env "${envs[@]}" __CARGO_TESTS_ONLY_SRC_ROOT="$SRC_ROOT" cargo "+$NIGHTLY" rustc --lib --crate-type cdylib \
    --no-default-features --features gui --target "$TARGET" -Zbuild-std=std,panic_abort --profile "$PROFILE" -j "$JOBS" 2>&1) | tee "$log" >&2
  rc="${PIPESTATUS[0]}"
  set -e
  [ "$rc" -eq 0 ] && return 0
  # Did the standard library itself fail (its sources do not fit this nightly), or our code?
  # (Only the crates that live in library/ are named: std's crates.io dependencies, like libc or
  # hashbrown, are also ordinary dependencies of the app.)
  if grep -qE "could not compile \`(core|alloc|std|compiler_builtins|panic_abort|panic_unwind|unwind|std_detect|proc_macro|sysroot|rustc-std-workspace-[a-z]+)\`" "$log" \
    || grep -qF -- "--> $SRC_ROOT" "$log" || grep -qF "$SRC_ROOT/Cargo.lock" "$log"; then
    say "error: the standard library sources of Debian's rust-src $SRC_PKG_VERSION (Rust $(rust_src_upstream))"
    say "       do not build with this nightly: $(nightly_version)."
    say "       The nightly is fixed by the machine image, so use a rust-src of Rust $(nightly_minor).x, e.g."
    local alt
    alt="$(WEB_RUST_SRC_SUITE="sid trixie-backports" suggest_rust_src || true)"
    [ -n "$alt" ] && say "       $alt"
    die "rust-src $SRC_PKG_VERSION does not build with $(nightly_version) (see $log)"
  fi
  die "the wasm build failed (not in the standard library; see $log)"
}

# Lists rust-src versions in sid and trixie-backports whose Rust release matches the nightly's.
suggest_rust_src() {
  local want saved_apt="$APT"
  want="$(nightly_minor)"
  APT="$TOOLS/apt-suggest"
  apt_setup >/dev/null 2>&1 && apt_update >/dev/null 2>&1 || { APT="$saved_apt"; return 1; }
  papt apt-cache madison rust-src | awk -F'|' -v w="$want" '{
    gsub(/ /, "", $2); split($3, a, " "); split(a[2], b, "/")
    if (index($2, w ".") == 1) print "WEB_RUST_SRC_SUITE=" b[1] " WEB_RUST_SRC_VERSION=" $2 }' | head -n1
  APT="$saved_apt"
}

wasm_opt_features() {
  local f flags=""
  for f in $(rustc "+$NIGHTLY" --print cfg --target "$TARGET" | sed -n 's/^target_feature="\(.*\)"$/\1/p'); do
    case "$f" in
      bulk-memory) flags+=" --enable-bulk-memory" ;;
      bulk-memory-opt) flags+=" --enable-bulk-memory-opt" ;;
      multivalue) flags+=" --enable-multivalue" ;;
      mutable-globals) flags+=" --enable-mutable-globals" ;;
      nontrapping-fptoint) flags+=" --enable-nontrapping-float-to-int" ;;
      reference-types) flags+=" --enable-reference-types" ;;
      sign-ext) flags+=" --enable-sign-ext" ;;
      simd128) flags+=" --enable-simd" ;;
      call-indirect-overlong) flags+=" --enable-call-indirect-overlong" ;;
      *) say "wasm-opt: do not know the wasm feature '$f' of $TARGET"; return 1 ;;
    esac
  done
  echo "$flags"
}

cmd_build() {
  check_nightly
  need python3
  ensure_rust_src
  compare_versions
  ensure_wasm_bindgen
  [ "${WEB_WASM_OPT:-1}" = 0 ] || ensure_npm

  local lib wasm raw_size bg_size bg_gz opt_size stamp sum
  lib="$(crate_lib_name)"
  [ -n "$lib" ] || die "no library target in $ROOT/Cargo.toml (the web build compiles the lib as a cdylib)"
  phase "cargo build of $lib for $TARGET (nightly, build-std)" cargo_wasm
  wasm="$CARGO_TARGET_DIR/$TARGET/$PROFILE/$lib.wasm"
  [ "$PROFILE" = dev ] && wasm="$CARGO_TARGET_DIR/$TARGET/debug/$lib.wasm"
  [ -f "$wasm" ] || die "cargo did not produce $wasm"
  raw_size="$(filesize "$wasm")"

  # wasm-bindgen and wasm-opt only when the wasm (or the tools, or index.html) changed.
  sum="$( { sha256sum "$wasm" "$WEBDIR/index.html" | cut -d' ' -f1; echo "$WB_VERSION ${WEB_WASM_OPT:-1} ${WEB_WASM_OPT_LEVEL:--Oz}"; } | sha256sum | cut -d' ' -f1)"
  stamp="$DIST/.web-build-stamp"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$sum" ] && [ -f "$DIST/yawlab_bg.wasm" ]; then
    say "dist/ is up to date with $wasm"
  else
    rm -rf "$DIST.new"
    mkdir -p "$DIST.new"
    phase "wasm-bindgen --target web" "$WASM_BINDGEN" --target web --no-typescript --out-dir "$DIST.new" --out-name yawlab "$wasm"
    bg_size="$(filesize "$DIST.new/yawlab_bg.wasm")"
    bg_gz="$(gzip -9c "$DIST.new/yawlab_bg.wasm" | wc -c)"
    if [ "${WEB_WASM_OPT:-1}" != 0 ]; then
      local feats
      if feats="$(wasm_opt_features)"; then
        # shellcheck disable=SC2086
        phase "wasm-opt ${WEB_WASM_OPT_LEVEL:--Oz}" "$WEBDIR/node_modules/.bin/wasm-opt" "${WEB_WASM_OPT_LEVEL:--Oz}" $feats \
          "$DIST.new/yawlab_bg.wasm" -o "$DIST.new/yawlab_bg.opt.wasm"
        mv "$DIST.new/yawlab_bg.opt.wasm" "$DIST.new/yawlab_bg.wasm"
      else
        say "wasm-opt skipped"
      fi
    fi
    opt_size="$(filesize "$DIST.new/yawlab_bg.wasm")"
    cp "$WEBDIR/index.html" "$DIST.new/index.html"
    echo "$sum" >"$DIST.new/.web-build-stamp"
    {
      echo "wasm from cargo ($PROFILE): $(human "$raw_size")"
      echo "after wasm-bindgen:        $(human "$bg_size"), gzip -9: $(human "$bg_gz")"
      if [ "$opt_size" != "$bg_size" ]; then
        echo "after wasm-opt ${WEB_WASM_OPT_LEVEL:--Oz}:        $(human "$opt_size"), gzip -9: $(human "$(gzip -9c "$DIST.new/yawlab_bg.wasm" | wc -c)")"
      fi
    } >"$DIST.new/.sizes"
    rm -rf "$DIST"
    mv "$DIST.new" "$DIST"
  fi
  say "dist/: $(cd "$DIST" && ls | tr '\n' ' ')"
  sed 's/^/web.sh:   /' "$DIST/.sizes" >&2
  say "versions: $(nightly_version); rust-src $SRC_PKG_VERSION; wasm-bindgen $WB_VERSION"
}

cmd_clippy() {
  check_nightly
  ensure_rust_src
  compare_versions
  phase "cargo clippy --lib for $TARGET (nightly, build-std, -D warnings)" clippy_wasm
}

clippy_wasm() {
  say "cargo +$NIGHTLY clippy --lib --no-default-features --features gui --target $TARGET -Zbuild-std=std,panic_abort --locked -j $JOBS -- -D warnings"
  (cd "$ROOT" && env -u RUSTFLAGS __CARGO_TESTS_ONLY_SRC_ROOT="$SRC_ROOT" cargo "+$NIGHTLY" clippy --lib \
    --no-default-features --features gui --target "$TARGET" -Zbuild-std=std,panic_abort --locked -j "$JOBS" -- -D warnings)
}

cmd_toolchain() {
  check_nightly
  ensure_rust_src
  compare_versions
  ensure_wasm_bindgen
  ensure_npm
  say "nightly:      $(nightly_version)"
  say "rust-src:     $SRC_PKG_VERSION (Rust $(rust_src_upstream)) at $SRC_ROOT"
  say "on offer:     $(papt apt-cache madison rust-src 2>/dev/null | awk -F'|' '{ gsub(/ /, "", $2); split($3, a, " "); printf "%s (%s)  ", $2, a[2] }')"
  say "wasm-bindgen: $WB_VERSION at $WASM_BINDGEN"
  say "wasm-opt:     $("$WEBDIR/node_modules/.bin/wasm-opt" --version)"
}

cmd_serve() {
  local port="${1:-8080}"
  [[ "$port" =~ ^[0-9]+$ ]] || die "PORT must be a number, not '$port'"
  [ -f "$DIST/index.html" ] || die "dist/index.html not found: run scripts/web.sh build first"
  need python3
  say "serving $DIST at http://127.0.0.1:$port/ (Ctrl-C stops)"
  exec python3 -m http.server "$port" --bind 127.0.0.1 --directory "$DIST"
}

cmd_test() {
  cmd_build
  ensure_chromium
  ensure_npm
  local t0
  t0="$(now)"
  say "==> headless chromium test of dist/ (${WEB_TEST_MODES:-webgpu,webgl2})"
  local rc=0
  node "$WEBDIR/test.mjs" --dist "$DIST" --out "$ROOT/screenshots/web" --modes "${WEB_TEST_MODES:-webgpu,webgl2}" || rc=$?
  say "<== browser test: exit $rc after $(since "$t0") s"
  return "$rc"
}

case "${1:-}" in
  toolchain) cmd_toolchain ;;
  build) cmd_build ;;
  serve) shift; cmd_serve "$@" ;;
  test) cmd_test ;;
  clippy) cmd_clippy ;;
  -h | --help | help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' ;;
  *) sed -n '3,8p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2 ;;
esac
