#include "ui/state/issue_text.h"

#include "ui/state/editing.h"

#include <algorithm>
#include <map>

namespace mw::ui {

std::vector<std::string> issueReasons(const Document& doc, const Analysis& a, int component) {
  std::vector<std::string> out;
  for (const Infeasibility* i : a.issuesOf(component)) {
    std::string text = i->reason.empty() ? i->message : i->reason;
    if (i->component != component && i->component >= 0)
      text = componentLabel(doc, i->component) + ": " + text;
    out.push_back(std::move(text));
  }
  return out;
}

std::vector<std::string> tooltipLines(const std::vector<std::string>& lines, const TooltipOptions& o) {
  std::vector<std::string> order;
  std::map<std::string, int> count;
  for (const auto& l : lines)
    if (count[l]++ == 0) order.push_back(l);
  std::vector<std::string> out;
  for (const auto& l : order) {
    if (out.size() >= o.maxLines) {
      out.push_back("... and " + std::to_string(order.size() - o.maxLines) + " more");
      break;
    }
    const int n = count[l];
    out.push_back(n > 1 ? l + " (x" + std::to_string(n) + ")" : l);
  }
  return out;
}

std::vector<IssueGroup> groupIssues(const Document& doc, const Analysis& a) {
  std::vector<IssueGroup> out;
  std::map<std::string, size_t> index;
  std::vector<int> counts;
  for (const Infeasibility& i : a.report.issues) {
    const std::string key = (i.component >= 0 ? componentLabel(doc, i.component) : std::string("design")) +
                            ": " + (i.reason.empty() ? i.message : i.reason);
    auto it = index.find(key);
    if (it == index.end()) {
      index[key] = out.size();
      out.push_back(IssueGroup{key, {i.message}});
      counts.push_back(1);
    } else {
      out[it->second].messages.push_back(i.message);
      ++counts[it->second];
    }
  }
  for (size_t k = 0; k < out.size(); ++k)
    if (counts[k] > 1) out[k].text += " (x" + std::to_string(counts[k]) + ")";
  return out;
}

} // namespace mw::ui
