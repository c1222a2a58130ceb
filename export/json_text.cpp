#include "export/json_text.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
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

// The text std::to_chars gives a double (the shortest that reads back the same), made faster for
// what the messages hold: numbers rounded to at most six decimals, between 0.001 and 100000 in
// size, which it prints in fixed notation. Such a value is the nearest double to k / 10^6 for a
// whole k, and its shortest text is k / 10^6 written out, trailing zeros dropped (no shorter
// decimal lies as near: doubles there are far closer together than 10^-6). Anything else, and
// any value not exactly of that form, goes to std::to_chars. (JsonText.FastDoublesAreToCharsText
// checks the two agree.)
void append_double(std::string& out, double v) {
  const double a = std::fabs(v);
  if (a >= 1e-3 && a < 1e5) {
    const double k = std::round(a * 1e6);
    if (k / 1e6 == a) {
      auto whole = static_cast<std::uint64_t>(k);
      char buf[32];
      char* end = buf + sizeof buf;
      char* p = end;
      std::uint64_t frac = whole % 1'000'000;
      whole /= 1'000'000;
      if (frac != 0) {
        int digits = 6;
        while (frac % 10 == 0) {
          frac /= 10;
          --digits;
        }
        for (int i = 0; i < digits; ++i) {
          *--p = static_cast<char>('0' + frac % 10);
          frac /= 10;
        }
        *--p = '.';
      }
      do {
        *--p = static_cast<char>('0' + whole % 10);
        whole /= 10;
      } while (whole != 0);
      if (v < 0) *--p = '-';
      out.append(p, end);
      return;
    }
  }
  append_number(out, v);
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
    append_double(out_, v);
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
