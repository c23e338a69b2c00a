# scripts/version.sh, the one version the tools, the man pages and the reports carry: in a
# throw-away git checkout holding a copy of it, "-dirty" for a changed tracked file outside runs/
# only (the study's running deposits rewrite their checkpoints there), and never more than the
# 63 characters the tools' 64-byte version array holds (lib/core/version.hpp).
source "$(dirname "$0")/common.bash"
command -v git > /dev/null || { skip "version.sh" "git is not installed"; exit 0; }
repo=$WORK/repo
mkdir -p $repo/scripts $repo/runs && cp "$ROOT/scripts/version.sh" $repo/scripts/
g() { git -C $repo -c user.name=t -c user.email=t@t "$@"; }
echo code > $repo/code.cpp && echo ckpt > $repo/runs/ckpt
g init -q && g add -A && g commit -qm one && g tag v1
check "a clean checkout at a tag: the tag" bash -c "[ \"\$(bash $repo/scripts/version.sh)\" = v1 ]"
echo rewritten > $repo/runs/ckpt
check "a changed file under runs/ does not make it dirty" bash -c "[ \"\$(bash $repo/scripts/version.sh)\" = v1 ]"
echo changed > $repo/code.cpp
check "a changed tracked file outside runs/ makes it v1-dirty" bash -c "[ \"\$(bash $repo/scripts/version.sh)\" = v1-dirty ]"
long=release-$(printf 'x%.0s' {1..70})
g tag "$long"
g tag -d v1 > /dev/null
out=$(bash $repo/scripts/version.sh) full=$long-dirty
check "a 78-character tag is cut to its last 63 characters (-dirty kept)" bash -c "
  [ ${#out} = 63 ] && [ '$out' = '${full: -63}' ]"
