// The JSON schemas of the export's channels, embedded at build time from export/schemas/: the
// two Foxglove publishes (foxglove.SceneUpdate, foxglove.Log, copied from the npm package
// @foxglove/schemas, the version pinned in tests/mcap/package.json) and the project's own
// (vsss.*), which docs/export.md describes. An MCAP schema record carries the text as it is.
#pragma once
#include <string>
#include <vector>

namespace vsss::mcap {

// The schema's text. Throws std::out_of_range naming the schema for a name not embedded.
const std::string& json_schema(const std::string& name);
// Every embedded schema's name, sorted.
std::vector<std::string> json_schema_names();

}  // namespace vsss::mcap
