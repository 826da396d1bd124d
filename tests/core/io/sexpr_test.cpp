// The S-expression reader of the KiCad import: structure, positions, and one located message per
// broken input (unbalanced parentheses, open strings, bad numbers, caps on size and depth).
#include "core/io/sexpr.h"

#include <catch2/catch.hpp>

#include <string>

using namespace mw;

TEST_CASE("sexpr reads lists, atoms and strings with their positions", "[sexpr]") {
  auto r = sexpr::parse("(kicad_pcb (version 20211014)\n  (layer \"Edge.Cuts\" \"a \\\"q\\\"\") ())");
  REQUIRE(r);
  const sexpr::Node& root = *r;
  CHECK(root.head() == "kicad_pcb");
  REQUIRE(root.size() == 4);
  const sexpr::Node* v = root.find("version");
  REQUIRE(v);
  CHECK(v->at(1)->text == "20211014");
  CHECK(v->line == 1);
  CHECK(v->column == 12);
  const sexpr::Node* l = root.find("layer");
  REQUIRE(l);
  CHECK(l->line == 2);
  CHECK(l->column == 3);
  CHECK(l->at(1)->kind == sexpr::Kind::String);
  CHECK(l->at(1)->text == "Edge.Cuts");
  CHECK(l->at(2)->text == "a \"q\"");
  CHECK(l->at(3) == nullptr); // past the end: no crash, no throw
  CHECK(root.items[3].isList());
  CHECK(root.items[3].head().empty());
  CHECK(root.findAll("layer").size() == 1);
  CHECK(root.find("nothing") == nullptr);
}

TEST_CASE("sexpr errors name line and column", "[sexpr]") {
  auto msg = [](const std::string& text) {
    auto r = sexpr::parse(text);
    REQUIRE_FALSE(r);
    return r.message();
  };
  CHECK(msg("(a\n (b c)\n (d") ==
        "line 3, column 2: unbalanced '(': this list is never closed (the file ends with "
        "2 lists open)");
  CHECK(msg("(a (b))\n)") == "line 2, column 1: unexpected ')' after the closing ')' of the file's list");
  CHECK(msg("(a))") == "line 1, column 4: unexpected ')' after the closing ')' of the file's list");
  CHECK(msg(")") == "line 1, column 1: unbalanced ')': no list is open here");
  CHECK(msg("(a \"open") ==
        "line 1, column 4: string never closed (no matching '\"' before the end of the file)");
  CHECK(msg("") == "line 1, column 1: the file holds no S-expression (it is empty)");
  CHECK(msg("  \n ") == "line 2, column 2: the file holds no S-expression (it is empty)");
  CHECK(msg("{\"json\": 1}") == "line 1, column 1: expected '(' to open the file's list, got '{'");
  CHECK(msg(std::string("(a b\x01)")) == "line 1, column 5: unexpected byte 0x01 in a bare word");
  CHECK(msg(std::string("(a \"x\0y\")", 9)) == "line 1, column 6: NUL byte inside a string");
}

TEST_CASE("sexpr refuses deep nesting, huge input and too many elements without recursing", "[sexpr]") {
  const std::string deep(200000, '(');
  auto r = sexpr::parse(deep);
  REQUIRE_FALSE(r);
  CHECK(r.message() == "line 1, column 101: lists nested deeper than 100 levels");

  sexpr::ParseOptions small;
  small.maxBytes = 10;
  auto big = sexpr::parse("(a b c d e f g)", small);
  REQUIRE_FALSE(big);
  CHECK(big.message().find("15 bytes") != std::string::npos);

  sexpr::ParseOptions few;
  few.maxNodes = 3;
  auto many = sexpr::parse("(a b c d)", few);
  REQUIRE_FALSE(many);
  CHECK(many.message() == "line 1, column 6: more than 3 elements; the file is refused");

  // At the depth limit itself the reader still works.
  std::string ok = std::string(100, '(') + std::string(100, ')');
  CHECK(sexpr::parse(ok));
}

TEST_CASE("sexpr numbers are checked and located", "[sexpr]") {
  auto r = sexpr::parse("(at 1.5 -2e1 abc 1.2.3 nan inf 1e400 +3 (x))");
  REQUIRE(r);
  const sexpr::Node& at = *r;
  double v = 0;
  CHECK(sexpr::readNumber(at.at(1), at, "x", v));
  CHECK(v == 1.5);
  CHECK(sexpr::readNumber(at.at(2), at, "y", v));
  CHECK(v == -20);
  CHECK(sexpr::readNumber(at.at(8), at, "plus", v));
  CHECK(v == 3);
  Status s = sexpr::readNumber(at.at(3), at, "angle", v);
  CHECK(s.message() == "line 1, column 14: angle: expected a number, got 'abc'");
  CHECK(sexpr::readNumber(at.at(4), at, "x", v).message() ==
        "line 1, column 18: x: expected a number, got '1.2.3'");
  CHECK(sexpr::readNumber(at.at(5), at, "x", v).message().find("got 'nan'") != std::string::npos);
  CHECK(sexpr::readNumber(at.at(6), at, "x", v).message().find("'inf'") != std::string::npos);
  CHECK(sexpr::readNumber(at.at(7), at, "x", v).message().find("1e400") != std::string::npos);
  CHECK(sexpr::readNumber(at.at(9), at, "x", v).message() ==
        "line 1, column 41: x: expected a number, got a list");
  CHECK(sexpr::readNumber(at.at(10), at, "z", v).message() ==
        "line 1, column 1: (at ...): z: missing (the list ends early)");
}
