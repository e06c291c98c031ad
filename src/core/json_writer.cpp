#include "swarm_coverage/core/json_writer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace swarm_coverage {

namespace {

/// The length of the well-formed UTF-8 sequence at text[i] (RFC 3629: no overlong forms, no surrogates,
/// nothing above U+10FFFF), or 0 when the bytes there are not one.
std::size_t utf8SequenceLength(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  unsigned char second_min = 0x80, second_max = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) second_min = 0xA0;  // overlong below U+0800
    if (lead == 0xED) second_max = 0x9F;  // UTF-16 surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) second_min = 0x90;  // overlong below U+10000
    if (lead == 0xF4) second_max = 0x8F;  // above U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < second_min || byte(i + 1) > second_max) return 0;
  for (std::size_t k = i + 2; k < i + length; ++k) {
    if (byte(k) < 0x80 || byte(k) > 0xBF) return 0;
  }
  return length;
}

}  // namespace

std::string jsonQuote(const std::string& text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {
      const std::size_t length = utf8SequenceLength(text, i);
      if (length == 0) {
        out += "\\ufffd";  // a byte that is not part of valid UTF-8: U+FFFD REPLACEMENT CHARACTER
      } else {
        out.append(text, i, length);
        i += length - 1;
      }
      continue;
    }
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
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

void JsonWriter::beforeValue() {
  if (stack_.empty()) {
    if (!out_.empty()) throw std::logic_error("JsonWriter: a second top-level value");
    return;
  }
  if (stack_.back() == '{') {
    if (!expecting_value_after_key_) throw std::logic_error("JsonWriter: value without a key inside an object");
    expecting_value_after_key_ = false;
    return;
  }
  if (!first_.back()) out_ += ',';
  first_.back() = false;
}

void JsonWriter::beginObject() {
  beforeValue();
  out_ += '{';
  stack_.push_back('{');
  first_.push_back(true);
}

void JsonWriter::endObject() {
  if (stack_.empty() || stack_.back() != '{' || expecting_value_after_key_) {
    throw std::logic_error("JsonWriter: unbalanced endObject");
  }
  stack_.pop_back();
  first_.pop_back();
  out_ += '}';
}

void JsonWriter::beginArray() {
  beforeValue();
  out_ += '[';
  stack_.push_back('[');
  first_.push_back(true);
}

void JsonWriter::endArray() {
  if (stack_.empty() || stack_.back() != '[') throw std::logic_error("JsonWriter: unbalanced endArray");
  stack_.pop_back();
  first_.pop_back();
  out_ += ']';
}

void JsonWriter::key(const std::string& name) {
  if (stack_.empty() || stack_.back() != '{' || expecting_value_after_key_) {
    throw std::logic_error("JsonWriter: key outside an object");
  }
  if (!first_.back()) out_ += ',';
  first_.back() = false;
  out_ += jsonQuote(name);
  out_ += ':';
  expecting_value_after_key_ = true;
}

void JsonWriter::value(const std::string& text) {
  beforeValue();
  out_ += jsonQuote(text);
}

void JsonWriter::value(long long number) {
  beforeValue();
  out_ += std::to_string(number);
}

void JsonWriter::value(double number) {
  beforeValue();
  if (!std::isfinite(number)) {
    out_ += "null";
    return;
  }
  // The shortest of %.15g / %.17g that reads back as the same double.
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.15g", number);
  if (std::strtod(buf, nullptr) != number) std::snprintf(buf, sizeof(buf), "%.17g", number);
  std::string text = buf;
  // Keep it recognisably a real number for readers that care (e.g. 0.0 instead of 0).
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  out_ += text;
}

void JsonWriter::value(bool flag) {
  beforeValue();
  out_ += flag ? "true" : "false";
}

void JsonWriter::null() {
  beforeValue();
  out_ += "null";
}

void JsonWriter::rawValue(const std::string& json) {
  beforeValue();
  out_ += json;
}

const std::string& JsonWriter::str() const {
  if (!stack_.empty()) throw std::logic_error("JsonWriter: unclosed object or array");
  return out_;
}

}  // namespace swarm_coverage
