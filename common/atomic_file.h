// Files written whole or not at all: a temporary file beside the target, renamed into place, so
// a reader never sees half a file and a failed write leaves the old one.
#pragma once

#include <string>

namespace romie {

// writes `text` to `path` atomically (temporary file, then rename); throws InputError naming
// `where` (the option or key that named the path) when it cannot
void write_file_atomically(const std::string& path, const std::string& text, const std::string& where);

}  // namespace romie
