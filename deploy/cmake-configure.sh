# Sourced by main-job.sh and test.sh: configures build/ with ccache as the compiler launcher when it is installed
# (a rebuild of an unchanged tree then takes seconds instead of minutes), and with "$@" as further options.
# ccache caches files compiled with a precompiled header (cmake/precompiled.cmake) only with these sloppiness flags
# (its manual, "Precompiled headers").
eyeplant_configure() {
  local launcher=()
  if command -v ccache > /dev/null; then
    local ccache="env;CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime;ccache"
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$ccache" -DCMAKE_C_COMPILER_LAUNCHER="$ccache")
  fi
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@"
}
