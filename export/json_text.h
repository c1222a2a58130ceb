// A JSON text written straight into a string, for the messages the export writes for every frame
// (robots, paths, behaviour, timing, roles, referee): building an nlohmann::json tree for each and
// printing it took most of the export's time (allocations of every key and value). Keys are
// written in the order given; doubles in the shortest text that reads back the same (fmt), NaN
// and infinities as null, as nlohmann prints them.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vsss::mcap {

class JsonText {
 public:
  JsonText& begin_object();
  JsonText& end_object();
  JsonText& begin_array();
  JsonText& end_array();
  // Inside an object: the key of the next value. Keys are the program's own names: written as
  // they are, never escaped.
  JsonText& key(std::string_view k);
  JsonText& value(double v);
  JsonText& value(std::int64_t v);
  JsonText& value(std::uint64_t v);
  JsonText& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonText& value(bool v);
  JsonText& value(std::string_view v);
  JsonText& value(const char* v) { return value(std::string_view(v)); }
  // key(k).value(v)
  template <typename T>
  JsonText& field(std::string_view k, const T& v) {
    return key(k).value(v);
  }
  // Text that is already JSON (a value).
  JsonText& raw(std::string_view json);

  const std::string& text() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  void separate();
  std::string out_;
  std::vector<char> empty_;  // per open container: nothing in it yet (char: no bit packing)
  bool after_key_ = false;
};

}  // namespace vsss::mcap
