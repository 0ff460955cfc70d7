// JSON from users (json_input.h): a nesting limit checked by a linear scan before the
// parser runs, and a SAX parse that remembers the JSON path of the value being read.

#include "dcv/maps/json_input.h"

#include <string>
#include <vector>

#include "dcv/maps/input_error.h"

namespace dcv {
namespace {

using Json = nlohmann::json;

/// SAX handler that builds the DOM and tracks the JSON path of the value being parsed, so
/// that a number overflow (1e999) is reported as e.g. `boundary[2][0]`.
class PathTrackingParser : public nlohmann::detail::json_sax_dom_parser<Json> {
  using Base = nlohmann::detail::json_sax_dom_parser<Json>;

 public:
  explicit PathTrackingParser(Json& root) : Base(root, /*allow_exceptions=*/false) {}

  bool null() { return begin_value(), Base::null(); }
  bool boolean(bool v) { return begin_value(), Base::boolean(v); }
  bool number_integer(Json::number_integer_t v) { return begin_value(), Base::number_integer(v); }
  bool number_unsigned(Json::number_unsigned_t v) { return begin_value(), Base::number_unsigned(v); }
  bool number_float(Json::number_float_t v, const std::string& s) {
    return begin_value(), Base::number_float(v, s);
  }
  bool string(std::string& v) { return begin_value(), Base::string(v); }
  bool binary(Json::binary_t& v) { return begin_value(), Base::binary(v); }
  bool start_object(std::size_t n) { return begin_value(), frames_.push_back({false, -1, {}}), Base::start_object(n); }
  bool key(std::string& k) { return frames_.back().key = k, Base::key(k); }
  bool end_object() { return frames_.pop_back(), Base::end_object(); }
  bool start_array(std::size_t n) { return begin_value(), frames_.push_back({true, -1, {}}), Base::start_array(n); }
  bool end_array() { return frames_.pop_back(), Base::end_array(); }

  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& ex) {
    failed_ = true;
    overflow_ = ex.id == 406;
    message_ = ex.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix.
    const auto pos = message_.find("] ");
    if (message_.rfind("[json.exception", 0) == 0 && pos != std::string::npos) {
      message_ = message_.substr(pos + 2);
    }
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;  // the failing value
    return false;
  }

  bool failed() const { return failed_; }
  bool overflow() const { return overflow_; }
  const std::string& message() const { return message_; }
  /// Path of the value that was being parsed when the error occurred.
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array) {
        p += "[" + std::to_string(f.index) + "]";
      } else if (!f.key.empty()) {
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p;
  }

 private:
  struct Frame {
    bool array = false;
    long index = -1;  ///< index of the current element (arrays)
    std::string key;  ///< current key (objects)
  };
  void begin_value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::vector<Frame> frames_;
  bool failed_ = false, overflow_ = false;
  std::string message_;
};

std::string line_and_column(std::string_view text, std::size_t pos) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < pos; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

std::size_t find_excess_nesting(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character cannot end the string
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    switch (c) {
      case '"':
        in_string = true;
        break;
      case '[':
      case '{':
        if (++depth > max_depth) return i;
        break;
      case ']':
      case '}':
        if (depth > 0) --depth;
        break;
      default:
        break;
    }
  }
  return std::string_view::npos;
}

nlohmann::json parse_json_input(std::string_view text, const std::string& label,
                                const std::string& overflow_fault) {
  if (const std::size_t at = find_excess_nesting(text); at != std::string_view::npos) {
    throw InputError(label, "",
                     "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (" +
                         line_and_column(text, at) + ")");
  }
  Json doc;
  PathTrackingParser sax(doc);
  Json::sax_parse(text.begin(), text.end(), &sax);
  if (sax.failed()) {
    if (sax.overflow()) {
      throw InputError(label, sax.path(), overflow_fault + " (" + sax.message() + ")");
    }
    throw InputError(label, "", "not valid JSON: " + sax.message());
  }
  return doc;
}

}  // namespace dcv
