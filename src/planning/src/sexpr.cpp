#include "grab_tamp/planning/sexpr.h"

#include <cctype>

#include "grab_tamp/core/input_error.h"

namespace grab_tamp::planning {
namespace {

// Deeper than any real domain or problem; the reader recurses once per level.
constexpr int kMaxNesting = 1000;

std::string hexByte(char c) {
  static const char kDigits[] = "0123456789ABCDEF";
  const auto byte = static_cast<unsigned char>(c);
  return std::string("0x") + kDigits[byte >> 4] + kDigits[byte & 0xF];
}

std::string where(const std::string& source, SourcePos pos) {
  return source + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column);
}

class Reader {
 public:
  Reader(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  std::vector<SExpr> readAll() {
    std::vector<SExpr> expressions;
    while (skipBlank()) {
      if (peek() == ')') fail(pos_, "unexpected ')'");
      expressions.push_back(readOne());
    }
    return expressions;
  }

 private:
  SExpr readOne() {
    SExpr expression;
    expression.pos = pos_;
    if (peek() != '(') {
      expression.atom = readAtom();
      return expression;
    }
    expression.is_list = true;
    if (++depth_ > kMaxNesting) fail(expression.pos, "lists nested more than " + std::to_string(kMaxNesting) + " deep");
    advance();
    while (true) {
      if (!skipBlank()) fail(expression.pos, "'(' is never closed");
      if (peek() == ')') {
        advance();
        --depth_;
        return expression;
      }
      expression.items.push_back(readOne());
    }
  }

  // A '?' starts a variable, also straight after a name: "(aircraft?a)".
  std::string readAtom() {
    std::string atom;
    while (index_ < text_.size()) {
      const char c = peek();
      if (std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == ';' || (c == '?' && !atom.empty())) break;
      if (std::iscntrl(static_cast<unsigned char>(c))) fail(pos_, "control character " + hexByte(c) + " in a name: not PDDL text");
      atom += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      advance();
    }
    return atom;
  }

  // Skips white space and comments; false at the end of the text.
  bool skipBlank() {
    while (index_ < text_.size()) {
      const char c = peek();
      if (c == ';') {
        while (index_ < text_.size() && peek() != '\n') advance();
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        advance();
      } else {
        return true;
      }
    }
    return false;
  }

  char peek() const { return text_[index_]; }
  void advance() {
    if (text_[index_] == '\n') {
      ++pos_.line;
      pos_.column = 1;
    } else {
      ++pos_.column;
    }
    ++index_;
  }
  [[noreturn]] void fail(SourcePos pos, const std::string& problem) const {
    throw core::InputError({where(source_, pos) + ": " + problem});
  }

  const std::string& text_;
  const std::string& source_;
  size_t index_ = 0;
  int depth_ = 0;
  SourcePos pos_;
};

}  // namespace

const std::string& SExpr::head() const {
  static const std::string kNone;
  return is_list && !items.empty() && !items.front().is_list ? items.front().atom : kNone;
}

std::vector<SExpr> readSExprs(const std::string& text, const std::string& source) {
  return Reader(text, source).readAll();
}

std::string toString(const SExpr& expression) {
  if (!expression.is_list) return expression.atom;
  std::string text = "(";
  for (size_t i = 0; i < expression.items.size(); ++i) {
    if (i) text += ' ';
    text += toString(expression.items[i]);
  }
  return text + ")";
}

}  // namespace grab_tamp::planning
