# make install: the tools and their man pages (help2man) under DESTDIR/PREFIX.
source "$(dirname "$0")/common.bash"
command -v help2man >/dev/null || { skip "install" "help2man not installed (apt-get install help2man)"; exit 0; }
cd "$ROOT"
check "make install DESTDIR=... PREFIX=/usr" bash -c "make --no-print-directory -s install DESTDIR=$WORK/d PREFIX=/usr > $WORK/install.out 2>&1"
for t in tools/*.cpp; do
  n=$(basename "$t" .cpp)
  check "$n installed" test -x "$WORK/d/usr/bin/$n"
  check "$n.1: NAME line and its options" bash -c "MANWIDTH=300 man -l $WORK/d/usr/share/man/man1/$n.1 2>/dev/null | sed -n '/^NAME/{n;p}' | grep -qE '^ *$n +- ' && man -l $WORK/d/usr/share/man/man1/$n.1 2>/dev/null | grep -q -- '--version'"
done
