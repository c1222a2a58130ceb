#include "reports/field_layers.h"

#include <algorithm>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace vsss::reports {

FieldLayers parse_field_layers(const std::string& list) {
  static constexpr std::pair<const char*, bool FieldLayers::*> kParts[] = {
      {"robots", &FieldLayers::robots},
      {"ball", &FieldLayers::ball},
      {"prediction", &FieldLayers::prediction},
      {"targets", &FieldLayers::targets},
      {"paths", &FieldLayers::paths},
      {"rrt", &FieldLayers::rrt},
      {"triangulation", &FieldLayers::triangulation},
      {"trails", &FieldLayers::trails},
      {"labels", &FieldLayers::labels}};
  FieldLayers l;
  for (const auto& [name, member] : kParts) l.*member = false;
  std::stringstream in(list);
  std::string part;
  while (std::getline(in, part, ',')) {
    const auto* found = std::find_if(std::begin(kParts), std::end(kParts),
                                     [&](const auto& p) { return part == p.first; });
    if (found == std::end(kParts))
      throw std::invalid_argument("--show: unknown part '" + part +
                                  "' (known: robots, ball, prediction, targets, paths, rrt, "
                                  "triangulation, trails, labels)");
    l.*(found->second) = true;
  }
  return l;
}

}  // namespace vsss::reports
