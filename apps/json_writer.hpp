#pragma once
// A minimal JSON writer for results.json: objects, arrays, strings, numbers (shortest
// round-trip; non-finite numbers become null), booleans. Keys and structure are the caller's.
//
// Strings are always valid UTF-8 JSON, whatever bytes they hold: well-formed UTF-8 passes
// through, control characters are escaped (\n, \u001f, ...), and every byte that is not part
// of a well-formed UTF-8 sequence (RFC 3629: overlong forms, surrogates, truncated sequences,
// 0xC0/0xC1/0xF5..0xFF; e.g. a Latin-1 case-file name such as "caf\xe9.toml") is written as
// \ufffd, the Unicode replacement character. Such a path in results.json is then a readable
// description, not a byte-exact name.
#include <optional>
#include <string>
#include <vector>

namespace bladerow::cli {

class JsonWriter {
 public:
  JsonWriter& begin_object(const std::string& key = "");
  JsonWriter& end_object();
  JsonWriter& begin_array(const std::string& key = "");
  JsonWriter& end_array();
  JsonWriter& value(const std::string& key, const std::string& v);
  JsonWriter& value(const std::string& key, const char* v) { return value(key, std::string(v)); }
  JsonWriter& value(const std::string& key, double v);
  JsonWriter& value(const std::string& key, int v);
  JsonWriter& value(const std::string& key, long v);
  JsonWriter& value(const std::string& key, bool v);
  JsonWriter& null(const std::string& key);
  /// A value that may not exist (e.g. no flutter point): null when empty.
  JsonWriter& value(const std::string& key, const std::optional<double>& v) {
    return v ? value(key, *v) : null(key);
  }
  /// Array elements: key "".
  const std::string& str() const { return out_; }

  /// s as a JSON string literal (quotes included), valid UTF-8 (see above).
  static std::string quote(const std::string& s);

 private:
  void prefix(const std::string& key);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element yet
};

}  // namespace bladerow::cli
