#include "swarm_coverage/core/flat_yaml.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <sstream>
#include <utility>
#include <vector>

#include "map_io_text.h"

namespace swarm_coverage {

using map_io_text::quote;

namespace {

/// Builds the flat mapping from yaml-cpp's parse events of one document and refuses, with the line, what a
/// flat file cannot hold: a top level that is not a mapping, indented or duplicate keys, nested mappings,
/// nested lists, aliases, keys without a value.
class FlatMappingBuilder : public YAML::EventHandler {
 public:
  FlatMappingBuilder(const std::string& text, const std::string& file)
      : text_(text), file_(file), bom_(text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0) {}

  YamlMapping& mapping() { return mapping_; }

  /// 1-based line of a yaml-cpp mark, 0 for the null mark. Counted here, not taken from the mark: yaml-cpp
  /// counts only LF, while YAML (and the package's other readers) also break lines at a lone CR.
  int lineOf(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.pos < 0) return 0;
    const std::size_t end = offsetOf(mark);
    if (end < counted_to_) {  // marks mostly come in text order: count on from the last one
      counted_to_ = 0;
      counted_line_ = 1;
    }
    for (; counted_to_ < end; ++counted_to_) {
      const char c = text_[counted_to_];
      if (c == '\n' || (c == '\r' && (counted_to_ + 1 >= text_.size() || text_[counted_to_ + 1] != '\n'))) {
        ++counted_line_;
      }
    }
    return counted_line_;
  }
  /// Line of the innermost '[' or '{' not closed yet, 0 when there is none: where an unterminated list starts.
  int openFlowLine() const { return open_flow_lines_.empty() ? 0 : open_flow_lines_.back(); }
  /// The quoted scalar last read when yaml-cpp stopped at `mark` on the same line after it ("" otherwise):
  /// then the text after its closing quote is what yaml-cpp could not read.
  std::string quotedScalarBefore(const YAML::Mark& mark) const {
    if (mark.is_null() || last_quoted_.is_null() || last_quoted_.line != mark.line || last_quoted_.pos >= mark.pos) {
      return std::string();
    }
    return restOfLine(offsetOf(last_quoted_));
  }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    switch (state_) {
      case State::kRoot:  // an empty document
        state_ = State::kDone;
        return;
      case State::kKey:
        fail(mark, "empty YAML key");
      case State::kValue:
        if (text_.find(':', offsetOf(key_mark_)) > endOfLine(offsetOf(key_mark_))) {
          fail(key_mark_, "expected 'key: value', found " + quote(restOfLine(offsetOf(key_mark_))));
        }
        fail(key_mark_, "key '" + key_ + "' has no value (nested mappings are not supported)");
      case State::kList:
        value_.items.emplace_back();
        return;
      case State::kDone:
        return;
    }
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    if (state_ != State::kDone) fail(mark, "unsupported YAML value: an alias (flat files use plain values)");
  }

  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    switch (state_) {
      case State::kRoot:
        fail(mark, "expected 'key: value', found " + quote(value));
      case State::kKey:
        startValue(mark, value);
        return;
      case State::kValue:
        requireQuoteClosedOnItsLine(mark);
        value_.items.push_back(value);
        finishValue();
        return;
      case State::kList:
        requireQuoteClosedOnItsLine(mark);
        value_.items.push_back(value);
        return;
      case State::kDone:
        return;
    }
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value style) override {
    if (style == YAML::EmitterStyle::Flow) open_flow_lines_.push_back(lineOf(mark));
    switch (state_) {
      case State::kRoot:
        fail(mark, "YAML sequences are not supported at top level");
      case State::kKey:
        fail(mark, "unsupported YAML key (keys are plain names)");
      case State::kValue:
        value_.is_list = true;
        state_ = State::kList;
        return;
      case State::kList:
        fail(key_mark_, "nested YAML lists or mappings are not supported");
      case State::kDone:
        return;
    }
  }

  void OnSequenceEnd() override {
    if (!open_flow_lines_.empty()) open_flow_lines_.pop_back();
    if (state_ == State::kList) finishValue();
  }

  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value style) override {
    if (style == YAML::EmitterStyle::Flow) open_flow_lines_.push_back(lineOf(mark));
    switch (state_) {
      case State::kRoot:
        state_ = State::kKey;
        return;
      case State::kKey:
        fail(mark, "unsupported YAML key (keys are plain names)");
      case State::kValue:
        if (style == YAML::EmitterStyle::Flow) {
          fail(key_mark_, "unsupported YAML value for key '" + key_ + "': a mapping (flat files use plain values)");
        }
        fail(key_mark_, "key '" + key_ + "' has no value (nested mappings are not supported)");
      case State::kList:
        fail(key_mark_, "nested YAML lists or mappings are not supported");
      case State::kDone:
        return;
    }
  }

  void OnMapEnd() override {
    if (!open_flow_lines_.empty()) open_flow_lines_.pop_back();
    if (state_ == State::kKey) state_ = State::kDone;
  }

 private:
  enum class State { kRoot, kKey, kValue, kList, kDone };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& reason) const {
    throw FileFormatError(file_, lineOf(mark), reason);
  }

  void startValue(const YAML::Mark& mark, const std::string& key) {
    if (mark.column != 0) fail(mark, "indented line: nested YAML is not supported (flat files have one key per line)");
    requireQuoteClosedOnItsLine(mark);
    if (key.empty()) fail(mark, "empty YAML key");
    if (mapping_.count(key)) fail(mark, "duplicate key '" + key + "'");
    key_ = key;
    key_mark_ = mark;
    value_ = YamlValue();
    value_.line = lineOf(mark);
    state_ = State::kValue;
  }

  void finishValue() {
    mapping_.emplace(key_, value_);
    state_ = State::kKey;
  }

  /// Offset in text_ of the character at `mark` (yaml-cpp counts after a UTF-8 byte-order mark), or
  /// text_.size() when the mark is null.
  std::size_t offsetOf(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.pos < 0) return text_.size();
    return std::min(text_.size(), bom_ + static_cast<std::size_t>(mark.pos));
  }

  std::size_t endOfLine(std::size_t pos) const {
    const std::size_t end = text_.find_first_of("\r\n", pos);
    return end == std::string::npos ? text_.size() : end;
  }

  std::string restOfLine(std::size_t pos) const {
    if (pos >= text_.size()) return std::string();
    std::string rest = text_.substr(pos, endOfLine(pos) - pos);
    while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ' || rest.back() == '\t')) rest.pop_back();
    return rest;
  }

  // yaml-cpp 0.7 lets a quoted scalar left open run on over the following lines to the end of the input;
  // in a flat file every quoted scalar must end on the line where it starts.
  void requireQuoteClosedOnItsLine(const YAML::Mark& mark) {
    const std::size_t start = offsetOf(mark);
    if (start >= text_.size()) return;
    const char q = text_[start];
    if (q != '"' && q != '\'') return;
    last_quoted_ = mark;
    const std::size_t end = endOfLine(start);
    for (std::size_t i = start + 1; i < end; ++i) {
      if (q == '"' && text_[i] == '\\') {
        ++i;  // an escaped character
      } else if (text_[i] == q) {
        if (q == '\'' && i + 1 < end && text_[i + 1] == '\'') {
          ++i;  // '' inside single quotes
        } else {
          return;
        }
      }
    }
    fail(mark, "unterminated quoted string " + quote(restOfLine(start)) + " (a quoted value must end on its line)");
  }

  const std::string& text_;
  const std::string& file_;
  std::size_t bom_;  ///< 3 when text_ starts with a UTF-8 byte-order mark
  YamlMapping mapping_;
  State state_ = State::kRoot;
  std::string key_;
  YAML::Mark key_mark_;
  YamlValue value_;
  std::vector<int> open_flow_lines_;
  YAML::Mark last_quoted_ = YAML::Mark::null_mark();
  mutable std::size_t counted_to_ = 0;  ///< lineOf's cache: text_[0, counted_to_) holds counted_line_ - 1 breaks
  mutable int counted_line_ = 1;
};

/// yaml-cpp's message in the words of this reader's other errors.
std::string describeParserError(const std::string& message) {
  namespace msg = YAML::ErrorMsg;
  if (message == msg::END_OF_SEQ_FLOW) return "unterminated list (a '[' without its ']')";
  if (message == msg::END_OF_MAP_FLOW) return "unterminated mapping (a '{' without its '}')";
  if (message == msg::EOF_IN_SCALAR) return "unterminated quoted string";
  if (message == msg::END_OF_MAP || message == msg::MAP_VALUE || message == msg::MAP_KEY ||
      message == msg::END_OF_SEQ || message == msg::BLOCK_ENTRY) {
    return "expected 'key: value' (YAML: " + message + ")";
  }
  return "invalid YAML: " + message;
}

}  // namespace

YamlMapping parseYamlMapping(const std::string& text, const std::string& file) {
  FlatMappingBuilder builder(text, file);
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    parser.HandleNextDocument(builder);
  } catch (const YAML::Exception& e) {
    const bool unclosed = e.msg == YAML::ErrorMsg::END_OF_SEQ_FLOW || e.msg == YAML::ErrorMsg::END_OF_MAP_FLOW;
    const int line = unclosed && builder.openFlowLine() > 0 ? builder.openFlowLine() : builder.lineOf(e.mark);
    const std::string quoted = builder.quotedScalarBefore(e.mark);
    if (e.msg == YAML::ErrorMsg::END_OF_MAP && !quoted.empty()) {
      throw FileFormatError(file, line, "text after the closing quote in " + quote(quoted));
    }
    throw FileFormatError(file, line, describeParserError(e.msg));
  }
  return std::move(builder.mapping());
}

FlatYaml parseFlatYaml(const std::string& text, const std::string& file) {
  FlatYaml numbers;
  for (const auto& entry : parseYamlMapping(text, file)) {
    const YamlValue& value = entry.second;
    double number = 0.0;
    if (value.is_list || value.items.size() != 1 || !map_io_text::parseReal(value.items[0], &number)) {
      throw FileFormatError(file, value.line, "value of '" + entry.first + "' is not a finite number");
    }
    numbers.emplace(entry.first, number);
  }
  return numbers;
}

FlatYaml readFlatYaml(const std::string& path) {
  std::string text;
  std::string error;
  if (!map_io_text::readWholeFile(path, &text, &error)) throw FileFormatError(path, 0, "cannot read: " + error);
  return parseFlatYaml(text, path);
}

double requireKey(const FlatYaml& values, const std::string& key) {
  const auto it = values.find(key);
  if (it == values.end()) throw std::runtime_error("missing required key '" + key + "'");
  return it->second;
}

}  // namespace swarm_coverage
