#!/usr/bin/env bash
# version.sh: the version the tools and reports carry: `git describe` of HEAD, with "-dirty" when
# a tracked file outside runs/ differs from it. The study's runs/ holds data (checkpoints the
# running deposits rewrite every few minutes), never code, so it does not make a build dirty.
# "unknown" outside a git checkout. At most 63 characters: the tools hold it in a 64-byte array
# (lib/core/version.hpp), so a longer tag is cut, keeping its end (the commit and "-dirty").
set -uo pipefail
cd "$(dirname "$0")/.." || exit 1
v=$(git describe --always --tags 2>/dev/null) || { echo unknown; exit 0; }
git diff --quiet HEAD -- . ':(exclude)runs' 2>/dev/null || v=$v-dirty
(( ${#v} > 63 )) && v=${v: -63}
echo "$v"
