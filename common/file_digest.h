// SHA-256 of a file's contents (OpenSSL's EVP digest), as lowercase hex: what a run record names
// its inputs by, so a record says exactly which files ran.
#pragma once

#include <string>

namespace romie {

// throws InputError naming `path` when it cannot be read
std::string sha256_of_file(const std::string& path);

// the same of bytes in memory
std::string sha256_of(const std::string& bytes);

}  // namespace romie
