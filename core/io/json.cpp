#include "core/io/json.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace mw::json {

const char* typeName(Type t) {
  switch (t) {
  case Type::Null:
    return "null";
  case Type::Bool:
    return "a boolean";
  case Type::Number:
    return "a number";
  case Type::String:
    return "a string";
  case Type::Array:
    return "an array";
  case Type::Object:
    return "an object";
  }
  return "?";
}

const Value* Value::find(std::string_view key) const {
  if (type_ != Type::Object) return nullptr;
  for (const auto& m : obj_)
    if (m.first == key) return &m.second;
  return nullptr;
}

Value& Value::push(Value v) {
  MW_ASSERT(type_ == Type::Array, "push on a non-array");
  arr_.push_back(std::move(v));
  return arr_.back();
}

Value& Value::set(std::string key, Value v) {
  MW_ASSERT(type_ == Type::Object, "set on a non-object");
  for (auto& m : obj_)
    if (m.first == key) {
      m.second = std::move(v);
      return m.second;
    }
  obj_.emplace_back(std::move(key), std::move(v));
  return obj_.back().second;
}

namespace {

class Parser {
public:
  Parser(std::string_view s, const ParseOptions& o) : s_(s), opt_(o) {}

  Result<Value> run() {
    skipWs();
    Value v;
    if (!parseValue(v, 0)) return fail();
    skipWs();
    if (pos_ != s_.size()) {
      error("unexpected text after the JSON value");
      return fail();
    }
    return v;
  }

private:
  std::string_view s_;
  const ParseOptions& opt_;
  size_t pos_ = 0;
  std::string err_;

  Status fail() const { return Status::badInput(err_); }

  void error(const std::string& what) {
    if (!err_.empty()) return;
    size_t line = 1, col = 1;
    for (size_t i = 0; i < pos_ && i < s_.size(); ++i) {
      if (s_[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    err_ = "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + what;
  }

  void skipWs() {
    while (pos_ < s_.size()) {
      char c = s_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
        ++pos_;
      else
        break;
    }
  }

  bool literal(const char* word) {
    size_t n = std::strlen(word);
    if (s_.compare(pos_, n, word) == 0) {
      pos_ += n;
      return true;
    }
    return false;
  }

  bool parseValue(Value& out, size_t depth) {
    if (depth > opt_.maxDepth) {
      error("nesting deeper than " + std::to_string(opt_.maxDepth) + " levels");
      return false;
    }
    if (pos_ >= s_.size()) {
      error("unexpected end of input");
      return false;
    }
    char c = s_[pos_];
    switch (c) {
    case '{':
      return parseObject(out, depth);
    case '[':
      return parseArray(out, depth);
    case '"': {
      std::string str;
      if (!parseString(str)) return false;
      out = Value(std::move(str));
      return true;
    }
    case 't':
      if (literal("true")) {
        out = Value(true);
        return true;
      }
      break;
    case 'f':
      if (literal("false")) {
        out = Value(false);
        return true;
      }
      break;
    case 'n':
      if (literal("null")) {
        out = Value(nullptr);
        return true;
      }
      break;
    case 'N':
      if (opt_.allowNonFinite && literal("NaN")) {
        out = Value(std::nan(""));
        return true;
      }
      break;
    case 'I':
      if (opt_.allowNonFinite && literal("Infinity")) {
        out = Value(kInfValue());
        return true;
      }
      break;
    default:
      if (c == '-' || (c >= '0' && c <= '9')) return parseNumber(out);
    }
    error(std::string("unexpected character '") + printable(c) + "'");
    return false;
  }

  static double kInfValue() { return std::numeric_limits<double>::infinity(); }

  static std::string printable(char c) {
    if (c >= 32 && c < 127) return std::string(1, c);
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", unsigned(static_cast<unsigned char>(c)));
    return buf;
  }

  bool parseNumber(Value& out) {
    size_t start = pos_;
    if (s_[pos_] == '-') {
      ++pos_;
      if (opt_.allowNonFinite && literal("Infinity")) {
        out = Value(-kInfValue());
        return true;
      }
    }
    auto digits = [&] {
      size_t b = pos_;
      while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
      return pos_ - b;
    };
    if (pos_ < s_.size() && s_[pos_] == '0') {
      ++pos_;
    } else if (digits() == 0) {
      error("a number needs digits");
      return false;
    }
    if (pos_ < s_.size() && s_[pos_] == '.') {
      ++pos_;
      if (digits() == 0) {
        error("a number needs digits after '.'");
        return false;
      }
    }
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      if (digits() == 0) {
        error("a number needs digits in its exponent");
        return false;
      }
    }
    double d = 0.0;
    auto res = std::from_chars(s_.data() + start, s_.data() + pos_, d);
    if (res.ec == std::errc::result_out_of_range) {
      // Overflow reads as +-Infinity (the field check then names it); underflow as 0.
      bool neg = s_[start] == '-';
      bool bigExp = false;
      for (size_t i = start; i < pos_; ++i)
        if (s_[i] == 'e' || s_[i] == 'E') bigExp = s_[i + 1] != '-';
      d = bigExp ? (neg ? -kInfValue() : kInfValue()) : 0.0;
    } else if (res.ec != std::errc()) {
      error("a number could not be read");
      return false;
    }
    out = Value(d);
    return true;
  }

  static void appendUtf8(std::string& s, uint32_t cp) {
    if (cp < 0x80) {
      s += char(cp);
    } else if (cp < 0x800) {
      s += char(0xC0 | (cp >> 6));
      s += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      s += char(0xE0 | (cp >> 12));
      s += char(0x80 | ((cp >> 6) & 0x3F));
      s += char(0x80 | (cp & 0x3F));
    } else {
      s += char(0xF0 | (cp >> 18));
      s += char(0x80 | ((cp >> 12) & 0x3F));
      s += char(0x80 | ((cp >> 6) & 0x3F));
      s += char(0x80 | (cp & 0x3F));
    }
  }

  bool hex4(uint32_t& v) {
    if (pos_ + 4 > s_.size()) {
      error("truncated \\u escape");
      return false;
    }
    v = 0;
    for (int i = 0; i < 4; ++i) {
      char c = s_[pos_++];
      v <<= 4;
      if (c >= '0' && c <= '9')
        v |= uint32_t(c - '0');
      else if (c >= 'a' && c <= 'f')
        v |= uint32_t(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        v |= uint32_t(c - 'A' + 10);
      else {
        error("bad hex digit in \\u escape");
        return false;
      }
    }
    return true;
  }

  bool parseString(std::string& out) {
    ++pos_; // opening quote
    while (true) {
      if (pos_ >= s_.size()) {
        error("unterminated string");
        return false;
      }
      char c = s_[pos_++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) {
        --pos_;
        error("control character inside a string");
        return false;
      }
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= s_.size()) {
        error("unterminated escape");
        return false;
      }
      char e = s_[pos_++];
      switch (e) {
      case '"':
        out += '"';
        break;
      case '\\':
        out += '\\';
        break;
      case '/':
        out += '/';
        break;
      case 'b':
        out += '\b';
        break;
      case 'f':
        out += '\f';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      case 't':
        out += '\t';
        break;
      case 'u': {
        uint32_t cp;
        if (!hex4(cp)) return false;
        if (cp >= 0xD800 && cp < 0xDC00) {
          uint32_t lo;
          if (pos_ + 2 <= s_.size() && s_[pos_] == '\\' && s_[pos_ + 1] == 'u') {
            pos_ += 2;
            if (!hex4(lo)) return false;
            if (lo >= 0xDC00 && lo < 0xE000) {
              cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            } else {
              cp = 0xFFFD;
            }
          } else {
            cp = 0xFFFD;
          }
        } else if (cp >= 0xDC00 && cp < 0xE000) {
          cp = 0xFFFD;
        }
        appendUtf8(out, cp);
        break;
      }
      default:
        --pos_;
        error(std::string("unknown escape '\\") + printable(e) + "'");
        return false;
      }
    }
  }

  bool parseArray(Value& out, size_t depth) {
    ++pos_;
    out = Value::array();
    skipWs();
    if (pos_ < s_.size() && s_[pos_] == ']') {
      ++pos_;
      return true;
    }
    while (true) {
      skipWs();
      Value item;
      if (!parseValue(item, depth + 1)) return false;
      out.push(std::move(item));
      skipWs();
      if (pos_ >= s_.size()) {
        error("unterminated array");
        return false;
      }
      char c = s_[pos_++];
      if (c == ']') return true;
      if (c != ',') {
        --pos_;
        error("expected ',' or ']' in an array");
        return false;
      }
    }
  }

  bool parseObject(Value& out, size_t depth) {
    ++pos_;
    out = Value::object();
    skipWs();
    if (pos_ < s_.size() && s_[pos_] == '}') {
      ++pos_;
      return true;
    }
    while (true) {
      skipWs();
      if (pos_ >= s_.size() || s_[pos_] != '"') {
        error("expected a quoted key in an object");
        return false;
      }
      std::string key;
      if (!parseString(key)) return false;
      skipWs();
      if (pos_ >= s_.size() || s_[pos_] != ':') {
        error("expected ':' after key \"" + key + "\"");
        return false;
      }
      ++pos_;
      skipWs();
      Value v;
      if (!parseValue(v, depth + 1)) return false;
      if (out.find(key)) {
        error("duplicate key \"" + key + "\"");
        return false;
      }
      out.set(std::move(key), std::move(v));
      skipWs();
      if (pos_ >= s_.size()) {
        error("unterminated object");
        return false;
      }
      char c = s_[pos_++];
      if (c == '}') return true;
      if (c != ',') {
        --pos_;
        error("expected ',' or '}' in an object");
        return false;
      }
    }
  }
};

void writeString(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
    case '"':
      out += "\\\"";
      break;
    case '\\':
      out += "\\\\";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\r':
      out += "\\r";
      break;
    case '\t':
      out += "\\t";
      break;
    default:
      if (static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(c));
        out += buf;
      } else {
        out += c;
      }
    }
  }
  out += '"';
}

// Depth of nested number arrays (a vector is 1, a matrix 2); -1 if it holds anything else.
int numericDepth(const Value& v) {
  if (v.isNumber()) return 0;
  if (!v.isArray() || v.size() == 0) return v.isArray() ? 1 : -1;
  int d = -2;
  for (const auto& x : v.items()) {
    int dx = numericDepth(x);
    if (dx < 0) return -1;
    d = std::max(d, dx);
  }
  return d + 1;
}

void writeValue(std::string& out, const Value& v, const WriteOptions& opt, int level) {
  auto newline = [&](int lvl) {
    if (opt.indent <= 0) return;
    out += '\n';
    out.append(size_t(lvl * opt.indent), ' ');
  };
  switch (v.type()) {
  case Type::Null:
    out += "null";
    break;
  case Type::Bool:
    out += v.asBool() ? "true" : "false";
    break;
  case Type::Number:
    out += formatNumber(v.asNumber());
    break;
  case Type::String:
    writeString(out, v.asString());
    break;
  case Type::Array: {
    if (v.size() == 0) {
      out += "[]";
      break;
    }
    int nd = numericDepth(v);
    bool flat = opt.indent <= 0 || (nd >= 1 && nd <= opt.inlineDepth);
    out += '[';
    bool first = true;
    for (const auto& x : v.items()) {
      if (!first) out += flat ? ", " : ",";
      first = false;
      if (!flat) newline(level + 1);
      WriteOptions inner = opt;
      if (flat) inner.indent = 0;
      writeValue(out, x, inner, level + 1);
    }
    if (!flat) newline(level);
    out += ']';
    break;
  }
  case Type::Object: {
    if (v.size() == 0) {
      out += "{}";
      break;
    }
    out += '{';
    bool first = true;
    for (const auto& m : v.members()) {
      if (!first) out += opt.indent > 0 ? "," : ", ";
      first = false;
      newline(level + 1);
      writeString(out, m.first);
      out += ": ";
      writeValue(out, m.second, opt, level + 1);
    }
    newline(level);
    out += '}';
    break;
  }
  }
}

} // namespace

Result<Value> parse(std::string_view text, const ParseOptions& opt) {
  if (text.size() > opt.maxBytes)
    return Status::badInput("file is " + std::to_string(text.size() / (1024 * 1024)) +
                            " MB; the limit for a JSON document is " +
                            std::to_string(opt.maxBytes / (1024 * 1024)) + " MB");
  // A UTF-8 byte-order mark is tolerated.
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF)
    text.remove_prefix(3);
  Parser p(text, opt);
  return p.run();
}

std::string formatNumber(double d) {
  if (!std::isfinite(d)) return "null";
  if (d == 0.0) return "0"; // also folds -0 so output is stable
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, res.ptr);
}

std::string write(const Value& v, const WriteOptions& opt) {
  std::string out;
  writeValue(out, v, opt, 0);
  out += '\n';
  return out;
}

} // namespace mw::json
