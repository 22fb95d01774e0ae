#!/usr/bin/env bash
# A throw-away PostgreSQL cluster for the tests: initdb in DIR, its unix socket in DIR, no TCP,
# no system service. Run as root (as CI is), the cluster belongs to the 'postgres' user the
# Debian package creates, since initdb refuses to run as root.
#   postgres_cluster.sh start DIR   prints the connection URL; exits 3, the reason on stderr,
#                                   where PostgreSQL's server is not installed
#   postgres_cluster.sh stop DIR    stops it at once and removes DIR
#   postgres_cluster.sh down DIR     stops it (fast), keeping its data; `up DIR` starts it again
set -euo pipefail
cmd=$1
dir=$2
bindir=${DAMBREAK_PG_BINDIR:-$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1)}
if [ -z "$bindir" ] || [ ! -x "$bindir/initdb" ]; then
  echo "PostgreSQL's server is not installed (apt-get install postgresql-15, or set DAMBREAK_PG_BINDIR)" >&2
  exit 3
fi
as_owner() { if [ "$(id -u)" = 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi; }
case $cmd in
  start)
    mkdir -p "$dir"
    if [ "$(id -u)" = 0 ]; then
      id postgres > /dev/null 2>&1 || { echo "running as root, and there is no 'postgres' user to own the cluster" >&2; exit 3; }
      chown postgres "$dir"
    fi
    as_owner "$bindir/initdb" -D "$dir/data" -A trust -U dambreak --no-sync -E UTF8 > "$dir/initdb.log" 2>&1 || { cat "$dir/initdb.log" >&2; exit 1; }
    as_owner "$bindir/pg_ctl" -D "$dir/data" -o "-k $dir -c listen_addresses= -F -c max_connections=300" -w -t 60 -l "$dir/server.log" start > /dev/null ||
      { cat "$dir/server.log" >&2; exit 1; }
    echo "postgresql://dambreak@/postgres?host=$dir"
    ;;
  down)
    as_owner "$bindir/pg_ctl" -D "$dir/data" -m fast -w stop > /dev/null
    ;;
  up)
    as_owner "$bindir/pg_ctl" -D "$dir/data" -o "-k $dir -c listen_addresses= -F -c max_connections=300" -w -t 60 -l "$dir/server.log" start > /dev/null
    ;;
  stop)
    [ -d "$dir/data" ] && as_owner "$bindir/pg_ctl" -D "$dir/data" -m immediate -w stop > /dev/null 2>&1 || true
    rm -rf "$dir"
    ;;
  *)
    echo "usage: $0 start|stop|down|up DIR" >&2
    exit 2
    ;;
esac
