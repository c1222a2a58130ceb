#include "export/json_text.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <iterator>

namespace vsss::mcap {

void JsonText::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (empty_.empty()) return;
  if (!empty_.back()) out_ += ',';
  empty_.back() = 0;
}

JsonText& JsonText::begin_object() {
  separate();
  out_ += '{';
  empty_.push_back(1);
  return *this;
}
JsonText& JsonText::end_object() {
  out_ += '}';
  empty_.pop_back();
  return *this;
}
JsonText& JsonText::begin_array() {
  separate();
  out_ += '[';
  empty_.push_back(1);
  return *this;
}
JsonText& JsonText::end_array() {
  out_ += ']';
  empty_.pop_back();
  return *this;
}
JsonText& JsonText::key(std::string_view k) {
  separate();
  out_ += '"';
  out_ += k;
  out_ += "\":";
  after_key_ = true;
  return *this;
}
namespace {

// std::to_chars into a buffer on the stack: the shortest text that reads back the same double,
// and no allocation (this is the export's innermost loop).
template <typename T>
void append_number(std::string& out, T v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

bool needs_escape(char c) {
  return c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20;
}

}  // namespace

JsonText& JsonText::value(double v) {
  separate();
  if (!std::isfinite(v)) {
    out_ += "null";
  } else {
    append_number(out_, v);
  }
  return *this;
}
JsonText& JsonText::value(std::int64_t v) {
  separate();
  append_number(out_, v);
  return *this;
}
JsonText& JsonText::value(std::uint64_t v) {
  separate();
  append_number(out_, v);
  return *this;
}
JsonText& JsonText::value(bool v) {
  separate();
  out_ += v ? "true" : "false";
  return *this;
}
JsonText& JsonText::value(std::string_view v) {
  separate();
  out_ += '"';
  // Runs of plain characters appended at once; the few that need it escaped.
  std::size_t from = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const char c = v[i];
    if (!needs_escape(c)) [[likely]]
      continue;
    out_.append(v.data() + from, i - from);
    from = i + 1;
    switch (c) {
      case '"': out_ += "\\\""; break;
      case '\\': out_ += "\\\\"; break;
      case '\n': out_ += "\\n"; break;
      case '\t': out_ += "\\t"; break;
      case '\r': out_ += "\\r"; break;
      default: fmt::format_to(std::back_inserter(out_), "\\u{:04x}", static_cast<unsigned>(c));
    }
  }
  out_.append(v.data() + from, v.size() - from);
  out_ += '"';
  return *this;
}
JsonText& JsonText::raw(std::string_view json) {
  separate();
  out_ += json;
  return *this;
}

}  // namespace vsss::mcap
