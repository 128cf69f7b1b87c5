// Bad user input, with the place it came from. The CLI prints what() and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace romie {

class InputError : public std::runtime_error {
 public:
  // `where` is a file name or an option name; line 0 means "no line" (whole file, or an option).
  InputError(const std::string& where, int line, const std::string& message)
      : std::runtime_error(format(where, line, message)), where_(where), line_(line), message_(message) {}

  const std::string& where() const { return where_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }  // without the place

 private:
  static std::string format(const std::string& where, int line, const std::string& message) {
    if (line > 0) return where + ":" + std::to_string(line) + ": " + message;
    return where + ": " + message;
  }
  std::string where_;
  int line_;
  std::string message_;
};

// a value as a message shows it: at most `max` characters, then "..." (a bad field may be a
// megabyte long)
inline std::string excerpt(const std::string& value, std::size_t max = 40) {
  return value.size() <= max ? value : value.substr(0, max) + "...";
}

// names as a message lists them: "a, b, c"
inline std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace romie
