// The target that compiles the static libraries' shared precompiled header (cmake/build_cost.cmake).
