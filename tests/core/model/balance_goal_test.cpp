// The balance goal and the mass_g extension key: the weighted distance, reading, the bad values
// (each named in the message), and the round trip through deviceToJson.
#include "core/model/balance_goal.h"

#include "../model_fixtures.h"

using namespace mw;
using namespace mw::test;

namespace {

std::string withBalance(const std::string& balance) {
  std::string s = kSmallBox;
  const size_t end = s.rfind('}');
  return s.substr(0, end) + ", \"balance\": " + balance + "}";
}

std::string withMass(const std::string& mass) {
  std::string s = kSmallBox;
  const std::string key = "{\"id\": \"cell\",";
  const size_t at = s.find(key);
  REQUIRE(at != std::string::npos);
  return s.substr(0, at + key.size()) + " \"mass_g\": " + mass + "," + s.substr(at + key.size());
}

void expectError(const std::string& text, const std::string& mention) {
  Status s = deviceError(text);
  INFO(text);
  REQUIRE(!s.isOk());
  REQUIRE(s.kind() == ErrorKind::BadInput);
  REQUIRE_THAT(s.message(), Catch::Contains(mention));
}

} // namespace

TEST_CASE("the weighted distance to the goal", "[balance]") {
  BalanceGoal g;
  g.target = Vec3(1, 2, 3);
  REQUIRE(g.distance(Vec3(1, 2, 3)) == 0);
  REQUIRE(g.distance(Vec3(4, 6, 3)) == Approx(5));
  g.axes = Vec3(0, 1, 4);
  REQUIRE(g.distance(Vec3(100, 5, 4)) == Approx(std::sqrt(9 + 4)));
}

TEST_CASE("a device reads its masses and balance goal, and writes them back", "[balance]") {
  Device plain = deviceFromJson(kSmallBox);
  REQUIRE(!plain.balance);
  REQUIRE(!plain.components[1].massGrams);

  Device d =
      deviceFromJson(withMass("12.5").substr(0, withMass("12.5").rfind('}')) +
                     ", \"balance\": {\"target\": [50, 40, 0], \"axes\": [1, 0.5, 2], \"weight\": 0.25}}");
  REQUIRE(d.components[1].massGrams == 12.5);
  REQUIRE(d.balance);
  REQUIRE(d.balance->target == Vec3(50, 40, 0));
  REQUIRE(d.balance->axes == Vec3(1, 0.5, 2));
  REQUIRE(d.balance->weight == 0.25);

  Device defaults = deviceFromJson(withBalance(R"({"target": [1, 2, 3]})"));
  REQUIRE(defaults.balance->axes == Vec3(1, 1, 1));
  REQUIRE(defaults.balance->weight == 1.0);

  auto again = parseDevice(deviceToJson(d));
  REQUIRE(again.isOk());
  REQUIRE(again->components[1].massGrams == 12.5);
  REQUIRE(!again->components[0].massGrams);
  REQUIRE(again->balance);
  REQUIRE(again->balance->target == d.balance->target);
  REQUIRE(again->balance->axes == d.balance->axes);
  REQUIRE(again->balance->weight == d.balance->weight);
}

TEST_CASE("bad masses and balance goals are bad input naming the field", "[balance]") {
  expectError(withMass("0"), "components[1] 'cell': mass_g: must be a positive number of grams");
  expectError(withMass("-3"), "mass_g: must be a positive");
  expectError(withMass("\"heavy\""), "'cell': mass_g: expected a number");
  expectError(withMass("1e999"), "mass_g: must be a finite number");
  expectError(withBalance("[0, 0, 0]"), "balance: expected an object");
  expectError(withBalance("{}"), "balance: missing required key 'target'");
  expectError(withBalance(R"({"target": [0, 0]})"), "balance.target: expected 3 numbers");
  expectError(withBalance(R"({"target": [0, "low", 0]})"), "balance.target[1]: expected a number");
  expectError(withBalance(R"({"target": [0, 0, 0], "axes": [1, -1, 1]})"),
              "balance.axes: weights must not be negative");
  expectError(withBalance(R"({"target": [0, 0, 0], "axes": [0, 0, 0]})"),
              "balance.axes: at least one weight");
  expectError(withBalance(R"({"target": [0, 0, 0], "weight": 0})"), "balance.weight: must be positive");
  expectError(withBalance(R"({"target": [0, 0, 0], "weight": true})"), "balance.weight: expected a number");
}
