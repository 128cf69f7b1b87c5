// A whole input file read as text, or an InputError naming it: the file is missing or
// unreadable, it is a folder, or it is larger than any input of ours should be.
#pragma once

#include <cstddef>
#include <string>

namespace romie {

constexpr std::size_t kMaxInputBytes = 256u << 20;  // 256 MiB: no site set, world, scenario or URDF comes near

std::string read_text_file(const std::string& path);

// whether `text` is valid UTF-8 (nlohmann's check: what a JSON record could not carry)
bool is_valid_utf8(const std::string& text);

}  // namespace romie
