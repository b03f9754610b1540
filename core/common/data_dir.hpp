// Where eyeplant's shipped data (the DDS configurations) lies, found from the running program and never from the
// source tree: <prefix>/share/eyeplant beside the executable's <prefix>/bin (build/bin -> build/share/eyeplant,
// /usr/bin -> /usr/share/eyeplant), else the installed data folder (a Python interpreter's process).
#pragma once

#include <filesystem>

namespace eyeplant {

// The first of those folders that exists; empty when none does.
std::filesystem::path shared_data_dir();

}  // namespace eyeplant
