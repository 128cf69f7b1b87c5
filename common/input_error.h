// Bad user input, with the place it came from. The CLI prints what() and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace romie {

class InputError : public std::runtime_error {
 public:
  // `where` is a file name or an option name; line 0 means "no line" (whole file, or an option).
  InputError(const std::string& where, int line, const std::string& message)
      : std::runtime_error(format(where, line, message)), where_(where), line_(line) {}

  const std::string& where() const { return where_; }
  int line() const { return line_; }

 private:
  static std::string format(const std::string& where, int line, const std::string& message) {
    if (line > 0) return where + ":" + std::to_string(line) + ": " + message;
    return where + ": " + message;
  }
  std::string where_;
  int line_;
};

}  // namespace romie
