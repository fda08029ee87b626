// Parsing scenario JSON: a DOM builder that reports duplicate keys with their JSON path, and
// stops at a nesting deeper than 64 levels or a number that overflows a double, instead of
// crashing or silently keeping the last value.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/read_sections.hpp"

namespace mast {

using nlohmann::json;

namespace {

constexpr int kMaxDepth = 64;

// --- parsing: a DOM builder with duplicate-key detection and a depth limit ---------------

// escapes a key for a JSON Pointer (RFC 6901): "~" -> "~0", "/" -> "~1"
std::string pointer_token(const std::string& key) {
  std::string t;
  for (char c : key) {
    if (c == '~')
      t += "~0";
    else if (c == '/')
      t += "~1";
    else
      t += c;
  }
  return t;
}

void line_and_column(const std::string& text, std::size_t byte, std::size_t& line,
                     std::size_t& col) {
  line = 1;
  col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
}

// nlohmann's SAX interface, building the document while it tracks the JSON path of the value
// being read: duplicate keys are reported with their path, nesting deeper than kMaxDepth and
// numbers that overflow a double stop the parse with an error instead of a crash
class DocumentBuilder {
 public:
  DocumentBuilder(const std::string& text, Diagnostics& diag) : text_(text), diag_(diag) {}

  json& root() { return root_; }

  bool null() { return scalar(json(nullptr)); }
  bool boolean(bool v) { return scalar(json(v)); }
  bool number_integer(json::number_integer_t v) { return scalar(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return scalar(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return scalar(json(v)); }
  bool string(json::string_t& v) { return scalar(json(std::move(v))); }
  bool binary(json::binary_t& v) { return scalar(json::binary(v)); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (f.container->contains(k)) diag_.add(path(), "duplicate key (each key may appear once)");
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token, const json::exception& e) {
    std::size_t line, col;
    if (e.id == 406) {
      // a number that does not fit in a double (nlohmann: "number overflow parsing '1e400'")
      const std::size_t start =
          position >= last_token.size() ? position - last_token.size() : 0;
      line_and_column(text_, start, line, col);
      diag_.add(path(), "number " + last_token + " is out of range (line " + std::to_string(line) +
                            ", column " + std::to_string(col) +
                            "; numbers must fit in a double, |x| < 1.8e308)");
      return false;
    }
    line_and_column(text_, position == 0 ? 0 : position - 1, line, col);
    std::string what = e.what();
    auto cut = what.find("syntax error");
    if (cut == std::string::npos) {
      // "[json.exception.parse_error.N] parse error at line L, column C: detail"
      cut = what.find(": ");
      cut = cut == std::string::npos ? 0 : cut + 2;
    }
    diag_.add("", "malformed JSON at line " + std::to_string(line) + ", column " +
                      std::to_string(col) + ": " + what.substr(cut));
    return false;
  }

 private:
  struct Frame {
    json* container;
    bool array;
    std::size_t index;  // index of the element being read, in an array
    std::string key;    // key of the member being read, in an object
  };

  // places v where the parser is (root, next array element, or the current key)
  json* insert(json&& v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = frames_.back();
    if (f.array) {
      f.container->push_back(std::move(v));
      return &f.container->back();
    }
    json& slot = (*f.container)[f.key];
    slot = std::move(v);
    return &slot;
  }
  void next_element() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  bool scalar(json&& v) {
    insert(std::move(v));
    next_element();
    return true;
  }
  bool open(json&& container) {
    if (frames_.size() >= static_cast<std::size_t>(kMaxDepth)) {
      diag_.add(path(), "JSON nesting deeper than " + std::to_string(kMaxDepth) + " levels");
      return false;
    }
    json* slot = insert(std::move(container));
    frames_.push_back({slot, slot->is_array(), 0, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    next_element();
    return true;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_)
      p += "/" + (f.array ? std::to_string(f.index) : pointer_token(f.key));
    return p;
  }

  const std::string& text_;
  Diagnostics& diag_;
  json root_;
  std::vector<Frame> frames_;
};

}  // namespace

namespace detail {

bool parse_document(const std::string& text, Diagnostics& diag, json& out) {
  DocumentBuilder doc(text, diag);
  if (!json::sax_parse(text, &doc)) return false;
  out = std::move(doc.root());
  return true;
}

bool parse_json_checked(const std::string& text, const std::string& prefix, Diagnostics& diag,
                        json& out) {
  Diagnostics local;
  DocumentBuilder doc(text, local);
  const bool parsed = json::sax_parse(text, &doc);
  for (const Diagnostic& d : local.items()) diag.add(prefix + d.path, d.message);
  if (!parsed || !local.empty()) return false;
  out = std::move(doc.root());
  return true;
}

}  // namespace detail

}  // namespace mast
