#include "core/io/sexpr.h"

#include <charconv>
#include <cmath>

namespace mw::sexpr {

std::string_view Node::head() const {
  if (kind != Kind::List || items.empty() || items[0].kind != Kind::Atom) return {};
  return items[0].text;
}

const Node* Node::find(std::string_view name) const {
  for (const auto& c : items)
    if (c.head() == name) return &c;
  return nullptr;
}

std::vector<const Node*> Node::findAll(std::string_view name) const {
  std::vector<const Node*> out;
  for (const auto& c : items)
    if (c.head() == name) out.push_back(&c);
  return out;
}

std::string Node::where() const {
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

namespace {

std::string place(int line, int column) {
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// A byte as the message shows it: printable as itself, anything else as hex.
std::string shown(char c) {
  const unsigned char u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
  static const char* kHex = "0123456789abcdef";
  return std::string("byte 0x") + kHex[u >> 4] + kHex[u & 15];
}

bool isDelimiter(char c) {
  return c == '(' || c == ')' || c == '"' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' ||
         c == '\v';
}

} // namespace

Result<Node> parse(std::string_view s, const ParseOptions& opt) {
  if (s.size() > opt.maxBytes)
    return Status::badInput("the file has " + std::to_string(s.size()) + " bytes; files over " +
                            std::to_string(opt.maxBytes / (1024 * 1024)) + " MB are refused");
  // The open lists, outermost first; a list is moved into its parent when it closes.
  std::vector<Node> stack;
  Node root;
  bool haveRoot = false;
  size_t nodes = 0;
  int line = 1, col = 1;
  size_t i = 0;
  auto advance = [&](size_t n) {
    for (size_t k = 0; k < n && i < s.size(); ++k, ++i) {
      if (s[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
  };
  auto fail = [&](int l, int c, const std::string& what) {
    return Status::badInput(place(l, c) + ": " + what);
  };

  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
      advance(1);
      continue;
    }
    if (haveRoot)
      return fail(line, col, "unexpected " + shown(c) + " after the closing ')' of the file's list");
    if (++nodes > opt.maxNodes)
      return fail(line, col, "more than " + std::to_string(opt.maxNodes) + " elements; the file is refused");
    if (c == '(') {
      if (stack.size() >= opt.maxDepth)
        return fail(line, col, "lists nested deeper than " + std::to_string(opt.maxDepth) + " levels");
      Node n;
      n.kind = Kind::List;
      n.line = line;
      n.column = col;
      stack.push_back(std::move(n));
      advance(1);
      continue;
    }
    if (c == ')') {
      if (stack.empty()) return fail(line, col, "unbalanced ')': no list is open here");
      Node done = std::move(stack.back());
      stack.pop_back();
      advance(1);
      if (stack.empty()) {
        root = std::move(done);
        haveRoot = true;
      } else {
        stack.back().items.push_back(std::move(done));
      }
      continue;
    }
    if (stack.empty()) return fail(line, col, "expected '(' to open the file's list, got " + shown(c));
    Node v;
    v.line = line;
    v.column = col;
    if (c == '"') {
      v.kind = Kind::String;
      advance(1);
      bool closed = false;
      while (i < s.size()) {
        const char d = s[i];
        if (d == '"') {
          advance(1);
          closed = true;
          break;
        }
        if (d == '\\') {
          if (i + 1 >= s.size()) break;
          const char e = s[i + 1];
          v.text += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;
          advance(2);
          continue;
        }
        if (d == 0) return fail(line, col, "NUL byte inside a string");
        v.text += d;
        advance(1);
      }
      if (!closed)
        return fail(v.line, v.column, "string never closed (no matching '\"' before the end of the file)");
    } else {
      v.kind = Kind::Atom;
      const size_t start = i;
      while (i < s.size() && !isDelimiter(s[i])) {
        if (s[i] == 0 || static_cast<unsigned char>(s[i]) < 0x20)
          return fail(line, col, "unexpected " + shown(s[i]) + " in a bare word");
        advance(1);
      }
      v.text.assign(s.substr(start, i - start));
    }
    stack.back().items.push_back(std::move(v));
  }
  if (!stack.empty()) {
    const Node& open = stack.back();
    return fail(open.line, open.column,
                "unbalanced '(': this list is never closed (the file ends with " +
                    std::to_string(stack.size()) + " list" + (stack.size() == 1 ? "" : "s") + " open)");
  }
  if (!haveRoot) return Status::badInput(place(line, col) + ": the file holds no S-expression (it is empty)");
  return root;
}

Status readNumber(const Node* node, const Node& parent, const char* what, double& out) {
  if (!node)
    return Status::badInput(parent.where() + ": (" + std::string(parent.head()) + " ...): " + what +
                            ": missing (the list ends early)");
  if (!node->isValue())
    return Status::badInput(node->where() + ": " + what + ": expected a number, got a list");
  const std::string& t = node->text;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (b != e && *b == '+') ++b; // KiCad never writes it, other tools might
  double v = 0;
  auto r = std::from_chars(b, e, v);
  if (t.empty() || r.ec != std::errc() || r.ptr != e)
    return Status::badInput(node->where() + ": " + what + ": expected a number, got '" + t + "'");
  if (!std::isfinite(v))
    return Status::badInput(node->where() + ": " + what + ": expected a finite number, got '" + t + "'");
  if (std::abs(v) > 1e9)
    return Status::badInput(node->where() + ": " + what + ": " + t +
                            " is not a plausible value (beyond 1e9)");
  out = v;
  return Status::ok();
}

} // namespace mw::sexpr
