/// @file json_writer.h
/// A minimal streaming JSON writer (objects, arrays, strings, numbers, booleans) for result files.
#pragma once

#include <string>
#include <vector>

namespace swarm_coverage {

/// Builds compact JSON text. Usage: `w.beginObject(); w.key("a"); w.value(1); w.endObject(); w.str()`.
/// Commas are inserted automatically. Non-finite doubles are written as null (JSON has no NaN).
/// @throw std::logic_error on misuse (a value where a key is required, unbalanced end calls).
class JsonWriter {
 public:
  void beginObject();
  void endObject();
  void beginArray();
  void endArray();
  void key(const std::string& name);
  void value(const std::string& text);
  void value(const char* text) { value(std::string(text)); }
  void value(long long number);
  void value(int number) { value(static_cast<long long>(number)); }
  void value(long number) { value(static_cast<long long>(number)); }
  void value(double number);
  void value(bool flag);
  void null();
  /// Inserts already-serialised JSON as one value (the caller guarantees it is valid).
  void rawValue(const std::string& json);
  /// The text written so far. @throw std::logic_error if an object or array is still open.
  const std::string& str() const;

 private:
  void beforeValue();
  std::string out_;
  std::vector<char> stack_;  // '{' or '['
  std::vector<bool> first_;
  bool expecting_value_after_key_ = false;
};

/// Quotes and escapes `text` as a JSON string. The result is always valid UTF-8 JSON: well-formed UTF-8 is
/// copied, each byte that is not part of a well-formed sequence (e.g. a Latin-1 file name) becomes \ufffd.
std::string jsonQuote(const std::string& text);

}  // namespace swarm_coverage
