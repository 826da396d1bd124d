// A small S-expression reader for KiCad files (.kicad_pcb): lists, bare atoms and quoted strings,
// each node with the line and column where it starts.
// Why our own: KiCad is not a dependency, and a maker's file may be broken or hostile: every
// error names line and column, the input size and the nesting depth are capped (the reader keeps
// its own stack, so deep nesting cannot overflow the C++ one), and every child access is checked.
#pragma once

#include "core/base/result.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace mw::sexpr {

enum class Kind { List, Atom, String };

struct Node {
  Kind kind = Kind::List;
  std::string text;        // an atom's or string's text (escapes resolved); empty for a list
  std::vector<Node> items; // a list's children
  int line = 1, column = 1;

  bool isList() const { return kind == Kind::List; }
  // Atoms and strings both carry a value: KiCad 5 writes layer names bare, KiCad 6 quotes them.
  bool isValue() const { return kind != Kind::List; }
  size_t size() const { return items.size(); }
  // The i-th child, or nullptr when there is none (never out of range).
  const Node* at(size_t i) const { return i < items.size() ? &items[i] : nullptr; }
  // The leading atom of a list ("footprint" in (footprint ...)); empty otherwise.
  std::string_view head() const;
  // The first child list whose head is `name`, or nullptr.
  const Node* find(std::string_view name) const;
  // Every child list whose head is `name`.
  std::vector<const Node*> findAll(std::string_view name) const;
  // "line 12, column 5"
  std::string where() const;
};

struct ParseOptions {
  size_t maxBytes = 64u * 1024 * 1024; // the largest KiCad demo is 7 MB; larger input is refused
  size_t maxDepth = 100;               // KiCad nests about 8 deep; deeper is refused (bounded stack)
  size_t maxNodes = 10u * 1000 * 1000; // atoms + lists (the 7 MB demo has 1 M); bounds the memory a
                                       // crafted file can take (under 1 GB)
};

// Parses exactly one top-level list. Messages read "line 3, column 7: unbalanced '(' ...".
Result<Node> parse(std::string_view text, const ParseOptions& opt = {});

// The number in a value node; `what` names it in the message ("line 4, column 9: at: expected a
// number, got 'abc'"). Refuses NaN, infinities and values beyond 1e9 (no board is a kilometre).
Status readNumber(const Node* node, const Node& parent, const char* what, double& out);

} // namespace mw::sexpr
