#!/usr/bin/env bash
# The out-of-tree plugin path end to end (issue 21, item 9): install gustwb into a prefix, build
# the README's worked example (the sharp_edged gust) against the installed CMake package, load it
# in the installed gustwb in place of the one gustwb built, run the contract suite over it, and
# check that the same plugin compiled by another compiler is refused by its build tag.
#
#   plugin_package.sh BUILD_DIR SOURCE_DIR CONTRACT_TESTS
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
contract=$(realpath "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
core_lib=$(find "$prefix" -name 'libgustwb_core.so' -print -quit)
[ -n "$core_lib" ] || fail "no libgustwb_core.so under $prefix"
libdir=$(dirname "$core_lib")
[ -f "$libdir/cmake/gustwb/gustwbConfig.cmake" ] || fail "no gustwbConfig.cmake in $libdir/cmake/gustwb"
installed=$libdir/gustwb/plugins/libgustwb_gust_sharp_edged.so
[ -f "$installed" ] || fail "the installed tree has no $installed"
rm "$installed"

build_plugin() {  # build_plugin DIR CXX
  cmake -S "$src/tests/out_of_tree" -B "$1" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$2" -DCMAKE_PREFIX_PATH="$prefix" \
    -DPLUGIN_SOURCE_DIR="$src/plugins/gust/sharp_edged" \
    -DCMAKE_CXX_FLAGS="-Wall -Wextra -Wpedantic -Werror" >"$1.log" 2>&1 ||
    { cat "$1.log"; fail "configuring the plugin with $2 against $prefix"; }
  cmake --build "$1" >>"$1.log" 2>&1 || { cat "$1.log"; fail "building the plugin with $2"; }
}

# 1. The same compiler as the core: built, found, listed from its own folder, usable.
build_plugin "$work/gcc" "$(command -v g++)"
plugins=$work/gcc/gustwb/plugins
[ -f "$plugins/libgustwb_gust_sharp_edged.so" ] || fail "no plugin library in $plugins"
out=$(GUSTWB_PLUGIN_PATH=$plugins "$prefix/bin/gustwb" plugins gust sharp_edged) ||
  fail "the installed gustwb does not load the plugin: $out"
grep -qF "($plugins/libgustwb_gust_sharp_edged.so)" <<<"$out" ||
  fail "gustwb plugins gust sharp_edged does not name the out-of-tree library: $out"
GUSTWB_PLUGIN_PATH=$plugins "$prefix/bin/gustwb" check "$src/workflows/naca0012_sharp_edged_gust.yaml" \
  >"$work/check.log" 2>&1 || { cat "$work/check.log"; fail "gustwb check of a workflow using it"; }

# 2. The contract suite over it, against the installed core (LD_LIBRARY_PATH comes before the
# test binary's RUNPATH): discovery finds sharp_edged only through GUSTWB_PLUGIN_PATH (the build
# tree's copy would be a duplicate, an error), and the gust contract runs on it, from the
# example.yaml its build folder names.
LD_LIBRARY_PATH=$libdir GUSTWB_PLUGIN_PATH=$plugins "$contract" --gtest_brief=1 \
  --gtest_filter='PluginDiscovery.FindsEveryBuiltPlugin:*GustContract*/SharpEdged' \
  >"$work/contract.log" 2>&1 || { cat "$work/contract.log"; fail "the contract suite over the plugin"; }
ran=$(grep -oE '[0-9]+ tests? from [0-9]+ test suites? ran' "$work/contract.log" | grep -oE '^[0-9]+')
[ "${ran:-0}" -ge 10 ] || { cat "$work/contract.log"; fail "only ${ran:-0} contract tests ran"; }

# 3. Another compiler: the build tag names it and the loader refuses the library.
if command -v clang++ >/dev/null; then
  build_plugin "$work/clang" "$(command -v clang++)"
  set +e
  out=$(GUSTWB_PLUGIN_PATH=$work/clang/gustwb/plugins "$prefix/bin/gustwb" plugins 2>&1)
  status=$?
  set -e
  [ "$status" -ne 0 ] || fail "a clang-built plugin was accepted by a $("$prefix/bin/gustwb" --version)"
  grep -qE "has build tag 'Clang-[0-9]+\|.*expected 'GNU-[0-9]+\|" <<<"$out" ||
    fail "the refusal does not name both compilers: $out"
  echo "clang-built plugin refused: $out"
else
  echo "clang++ not found: the other-compiler check is skipped"
fi
echo "out-of-tree plugin: built, loaded, $ran contract tests passed"
