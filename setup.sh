#!/usr/bin/env bash
# One-command set-up of pmpm-codegen on a fresh Debian/Ubuntu machine:
#   ./setup.sh            system packages where missing, .venv, the package with its test extras at the
#                         exact versions of requirements.lock (what CI runs)
#   ./setup.sh --latest   the same with the newest versions pyproject.toml allows (not the lock)
#   ./setup.sh --minimal  only what generate/build/check/simulate need (python3-venv, gcc, cmake);
#                         without the Cortex-M toolchain, QEMU, clang, valgrind and cppcheck the
#                         firmware and hardening tests skip
# System packages are installed with apt-get (as root, or through sudo); a package already present
# is not touched. Then: . .venv/bin/activate && pmpm-codegen all && python -m pytest
set -euo pipefail
cd "$(dirname "$0")"

minimal=0
latest=0
for arg in "$@"; do
  case "$arg" in
    --minimal) minimal=1 ;;
    --latest) latest=1 ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "setup.sh: unknown option ${arg} (use --minimal, --latest or --help)" >&2; exit 2 ;;
  esac
done

need_apt=()    # installed with their recommends
need_norec=()  # installed --no-install-recommends (QEMU pulls 169 packages otherwise, clang llvm-dev)
python3 -c 'import ensurepip, venv' >/dev/null 2>&1 || need_apt+=(python3-venv)
command -v cmake >/dev/null 2>&1 || need_apt+=(cmake)
command -v cc >/dev/null 2>&1 || need_apt+=(gcc)
if [ "$minimal" = 0 ]; then
  # the firmware (pmpm-codegen firmware, tests/test_firmware.py): Cortex-M toolchain, newlib, QEMU
  command -v arm-none-eabi-gcc >/dev/null 2>&1 || need_apt+=(gcc-arm-none-eabi)
  case "$(arm-none-eabi-gcc -print-file-name=libc.a 2>/dev/null)" in
    /*) ;;
    *) need_apt+=(libnewlib-arm-none-eabi) ;;
  esac
  command -v qemu-system-arm >/dev/null 2>&1 || need_norec+=(qemu-system-arm)
  # the hardening tests (tests/test_hardening.py): libFuzzer (clang + its runtime), valgrind, cppcheck
  command -v clang >/dev/null 2>&1 || need_norec+=(clang)
  clang_rt=$(clang -print-file-name=libclang_rt.fuzzer-x86_64.a 2>/dev/null || true)
  [ -f "$clang_rt" ] || need_norec+=(libclang-rt-dev)
  command -v valgrind >/dev/null 2>&1 || need_apt+=(valgrind)
  command -v cppcheck >/dev/null 2>&1 || need_apt+=(cppcheck)
fi

if [ $((${#need_apt[@]} + ${#need_norec[@]})) -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then
    as_root=()
  elif command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
  else
    echo "setup.sh: missing system packages: ${need_apt[*]} ${need_norec[*]}; install them as root:" >&2
    echo "  apt-get install ${need_apt[*]}; apt-get install --no-install-recommends ${need_norec[*]}" >&2
    exit 1
  fi
  echo "setup.sh: apt-get install ${need_apt[*]} ${need_norec[*]}"
  "${as_root[@]}" apt-get update -qq
  if [ ${#need_apt[@]} -gt 0 ]; then
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}"
  fi
  if [ ${#need_norec[@]} -gt 0 ]; then
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need_norec[@]}"
  fi
fi

[ -x .venv/bin/python ] || python3 -m venv .venv
if [ "$latest" = 1 ]; then
  .venv/bin/python -m pip install -q --upgrade --upgrade-strategy eager -e ".[test]"
else
  .venv/bin/python -m pip install -q -c requirements.lock -e ".[test]"
fi
echo "setup.sh: ready. Next: . .venv/bin/activate && pmpm-codegen all && python -m pytest"
