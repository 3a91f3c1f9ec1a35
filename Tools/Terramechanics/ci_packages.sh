# ci_packages.sh: sourced by build.sh, .ci/run and the CI scripts here. need_packages P...: installs the missing
# Debian packages when run as root with apt, otherwise names them and fails.
need_packages() {
  missing=""
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
  done
  [ -z "$missing" ] && return 0
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "installing$missing"
    export DEBIAN_FRONTEND=noninteractive
    # shellcheck disable=SC2086
    apt-get install -y -qq --no-install-recommends $missing >/dev/null 2>&1 \
      || { apt-get update -qq >/dev/null 2>&1 && apt-get install -y -qq --no-install-recommends $missing >/dev/null; } \
      || { echo "apt-get could not install:$missing" >&2; return 1; }
  else
    echo "missing Debian packages:$missing (sudo apt-get install$missing)" >&2
    return 1
  fi
}
