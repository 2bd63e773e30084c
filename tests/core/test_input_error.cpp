// InputError (src/core/input_error.hpp): the message names file, line and field.

#include "src/core/input_error.hpp"

#include <catch2/catch.hpp>

TEST_CASE("input errors name file, line and field", "[core][input_error]") {
  const heddle::InputError e("cases/a.toml", 12, "warp.tension", "must be > 0");
  CHECK(std::string(e.what()) == "cases/a.toml:12: warp.tension: must be > 0");
  CHECK(e.line() == 12);
  CHECK(e.field() == "warp.tension");
  CHECK(std::string(heddle::InputError("", 0, "--load", "not a number").what()) == "<command line>: --load: not a number");
}
