// Base64 of bytes (OpenSSL's EVP_EncodeBlock): how a report embeds its PNG frames as data: URLs,
// so the HTML file stands alone.
#pragma once

#include <string>

namespace romie {

std::string base64_of(const std::string& bytes);

}  // namespace romie
