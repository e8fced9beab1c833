# Sourced by build.sh and test-sanitizers.sh: the CMake arguments that put ccache in front of the compiler.
# The cache lives outside the clone (ccache's own ~/.cache/ccache), and paths under the clone are hashed
# relative to it, so a fresh clone in another folder (CI) reuses what an earlier build compiled.
polycube_cache_args=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="$here"
  export CCACHE_NOHASHDIR=1
  polycube_cache_args=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
