// Which parts of a field frame are drawn (`vsss figure --show`, docs/figures.md): the field
// itself always, each of these only when asked.
#pragma once
#include <string>

namespace vsss::reports {

struct FieldLayers {
  bool robots = true, ball = true, prediction = true, targets = true, paths = true, rrt = true,
       triangulation = true, trails = false, labels = true;  // labels: ids and role letters
};

// A comma-separated subset of "robots,ball,prediction,targets,paths,rrt,triangulation,trails,
// labels" (only those drawn); throws std::invalid_argument naming an unknown part.
FieldLayers parse_field_layers(const std::string& list);

}  // namespace vsss::reports
