// ir::Box: value semantics, including assignment to a moved-from box.
#include <catch2/catch.hpp>

#include <string>
#include <utility>

#include "setplay/ir/box.hpp"

using setplay::ir::Box;

TEST_CASE("a moved-from Box can be assigned again", "[ir][box]") {
  Box<std::string> a(std::string("first"));
  Box<std::string> b(std::move(a));
  Box<std::string> c(std::string("second"));
  a = c;  // a holds nothing after the move: it gets a new cell
  CHECK(*a == "second");
  CHECK(*b == "first");
  *c = "changed";
  CHECK(*a == "second");  // a copy, not a shared cell
}

TEST_CASE("Box copy assignment copies the value", "[ir][box]") {
  Box<std::string> a(std::string("x"));
  Box<std::string> b(std::string("y"));
  a = b;
  CHECK(*a == "y");
  const Box<std::string>& same = a;
  a = same;
  CHECK(*a == "y");
}
