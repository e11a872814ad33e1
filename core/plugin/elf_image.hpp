// A plugin file checked against its own ELF headers before the dynamic loader maps it: the
// loader maps the file's segments and touches them, so a truncated or damaged library ends in
// SIGBUS inside dlopen, with no word of which file. Checked here: the ELF magic, a 64-bit
// shared object of this machine and byte order, the program and section header tables and
// every loadable segment within the file's size.
#pragma once

#include <filesystem>

namespace gustwb {

// Throws gustwb::Error "cannot load plugin library '<file>': <what is wrong>".
void checkElfImage(const std::filesystem::path& file);

}  // namespace gustwb
