#!/usr/bin/env bash
# Install test: `cmake --install` this build into a temporary prefix, then check
#   - the layout: versioned library + symlinks, every header of include/, fixpipe.pc, the CMake package,
#     bin/heightplot;
#   - readelf: SONAME libfixpipe.so.<major>, no NEEDED Mesa/GL/GLU library; heightplot's RUNPATH;
#   - nm: the library exports only gl*, glu* and OSMesa* functions (no C++ symbols);
#   - the exported CMake target needs neither glm nor Threads;
#   (a) `cc osmesa_pixels.c $(pkg-config --cflags --libs fixpipe) -lm` with PKG_CONFIG_PATH at the prefix
#       builds, links libfixpipe (not Mesa), and its pixel check passes with LD_LIBRARY_PATH;
#   (b) a separate CMake project doing find_package(fixpipe) (with glm made unfindable) configures,
#       builds the same program against fixpipe::fixpipe, and it passes too;
#   - the installed heightplot starts without LD_LIBRARY_PATH (--help).
# Usage: run-install-test.sh --build-dir DIR --source-dir DIR --cmake CMAKE --generator GEN
#                            --c-compiler CC --version X.Y.Z --libdir LIBDIR (relative, e.g. lib)
set -euo pipefail

build_dir="" source_dir="" cmake_bin="" generator="" c_compiler="" version="" libdir=""
while (($# > 0)); do
  case "$1" in
    --build-dir) build_dir="$2" ;;
    --source-dir) source_dir="$2" ;;
    --cmake) cmake_bin="$2" ;;
    --generator) generator="$2" ;;
    --c-compiler) c_compiler="$2" ;;
    --version) version="$2" ;;
    --libdir) libdir="$2" ;;
    *) echo "run-install-test.sh: unknown argument: $1" >&2; exit 2 ;;
  esac
  shift 2
done
for v in build_dir source_dir cmake_bin generator c_compiler version libdir; do
  [[ -n "${!v}" ]] || { echo "run-install-test.sh: --${v//_/-} is required" >&2; exit 2; }
done
major="${version%%.*}"

failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
step() { echo "== $*"; }

work="$(mktemp -d "${TMPDIR:-/tmp}/fixpipe-install-test.XXXXXX")"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

step "cmake --install $build_dir --prefix $prefix"
"$cmake_bin" --install "$build_dir" --prefix "$prefix" >"$work/install.log" 2>&1 || {
  cat "$work/install.log" >&2
  echo "FAIL: cmake --install failed" >&2
  exit 1
}

step "installed layout"
lib="$prefix/$libdir/libfixpipe.so.$version"
for f in "$lib" "$prefix/include/GL/osmesa.h" "$prefix/include/GL/glu.h" \
         "$prefix/$libdir/pkgconfig/fixpipe.pc" "$prefix/$libdir/cmake/fixpipe/fixpipeConfig.cmake" \
         "$prefix/$libdir/cmake/fixpipe/fixpipeConfigVersion.cmake" \
         "$prefix/$libdir/cmake/fixpipe/fixpipeTargets.cmake" "$prefix/bin/heightplot"; do
  [[ -f "$f" && ! -L "$f" ]] || fail "missing file: ${f#"$prefix"/}"
done
[[ -x "$prefix/bin/heightplot" ]] || fail "bin/heightplot is not executable"
[[ "$(readlink "$prefix/$libdir/libfixpipe.so.$major" 2>/dev/null)" == "libfixpipe.so.$version" ]] ||
  fail "$libdir/libfixpipe.so.$major is not a symlink to libfixpipe.so.$version"
[[ "$(readlink "$prefix/$libdir/libfixpipe.so" 2>/dev/null)" == "libfixpipe.so.$major" ]] ||
  fail "$libdir/libfixpipe.so is not a symlink to libfixpipe.so.$major"
# Every public header of the source tree is installed, unchanged, at the same place under include/
# (other components may install more, e.g. a GLUT variant in its own subfolder).
src_include="$(cd "$source_dir/../../include" && pwd)"
while IFS= read -r header; do
  cmp -s "$src_include/$header" "$prefix/include/$header" || fail "include/$header is not installed (or differs)"
done < <(cd "$src_include" && find . -type f \( -name '*.h' -o -name '*.hpp' \) | sed 's|^\./||' | sort)

if [[ -f "$lib" ]]; then
  step "readelf -d: SONAME and dependencies"
  dynamic="$(readelf -d "$lib")"
  grep -q "(SONAME).*\[libfixpipe\.so\.$major\]" <<<"$dynamic" ||
    fail "SONAME is not libfixpipe.so.$major: $(grep SONAME <<<"$dynamic" || echo none)"
  if grep "(NEEDED)" <<<"$dynamic" | grep -Eiq '\[lib(OSMesa|GL|GLU|GLX|GLdispatch|glm)[.-]'; then
    fail "libfixpipe depends on a GL/Mesa library: $(grep NEEDED <<<"$dynamic")"
  fi

  step "nm -D: exported symbols"
  # Defined dynamic symbols, excluding the linker's own markers (_init/_fini and the section
  # boundary symbols some binutils versions export): everything else must be a GL/GLU/OSMesa name.
  exported="$(nm -D --defined-only "$lib" | awk '{ print $NF }' |
              grep -Ev '^(_init|_fini|_edata|_end|__bss_start)$' || true)"
  [[ -n "$exported" ]] || fail "libfixpipe exports nothing"
  bad="$(grep -Ev '^(gl|glu|OSMesa)[A-Z][A-Za-z0-9_]*$' <<<"$exported" || true)"
  [[ -z "$bad" ]] || fail "libfixpipe exports symbols other than gl*/glu*/OSMesa* ($(wc -l <<<"$bad")):
$(head -20 <<<"$bad")"
  grep -q '^OSMesaCreateContext$' <<<"$exported" || fail "OSMesaCreateContext is not exported"
fi

step "exported CMake target has no glm/Threads requirement"
if grep -Eq 'glm|Threads|find_dependency' "$prefix/$libdir"/cmake/fixpipe/*.cmake; then
  fail "the CMake package refers to glm/Threads: $(grep -En 'glm|Threads|find_dependency' "$prefix/$libdir"/cmake/fixpipe/*.cmake)"
fi

step "(a) pkg-config + cc"
mkdir -p "$work/a"
cp "$source_dir/osmesa_pixels.c" "$work/a/prog.c"
export PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig"
(
  cd "$work/a"
  echo "pkg-config --cflags --libs fixpipe: $(pkg-config --cflags --libs fixpipe)"
  # shellcheck disable=SC2046 # word splitting of pkg-config's output is the point
  cc prog.c $(pkg-config --cflags --libs fixpipe) -lm -o prog
) || fail "(a) cc prog.c \$(pkg-config --cflags --libs fixpipe) -lm failed"
if [[ -x "$work/a/prog" ]]; then
  needed="$(readelf -d "$work/a/prog" | grep '(NEEDED)' || true)"
  grep -q '\[libfixpipe\.so\.'"$major"'\]' <<<"$needed" || fail "(a) prog does not link libfixpipe.so.$major"
  if grep -Eiq '\[lib(OSMesa|GL|GLU)[.-]' <<<"$needed"; then fail "(a) prog links a Mesa/GL library: $needed"; fi
  LD_LIBRARY_PATH="$prefix/$libdir" "$work/a/prog" || fail "(a) the OSMesa program's pixel check failed"
  # The include path must resolve our GL/osmesa.h and GL/glu.h, not the system's.
  # shellcheck disable=SC2046
  (cd "$work/a" && cc -M prog.c $(pkg-config --cflags fixpipe)) >"$work/a/deps" 2>&1 || true
  for h in GL/osmesa.h GL/glu.h; do
    used="$(grep -o "[^[:space:]]*/$h" "$work/a/deps" | head -1 || true)"
    [[ -n "$used" && "$(realpath "$used")" == "$(realpath "$prefix/include/$h")" ]] ||
      fail "(a) <$h> does not come from the installed headers (used: ${used:-none})"
  done
fi
unset PKG_CONFIG_PATH

step "(b) find_package(fixpipe) from a CMake project"
if "$cmake_bin" -S "$source_dir/consumer" -B "$work/b" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
     -DCMAKE_C_COMPILER="$c_compiler" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON --no-warn-unused-cli \
     >"$work/b.log" 2>&1 && "$cmake_bin" --build "$work/b" >>"$work/b.log" 2>&1; then
  "$work/b/consumer" || fail "(b) the CMake consumer's pixel check failed"
else
  cat "$work/b.log" >&2
  fail "(b) configuring or building the find_package(fixpipe) consumer failed"
fi

step "installed heightplot runs (RUNPATH)"
if [[ -x "$prefix/bin/heightplot" ]]; then
  readelf -d "$prefix/bin/heightplot" | grep -Fq "[\$ORIGIN/../$libdir]" ||
    fail "bin/heightplot has no RUNPATH \$ORIGIN/../$libdir"
  env -u LD_LIBRARY_PATH "$prefix/bin/heightplot" --help >/dev/null ||
    fail "bin/heightplot --help failed without LD_LIBRARY_PATH"
fi

if ((failures > 0)); then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "install test passed"
