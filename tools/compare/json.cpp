#include "json.hpp"

#include <cstdio>
#include <cstdlib>

namespace fpcmp {

const Json *Json::get(const std::string &key) const {
  if (type != Type::Object) return nullptr;
  for (const auto &kv : object)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

namespace {

struct Parser {
  const std::string &s;
  std::size_t i = 0;
  std::string error;

  int line() const {
    int n = 1;
    for (std::size_t k = 0; k < i && k < s.size(); ++k) n += s[k] == '\n';
    return n;
  }
  bool fail(const std::string &what) {
    if (error.empty()) error = "line " + std::to_string(line()) + ": " + what;
    return false;
  }
  void ws() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
  }
  bool literal(const char *word) {
    std::size_t n = std::char_traits<char>::length(word);
    if (s.compare(i, n, word) != 0) return false;
    i += n;
    return true;
  }
  bool str(std::string &out) {
    if (i >= s.size() || s[i] != '"') return fail("expected a string");
    ++i;
    out.clear();
    while (i < s.size() && s[i] != '"') {
      char c = s[i++];
      if (c == '\\') {
        if (i >= s.size()) break;
        char e = s[i++];
        switch (e) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': {
          if (i + 4 > s.size()) return fail("bad \\u escape");
          unsigned v = static_cast<unsigned>(std::strtoul(s.substr(i, 4).c_str(), nullptr, 16));
          i += 4;
          if (v < 0x80) out += static_cast<char>(v);
          else if (v < 0x800) {
            out += static_cast<char>(0xc0 | (v >> 6));
            out += static_cast<char>(0x80 | (v & 63));
          } else {
            out += static_cast<char>(0xe0 | (v >> 12));
            out += static_cast<char>(0x80 | ((v >> 6) & 63));
            out += static_cast<char>(0x80 | (v & 63));
          }
          break;
        }
        default: out += e; break;
        }
      } else {
        out += c;
      }
    }
    if (i >= s.size()) return fail("unterminated string");
    ++i;
    return true;
  }
  bool value(Json &v, int depth) {
    if (depth > 64) return fail("nesting too deep");
    ws();
    if (i >= s.size()) return fail("unexpected end of input");
    char c = s[i];
    if (c == '{') {
      ++i;
      v.type = Json::Type::Object;
      ws();
      if (i < s.size() && s[i] == '}') {
        ++i;
        return true;
      }
      for (;;) {
        ws();
        std::string key;
        if (!str(key)) return false;
        ws();
        if (i >= s.size() || s[i] != ':') return fail("expected ':' after key \"" + key + "\"");
        ++i;
        Json item;
        if (!value(item, depth + 1)) return false;
        v.object.emplace_back(std::move(key), std::move(item));
        ws();
        if (i < s.size() && s[i] == ',') {
          ++i;
          continue;
        }
        if (i < s.size() && s[i] == '}') {
          ++i;
          return true;
        }
        return fail("expected ',' or '}' in object");
      }
    }
    if (c == '[') {
      ++i;
      v.type = Json::Type::Array;
      ws();
      if (i < s.size() && s[i] == ']') {
        ++i;
        return true;
      }
      for (;;) {
        Json item;
        if (!value(item, depth + 1)) return false;
        v.array.push_back(std::move(item));
        ws();
        if (i < s.size() && s[i] == ',') {
          ++i;
          continue;
        }
        if (i < s.size() && s[i] == ']') {
          ++i;
          return true;
        }
        return fail("expected ',' or ']' in array");
      }
    }
    if (c == '"') {
      v.type = Json::Type::String;
      return str(v.string);
    }
    if (literal("true")) {
      v.type = Json::Type::Bool;
      v.boolean = true;
      return true;
    }
    if (literal("false")) {
      v.type = Json::Type::Bool;
      return true;
    }
    if (literal("null")) return true;
    if (c == '-' || (c >= '0' && c <= '9')) {
      const char *begin = s.c_str() + i;
      char *end = nullptr;
      v.type = Json::Type::Number;
      v.number = std::strtod(begin, &end);
      if (end == begin) return fail("bad number");
      i += static_cast<std::size_t>(end - begin);
      return true;
    }
    return fail(std::string("unexpected character '") + c + "'");
  }
};

} // namespace

bool parse_json(const std::string &text, Json &out, std::string &error) {
  Parser p{text, 0, {}};
  out = Json{};
  if (!p.value(out, 0)) {
    error = p.error;
    return false;
  }
  p.ws();
  if (p.i != text.size()) {
    p.fail("trailing characters after the JSON value");
    error = p.error;
    return false;
  }
  return true;
}

std::string json_quote(const std::string &s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += static_cast<char>(c);
  }
  return out + "\"";
}

} // namespace fpcmp
