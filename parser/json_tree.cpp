// parseJsonDocument: nlohmann_json's SAX parser with a byte-counting input, into JsonValue.
#include "parser/detail/json_tree.h"

#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>

namespace hanim::parser::detail {
namespace {

// An input iterator over the text that publishes how many bytes the lexer has taken.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, const char* base, std::size_t* taken)
      : p_(p), base_(base), taken_(taken) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    *taken_ = static_cast<std::size_t>(p_ - base_);
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  const char* base_;
  std::size_t* taken_;
};

using Json = nlohmann::json;

class Builder : public nlohmann::json_sax<Json> {
 public:
  Builder(std::string_view text, const std::size_t* taken, int maxDepth, std::size_t maxValues,
          JsonDocument& doc)
      : text_(text), taken_(taken), maxDepth_(maxDepth), maxValues_(maxValues), doc_(doc) {
    if (text.starts_with("\xEF\xBB\xBF")) last_ = 3;
  }

  bool null() override { return budget() && scalar(JsonValue::Kind::Null); }
  bool boolean(bool v) override {
    if (!budget()) return false;
    add(JsonValue::Kind::Bool)->boolean = v;
    return true;
  }
  // "-0" is an integer to nlohmann_json, which drops its sign; the text keeps it.
  bool number_integer(number_integer_t v) override {
    return budget() && number(static_cast<double>(v), v == 0);
  }
  bool number_unsigned(number_unsigned_t v) override {
    return budget() && number(static_cast<double>(v), v == 0);
  }
  bool number_float(number_float_t v, const string_t& text) override {
    if (!budget()) return false;
    number(v, false);
    if (v == 0 && text.find_first_of("123456789") < text.find_first_of("eE"))
      underflows_.push_back({text, numberStart_});  // "1e-400": read as 0, and said so
    return true;
  }
  bool string(string_t& v) override {
    if (!budget()) return false;
    add(JsonValue::Kind::String)->string = std::move(v);
    return true;
  }
  bool binary(binary_t&) override { return scalar(JsonValue::Kind::Null); }
  bool start_object(std::size_t) override { return budget() && open(JsonValue::Kind::Object); }
  bool start_array(std::size_t) override { return budget() && open(JsonValue::Kind::Array); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    if (!budget()) return false;
    const std::size_t start = tokenStart();
    JsonValue& obj = *stack_.back();
    obj.items.emplace_back();
    obj.items.back().key = std::move(k);
    obj.items.back().keyOffset = start;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    error_ = ex.what();
    errorAt_ = position == 0 ? 0 : position - 1;  // position counts the offending byte
    return false;
  }

  bool tooDeep() const { return tooDeep_; }
  bool tooMany() const { return tooMany_; }
  std::size_t limitAt() const { return limitAt_; }
  const std::string& error() const { return error_; }
  struct Underflow {
    std::string text;
    std::size_t offset;
  };
  const std::vector<Underflow>& underflows() const { return underflows_; }
  std::size_t errorAt() const { return errorAt_; }

 private:
  // First byte of the token behind the last one seen: only blanks, ',' and ':' lie between
  // (a number's one byte of look-ahead is one of them, or a bracket that ends a container).
  std::size_t tokenStart() {
    std::size_t i = std::min(last_, text_.size());
    while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\n' ||
                                text_[i] == '\r' || text_[i] == ',' || text_[i] == ':'))
      ++i;
    last_ = *taken_;
    return i;
  }

  // Values and keys are limited like the classic encoding's tokens: each costs a JsonValue.
  bool budget() {
    if (++values_ <= maxValues_) return true;
    tooMany_ = true;
    limitAt_ = tokenStart();
    return false;
  }

  // The next value: the root, an array element or the value of the key just read.
  JsonValue* add(JsonValue::Kind kind) { return add(kind, tokenStart()); }
  JsonValue* add(JsonValue::Kind kind, std::size_t start) {
    JsonValue* j = nullptr;
    if (stack_.empty()) {
      j = &doc_.root;
    } else if (stack_.back()->isObject()) {
      j = &stack_.back()->items.back();
    } else {
      JsonValue& arr = *stack_.back();
      if (!arr.numbers.empty() && arr.items.empty()) {
        // A non-number after numbers: the array is general after all.
        for (double d : arr.numbers) {
          JsonValue n;
          n.kind = JsonValue::Kind::Number;
          n.number = d;
          n.offset = arr.offset;
          arr.items.push_back(std::move(n));
        }
        arr.numbers.clear();
      }
      arr.items.emplace_back();
      j = &arr.items.back();
    }
    j->kind = kind;
    j->offset = start;
    return j;
  }
  bool scalar(JsonValue::Kind kind) {
    add(kind);
    return true;
  }
  bool number(double v, bool zero) {
    const std::size_t start = tokenStart();
    numberStart_ = start;
    if (zero && start < text_.size() && text_[start] == '-') v = -0.0;
    if (!stack_.empty() && stack_.back()->isArray() && stack_.back()->items.empty()) {
      stack_.back()->numbers.push_back(v);
      return true;
    }
    JsonValue* j = add(JsonValue::Kind::Number, start);
    j->number = v;
    return true;
  }
  bool open(JsonValue::Kind kind) {
    if (static_cast<int>(stack_.size()) >= maxDepth_) {
      tooDeep_ = true;
      limitAt_ = tokenStart();
      return false;
    }
    JsonValue* j = add(kind);
    stack_.push_back(j);
    return true;
  }
  bool close() {
    last_ = *taken_;
    stack_.pop_back();
    return true;
  }

  std::string_view text_;
  const std::size_t* taken_;
  int maxDepth_;
  std::size_t maxValues_, values_ = 0;
  bool tooMany_ = false;
  JsonDocument& doc_;
  std::vector<JsonValue*> stack_;
  std::size_t last_ = 0;
  bool tooDeep_ = false;
  std::size_t limitAt_ = 0;
  std::string error_;
  std::size_t errorAt_ = 0;
  std::vector<Underflow> underflows_;
  std::size_t numberStart_ = 0;
};

// nlohmann_json's message without its "[json.exception.parse_error.101] parse error at line 1,
// column 2: " prefix (the location is given by the diagnostic itself).
std::string plainMessage(const std::string& what) {
  std::size_t col = what.find("column ");
  if (col != std::string::npos) {
    std::size_t colon = what.find(": ", col);
    if (colon != std::string::npos) return what.substr(colon + 2);
  }
  std::size_t bracket = what.find("] ");
  return bracket != std::string::npos ? what.substr(bracket + 2) : what;
}

}  // namespace

SourceLoc JsonDocument::at(std::size_t offset) const {
  const auto it = std::upper_bound(lineStarts.begin(), lineStarts.end(), offset);
  const std::size_t line = static_cast<std::size_t>(it - lineStarts.begin());  // ≥ 1
  return {static_cast<std::uint32_t>(line),
          static_cast<std::uint32_t>(offset - lineStarts[line - 1] + 1)};
}

bool parseJsonDocument(std::string_view text, const std::string& file, int maxDepth,
                       std::size_t maxValues, Diagnostics& diagnostics, JsonDocument& doc) {
  doc.lineStarts.assign(1, 0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') doc.lineStarts.push_back(i + 1);
  std::size_t taken = 0;
  Builder b(text, &taken, maxDepth, maxValues, doc);
  const char* base = text.data();
  CountingIterator first(base, base, &taken), last(base + text.size(), base, &taken);
  const bool ok =
      Json::sax_parse(first, last, &b, nlohmann::json::input_format_t::json, true, false);
  for (const Builder::Underflow& u : b.underflows())
    diagnostics.warning("number-underflow", file, doc.at(u.offset),
                        "'" + u.text + "' is too close to zero for a double; read as 0");
  if (ok) return true;
  if (b.tooMany()) {
    diagnostics.error("too-many-tokens", file, doc.at(b.limitAt()),
                      "more than " + std::to_string(maxValues) +
                          " JSON values and keys (ReadLimits::maxTokens); reading stopped");
  } else if (b.tooDeep()) {
    diagnostics.error("too-deep", file, doc.at(b.limitAt()),
                      "JSON arrays and objects nested deeper than " + std::to_string(maxDepth) +
                          " levels (from ReadLimits::maxNestingDepth)");
  } else {
    diagnostics.error("json-syntax", file, doc.at(std::min(b.errorAt(), text.size())),
                      "JSON: " + plainMessage(b.error()));
  }
  return false;
}

}  // namespace hanim::parser::detail
