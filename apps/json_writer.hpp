#pragma once
// A minimal JSON writer for results.json: objects, arrays, strings, numbers (shortest
// round-trip; non-finite numbers become null), booleans. Keys and structure are the caller's.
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
  /// Array elements: key "".
  const std::string& str() const { return out_; }

  static std::string quote(const std::string& s);

 private:
  void prefix(const std::string& key);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element yet
};

}  // namespace bladerow::cli
