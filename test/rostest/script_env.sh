# Sourced by the rostest scripts: `script_env DEVEL_DIR WORK_DIR` sources the devel space (its
# setup.bash reads unset variables) and makes WORK_DIR anew.
script_env() {
  set +u
  source "$1/setup.bash"
  set -u
  rm -rf "$2"
  mkdir -p "$2"
}
