#!/bin/bash
# prepare-headers.sh - OpenFOAM v1912 headers for building idemFoam against Debian's libraries.
#
# Debian 12 ships the OpenFOAM v1912 libraries (packages openfoam, libopenfoam) but no headers
# and no wmake. This script fetches the matching source tarball from Debian's archive
# (openfoam_1912.200626.orig.tar.bz2, pinned by name and SHA-256), extracts only src/, wmake/
# and META-INFO into a prefix, and creates the flattened lnInclude directories of the
# libraries idemFoam uses (what `wmakeLnInclude` does, in well under a second).
#
# Usage:  prepare-headers.sh [--prefix DIR] [--force]
#   --prefix DIR  where to put the tree (default: $IDEM_OPENFOAM_SRC or
#                 /usr/local/share/idem/openfoam-src); pass the same value to CMake as
#                 -DIDEM_OPENFOAM_SRC=DIR.
#   --force       redo everything even if the stamp file matches.
# Environment:
#   IDEM_OPENFOAM_TARBALL=FILE  use this orig tarball instead of downloading (offline use);
#                               it must still have the pinned name and SHA-256.
# Needs root only to add a deb-src entry and to run `apt-get update` (when no deb-src entry
# for the Debian archive exists yet) and to write into /usr/local.
# Idempotent: a stamp file records what was prepared; a second run that matches returns at once.
# Prints the include root (the prefix) on the last line of stdout.
set -euo pipefail

readonly FOAM_VERSION="1912.200626"
readonly FOAM_TARBALL="openfoam_${FOAM_VERSION}.orig.tar.bz2"
readonly FOAM_SHA256="c75ca0f04cc4f49708296c1926cbde9d0138b3fef298fed54270dfe29e2df404"
# Libraries (relative to src/) that get a flattened lnInclude directory.
readonly LNINCLUDE_LIBS=(
    OpenFOAM
    OSspecific/POSIX
    finiteVolume
    meshTools
    sampling
    surfMesh
    fileFormats
    fvOptions
    dynamicMesh
    lagrangian/basic
    TurbulenceModels/turbulenceModels
    TurbulenceModels/incompressible
    transportModels/incompressible
)
# Bump when the prepared layout changes (forces a redo on machines prepared by an older script).
readonly LAYOUT_VERSION=1

prefix="${IDEM_OPENFOAM_SRC:-/usr/local/share/idem/openfoam-src}"
force=false
while [ $# -gt 0 ]; do
    case "$1" in
        --prefix) [ $# -ge 2 ] || { echo "prepare-headers.sh: --prefix needs a directory" >&2; exit 2; }
                  prefix="$2"; shift 2 ;;
        --prefix=*) prefix="${1#--prefix=}"; shift ;;
        --force) force=true; shift ;;
        -h|--help) sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) echo "prepare-headers.sh: unknown argument '$1' (accepted: --prefix DIR, --force)" >&2; exit 2 ;;
    esac
done
prefix="${prefix%/}"

die() { echo "prepare-headers.sh: ERROR: $*" >&2; exit 1; }
say() { echo "prepare-headers.sh: $*" >&2; }

stamp_file="$prefix/.idem-openfoam-headers.stamp"
stamp_text="layout=$LAYOUT_VERSION
tarball=$FOAM_TARBALL
sha256=$FOAM_SHA256
lnInclude=${LNINCLUDE_LIBS[*]}"

if ! $force && [ -f "$stamp_file" ] && [ "$(cat "$stamp_file")" = "$stamp_text" ] \
   && [ -f "$prefix/src/OpenFOAM/lnInclude/fvCFD.H" -o -f "$prefix/src/finiteVolume/lnInclude/fvCFD.H" ]; then
    say "already prepared ($FOAM_TARBALL) in $prefix"
    echo "$prefix"
    exit 0
fi

if [ -e "$prefix" ] && [ ! -f "$stamp_file" ] && [ -n "$(ls -A "$prefix" 2>/dev/null)" ]; then
    die "$prefix exists, is not empty and was not made by this script (no $(basename "$stamp_file")); refusing to overwrite it. Remove it or choose another --prefix."
fi

workdir="$(mktemp -d /tmp/idem-openfoam-src.XXXXXX)"
cleanup() { rm -rf "$workdir" "$prefix.partial.$$"; }
trap cleanup EXIT
chmod 755 "$workdir"
# apt downloads as the _apt user: let it write there (else a harmless "unsandboxed" warning)
if [ "$(id -u)" = 0 ] && id _apt >/dev/null 2>&1; then chown _apt "$workdir"; fi

# ---------------------------------------------------------------------------------------------
# 1. The orig tarball: given, or from Debian's archive with `apt-get source --download-only`.
# ---------------------------------------------------------------------------------------------
have_debsrc() {
    # Any deb-src entry (one-line or deb822 format) pointing at a Debian archive.
    grep -rqsE '^[[:space:]]*deb-src[[:space:]]' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null && return 0
    grep -lsE '^Types:.*deb-src' /etc/apt/sources.list.d/*.sources 2>/dev/null | grep -q . && return 0
    return 1
}

add_debsrc() {
    [ "$(id -u)" = 0 ] || die "no deb-src entry in /etc/apt and not root: add one (Types: deb-src, Suites: bookworm) or rerun as root"
    local src=/etc/apt/sources.list.d/debian.sources uris="http://deb.debian.org/debian" keyring="/usr/share/keyrings/debian-archive-keyring.gpg"
    if [ -f "$src" ]; then
        # Take URIs and Signed-By from the first stanza that lists the main archive.
        uris="$(awk '/^URIs:/{print $2; exit}' "$src")"
        local sb; sb="$(awk '/^Signed-By:/{print $2; exit}' "$src")"
        [ -n "$sb" ] && keyring="$sb"
    fi
    say "adding deb-src entry /etc/apt/sources.list.d/idem-debsrc.sources ($uris bookworm main)"
    cat > /etc/apt/sources.list.d/idem-debsrc.sources <<SRC
# Added by iDEM foam-coupler/openfoam/prepare-headers.sh (OpenFOAM v1912 headers).
Types: deb-src
URIs: $uris
Suites: bookworm
Components: main
Signed-By: $keyring
SRC
}

tarball=""
if [ -n "${IDEM_OPENFOAM_TARBALL:-}" ]; then
    [ -f "$IDEM_OPENFOAM_TARBALL" ] || die "IDEM_OPENFOAM_TARBALL=$IDEM_OPENFOAM_TARBALL does not exist"
    [ "$(basename "$IDEM_OPENFOAM_TARBALL")" = "$FOAM_TARBALL" ] \
        || die "IDEM_OPENFOAM_TARBALL must be $FOAM_TARBALL, got $(basename "$IDEM_OPENFOAM_TARBALL")"
    tarball="$IDEM_OPENFOAM_TARBALL"
else
    command -v apt-get >/dev/null || die "apt-get not found (this script expects Debian 12); set IDEM_OPENFOAM_TARBALL=/path/to/$FOAM_TARBALL"
    if ! have_debsrc; then
        add_debsrc
        say "apt-get update"
        apt-get update -qq >&2 || die "apt-get update failed"
    elif ! { showsrc="$(apt-cache showsrc openfoam 2>/dev/null || true)"; grep -q '^Package: openfoam' <<<"$showsrc"; }; then
        [ "$(id -u)" = 0 ] || die "deb-src entry present but the source index is missing; run 'apt-get update' as root"
        say "deb-src entry present but no source index yet: apt-get update"
        apt-get update -qq >&2 || die "apt-get update failed"
    fi
    say "fetching the OpenFOAM source package (apt-get source --download-only openfoam)"
    ( cd "$workdir" && apt-get source --download-only -qq openfoam >&2 ) \
        || die "apt-get source --download-only openfoam failed (is the Debian archive reachable?)"
    dsc="$(ls "$workdir"/openfoam_*.dsc 2>/dev/null | head -n 1 || true)"
    [ -n "$dsc" ] || die "apt-get source left no openfoam_*.dsc in $workdir"
    dsc_version="$(awk '/^Version:/{print $2; exit}' "$dsc")"
    case "$dsc_version" in
        "$FOAM_VERSION"-*) ;;
        *) die "the archive's openfoam source is version '$dsc_version', but iDEM is pinned to $FOAM_VERSION (the version of Debian 12's openfoam binaries). Use IDEM_OPENFOAM_TARBALL=/path/to/$FOAM_TARBALL." ;;
    esac
    [ -f "$workdir/$FOAM_TARBALL" ] \
        || die "expected $FOAM_TARBALL from apt-get source, found: $(cd "$workdir" && ls | tr '\n' ' ')"
    tarball="$workdir/$FOAM_TARBALL"
fi

sum="$(sha256sum "$tarball" | awk '{print $1}')"
[ "$sum" = "$FOAM_SHA256" ] || die "$tarball has SHA-256 $sum, expected $FOAM_SHA256 (pinned $FOAM_VERSION)"

# Warn (do not fail) if the installed binaries are another version: headers would not match.
if command -v dpkg-query >/dev/null; then
    bin_version="$(dpkg-query -W -f='${Version}' libopenfoam 2>/dev/null || true)"
    case "$bin_version" in
        "$FOAM_VERSION"-*|"") ;;
        *) say "WARNING: installed libopenfoam is $bin_version, the headers are $FOAM_VERSION: an ABI mismatch is likely" ;;
    esac
    [ -n "$bin_version" ] || say "WARNING: package libopenfoam is not installed: idemFoam needs it to link (apt-get install openfoam)"
fi

# ---------------------------------------------------------------------------------------------
# 2. Extract src/, wmake/, META-INFO only, into a scratch dir next to the prefix.
# ---------------------------------------------------------------------------------------------
partial="$prefix.partial.$$"
mkdir -p "$partial"
say "extracting src/ wmake/ META-INFO into $prefix"
tar -xjf "$tarball" -C "$partial" --strip-components=1 \
    --wildcards --no-wildcards-match-slash '*/src' '*/wmake' '*/META-INFO' \
    || die "extracting $tarball failed"
grep -qx 'api=1912' "$partial/META-INFO/api-info" || die "META-INFO/api-info does not say api=1912"
grep -qx 'patch=200626' "$partial/META-INFO/api-info" || die "META-INFO/api-info does not say patch=200626"

# ---------------------------------------------------------------------------------------------
# 3. Flattened lnInclude directories: the selection of wmake/wmakeLnInclude (same prune list,
#    same name patterns, first file of a name wins), one `ln -s -t` per directory.
# ---------------------------------------------------------------------------------------------
for lib in "${LNINCLUDE_LIBS[@]}"; do
    dir="$partial/src/$lib"
    [ -d "$dir" ] || die "src/$lib not found in the tarball"
    mkdir -p "$dir/lnInclude"
    ( cd "$dir/lnInclude" && find .. \
        \( -name lnInclude -o -name Make -o -name config -o -name noLink \) -prune \
        -o \( -name '*.[CHch]' -o -name '*.cc' -o -name '*.hh' -o -name '*.[ch]xx' \
              -o -name '*.[ch]pp' -o -name '*.type' \) -print0 \
      | xargs -0 -r ln -s -t . 2>/dev/null ) || true   # duplicate names: first wins, as in wmake
    n="$(find "$dir/lnInclude" -maxdepth 1 -type l | wc -l)"
    [ "$n" -gt 0 ] || die "no headers linked for src/$lib"
    say "  lnInclude src/$lib: $n files"
done

printf '%s\n' "$stamp_text" > "$partial/.idem-openfoam-headers.stamp"

# Swap in atomically-ish: the old tree (ours, stamp present) goes, the new one takes its name.
if [ -e "$prefix" ]; then rm -rf "$prefix"; fi
mkdir -p "$(dirname "$prefix")"
mv "$partial" "$prefix"
say "done: OpenFOAM $FOAM_VERSION headers in $prefix (use -DIDEM_OPENFOAM_SRC=$prefix)"
echo "$prefix"
