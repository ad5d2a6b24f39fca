#!/usr/bin/env bash
# scripts/install-deps.sh against stand-ins for dpkg-query and apt-get (label
# quick; nothing is installed or removed): which packages each group asks apt
# for, that apt is told never to remove anything on its own (--no-remove), and
# that an installed python3-paraview blocking libvtk9-dev is removed only when
# asked for (--replace-paraview), never without a terminal and without saying so.
#   tests/package/test_install_deps.sh SOURCE_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "install-deps test: $*" >&2; exit 1; }

# The stand-ins: dpkg-query (called as dpkg-query -W -f=FORMAT PACKAGE...)
# says "installed" for the packages listed in $work/installed; apt-get records its arguments; sudo runs its command.
mkdir "$work/bin"
cat > "$work/bin/dpkg-query" <<'SH'
#!/usr/bin/env bash
# dpkg-query -W -f=FORMAT PACKAGE...: one line per installed package.
printf '%s\n' "${@:3}" | grep -Fx -f "$STUB_INSTALLED" | sed 's/$/ install ok installed/'
exit 0
SH
cat > "$work/bin/apt-get" <<'SH'
#!/usr/bin/env bash
echo "$*" >> "$STUB_APT_LOG"
SH
printf '#!/usr/bin/env bash\nexec "$@"\n' > "$work/bin/sudo"
chmod +x "$work/bin/"*
export STUB_INSTALLED="$work/installed" STUB_APT_LOG="$work/apt.log"

# Runs install-deps with stdin not a terminal; prints its output, returns its status.
deps() {
  : > "$STUB_APT_LOG"
  env -u INDENTLAB_REPLACE_PARAVIEW PATH="$work/bin:$PATH" bash "$src/scripts/install-deps.sh" "$@" \
    < /dev/null > "$work/out" 2>&1
}
asked() { grep '^install ' "$STUB_APT_LOG" | tr ' ' '\n'; }

# Nothing installed: the users' group has the build and run packages only.
: > "$work/installed"
deps || fail "the users' group failed: $(cat "$work/out")"
for p in cmake pkg-config libhdf5-dev libdeflate-dev libvtk9-dev qt6-base-dev ffmpeg pybind11-dev; do
  asked | grep -qx "$p" || fail "the users' group lacks $p"
done
for p in clang libclang-rt-14-dev slurmd slurmctld munge xvfb libgtest-dev python3-pytest python3-nbconvert; do
  ! asked | grep -qx "$p" || fail "the users' group installs the test tool $p"
done
asked | grep -qx -- --no-remove || fail "apt may remove packages on its own: $(cat "$STUB_APT_LOG")"
deps --tests || fail "the tests' group failed: $(cat "$work/out")"
for p in cmake libdeflate-dev libvtk9-dev clang libclang-rt-14-dev slurmd munge xvfb libgtest-dev zlib1g-dev python3-pytest python3-nbconvert; do
  asked | grep -qx "$p" || fail "the tests' group lacks $p"
done

# python3-paraview installed, libvtk9-dev not: refused, nothing asked of apt,
# the message names the conflict and the ways on.
printf 'python3-paraview\n' > "$work/installed"
if deps; then fail "install-deps went on with python3-paraview installed"; fi
[ ! -s "$STUB_APT_LOG" ] || fail "apt was called although install-deps refused: $(cat "$STUB_APT_LOG")"
for words in python3-paraview python3-vtk9 libvtk9-dev "apt-get remove python3-paraview" --replace-paraview; do
  grep -qF -- "$words" "$work/out" || fail "the refusal does not say '$words': $(cat "$work/out")"
done
if deps --tests; then fail "install-deps --tests went on with python3-paraview installed"; fi
# Asked for: removed in the same transaction, saying so.
deps --tests --replace-paraview || fail "--replace-paraview failed: $(cat "$work/out")"
asked | grep -qx python3-paraview- || fail "python3-paraview not removed: $(cat "$STUB_APT_LOG")"
! asked | grep -qx -- --no-remove || fail "--no-remove with a removal asked for"
grep -q "removing python3-paraview" "$work/out" || fail "the removal is not said: $(cat "$work/out")"
INDENTLAB_REPLACE_PARAVIEW=1 PATH="$work/bin:$PATH" bash "$src/scripts/install-deps.sh" < /dev/null > "$work/out" 2>&1 \
  || fail "INDENTLAB_REPLACE_PARAVIEW=1 failed: $(cat "$work/out")"
# With libvtk9-dev already there python3-paraview cannot be blocking anything: left alone.
printf 'python3-paraview\nlibvtk9-dev\n' > "$work/installed"
deps --tests || fail "install-deps refused although libvtk9-dev is installed: $(cat "$work/out")"
! asked | grep -qx python3-paraview- || fail "python3-paraview removed although nothing needed it"
echo "install-deps test: ok"
