# shellcheck shell=bash
# Shared setup of scripts/test, scripts/demo and scripts/bench-dynamics (sourced, not run):
# the Debian packages the Python side needs and the repository's .venv built from requirements.txt.
# Works on a clean machine that has only the Rust toolchain and python3.

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
VENV="$REPO/.venv"
PY="$VENV/bin/python"
export PATH="$HOME/.cargo/bin:$PATH"
cd "$REPO"

log() { printf '\n==> %s\n' "$*" >&2; }
warn() { printf '\n!!! %s\n' "$*" >&2; }

# run CMD...: logs the command, runs it and records its wall time for `summary`.
STEPS=()
run() {
  log "$*"
  local start=$SECONDS
  "$@"
  STEPS+=("$(printf '%5ds  %s' $((SECONDS - start)) "$*")")
}

# stage NAME CMD...: `run` under a short stage name; `summary` tabulates the stages and, when
# STAGE_TIMES names a file, writes {"stages": {NAME: seconds, ...}, "total_s": seconds} there.
STAGE_NAMES=()
STAGE_SECONDS=()
stage() {
  local name=$1 start=$EPOCHREALTIME
  shift
  run "$@"
  STAGE_NAMES+=("$name")
  STAGE_SECONDS+=("$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')")
}

summary() {
  local total
  total=$(awk -v a="$SCRIPT_START_REAL" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')
  log "done in ${total}s"
  printf '%s\n' "${STEPS[@]}" >&2
  [ ${#STAGE_NAMES[@]} -gt 0 ] || return 0
  printf '\n%-14s %9s\n' stage seconds >&2
  local i json=""
  for i in "${!STAGE_NAMES[@]}"; do
    printf '%-14s %9s\n' "${STAGE_NAMES[$i]}" "${STAGE_SECONDS[$i]}" >&2
    json+="${json:+, }\"${STAGE_NAMES[$i]}\": ${STAGE_SECONDS[$i]}"
  done
  printf '%-14s %9s\n' total "$total" >&2
  if [ -n "${STAGE_TIMES:-}" ]; then
    mkdir -p "$(dirname "$STAGE_TIMES")"
    printf '{"stages": {%s}, "total_s": %s}\n' "$json" "$total" > "$STAGE_TIMES"
    log "stage times in $STAGE_TIMES"
  fi
}
SCRIPT_START=$SECONDS
SCRIPT_START_REAL=$EPOCHREALTIME

_apt_updated=0
# apt_install PKG...: installs the Debian packages that are missing, with sudo when not root.
# Returns 1 (after a clear message) when that is impossible: no apt, or neither root nor sudo.
apt_install() {
  local missing=() p
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if ! command -v apt-get >/dev/null 2>&1; then
    warn "not a Debian system (no apt-get): please install the equivalents of: ${missing[*]}"
    return 1
  fi
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1 && { sudo -n true 2>/dev/null || [ -t 0 ]; }; then
      sudo=(sudo)
    else
      warn "cannot install ${missing[*]}: not root and no usable sudo; install them and rerun"
      return 1
    fi
  fi
  log "installing Debian packages: ${missing[*]}"
  if [ "$_apt_updated" -eq 0 ]; then
    "${sudo[@]}" apt-get update -qq
    _apt_updated=1
  fi
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Debian libraries of the Python wheels: libtbb12 (ecospy), libosmesa6 and libegl1 (MuJoCo
# offscreen rendering). Missing ones are reported, not fatal: only the tests that need them fail.
ensure_runtime_packages() {
  if ! apt_install libtbb12 libosmesa6 libegl1; then
    warn "continuing without them: ecospy and MuJoCo rendering tests will fail"
  fi
  # headless rendering through OSMesa unless the caller chose otherwise
  export MUJOCO_GL="${MUJOCO_GL:-osmesa}"
  export PYOPENGL_PLATFORM="${PYOPENGL_PLATFORM:-osmesa}"
}

# Creates .venv from requirements.txt, or reuses it when the stamp (hash of requirements.txt and
# of the Python version) says it is up to date.
ensure_venv() {
  command -v python3 >/dev/null 2>&1 || { warn "python3 is required"; exit 1; }
  local want
  want="$( { python3 --version 2>&1; cat "$REPO/requirements.txt"; } | sha256sum | cut -d' ' -f1)"
  local stamp="$VENV/.tandem-requirements.sha256"
  if [ -x "$PY" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
    log "reusing .venv (requirements.txt unchanged)"
    return 0
  fi
  if [ ! -x "$PY" ]; then
    if ! python3 -c 'import venv, ensurepip' >/dev/null 2>&1; then
      local ver
      ver="$(python3 -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')"
      apt_install "python$ver-venv" || { warn "python3 cannot create virtual environments"; exit 1; }
    fi
    log "creating .venv"
    python3 -m venv "$VENV"
  fi
  log "installing requirements.txt into .venv (first run downloads the wheels)"
  "$PY" -m pip install --quiet --disable-pip-version-check -r "$REPO/requirements.txt"
  echo "$want" > "$stamp"
}
