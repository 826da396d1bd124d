// The checker's issues as lines a person reads in a tooltip or a list: the same reason once with
// a count ("blocked during insertion by battery (x14)"), a bounded number of lines with the rest
// counted, and the full message kept for a hover (issue 16, item 6). Pure logic.
#pragma once

#include "ui/state/document.h"

#include <string>
#include <vector>

namespace mw::ui {

// The short reasons of the issues naming `component`; issues it is only the other part of are
// prefixed with the part they belong to ("battery: blocked during insertion by motor").
std::vector<std::string> issueReasons(const Document& doc, const Analysis& analysis, int component);

struct TooltipOptions {
  size_t maxLines = 8; // then "... and N more"
};

// Each distinct line once, in first-seen order, with " (xN)" when it came N > 1 times; at most
// maxLines of them, then one "... and N more" line.
std::vector<std::string> tooltipLines(const std::vector<std::string>& lines,
                                      const TooltipOptions& options = {});

// One CHECK list entry: issues with the same part and reason folded together.
struct IssueGroup {
  std::string text;                  // "battery: blocked during insertion by motor (x3)"
  std::vector<std::string> messages; // the full messages of the folded issues (for the hover)
};
std::vector<IssueGroup> groupIssues(const Document& doc, const Analysis& analysis);

} // namespace mw::ui
