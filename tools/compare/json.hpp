// A minimal JSON reader and string escaper, enough for reference_images/manifest.json.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fpcmp {

struct Json {
  enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Json> array;
  std::vector<std::pair<std::string, Json>> object; // in file order

  const Json *get(const std::string &key) const; // null if absent or not an object
  bool is_number() const { return type == Type::Number; }
  bool is_string() const { return type == Type::String; }
};

// Parses text; on error returns false with "line N: message".
bool parse_json(const std::string &text, Json &out, std::string &error);

// A JSON string literal (quotes included) for s.
std::string json_quote(const std::string &s);

} // namespace fpcmp
