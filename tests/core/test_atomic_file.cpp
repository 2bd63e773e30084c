// write_file_atomically (src/core/atomic_file.hpp): complete content, no temporary left behind.

#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "src/core/atomic_file.hpp"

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
  for (const auto& entry : fs::directory_iterator(dir))
    files += entry.is_regular_file();
  CHECK(files == 1);
  CHECK_THROWS(heddle::write_file_atomically(dir / "missing-dir" / "x", "y"));
  fs::remove_all(dir);
}

TEST_CASE("the temporaries of a process that no longer exists are removed, others kept",
          "[core][atomic_file]") {
  const fs::path dir = fs::temp_directory_path() / ("heddle-stale-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  long dead = 4194303;  // the largest pid Linux hands out; search down for one not in use
  while (dead > 1 && !(::kill(static_cast<pid_t>(dead), 0) != 0 && errno == ESRCH))
    --dead;
  REQUIRE(dead > 1);
  const std::string mine = std::to_string(::getpid()), gone = std::to_string(dead);
  const std::vector<std::string> kept = {"summary.json.tmp." + mine, "efforts.csv", "notes.tmp.txt",
                                         "x.tmp."};
  const std::string stale = "step-000009.vtu.tmp." + gone;
  for (const std::string& name : kept)
    std::ofstream(dir / name) << "x";
  std::ofstream(dir / stale) << "x";
  CHECK(heddle::remove_stale_temporaries(dir) == 1);
  CHECK(!fs::exists(dir / stale));
  for (const std::string& name : kept)
    CHECK(fs::exists(dir / name));
  CHECK(heddle::remove_stale_temporaries(dir / "missing") == 0);
  fs::remove_all(dir);
}
