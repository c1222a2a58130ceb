#include "reports/field_layers.h"

#include <sstream>
#include <stdexcept>

namespace vsss::reports {

FieldLayers parse_field_layers(const std::string& list) {
  FieldLayers l{false, false, false, false, false, false, false, false, false};
  std::stringstream in(list);
  std::string part;
  while (std::getline(in, part, ',')) {
    if (part == "robots")
      l.robots = true;
    else if (part == "ball")
      l.ball = true;
    else if (part == "prediction")
      l.prediction = true;
    else if (part == "targets")
      l.targets = true;
    else if (part == "paths")
      l.paths = true;
    else if (part == "rrt")
      l.rrt = true;
    else if (part == "triangulation")
      l.triangulation = true;
    else if (part == "trails")
      l.trails = true;
    else if (part == "labels")
      l.labels = true;
    else
      throw std::invalid_argument("--show: unknown part '" + part +
                                  "' (known: robots, ball, prediction, targets, paths, rrt, "
                                  "triangulation, trails, labels)");
  }
  return l;
}

}  // namespace vsss::reports
