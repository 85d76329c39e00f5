#pragma once
// S-expressions with source positions: the concrete syntax of PDDL. Atoms
// are lower-cased (PDDL names are case-insensitive); ';' starts a comment.
#include <string>
#include <vector>

namespace grab_tamp::planning {

struct SourcePos {
  int line = 1;
  int column = 1;
};

struct SExpr {
  bool is_list = false;
  std::string atom;  // lower-cased; empty for lists
  std::vector<SExpr> items;
  SourcePos pos;

  bool isAtom(const char* text) const { return !is_list && atom == text; }
  // The head atom of a list, or "" when there is none.
  const std::string& head() const;
};

// Reads every top-level expression of `text`. Throws core::InputError
// ("source:line:column: problem") on unbalanced parentheses.
std::vector<SExpr> readSExprs(const std::string& text, const std::string& source);

std::string toString(const SExpr& expression);

}  // namespace grab_tamp::planning
