// write_file_atomically (src/core/atomic_file.hpp): complete content, no temporary left behind.

#include "src/core/atomic_file.hpp"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST_CASE("atomic write replaces the file and leaves no temporary", "[core][atomic_file]") {
  const fs::path dir = fs::temp_directory_path() / ("heddle-atomic-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / "out.json";
  heddle::write_file_atomically(p, "first");
  heddle::write_file_atomically(p, "second, longer content");
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(ss.str() == "second, longer content");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  CHECK(files == 1);
  CHECK_THROWS(heddle::write_file_atomically(dir / "missing-dir" / "x", "y"));
  fs::remove_all(dir);
}
