#include "io/gcode_macro.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <regex>

namespace mlslice {

namespace {

struct Value {
  bool is_text = false;
  double number = 0.0;
  std::string text;
};

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// PrusaSlicer matches with Perl's rules, where '.' matches a newline too (printer_notes
// holds several lines); std::regex's ECMAScript '.' does not: the subject's newlines become
// a control character that '.' matches.
std::string dot_all(std::string s) {
  std::replace(s.begin(), s.end(), '\n', '\x1f');
  return s;
}

std::string number_text(double v) {
  char buf[64];
  if (std::abs(v - std::round(v)) < 1e-12 && std::abs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string as_text(const Value& v) { return v.is_text ? v.text : number_text(v.number); }

// A list's elements: "a";"b" (strings) or a,b (numbers, booleans).
std::vector<std::string> elements(const std::string& raw) {
  std::vector<std::string> out;
  if (!raw.empty() && raw.front() == '"') {
    for (std::size_t i = 0; i < raw.size();) {
      const std::size_t open = raw.find('"', i);
      if (open == std::string::npos) break;
      std::string s;
      std::size_t j = open + 1;
      for (; j < raw.size() && raw[j] != '"'; ++j) s += raw[j] == '\\' && j + 1 < raw.size() ? raw[++j] : raw[j];
      out.push_back(s);
      i = j + 1;
    }
    return out;
  }
  std::size_t begin = 0;
  for (std::size_t comma; (comma = raw.find(',', begin)) != std::string::npos; begin = comma + 1)
    out.push_back(raw.substr(begin, comma - begin));
  out.push_back(raw.substr(begin));
  return out;
}

Value from_text(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (!s.empty() && end == s.c_str() + s.size()) return Value{false, v, {}};
  return Value{true, 0.0, s};
}

// A recursive-descent evaluator of one expression.
class Expression {
 public:
  Expression(const std::string& text, const MacroValues& values, const std::string& where)
      : s_(text), values_(values), where_(where) {}

  Value evaluate() {
    Value v = ternary();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(where_ + "'{" + s_ + "}': " + what);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(const std::string& token) {
    skip();
    if (s_.compare(i_, token.size(), token) != 0) return false;
    // A word operator must end there ("and", not "android").
    if (is_name_char(token.back()) && i_ + token.size() < s_.size() && is_name_char(s_[i_ + token.size()]))
      return false;
    i_ += token.size();
    return true;
  }
  static bool truth(const Value& v) { return v.is_text ? !v.text.empty() : v.number != 0.0; }
  static Value boolean(bool b) { return Value{false, b ? 1.0 : 0.0, {}}; }

  Value ternary() {
    Value c = logical_or();
    if (!eat("?")) return c;
    Value a = ternary();
    if (!eat(":")) fail("expected ':' of '? :'");
    Value b = ternary();
    return truth(c) ? a : b;
  }
  Value logical_or() {
    Value v = logical_and();
    while (eat("or") || eat("||")) {
      const Value r = logical_and();
      v = boolean(truth(v) || truth(r));
    }
    return v;
  }
  Value logical_and() {
    Value v = comparison();
    while (eat("and") || eat("&&")) {
      const Value r = comparison();
      v = boolean(truth(v) && truth(r));
    }
    return v;
  }
  Value comparison() {
    Value l = additive();
    for (const char* op : {"==", "!=", "<=", ">=", "=~", "!~", "<", ">"}) {
      if (!eat(op)) continue;
      const std::string o = op;
      if (o == "=~" || o == "!~") return boolean(std::regex_match(dot_all(as_text(l)), regex()) == (o == "=~"));
      const Value r = additive();
      const bool numbers = !l.is_text && !r.is_text;
      const int c = numbers ? (l.number < r.number ? -1 : l.number > r.number ? 1 : 0) : as_text(l).compare(as_text(r));
      return boolean(o == "==" ? c == 0 : o == "!=" ? c != 0 : o == "<" ? c < 0 : o == ">" ? c > 0 : o == "<=" ? c <= 0 : c >= 0);
    }
    return l;
  }
  std::regex regex() {
    skip();
    if (i_ >= s_.size() || s_[i_] != '/') fail("expected /regular expression/ after =~");
    const std::size_t end = s_.find('/', i_ + 1);
    if (end == std::string::npos) fail("unclosed /regular expression/");
    const std::string re = s_.substr(i_ + 1, end - i_ - 1);
    i_ = end + 1;
    try {
      return std::regex(re);
    } catch (const std::regex_error&) {
      fail("bad regular expression /" + re + "/");
    }
  }
  Value additive() {
    Value v = multiplicative();
    for (;;) {
      if (eat("+")) {
        const Value r = multiplicative();
        v = v.is_text || r.is_text ? Value{true, 0.0, as_text(v) + as_text(r)} : Value{false, v.number + r.number, {}};
      } else if (eat("-")) {
        v = Value{false, number(v) - number(multiplicative()), {}};
      } else {
        return v;
      }
    }
  }
  Value multiplicative() {
    Value v = unary();
    for (;;) {
      if (eat("*"))
        v = Value{false, number(v) * number(unary()), {}};
      else if (eat("/"))
        v = Value{false, number(v) / number(unary()), {}};
      else if (eat("%"))
        v = Value{false, std::fmod(number(v), number(unary())), {}};
      else
        return v;
    }
  }
  double number(const Value& v) {
    if (v.is_text) fail("'" + v.text + "' is not a number");
    return v.number;
  }
  Value unary() {
    if (eat("not") || eat("!")) return boolean(!truth(unary()));
    if (eat("-")) return Value{false, -number(unary()), {}};
    return primary();
  }
  Value primary() {
    skip();
    if (i_ >= s_.size()) fail("an operand is missing");
    if (eat("(")) {
      Value v = ternary();
      if (!eat(")")) fail("expected ')'");
      return v;
    }
    if (s_[i_] == '"') return string_literal();
    if (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.') {
      char* end = nullptr;
      const double v = std::strtod(s_.c_str() + i_, &end);
      i_ = static_cast<std::size_t>(end - s_.c_str());
      return Value{false, v, {}};
    }
    std::size_t n = i_;
    while (n < s_.size() && is_name_char(s_[n])) ++n;
    if (n == i_) fail("unexpected '" + s_.substr(i_, 1) + "'");
    const std::string name = s_.substr(i_, n - i_);
    i_ = n;
    if (eat("(")) return call(name);
    return variable(name);
  }
  Value string_literal() {
    std::string out;
    for (++i_; i_ < s_.size() && s_[i_] != '"'; ++i_) out += s_[i_] == '\\' && i_ + 1 < s_.size() ? s_[++i_] : s_[i_];
    if (i_ >= s_.size()) fail("unclosed string");
    ++i_;
    return Value{true, 0.0, out};
  }
  Value call(const std::string& f) {
    std::vector<Value> args;
    if (!eat(")")) {
      do args.push_back(ternary());
      while (eat(","));
      if (!eat(")")) fail("expected ')' after the arguments of " + f);
    }
    if (f != "min" && f != "max" && f != "int" && f != "abs" && f != "round") fail("unknown function " + f);
    auto arity = [&](std::size_t n) {
      if (args.size() != n) fail(f + " takes " + std::to_string(n) + " argument(s)");
    };
    if (f == "min" || f == "max") {
      arity(2);
      const double a = number(args[0]), b = number(args[1]);
      return Value{false, f == "min" ? std::min(a, b) : std::max(a, b), {}};
    }
    arity(1);
    const double x = number(args[0]);
    if (f == "int") return Value{false, std::trunc(x), {}};
    if (f == "abs") return Value{false, std::abs(x), {}};
    if (f == "round") return Value{false, std::round(x), {}};
    fail("unknown function " + f);
  }
  Value variable(const std::string& name) {
    const std::string* raw = nullptr;
    for (const auto& [k, v] : values_)
      if (k == name) {
        raw = &v;
        break;
      }
    if (!raw) fail("unknown key '" + name + "'");
    const std::vector<std::string> list = elements(*raw);
    std::size_t index = 0;
    const bool numbers = std::all_of(list.begin(), list.end(), [](const std::string& e) { return !from_text(e).is_text; });
    if (!eat("[")) {  // no index: a list of numbers gives its first (one extruder), text itself
      if (numbers || (!raw->empty() && raw->front() == '"')) return from_text(list.empty() ? std::string() : list[0]);
      return from_text(*raw);
    }
    {
      const double at = number(ternary());
      if (!eat("]")) fail("expected ']'");
      if (at < 0 || at != std::floor(at)) fail("index " + number_text(at) + " of " + name);
      index = static_cast<std::size_t>(at);
      if (index >= list.size()) {
        if (list.size() != 1) fail(name + " has " + std::to_string(list.size()) + " value(s), no [" + number_text(at) + "]");
        index = 0;  // a scalar serves every index
      }
    }
    return from_text(list.empty() ? std::string() : list[index]);
  }

  const std::string& s_;
  const MacroValues& values_;
  std::string where_;
  std::size_t i_ = 0;
};

// Whether the '/' at i opens a regular expression: it follows =~ or !~.
bool opens_regex(const std::string& t, std::size_t i) {
  std::size_t j = i;
  while (j > 0 && std::isspace(static_cast<unsigned char>(t[j - 1]))) --j;
  return j >= 2 && t[j - 1] == '~' && (t[j - 2] == '=' || t[j - 2] == '!');
}

// The end of the brace block opening at `open` (its '}'), past strings and /regexes/.
std::size_t block_end(const std::string& t, std::size_t open) {
  for (std::size_t i = open + 1; i < t.size(); ++i) {
    if (t[i] == '"' || (t[i] == '/' && opens_regex(t, i))) {
      const char q = t[i];
      const std::size_t e = t.find(q, i + 1);
      if (e == std::string::npos) return std::string::npos;
      i = e;
    } else if (t[i] == '}') {
      return i;
    }
  }
  return std::string::npos;
}

struct Branch {
  bool parent_active, taken, active;
};

}  // namespace

std::string expand_macros(const std::string& text, const MacroValues& values) {
  std::string out;
  std::vector<Branch> branches;
  auto active = [&] { return branches.empty() || branches.back().active; };
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const std::string where = "line " + std::to_string(line) + " of the G-code template: ";
    std::size_t name_end = i + 1;
    while (c == '[' && name_end < text.size() && is_name_char(text[name_end])) ++name_end;
    const bool legacy = c == '[' && name_end > i + 1 && name_end < text.size() && text[name_end] == ']';
    if (legacy) {  // [key], or PrusaSlicer's older [key_i]
      if (active()) {
        std::string name = text.substr(i + 1, name_end - i - 1);
        const std::size_t us = name.rfind('_');
        const bool found = std::any_of(values.begin(), values.end(), [&](const auto& kv) { return kv.first == name; });
        if (!found && us != std::string::npos && us + 1 < name.size() &&
            std::all_of(name.begin() + static_cast<long>(us) + 1, name.end(), [](char d) { return std::isdigit(static_cast<unsigned char>(d)); }))
          name = name.substr(0, us) + "[" + name.substr(us + 1) + "]";
        out += as_text(Expression(name, values, where).evaluate());
      }
      i = name_end + 1;
      continue;
    }
    if (c != '{') {
      line += c == '\n';
      if (active()) out += c;
      ++i;
      continue;
    }
    const std::size_t close = block_end(text, i);
    if (close == std::string::npos) throw std::invalid_argument(where + "unclosed '{'");
    std::string inner = text.substr(i + 1, close - i - 1);
    inner.erase(0, inner.find_first_not_of(" \t"));
    auto starts = [&](const char* w) {
      const std::size_t n = std::char_traits<char>::length(w);
      return inner.compare(0, n, w) == 0 && (inner.size() == n || !is_name_char(inner[n]));
    };
    auto condition = [&](std::size_t skip) { return Expression(inner.substr(skip), values, where).evaluate(); };
    auto truth = [](const Value& v) { return v.is_text ? !v.text.empty() : v.number != 0.0; };
    if (starts("if")) {
      const bool parent = active();
      const bool yes = parent && truth(condition(2));
      branches.push_back({parent, yes, yes});
    } else if (starts("elsif")) {
      if (branches.empty()) throw std::invalid_argument(where + "{elsif} without {if}");
      Branch& b = branches.back();
      b.active = b.parent_active && !b.taken && truth(condition(5));
      b.taken |= b.active;
    } else if (starts("else")) {
      if (branches.empty()) throw std::invalid_argument(where + "{else} without {if}");
      Branch& b = branches.back();
      b.active = b.parent_active && !b.taken;
      b.taken = true;
    } else if (starts("endif")) {
      if (branches.empty()) throw std::invalid_argument(where + "{endif} without {if}");
      branches.pop_back();
    } else if (active()) {
      out += as_text(Expression(inner, values, where).evaluate());
    }
    line += static_cast<int>(std::count(text.begin() + static_cast<long>(i), text.begin() + static_cast<long>(close), '\n'));
    i = close + 1;
  }
  if (!branches.empty()) throw std::invalid_argument("the G-code template: an {if} has no {endif}");
  return out;
}

}  // namespace mlslice
