// Tooltips and the CHECK list fold repeated reasons (issue 16, item 6).
#include "tests/ui/ui_fixtures.h"

#include "ui/state/editing.h"
#include "ui/state/issue_text.h"

#include <set>

using namespace mw;
using namespace mw::ui;

TEST_CASE("the same reason 14 times is one tooltip line with a count; long lists are cut") {
  std::vector<std::string> lines(14, "screw 1 hits its own part by 0.720 mm");
  lines.push_back("blocked during insertion by battery");
  const auto out = tooltipLines(lines);
  REQUIRE(out.size() == 2);
  CHECK(out[0] == "screw 1 hits its own part by 0.720 mm (x14)");
  CHECK(out[1] == "blocked during insertion by battery");
  std::vector<std::string> many;
  for (int i = 0; i < 40; ++i) many.push_back("reason " + std::to_string(i));
  const auto cut = tooltipLines(many, TooltipOptions{8});
  REQUIRE(cut.size() == 9);
  CHECK(cut.back() == "... and 32 more");
}

TEST_CASE("a red part's tooltip and the CHECK list show each reason once") {
  auto s = test::openExample();
  const Device& dev = *s->document->device;
  const int a = dev.indexOf("part07"), b = dev.indexOf("part05");
  setPosition(*s, a, s->document->state.components[size_t(b)].position); // deep inside part05
  REQUIRE_FALSE(s->analysis.valid);
  const auto raw = issueReasons(*s->document, s->analysis, a);
  const auto lines = tooltipLines(raw);
  REQUIRE_FALSE(lines.empty());
  std::set<std::string> distinct(raw.begin(), raw.end());
  CHECK(lines.size() == std::min<size_t>(distinct.size(), 8) + (distinct.size() > 8 ? 1 : 0));
  CHECK(lines.size() <= 9);
  size_t folded = 0;
  const auto groups = groupIssues(*s->document, s->analysis);
  for (const auto& g : groups) {
    CHECK_FALSE(g.messages.empty());
    folded += g.messages.size();
  }
  CHECK(folded == s->analysis.report.issues.size()); // every issue is in one group, full text kept
  std::set<std::string> texts;
  for (const auto& g : groups) CHECK(texts.insert(g.text).second);
}
