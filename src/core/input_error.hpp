#pragma once
/// \file input_error.hpp
/// The error for bad user input: names the file, the line (0 when not line-based) and the field.
/// The CLI turns it into a message on stderr and exit status 2, with nothing written.
///
/// Example:
///   throw InputError(path, 12, "loom_card", "row has 27 entries, the case has 28 heddles");

#include <stdexcept>
#include <string>

namespace heddle {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, const std::string& what)
      : std::runtime_error(format(file, line, field, what)), file_(std::move(file)), line_(line), field_(std::move(field)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& field, const std::string& what) {
    std::string s = file.empty() ? std::string("<command line>") : file;
    if (line > 0) s.append(":").append(std::to_string(line));
    if (!field.empty()) s.append(": ").append(field);
    s.append(": ").append(what);
    return s;
  }
  std::string file_;
  int line_;
  std::string field_;
};

/// Process exit statuses of the heddle command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;    ///< a check missed its target, or a run did not finish
inline constexpr int kExitBadInput = 2;   ///< bad argument or input file; nothing written

}  // namespace heddle
