# Sourced by tools/quickstart.sh and tools/ci/instrumented_build.sh: the one place that installs
# Debian packages.
# install_missing PKG...: apt-get installs those of the packages that are not installed yet
# (as root, or with sudo), quietly, without recommends; does nothing when all are there.
install_missing() {
  local missing=() pkg
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  ((${#missing[@]})) || return 0
  echo "formsim: installing ${missing[*]}" >&2
  local sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}
